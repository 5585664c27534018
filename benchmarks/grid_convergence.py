"""Grid convergence of the FPSO's VOF roll RAO (issue 14): which grid is converged, and how far
each grid is from the grid-converged value.

    python benchmarks/grid_convergence.py [--jobs 2] [--grids 24x17 48x34 96x68 192x136]
                                          [--out results/grid] [--report] [--md FILE] [--plot PNG]
                                          [--summary [JSON]] [--only FILL:OMEGA ...] [--held-only]
    python benchmarks/grid_convergence.py --from-summary cases/fpso.grid_study.json [--summary] [--plot PNG]

Two parts, on grids each twice as fine as the last:
  coupled: the roll RAO in 1 m beam waves with both tanks as VOF sections, at each filling on the
    sweep frequencies nearest the peaks and the trough of the production-grid curve and one
    between (benchmarks/flagship_sweep.py's frequencies; runs start on the frequency-domain
    solution and go on until settled, at most 800 s); one result file per run under OUT/runs,
    resumable (hybrid.studies.sweep);
  forced: one section (the aft tank) driven by the ship's frequency-domain motion at 18 %,
    0.57 rad/s, without coupling: the roll moment and sway force on the ship and the port wall's
    elevation, which separates the tank's grid error from the coupling's.
For every quantity, the three finest grids give the observed order, Richardson's estimate of the
grid-converged value and its uncertainty (hybrid.analysis.grid_convergence: the GCI; a range where the
sequence oscillates; nothing where the order is out of range). Where 192 x 136 left the 18 %
reference undetermined, the held runs go on to 384 x 272 (REFINED). The default grid then
follows: the coarsest whose error plus the estimate's uncertainty plus an unsettled run's band is
within 2 % at every peak and between point and within 0.02 deg/m at every trough.
--from-summary judges a stored study's values by today's rule without running anything (a grid
it lacks is read from OUT's runs). --md writes the tables as markdown (docs/validation.md takes them in);
--summary writes the points, the estimates and the chosen grid as JSON (default: next to the
case, cases/fpso.grid_study.json, which `hybrid compare` and the flagship sweep read to say how
far their grid is from the converged roll).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from flagship_sweep import MAX_DURATION, _roll_deg  # noqa: E402

from hybrid.analysis.grid_convergence import coarsest_qualifying, grid_errors, margin, richardson  # noqa: E402
from hybrid.analysis.settling import GRID_PEAK_REL, GRID_TROUGH_DEG_PER_M  # noqa: E402
from hybrid.studies.sweep import RunSpec, SweepError, done, run_sweep  # noqa: E402

ROOT = Path(__file__).parents[1]
# per filling: (rad/s, what the production-grid curve has there); the sweep's frequencies nearest
# its peaks and troughs (190 x 130: 18 % peaks 0.379, 0.594, trough 0.434; 37 % peaks 0.431,
# 0.725, trough 0.603; 56 % peaks 0.444, 0.821, trough 0.671) and one between
POINTS = {0.18: ((0.39, "peak"), (0.45, "trough"), (0.51, "between"), (0.60, "peak")),
          0.37: ((0.42, "peak"), (0.51, "between"), (0.60, "trough"), (0.72, "peak")),
          0.56: ((0.45, "peak"), (0.54, "between"), (0.66, "trough"), (0.81, "peak"))}
HELD_SUBSTEP = 0.025            # s: the reference runs' sub-step cap (a quarter of the coupling step)
TIME_CHECK = (((0.56, 0.81), (0.18, 0.60)), (96, 68), (None, 0.05, 0.025, 0.0125))   # points, grid, caps (s)
PEAK_TOL = GRID_PEAK_REL        # of the converged estimate (hybrid.analysis.settling: twice a run's own tolerance)
TROUGH_TOL = GRID_TROUGH_DEG_PER_M   # deg/m
FORCED = (0.18, 0.57, 30)       # filling, rad/s, periods
# where the three grids up to 192 x 136 did not give an estimate (18 %: observed orders 0.44 and
# out of range; 37 %, 0.72 rad/s: 0.30 on the study run again at 6f0f0ab), the reference runs go
# one grid further (held sub-step: a refinement in space)
REFINED = {(0.18, 0.51): (384, 272), (0.18, 0.60): (384, 272), (0.37, 0.72): (384, 272)}


def grid(s):
    n0, n1 = (int(v) for v in s.lower().split("x"))
    return n0, n1


def point(s):
    fill, omega = (float(v) for v in s.split(":"))
    if not any(fill == f and any(omega == w for w, _ in pts) for f, pts in POINTS.items()):
        known = ", ".join(f"{f}:{w}" for f, pts in POINTS.items() for w, _ in pts)
        raise argparse.ArgumentTypeError(f"{s} is not a point of the study ({known})")
    return fill, omega


def coupled_spec(omega, fill, cells, max_substep=None):
    return RunSpec(omega, model="vof", fill=fill, vof_cells=tuple(cells), max_duration=MAX_DURATION, start="periodic",
                   vof_max_substep=max_substep)


def coupled_specs(grids, max_substep=None):
    return [coupled_spec(w, fill, g, max_substep) for g in grids for fill, pts in POINTS.items() for w, _ in pts]


def refined_specs():
    """The reference runs one grid finer where REFINED says."""
    return [coupled_spec(w, fill, g, HELD_SUBSTEP) for (fill, w), g in REFINED.items()]


def study_grids(grids, max_substep):
    """The grids of the table: the study's, and for the reference runs the REFINED ones too."""
    extra = sorted({g for g in REFINED.values() if g not in grids}) if max_substep == HELD_SUBSTEP else []
    return list(grids) + extra


def time_check_specs():
    pts, cells, caps = TIME_CHECK
    return [coupled_spec(w, fill, cells, cap) for fill, w in pts for cap in caps]


def all_specs(grids, only=None, held_only=False):
    """Every coupled run of the study: each grid as the runs go by default (the sub-step set by the
    CFL and body-force limits alone), each grid with the sub-step held to HELD_SUBSTEP (the
    reference: a refinement in space alone), and the time-step check. only: a set of (fill,
    omega) to run, the rest left alone; held_only: the reference runs alone."""
    seen, out = set(), []
    specs = coupled_specs(grids, HELD_SUBSTEP) if held_only else (
        coupled_specs(grids) + coupled_specs(grids, HELD_SUBSTEP) + time_check_specs())
    specs += [s for s in refined_specs() if tuple(s.vof_cells) not in [tuple(g) for g in grids]]
    if only is not None:
        specs = [s for s in specs if (s.fill, s.omega) in only]
    for s in specs:
        if s not in seen:
            seen.add(s)
            out.append(s)
    return out


def forced_path(case_path, cells, out):
    """(path, provenance) of the forced run's cached result (hybrid.studies.provenance: a changed case,
    database or solver makes another file)."""
    from hybrid.studies.provenance import for_run

    prov = for_run(case_path, {"forced": FORCED, "cells": list(cells)})
    return Path(out) / f"forced_{cells[0]}x{cells[1]}_{prov.key}.json", prov


def forced_done(case_path, cells, out):
    path, _ = forced_path(case_path, cells, out)
    return json.loads(path.read_text()) if path.exists() else None


def forced_run(case_path, cells, out):
    """The aft tank's section under the ship's frequency-domain motion: harmonic amplitudes of the
    roll moment (N m), the sway force (N) and the port-wall elevation (m) over the last 5 periods,
    and their change from the 5 before. Cached as OUT/forced_<cells>_<provenance>.json."""
    path, prov = forced_path(case_path, cells, out)
    if path.exists():
        return json.loads(path.read_text())
    from hybrid.analysis.rao import harmonic_fit
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.model.ship import ShipState
    from hybrid.model.tanks import build_tanks
    from hybrid.timedomain.runs import periodic_start

    fill, omega, periods = FORCED
    case = load_case(case_path)
    setup = Setup.build(case, fill=fill, model="vof", vof_cells=cells)
    tank = build_tanks(case, fill, "vof", vof_cells=cells)[0]
    T = 2 * math.pi / omega
    dt = setup.time_step(omega)
    x, _ = periodic_start(setup, [tank], omega, case.simulation.wave_amplitude, 90.0, dt)
    n = int(round(periods * T / dt))
    rows = []
    c0 = time.process_time()
    for k in range(n):
        load = tank.advance(dt, ShipState.harmonic(omega, x, k * dt), ShipState.harmonic(omega, x, (k + 1) * dt))
        rows.append(((k + 1) * dt, load[3], load[1], tank.probes()["eta_port_m"]))
    cpu = time.process_time() - c0
    h = np.array(rows)
    t = h[:, 0]
    last = t > t[-1] - 5 * T + 1e-9
    prev = (t > t[-1] - 10 * T + 1e-9) & ~last
    res = {"cells": list(cells), "fill": fill, "omega_rad_s": omega, "duration_s": float(t[-1]), "cpu_s": cpu,
           "substeps": tank.substeps, "provenance": prov.to_json()}
    for j, name in ((1, "roll_moment_Nm"), (2, "sway_force_N"), (3, "eta_port_m")):
        a, b = abs(harmonic_fit(t[last], h[last, j], omega)), abs(harmonic_fit(t[prev], h[prev, j], omega))
        res[name], res[name + "_change"] = float(a), float(abs(a - b) / a)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(res))
    return res


def study(values, grids, tol):
    """Richardson on the three finest grids that have a value; None if fewer than three."""
    have = [(g, v) for g, v in zip(grids, values) if v is not None]
    if len(have) < 3:
        return None
    (_, f), (_, m), (_, c) = have[-1], have[-2], have[-3]
    return richardson(f, m, c, 2.0, floor=tol)


def coupled_table(grids, run_dir, case_path, max_substep=None):
    """Rows (fill, omega, kind, per-grid roll deg/m, settled flags and bands, Richardson) of what is
    on disk (summary_table with nothing stored)."""
    return summary_table({"points": []}, grids, "roll_deg_per_m", run_dir, case_path, max_substep)


def _band(r):
    """deg/m: how far a run without its answer may be off: its uncertainty (hybrid.analysis.settling), or for
    a record made before runs kept one, its last window change times its roll (the whole roll where
    the run was too short to judge); 0 for a run with its answer."""
    if r.settled:
        return 0.0
    if math.isfinite(r.uncertainty[3]):
        return math.degrees(float(r.uncertainty[3]))
    v = float(_roll_deg(r))
    return v * (r.change if math.isfinite(r.change) else 1.0)


def summary_table(stored, grids, key, run_dir=None, case_path=None, max_substep=None):
    """Rows as coupled_table's from a stored summary's values (key: "roll_deg_per_m" or
    "roll_held_deg_per_m"), a grid it lacks read from run_dir where it is there. The summary keeps
    no window change, so an unsettled run's band is unknown there: counted as 0 (the table marks
    such runs with *, and the study run again counts it); nor the held runs' settled flags."""
    by = {(pt["fill"], pt["omega_rad_s"]): pt for pt in stored["points"]}
    rows = []
    for fill, pts in POINTS.items():
        for w, kind in pts:
            pt = by.get((fill, w), {})
            vals, settled, bands = [], [], []
            for g in grids:
                name = f"{g[0]}x{g[1]}"
                # the summary stores the settled flags of the default runs only
                v = pt.get(key, {}).get(name)
                ok = pt.get("settled", {}).get(name) if key == "roll_deg_per_m" else True
                b = 0.0
                if v is None and run_dir is not None:
                    r = done(run_dir, coupled_spec(w, fill, g, max_substep), case_path)
                    if r is not None:
                        v, ok, b = float(_roll_deg(r)), bool(r.settled), _band(r)
                vals.append(v)
                settled.append(ok if v is not None else None)
                bands.append(b)
            floor = 0.01 * max((v for v in vals if v is not None), default=0.0)
            rows.append((fill, w, kind, vals, settled, bands, study(vals, grids, floor)))
    return rows


def default_grid(rows, grids):
    """The coarsest grid that qualifies at every point, peaks, troughs and between
    (hybrid.analysis.grid_convergence.qualifies: its error, the estimate's uncertainty and an unsettled
    run's band counted); None where none does or a point has no estimate."""
    return coarsest_qualifying([(kind, vals, bands, est) for _, _, kind, vals, _, bands, est in rows], grids,
                               PEAK_TOL, TROUGH_TOL)


def with_estimates(rows, ref):
    """rows with the estimates of ref (the same points, another set of runs)."""
    return [r[:6] + (e[6],) for r, e in zip(rows, ref)]


def time_check_table(run_dir, case_path):
    """Markdown: the roll at the time-check points against the sub-step cap, and the cost."""
    pts, cells, caps = TIME_CHECK
    out = ["| fill | omega (rad/s) | sub-step cap | roll (deg/m) | change from the finest cap | sub-steps per "
           "simulated s |", "|---|---|---|---:|---:|---:|"]
    for fill, w in pts:
        recs = [done(run_dir, coupled_spec(w, fill, cells, cap), case_path) for cap in caps]
        finest = recs[-1]
        for cap, r in zip(caps, recs):
            if r is None:
                continue
            v = _roll_deg(r)
            change = "-" if finest is None else f"{100 * (v - _roll_deg(finest)) / _roll_deg(finest):+.2f} %"
            label = "none (CFL, body force)" if cap is None else f"{cap:g} s"
            out.append(f"| {100 * fill:.0f} % | {w:.2f} | {label} | {v:.4f}{'' if r.settled else '*'} | {change} | "
                       f"{r.cost['vof_substeps'] / r.duration / 2:.1f} |")
    out += ["", f"Grid {cells[0]} x {cells[1]}; sub-steps per simulated second of one section (two sections "
            "per run); the coupling step is 0.1 s."]
    return "\n".join(out) + "\n"


def markdown(rows, forced, grids, chosen, costs, held=None, timing=None, held_grids=None):
    """The study as markdown. rows: the runs as they go by default, with the estimates of `held`
    (the same points with the sub-step held to HELD_SUBSTEP: their table comes first) where given."""
    out = []
    if held is not None:
        out += [f"Sub-step held to at most {HELD_SUBSTEP:g} s (a refinement in space alone: the reference):", ""]
        out += table(held, held_grids or grids)
        out += ["", "As the runs go by default (the sub-step set by the CFL and body-force limits alone, up to the "
                "0.1 s coupling step; the order and converged value are those of the held runs above):", ""]
    out += table(rows, grids)
    return finish(out, rows, forced, grids, chosen, costs, timing)


def table(rows, grids):
    names = [f"{g[0]} x {g[1]}" for g in grids]
    out = ["| fill | omega (rad/s) | where | " + " | ".join(names) + " | order | converged (+- uncertainty) | "
           + " | ".join(f"error {n} (with uncertainty, band)" for n in names) + " |",
           "|---|---|---|" + "---:|" * (2 * len(grids) + 2)]
    for fill, w, kind, vals, settled, bands, est in rows:
        cells = [("-" if v is None else f"{v:.3f}" + ("" if s else "*")) for v, s in zip(vals, settled)]
        if est is None:
            tail = ["-", "-"] + ["-"] * len(grids)
        elif not est.determined:
            tail = [f"{est.order:.2f}", "not determined"] + ["-"] * len(grids)
        else:
            order = f"{est.order:.2f}" if math.isfinite(est.order) else est.kind
            errs = []
            for v, b in zip(vals, bands):
                if v is None:
                    errs.append("-")
                elif kind == "trough":
                    errs.append(f"{v - est.extrapolated:+.3f} ({margin(kind, v, est, b):.3f}) deg/m")
                else:
                    errs.append(f"{100 * (v - est.extrapolated) / est.extrapolated:+.1f} "
                                f"({100 * margin(kind, v, est, b):.1f}) %")
            kind_note = "" if est.kind == "monotone" else f", {est.kind}"
            rel = "" if kind == "trough" else f", {100 * est.uncertainty / abs(est.extrapolated):.1f} %"
            tail = [order, f"{est.extrapolated:.3f} (+-{est.uncertainty:.3f}{rel}{kind_note})"] + errs
        out.append(f"| {100 * fill:.0f} % | {w:.2f} | {kind} | " + " | ".join(cells + tail) + " |")
    return out


def finish(out, rows, forced, grids, chosen, costs, timing):
    names = [f"{g[0]} x {g[1]}" for g in grids]
    out.append("")
    out.append("Roll RAO in deg/m, 1 m beam waves; * a run that had not settled to 1 % in 800 s (its last "
               "window; its band, the last window change times its roll, is counted in its margin). Order "
               "and converged value from the three finest grids that have the point (Richardson with the "
               "GCI, factor 1.25, where the observed order is in [0.5, 4]; oscillatory: the middle of the "
               "three grids' range +- half of it; another order: not determined, no estimate). In brackets "
               "after each error: the margin, |error| + the estimate's uncertainty + the band, which a grid "
               "must keep within 2 % (peaks, between) or 0.02 deg/m (troughs) at every point to qualify.")
    if forced:
        out += ["", "Forced motion, one section (aft tank, 18 %, the ship's frequency-domain motion at 0.57 rad/s, "
                "no coupling):", "",
                "| quantity | " + " | ".join(names) + " | order | converged (GCI) |",
                "|---|" + "---:|" * (len(grids) + 2)]
        for key, label, scale in (("roll_moment_Nm", "roll moment (MN m)", 1e-6),
                                  ("sway_force_N", "sway force (MN)", 1e-6),
                                  ("eta_port_m", "port wall elevation (m)", 1.0)):
            vals = [None if f is None else f[key] * scale for f in forced]
            est = study(vals, grids, 0.0)
            cells = ["-" if v is None else f"{v:.4g}" for v in vals]
            tail = ["-", "-"] if est is None else [
                f"{est.order:.2f}" if math.isfinite(est.order) else est.kind,
                "not determined" if not est.determined else
                f"{est.extrapolated:.4g} (+-{est.uncertainty:.2g}{'' if est.kind == 'monotone' else ', ' + est.kind})"]
            out.append(f"| {label} | " + " | ".join(cells + tail) + " |")
    if timing:
        out += ["", "Time-step check: the sub-step held to ever smaller caps at the points where the grids "
                "disagree most:", "", timing]
    out.append("")
    for label, cost in costs:
        for g, n, cpu, sim in cost:
            if n:
                out.append(f"- {g[0]} x {g[1]}{label}: {n} coupled runs, {sim:.0f} s simulated, {cpu:.0f} s of CPU "
                           f"({cpu / max(sim, 1e-9):.3f} s per simulated s)")
    out.append("")
    out.append("Default grid (the coarsest whose runs as they go by default keep their margin within 2 % at "
               "every peak and between point and within 0.02 deg/m at every trough): "
               f"{'none qualifies' if chosen is None else f'{chosen[0]} x {chosen[1]}'}")
    return "\n".join(out) + "\n"


def summary(rows, grids, chosen, md, held=None, held_grids=None):
    """The study as data: per point the roll on each grid and the converged estimate; per grid its
    largest peak and trough errors; md: the tables as markdown (docs/make_validation.py puts them
    in docs/validation.md)."""
    points = []
    for i, (fill, w, kind, vals, settled, bands, est) in enumerate(rows):
        determined = est is not None and est.determined
        points.append({"fill": fill, "omega_rad_s": w, "kind": kind,
                       "roll_deg_per_m": {f"{g[0]}x{g[1]}": v for g, v in zip(grids, vals) if v is not None},
                       "settled": {f"{g[0]}x{g[1]}": s for g, s in zip(grids, settled) if s is not None},
                       "roll_held_deg_per_m": {} if held is None else {
                           f"{g[0]}x{g[1]}": v for g, v in zip(held_grids, held[i][3]) if v is not None},
                       "converged_deg_per_m": est.extrapolated if determined else None,
                       "uncertainty_deg_per_m": est.uncertainty if determined else None,
                       "margin": {f"{g[0]}x{g[1]}": margin(kind, v, est, b) if determined else None
                                  for g, v, b in zip(grids, vals, bands) if v is not None},
                       "observed_order": None if est is None or not math.isfinite(est.order) else est.order,
                       "convergence": None if est is None else est.kind})
    errors = {}
    for g in grids:
        peak, trough = grid_errors(points, g)
        errors[f"{g[0]}x{g[1]}"] = {"peak_error": peak, "trough_error_deg_per_m": trough}
    return {"what": "roll RAO of the FPSO's VOF sections in 1 m beam waves against the grid "
                    "(benchmarks/grid_convergence.py)",
            "grids": [list(g) for g in grids], "held_substep_s": None if held is None else HELD_SUBSTEP,
            "held_grids": [list(g) for g in (held_grids or grids)],
            "peak_tolerance": PEAK_TOL, "trough_tolerance_deg_per_m": TROUGH_TOL,
            "default": None if chosen is None else list(chosen), "points": points, "errors": errors,
            "markdown": md}


def plot(png, rows, grids, held=None, held_grids=None):
    from hybrid.figures.plots import plt

    fig, axes = plt.subplots(1, len(POINTS), figsize=(4.4 * len(POINTS), 3.6))
    h = np.array([1.0 / g[0] for g in grids])
    hh_held = np.array([1.0 / g[0] for g in (held_grids or grids)])
    for ax, fill in zip(axes, POINTS):
        for i, (f, w, kind, vals, settled, _, est) in enumerate([r for r in rows if r[0] == fill]):
            pts = [(hh, v, s) for hh, v, s in zip(h, vals, settled) if v is not None]
            if not pts:
                continue
            colour = f"C{i}"
            line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", lw=1, color=colour,
                            label=f"{w:.2f} rad/s ({kind})")
            for hh, v, s in pts:
                ax.plot(hh, v, "o", ms=5, color=colour, mfc=colour if s else "none")
            if held is not None:
                hv = [(hh, v) for hh, v in zip(hh_held, held[[r[:2] for r in held].index((f, w))][3]) if v is not None]
                ax.plot([p[0] for p in hv], [p[1] for p in hv], "x--", lw=0.8, ms=5, color=colour)
            if est is not None and est.determined:
                ax.errorbar([0.0], [est.extrapolated], yerr=[est.uncertainty], fmt="s", ms=4, color=line.get_color(),
                            capsize=3)
        ax.set_xlim(left=-0.003)
        ax.set_xlabel("1 / cells across the breadth")
        ax.set_title(f"filling {100 * fill:.0f} %", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("roll RAO (deg/m)")
    fig.suptitle("FPSO VOF sections: roll RAO against the grid; circles: the sub-step as by default (open: not "
                 f"settled); crosses, dashed: held to {HELD_SUBSTEP:g} s; squares: the estimate from the held runs "
                 "and its uncertainty (hybrid.analysis.grid_convergence; none where not determined)", fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(png)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--case", default=str(ROOT / "cases" / "fpso.toml"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--grids", type=grid, nargs="+", default=[(24, 17), (48, 34), (96, 68), (192, 136)])
    p.add_argument("--out", default=str(ROOT / "results" / "grid"))
    p.add_argument("--report", action="store_true", help="only report what is on disk")
    p.add_argument("--no-forced", action="store_true", help="skip the forced-motion section")
    p.add_argument("--md", help="write the tables as markdown to this file")
    p.add_argument("--plot", help="write this PNG")
    p.add_argument("--summary", nargs="?", const="", help="write the study as JSON (default: next to the case)")
    p.add_argument("--only", type=point, nargs="+", help="run only these points, FILL:OMEGA (e.g. 0.18:0.60)")
    p.add_argument("--held-only", action="store_true", help="run only the reference (sub-step held) runs")
    p.add_argument("--from-summary", metavar="JSON",
                   help="judge the grids of a stored study (its values; a grid it lacks from --out's runs) by "
                        "today's rule, and print the tables; runs nothing")
    a = p.parse_args()
    grids = a.grids
    run_dir = Path(a.out) / "runs"
    if a.from_summary:
        stored = json.loads(Path(a.from_summary).read_text())
        held_grids = study_grids(grids, HELD_SUBSTEP)
        held = summary_table(stored, held_grids, "roll_held_deg_per_m", run_dir, a.case, HELD_SUBSTEP)
        rows = with_estimates(summary_table(stored, grids, "roll_deg_per_m"), held)
        chosen = default_grid(rows, grids)
        print(f"{a.from_summary}'s values judged by today's rule (unsettled runs' bands not stored: counted as 0; "
              f"a grid not in it read from {run_dir}):\n")
        md = markdown(rows, None, grids, chosen, [], held, None, held_grids)
        print(md)
        if a.plot:
            plot(a.plot, rows, grids, held, held_grids)
        if a.summary is not None:           # the same study, judged again: its values kept, its verdict today's
            from hybrid.input.case import load_case

            path = Path(a.summary) if a.summary else load_case(a.case).grid_study_path
            kept = ("\n\nAs the study printed itself when its runs were made (the rule before issue 25: its "
                    "estimates and default grid are superseded by the tables above; its forced-section, time-step "
                    "and cost tables stand):\n\n" + stored["markdown"]) if stored.get("markdown") else ""
            out = summary(rows, grids, chosen, md + kept, held, held_grids)
            out["judged_from"] = f"{Path(a.from_summary).name} (stored values; unsettled runs' bands not stored)"
            path.write_text(json.dumps(out, indent=1) + "\n")
            print(path)
        for fill in POINTS:
            mine = [(kind, vals, bands, est) for f, _, kind, vals, _, bands, est in rows if f == fill]
            g = coarsest_qualifying(mine, grids, PEAK_TOL, TROUGH_TOL)
            print(f"{100 * fill:.0f} %: {'no grid qualifies' if g is None else f'{g[0]} x {g[1]} qualifies'}")
        if a.summary is not None:
            from hybrid.analysis.grid_convergence import grid_note, load_study
            from hybrid.input.case import load_case

            case = load_case(a.case)
            print(grid_note(load_study(path), tuple(case.tank_model.vof_cells)))
        return
    if not a.report:
        if not a.no_forced:
            for g in grids:
                r = forced_run(a.case, g, a.out)
                print(f"forced {g[0]} x {g[1]}: {r['duration_s']:.0f} s in {r['cpu_s']:.0f} s CPU, roll moment "
                      f"{r['roll_moment_Nm'] / 1e6:.4g} MN m (change {100 * r['roll_moment_Nm_change']:.2f} %)",
                      flush=True)
        t0 = time.perf_counter()
        try:
            run_sweep(a.case, all_specs(grids, None if a.only is None else set(a.only), a.held_only), a.out,
                      jobs=a.jobs, desc="grid study")
        except SweepError as e:
            print(e)
        print(f"this invocation: {time.perf_counter() - t0:.0f} s wall")
    held_grids = study_grids(grids, HELD_SUBSTEP)
    held = coupled_table(held_grids, run_dir, a.case, HELD_SUBSTEP)
    rows = with_estimates(coupled_table(grids, run_dir, a.case), held)
    forced = []
    for g in grids:
        forced.append(forced_done(a.case, g, a.out))
    costs = []
    for label, cap in (("", None), (f", sub-step held to {HELD_SUBSTEP:g} s", HELD_SUBSTEP)):
        cost = []
        for g in study_grids(grids, cap):
            recs = [done(run_dir, s, a.case) for s in coupled_specs([g], cap)]
            recs = [r for r in recs if r is not None]
            cost.append((g, len(recs), sum(r.cpu_time for r in recs), sum(r.duration for r in recs)))
        costs.append((label, cost))
    chosen = default_grid(rows, grids)
    md = markdown(rows, forced if any(forced) else None, grids, chosen, costs, held, time_check_table(run_dir, a.case),
                  held_grids)
    print(md)
    if a.md:
        Path(a.md).write_text(md)
    if a.plot:
        plot(a.plot, rows, grids, held, held_grids)
    if a.summary is not None:
        from hybrid.input.case import load_case

        path = Path(a.summary) if a.summary else load_case(a.case).grid_study_path
        path.write_text(json.dumps(summary(rows, grids, chosen, md, held, held_grids), indent=1) + "\n")
        print(path)


if __name__ == "__main__":
    main()
