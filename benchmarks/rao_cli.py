"""The flagship sweep as a user types it (issue 26's point 1): for each filling,

    hybrid rao cases/fpso.toml --domain time --tank vof --fill F --heading 90 --omega 0.30:1.17:30 --jobs 2

exactly so (no other flag), one command after the other, timed; then each curve's roll (its
rao.csv, in the command's own folder results/fpso/rao_time_vof_fill<F>_h90) at the grid study's
points against the study's grid-converged estimate (cases/fpso.grid_study.json), in % of the
largest estimate at that filling (hybrid.analysis.grid_convergence.distance_lines), with each run's state.

    python benchmarks/rao_cli.py [--fills 0.18 0.37 0.56]

Runs already in those folders are read back (hybrid.studies.sweep): remove them for a cold measurement.
"""
from __future__ import annotations

import argparse
import csv
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

ROOT = Path(__file__).parents[1]
CASE = ROOT / "cases" / "fpso.toml"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fills", nargs="+", default=["0.18", "0.37", "0.56"])
    a = p.parse_args(argv)
    from hybrid.analysis.grid_convergence import distance_lines, load_study

    hybrid = str(Path(sys.executable).with_name("hybrid"))
    study = load_study(CASE.with_name("fpso.grid_study.json"))
    lines, walls = [], {}
    for fill in a.fills:
        out = ROOT / "results" / "fpso" / f"rao_time_vof_fill{round(100 * float(fill))}_h90"
        cmd = [hybrid, "rao", "cases/fpso.toml", "--domain", "time", "--tank", "vof", "--fill", fill, "--heading", "90",
               "--omega", "0.30:1.17:30", "--jobs", "2"]
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls[fill] = time.perf_counter() - t0
        with open(out / "rao.csv") as f:
            rows = list(csv.DictReader(f))
        roll = {round(float(r["omega_rad_s"]), 4): (float(r["roll_deg_per_m"]), r["state"],
                                                    float(r["roll_uncertainty_deg_per_m"])) for r in rows}
        peak = max(v for v, _, _ in roll.values())
        states = [s for _, s, _ in roll.values()]
        lines.append(f"{100 * float(fill):.0f} %: {walls[fill]:.0f} s wall; states "
                     + ", ".join(f"{states.count(k)} {k}" for k in ("settled", "beating", "growing", "short")
                                 if k in states) + f"; peak {peak:.3f} deg/m")
        lines += ["    " + line for line in distance_lines(study, float(fill), roll)]
    print("\n".join(header("python benchmarks/rao_cli.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           commit(), "printed by: benchmarks/rao_cli.py")))
    print("hybrid rao cases/fpso.toml --domain time --tank vof --fill F --heading 90 --omega 0.30:1.17:30 --jobs 2 "
          f"(the case's grid; BEM cached): {sum(walls.values()):.0f} s wall for the three")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
