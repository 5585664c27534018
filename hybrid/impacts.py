"""Impact statistics of pressure probe histories: the peaks that stand above a threshold.

Input per probe: the rows of a run (times t, the value at each row, and the peak: the largest
sub-step value since the row before, so that a short impact between rows is not lost). An
impact is a run of rows whose peak exceeds the threshold; for each:
  peak_Pa       the largest peak in it, at t_peak_s (the row that holds it: resolution one row);
  rise_time_s   from the up-crossing of the threshold (interpolated between the row values; the
                row's start if only the sub-step peak crossed) to t_peak_s;
  impulse_Pa_s  the integral of the pressure over the time it is above the threshold (trapezoids
                of the row values, with the crossings interpolated).
The default threshold is the record's median m plus twice the distance from m to its 90th
percentile q: a sinusoid of amplitude A never gets there (m + 1.9 A), so a linear sloshing record
shows no impacts, while short peaks, which hardly move q, stand above it. A probe dry for more
than 90 % of the record (q = m: a roof) takes m plus half its largest rise above m instead: its
wettings are its impacts. Give a threshold (impact_threshold_Pa) where a design rule sets one.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Impact:
    t_start_s: float
    t_peak_s: float
    peak_Pa: float
    rise_time_s: float
    impulse_Pa_s: float


@dataclass
class ProbeImpacts:
    name: str
    threshold_Pa: float
    peak_Pa: float                   # the record's largest, impact or not
    t_peak_s: float
    impacts: list = field(default_factory=list)

    def line(self):
        head = f"{self.name}: peak {self.peak_Pa / 1e3:.4g} kPa at t = {self.t_peak_s:.4g} s"
        if not self.impacts:
            return f"{head}; no impact above {self.threshold_Pa / 1e3:.4g} kPa"
        big = max(self.impacts, key=lambda i: i.peak_Pa)
        return (f"{head}; {len(self.impacts)} impact(s) above {self.threshold_Pa / 1e3:.4g} kPa, the largest "
                f"{big.peak_Pa / 1e3:.4g} kPa, rise {big.rise_time_s:.3g} s, impulse {big.impulse_Pa_s / 1e3:.4g} kPa s")


def default_threshold(value):
    v = np.asarray(value, float)
    m, q = np.median(v), np.percentile(v, 90)
    return float(m + 2.0 * (q - m)) if q > m else float(m + 0.5 * (v.max() - m))


def _crossing(t0, t1, v0, v1, level):
    return t0 + (level - v0) / (v1 - v0) * (t1 - t0) if v1 != v0 else t0


def find_impacts(t, value, peak, threshold):
    """The impacts (Impact) of one probe's rows."""
    t, value, peak = (np.asarray(a, float) for a in (t, value, peak))
    above = peak > threshold
    out = []
    k = 0
    n = len(t)
    while k < n:
        if not above[k]:
            k += 1
            continue
        k0 = k
        while k < n and above[k]:
            k += 1
        k1 = k - 1                                    # rows k0 .. k1
        if k0 == 0:
            start = t[0]
        elif value[k0] > threshold >= value[k0 - 1]:
            start = _crossing(t[k0 - 1], t[k0], value[k0 - 1], value[k0], threshold)
        else:
            start = t[k0 - 1]                        # only a sub-step crossed
        kp = k0 + int(np.argmax(peak[k0:k1 + 1]))
        # the time above the threshold, between the row values' crossings
        ts, vs = [start], [threshold]
        for j in range(k0, k1 + 1):
            if value[j] > threshold:
                ts.append(t[j])
                vs.append(value[j])
        if k1 + 1 < n and value[k1] > threshold:
            ts.append(_crossing(t[k1], t[k1 + 1], value[k1], value[k1 + 1], threshold))
            vs.append(threshold)
        impulse = float(np.sum(0.5 * (np.add(vs[1:], vs[:-1])) * np.diff(ts))) if len(ts) > 1 else 0.0
        out.append(Impact(float(start), float(t[kp]), float(peak[kp]), float(max(t[kp] - start, 0.0)), impulse))
    return out


def impact_statistics(t, values, peaks, names, threshold=None):
    """ProbeImpacts per probe; values, peaks (rows, probes); threshold (Pa): one for all probes, a
    list, or None (default_threshold of each)."""
    values, peaks = np.atleast_2d(values), np.atleast_2d(peaks)
    out = []
    for i, name in enumerate(names):
        thr = threshold[i] if isinstance(threshold, (list, tuple, np.ndarray)) else threshold
        thr = default_threshold(values[:, i]) if thr is None else float(thr)
        k = int(np.argmax(peaks[:, i]))
        out.append(ProbeImpacts(name, thr, float(peaks[k, i]), float(t[k]),
                                find_impacts(t, values[:, i], peaks[:, i], thr)))
    return out


def write_impacts_csv(path, stats):
    """One row per impact (probe, times, peak, rise time, impulse); a probe without impacts gets a row
    of its peak alone."""
    import csv

    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["probe", "threshold_Pa", "t_start_s", "t_peak_s", "peak_Pa", "rise_time_s", "impulse_Pa_s"])
        for s in stats:
            rows = s.impacts or [None]
            for imp in rows:
                if imp is None:
                    w.writerow([s.name, f"{s.threshold_Pa:.6g}", "", f"{s.t_peak_s:.6g}", f"{s.peak_Pa:.6g}", "", ""])
                else:
                    w.writerow([s.name, f"{s.threshold_Pa:.6g}", f"{imp.t_start_s:.6g}", f"{imp.t_peak_s:.6g}",
                                f"{imp.peak_Pa:.6g}", f"{imp.rise_time_s:.6g}", f"{imp.impulse_Pa_s:.6g}"])
    return path
