"""Where the CPU of the three `hybrid rao` commands of benchmarks/rao_cli.py went: their run files
(results/fpso/rao_time_vof_fill<F>_h90/runs/*.h5, as the last rao_cli.py left them) summed by
filling and by the state each run ended in, with the simulated seconds, and the runs that took
the most. Only runs made by this checkout's solver version count (their provenance's, beside
each run file): runs an earlier version left in the folders, which the commands no longer read,
are left out and counted.

    python benchmarks/rao_cli_cost.py [--fills 0.18 0.37 0.56] [--top 3]
"""
from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

from hybrid.studies.provenance import solver_version  # noqa: E402
from hybrid.studies.sweep import RunSpec  # noqa: E402
from hybrid.timedomain.recorded import recorded_time  # noqa: E402

ROOT = Path(__file__).parents[1]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fills", nargs="+", default=["0.18", "0.37", "0.56"])
    p.add_argument("--top", type=int, default=3)
    a = p.parse_args(argv)
    print("\n".join(header("python benchmarks/rao_cli_cost.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           commit(), "printed by: benchmarks/rao_cli_cost.py")))
    total, older = 0.0, 0
    current = solver_version(RunSpec(omega=0.5, model="vof"))          # a regular VOF run without a max_duration
    for fill in a.fills:
        runs = []
        folder = ROOT / "results" / "fpso" / f"rao_time_vof_fill{round(100 * float(fill))}_h90" / "runs"
        for path in sorted(folder.glob("*.h5")):
            side = path.with_suffix(".json")
            made_by = json.loads(side.read_text()).get("provenance", {}).get("solver") if side.exists() else None
            if made_by != current:
                older += 1
                continue
            with h5py.File(path, "r") as f:
                runs.append((float(f.attrs["input_omega_rad_s"]), str(f.attrs["state"]), float(f.attrs["cpu_time_s"]),
                             float(recorded_time(f)[-1])))
        if not runs:
            print(f"{100 * float(fill):.0f} %: no run files (run benchmarks/rao_cli.py first)")
            continue
        cpu = sum(r[2] for r in runs)
        total += cpu
        by = defaultdict(lambda: [0, 0.0, 0.0])
        for _, state, c, t in runs:
            by[state][0] += 1
            by[state][1] += c
            by[state][2] += t
        print(f"{100 * float(fill):.0f} %: {len(runs)} runs, {cpu:.0f} s of CPU, {sum(r[3] for r in runs):.0f} s simulated; "
              + "; ".join(f"{n} {s}: {c:.0f} s CPU, {t:.0f} s simulated" for s, (n, c, t) in sorted(by.items())))
        for w, state, c, t in sorted(runs, key=lambda r: -r[2])[:a.top]:
            print(f"    {w:.2f} rad/s {state}: {c:.0f} s CPU, {t:.0f} s simulated")
    print(f"the three: {total:.0f} s of CPU (runs of {current}; {older} run files of other versions left out)")


if __name__ == "__main__":
    main()
