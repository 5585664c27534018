"""The ship's Cummins equation and its fixed-step integrator.

    (M + A_inf) x'' + mu(t) + B_v x' + B_q |x4'| x4' + C x = F_wave(t) + F_tank(t) + F_ext(t)

about the case's reference point, DOFs surge, sway, heave, roll, pitch, yaw. mu is the radiation
memory of irf (convolution or state space), whose current-step term is taken implicitly.
Newmark's average-acceleration rule (trapezoidal, second order, no numerical damping): the
step solves one 6x6 system with a matrix factorised once. The quadratic roll damping, if any,
is taken with the velocity predicted from the last step.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import lu_factor, lu_solve

from hybrid.hydro.coefficients import radiation_coefficients
from hybrid.hydro.radiation import RadiationModel, roll_natural_frequency
from hybrid.input.limits import InputError
from irf import HydroDatabase


def skew(d):
    return np.array([[0.0, -d[2], d[1]], [d[2], 0.0, -d[0]], [-d[1], d[0], 0.0]])


def rigid_mass_matrix(mass, centroid, inertia_centroid):
    """6x6 mass matrix about the reference point of a rigid mass whose centroid is at `centroid`
    (m, relative to the point) with inertia tensor `inertia_centroid` about its centroid."""
    d = np.asarray(centroid, float)
    S = skew(d)
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[:3, 3:] = -mass * S
    M[3:, :3] = mass * S
    M[3:, 3:] = np.asarray(inertia_centroid, float) - mass * S @ S
    return M


def weight_stiffness(mass, centroid, g):
    """Restoring of a weight at `centroid` (relative to the reference point) in roll and pitch:
    -m g z (a weight above the point lowers both)."""
    C = np.zeros((6, 6))
    C[3, 3] = C[4, 4] = -mass * g * centroid[2]
    return C


@dataclass
class Ship:
    mass_matrix: np.ndarray          # (6, 6) kg, kg m, kg m^2 about the reference point
    added_mass_inf: np.ndarray       # (6, 6)
    stiffness: np.ndarray            # (6, 6) N/m, N, N m
    linear_damping: np.ndarray       # (6, 6) viscous, kg/s ...
    radiation: RadiationModel
    database: HydroDatabase
    quadratic_roll_damping: float = 0.0      # N m s^2
    roll_damping_ratio: float = 0.0
    notes: dict = field(default_factory=dict)

    @classmethod
    def from_database(cls, db: HydroDatabase, radiation: RadiationModel, *, roll_damping_ratio=0.0,
                      roll_linear_damping=0.0, roll_quadratic_damping=0.0):
        """The ship of a database (its mass matrix carries the frozen tank liquid).

        roll_damping_ratio gamma: B44v = 2 gamma sqrt((I44 + A44(w_n)) C44) (seed 002 eq. 15), with
        w_n the undamped roll natural frequency without tanks (roll alone, on the BEM curve);
        roll_linear_damping adds a dimensional coefficient (N m s)."""
        if roll_damping_ratio < 0 or roll_linear_damping < 0 or roll_quadratic_damping < 0:
            raise InputError("roll damping must be >= 0")
        if not db.hydrostatic_stiffness[3, 3] > 0:
            gm = float(db.meta.get("gm_transverse_m", "nan"))
            raise InputError(f"the hull has no roll stiffness (C44 = {db.hydrostatic_stiffness[3, 3]:.4g} N m, GM "
                             f"{gm:.3g} m): it capsizes; lower [mass] KG")
        bv = np.zeros((6, 6))
        notes = {}
        if roll_damping_ratio > 0:
            wn = roll_natural_frequency(db, sway_coupled=False)
            if wn is None:
                raise InputError("the roll natural frequency is outside the database; cannot set the "
                                 "roll damping ratio (give roll_linear_damping instead)")
            a44 = radiation_coefficients(db, wn)[0][0, 3, 3]
            bv[3, 3] = 2.0 * roll_damping_ratio * np.sqrt((db.inertia_matrix[3, 3] + a44) * db.hydrostatic_stiffness[3, 3])
            notes.update(roll_natural_frequency_rad_s=wn, b44_visc=bv[3, 3])
        bv[3, 3] += roll_linear_damping
        return cls(db.inertia_matrix.copy(), radiation.added_mass_inf.copy(), db.hydrostatic_stiffness.copy(),
                   bv, radiation, db, roll_quadratic_damping, roll_damping_ratio, notes)

    def with_cargo(self, mass, centroid, inertia_centroid, sign=+1.0):
        """A copy with a rigid mass added (sign +1) or taken out (-1), its weight moved to or from
        the reference point so that the displacement stays (ballast at the reference point)."""
        M = self.mass_matrix + sign * rigid_mass_matrix(mass, centroid, inertia_centroid)
        M[:3, :3] -= sign * mass * np.eye(3)            # the ballast swapped at the reference point
        C = self.stiffness + sign * weight_stiffness(mass, centroid, self.database.g)
        return Ship(M, self.added_mass_inf, C, self.linear_damping, self.radiation, self.database,
                    self.quadratic_roll_damping, self.roll_damping_ratio, dict(self.notes))


@dataclass
class ShipState:
    t: float
    x: np.ndarray
    v: np.ndarray
    a: np.ndarray

    @classmethod
    def harmonic(cls, omega, x, t=0.0):
        """The state at t of the harmonic motion Re(x exp(i w t)), x (6,) complex."""
        z = np.asarray(x, complex) * np.exp(1j * omega * t)
        return cls(t, z.real.copy(), (1j * omega * z).real, (-omega**2 * z).real)


class CumminsIntegrator:
    """Fixed step dt. step(f) returns the trial state at t + dt for the total external force f
    at t + dt, without committing it; commit(state) makes it the current one."""

    def __init__(self, ship: Ship, dt, memory="convolution"):
        if not (dt > 0 and np.isfinite(dt)):
            raise ValueError(f"time step must be a finite number > 0 s, got {dt}")
        self.ship, self.dt = ship, float(dt)
        self.memory = ship.radiation.memory(dt, memory)
        h = self.dt
        self._m = ship.mass_matrix + ship.added_mass_inf
        self._b = ship.linear_damping + self.memory.implicit_matrix
        self._lu = lu_factor(self._m + 0.5 * h * self._b + 0.25 * h * h * ship.stiffness)
        self._started = False

    def start(self, x0=None, v0=None, f0=None, periodic=None):
        """Initial displacement and velocity (e.g. a free-decay test); the acceleration follows.
        periodic (omega, X): start on the harmonic motion Re(X exp(i w t)) instead, as if it had
        gone on for ever (the radiation memory holds its past velocities). Once, before the first
        step."""
        if self._started:
            raise RuntimeError("start() comes once, before the first step")
        self._started = True
        if periodic is not None:
            omega, amp = periodic
            self.state = ShipState.harmonic(omega, amp)
            self.memory.start(self.state.v, periodic=(omega, 1j * omega * np.asarray(amp, complex)))
            self._v_prev = ShipState.harmonic(omega, amp, -self.dt).v
            return
        x0 = np.zeros(6) if x0 is None else np.asarray(x0, float)
        v0 = np.zeros(6) if v0 is None else np.asarray(v0, float)
        f0 = np.zeros(6) if f0 is None else np.asarray(f0, float)
        self.memory.start(v0)
        s = self.ship
        a0 = np.linalg.solve(self._m, f0 - s.linear_damping @ v0 - s.stiffness @ x0 - self._quadratic(v0))
        self.state = ShipState(0.0, x0.copy(), v0.copy(), a0)
        self._v_prev = v0.copy()

    def _quadratic(self, v):
        q = np.zeros(6)
        if self.ship.quadratic_roll_damping:
            q[3] = self.ship.quadratic_roll_damping * abs(v[3]) * v[3]
        return q

    def step(self, f):
        s, h = self.state, self.dt
        v_pred = 2.0 * s.v - self._v_prev                 # for the explicit quadratic damping
        x_star = s.x + h * s.v + 0.25 * h * h * s.a
        v_star = s.v + 0.5 * h * s.a
        rhs = (f - self.memory.history() - self._b @ v_star - self.ship.stiffness @ x_star
               - self._quadratic(v_pred))
        a1 = lu_solve(self._lu, rhs, check_finite=False)   # the step checks the motion it makes
        return ShipState(s.t + h, x_star + 0.25 * h * h * a1, v_star + 0.5 * h * a1, a1)

    def commit(self, new: ShipState):
        self.memory.advance(new.v)
        self._v_prev = self.state.v
        self.state = new
