"""Whole commands, as a user types them but for `--quiet` and a new `--out` folder each time, in
this checkout against another, taking turns: what a
change does to a command's wall time (start-up, set-up and writing included) where the machine's
speed moves by 10-25 % from one hour to the next and separate measurements cannot see a few per
cent.

Each turn runs every command once in each checkout (the order of the two alternating from turn to
turn), each time into a new empty folder, with the venv's `hybrid` and the checkout's own code
(PYTHONPATH) and numba cache (each checkout's vof2d keeps its own); the first turn, which may
compile, is not counted. Printed per command: each checkout's median and least wall time over
the turns, and the median of the paired ratios.

    python benchmarks/command_ab.py --before DIR [--repeat 5] [--commands tank rao]

DIR is another checkout (e.g. `git worktree add /tmp/before HEAD~1`). The commands:
  tank   hybrid tank cases/tank_sway.toml                (the reference sway tank, 20 s)
  rao    hybrid rao cases/fpso.toml --domain time --tank vof --fill 0.56 --heading 90
         --omega 0.96:1.17:8 --jobs 2                    (eight short VOF runs: start-up and set-up
                                                          are a large part of it)
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

ROOT = Path(__file__).parents[1]
COMMANDS = {
    "tank": lambda out: ["tank", "cases/tank_sway.toml", "--quiet", "--out", str(out / "tank.h5")],
    "rao": lambda out: ["rao", "cases/fpso.toml", "--domain", "time", "--tank", "vof", "--fill", "0.56", "--heading",
                        "90", "--omega", "0.96:1.17:8", "--jobs", "2", "--quiet", "--out", str(out / "rao")],
}


def timed(root, args):
    """Wall seconds of `hybrid args` run in checkout `root` with that checkout's code."""
    env = dict(os.environ, PYTHONPATH=str(root))
    t0 = time.perf_counter()
    subprocess.run([str(Path(sys.executable).with_name("hybrid"))] + args, cwd=root, env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--before", required=True, type=Path)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--commands", nargs="+", default=list(COMMANDS), choices=list(COMMANDS))
    a = p.parse_args(argv)
    roots = {"before": a.before.resolve(), "after": ROOT}
    print("\n".join(header("python benchmarks/command_ab.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"before: {commit(roots['before'])}, after: {commit(ROOT)}",
                           "printed by: benchmarks/command_ab.py")))
    walls = {(c, side): [] for c in a.commands for side in roots}
    with tempfile.TemporaryDirectory() as tmp:
        for turn in range(a.repeat + 1):
            for c in a.commands:
                sides = list(roots) if turn % 2 == 0 else list(roots)[::-1]
                for side in sides:
                    out = Path(tmp) / f"{c}_{side}_{turn}"
                    out.mkdir()
                    w = timed(roots[side], COMMANDS[c](out))
                    if turn > 0:                     # the first turn may compile numba's kernels
                        walls[(c, side)].append(w)
    print(f"{a.repeat} turns after one not counted, wall seconds of each whole command:")
    for c in a.commands:
        b, f = np.array(walls[(c, "before")]), np.array(walls[(c, "after")])
        print(f"  {c:5s} before: median {np.median(b):.2f} s, least {b.min():.2f} s; after: median {np.median(f):.2f} s, "
              f"least {f.min():.2f} s; after / before, median of the paired ratios: {np.median(f / b) - 1:+.1%}")
        print(f"        hybrid {' '.join(COMMANDS[c](Path('OUT')))}")


if __name__ == "__main__":
    main()
