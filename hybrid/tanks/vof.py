"""A tank as a vof2d transverse section driven by the ship (beam seas: sway, heave, roll).

The section's plane is the ship's (y, z) plane seen from aft... precisely: tank x = ship y
(to port), tank y = ship z, and the section's counter-clockwise angle is the ship's roll.
Its origin O is the centre of the tank bottom; the moment centre is the ship's reference point
(fixed in the tank), so the returned moment is already about it. Loads per metre times the
tank length; the frozen contents' load (the same mass, centroid and rigid inertia, taken from
the section's own initial density field, so its weight cancels to round-off) is subtracted.
"""
from __future__ import annotations

import math

import numpy as np

from vof2d import AIR, Fluid, Tank, TankMotion


def _rot(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s], [s, c]])


class VofTank:
    kind = "vof"

    def __init__(self, geometry, *, g=9.81, cells=(48, 34), viscosity=1.0e-6, cfl=0.4):
        self.geometry = geometry
        s = geometry.spec
        self.length = s.length
        # the ship's reference point in tank coordinates
        self.centre = (-float(geometry.lever[1]), geometry.reference_height)
        self.tank = Tank(s.breadth, s.height, geometry.depth, cells, liquid=Fluid(s.liquid_density, viscosity),
                         gas=AIR, g=g, cfl=cfl, moment_centre=self.centre)
        self.g = g
        t = self.tank
        rho = t.density()
        cell = t.dx * t.dy
        X, Y = np.meshgrid(t.x_c, t.y_c, indexing="ij")
        self.mass = float(rho.sum() * cell)
        self.centroid = np.array([np.sum(rho * X), np.sum(rho * Y)]) * cell / self.mass
        # rigid inertia about the centroid: cells plus their own dx^2 + dy^2 over 12
        self.inertia = float(np.sum(rho * ((X - self.centroid[0]) ** 2 + (Y - self.centroid[1]) ** 2)) * cell
                             + self.mass * (t.dx**2 + t.dy**2) / 12.0)
        self.last = None

    def _motion(self, s):
        """TankMotion of the section from the ship state (linear kinematics of the ship)."""
        d = self.geometry.lever                     # O - R, ship axes
        a = s.a
        ay = a[1] + d[0] * a[5] - d[2] * a[3]
        az = a[2] + d[1] * a[3] - d[0] * a[4]
        return TankMotion((float(ay), float(az)), float(s.x[3]), float(s.v[3]), float(a[3]))

    def _frozen(self, m: TankMotion):
        """Load (F_y, F_z, M about R) of the frozen contents, inertial (ship) axes, per metre."""
        R = _rot(m.phi)
        rg = R @ self.centroid                       # O -> G, inertial
        a_g = np.asarray(m.a_origin) + m.phi_ddot * np.array([-rg[1], rg[0]]) - m.phi_dot**2 * rg
        f = self.mass * (np.array([0.0, -self.g]) - a_g)
        lever = R @ (self.centroid - np.asarray(self.centre))
        moment = lever[0] * f[1] - lever[1] * f[0] - self.inertia * m.phi_ddot
        return f, moment

    def advance(self, dt, s0, s1):
        m0, m1 = self._motion(s0), self._motion(s1)
        loads = self.tank.advance(dt, m0, m1)
        f = _rot(m1.phi) @ np.array([loads.force_x, loads.force_y])
        f0, mom0 = self._frozen(m1)
        df, dm = (f - f0) * self.length, (loads.moment - mom0) * self.length
        x_lever = self.geometry.lever[0]
        out = np.zeros(6)
        out[1], out[2], out[3] = df[0], df[1], dm
        out[5] = x_lever * df[0]
        out[4] = -x_lever * df[1]
        self.last = loads
        return out

    def probes(self):
        b = self.geometry.spec.breadth
        e = self.tank.surface_elevation([-0.5 * b + 1e-9, 0.5 * b - 1e-9])
        # tank x = ship y: x = -b/2 is the starboard wall
        return {"eta_starboard_m": float(e[0]), "eta_port_m": float(e[1])}
