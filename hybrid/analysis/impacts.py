"""Impact statistics of pressure probe histories: the peaks that stand above a threshold.

Input per probe: the rows of a run, each with the peak P_k (the largest sub-step pressure since
the row before, so that a short impact between rows is not lost) and, where the run recorded it,
the probe's wetness W_k (the largest liquid volume fraction of the probe's cell over the same
sub-steps). One sampling, the rows' P_k, gives the threshold, the peaks and the impulse.

The threshold is T = m + max(5 s, F):
  m   the median of P;
  s   (q90 - q10) / 2.563, the standard deviation a Gaussian record with those deciles has (the few
      rows of impacts hardly move the deciles). A Gaussian record exceeds m + 5 s with
      probability 2.9e-7 a row (a linear multisine sea is near Gaussian); a sinusoid of amplitude
      A, for which s = 0.742 A, never reaches m + A;
  F   the floor, a rise no sloshing without impact needs: IMPACT_FLOOR rho_l g H, H the tank's
      height (0.1 rho_l g H: 31.6 kPa in the FPSO's 32.23 m tanks, 0.69 kPa in a 0.7 m model tank).
      So a flat record does not turn its noise into impacts, nor a gas record its transients.
A user threshold (impact_threshold_Pa, where a design rule gives one) replaces T.

An impact is a run of rows with P_k > T during which the probe was wet (W >= 0.5 in one of its
rows; a record without wetness is taken as wet). For each:
  peak_Pa       the largest P_k in it, at t_peak_s (the row that holds it: resolution one row);
  rise_time_s   from the up-crossing of T (interpolated between rows) to t_peak_s;
  impulse_Pa_s  the integral of P - T over the time P > T (trapezoids of the rows, the crossings
                interpolated): the impulse above the threshold, not of the whole pressure.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

IMPACT_FLOOR = 0.1          # of rho_l g H: the smallest rise above the record's median that counts
SIGMAS = 5.0                # the statistical part of the threshold, in robust standard deviations
WET = 0.5                   # liquid fraction of the probe's cell that makes it wet
_DECILES_PER_SIGMA = 2.5631  # (q90 - q10) of a unit Gaussian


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
    wet: bool | None = None          # whether the probe was ever wet (None: the record has no wetness)

    def line(self):
        head = f"{self.name}: peak {self.peak_Pa / 1e3:.4g} kPa at t = {self.t_peak_s:.4g} s"
        if self.wet is False:
            return f"{head}; never wet, no impacts"
        if not self.impacts:
            return f"{head}; no impact above {self.threshold_Pa / 1e3:.4g} kPa"
        big = max(self.impacts, key=lambda i: i.peak_Pa)
        return (f"{head}; {len(self.impacts)} impact(s) above {self.threshold_Pa / 1e3:.4g} kPa, the largest "
                f"{big.peak_Pa / 1e3:.4g} kPa, rise {big.rise_time_s:.3g} s, impulse above the threshold "
                f"{big.impulse_Pa_s / 1e3:.4g} kPa s")


def impact_floor(liquid_density, g, height):
    """F (Pa): the floor of the threshold's rise above the median for a tank `height` m high."""
    return IMPACT_FLOOR * liquid_density * g * height


def default_threshold(peak, floor=0.0):
    """T = m + max(5 s, floor) of a probe's row peaks (Pa)."""
    v = np.asarray(peak, float)
    m = float(np.median(v))
    q10, q90 = np.percentile(v, [10.0, 90.0])
    return m + max(SIGMAS * (q90 - q10) / _DECILES_PER_SIGMA, float(floor))


def _crossing(t0, t1, v0, v1, level):
    return t0 + (level - v0) / (v1 - v0) * (t1 - t0) if v1 != v0 else t0


def find_impacts(t, peak, threshold, wet=None):
    """The impacts (Impact) of one probe's rows: t (s), peak (Pa), wet (liquid fraction, or None)."""
    t, peak = np.asarray(t, float), np.asarray(peak, float)
    wet_rows = np.ones(t.size, bool) if wet is None else np.asarray(wet, float) >= WET
    above = peak > threshold
    out = []
    k, n = 0, len(t)
    while k < n:
        if not above[k]:
            k += 1
            continue
        k0 = k
        while k < n and above[k]:
            k += 1
        k1 = k - 1                                    # rows k0 .. k1
        if not wet_rows[k0:k1 + 1].any():
            continue
        start = t[0] if k0 == 0 else _crossing(t[k0 - 1], t[k0], peak[k0 - 1], peak[k0], threshold)
        ts, vs = [start], [0.0]
        ts += list(t[k0:k1 + 1])
        vs += list(peak[k0:k1 + 1] - threshold)
        if k1 + 1 < n:
            ts.append(_crossing(t[k1], t[k1 + 1], peak[k1], peak[k1 + 1], threshold))
            vs.append(0.0)
        impulse = float(np.sum(0.5 * np.add(vs[1:], vs[:-1]) * np.diff(ts)))
        kp = k0 + int(np.argmax(peak[k0:k1 + 1]))
        out.append(Impact(float(start), float(t[kp]), float(peak[kp]), float(max(t[kp] - start, 0.0)), impulse))
    return out


def impact_statistics(t, peaks, names, threshold=None, wet=None, floor=0.0):
    """ProbeImpacts per probe. peaks (rows, probes) Pa; wet (rows, probes) liquid fraction or None;
    threshold (Pa): one for all probes, a list, or None (default_threshold of each); floor (Pa):
    one or a list, the floor of the default threshold's rise (impact_floor)."""
    peaks = np.asarray(peaks, float).reshape(len(t), -1)
    wet = None if wet is None else np.asarray(wet, float).reshape(len(t), -1)
    out = []
    for i, name in enumerate(names):
        thr = threshold[i] if isinstance(threshold, (list, tuple, np.ndarray)) else threshold
        fl = floor[i] if isinstance(floor, (list, tuple, np.ndarray)) else floor
        thr = default_threshold(peaks[:, i], fl) if thr is None else float(thr)
        w = None if wet is None else wet[:, i]
        k = int(np.argmax(peaks[:, i]))
        out.append(ProbeImpacts(name, thr, float(peaks[k, i]), float(t[k]), find_impacts(t, peaks[:, i], thr, w),
                                None if w is None else bool(np.any(w >= WET))))
    return out

