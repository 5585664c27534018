"""RAO analysis of time histories, downstream of the runs: the harmonic fit of a regular-wave
run, the window-to-window test of whether it has settled, the cross-spectral estimate of an
irregular or multisine run, and the peaks and troughs of a curve. Nothing here runs a simulation.

Regular waves: a least-squares fit of c0 + c1 t + Re(X exp(i w t)) to each DOF over whole periods
(c1 takes the slow drift of the unrestrained surge, sway and yaw); when a run has its answer, and
what kind of answer it is, is hybrid.analysis.settling's.
"""
from __future__ import annotations

import math

import numpy as np

from irf import DOFS

ROTATIONS = (3, 4, 5)


def harmonic_fit(t, y, omega):
    """Complex amplitude X (exp(+i w t)) of y over t, with a constant and a linear trend removed.
    y may be (n,) or (n, k); NaN where fewer than the fit's four unknowns are sampled (a run too
    short to hold its window)."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    if len(t) < 4:
        return np.full(y.shape[1:], np.nan + 0j)
    tc = t - t.mean()
    basis = np.stack([np.ones_like(t), tc, np.cos(omega * t), np.sin(omega * t)], axis=1)
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return coef[2] - 1j * coef[3]


def window_fits(t, x, omega, periods):
    """X over the last `periods` periods and over the `periods` before them."""
    T = 2 * math.pi / omega
    end = t[-1]
    last = t >= end - periods * T - 1e-9
    prev = (t >= end - 2 * periods * T - 1e-9) & (t < end - periods * T - 1e-9)
    return harmonic_fit(t[last], x[last], omega), harmonic_fit(t[prev], x[prev], omega)


def responding(X, tol=0.01):
    """DOFs whose amplitude is above tol of the largest of their kind (translations, rotations)."""
    a = np.abs(X)
    out = np.zeros(6, bool)
    for group in ((0, 1, 2), ROTATIONS):
        g = list(group)
        out[g] = a[g] > tol * max(a[g].max(), 1e-300)
    return out


PEAK_PROMINENCE = 0.01       # of the curve's largest value: a peak or trough must stand out by this much


def peaks_and_troughs(omega, amplitude, prominence=PEAK_PROMINENCE):
    """Interior local maxima and minima of a sampled RAO curve, as they are in the samples: lists of
    (omega, value, resolution), resolution the larger sample spacing beside it (the true extremum
    lies within it of the sample). A wiggle that stands out by less than `prominence` of the
    curve's largest value is not a peak or trough, and no peak is below that fraction either
    (scipy.signal.find_peaks)."""
    from scipy.signal import find_peaks

    w, a = np.asarray(omega, float), np.asarray(amplitude, float)
    if len(a) < 3 or not np.any(a > 0):
        return [], []
    floor = prominence * float(np.max(a))
    out = []
    for sign in (1, -1):
        ks, _ = find_peaks(sign * a, prominence=floor)
        if sign > 0:
            ks = ks[a[ks] >= floor]
        out.append([(float(w[k]), float(a[k]), float(max(w[k + 1] - w[k], w[k] - w[k - 1]))) for k in ks])
    return out[0], out[1]


def cross_spectral_rao(t, eta, x, *, segment=None, overlap=0.5, window="hann"):
    """H(w) = S_eta_x / S_eta_eta (Welch) and the coherence |S_eta_x|^2 / (S_eta_eta S_xx), on
    one-sided frequencies in rad/s. eta (n,), x (n, k). For a periodic sea give its period as the
    segment, window "boxcar" and overlap 0: every bin is then a harmonic, without leakage."""
    from scipy.signal import csd, welch

    dt = float(t[1] - t[0])
    nper = int(round(segment / dt)) if segment else min(len(t), 4096)
    kw = dict(fs=1.0 / dt, nperseg=nper, noverlap=int(overlap * nper), window=window, axis=0)
    f, s_ee = welch(eta, **kw)
    _, s_xx = welch(x, **kw)
    # scipy's csd(a, b) averages conj(A) B: with numpy's FFT sign, B / A is the exp(+i w t) transfer
    _, s_ex = csd(eta[:, None], x, **kw)
    h = s_ex / s_ee[:, None]
    coh = np.abs(s_ex) ** 2 / (s_ee[:, None] * s_xx)
    w = 2 * np.pi * f
    return w, h, coh, s_ee / (2 * np.pi)


# what linear theory allows, with a wide margin: beyond it a run's answer is not to be believed
IMPLAUSIBLE_FACTOR = 10.0            # times the frequency-domain amplitude, per DOF
IMPLAUSIBLE_FLOOR = (0.05, 0.05, 0.05, math.radians(0.1), math.radians(0.1), math.radians(0.1))  # m/m, rad/m
IMPLAUSIBLE_ROTATION = 0.5           # rad (29 deg): the deck edge of a wall-sided hull is long under


def implausible(rao, linear_rao, rotations=None):
    """Why a regular run's RAO (6,) cannot be believed against the linear frequency-domain RAO
    (6,) of the same ship (None if it can): a DOF more than IMPLAUSIBLE_FACTOR times above it (and
    above a floor), or a roll or pitch of the record beyond IMPLAUSIBLE_ROTATION. rotations: the
    largest |roll| and |pitch| of the record, rad."""
    why = []
    for i in range(6):
        limit = IMPLAUSIBLE_FACTOR * abs(linear_rao[i]) + IMPLAUSIBLE_FLOOR[i]
        if abs(rao[i]) > limit:
            scale, unit = (180 / math.pi, "deg/m") if i in ROTATIONS else (1.0, "m/m")
            why.append(f"{DOFS[i]} {scale * abs(rao[i]):.3g} {unit} against {scale * abs(linear_rao[i]):.3g} in "
                       f"the frequency domain")
    for name, value in zip(("roll", "pitch"), rotations or ()):
        if value > IMPLAUSIBLE_ROTATION:
            why.append(f"{name} reached {math.degrees(value):.0f} deg (beyond {math.degrees(IMPLAUSIBLE_ROTATION):.0f})")
    return "; ".join(why) or None
