"""The analysis half of benchmarks/settling.py: each rule applied to the stored long records at
every time a run could have stopped (hybrid.timedomain.runs.run_regular reads a record after two windows and
then after every window: hybrid.analysis.settling.replay; records/settling_18pc*.txt were made when it
read every second window)."""
from __future__ import annotations

import math
from pathlib import Path

import h5py
import numpy as np

from hybrid.analysis.rao import harmonic_fit, responding, window_fits
from hybrid.analysis.settling import FIRST_READ_WINDOWS, READ_EVERY_WINDOWS, read, replay
from hybrid.timedomain.recorded import recorded_time

PERIODS = 5          # the case's fit_periods
OLD_TOL = 0.01


def window_change(x_last, x_prev, omega, amplitude, g=9.81, floor=0.05):
    """The rule before issue 26 (hybrid.analysis.rao until then): the largest window-to-window change of a
    responding DOF, relative to its amplitude or, if larger, to `floor` of the wave's own scale: the
    amplitude for translations, the deep-water wave slope k a = omega^2 a / g for rotations. Without
    the floor a DOF the wave hardly moves never settles to 1 % of itself: in beam seas the FPSO's
    yaw (2-4 % of the roll, 0.02 k a, driven by the difference between its two tanks) kept
    changing 13-200 % window to window, and held runs whose roll had settled to 0.2 % to their
    maximum duration."""
    k = omega**2 / g
    scale = np.array([amplitude] * 3 + [k * amplitude] * 3)
    mask = responding(x_last)
    den = np.maximum(np.abs(x_last), floor * scale)
    return float(np.max(np.abs(x_last - x_prev)[mask] / den[mask]))


def load(path):
    with h5py.File(path, "r") as f:
        return (np.array(recorded_time(f)), np.array(f["x"]), float(f.attrs["input_omega_rad_s"]),
                float(f.attrs["input_amplitude_m"]), float(f.attrs.get("cpu_s", f.attrs.get("cpu_time_s", math.nan))),
                bool(f.attrs.get("complete", False)))


def free_mode_fit(t, x, omega, since, n_modes=3):
    """The forced harmonic fitted over [since, t_end] together with the record's free modes: the
    largest peaks of the residual's spectrum that a record this long resolves from omega (each an
    undamped sinusoid over the fit; the full-scale sections hardly damp)."""
    from scipy.signal import find_peaks, periodogram

    sel = t >= since
    tt, xx = t[sel], x[sel, 3]
    X0 = harmonic_fit(tt, xx, omega)
    res = xx - np.real(X0 * np.exp(1j * omega * tt))
    res = res - np.polyval(np.polyfit(tt - tt.mean(), res, 1), tt - tt.mean())
    dt = tt[1] - tt[0]
    f, p = periodogram(res, fs=1 / dt, nfft=16 * len(res))
    w = 2 * np.pi * f
    span = tt[-1] - tt[0]
    ok = (np.abs(w - omega) > 2 * 2 * np.pi / span) & (w > 0.1) & (w < 3.0)
    ks, _ = find_peaks(np.where(ok, p, 0.0))
    ks = ks[np.argsort(p[ks])[::-1]][:n_modes]
    ks = [k for k in ks if p[k] > 0.05 * p[ks[0]]] if len(ks) else []
    cols = [np.ones_like(tt), tt - tt.mean(), np.cos(omega * tt), np.sin(omega * tt)]
    for k in ks:
        cols += [np.cos(w[k] * tt), np.sin(w[k] * tt)]
    coef, *_ = np.linalg.lstsq(np.stack(cols, 1), xx, rcond=None)
    return coef[2] - 1j * coef[3], [float(w[k]) for k in ks]


def at(t, x, ts):
    keep = t <= ts + 1e-9
    return t[keep], x[keep]


def emulate_old(t, x, omega, a, cap=1500.0):
    """Where the window rule before issue 26 stopped (two windows within 1 %, else the case's
    1,500 s; checked after two windows and every two more, as run_regular did) and what it gave:
    (stop s, settled, roll deg/m)."""
    step = 2 * PERIODS * 2 * math.pi / omega
    ts = min(step, cap)
    while True:
        xl, xp = window_fits(*at(t, x, ts), omega, PERIODS)
        ok = window_change(xl, xp, omega, a) <= OLD_TOL
        if ok or ts >= cap:
            return ts, ok, math.degrees(abs(xl[3])) / a
        ts = min(ts + step, cap)


def emulate_new(t, x, omega, a, limit, cap=1500.0):
    """Where hybrid.timedomain.runs.run_regular now stops (the answer within the tolerance, else its limit,
    later for a beating run whose beat needs it: hybrid.analysis.settling.stop_at) and its Reading:
    (stop s, Reading), by the runs' own loop (hybrid.analysis.settling.replay)."""
    window = PERIODS * 2 * math.pi / omega
    return replay(t, x, omega, a, PERIODS, min(FIRST_READ_WINDOWS * window, limit), READ_EVERY_WINDOWS * window, limit,
                  cap)


def report(out, duration, cpu=None, limits=None):
    """The table of issue 26's point 2; limits: {omega: s} of hybrid.timedomain.runs.duration_limits."""
    print(f"{'omega':>6s} | {'3,000 s: state, roll deg/m':38s} | {'before: stop s, settled, roll, off':36s} | "
          f"{'after: stop s, state, roll +- 95 %, off':48s} | CPU s before, after")
    rows = []
    for path in sorted(Path(out).glob(f"*_t{duration:g}.h5")):
        t, x, omega, a, cpu_s, complete = load(path)
        if not complete:
            continue
        ref = read(t, x, omega, a, PERIODS)
        v_ref = math.degrees(abs(ref.x[3])) / a
        ts_o, ok_o, v_o = emulate_old(t, x, omega, a)
        limit = (limits or {}).get(round(omega, 4), 1500.0)
        ts_n, r = emulate_new(t, x, omega, a, limit)
        v_n, u_n = math.degrees(abs(r.x[3])) / a, math.degrees(r.uncertainty[3]) / a
        print(f"{omega:6.2f} | {ref.state:8s} {v_ref:.4f} +- {math.degrees(ref.uncertainty[3]) / a:.4f}"
              f"{'':14s} | {ts_o:5.0f} {str(ok_o):5s} {v_o:.4f} {100 * (v_o / v_ref - 1):+6.1f} %{'':7s} | "
              f"{ts_n:5.0f} {r.state:8s} {v_n:.4f} +- {u_n:.4f} {100 * (v_n / v_ref - 1):+6.1f} %{'':9s} | "
              f"{cpu_s * ts_o / t[-1]:5.0f} {cpu_s * ts_n / t[-1]:5.0f}")
        rows.append((omega, ref, (ts_o, ok_o, v_o), (ts_n, r), cpu_s, cpu_s * ts_o / t[-1], cpu_s * ts_n / t[-1]))
    if rows:
        before, after = sum(r[5] for r in rows), sum(r[6] for r in rows)
        print(f"CPU of the {len(rows)} runs: before {before:.0f} s, after {after:.0f} s ({100 * (after / before - 1):+.0f} %); "
              f"the {duration:.0f} s records {sum(r[4] for r in rows):.0f} s")
    return rows


def detail(out, duration):
    """Per record: the readings at a few lengths and the long free-mode fit beside them."""
    for path in sorted(Path(out).glob(f"*_t{duration:g}.h5")):
        t, x, omega, a, cpu_s, complete = load(path)
        print(f"omega {omega:.2f} rad/s, record {t[-1]:.0f} s{'' if complete else ' (not complete)'}, {cpu_s:.0f} s CPU")
        for ts in (600, 900, 1200, 1500, 2000, 2500, 3000):
            if ts > t[-1] + 1e-6:
                break
            keep = t <= ts + 1e-9
            r = read(t[keep], x[keep], omega, a, PERIODS)
            fm, md = free_mode_fit(t[keep], x[keep], omega, ts / 2)
            print(f"    to {ts:4d} s: {r.summary(3, a)}; one fit over the last half with the record's free modes "
                  f"({', '.join(f'{m:.3f}' for m in md)} rad/s): {math.degrees(abs(fm)) / a:.4f} deg/m")
