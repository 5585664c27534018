"""A sea state's design answers: its realisations run as a resumable sweep (hybrid.studies.sweep, one
SeaStateSpec a seed), their records read after the start-up cut, and per quantity the statistics
and most probable maxima with their intervals (hybrid.analysis.extremes), against the frequency domain's
spectral std (linear tanks); the VOF tanks' impacts per probe; the table, statistics.csv and the
figures (hybrid.figures.sea_plots).

Quantities: the six motions (surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg), each tank's
wall elevations (<tank>_eta_<wall>_m) and, with VOF tanks, each pressure probe (<tank>_p<i>_Pa).
"""
from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from hybrid.analysis.extremes import COLUMNS, statistics
from hybrid.analysis.rao import ROTATIONS
from hybrid.timedomain.recorded import axis_labels, recorded_time
from irf import DOFS

from .sweep import SeaStateSpec, run_sweep

UNITS = {d: ("deg" if i in ROTATIONS else "m") for i, d in enumerate(DOFS)}
SPECTRAL_POINTS = 600          # frequencies of the frequency-domain response spectrum
IMPACT_RESAMPLES = 499


@dataclass
class SeaRecords:
    """The analysed part of every realisation: name -> list of 1-D arrays (one a seed), in the
    quantity's unit; dt (s), the analysed length per seed (s), the cut (s) and each seed's CPU s."""
    series: dict
    units: dict
    dt: float
    analysed_s: float
    cut_s: float
    cut_why: str
    cpu_s: list
    impacts: dict = field(default_factory=dict)     # probe -> list (per seed) of [ProbeImpacts]
    eta: list = field(default_factory=list)         # wave elevation per seed (m)


def specs_for(sea, setup, *, seeds, duration, entropy, heading_deg=90.0):
    """The sea's realisations on the setup's variant (hybrid.model.variant)."""
    return [SeaStateSpec(sea.hs, sea.tp, duration, int(entropy), i, sea.peak_enhancement, sea.spectrum, sea.table,
                         heading_deg=heading_deg, **setup.variant.fields()) for i in range(seeds)]


def read_records(run_dir, specs, results):
    """SeaRecords of finished realisations (their .h5 beside the JSON, hybrid.studies.sweep)."""
    from hybrid.analysis.impacts import default_threshold, impact_statistics

    series, units, impacts, eta, rows = {}, {}, {}, [], []
    cpu = []
    dt = analysed = cut = None
    for spec, res in zip(specs, results):
        with h5py.File(Path(run_dir) / f"{spec.key}_{res.provenance['key']}.h5", "r") as h:
            t = recorded_time(h)[:]
            keep = t >= res.cut - 1e-9
            dt = float(t[1] - t[0])
            x = h["x"][keep]
            for i, d in enumerate(DOFS):
                v = np.degrees(x[:, i]) if i in ROTATIONS else x[:, i]
                series.setdefault(f"{d}_{UNITS[d]}", []).append(v)
                units[f"{d}_{UNITS[d]}"] = UNITS[d]
            for k, name in enumerate(axis_labels(h, "probe")):
                series.setdefault(name, []).append(h["probes"][keep, k])
                units[name] = "m"
            pnames = axis_labels(h, "pressure_probe")
            for k, name in enumerate(pnames):
                series.setdefault(f"{name}_Pa", []).append(h["pressure"][keep, k])
                units[f"{name}_Pa"] = "Pa"
            if pnames:
                rows.append((pnames, t[keep], h["pressure_max"][keep], h["pressure_wet"][keep],
                             np.asarray(h.attrs["pressure_impact_floor_Pa"], float)))
            eta.append(h["eta"][keep])
            analysed, cut = float(t[-1] - t[keep][0] + dt), res.cut
        cpu.append(res.cpu_time)
    if rows:
        # one threshold per probe for every seed (hybrid.analysis.impacts.default_threshold of all their rows),
        # so that the seeds' impacts are peaks over the same level and can be fitted together
        names, floors = rows[0][0], rows[0][4]
        peaks = np.concatenate([r[2] for r in rows])
        thresholds = [default_threshold(peaks[:, k], floors[k]) for k in range(len(names))]
        for names, tk, pk, wk, _ in rows:
            for p in impact_statistics(tk, pk, names, thresholds, wk):
                impacts.setdefault(p.name, []).append(p)
    return SeaRecords(series, units, dt, analysed, cut, results[0].cut_why, cpu, impacts, eta)


def spectral_stds(setup, sea, heading_deg, band):
    """{quantity: sqrt(int |RAO|^2 S dw)} of the motions from the frequency domain (linear tanks in
    place of VOF sections: hybrid.model.setup.linear_response), over the sea's band; and (omega, the
    response spectra (n, 6) in the quantities' units squared s/rad)."""
    from hybrid.model.setup import linear_response

    w = np.linspace(band[0], band[1], SPECTRAL_POINTS)
    r = np.abs(linear_response(setup, w, heading_deg))
    r[:, list(ROTATIONS)] = np.degrees(r[:, list(ROTATIONS)])
    s = r**2 * sea.density(w)[:, None]
    stds = {f"{d}_{UNITS[d]}": float(math.sqrt(np.trapezoid(s[:, i], w))) for i, d in enumerate(DOFS)}
    return stds, (w, s)


UNEXCITED = 1e-9     # a quantity whose std is below this (in its unit) the sea does not excite: left out


def table(records, duration, spectral=None, free=()):
    """([Statistics] per quantity, the extremes over `duration` s; the names left out as not
    excited). free: the motions with no restoring (no hydrostatics, no mooring), whose records
    drift: their rows say so."""
    spectral = spectral or {}
    rows, left = [], []
    for name, recs in records.series.items():
        if max(float(np.std(r)) for r in recs) < UNEXCITED:
            left.append(name)
            continue
        s = statistics(name, records.units[name], recs, records.dt, duration, spectral_std=spectral.get(name, math.nan))
        if name in free:
            s.note = "no restoring (no mooring in the case): the record drifts; not a design value"
        rows.append(s)
    return rows, left


def free_motions(ship):
    """The motion quantities whose stiffness (hydrostatic) is zero: surge, sway and yaw of a free hull."""
    return [f"{d}_{UNITS[d]}" for i, d in enumerate(DOFS) if not ship.stiffness[i, i] > 0]


def impact_rows(records, duration, grid_notes=None):
    """Per pressure probe: impacts per hour (with its Poisson 95 % interval), and a GPD fit of the
    impact peaks over the probe's threshold with the most probable maximum over `duration`
    (scipy.stats.bootstrap over the impacts, 95 %) when there are 10 impacts or more."""
    from scipy import stats

    rows, grid_notes = [], grid_notes or {}
    hours = records.analysed_s * len(records.cpu_s) / 3600.0
    for name, per_seed in records.impacts.items():
        peaks = np.array([i.peak_Pa for p in per_seed for i in p.impacts])
        thr = per_seed[0].threshold_Pa                  # the same for every seed (read_records)
        n = peaks.size
        lo, hi = (stats.chi2.ppf(0.025, 2 * n) / 2 if n else 0.0), stats.chi2.ppf(0.975, 2 * n + 2) / 2
        mpm = mlo = mhi = math.nan
        if n >= 10:
            rate = n / (hours * 3600.0)

            def level(p):
                if rate * duration <= 1.0:               # fewer than one impact expected in the duration
                    return math.nan
                c, _, scale = stats.genpareto.fit(p - thr, floc=0.0)
                return thr + stats.genpareto.ppf(1.0 - 1.0 / (rate * duration), c, 0.0, scale)
            mpm = float(level(peaks))
            ci = stats.bootstrap((peaks,), level, vectorized=False, n_resamples=IMPACT_RESAMPLES, method="percentile",
                                 random_state=np.random.default_rng(0)).confidence_interval
            mlo, mhi = float(ci.low), float(ci.high)
        rows.append({"probe": name, "threshold_Pa": thr, "impacts": n, "per_hour": n / hours, "per_hour_lo": lo / hours,
                     "per_hour_hi": hi / hours, "largest_Pa": float(peaks.max()) if n else math.nan,
                     "mpm_gpd_Pa": mpm, "mpm_gpd_lo_Pa": mlo, "mpm_gpd_hi_Pa": mhi,
                     "grid": grid_notes.get(name, "not in a grid study")})
    return rows


# What the regular-wave grid study of the FPSO's wall pressures says of each probe's mean crest on
# 96 x 68 cells at 18 % in 1 m beam waves at 0.58 rad/s (docs/pressure.md, printed by
# benchmarks/wall_pressure_grid.py, judged by hybrid.analysis.grid_convergence): a sea state is another
# loading, so these say where a probe's peaks are known to depend on the grid, not how much here
GRID_STUDY = {"case": "fpso", "cells": [96, 68], "fill": 0.18,
              "notes": {"aft_p1": "converges in the regular-wave study (monotone, 0.0 % from the finest grid)",
                        "aft_p2": "not determined in the regular-wave study (order out of range)",
                        "aft_p3": "within its three grids' range in the regular-wave study",
                        "aft_p4": "within its three grids' range in the regular-wave study",
                        "fore_p1": "grid-sensitive: its crest rises with the grid (7.2 % below the finest)",
                        "fore_p3": "grid-sensitive: its crest rises with the grid (12.8 % below the finest)"}}


def grid_notes_for(setup):
    """GRID_STUDY's notes when the run is the study's case, grid and filling; else none."""
    g = GRID_STUDY
    same = (setup.case.name == g["case"] and list(setup.inputs().get("vof_cells", [])) == g["cells"]
            and setup.fill is not None and abs(setup.fill - g["fill"]) < 1e-9)
    return g["notes"] if same else {}


def _fmt(v, spec=".4g"):
    return "nan" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def interval_text(v, lo, hi, spec=".4g"):
    """'v [lo, hi]', or 'v' when the interval is not known, or 'nan'."""
    if not math.isfinite(v):
        return "nan"
    return f"{v:{spec}} [{lo:{spec}}, {hi:{spec}}]" if math.isfinite(lo) and math.isfinite(hi) else f"{v:{spec}}"


def table_lines(rows, n_seeds, duration, motions_only=False):
    """The printed table: per quantity its std and MPMs with their 95 % intervals."""
    head = (f"{'quantity':<18s} {'std [95 %]':>24s} {'spectral':>9s} {'tz s':>6s} {'MPM Rayleigh':>24s} "
            f"{'MPM Weibull':>24s} {'MPM GPD':>24s} {'MPM Gumbel':>24s} {'max of seeds':>12s} {'seeds 5 %':>9s}")
    out = [f"{n_seeds} seeds, extremes over {duration:.0f} s (95 % intervals)", head]
    for s in rows:
        if motions_only and s.unit == "Pa":
            continue
        iv = interval_text
        out.append(("* " if s.note else "  ") + f"{s.quantity:<16s} {iv(s.std, s.std_lo, s.std_hi):>24s} "
                   f"{_fmt(s.spectral_std):>9s} "
                   f"{_fmt(s.tz_s, '.3g'):>6s} {iv(s.mpm_rayleigh, s.mpm_rayleigh_lo, s.mpm_rayleigh_hi):>24s} "
                   f"{iv(s.mpm_weibull, s.mpm_weibull_lo, s.mpm_weibull_hi):>24s} "
                   f"{iv(s.mpm_gpd, s.mpm_gpd_lo, s.mpm_gpd_hi):>24s} "
                   f"{iv(s.mpm_gumbel, s.mpm_gumbel_lo, s.mpm_gumbel_hi):>24s} {_fmt(s.max_max):>12s} "
                   f"{_fmt(s.seeds_for_5pct, '.3g'):>9s}")
    notes = sorted({s.note for s in rows if s.note})
    return out + [f"* {n}" for n in notes]


def write_statistics(path, rows):
    from hybrid.timedomain.results import write_csv

    write_csv(path, list(COLUMNS), [s.row() for s in rows])
    return path


class SimulatedTime:
    """A progress bar of simulated seconds over all realisations, read from the run files as the
    workers write them (every few seconds; a file being written is skipped until the next look)."""

    def __init__(self, run_dir, stems, total, disable=False, every_s=5.0):
        from tqdm import tqdm

        self.keys = stems                                  # the runs' file stems (key_provenance)
        self.run_dir = Path(run_dir)
        self.bar = tqdm(total=round(total), desc=f"{len(stems)} realisations, simulated", unit="s", disable=disable)
        self.every_s, self._stop, self._seen = every_s, threading.Event(), {}
        self._full = total / max(len(self.keys), 1)
        self._thread = None if disable else threading.Thread(target=self._watch, daemon=True)

    def _look(self):
        for key in self.keys:
            try:                # the run's own note of its simulated time (hybrid.timedomain.runs.simulated_time_file)
                self._seen[key] = float((self.run_dir / f"{key}.progress").read_text())
            except (OSError, ValueError):
                pass
            if (self.run_dir / f"{key}.json").exists():
                self._seen[key] = self._full
        done = sum(self._seen.values())
        self.bar.update(max(round(done) - self.bar.n, 0))

    def _watch(self):
        while not self._stop.wait(self.every_s):
            self._look()

    def __enter__(self):
        if self._thread:
            self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        if self._thread:
            self._thread.join()
            self._look()
        self.bar.close()


def run_sea_state(case_path, setup, sea, out, *, seeds=10, duration=10800.0, entropy=1, heading_deg=90.0, jobs=1,
                  scheduler=None, progress=True, mpm_duration=None):
    """Every realisation (finished ones read back), then (records, [Statistics], the quantities left
    out as not excited, impact rows, spectral (omega, S_response), the specs, their results, wall s
    of the command's runs). mpm_duration: s the extremes are over (default: each realisation's)."""
    mpm_duration = mpm_duration or duration
    specs = specs_for(sea, setup, seeds=seeds, duration=duration, entropy=entropy, heading_deg=heading_deg)
    from .provenance import for_run

    run_dir = Path(out).resolve() / "runs"
    t0 = time.perf_counter()
    stems = [f"{s.key}_{for_run(str(Path(case_path).resolve()), s).key}" for s in specs]
    with SimulatedTime(run_dir, stems, seeds * duration, disable=not progress):
        results = run_sweep(case_path, specs, out, jobs=jobs, scheduler=scheduler, progress=False,
                            desc="realisations")
    wall = time.perf_counter() - t0
    records = read_records(run_dir, specs, results)
    stds, spectra = spectral_stds(setup, sea, heading_deg, results[0].band)
    rows, left = table(records, mpm_duration, stds, free_motions(setup.ship))
    return (records, rows, left, impact_rows(records, mpm_duration, grid_notes_for(setup)), spectra, specs, results,
            wall)


def sea_state_of(args):
    """The SeaState the `hybrid sea` flags give; InputError naming the flag that is missing or
    does not apply."""
    from hybrid.input.limits import InputError
    from hybrid.model.seastate import SeaState

    if args.spectrum in ("jonswap", "pm"):
        for flag, v in (("--hs", args.hs), ("--tp", args.tp)):
            if v is None:
                raise InputError(f"{flag} is needed for --spectrum {args.spectrum}; give it (e.g. --hs 4 --tp 12)")
        if args.spectrum == "pm" and args.peak_enhancement is not None:
            raise InputError("--peak-enhancement shapes a JONSWAP spectrum; Pierson-Moskowitz has none: leave it out")
        if args.peak_enhancement is not None and args.peak_enhancement < 1:
            raise InputError(f"--peak-enhancement {args.peak_enhancement:g}: JONSWAP's gamma is 1 (Pierson-Moskowitz) "
                             "or more; give 1-7 (3.3 the mean JONSWAP)")
        return SeaState(args.hs, args.tp, 3.3 if args.peak_enhancement is None else args.peak_enhancement,
                        args.spectrum)
    if not args.spectrum.lower().endswith(".csv"):
        raise InputError(f"--spectrum {args.spectrum}: give jonswap, pm or a CSV file (omega_rad_s, S_m2s_per_rad)")
    for flag, v in (("--hs", args.hs), ("--tp", args.tp), ("--peak-enhancement", args.peak_enhancement)):
        if v is not None:
            raise InputError(f"{flag}: a spectrum file has its own Hs and Tp; leave {flag} out")
    return SeaState.from_file(args.spectrum)


IMPACT_COLUMNS = ("probe", "threshold_Pa", "impacts", "per_hour", "per_hour_lo", "per_hour_hi", "largest_Pa",
                  "mpm_gpd_Pa", "mpm_gpd_lo_Pa", "mpm_gpd_hi_Pa", "grid")


def impact_line(r):
    head = (f"{r['probe']}: {r['impacts']} impacts above {r['threshold_Pa'] / 1e3:.4g} kPa, "
            f"{r['per_hour']:.3g} per hour [{r['per_hour_lo']:.3g}, {r['per_hour_hi']:.3g}]")
    if math.isfinite(r["mpm_gpd_Pa"]):
        head += (f"; MPM {r['mpm_gpd_Pa'] / 1e3:.4g} kPa [{r['mpm_gpd_lo_Pa'] / 1e3:.4g}, "
                 f"{r['mpm_gpd_hi_Pa'] / 1e3:.4g}] (GPD)")
    return head + f"; grid: {r['grid']}"


def write_impacts(path, rows):
    from hybrid.timedomain.results import write_csv

    write_csv(path, list(IMPACT_COLUMNS), [[r[c] for c in IMPACT_COLUMNS] for r in rows])
    return path
