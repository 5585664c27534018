"""HydroDatabase to WAMIT's output files STEM.1, STEM.3 and STEM.hst (the inverse of irf.readers.wamit),
and motion RAOs to WAMIT's .4 file.

WAMIT's nondimensional coefficients, as its manual defines them and the reader reads them back:
A_ij / (rho L^k), B_ij / (rho L^k omega), X_i / (rho g A L^m), C_ij / (rho g L^k') with k = 3, 4, 5
for translation-translation, translation-rotation and rotation-rotation pairs, m = 2 for forces and
3 for moments, k' = 2 + (i a rotation) + (j a rotation); L is ULEN. The period PER = 2 pi / omega,
PER = 0 the infinite-frequency added mass. WAMIT's time dependence is exp(+i omega t), the
project's: complex amplitudes are written as they are; BETA is the heading in degrees (the
direction the waves travel to, from +x towards +y). Numbers carry 7 significant digits, as WAMIT
writes them (E14.7 here): a round trip keeps about 1e-7 of each coefficient.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..database import HydroDatabase


def _rot(i):
    return i >= 3


def _k(i, j):
    return 3 + _rot(i) + _rot(j)


def write_wamit(db: HydroDatabase, stem, *, ulen=1.0):
    """STEM.1, STEM.3 (if the database has headings) and STEM.hst of `db`; returns the paths."""
    if ulen <= 0:
        raise ValueError(f"ulen must be > 0, got {ulen}")
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    rho, g, e = db.rho, db.g, "{:14.6E}".format
    lines = []
    if db.added_mass_inf is not None:
        for i in range(6):
            for j in range(6):
                if db.added_mass_inf[i, j] != 0.0:
                    lines.append(f"{e(0.0)} {i + 1:5d} {j + 1:5d} {e(db.added_mass_inf[i, j] / (rho * ulen ** _k(i, j)))}")
    for n, w in enumerate(db.omega):
        for i in range(6):
            for j in range(6):
                a, b = db.added_mass[n, i, j], db.radiation_damping[n, i, j]
                if a != 0.0 or b != 0.0:
                    s = rho * ulen ** _k(i, j)
                    lines.append(f"{e(2 * np.pi / w)} {i + 1:5d} {j + 1:5d} {e(a / s)} {e(b / (s * w))}")
    out = [stem.with_name(stem.name + ".1")]
    out[0].write_text("\n".join(lines) + "\n")
    if db.headings_deg.size:
        lines = []
        for n, w in enumerate(db.omega):
            for h, beta in enumerate(db.headings_deg):
                for i in range(6):
                    x = db.excitation_force[n, h, i] / (rho * g * ulen ** (3 if _rot(i) else 2))
                    lines.append(f"{e(2 * np.pi / w)} {e(beta)} {i + 1:5d} {e(abs(x))} {e(np.degrees(np.angle(x)))} "
                                 f"{e(x.real)} {e(x.imag)}")
        out.append(stem.with_name(stem.name + ".3"))
        out[-1].write_text("\n".join(lines) + "\n")
    lines = [f"{i + 1:5d} {j + 1:5d} {e(db.hydrostatic_stiffness[i, j] / (rho * g * ulen ** (2 + _rot(i) + _rot(j))))}"
             for i in range(6) for j in range(6)]
    out.append(stem.with_name(stem.name + ".hst"))
    out[-1].write_text("\n".join(lines) + "\n")
    return out


def write_wamit_rao(path, omega, headings_deg, rao, *, ulen=1.0):
    """A WAMIT .4 file (motion RAOs): PER BETA I Mod Pha Re Im per line, with WAMIT's
    nondimensional motions xi_i / A for translations and xi_i L / A for rotations (rad; L is
    ULEN), exp(+i omega t) as WAMIT's and the project's. rao: (n_omega, n_heading, 6) complex,
    per metre of wave amplitude (rad/m for rotations); headings in degrees as BETA."""
    rao = np.asarray(rao, complex)
    e = "{:14.6E}".format
    lines = []
    for n, w in enumerate(omega):
        for h, beta in enumerate(headings_deg):
            for i in range(6):
                x = rao[n, h, i] * (ulen if _rot(i) else 1.0)
                lines.append(f"{e(2 * np.pi / w)} {e(beta)} {i + 1:5d} {e(abs(x))} {e(np.degrees(np.angle(x)))} "
                             f"{e(x.real)} {e(x.imag)}")
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)
