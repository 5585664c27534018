"""HydroDatabase to a Capytaine dataset and its NetCDF file (the inverse of irf.readers.capytaine).

Capytaine's layout: added_mass and radiation_damping on (omega, radiating_dof, influenced_dof),
excitation_force on (omega, wave_direction, influenced_dof) in Capytaine's time convention
exp(-i omega t) (the project's amplitudes conjugated here, once), wave_direction in rad, the
infinite-frequency added mass as the row omega = inf, hydrostatic_stiffness and inertia_matrix on
(influenced_dof, radiating_dof), rho, g, water_depth, forward_speed as scalars and the rotation
centre, centre of mass and displaced volume beside. The file is written with Capytaine's
separate_complex_values, so capytaine.io.xarray.merge_complex_values reads it back.
"""
from __future__ import annotations

import numpy as np

from ..database import HydroDatabase

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def to_capytaine(db: HydroDatabase):
    """An xarray.Dataset of `db` in Capytaine's layout and conventions."""
    import xarray as xr

    omega = np.asarray(db.omega, float)
    a, b = db.added_mass, db.radiation_damping
    if db.added_mass_inf is not None:
        omega = np.append(omega, np.inf)
        a = np.concatenate([a, db.added_mass_inf[None]])
        b = np.concatenate([b, np.zeros((1, 6, 6))])
    # project (omega, i influenced, j radiating) -> Capytaine (omega, radiating, influenced)
    rad = ("omega", "radiating_dof", "influenced_dof")
    f = np.conj(db.excitation_force)
    if db.added_mass_inf is not None:
        f = np.concatenate([f, np.full((1,) + f.shape[1:], np.nan + 0j)])
    data = {"added_mass": (rad, np.swapaxes(a, 1, 2)), "radiation_damping": (rad, np.swapaxes(b, 1, 2)),
            "excitation_force": (("omega", "wave_direction", "influenced_dof"), f),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), db.hydrostatic_stiffness),
            "inertia_matrix": (("influenced_dof", "radiating_dof"), db.inertia_matrix),
            "rotation_center": (("point",), db.reference_point), "center_of_mass": (("point",), db.center_of_gravity),
            "disp_volume": ((), db.displaced_volume)}
    coords = {"omega": omega, "radiating_dof": list(DOFS), "influenced_dof": list(DOFS),
              "wave_direction": np.radians(db.headings_deg), "point": ["x", "y", "z"], "rho": db.rho, "g": db.g,
              "water_depth": db.water_depth, "forward_speed": 0.0, "body_name": db.name}
    return xr.Dataset(data, coords=coords, attrs={"convention": "exp(-i omega t) (Capytaine's)",
                                                 "written_by": "irf.writers.capytaine"})


def write_capytaine_netcdf(db: HydroDatabase, path):
    """`db` as a Capytaine NetCDF file (complex values separated as Capytaine separates them)."""
    from capytaine.io.xarray import separate_complex_values

    separate_complex_values(to_capytaine(db)).to_netcdf(path)
    return path
