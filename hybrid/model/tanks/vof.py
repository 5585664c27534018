"""A tank as a vof2d section driven by the ship: transverse (beam seas: sway, heave, roll) or
longitudinal (head seas: surge, heave, pitch).

The section's plane and its point C (on the tank's centre line, at the ship's reference point
in that plane) are those of TankGeometry.plane_map; C is the section's moment centre, so the
returned moment is about it, and J^T takes the loads to the ship's reference point. Loads per
metre times the out-of-plane length; the frozen contents' load (the same mass, centroid and
rigid inertia, taken from the section's own initial density field, so that its weight cancels
to round-off) is subtracted.
"""
from __future__ import annotations

import math

import numpy as np

from hybrid.input.limits import InputError
from vof2d import AIR, Fluid, Tank, TankMotion
from vof2d.linear import start_on_linear_response

from ..ship import ShipState
from . import TankBase


def _rot(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s], [s, c]])


class VofTank(TankBase):
    kind = "vof"

    @property
    def substeps(self):
        return self.tank.steps

    def __init__(self, geometry, *, g=9.81, cells=(48, 34), viscosity=1.0e-6, cfl=0.4, plane="transverse",
                 max_substep=None):
        self.geometry, self.plane, self.g = geometry, plane, g
        s = geometry.spec
        breadth, self.width, xc = geometry.plane_size(plane)
        self.J = geometry.plane_map(plane)
        self.centre = (xc, geometry.reference_height)
        try:
            self.tank = Tank(breadth, s.height, geometry.depth, cells, liquid=Fluid(s.liquid_density, viscosity),
                             gas=AIR, g=g, cfl=cfl, max_substep=max_substep, moment_centre=self.centre,
                             pressure_probes=s.pressure_probes)
        except ValueError as e:                  # the section cannot be built from these settings
            raise InputError(f"tank {s.name!r} VOF section (vof_cells {list(cells)}): {e}") from None
        t = self.tank
        rho = t.density()
        cell = t.dx * t.dy
        X, Y = np.meshgrid(t.x_c, t.y_c, indexing="ij")
        self.mass = float(rho.sum() * cell)
        self.centroid = np.array([np.sum(rho * X), np.sum(rho * Y)]) * cell / self.mass
        # rigid inertia about the centroid: cells plus their own dx^2 + dy^2 over 12
        self.inertia = float(np.sum(rho * ((X - self.centroid[0]) ** 2 + (Y - self.centroid[1]) ** 2)) * cell
                             + self.mass * (t.dx**2 + t.dy**2) / 12.0)

    def _motion(self, s):
        """TankMotion of the section from the ship state (linear kinematics of the ship at C)."""
        q, qd, qdd = self.J @ s.x, self.J @ s.v, self.J @ s.a
        return TankMotion.about_centre((qdd[0], qdd[1]), self.centre, q[2], qd[2], qdd[2])

    def _frozen(self, m: TankMotion):
        """Load (F_h, F_v, M about C) of the frozen contents, inertial axes of the plane, per metre."""
        R = _rot(m.phi)
        rg = R @ self.centroid                       # O -> G, inertial
        a_g = np.asarray(m.a_origin) + m.phi_ddot * np.array([-rg[1], rg[0]]) - m.phi_dot**2 * rg
        f = self.mass * (np.array([0.0, -self.g]) - a_g)
        lever = R @ (self.centroid - np.asarray(self.centre))
        moment = lever[0] * f[1] - lever[1] * f[0] - self.inertia * m.phi_ddot
        return f, moment

    def advance(self, dt, s0, s1):
        m1 = self._motion(s1)
        loads = self.tank.advance(dt, self._motion(s0), m1)
        f = _rot(m1.phi) @ np.array([loads.force_x, loads.force_y])
        f0, mom0 = self._frozen(m1)
        return self.J.T @ (np.array([f[0] - f0[0], f[1] - f0[1], loads.moment - mom0]) * self.width)

    def start_periodic(self, omega, x, modes=60, tank_damping_ratio=0.0):
        """Start the section at t = 0 on the linear periodic solution for the ship's harmonic motion
        x (6,) complex (exp(+i w t)): the odd modes' surface and flow (vof2d.linear.start_on_linear_response)
        for the section's sway and heel, the modes damped by tank_damping_ratio (of critical)."""
        q = self.J @ np.asarray(x, complex)
        start_on_linear_response(self.tank, omega, -omega**2 * q[0], q[2], self._motion(ShipState.harmonic(omega, x)),
                                 centre_height=self.centre[1], g=self.g, damping_ratio=tank_damping_ratio,
                                 modes=modes)

    @property
    def pressure_names(self):
        return [f"p{i + 1}" for i in range(len(self.tank.pressure_probes))]

    @property
    def impact_floor_Pa(self):
        """The floor of the impact threshold at this section's probes (hybrid.analysis.impacts.impact_floor)."""
        from hybrid.analysis.impacts import impact_floor

        return impact_floor(self.geometry.spec.liquid_density, self.g, self.geometry.spec.height)

    def pressures(self):
        """(value Pa, peak Pa, wet) at the section's pressure probes (vof2d.Tank.take_pressures)."""
        return self.tank.take_pressures(wetness=True)

    def probes(self):
        L = self.tank.breadth
        e = self.tank.surface_elevation([-0.5 * L + 1e-9, 0.5 * L - 1e-9])
        # tank x = ship y (transverse: x = -L/2 is starboard) or ship x (longitudinal: aft)
        names = ("starboard", "port") if self.plane == "transverse" else ("aft", "fore")
        return {f"eta_{names[0]}_m": float(e[0]), f"eta_{names[1]}_m": float(e[1])}
