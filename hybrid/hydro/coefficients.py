"""Frequency-domain coefficients of the database at any frequency: smooth (cubic-spline) interpolation.

One place for it, used by the frequency-domain solver and by the waves' excitation forces.
Outside the BEM frequency range there is nothing to interpolate from: a clear error.
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

from hybrid.input.limits import InputError
from irf import HydroDatabase


class FrequencyRangeError(InputError):
    """A frequency outside the database."""


def within_database(db: HydroDatabase, omega):
    """omega (array) inside the database's frequencies, or FrequencyRangeError saying which is not."""
    w = np.atleast_1d(np.asarray(omega, float))
    lo, hi = db.omega[0], db.omega[-1]
    bad = w[(w < lo * (1 - 1e-9)) | (w > hi * (1 + 1e-9))]
    if bad.size:
        raise FrequencyRangeError(f"omega = {bad[0]:.4g} rad/s is outside the database's {lo:.4g}-{hi:.4g} rad/s; "
                                  "choose frequencies inside it or extend [bem] omega_ranges")
    return np.clip(w, lo, hi)


def heading_index(db: HydroDatabase, heading_deg):
    d = np.abs((db.headings_deg - heading_deg + 180.0) % 360.0 - 180.0)
    i = int(np.argmin(d))
    if not d[i] <= 1e-6:                # NaN too
        raise InputError(f"heading {heading_deg} deg is not in the database (it has "
                         f"{', '.join(f'{h:g}' for h in db.headings_deg)} deg); add it to [bem] headings_deg")
    return i


def radiation_coefficients(db: HydroDatabase, omega):
    """(A, B) at omega: arrays (n, 6, 6)."""
    w = within_database(db, omega)
    a = CubicSpline(db.omega, db.added_mass, axis=0)(w)
    b = CubicSpline(db.omega, db.radiation_damping, axis=0)(w)
    return a, b


def excitation(db: HydroDatabase, omega, heading_deg):
    """Complex excitation force per metre of wave amplitude at omega, (n, 6), exp(+i w t)."""
    w = within_database(db, omega)
    f = db.excitation_force[:, heading_index(db, heading_deg), :]
    return CubicSpline(db.omega, f.real, axis=0)(w) + 1j * CubicSpline(db.omega, f.imag, axis=0)(w)
