"""When a regular-wave run has its answer, and what kind of answer it is: one rule for every
regular run (`hybrid run`, `rao`, `compare`, the benchmarks and the grid study).

A response is judged to SETTLE_REL of its amplitude or, where it is small (a trough), to an
absolute floor: SETTLE_FLOOR_DEG_PER_M per metre of wave for a rotation, SETTLE_FLOOR_M_PER_M of
the wave amplitude for a translation. The grid study judges grids to twice these (GRID_PEAK_REL,
GRID_TROUGH_DEG_PER_M): a run's own uncertainty takes at most half of the grid's tolerance.

The record after the ramp is cut into back-to-back windows of `fit_periods` wave periods, ending
at its last sample, and each window gives the forced harmonic (hybrid.analysis.rao.harmonic_fit). A run is

  settled   when its windows agree within the tolerance: with two or three windows the last two
            (the answer the last window, its uncertainty their difference), with four or more
            every window of the later half about their mean (the answer that mean, its
            uncertainty the largest departure from it);
  beating   when the later windows circle a stable value without a trend (a free sloshing or roll
            mode beating with the forced response; it dies out only as fast as the tank damps,
            which at full scale is slowly): the answer is that value, fitted with the beat
            (`beat_fit`), its uncertainty the fit's 95 % interval (where one beat does not fit
            them, the mean of the later windows and Student's t over them), and the band the
            half range the windows swing by;
  growing   when the windows' amplitude trends, up or down (the 95 % interval of a straight
            line's slope through the later windows excludes zero, scipy.stats.linregress, and the
            trend over them exceeds the tolerance): no steady answer yet; the growth per period
            is given (negative: decaying), and the last window is the answer so far;
  short     with fewer than two windows after the ramp, or two or three that disagree.

A run's record is read after FIRST_READ_WINDOWS windows and then after every further window
(READ_EVERY_WINDOWS), and the run ends at the first reading that has its answer: reading every
second window instead left a run that had its answer going on for up to a window more (on the
90 runs of the three `hybrid rao` commands, 8 % of their CPU: benchmarks/reading_cadence.py).
A beating run has its answer once its interval is within the tolerance; a growing run has none
until it stops growing. The longest a run goes on (`max_duration_for`) follows from what it must
resolve: eight windows (a trend or a mean over the later four), and for each free mode of the
coupled system the shorter of the time its transient takes to decay to SETTLE_REL and three
periods of its beat with the wave, the longest over the modes; never more than the case's
max_duration, which is the cap. A beating run without its answer there goes on until its later
half holds BEAT_TURNS turns of the beat it shows (`Reading.needs`), within the cap; a run still
growing there ends there (`stop_at`), reported as growing, without an answer (going on to the
cap gave one of the four slow 18 % runs, 0.57 rad/s, its answer, for 1.5 times its CPU:
benchmarks/settling.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .rao import harmonic_fit, responding

SETTLE_REL = 0.01                # of a response's amplitude
SETTLE_FLOOR_DEG_PER_M = 0.01    # a rotation's absolute tolerance, deg per metre of wave amplitude
SETTLE_FLOOR_M_PER_M = 0.0005    # a translation's, m per metre of wave amplitude
GRID_PEAK_REL = 2 * SETTLE_REL
GRID_TROUGH_DEG_PER_M = 2 * SETTLE_FLOOR_DEG_PER_M
STATES = ("settled", "beating", "growing", "short")
MIN_TREND_WINDOWS = 4            # windows a trend or a mean is judged over, at least
BEATS = 3                        # periods of the beat with the nearest free mode a run may take
BEAT_TURNS = 2                   # turns of its own beat a beating run's later half is given to hold
FIRST_READ_WINDOWS = 2           # windows after the ramp (or a periodic start) before a run is first read
READ_EVERY_WINDOWS = 1           # and the windows between readings after that


def tolerance(x, amplitude, rel=SETTLE_REL):
    """(6,) absolute tolerance of each DOF's complex amplitude x (m or rad), for a wave of
    `amplitude` m: rel of |x|, and at least the floor (scaled by rel / SETTLE_REL)."""
    floor = np.array([SETTLE_FLOOR_M_PER_M] * 3 + [math.radians(SETTLE_FLOOR_DEG_PER_M)] * 3) * amplitude
    return np.maximum(rel * np.abs(x), floor * rel / SETTLE_REL)


def windows(t, x, omega, periods, since=None):
    """(centres (n,), fits (n, 6) complex): back-to-back windows of `periods` wave periods ending at
    t[-1], oldest first, none starting before `since` (default t[0])."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    T = 2 * math.pi / omega
    w = periods * T
    since = t[0] if since is None else since
    n = int((t[-1] - since) / w + 1e-6)
    centres, fits = [], []
    for j in range(n, 0, -1):
        lo, hi = t[-1] - j * w, t[-1] - (j - 1) * w
        sel = (t >= lo - 1e-9) & (t <= hi + 1e-9) if j == 1 else (t >= lo - 1e-9) & (t < hi - 1e-9)
        centres.append(0.5 * (lo + hi))
        fits.append(harmonic_fit(t[sel], x[sel], omega))
    return np.asarray(centres), np.asarray(fits, complex).reshape(len(fits), *x.shape[1:])


@dataclass
class Reading:
    """What a record says at its end: the state (STATES), the answer x (6,) complex (m or rad per
    the run's wave), its uncertainty (6,) (95 % for a mean, the last change for a settled run), the
    band (6,) the windows swing by (half range), the growth per wave period of the responding
    DOF that grows fastest (relative; 0 if none), how many windows it rests on, and whether the
    answer is within the tolerance (`done`)."""
    state: str
    x: np.ndarray
    uncertainty: np.ndarray
    band: np.ndarray = field(default_factory=lambda: np.zeros(6))
    growth_per_period: float = 0.0
    windows: int = 0
    done: bool = False
    change: float = math.inf      # the last two windows' largest change, in units of the tolerance times SETTLE_REL
    analysed_periods: int = 0     # wave periods the answer rests on, ending at the record's end
    beat: float = 0.0             # rad/s: a beating run's beat (of the DOF furthest from its tolerance)

    def needs(self):
        """s: how long a record must be for its later half to hold BEAT_TURNS turns of its beat (a
        beating run without its answer), else 0."""
        if self.state != "beating" or self.done or self.beat <= 0:
            return 0.0
        return 2 * BEAT_TURNS * 2 * math.pi / self.beat

    def record(self, amplitude):
        """What a run file keeps of it (per metre of wave amplitude)."""
        return {"state": self.state, "settled": self.done, "window_change": self.change,
                "uncertainty_per_m": self.uncertainty / amplitude, "band_per_m": self.band / amplitude,
                "growth_per_period": self.growth_per_period}

    def summary(self, dof=3, amplitude=1.0):
        """One line for a rotation DOF in deg/m."""
        a = math.degrees(abs(self.x[dof])) / amplitude
        u = math.degrees(self.uncertainty[dof]) / amplitude
        out = f"{self.state}: {a:.4g} +- {u:.2g} deg/m"
        if self.state == "beating":
            out += f" (windows swing +- {math.degrees(self.band[dof]) / amplitude:.2g})"
        if self.state == "growing":
            out += f" (growing {100 * self.growth_per_period:+.2f} % per period)"
        return out + f", {self.windows} windows"


def read(t, x, omega, amplitude, periods, since=None, rel=SETTLE_REL):
    """The Reading of a regular run's record (t (n,), x (n, 6)) in a wave of `amplitude` m, judged
    to `rel` of each response (and its floor; rel 0: never done)."""
    from scipy import stats

    T = 2 * math.pi / omega
    c, X = windows(t, x, omega, periods, since)
    n = len(c)
    if n and not np.all(np.isfinite(X)):
        raise ValueError(f"the record at omega = {omega:g} rad/s holds non-finite motions: no answer to read")
    if n < 2:
        last = X[-1] if n else np.full(6, np.nan + 0j)
        return Reading("short", last, np.full(6, np.inf), windows=n, analysed_periods=n * periods)
    last, prev = X[-1], X[-2]
    mask = responding(last)
    if not mask.any():                            # nothing moves: every DOF is judged, to its floor
        mask[:] = True
    tol, tol0 = tolerance(last, amplitude, rel), tolerance(last, amplitude)
    diff = np.abs(last - prev)
    change = float(np.max((diff / tol0)[mask])) * SETTLE_REL
    later = X[n // 2:] if n // 2 >= MIN_TREND_WINDOWS else X[-MIN_TREND_WINDOWS:] if n >= MIN_TREND_WINDOWS else X
    cl = c[-len(later):]
    mean = later.mean(axis=0)
    band = 0.5 * (np.abs(later).max(axis=0) - np.abs(later).min(axis=0))
    used = len(later) * periods
    within = (lambda e: rel > 0 and bool(np.all(e[mask] <= tol[mask])))
    growth = 0.0
    if len(later) >= MIN_TREND_WINDOWS:
        for d in np.flatnonzero(mask):
            fit = stats.linregress(cl, np.abs(later[:, d]))
            half = stats.t.ppf(0.975, len(cl) - 2) * fit.stderr
            if abs(fit.slope) > half and abs(fit.slope) * (cl[-1] - cl[0]) > tol0[d]:
                rate = fit.slope * T / max(abs(mean[d]), 1e-300)
                growth = float(rate) if abs(rate) > abs(growth) else growth
    if growth:
        return Reading("growing", last, np.maximum(diff, np.abs(last - mean)), band, growth, n, False, change, periods)
    if len(later) < MIN_TREND_WINDOWS:          # too few windows for a mean: the last two must agree
        if within(diff):
            return Reading("settled", last, diff, windows=n, done=True, change=change, analysed_periods=2 * periods)
        return Reading("short", last, np.full(6, np.inf), band, windows=n, change=change, analysed_periods=periods)
    spread = np.abs(later - mean).max(axis=0)
    if within(spread):
        return Reading("settled", mean, spread, band, 0.0, n, True, change, used)
    xb, unc, dws = np.empty(6, complex), np.empty(6), np.zeros(6)
    # where the windows do not fit one beat (two slow processes, a drift), the mean of the later
    # windows with Student's t over them: wider, as it treats the windows as independent
    t_mean = stats.t.ppf(0.975, len(later) - 1) * np.std(later, axis=0, ddof=1) / math.sqrt(len(later))
    for d in range(6):
        xb[d], unc[d], dws[d] = beat_fit(cl, later[:, d], periods * T)
        if not math.isfinite(unc[d]):
            xb[d], unc[d] = mean[d], t_mean[d]
    worst = np.flatnonzero(mask)[int(np.argmax((unc / tol0)[mask]))]
    return Reading("beating", xb, unc, band, 0.0, n, within(unc), change, used, beat=float(dws[worst]))


def beat_fit(c, X, window):
    """(X, its 95 % uncertainty, dw) of window fits X_j at centres c_j that circle a steady answer as a
    free mode beats with the forced one: X_j = X + B exp(i dw c_j), dw (rad/s) the beat, chosen by
    least squares between a fifth of a turn over the record and the windows' Nyquist rate
    (pi / window); X and B then follow linearly. The uncertainty is Student's t (2 n - 6 degrees
    of freedom: X, B, dw and the search for dw) times the standard error of X (its complex
    spread) from the residual scatter. A beat slower than one turn over the record is not resolved
    (X and B are then not separable): infinite uncertainty."""
    from scipy import optimize, stats

    c = np.asarray(c, float) - np.mean(c)
    X = np.asarray(X, complex)
    n = len(c)
    span = c[-1] - c[0] + window
    dof = 2 * n - 6
    if dof < 1:
        return complex(np.mean(X)), math.inf, 0.0

    def solve(dw):
        A = np.stack([np.ones(n), np.exp(1j * dw * c)], axis=1)
        coef, *_ = np.linalg.lstsq(A, X, rcond=None)
        return A, coef, float(np.sum(np.abs(X - A @ coef) ** 2))

    grid = np.linspace(0.2 * 2 * math.pi / span, math.pi / window, 80)
    k = int(np.argmin([solve(g)[2] for g in grid]))
    best = optimize.minimize_scalar(lambda g: solve(g)[2], bounds=(grid[max(k - 1, 0)], grid[min(k + 1, 79)]),
                                    method="bounded")
    A, coef, ss = solve(best.x)
    if best.x * span < 2 * math.pi:
        return complex(coef[0]), math.inf, float(best.x)
    cov = np.linalg.pinv(A.conj().T @ A)
    se = math.sqrt(ss / dof * max(cov[0, 0].real, 0.0))
    return complex(coef[0]), float(stats.t.ppf(0.975, dof) * se), float(best.x)


def nearest(omega, modes):
    """The frequency (rad/s) of the one of `modes` ((rad/s, damping ratio) pairs) nearest omega, or None."""
    return float(min((m for m, _ in modes), key=lambda m: abs(m - omega))) if len(modes) else None


def stop_at(reading, limit, cap, ramp=0.0):
    """s: where a regular run whose record reads `reading` ends (see the module's text): its limit
    (max_duration_for), later for a beating run whose beat needs it, never after the cap."""
    return min(max(limit, ramp + reading.needs()), cap)


def next_reading(reading, at, every, limit, cap, ramp=0.0):
    """s: when a regular run read as `reading` at `at` s is read again (every `every` s, never past
    stop_at's end), or None: it ends here (its answer within the tolerance, or at its end)."""
    end = stop_at(reading, limit, cap, ramp)
    if reading.done or at >= end:
        return None
    return min(at + every, end)


def replay(t, x, omega, amplitude, periods, first, every, limit, cap, since=None, rel=SETTLE_REL):
    """(s, Reading): where a regular run whose whole record is (t, x) would have ended under this
    module's rule (its last sample's time), read first at `first` s and then as next_reading
    says, and its reading there; each reading sees the record as the run held it then (up to the
    first sample at or after the reading's time). For a record made under another reading rule,
    it must reach that time."""
    t = np.asarray(t, float)
    tiny = 1e-6 * (t[1] - t[0])
    at = first
    while True:
        k = min(int(np.searchsorted(t, at - tiny)), len(t) - 1)
        r = read(t[:k + 1], x[:k + 1], omega, amplitude, periods, since, rel)
        nxt = next_reading(r, at, every, limit, cap, 0.0 if since is None else since)
        if nxt is None:
            return float(t[k]), r
        at = nxt


def max_duration_for(omega, periods, modes, cap, ramp=0.0):
    """s: the longest a run at omega goes on (see the module's text), after the ramp, at most cap:
    2 * MIN_TREND_WINDOWS windows, and the longest over the free modes (rad/s, damping ratio) of
    the shorter of the time its transient takes to decay to SETTLE_REL (ln(1 / SETTLE_REL) /
    (zeta w)) and BEATS periods of its beat with the wave (2 pi / |w - omega|)."""
    T = 2 * math.pi / omega
    need = 2 * MIN_TREND_WINDOWS * periods * T
    for wk, zeta in modes:
        decay = math.log(1 / SETTLE_REL) / (zeta * wk) if zeta > 0 else math.inf
        beat = BEATS * 2 * math.pi / abs(wk - omega) if wk != omega else math.inf
        need = max(need, min(decay, beat))
    return min(ramp + need, cap)
