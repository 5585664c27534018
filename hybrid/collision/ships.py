"""The 6-DOF equations of motion of a ship model in its own axes at G (seed 000 Appendix A),
with optional sloshing masses along its surge (Appendix B).

State of one ship: R (G in inertial axes, z up, m), Euler angles (roll, pitch, yaw; rad,
seed 000 eq. 9), nu = (u, v, w, p, q, r) in ship axes, and per sloshing mode its displacement
s_n relative to the tank and its rate. Kinetic energy

    T = 1/2 nu^T M nu + sum_n m_n u s_n' + 1/2 sum_n m_n s_n'^2

with M = diag(m + a_1, m + a_2, m + a_3, I_x + a_4, I_y + a_5, I_z + a_6) (the liquid's mass
is in m, its modes carry m_n of it; seed 000 eq. B.1 in relative coordinates). Two forms of
the velocity terms:

- "kirchhoff": P' + Omega x P = F,  H' + Omega x H + u x P = G with (P, H) the momenta of T
  (Kirchhoff's equations of a body in ideal fluid, Munk moment included). The kinetic energy
  changes only by the work of F, G and the sloshing springs and dampers, and d/dt (T_R P) =
  T_R F exactly: the tests use this;
- "seed": eq. A.5 as printed, diag(m_i) (Omega x u) and Omega x (I Omega), which conserves
  neither when the added masses differ between directions.

Sway drag: the cross-flow drag of the hull, 1/2 rho C_D L T |v| v, the one dissipative
hydrodynamic force kept (radiation damping and resistance are left out).

Hydrostatics: linear springs on heave, roll and pitch (potential 1/2 C (z^2, phi^2, theta^2)),
applied as generalised forces through the Euler-rate map, so the potential is exact.
"""
from __future__ import annotations

import numpy as np

from .case import ShipModel


def cross(a, b):
    """a x b of two 3-vectors (np.cross costs ten times more on vectors this small)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def rotation(eul):
    """T of seed 000 eq. 9: ship axes -> inertial axes for Euler angles (phi, theta, psi)."""
    ph, th, ps = eul
    cf, sf, ct, st, cp, sp = np.cos(ph), np.sin(ph), np.cos(th), np.sin(th), np.cos(ps), np.sin(ps)
    return np.array([[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
                     [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
                     [-st, ct * sf, ct * cf]])


def euler_rates(eul):
    """E with (phi', theta', psi') = E (p, q, r)."""
    ph, th = eul[0], eul[1]
    cf, sf, ct, tt = np.cos(ph), np.sin(ph), np.cos(th), np.tan(th)
    return np.array([[1.0, sf * tt, cf * tt], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])


class ShipBody:
    """One ship: its constant generalised mass matrix over (nu, s'), springs and dampers."""

    def __init__(self, model: ShipModel, rho, g, *, slosh_mass=(), slosh_stiffness=(), slosh_damping=(),
                 coupling="kirchhoff", sway_drag=0.0):
        if coupling not in ("kirchhoff", "seed"):
            raise ValueError(f"coupling must be 'kirchhoff' or 'seed', got {coupling!r}")
        self.model, self.coupling = model, coupling
        self.m_n = np.asarray(slosh_mass, float)
        self.k_n = np.asarray(slosh_stiffness, float)
        self.c_n = np.asarray(slosh_damping, float)
        self.J = self.m_n.size
        diag = np.concatenate([[model.mass] * 3, model.inertia]) + model.added_mass
        n = 6 + self.J
        M = np.zeros((n, n))
        M[:6, :6] = np.diag(diag)
        M[0, 6:] = M[6:, 0] = self.m_n
        M[6:, 6:] = np.diag(self.m_n)
        self.M, self.M_inv = M, np.linalg.inv(M)
        self.restoring = model.restoring(rho, g)
        # cross-flow drag of the hull moving sideways, 1/2 rho C_D L T |v| v (N s^2/m^2 here)
        self.sway_drag = 0.5 * rho * sway_drag * model.length * model.draught
        self.size = 12 + 2 * self.J

    def split(self, y):
        J = self.J
        return y[0:3], y[3:6], y[6:12], y[12:12 + J], y[12 + J:12 + 2 * J]

    def initial_state(self, R, eul, nu):
        y = np.zeros(self.size)
        y[0:3], y[3:6], y[6:12] = R, eul, nu
        return y

    def momenta(self, y):
        _, _, nu, _, sd = self.split(y)
        return self.M @ np.concatenate([nu, sd])

    def derivative(self, y, z0, force, moment):
        """dy/dt for the external force and moment (ship axes, about G); z0 the still-water
        height of G. Also returns the power dissipated by the slosh dampers and the sway drag."""
        R, eul, nu, s, sd = self.split(y)
        u, om = nu[:3], nu[3:]
        T = rotation(eul)
        E = euler_rates(eul)
        c33, c44, c55 = self.restoring
        f = force + T.T @ np.array([0.0, 0.0, -c33 * (R[2] - z0)])
        g = moment - E.T @ np.array([c44 * eul[0], c55 * eul[1], 0.0])
        rhs = np.zeros(6 + self.J)
        if self.coupling == "kirchhoff":
            p = self.M @ np.concatenate([nu, sd])
            rhs[:3] = f - cross(om, p[:3])
            rhs[3:6] = g - cross(om, p[3:6]) - cross(u, p[:3])
        else:
            d = np.diag(self.M)
            rhs[:3] = f - d[:3] * cross(om, u)
            rhs[3:6] = g - cross(om, d[3:6] * om)
        rhs[6:] = -self.k_n * s - self.c_n * sd
        drag = self.sway_drag * abs(nu[1]) * nu[1]
        rhs[1] -= drag
        zdot = self.M_inv @ rhs
        dy = np.empty_like(y)
        dy[0:3] = T @ u
        dy[3:6] = E @ om
        dy[6:12] = zdot[:6]
        dy[12:12 + self.J] = sd
        dy[12 + self.J:] = zdot[6:]
        return dy, float(np.sum(self.c_n * sd**2) + drag * nu[1])

    def energy(self, y, z0):
        """Kinetic plus potential (hydrostatic and sloshing springs), J."""
        R, eul, nu, s, sd = self.split(y)
        zz = np.concatenate([nu, sd])
        c33, c44, c55 = self.restoring
        return float(0.5 * zz @ self.M @ zz + 0.5 * np.sum(self.k_n * s**2)
                     + 0.5 * (c33 * (R[2] - z0) ** 2 + c44 * eul[0] ** 2 + c55 * eul[1] ** 2))

    def inertial_momentum(self, y):
        """Linear momentum of ship, added mass and liquid in inertial axes (kg m/s)."""
        return rotation(y[3:6]) @ self.momenta(y)[:3]
