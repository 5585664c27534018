"""Forced harmonic runs of a tank with their steady phasors: what the tests and the validation
report compare with linear theory (vof2d.linear): from rest with a ramp (forced_response), or
started on the linear solution with pressure probes (periodic_sway)."""
import math

import numpy as np

from .frame import TankMotion
from .linear import odd_modes, start_on_linear_response
from .tank import Tank


def harmonic_fit(ts, y, w, free=(), constant=False):
    """Least-squares phasor(s) Z (signal = Re(Z exp(i w t))) at w of the samples y(ts) (a column
    each), fitted beside free oscillations at the frequencies `free` (and a constant): what the
    start leaves of the free modes does not leak into the forced harmonic."""
    cols = [np.ones_like(ts)] if constant else []
    cols += [f(wk * ts) for wk in (w, *free) for f in (np.cos, np.sin)]
    c, *_ = np.linalg.lstsq(np.column_stack(cols), y, rcond=None)
    k = 1 if constant else 0
    return c[k] - 1j * c[k + 1]


def ramped_harmonic(amp, w, ramp):
    """x(t) = amp r(t) sin(wt) with r a smoothstep from 0 to 1 over `ramp` s: (x, x', x'')."""
    def f(tt):
        s = min(tt / ramp, 1.0)
        r = s * s * (3 - 2 * s)
        dr = 6 * s * (1 - s) / ramp if tt < ramp else 0.0
        ddr = (6 - 12 * s) / ramp**2 if tt < ramp else 0.0
        sn, cs = np.sin(w * tt), np.cos(w * tt)
        return amp * r * sn, amp * (dr * sn + r * w * cs), amp * (ddr * sn + 2 * dr * w * cs - r * w * w * sn)
    return f


def forced_response(n, ratio, motion_of, amp, b=1.0, h=0.35, height=0.7, periods=10, moment_centre=(0.0, 0.0),
            signal="force_x", substeps=None):
    """Run a tank under motion_of(x, x', x'') (x the ramped harmonic), return least-squares phasors
    (exp(+i w t)) of the left-wall elevation and the force, the free modes 1 and 3 fitted away.
    substeps: at least this many tank sub-steps per period (default: the tank's own limits)."""
    k = np.pi / b
    w1 = np.sqrt(9.81 * k * np.tanh(k * h))
    w3 = np.sqrt(9.81 * 3 * k * np.tanh(3 * k * h))
    w = ratio * w1
    period = 2 * np.pi / w
    ramp = 2 * period
    x = ramped_harmonic(amp, w, ramp)
    t = Tank(b, height, h, cells=(n, int(round(n * height / b))), moment_centre=moment_centre,
             max_substep=None if substeps is None else period / substeps)
    dt = period / 40
    ts, eta, fx = [], [], []
    for _ in range(periods * 40):
        loads = t.advance(dt, motion_of(*x(t.t)), motion_of(*x(t.t + dt)))
        ts.append(t.t)
        eta.append(t.surface_elevation(-b / 2 + t.dx / 2)[0])
        fx.append(getattr(loads, signal))
    ts, eta, fx = map(np.array, (ts, eta, fx))
    sel = ts > ramp + 2 * period
    return harmonic_fit(ts[sel], eta[sel], w, (w1, w3)), harmonic_fit(ts[sel], fx[sel], w, (w1, w3)), w


def periodic_sway(n, ratio, probes, amp=0.001, b=1.0, h=0.35, height=0.7, periods=5, per_period=24, take_every=1,
                  start="linear"):
    """Sway amp sin(w t) at ratio w1 of a b x height tank with h of water, n x (height / b) n cells,
    started on the linear solution (vof2d.linear.start_on_linear_response) or, start="rest", with
    the liquid at rest in the tank, with pressure probes: (ts, values, peaks, loads (F_x, F_y, M)
    per row, w, w1). take_every k: the probes are read (take_pressures) every k-th step only; the
    other rows hold their last sub-step's pressure (pressure_at) and a NaN peak."""
    w1 = math.sqrt(odd_modes(b, h).omega2[0])
    w = ratio * w1

    def motion(tt):
        return TankMotion(a_origin=(-amp * w**2 * math.sin(w * tt), 0.0))

    t = Tank(b, height, h, (n, round(height / b * n)), initial_motion=motion(0.0), pressure_probes=probes)
    if start == "linear":
        start_on_linear_response(t, w, 1j * amp * w**2, 0.0, motion(0.0))
    elif start != "rest":
        raise ValueError(f"start must be 'linear' or 'rest', got {start!r}")
    dt = 2 * math.pi / w / per_period
    ts, values, peaks, loads = [], [], [], []
    for k in range(periods * per_period):
        lo = t.advance(dt, motion(t.t), motion(t.t + dt))
        if (k + 1) % take_every == 0:
            v, p = t.take_pressures()
        else:
            v, p = t.pressure_at(probes), np.full(len(probes), np.nan)
        ts.append(t.t)
        values.append(v)
        peaks.append(p)
        loads.append((lo.force_x, lo.force_y, lo.moment))
    return np.array(ts), np.array(values), np.array(peaks), np.array(loads), w, w1
