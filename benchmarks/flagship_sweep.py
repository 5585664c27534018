"""The flagship sweep (issue 5): the FPSO's roll RAO in beam seas with VOF tank sections at the
case's grid (`vof_cells`, the default the grid study chose; --cells for another), 3 fillings x
30 frequencies, each run started on the frequency-domain solution (--start rest: from rest), on
--jobs processes, and where its time goes.

    python benchmarks/flagship_sweep.py [--jobs 2] [--cells N0 N1] [--out results/flagship]
                                        [--limit N] [--part K/N] [--report] [--multisine]
                                        [--plot PNG] [--start rest|periodic]

One result file per run under OUT/runs (hybrid.studies.sweep): a rerun reads finished runs back, so the
sweep can be stopped and resumed across sessions. The runs are ordered so that any first part of
the sweep spans the frequency range of every filling. Prints, from the runs' own records, each
run's simulated, wall and CPU time, its VOF sub-steps and where its wall time went (tanks, ship
with the radiation memory, recording), then the totals: the CPU time of the finished runs on
--jobs processes (sum / jobs; CPU rather than wall, so that a run sharing the machine with other
work is not counted slow) and, while runs are left, the whole sweep's at the finished runs' mean.
--part K/N: only every N-th run from the K-th (0-based), so that N invocations (on one machine or
on several sharing OUT) split the sweep between them. --report: only the figures of the runs on
disk, nothing run. --multisine: instead of the 90 regular runs, one run per filling in a periodic
white-noise sea whose harmonics are the sweep's 30 frequencies (Hs 4 m: 0.26 m a component, 1 m
rms), its RAO the cross-spectral estimate over its last two periods, reported next to the
regular runs' with its coherence. --plot PNG: a figure per filling of what is on disk (regular
runs as points, open where not settled; the multisine curve; the frequency domain with frozen
liquid and with the linear tanks), nothing run.
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from hybrid.studies.sweep import MultisineSpec, RunSpec, SweepError, done, run_sweep

ROOT = Path(__file__).parents[1]
FILLS = (0.18, 0.37, 0.56)
OMEGAS = np.round(np.linspace(0.30, 1.17, 30), 4)        # rad/s, 0.03 apart
MAX_DURATION = None        # as `hybrid rao` and `compare`: each run's own limit (hybrid.timedomain.runs.duration_limits)
MS_PERIOD = 2 * np.pi / 0.03                              # s: harmonics 0.03 rad/s apart, on OMEGAS
MS_BAND = (0.285, 1.185)                                  # rad/s: the harmonics 0.30 ... 1.17
MS_HS = 4.0                                               # m
MS_DURATION = 200.0 + 2 * MS_PERIOD                       # s: 200 s of start-up, two periods analysed


def specs_in_order(cells, start="rest"):
    """Every third frequency of every filling first, then the next third, then the last. start:
    of each run (rest, or periodic: on the frequency-domain solution)."""
    out = []
    for first in range(3):
        for fill in FILLS:
            out += [RunSpec(float(w), model="vof", fill=fill, vof_cells=tuple(cells), max_duration=MAX_DURATION,
                            start=start) for w in OMEGAS[first::3]]
    return out


def _roll_deg(r):
    """A regular run's roll RAO amplitude, deg/m, from its record."""
    return np.degrees(abs(r.rao[3]))


def multisine_specs(cells):
    return [MultisineSpec(MS_HS, float(MS_PERIOD), MS_BAND, float(MS_DURATION), model="vof", fill=fill,
                          vof_cells=tuple(cells))
            for fill in FILLS]


def report_multisine(ms_specs, specs, run_dir, jobs, case_path):
    """Each filling's one-run roll RAO at the sweep's frequencies, next to the regular runs' there."""
    regular = {(s.fill, s.omega): done(run_dir, s, case_path) for s in specs}
    cpus = []
    for ms in ms_specs:
        r = done(run_dir, ms, case_path)
        if r is None:
            print(f"multisine {100 * ms.fill:.0f} %: not run")
            continue
        cpu, parts, sub = _cost(r)
        cpus.append(cpu)
        print(f"\nmultisine {100 * ms.fill:.0f} %: {r.duration:.0f} s simulated, {cpu:.0f} s CPU "
              f"({cpu / r.duration:.3f} s per simulated s, {sub:,} VOF sub-steps)")
        w = r.omega
        h = r.rao[:, 3]
        coh = r.coherence[:, 3]
        print(f"{'omega':>6s} {'multisine (deg/m)':>17s} {'coherence':>9s} {'regular 1 m (deg/m)':>19s}")
        for om in OMEGAS:
            k = int(np.argmin(abs(w - om)))
            reg = regular.get((ms.fill, float(om)))
            reg_s = f"{_roll_deg(reg):19.3f}" if reg else f"{'-':>19s}"
            print(f"{om:6.3f} {np.degrees(abs(h[k])):17.3f} {coh[k]:9.3f} {reg_s}")
    if cpus:
        print(f"\nmultisine: {len(cpus)} runs, {sum(cpus):.0f} s CPU; on {jobs} processes at least "
              f"{max(sum(cpus) / jobs, max(cpus)) / 60:.1f} min")


def plot(png, case_path, ms_specs, specs, run_dir, cells):
    from hybrid.figures.plots import plt
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup, frequency_domain

    case = load_case(case_path)
    fine = np.linspace(0.28, 1.19, 183)
    fig, axes = plt.subplots(1, len(FILLS), figsize=(4.4 * len(FILLS), 3.9), sharey=True)
    for ax, fill in zip(axes, FILLS):
        for model, label, style in (("rigid", "FD frozen", "0.6"), ("linear", "FD linear (zeta 0.05)", "k")):
            rao = frequency_domain(Setup.build(case, fill=fill, model=model), fine)
            ax.plot(fine, np.degrees(abs(rao[:, 3])), color=style, lw=0.9, label=label)
        ms = next(m for m in ms_specs if m.fill == fill)
        r = done(run_dir, ms, case_path)
        if r is not None:
            w, rao, _ = ms.curve(r)
            ax.plot(w, np.degrees(abs(rao[:, 3])), "C1.-", ms=4, lw=1.2, label=f"TD VOF multisine, Hs {ms.hs:g} m")
        pts = [(s.omega, done(run_dir, s, case_path)) for s in specs if s.fill == fill]
        pts = sorted((w, r) for w, r in pts if r is not None)
        for settled, face in ((True, "C0"), (False, "none")):
            sel = [(w, r) for w, r in pts if bool(r.settled) == settled]
            if sel:
                ax.plot([w for w, _ in sel], [_roll_deg(r) for _, r in sel],
                        "o", mfc=face, mec="C0", ms=5,
                        label="TD VOF, 1 m regular" + ("" if settled else ", not settled in 800 s"))
        ax.set_title(f"filling {100 * fill:.0f} %: {len(pts)} of {len(OMEGAS)} regular runs", fontsize=10)
        ax.set_xlabel("omega (rad/s)")
        ax.grid(alpha=0.3)
        ax.set_ylim(bottom=0)
    axes[0].set_ylabel("roll RAO (deg/m), beam seas")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"FPSO, VOF sections {cells[0]} x {cells[1]} (benchmarks/flagship_sweep.py)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(png)


def _children_cpu():
    """CPU seconds of this process and of its finished child processes (the sweep's workers)."""
    import resource

    own, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _cost(r):
    """A run's cost from its record: CPU seconds (wall where the record predates them) and the parts."""
    cpu = r.cpu_time
    c = r.cost or {}
    parts = {k: c.get(f"time_{k}_s") for k in ("tanks", "ship", "record")}
    return cpu, parts, c.get("vof_substeps")


def report(specs, run_dir, jobs, case_path):
    rows = [(s, done(run_dir, s, case_path)) for s in specs]
    fin = [(s, r) for s, r in rows if r is not None]
    print(f"{'fill':>5s} {'omega':>6s} {'simulated (s)':>13s} {'wall (s)':>9s} {'cpu (s)':>8s} {'s/sim-s':>8s} "
          f"{'sub-steps':>9s} {'ms/sub':>7s} {'tanks %':>7s} {'ship %':>7s} {'settled':>8s} {'roll (deg/m)':>12s}")
    for s, r in sorted(fin, key=lambda x: (x[0].fill, x[0].omega)):
        roll = _roll_deg(r)
        cpu, parts, sub = _cost(r)
        wall = r.wall_time
        share = (lambda k: f"{100 * parts[k] / wall:7.1f}" if parts[k] is not None else f"{'-':>7s}")
        # the tanks' share of the wall time, applied to the CPU time: a sub-step's cost on its own core
        per_sub = f"{1e3 * cpu * parts['tanks'] / wall / sub:7.2f}" if sub else f"{'-':>7s}"
        print(f"{100 * s.fill:4.0f}% {s.omega:6.3f} {r.duration:13.0f} {wall:9.1f} {cpu:8.1f} "
              f"{cpu / r.duration:8.3f} {sub or '-':>9} {per_sub} {share('tanks')} {share('ship')} "
              f"{str(r.settled):>8s} {roll:12.3f}")
    if not fin:
        print("no finished runs")
        return
    cpu = sum(_cost(r)[0] for _, r in fin)
    sim = sum(r.duration for _, r in fin)
    unsettled = sum(not r.settled for _, r in fin)
    print(f"\n{len(fin)} of {len(specs)} runs finished: {sim:.0f} s simulated in {cpu:.0f} s of run CPU time "
          f"({cpu / sim:.3f} s per simulated s, {cpu / len(fin):.0f} s a run); on {jobs} processes "
          f"{cpu / jobs / 3600:.2f} h; {unsettled} runs without their answer by their limit "
          "(hybrid.timedomain.runs.duration_limits)")
    timed = [r for _, r in fin if (r.cost or {}).get("time_tanks_s") is not None]
    if timed:
        wall = sum(r.wall_time for r in timed)
        parts = {k: sum(r.cost[f"time_{k}_s"] for r in timed) for k in ("tanks", "ship", "record")}
        sub = sum(r.cost.get("vof_substeps", 0) for r in timed)
        rest = wall - sum(parts.values())
        tank_cpu = sum(r.cpu_time * r.cost["time_tanks_s"] / r.wall_time for r in timed)
        print(f"where the wall time of the {len(timed)} timed runs went ({wall:.0f} s): VOF tanks "
              f"{100 * parts['tanks'] / wall:.1f} % ({sub:,} sub-steps, {1e3 * tank_cpu / sub:.2f} ms of CPU each), "
              f"ship (wave force, Cummins steps, radiation memory) {100 * parts['ship'] / wall:.1f} %, "
              f"recording {100 * parts['record'] / wall:.1f} %, loop {100 * rest / wall:.1f} %")
    by_fill = {}
    for s, r in fin:
        by_fill.setdefault(s.fill, []).append(_cost(r)[0])
    print("CPU time by filling: " + ", ".join(f"{100 * f:.0f} %: {len(v)} runs, {sum(v):.0f} s"
                                             for f, v in sorted(by_fill.items())))
    if len(fin) < len(specs):
        whole = cpu / len(fin) * len(specs) / jobs
        print(f"the whole sweep at the finished runs' mean: {whole / 3600:.1f} h on {jobs} processes "
              f"({whole / 600:.0f}x the 10-minute target)")
    else:
        print(f"the whole sweep: {cpu / jobs / 3600:.2f} h on {jobs} processes ({cpu / jobs / 600:.1f}x the "
              f"10-minute target)")


def report_converged(specs, run_dir, case_path):
    """The sweep's roll at the grid study's points against their grid-converged estimates
    (cases/<case>.grid_study.json, benchmarks/grid_convergence.py --summary)."""
    from hybrid.analysis.grid_convergence import load_study, point_error
    from hybrid.input.case import load_case

    case = load_case(case_path)
    study = load_study(case.grid_study_path)
    if study is None:
        print(f"\nno grid study at {case.grid_study_path}: run benchmarks/grid_convergence.py --summary")
        return
    runs = {(s.fill, round(s.omega, 4)): done(run_dir, s, case_path) for s in specs}
    print(f"\nagainst the grid-converged roll ({case.grid_study_path.name}; peaks within "
          f"{100 * study['peak_tolerance']:.0f} %, troughs within {study['trough_tolerance_deg_per_m']:g} deg/m):")
    worst = {"peak": 0.0, "trough": 0.0}
    missing = 0
    for pt in study["points"]:
        r = runs.get((pt["fill"], round(pt["omega_rad_s"], 4)))
        est = pt["converged_deg_per_m"]
        if r is None or est is None:
            missing += 1
            continue
        v = _roll_deg(r)
        err = point_error(pt["kind"], v, est)
        text = f"{v - est:+.3f} deg/m" if pt["kind"] == "trough" else f"{100 * (v - est) / est:+.1f} %"
        if pt["kind"] in worst:
            worst[pt["kind"]] = max(worst[pt["kind"]], err)
        print(f"{100 * pt['fill']:3.0f} % {pt['omega_rad_s']:5.2f} rad/s {pt['kind']:8s}: {v:.3f} deg/m"
              f"{'' if r.settled else ' (not settled)'} against {est:.3f} +- {pt['uncertainty_deg_per_m']:.3f}: {text}")
    ok = worst["peak"] <= study["peak_tolerance"] and worst["trough"] <= study["trough_tolerance_deg_per_m"]
    print(f"largest error: peaks {100 * worst['peak']:.1f} %, troughs {worst['trough']:.3f} deg/m: "
          f"{'within' if ok else 'NOT within'} the tolerances" + (f" ({missing} points without a run or an "
                                                                 f"estimate)" if missing else ""))


def report_against(specs, run_dir, other_dir, other_start, case_path):
    """The runs on disk against another sweep's (e.g. started from rest against on the frequency-domain
    solution): simulated seconds and CPU of each, and the roll difference in % of the filling's peak,
    over the runs that settled in both."""
    other = specs_in_order(specs[0].vof_cells, other_start)
    by_key = {(s.fill, s.omega): done(other_dir, s, case_path) for s in other}
    print(f"\nagainst {other_dir.parent} (start {other_start}):")
    for fill in FILLS:
        pairs = [(s, done(run_dir, s, case_path), by_key.get((s.fill, s.omega))) for s in specs if s.fill == fill]
        pairs = [(s, a, b) for s, a, b in pairs if a is not None and b is not None]
        if not pairs:
            continue
        for s, a, b in pairs:
            print(f"{100 * fill:3.0f} % {s.omega:5.2f} rad/s: {a.duration:4.0f} s simulated against "
                  f"{b.duration:4.0f} s, roll {_roll_deg(a):.3f} against {_roll_deg(b):.3f} deg/m"
                  f"{'' if a.settled else ' (not settled)'}{'' if b.settled else ' (other not settled)'}")
        peak = max(_roll_deg(b) for _, _, b in pairs)
        both = [(s, a, b) for s, a, b in pairs if a.settled and b.settled]
        diffs = [abs(_roll_deg(a) - _roll_deg(b)) / peak for _, a, b in both]
        worst = max(zip(diffs, [s.omega for s, _, _ in both]), default=(float("nan"), float("nan")))
        sim = [sum(p[i].duration for p in pairs) for i in (1, 2)]
        cpu = [sum(_cost(p[i])[0] for p in pairs) for i in (1, 2)]
        unset = [sum(not p[i].settled for p in pairs) for i in (1, 2)]
        print(f"{100 * fill:3.0f} %: {len(pairs)} runs; simulated {sim[0]:.0f} s against {sim[1]:.0f} s, CPU "
              f"{cpu[0]:.0f} s against {cpu[1]:.0f} s, not settled {unset[0]} against {unset[1]}; roll where both "
              f"settled ({len(both)}): largest difference {100 * worst[0]:.2f} % of the peak ({worst[1]:.2f} rad/s), "
              f"mean {100 * np.mean(diffs) if diffs else float('nan'):.2f} %")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--case", default=str(ROOT / "cases" / "fpso.toml"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--cells", type=int, nargs=2, help="VOF section grid (default: the case's vof_cells)")
    p.add_argument("--out", default=str(ROOT / "results" / "flagship"))
    p.add_argument("--limit", type=int, default=None, help="run at most this many of the unfinished runs")
    p.add_argument("--part", default="0/1", help="K/N: run only the runs K, K + N, K + 2N, ... (0-based)")
    p.add_argument("--report", action="store_true", help="only report the runs on disk")
    p.add_argument("--multisine", action="store_true", help="one periodic white-noise run per filling instead")
    p.add_argument("--plot", help="write this PNG of the runs on disk, nothing run")
    p.add_argument("--start", choices=("rest", "periodic"), default="periodic",
                   help="regular runs from rest, or on the frequency-domain solution")
    p.add_argument("--against", nargs=2, metavar=("OUT", "START"),
                   help="also compare the runs with another sweep's folder and start (rest | periodic)")
    a = p.parse_args()
    if a.jobs < 1:
        raise SystemExit("--jobs must be at least 1")
    try:
        part, parts = (int(x) for x in a.part.split("/"))
        assert 0 <= part < parts
    except (ValueError, AssertionError):
        raise SystemExit(f"--part must be K/N with 0 <= K < N (got {a.part!r})")
    if a.cells is None:
        from hybrid.input.case import load_case
        a.cells = tuple(load_case(a.case).tank_model.vof_cells)
    specs = specs_in_order(a.cells, a.start)
    ms_specs = multisine_specs(a.cells)
    run_dir = Path(a.out) / "runs"
    if a.plot:
        return plot(a.plot, a.case, ms_specs, specs, run_dir, a.cells)
    if not a.report:
        todo = [s for s in (ms_specs if a.multisine else specs)[part::parts] if done(run_dir, s, a.case) is None]
        if a.limit is not None:
            todo = todo[:a.limit]
        t0 = time.perf_counter()
        c0 = _children_cpu()
        try:
            run_sweep(a.case, todo, a.out, jobs=a.jobs, desc="flagship sweep")
        except SweepError as e:            # the finished runs are still worth reporting
            print(e)
        print(f"this invocation: {len(todo)} runs, {time.perf_counter() - t0:.0f} s wall on {a.jobs} processes, "
              f"{_children_cpu() - c0:.0f} s CPU (this process and its workers)")
    report(specs, run_dir, a.jobs, a.case)
    report_converged(specs, run_dir, a.case)
    if a.against:
        report_against(specs, run_dir, Path(a.against[0]) / "runs", a.against[1], a.case)
    report_multisine(ms_specs, specs, run_dir, a.jobs, a.case)
    meta = Path(a.out) / "sweep.json"
    meta.write_text(json.dumps({"cells": list(a.cells), "fills": FILLS, "omegas": OMEGAS.tolist(),
                                "max_duration_s": MAX_DURATION}))


if __name__ == "__main__":
    main()
