"""Run records: what a finished run gives (its RAO, whether it settled, what it cost, and what made
it: spec and provenance) as a typed record, one per kind of run: RegularResult (a regular wave),
IrregularResult (a multisine or an irregular sea; the collision tests have theirs in
hybrid.collision.report). One save / load pair writes and reads a record's JSON file (its time
histories are in the .h5 beside it), and one CSV writer makes every table.
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybrid.analysis.rao import ROTATIONS
from irf import DOFS


@dataclass
class RegularResult:
    omega: float
    amplitude: float
    heading_deg: float
    rao: np.ndarray                  # (6,) complex, per metre of wave amplitude (rad/m for rotations)
    settled: bool
    change: float                    # window_change() at the end
    duration: float
    wall_time: float
    history: dict | None = None
    cost: dict | None = None         # Simulation.cost(): CPU time, where the wall time went
    spec: dict | None = None         # the sweep's RunSpec as a dict, once the run is stored
    provenance: dict | None = None   # hybrid.studies.provenance.Provenance.to_json(), once stored
    implausible: str | None = None   # why the motion is beyond what linear theory allows (rao.implausible)
    frames: object = None            # hybrid.timedomain.frames.Frames of the VOF sections, when asked for (not stored in JSON)
    analysed_from: float | None = None   # s: the answer rests on the record from here to its end
    state: str = "settled"           # hybrid.analysis.settling.STATES: settled, beating, growing or short
    # (6,) of |rao|, per metre (rad/m for rotations): 95 % for a mean; NaN for a record made before
    # runs kept one
    uncertainty: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))
    band: np.ndarray = field(default_factory=lambda: np.full(6, np.nan))   # (6,) half range the windows swing by
    growth_per_period: float = 0.0   # relative, of the DOF that grows fastest (state growing)
    nearest_mode: float | None = None   # rad/s: the coupled system's free mode nearest omega (linear tanks)

    _JSON = {"omega": "omega_rad_s", "amplitude": "amplitude_m", "heading_deg": "heading_deg",
             "settled": "settled", "change": "window_change", "duration": "duration_s",
             "wall_time": "wall_time_s", "implausible": "implausible", "analysed_from": "analysed_from_s",
             "state": "state", "growth_per_period": "growth_per_period", "nearest_mode": "nearest_mode_rad_s"}
    _ARRAYS = {"uncertainty": "uncertainty_per_m", "band": "band_per_m"}

    def to_json(self):
        return {"omega_rad_s": self.omega, "amplitude_m": self.amplitude, "heading_deg": self.heading_deg,
                "rao_real": self.rao.real.tolist(), "rao_imag": self.rao.imag.tolist(), "settled": self.settled,
                "window_change": self.change, "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time, "implausible": self.implausible, "analysed_from_s": self.analysed_from,
                "state": self.state, "growth_per_period": self.growth_per_period, "nearest_mode_rad_s": self.nearest_mode,
                **{k: np.asarray(getattr(self, a), float).tolist() for a, k in self._ARRAYS.items()}, **_stored(self)}

    @property
    def cpu_time(self):
        """CPU seconds of the run (its wall time for records made before CPU time was kept)."""
        return (self.cost or {}).get("cpu_time_s", self.wall_time)

    def summary_lines(self):
        """The RAO per DOF (m/m, deg/m) with its phase, and whether the run settled."""
        out = []
        for i, d in enumerate(DOFS):
            amp = abs(self.rao[i]) * (180 / math.pi if i in ROTATIONS else 1.0)
            unit = "deg/m" if i in ROTATIONS else "m/m"
            out.append(f"  {d:5s} {amp:10.4g} {unit:5s} phase {math.degrees(np.angle(self.rao[i])):7.1f} deg")
        out.append(f"{self.state_text()}; {self.duration:.0f} s simulated in {self.wall_time:.1f} s")
        if self.implausible:
            out.append(f"IMPLAUSIBLE: {self.implausible}; beyond linear theory by a wide margin: not an answer")
        return out

    def state_text(self):
        """What kind of answer the run has (hybrid.analysis.settling), in words, with the roll's uncertainty."""
        u = f" +- {math.degrees(self.uncertainty[3]):.2g} deg/m" if np.isfinite(self.uncertainty[3]) else ""
        if self.state == "settled":
            return f"settled: its last windows agree within the tolerance, the last two to {100 * self.change:.3f} % (roll{u})"
        if self.state == "short":
            return ("not settled, too short to judge: the run holds less than two Fourier windows after its ramp, or "
                    "two or three that disagree")
        if self.state == "beating":
            b = f", its windows swing by +- {math.degrees(self.band[3]):.2g} deg/m" if np.isfinite(self.band[3]) else ""
            return (f"beating about a stable mean{'' if self.settled else ' (not yet known to the tolerance)'}: "
                    f"roll{u} (95 % interval of the mean{b})")
        mode = f"; nearest free mode of the coupled system {self.nearest_mode:.3f} rad/s" if self.nearest_mode else ""
        return (f"still growing, {100 * self.growth_per_period:+.2f} % per wave period: no steady answer yet, "
                f"the last window's roll given{mode}")

    @property
    def dataset(self):
        """The run's time histories as one xarray.Dataset on named dimensions (time, dof, tank, probe,
        pressure_probe), units as attributes: `result.dataset.x.sel(dof="roll")`. A record read back
        from a sweep carries none: open its .h5 with xarray.open_dataset."""
        return _dataset(self)

    def plot(self, png, title):
        """The run's time histories (motions, wave, tank loads and probes) as a PNG; its path."""
        from hybrid.figures.plots import plot_run

        return plot_run(png, self.history, title)

    @property
    def pressures(self):
        return _pressures(self.history)

    def impacts(self, threshold=None, since=None, until=None):
        """hybrid.analysis.impacts.ProbeImpacts per probe over the rows since <= t < until (s; None: all)."""
        return _impacts(self.history, threshold, since, until)

    def pressure_lines(self, threshold=None):
        """Per probe: its peak and impacts over the analysed (settled) part of the run, and apart from
        them the largest value of the transient before it."""
        if not self.pressures:
            return []
        since = self.analysed_from if self.analysed_from is not None else self.history["time"][0]
        settled = self.impacts(threshold, since=since)
        early = self.impacts(threshold, until=since) if since > self.history["time"][0] else [None] * len(settled)
        part = "the settled part" if self.settled else "the last two windows (not settled)"
        out = [f"pressure probes over {part}, t >= {since:.1f} s:"]
        for s, e in zip(settled, early):
            out.append("  " + s.line() + ("" if e is None else f" [transient before: peak {e.peak_Pa / 1e3:.4g} kPa "
                                                          f"at t = {e.t_peak_s:.4g} s]"))
        return out


def _dataset(rec):
    from .recorded import as_dataset

    if rec.history is None:
        raise ValueError("this record carries no time histories (a stored run's are in its .h5: open it with "
                         "xarray.open_dataset)")
    return as_dataset(rec.history, {k: v for k, v in (rec.cost or {}).items()})


def _pressures(h):
    """{probe name: (t s, value Pa, peak Pa)} of the VOF tanks' pressure probes (names TANK_pN)."""
    h = h or {}
    return {n: (h["time"], h["pressure"][:, i], h["pressure_max"][:, i]) for i, n in enumerate(h.get("pressure_names", []))}


def _impacts(h, threshold=None, since=None, until=None):
    """hybrid.analysis.impacts.ProbeImpacts per pressure probe (threshold Pa: one, a list, or None for the
    default) over the rows since <= t < until."""
    from hybrid.analysis.impacts import impact_statistics

    h = h or {}
    names = h.get("pressure_names", [])
    if not names:
        return []
    t = np.asarray(h["time"])
    keep = (t >= (-np.inf if since is None else since - 1e-9)) & (t < (np.inf if until is None else until - 1e-9))
    wet = h.get("pressure_wet")
    return impact_statistics(t[keep], h["pressure_max"][keep], names, threshold,
                             None if wet is None else np.asarray(wet)[keep], h.get("pressure_floors", 0.0))


@dataclass
class IrregularResult:
    omega: np.ndarray              # rad/s
    rao: np.ndarray                # (n, 6) complex, exp(+i w t), per metre (rad/m for rotations)
    coherence: np.ndarray          # (n, 6)
    spectrum: np.ndarray           # S_eta_eta (m^2 s / rad) of the record
    duration: float
    wall_time: float
    history: dict | None = None
    cost: dict | None = None       # Simulation.cost()
    spec: dict | None = None
    provenance: dict | None = None
    implausible: str | None = None # why the motion is beyond what linear theory allows (rao.implausible)

    _JSON = {"duration": "duration_s", "wall_time": "wall_time_s", "implausible": "implausible"}
    _ARRAYS = {"omega": "omega_rad_s", "coherence": "coherence", "spectrum": "spectrum_m2s"}

    def to_json(self):
        return {"omega_rad_s": self.omega.tolist(), "rao_real": self.rao.real.tolist(),
                "rao_imag": self.rao.imag.tolist(), "coherence": self.coherence.tolist(),
                "spectrum_m2s": self.spectrum.tolist(), "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time, "implausible": self.implausible, **_stored(self)}

    settled = True                 # analysed over whole periods of a periodic sea: nothing to settle
    cpu_time = RegularResult.cpu_time
    pressures = RegularResult.pressures
    impacts = RegularResult.impacts
    dataset = RegularResult.dataset


@dataclass
class SeaResult:
    """One realisation of a sea state (hybrid.timedomain.runs.run_sea): its statistics come from its time
    histories after cut_s (hybrid.analysis.extremes, hybrid.studies.sea)."""
    duration: float
    wall_time: float
    cut: float                     # s: the start-up transient cut from the record
    cut_why: str
    band: tuple                    # rad/s, of the sea's components
    band_energy: float             # the fraction of the spectrum's m0 inside the band
    components: int
    history: dict | None = None
    cost: dict | None = None
    spec: dict | None = None
    provenance: dict | None = None
    implausible: str | None = None

    _JSON = {"duration": "duration_s", "wall_time": "wall_time_s", "cut": "cut_s", "cut_why": "cut_why",
             "band": "band_rad_s", "band_energy": "band_energy", "components": "components", "implausible": "implausible"}

    def to_json(self):
        return {"kind": "sea", **{k: getattr(self, f) for f, k in self._JSON.items()}, "band_rad_s": list(self.band),
                **(self.cost or {}), "wall_time_s": self.wall_time, **_stored(self)}

    settled = True
    cpu_time = RegularResult.cpu_time
    dataset = RegularResult.dataset


def _stored(rec):
    return {k: getattr(rec, k) for k in ("spec", "provenance") if getattr(rec, k) is not None}


def _from_json(d):
    """The record a stored JSON dict holds; KeyError / TypeError / ValueError if it is not one."""
    cls = SeaResult if d.get("kind") == "sea" else IrregularResult if "coherence" in d else RegularResult
    kw = {f: d[k] for f, k in cls._JSON.items() if k in d}      # a required one missing: TypeError below
    if cls is SeaResult:
        kw["band"] = tuple(kw["band"])
        taken = set(cls._JSON.values()) | {"kind"}
        return cls(**kw, spec=d.get("spec"), provenance=d.get("provenance"),
                   cost={k: v for k, v in d.items() if k not in taken and k not in ("spec", "provenance")} or None)
    kw.update({f: np.asarray(d[k], float) for f, k in getattr(cls, "_ARRAYS", {}).items() if d.get(k) is not None})
    kw["rao"] = np.asarray(d["rao_real"], float) + 1j * np.asarray(d["rao_imag"], float)
    taken = set(cls._JSON.values()) | set(getattr(cls, "_ARRAYS", {}).values()) | {"rao_real", "rao_imag"}
    kw["spec"], kw["provenance"] = d.get("spec"), d.get("provenance")
    kw["cost"] = {k: v for k, v in d.items() if k not in taken and k not in ("spec", "provenance")} or None
    return cls(**kw)


def save(record, path):
    """Write a record's JSON file atomically (a run killed while writing leaves no half file)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(record.to_json()))
    os.replace(tmp, path)
    return path


def load(path):
    """The record stored in `path` (RegularResult or IrregularResult); ValueError naming the file
    if it is missing, damaged or not a run record."""
    try:
        d = json.loads(Path(path).read_text())
        if not isinstance(d, dict):
            raise ValueError("not a JSON object")
        return _from_json(d)
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise ValueError(f"{path} is damaged or not a run record ({type(e).__name__}: {e})") from None


def rao_table(omegas, rao):
    """Rows for rao.csv: omega, then per DOF amplitude (m/m or deg/m) and phase (deg)."""
    header = ["omega_rad_s"]
    for i, d in enumerate(DOFS):
        header += [f"{d}_{'deg_per_m' if i in ROTATIONS else 'm_per_m'}", f"{d}_phase_deg"]
    rows = []
    for w, r in zip(omegas, rao):
        row = [w]
        for i in range(6):
            amp = abs(r[i]) * (180 / math.pi if i in ROTATIONS else 1.0)
            row += [amp, math.degrees(np.angle(r[i]))]
        rows.append(row)
    return header, rows


def write_csv(path, header, rows, formats=None):
    """The one CSV writer of whole tables: a header line, then a line a row; numbers in the
    column's format spec (`formats`, default .8g), text as it is, booleans as 0 / 1. Returns path."""
    def cell(v, spec):
        if isinstance(v, str):
            return v
        if isinstance(v, (bool, np.bool_)):
            return str(int(v))
        return format(float(v), spec or ".8g")

    specs = formats or [None] * len(header)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(cell(v, spec) for v, spec in zip(row, specs)) + "\n")
    return path
