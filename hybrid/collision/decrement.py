"""The sloshing decrement of a tank after the impact, measured on a vof2d section, and its fit.

Seed 000 takes delta = ln(X1 / X2) from the first two wave crests at the front bulkhead (eq. 12)
and plots it against h_w/l_T and u0 (Fig. 11, values not in the text). Here each wet tank is a
vof2d section (tank length across) stopped the way the collision stops it: a half-sine surge
deceleration lasting the first contact and taking off the speed the striking ship loses in it
(both from the mass-spring run of that test), then held at constant speed, so the sloshing
decays freely. Two measures over the first and second natural period after the impact:

- eq. (12) as the paper: X1, X2 the largest elevations at a probe 5 % of l_T from the fore wall
  (in a shallow tank the impact wave steepens into a bore, whose run-up is no amplitude of a
  linear mode: X2 can exceed X1 although the energy falls);
- the equivalent linear oscillator's: delta = 1/2 ln(E1 / E2), E_k the liquid's mechanical
  energy (kinetic + potential above rest) averaged over period k, which does not depend on the
  phase or on the wave's shape. The fit uses this one.

The fit delta = c0 + c1 h_w/l_T + c2 u0 (least squares) is what the case's [sloshing]
log_decrement_fit takes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vof2d import AIR, Fluid, Tank, TankMotion

from .case import CollisionCase, CollisionTank, CollisionTest
from .run import run_collision
from .sloshing import graham_rodriguez


@dataclass
class DecrementRun:
    test: str
    tank: str
    fill_ratio: float
    u0: float
    speed_loss: float              # m/s taken off in the pulse
    pulse: float                   # s
    crests: tuple                  # (X1, X2) m
    delta_crests: float            # eq. (12) from the crests
    delta: float                   # from the energy, 1/2 ln(E1 / E2)
    t: np.ndarray
    eta_fore: np.ndarray
    energy: np.ndarray


def stop_pulse(case: CollisionCase, test: CollisionTest):
    """(speed lost by the striking ship over the first contact m/s, the contact's duration s),
    from the mass-spring run of the test."""
    res = run_collision(case, test, "linear", duration=0.3)
    _, duration = res.first_peak()
    i = int(np.searchsorted(res.t, duration))
    return float(test.u0 - res.u_striking[i]), float(duration)


def measure(tank: CollisionTank, speed_loss, pulse, *, cells, g=9.81, periods=2.0, dt=2.0e-3, viscosity=1.0e-6):
    period = graham_rodriguez(tank.water_mass, tank.length, tank.depth, g=g).periods[0]
    t = Tank(tank.length, tank.height, tank.depth, cells, liquid=Fluid(tank.density, viscosity), gas=AIR, g=g)
    amp = 0.5 * math.pi * speed_loss / pulse

    def motion(tt):
        # tank x = the ship's forward axis: the deceleration is an acceleration of -amp sin(...)
        a = -amp * math.sin(math.pi * tt / pulse) if tt < pulse else 0.0
        return TankMotion(a_origin=(a, 0.0))

    ts, eta, energy = [], [], []
    x_probe = 0.45 * tank.length
    pe_rest = t.potential_energy()
    while t.t < pulse + periods * period - 1e-12:
        t.advance(dt, motion(t.t), motion(t.t + dt))
        ts.append(t.t)
        eta.append(t.surface_elevation([x_probe])[0])
        energy.append(t.kinetic_energy() + t.potential_energy() - pe_rest)
    ts, eta, energy = np.array(ts), np.array(eta), np.array(energy)
    w1 = (ts >= pulse) & (ts < pulse + period)
    w2 = (ts >= pulse + period) & (ts < pulse + 2 * period)
    x1, x2 = float(np.max(eta[w1])), float(np.max(eta[w2]))
    d_crest = math.log(x1 / x2) if x1 > 0 and x2 > 0 else math.nan
    e1, e2 = float(np.mean(energy[w1])), float(np.mean(energy[w2]))
    d_energy = 0.5 * math.log(e1 / e2) if e1 > 0 and e2 > 0 else math.nan
    return (x1, x2), d_crest, d_energy, ts, eta, energy


def measure_tests(case: CollisionCase, tests, *, cells=None, progress=None):
    cells = tuple(cells or case.sloshing.vof_cells)
    out = []
    for test in tests:
        if not test.wet:
            continue
        loss, pulse = stop_pulse(case, test)
        for tank in case.tanks_for(test):
            crests, d_crest, delta, ts, eta, energy = measure(tank, loss, pulse, cells=cells, g=case.g)
            out.append(DecrementRun(test.name, tank.name, tank.fill_ratio, test.u0, loss, pulse, crests, d_crest, delta,
                                    ts, eta, energy))
            if progress:
                progress(out[-1])
    return out


def fit(runs):
    """(c0, c1, c2) of delta = c0 + c1 h_w/l_T + c2 u0 and the rms residual."""
    ok = [r for r in runs if math.isfinite(r.delta)]
    if len(ok) < 3:
        raise ValueError("need at least three finite decrements to fit delta(h_w/l_T, u0)")
    X = np.array([[1.0, r.fill_ratio, r.u0] for r in ok])
    y = np.array([r.delta for r in ok])
    c, *_ = np.linalg.lstsq(X, y, rcond=None)
    return tuple(float(v) for v in c), float(np.sqrt(np.mean((X @ c - y) ** 2)))
