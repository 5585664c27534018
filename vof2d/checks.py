"""Forced harmonic runs of a tank with their steady phasors: what the tests and the validation
report compare with linear theory (vof2d.linear)."""
import numpy as np

from .tank import Tank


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
    basis = np.column_stack([f(wk * ts) for wk in (w, w1, w3) for f in (np.sin, np.cos)])[sel]

    def phasor(y):
        c, *_ = np.linalg.lstsq(basis, y[sel], rcond=None)
        return c[1] - 1j * c[0]
    return phasor(eta), phasor(fx), w
