"""`hybrid compare`: the RAO of each filling four ways (seed 002 sections III.D-E), and a fifth.

Roll in beam seas and pitch in head seas, each as
  FD frozen   frequency domain, the liquid frozen (rigid);
  FD linear   frequency domain with the linear tanks' 6x6 matrices;
  TD linear   time domain (one regular-wave run per frequency) with the linear modal tanks;
  TD VOF      time domain with vof2d sections (transverse for beam, longitudinal for head seas);
  TD VOF multisine   the VOF sections in one run of a periodic white-noise sea (Hs 4 m) whose
              harmonics are a fine frequency grid: the whole curve from one run (averaged over
              a few random-phase runs), the response to all frequencies at once rather than to
              one regular wave.
Writes per filling and heading a figure with the curves and the tanks' natural frequencies,
one CSV of every curve, and a table of peaks and troughs (CSV and printed).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hybrid.analysis.rao import peaks_and_troughs
from hybrid.figures.plots import plot_raos
from hybrid.input.limits import InputError
from hybrid.model.setup import Setup, frequency_domain, plane_for_heading
from hybrid.model.tanks import build_tanks
from hybrid.timedomain.results import write_csv

from .sweep import MultisineSpec, RunSpec, exact, run_sweep

WAYS = ("FD frozen", "FD linear", "TD linear", "TD VOF", "TD VOF multisine")
# "vof_beam" / "vof_head": the VOF runs' frequencies where they differ from the linear ones';
# "vof_max_duration": their longest run (s); None: each run's own limit, what it must resolve
# (hybrid.timedomain.runs.duration_limits), as in `hybrid rao`;
# "multisine": (spacing, lowest, highest) rad/s of the one-run VOF curve's harmonics per seas;
# "multisine_seeds": how many random-phase realisations its curve averages (at 18 % one
# realisation's roll below 0.6 rad/s scatters by up to 25 % of the peak between seeds, 48 x 34);
# "vof_start": how the VOF runs start: on the frequency-domain solution (hybrid.timedomain.runs.periodic_start:
# over the 90-run flagship sweep 37 % fewer simulated seconds than from rest, the roll within
# 0.7 % of the peak, benchmarks/README.md)
# --quick: the VOF runs on the case's own grid (vof_cells) at the grid study's points of each
# filling ("grid study": where the distance from the grid-converged roll is known, printed by
# `hybrid compare`; QUICK_VOF_BEAM where the study has none), one head-seas VOF run, no multisine
QUICK = {"beam": np.round(np.linspace(0.30, 1.00, 11), 4), "head": np.round(np.linspace(0.30, 0.80, 6), 4),
         "vof_beam": "grid study", "vof_head": (0.6,), "cells": None,
         "vof_max_duration": None, "vof_start": "periodic"}
QUICK_VOF_BEAM = (0.44, 0.58, 0.72)
FULL = {"beam": np.round(np.linspace(0.30, 1.20, 31), 4), "head": np.round(np.linspace(0.30, 1.00, 15), 4),
        "vof_beam": np.round(np.linspace(0.30, 1.00, 11), 4), "vof_head": (0.35, 0.45, 0.6, 0.75),
        "cells": None, "vof_max_duration": None, "vof_start": "periodic",
        "multisine": {"beam": (0.025, 0.30, 1.20), "head": (0.025, 0.30, 1.00)}, "multisine_seeds": 3}
HEADINGS = (("beam", 90.0, 3, "roll"), ("head", 180.0, 4, "pitch"))


def compare(case, *, fills=None, quick=False, out, jobs=1, scheduler=None, amplitude=None, progress=True,
            headings=("beam", "head"), grid=None):
    """(figure paths, peak table rows, implausible runs as (spec key, why), lines on the VOF curves'
    distance from the grid study's converged roll (study_distances)). grid: {"beam": omegas,
    "head": omegas, "cells": VOF cells or None} in place of QUICK / FULL."""
    grid = grid or (QUICK if quick else FULL)
    fills = list(fills or case.fillings)
    if not fills:
        raise InputError("the case has no fillings; give --fill F")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cells = grid["cells"] or case.tank_model.vof_cells
    fine = np.round(np.linspace(0.25, 1.2, 191), 5)
    specs, curves, shared = [], {}, []
    for name, heading, dof, _ in HEADINGS:
        if name not in headings:
            continue
        for fill in fills:
            frozen = Setup.build(case, fill=fill, model="rigid", progress=progress)
            linear = Setup.build(case, fill=fill, model="linear", progress=progress)
            shared.append(linear)
            specs += [RunSpec(float(w), heading_deg=heading, amplitude=amplitude, model="linear", fill=fill)
                      for w in grid[name]]
            specs += [RunSpec(float(w), heading_deg=heading, amplitude=amplitude, model="vof", fill=fill, vof_cells=tuple(cells),
                              max_duration=grid.get("vof_max_duration"), start=grid.get("vof_start", "rest"))
                      for w in vof_frequencies(case, grid, name, fill)]
            if name in grid.get("multisine", {}):
                specs += [MultisineSpec.on_grid(*grid["multisine"][name], linear.ship.database.omega, model="vof",
                                                fill=fill, heading_deg=heading, vof_cells=tuple(cells), seed=seed)
                          for seed in range(1, grid.get("multisine_seeds", 1) + 1)]
            curves[(name, fill, "FD frozen")] = (fine, frequency_domain(frozen, fine, heading))
            curves[(name, fill, "FD linear")] = (fine, frequency_domain(linear, fine, heading))
    if progress:
        n_vof = sum(isinstance(s, RunSpec) and s.model == "vof" for s in specs)
        n_ms = sum(isinstance(s, MultisineSpec) for s in specs)
        print(f"frequency domain done ({len(curves)} curves); time domain: {len(specs) - n_vof - n_ms} regular-wave "
              f"runs with linear tanks, {n_vof} with VOF sections of {cells[0]} x {cells[1]} cells and {n_ms} "
              f"multisine run(s), on {scheduler or f'{jobs} process(es)'}, each kept in {out / 'runs'}", flush=True)
    results = run_sweep(case.path, specs, out, jobs=jobs, scheduler=scheduler, progress=progress,
                        desc="compare (time domain)", setups=shared)
    multisine_count = {}
    for spec, r in zip(specs, results):
        name = "beam" if spec.heading_deg == 90.0 else "head"
        if isinstance(spec, MultisineSpec):
            # over the random-phase realisations, the mean RAO: the best linear approximation, whose
            # nonlinear distortion (it falls on the excited harmonics) averages out
            w, rao, _ = spec.curve(r)
            key = (name, spec.fill, "TD VOF multisine")
            n = multisine_count.get(key, 0)
            curves[key] = (w, (curves[key][1] * n + rao) / (n + 1) if n else rao)
            multisine_count[key] = n + 1
            continue
        way = "TD linear" if spec.model == "linear" else "TD VOF"
        w, rows, settled, states, unc = curves.setdefault((name, spec.fill, way), ([], [], [], [], []))
        w.append(spec.omega)
        rows.append(r.rao)
        settled.append(bool(r.settled))
        states.append(r.state)
        unc.append(r.uncertainty)
    for k, (w, rows, *more) in list(curves.items()):
        settled, states, unc = more if more else ([True] * len(w), ["settled"] * len(w), np.zeros((len(w), 6)))
        curves[k] = (np.asarray(w), np.asarray(rows), np.asarray(settled, bool), list(states), np.asarray(unc, float))
    implausible = [(s.key, r.implausible) for s, r in zip(specs, results) if r.implausible]
    a = case.simulation.wave_amplitude if amplitude is None else amplitude
    hs = {s.hs for s in specs if isinstance(s, MultisineSpec)}
    vof = f"VOF {cells[0]} x {cells[1]} cells"
    seeds = grid.get("multisine_seeds", 1)
    waves = {"FD frozen": ("linear", "", ""), "FD linear": ("linear", "", ""),
             "TD linear": (f"a = {a:g} m", a, ""), "TD VOF": (f"{vof}, a = {a:g} m", a, ""),
             "TD VOF multisine": (f"{vof}, Hs {', '.join(f'{h:g}' for h in sorted(hs))} m, "
                                  f"{seeds} seed{'s' if seeds != 1 else ''}", "", min(hs, default=""))}
    return (*write_outputs(case, curves, fills, out, headings, waves, tuple(cells)), implausible,
            study_distances(case, curves, tuple(cells)))


def vof_frequencies(case, grid, seas, fill):
    """The VOF runs' frequencies (rad/s) for one seas and filling: the grid's list for the seas
    ("vof_beam" / "vof_head", else the linear runs'), or with "grid study" the points of the case's
    grid study at that filling (QUICK_VOF_BEAM where it has none)."""
    w = grid.get(f"vof_{seas}", grid[seas])
    if isinstance(w, str):
        from hybrid.analysis.grid_convergence import load_study, study_frequencies

        w = study_frequencies(load_study(case.grid_study_path), fill) or QUICK_VOF_BEAM
    return w


def study_distances(case, curves, cells):
    """Lines: each beam-seas TD VOF curve's roll at the grid study's points against the study's
    grid-converged estimate (hybrid.analysis.grid_convergence.distance_lines), [] without a study."""
    from hybrid.analysis.grid_convergence import distance_lines, load_study

    study = load_study(case.grid_study_path)
    if study is None:
        return []
    out = [f"TD VOF ({cells[0]} x {cells[1]}) at the grid study's points, against its grid-converged roll "
           f"({case.grid_study_path.name}):"]
    for (seas, fill, way), (w, rao, settled, states, unc) in curves.items():
        if seas != "beam" or way != "TD VOF":
            continue
        roll = {round(float(wi), 4): (math.degrees(abs(r[3])), st, math.degrees(u[3]))
                for wi, r, st, u in zip(w, rao, states, unc)}
        out += ["  " + line for line in distance_lines(study, fill, roll)]
    return out if len(out) > 1 else []


def peak_settled(omega, settled, w_peak):
    """A peak or trough is settled when the three samples its parabola goes through are."""
    k = int(np.argmin(np.abs(np.asarray(omega) - w_peak)))
    return bool(np.all(settled[max(k - 1, 0):k + 2]))


def tank_marks(case, fill, heading_deg):
    """(omega, label) of the tanks' first sloshing modes in the plane the heading excites, tanks
    with the same frequency on one mark."""
    plane = 0 if plane_for_heading(heading_deg) == "transverse" else 1
    marks = {}
    for tk in build_tanks(case, fill, "linear"):
        w0 = round(tk.natural_frequencies[plane], 3)
        marks.setdefault(w0, []).append(tk.name)
    return [(w0, f"{'/'.join(n)} {w0:.3f}") for w0, n in marks.items()]


def curve_label(way, detail, settled):
    """A curve's legend: its way, what it was made with, and how many of its runs did not settle."""
    off = int(np.sum(~np.asarray(settled, bool)))
    return f"{way} ({detail}" + (f"; {off} of {len(settled)} not settled: hollow" if off else "") + ")"


def write_outputs(case, curves, fills, out, headings, waves=None, cells=None):
    """The figures, curves.csv and peaks.csv. curves: {(seas, fill, way): (omega, rao (n, 6),
    settled (n,), states, uncertainty (n, 6))}, as compare() makes them; waves: {way: (legend
    detail, wave amplitude m or "", Hs m or "")}; cells: the VOF sections' grid."""
    waves = waves or {}
    grid = "" if cells is None else f"{cells[0]}x{cells[1]}"
    lines, table = [], []
    all_rows = []
    for name, heading, dof, label in HEADINGS:
        if name not in headings:
            continue
        for fill in fills:
            sel = {way: curves[(name, fill, way)] for way in WAYS if (name, fill, way) in curves}
            shown = {curve_label(way, waves.get(way, ("",))[0], c[2]) if way in waves else way: c
                     for way, c in sel.items()}
            png = plot_raos(out / f"{label}_{name}_fill{exact(fill, 0, 100)}.png", shown, heading,
                            tank_marks(case, fill, heading),
                            f"{case.name}: {label} RAO, {name} seas, filling {100 * fill:.0f} %", dofs=(dof,))
            lines.append(str(png))
            for way, (w, r, settled, states, unc) in sel.items():
                amp = np.degrees(np.abs(r[:, dof]))
                unc = np.degrees(unc[:, dof])
                _, a, hs = waves.get(way, ("", "", ""))
                vof = grid if "VOF" in way else ""
                for wi, ai, ri, si, st, ui in zip(w, amp, r[:, dof], settled, states, unc):
                    all_rows.append([name, fill, way, wi, ai, math.degrees(np.angle(ri)), bool(si), st, ui, a, hs, vof])
                peaks, troughs = peaks_and_troughs(w, amp)
                for kind, items in (("peak", peaks), ("trough", troughs)):
                    for wi, ai, dw in items:
                        k = int(np.argmin(np.abs(w - wi)))
                        table.append([name, label, fill, way, kind, wi, ai, peak_settled(w, settled, wi), states[k],
                                      unc[k], dw, a, hs, vof])
    # settled: the run has its answer within the tolerance (hybrid.analysis.settling: its windows agree, or
    # the mean of a beating run is known to it); state says what kind of answer it is and the
    # uncertainty how far it may be (95 % for a mean). A peak is the largest sample (its frequency
    # within omega_resolution).
    tail = ["wave_amplitude_m", "hs_m", "vof_cells"]
    write_csv(out / "curves.csv", ["seas", "fill", "way", "omega_rad_s", "amplitude_deg_per_m", "phase_deg", "settled",
                                   "state", "uncertainty_deg_per_m", *tail], all_rows,
              [None, "g", None, ".5g", ".6g", ".4g", None, None, ".3g", "g", "g", None])
    curves_dataset(all_rows, fills, tail).to_netcdf(out / "curves.nc")
    write_csv(out / "peaks.csv", ["seas", "dof", "fill", "way", "kind", "omega_rad_s", "amplitude_deg_per_m", "settled",
                                  "state", "uncertainty_deg_per_m", "omega_resolution_rad_s", *tail], table,
              [None, None, "g", None, None, ".4f", ".4f", None, None, ".3g", ".4f", "g", "g", None])
    return lines, table


def curves_dataset(rows, fills, tail):
    """curves.csv's rows as one xarray.Dataset on (seas, fill, way, omega): the union of the ways'
    frequencies, NaN (and state "") where a way has no point; the DOF each seas shows as the
    coordinate dof(seas); the wave and grid of each way as coordinates on way."""
    import xarray as xr

    seas = [h[0] for h in HEADINGS if any(r[0] == h[0] for r in rows)]
    ways = [w for w in WAYS if any(r[2] == w for r in rows)]
    omega = np.unique([r[3] for r in rows])
    shape = (len(seas), len(fills), len(ways), len(omega))
    amp, phase, settled, unc = (np.full(shape, np.nan) for _ in range(4))
    state = np.full(shape, "", dtype=object)
    extra = {k: [""] * len(ways) for k in tail}
    for r in rows:
        at = (seas.index(r[0]), list(fills).index(r[1]), ways.index(r[2]), int(np.searchsorted(omega, r[3])))
        amp[at], phase[at], settled[at], state[at], unc[at] = r[4], r[5], float(r[6]), r[7], r[8]
        for k, v in zip(tail, r[9:]):
            extra[k][ways.index(r[2])] = str(v)
    dims = ("seas", "fill", "way", "omega")
    dof = {h[0]: h[3] for h in HEADINGS}
    return xr.Dataset(
        {"amplitude": (dims, amp, {"units": "deg/m", "long_name": "RAO amplitude of the seas' DOF per metre of wave"}),
         "phase": (dims, phase, {"units": "deg", "long_name": "phase against the wave at the origin, exp(+i omega t)"}),
         "settled": (dims, settled, {"units": "1", "long_name": "1: the point has its answer within the tolerance"}),
         "state": (dims, state.astype(str), {"long_name": "settled, beating, growing or short (docs/cli.md)"}),
         "uncertainty": (dims, unc, {"units": "deg/m", "long_name": "95 % half-width of the amplitude"})},
        coords={"seas": seas, "fill": ("fill", np.asarray(fills, float), {"units": "1", "long_name": "of the tank height"}),
                "way": ways, "omega": ("omega", omega, {"units": "rad/s"}), "dof": ("seas", [dof[n] for n in seas]),
                **{k: ("way", v) for k, v in extra.items()}},
        attrs={"conventions": "ship axes x forward, y to port, z up; beam seas heading 90 deg (roll), head seas "
                              "180 deg (pitch); complex amplitudes exp(+i omega t)"})


def table_lines(table):
    """The printed table of peaks and troughs (compare()'s rows), runs not settled marked *."""
    out = [f"{'seas':5s} {'dof':5s} {'fill':>5s} {'way':10s} {'kind':6s} {'omega':>7s} {'deg/m':>7s}  "
           f"{'omega within':s}"]
    unsettled = False
    for seas, dof, fill, way, kind, w, a, settled, state, unc, dw, *_ in table:
        unsettled |= not settled
        out.append(f"{seas:5s} {dof:5s} {100 * fill:4.0f}% {way:10s} {kind:6s} {w:7.3f} {a:7.3f}  +-{dw:.3f}"
                   f"{'' if settled else f' * {state}, +- {unc:.2g} deg/m'}")
    if unsettled:
        out.append("* from runs without their answer within the tolerance by their longest duration: beating "
                   "(the mean of its windows, +- its 95 % interval) or growing (its last window)")
    return out


def grid_study_line(case, quick):
    """How far the VOF grid of this compare is from the grid study's converged roll, or None."""
    from hybrid.analysis.grid_convergence import grid_note, load_study

    cells = (QUICK if quick else FULL)["cells"] or case.tank_model.vof_cells
    note = grid_note(load_study(case.grid_study_path), cells)
    return None if note is None else f"{note} (roll in 1 m beam waves; {case.grid_study_path.name})"

