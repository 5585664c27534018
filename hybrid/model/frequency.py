"""The frequency-domain coupled solution (seed 002 eq. 18 with eq. 15; seed 001 eq. 15):

    [-w^2 (M + A(w)) + i w (B(w) + B_visc) + C + T_tank(w)] x = F(w)

on any frequency grid, the coefficients interpolated between BEM frequencies by cubic splines,
T_tank the linear tanks' 6x6 matrices at w (zero for frozen liquid). exp(+i w t) amplitudes per
metre of wave amplitude.
"""
from __future__ import annotations

import numpy as np

from hybrid.hydro.coefficients import excitation, radiation_coefficients

from .ship import Ship


def response(ship: Ship, omega, heading_deg, tanks=()):
    """Complex RAOs (n_omega, 6): m/m for translations, rad/m for rotations."""
    w = np.atleast_1d(np.asarray(omega, float))
    db = ship.database
    a, b = radiation_coefficients(db, w)
    f = excitation(db, w, heading_deg)
    out = np.zeros((w.size, 6), complex)
    for i, wi in enumerate(w):
        z = (-wi**2 * (ship.mass_matrix + a[i]) + 1j * wi * (b[i] + ship.linear_damping) + ship.stiffness)
        for tank in tanks:
            z = z + tank.frequency_matrix(wi)
        out[i] = np.linalg.solve(z, f[i])
    return out
