"""The flagship sweep (issue 5): the FPSO's roll RAO in beam seas with VOF tank sections at the
production grid, 3 fillings x 30 frequencies, on --jobs processes, and where its time goes.

    python benchmarks/flagship_sweep.py [--jobs 2] [--cells 190 130] [--out results/flagship]
                                        [--limit N] [--part K/N] [--report]

One result file per run under OUT/runs (hybrid.sweep): a rerun reads finished runs back, so the
sweep can be stopped and resumed across sessions. The runs are ordered so that any first part of
the sweep spans the frequency range of every filling. Prints, from the runs' own records, each
run's simulated and wall time, then the totals: the wall time of the finished runs on --jobs
processes (sum / jobs) and, while runs are left, the whole sweep's at the finished runs' mean.
--part K/N: only every N-th run from the K-th (0-based), so that N invocations (on one machine or
on several sharing OUT) split the sweep between them. --report: only the figures of the runs on
disk, nothing run.
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from hybrid.sweep import RunSpec, SweepError, done, run_sweep

ROOT = Path(__file__).parents[1]
FILLS = (0.18, 0.37, 0.56)
OMEGAS = np.round(np.linspace(0.30, 1.17, 30), 4)        # rad/s, 0.03 apart
MAX_DURATION = 800.0                                      # s, as `hybrid compare`'s VOF runs


def specs_in_order(cells):
    """Every third frequency of every filling first, then the next third, then the last."""
    out = []
    for start in range(3):
        for fill in FILLS:
            out += [RunSpec(float(w), "vof", fill, 90.0, None, vof_cells=tuple(cells), max_duration=MAX_DURATION)
                    for w in OMEGAS[start::3]]
    return out


def report(specs, run_dir, jobs):
    rows = [(s, done(run_dir, s)) for s in specs]
    fin = [(s, r) for s, r in rows if r is not None]
    print(f"{'fill':>5s} {'omega':>6s} {'simulated (s)':>13s} {'wall (s)':>9s} {'s/sim-s':>8s} {'settled':>8s} "
          f"{'roll (deg/m)':>12s}")
    for s, r in sorted(fin, key=lambda x: (x[0].fill, x[0].omega)):
        roll = np.degrees(abs(complex(r["rao_real"][3], r["rao_imag"][3])))
        print(f"{100 * s.fill:4.0f}% {s.omega:6.3f} {r['duration_s']:13.0f} {r['wall_time_s']:9.1f} "
              f"{r['wall_time_s'] / r['duration_s']:8.3f} {str(r['settled']):>8s} {roll:12.3f}")
    if not fin:
        print("no finished runs")
        return
    wall = sum(r["wall_time_s"] for _, r in fin)
    sim = sum(r["duration_s"] for _, r in fin)
    print(f"\n{len(fin)} of {len(specs)} runs finished: {sim:.0f} s simulated in {wall:.0f} s of run wall time "
          f"({wall / sim:.3f} s per simulated s, {wall / len(fin):.0f} s a run); on {jobs} processes "
          f"{wall / jobs / 3600:.2f} h")
    if len(fin) < len(specs):
        whole = wall / len(fin) * len(specs) / jobs
        print(f"the whole sweep at the finished runs' mean: {whole / 3600:.1f} h on {jobs} processes "
              f"({whole / 600:.0f}x the 10-minute target)")
    else:
        print(f"the whole sweep: {wall / jobs / 3600:.2f} h on {jobs} processes ({wall / jobs / 600:.1f}x the "
              f"10-minute target)")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--case", default=str(ROOT / "cases" / "fpso.toml"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--cells", type=int, nargs=2, default=(190, 130))
    p.add_argument("--out", default=str(ROOT / "results" / "flagship"))
    p.add_argument("--limit", type=int, default=None, help="run at most this many of the unfinished runs")
    p.add_argument("--part", default="0/1", help="K/N: run only the runs K, K + N, K + 2N, ... (0-based)")
    p.add_argument("--report", action="store_true", help="only report the runs on disk")
    a = p.parse_args()
    if a.jobs < 1:
        raise SystemExit("--jobs must be at least 1")
    try:
        part, parts = (int(x) for x in a.part.split("/"))
        assert 0 <= part < parts
    except (ValueError, AssertionError):
        raise SystemExit(f"--part must be K/N with 0 <= K < N (got {a.part!r})")
    specs = specs_in_order(a.cells)
    run_dir = Path(a.out) / "runs"
    if not a.report:
        todo = [s for s in specs[part::parts] if done(run_dir, s) is None]
        if a.limit is not None:
            todo = todo[:a.limit]
        t0 = time.perf_counter()
        try:
            run_sweep(a.case, todo, a.out, jobs=a.jobs, desc="flagship sweep")
        except SweepError as e:            # the finished runs are still worth reporting
            print(e)
        print(f"this invocation: {len(todo)} runs in {time.perf_counter() - t0:.0f} s wall on {a.jobs} processes")
    report(specs, run_dir, a.jobs)
    meta = Path(a.out) / "sweep.json"
    meta.write_text(json.dumps({"cells": list(a.cells), "fills": FILLS, "omegas": OMEGAS.tolist(),
                                "max_duration_s": MAX_DURATION}))


if __name__ == "__main__":
    main()
