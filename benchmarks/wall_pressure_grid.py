"""The FPSO's wall pressures at 18 % near the coupled roll resonance, on three VOF grids.

Beam seas, 1 m waves at 0.58 rad/s (the TD VOF roll peak at 18 % is at 0.585 rad/s, docs/
validation.md), both tanks as VOF sections on 48 x 34, 96 x 68 and 192 x 136 cells, each run
started on the linear periodic solution and extended until its roll settles (hybrid.timedomain.runs). Per
probe of cases/fpso.toml (the port wall's foot p1, 3 m up p2, the still level p3, 11.93 m p4): the
largest sub-step pressure over the last 5 periods, the mean of those 5 periods' crests, and the
Richardson estimate of the crest with its uncertainty (hybrid.analysis.grid_convergence). A finished grid
is read back from OUT when the case and the parameters are the same (its provenance key).

    python benchmarks/wall_pressure_grid.py [--out results/wall_pressure] [--grids 48 96 192]
"""
from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "fpso.toml"
OMEGA, FILL, PERIODS = 0.58, 0.18, 5


def one_grid(n, out):
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.studies.provenance import for_run
    from hybrid.timedomain.runs import run_regular

    cells = (n, round(n * 34 / 48))
    params = {"omega": OMEGA, "fill": FILL, "cells": list(cells), "start": "periodic", "periods": PERIODS}
    prov = for_run(CASE, params)
    path = Path(out) / f"wall_pressure_{cells[0]}x{cells[1]}_{prov.key}.json"
    if path.exists():
        return json.loads(path.read_text())
    setup = Setup.build(load_case(CASE), FILL, "vof", vof_cells=cells)
    c0 = time.process_time()
    res = run_regular(setup, OMEGA, start="periodic")
    cpu = time.process_time() - c0
    period = 2 * math.pi / OMEGA
    stats = {}
    for name, (t, value, peak) in res.pressures.items():
        crests = [float(peak[(t > t[-1] - (k + 1) * period) & (t <= t[-1] - k * period)].max()) for k in range(PERIODS)]
        stats[name] = {"max_Pa": max(crests), "mean_crest_Pa": float(np.mean(crests)),
                       "crest_spread_Pa": float(np.ptp(crests))}
    d = {"cells": list(cells), "cpu_s": cpu, "settled": bool(res.settled), "duration_s": res.duration,
         "roll_deg_per_m": float(abs(res.rao[3]) * 180 / math.pi), "substeps": res.cost.get("vof_substeps"),
         "probes": stats, "provenance": prov.to_json()}
    Path(out).mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(d, indent=1))
    return d


def main():
    from hybrid.analysis.grid_convergence import richardson

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "results" / "wall_pressure"))
    ap.add_argument("--grids", type=int, nargs="+", default=[48, 96, 192])
    args = ap.parse_args()
    runs = [one_grid(n, args.out) for n in args.grids]
    probes = ["aft_p1", "aft_p2", "aft_p3", "aft_p4", "fore_p1", "fore_p3"]
    print(f"FPSO, 18 %, beam seas, 1 m at {OMEGA} rad/s: the largest wall pressure (kPa) over the last {PERIODS} "
          "periods, and the mean of their crests")
    print("| grid | cell (m) | settled | roll (deg/m) | CPU (s) | " + " | ".join(probes) + " |")
    print("|---|---:|---|---:|---:|" + "---:|" * len(probes))
    for r in runs:
        nx, ny = r["cells"]
        cols = [f"{r['probes'][p]['max_Pa'] / 1e3:.2f} ({r['probes'][p]['mean_crest_Pa'] / 1e3:.2f})" for p in probes]
        print(f"| {nx} x {ny} | {46.92 / nx:.2f} | {r['settled']} | {r['roll_deg_per_m']:.3f} | {r['cpu_s']:.0f} | "
              + " | ".join(cols) + " |")
    if len(runs) == 3:
        print("\nRichardson on the mean crest (coarse, medium, fine -> grid-converged estimate +- GCI; kPa):")
        for p in probes:
            f, m, c = (r["probes"][p]["mean_crest_Pa"] / 1e3 for r in runs[::-1])
            est = richardson(f, m, c)
            if not est.determined:
                print(f"  {p}: {c:.2f}, {m:.2f}, {f:.2f} -> not determined (observed order {est.order:.2f}): refine")
                continue
            print(f"  {p}: {c:.2f}, {m:.2f}, {f:.2f} -> {est.extrapolated:.2f} +- {est.uncertainty:.2f} "
                  f"({est.kind}, observed order {est.order:.2f}); finest grid "
                  f"{100 * (f - est.extrapolated) / est.extrapolated:+.1f} % from it")


if __name__ == "__main__":
    main()
