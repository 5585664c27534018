"""What a sea state's realisations cost: the finished `hybrid sea` sweeps under a folder (by default
results/seastates/, as docs/make_seastates.py leaves them) read back from their run files, per
sweep the CPU seconds per realisation, the simulated seconds per CPU second, the VOF sections'
sub-steps, and what 10 realisations of 3 hours would take on 2 cores in two processes.

    python benchmarks/sea_cost.py [--results results/seastates]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

from hybrid.timedomain.recorded import recorded_time  # noqa: E402

ROOT = Path(__file__).parents[1]
TARGET_MIN = 30.0          # issue 27: 10 x 3 h with VOF tanks for one filling on 2 cores


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", type=Path, default=ROOT / "results" / "seastates")
    a = p.parse_args(argv)
    print("\n".join(header("python benchmarks/sea_cost.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           commit(), "printed by: benchmarks/sea_cost.py",
                           "each sweep's CPU as its run files recorded it when they ran")))
    for folder in sorted(d for d in a.results.iterdir() if (d / "runs").is_dir()):
        runs = []
        for path in sorted((folder / "runs").glob("*.h5")):
            with h5py.File(path, "r") as f:
                if not f.attrs.get("complete", False):
                    continue
                runs.append((float(f.attrs["cpu_time_s"]), float(recorded_time(f)[-1]), int(f.attrs.get("vof_substeps", 0)),
                             str(f.attrs["input_tank_model"]), list(f.attrs.get("input_vof_cells", [])),
                             float(f.attrs["input_fill"])))
        if not runs:
            continue
        cpu = sum(r[0] for r in runs)
        sim = sum(r[1] for r in runs)
        per_3h = cpu / sim * 10800.0
        sub = sum(r[2] for r in runs)
        grid = f", {runs[0][4][0]} x {runs[0][4][1]} cells" if runs[0][4] else ""
        line = (f"{folder.name}: {len(runs)} realisations of {sim / len(runs):.0f} s ({runs[0][3]} tanks{grid} at "
                f"{100 * runs[0][5]:.0f} %), "
                f"{sim:.0f} s simulated in "
                f"{cpu:.0f} CPU-s: {cpu / len(runs):.0f} CPU-s each, {sim / cpu:.1f} s simulated per CPU-s; "
                f"10 x 3 h would take {10 * per_3h:.0f} CPU-s, {10 * per_3h / 2 / 60:.1f} min on 2 cores")
        if sub:
            line += f"; {sub / sim:.1f} VOF sub-steps per simulated s (both sections), {cpu / sub * 1e3:.3f} ms of CPU each"
        if runs[0][3] == "vof":
            line += f" (target {TARGET_MIN:.0f} min: {'met' if 10 * per_3h / 2 / 60 <= TARGET_MIN else 'not met'})"
        print(line)


if __name__ == "__main__":
    main()
