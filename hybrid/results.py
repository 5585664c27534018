"""Run records: what a finished run gives (its RAO, whether it settled, what it cost) as a typed
record with its JSON form (to_json; rao_of reads the RAO back from it), and the one CSV writer
of RAO tables.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from irf import DOFS

from .rao import ROTATIONS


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
    cost: dict | None = None         # CoupledRun.timing_attrs(): CPU time, where the wall time went

    def to_json(self):
        return {"omega_rad_s": self.omega, "amplitude_m": self.amplitude, "heading_deg": self.heading_deg,
                "rao_real": self.rao.real.tolist(), "rao_imag": self.rao.imag.tolist(), "settled": self.settled,
                "window_change": self.change, "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time}

    def summary_lines(self):
        """The RAO per DOF (m/m, deg/m) with its phase, and whether the run settled."""
        out = []
        for i, d in enumerate(DOFS):
            amp = abs(self.rao[i]) * (180 / math.pi if i in ROTATIONS else 1.0)
            unit = "deg/m" if i in ROTATIONS else "m/m"
            out.append(f"  {d:5s} {amp:10.4g} {unit:5s} phase {math.degrees(np.angle(self.rao[i])):7.1f} deg")
        out.append(f"settled: {self.settled} (window-to-window change {100 * self.change:.3f} %), "
                   f"{self.duration:.0f} s simulated in {self.wall_time:.1f} s")
        return out

    def plot(self, png, title):
        """The run's time histories (motions, wave, tank loads and probes) as a PNG; its path."""
        from .plots import plot_run

        return plot_run(png, self.history, title)


@dataclass
class IrregularResult:
    omega: np.ndarray              # rad/s
    rao: np.ndarray                # (n, 6) complex, exp(+i w t), per metre (rad/m for rotations)
    coherence: np.ndarray          # (n, 6)
    spectrum: np.ndarray           # S_eta_eta (m^2 s / rad) of the record
    duration: float
    wall_time: float
    history: dict | None = None
    cost: dict | None = None       # CoupledRun.timing_attrs()

    def to_json(self):
        return {"omega_rad_s": self.omega.tolist(), "rao_real": self.rao.real.tolist(),
                "rao_imag": self.rao.imag.tolist(), "coherence": self.coherence.tolist(),
                "spectrum_m2s": self.spectrum.tolist(), "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time}


def rao_of(d):
    """The complex RAO (exp(+i w t), per metre; rad/m for rotations) of a stored record's JSON:
    (6,) for a regular run, (n, 6) for an irregular one."""
    return np.asarray(d["rao_real"], float) + 1j * np.asarray(d["rao_imag"], float)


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
