"""Capytaine datasets (xarray, in memory or NetCDF) to HydroDatabase.

Capytaine writes complex amplitudes as Re{X exp(-i w t)}; the project uses exp(+i w t),
so every complex amplitude is conjugated here, once. Its wave_direction (rad, direction
the waves travel to, from +x towards +y) becomes headings_deg with the same meaning.
omega = inf rows become added_mass_inf; omega = 0 rows are dropped (K(t) assumes B(0) = 0).
"""
from __future__ import annotations

import numpy as np

from ..database import HydroDatabase

_CPT_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def _dof_matrix(da, n_leading=None):
    """Reorder an (..., influenced_dof, radiating_dof) DataArray to the project's 6 DOFs;
    DOFs the dataset lacks are NaN."""
    lead = [d for d in da.dims if d not in ("influenced_dof", "radiating_dof")]
    shape = tuple(da.sizes[d] for d in lead) + (6, 6)
    out = np.full(shape, np.nan)
    inf = list(map(str, da.coords["influenced_dof"].values))
    rad = list(map(str, da.coords["radiating_dof"].values))
    arr = da.transpose(*lead, "influenced_dof", "radiating_dof").values
    for a, name_i in enumerate(inf):
        for b, name_j in enumerate(rad):
            if name_i in _CPT_DOFS and name_j in _CPT_DOFS:
                out[..., _CPT_DOFS.index(name_i), _CPT_DOFS.index(name_j)] = arr[..., a, b]
    return out


def _scalar(ds, name, default):
    if name in ds.coords or name in ds:
        v = np.asarray(ds[name].values).ravel()
        if v.size != 1:
            raise ValueError(f"the dataset has several values of {name} ({v}); select one first")
        return float(v[0])
    return default


def _vector(ds, name):
    if name in ds.coords or name in ds:
        return np.asarray(ds[name].values, float).reshape(3)
    return np.full(3, np.nan)


def from_capytaine(ds, name=None, meta=None):
    """HydroDatabase from a Capytaine dataset (as returned by BEMSolver.fill_dataset)."""
    if "omega" not in ds.dims:
        raise ValueError("the Capytaine dataset must have 'omega' as its frequency dimension")
    omega_all = np.asarray(ds["omega"].values, float)
    finite = np.isfinite(omega_all) & (omega_all > 0)
    order = np.argsort(omega_all[finite])
    idx = np.nonzero(finite)[0][order]
    a_all = _dof_matrix(ds["added_mass"])
    b_all = _dof_matrix(ds["radiation_damping"])
    a_inf = a_all[np.nonzero(np.isinf(omega_all))[0][0]] if np.any(np.isinf(omega_all)) else None

    if "excitation_force" in ds:
        ex = ds["excitation_force"].transpose("omega", "wave_direction", "influenced_dof")
        headings = np.degrees(np.asarray(ds["wave_direction"].values, float))
        f = np.full((omega_all.size, headings.size, 6), np.nan + 0j)
        names = list(map(str, ex.coords["influenced_dof"].values))
        for a, n_i in enumerate(names):
            if n_i in _CPT_DOFS:
                f[..., _CPT_DOFS.index(n_i)] = np.conj(ex.values[..., a])
        f = f[idx]
    else:
        headings = np.zeros(0)
        f = np.zeros((idx.size, 0, 6), complex)

    def mat(key):
        return _dof_matrix(ds[key]) if key in ds else np.full((6, 6), np.nan)

    ref = _vector(ds, "rotation_center")
    return HydroDatabase(
        omega=omega_all[idx],
        added_mass=a_all[idx],
        radiation_damping=b_all[idx],
        excitation_force=f,
        headings_deg=headings,
        hydrostatic_stiffness=mat("hydrostatic_stiffness"),
        inertia_matrix=mat("inertia_matrix"),
        rho=_scalar(ds, "rho", 1000.0),
        g=_scalar(ds, "g", 9.81),
        water_depth=_scalar(ds, "water_depth", np.inf),
        displaced_volume=_scalar(ds, "disp_volume", np.nan) if "disp_volume" in ds
        else _scalar(ds, "disp_mass", np.nan) / _scalar(ds, "rho", 1000.0),
        reference_point=np.nan_to_num(ref, nan=0.0),
        center_of_gravity=_vector(ds, "center_of_mass"),
        center_of_buoyancy=_vector(ds, "center_of_buoyancy"),
        added_mass_inf=a_inf,
        name=name or str(ds.coords["body"].values) if "body" in ds.coords else (name or "body"),
        meta=dict(meta or {}, source="capytaine"),
    )


def read_capytaine_netcdf(path, name=None):
    """HydroDatabase from a NetCDF file written by capytaine.export_dataset."""
    import xarray as xr
    from capytaine.io.xarray import merge_complex_values

    with xr.open_dataset(path) as ds:
        ds = merge_complex_values(ds.load())
    return from_capytaine(ds, name=name, meta={"file": str(path)})
