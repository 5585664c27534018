"""This checkout's vof2d against another's, in one process, coupling step by coupling step: a
speed-up of a few per cent is measured where the machine's speed moves by 10-25 % from one
hour (or one process) to the next and separate runs cannot see it.

Both packages are imported side by side (the other's as `vof2d_before`, from its own files and
numba cache) and advance the FPSO tank section (46.92 x 32.23 m, 37 % fill, rolled 2 deg at
0.6 rad/s about its bottom centre, coupling step 0.1 s) alternately, one coupling step each,
each step's CPU (time.process_time) booked to its side. Printed per grid: the CPU per cell-step
of each and their ratio over the record after a 3 s start (numba's compile outside it), and
whether the two tanks' fields are the same to the bit at the end.

    python benchmarks/step_ab.py --before DIR [--grids 96x68 192x136] [--duration 40]

DIR is another checkout (e.g. `git worktree add /tmp/before HEAD~1`).
"""
from __future__ import annotations

import argparse
import importlib.util
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

ROOT = Path(__file__).parents[1]
W, AMP, DT, START = 0.6, np.radians(2.0), 0.1, 3.0


def load(name, root):
    """The vof2d package of checkout `root`, imported as `name`."""
    spec = importlib.util.spec_from_file_location(name, Path(root) / "vof2d" / "__init__.py",
                                                  submodule_search_locations=[str(Path(root) / "vof2d")])
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def roll(package, t):
    return package.TankMotion(phi=AMP * np.sin(W * t), phi_dot=AMP * W * np.cos(W * t),
                              phi_ddot=-AMP * W * W * np.sin(W * t))


def compare(before, after, cells, duration):
    tanks = [p.Tank(46.92, 32.23, 0.37 * 32.23, cells=cells) for p in (before, after)]
    cpu, steps = [0.0, 0.0], 0
    while tanks[0].t < START + duration - 1e-9:
        timed = tanks[0].t >= START - 1e-9
        s0 = tanks[0].steps
        for k, (p, tank) in enumerate(zip((before, after), tanks)):
            c0 = time.process_time()
            tank.advance(DT, roll(p, tank.t), roll(p, tank.t + DT))
            if timed:
                cpu[k] += time.process_time() - c0
        if timed:
            steps += tanks[0].steps - s0
    same = all(np.array_equal(getattr(tanks[0], a), getattr(tanks[1], a)) for a in ("u", "v", "p")) and \
        np.array_equal(tanks[0].vof.c, tanks[1].vof.c)
    per = [c / (steps * cells[0] * cells[1]) for c in cpu]
    return per, same


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--before", required=True, type=Path, help="the other checkout")
    p.add_argument("--grids", nargs="+", default=["96x68", "192x136"])
    p.add_argument("--duration", type=float, default=40.0, help="simulated s after the start (a quarter on grids "
                                                                 "finer than 96 x 68)")
    a = p.parse_args(argv)
    if not (a.before / "vof2d" / "__init__.py").exists():
        sys.exit(f"--before {a.before}: no vof2d package there; give a checkout of this project")
    after = load("vof2d", ROOT)
    before = load("vof2d_before", a.before.resolve())
    print("\n".join(header("python benchmarks/step_ab.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"the checkout at {commit()} against {commit(a.before.resolve())}",
                           "printed by: benchmarks/step_ab.py")))
    print(f"FPSO tank section, 37 % fill, roll 2 deg at 0.6 rad/s, alternate coupling steps of 0.1 s, CPU after {START:g} s")
    for g in a.grids:
        cells = tuple(int(v) for v in g.lower().split("x"))
        duration = a.duration if cells[0] * cells[1] <= 96 * 68 else a.duration / 4
        (b, n), same = compare(before, after, cells, duration)
        print(f"  {cells[0]} x {cells[1]}, {duration:g} s: before {b:.4e}, this checkout {n:.4e} s per cell-step: "
              f"{100 * (n / b - 1):+.1f} %; fields {'the same to the bit' if same else 'DIFFERENT'}", flush=True)


if __name__ == "__main__":
    main()
