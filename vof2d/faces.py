"""The sub-step's face-by-face arithmetic in numba, so that no array temporaries are made
between the transport, body-force and projection stages (as numpy expressions they cost
about 1 ms of a 4.5 ms sub-step at 100 x 70: small arrays, a dozen passes each).

Arrays: u (n0 + 1, n1) at the x-faces, v (n0, n1 + 1) at the y-faces, cells (n0, n1); the
wall faces' velocities are zero.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def max_abs(u, v):
    """The largest |u| or |v| (m/s); NaN if any is NaN (the blow-up check reads it)."""
    # four running maxima (a maximum does not depend on the order: the same value as one), so
    # that the comparisons overlap; a NaN fails every comparison and is caught by its own sum
    m0 = m1 = m2 = m3 = 0.0
    nan = 0.0
    for a in (u, v):
        x = a.ravel()
        n = x.shape[0]
        k4 = n - n % 4
        for k in range(0, k4, 4):
            a0, a1, a2, a3 = abs(x[k]), abs(x[k + 1]), abs(x[k + 2]), abs(x[k + 3])
            m0 = a0 if a0 > m0 else m0
            m1 = a1 if a1 > m1 else m1
            m2 = a2 if a2 > m2 else m2
            m3 = a3 if a3 > m3 else m3
            nan += (a0 + a1) + (a2 + a3)
        for k in range(k4, n):
            a0 = abs(x[k])
            m0 = a0 if a0 > m0 else m0
            nan += a0
    m = max(max(m0, m1), max(m2, m3))
    return np.nan if nan != nan else m


@njit(cache=True, nogil=True, error_model="numpy")
def rotation_force(u, v, x_f, y_c, x_c, y_f, w, wd, fu, fv):
    """Per-unit-mass Euler, centrifugal and Coriolis forces at the faces (tank axes), for the
    rotation rate w and its derivative wd (rad/s, rad/s^2); the Coriolis term takes the other
    component averaged from the four nearest faces (zero on the walls)."""
    n0, n1 = v.shape[0], u.shape[1]
    for f in range(n0 + 1):
        for j in range(n1):
            vu = 0.0
            if 0 < f < n0:
                vu = 0.25 * (v[f, j + 1] + v[f, j] + v[f - 1, j + 1] + v[f - 1, j])
            fu[f, j] = wd * y_c[j] + w * w * x_f[f] + 2.0 * w * vu
    for i in range(n0):
        for g in range(n1 + 1):
            uv = 0.0
            if 0 < g < n1:
                uv = 0.25 * (u[i + 1, g] + u[i + 1, g - 1] + u[i, g] + u[i, g - 1])
            fv[i, g] = -wd * x_c[i] + w * w * y_f[g] - 2.0 * w * uv


@njit(cache=True, nogil=True, error_model="numpy")
def _impermeable(u, v):
    """Zero normal velocity on the four walls."""
    n0, n1 = v.shape[0], u.shape[1]
    for j in range(n1):
        u[0, j] = 0.0
        u[n0, j] = 0.0
    for i in range(n0):
        v[i, 0] = 0.0
        v[i, n1] = 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def explicit_update(us, vs, fu, fv, iu, iv, ru, rv, bu, bv, h):
    """u* += h ((viscous + interface force) / rho + rotational force), walls kept at zero."""
    n0, n1 = vs.shape[0], us.shape[1]
    for f in range(1, n0):
        for j in range(n1):
            us[f, j] += h * ((fu[f, j] + iu[f, j]) / ru[f, j] + bu[f, j])
    for i in range(n0):
        for g in range(1, n1):
            vs[i, g] += h * ((fv[i, g] + iv[i, g]) / rv[i, g] + bv[i, g])
    _impermeable(us, vs)


@njit(cache=True, nogil=True, error_model="numpy")
def pressure_system(us, vs, ru, rv, h, dx, dy, bu, bv, rhs):
    """The projection's interior face coefficients 1 / (rho h^2) and right-hand side div(u*) / h."""
    n0, n1 = rhs.shape
    for f in range(1, n0):
        for j in range(n1):
            bu[f - 1, j] = 1.0 / (ru[f, j] * dx * dx)
    for i in range(n0):
        for g in range(1, n1):
            bv[i, g - 1] = 1.0 / (rv[i, g] * dy * dy)
    # multiplications by the spacings' and the step's reciprocals: a division costs several
    # multiplications' time, and the sub-step's loops are bound by them
    idx, idy, ih = 1.0 / dx, 1.0 / dy, 1.0 / h
    for i in range(n0):
        for j in range(n1):
            rhs[i, j] = ((us[i + 1, j] - us[i, j]) * idx + (vs[i, j + 1] - vs[i, j]) * idy) * ih


@njit(cache=True, nogil=True, error_model="numpy")
def correct(us, vs, p, bu, bv, h, dx, dy, u, v):
    """u = u* - h grad(p) / rho at the interior faces, by the pressure system's own coefficients
    bu, bv = 1 / (rho h^2) (pressure_system: the same 1 / rho, and no division); the walls stay
    impermeable."""
    n0, n1 = p.shape
    hx, hy = h * dx, h * dy
    for f in range(1, n0):
        for j in range(n1):
            u[f, j] = us[f, j] - hx * (p[f, j] - p[f - 1, j]) * bu[f - 1, j]
    for i in range(n0):
        for g in range(1, n1):
            v[i, g] = vs[i, g] - hy * (p[i, g] - p[i, g - 1]) * bv[i, g - 1]
    _impermeable(u, v)


@njit(cache=True, nogil=True, error_model="numpy")
def cell_fields(c, rho_gas, rho_liquid, mu_gas, mu_liquid, rho, mu):
    """The cells' density and dynamic viscosity, both linear in c (at a sub-step's start: the
    advection then overwrites c)."""
    for i in range(c.shape[0]):
        for j in range(c.shape[1]):
            x = c[i, j]
            rho[i, j] = rho_gas + (rho_liquid - rho_gas) * x
            mu[i, j] = mu_gas + (mu_liquid - mu_gas) * x


@njit(cache=True, nogil=True, error_model="numpy")
def mass_fluxes(u, v, flux_x, flux_y, h, dx, dy, rho_gas, rho_liquid, mx, my):
    """Masses through the faces over the sub-step (kg per metre of span): the gas's on the whole
    face plus the liquid's excess on the VOF liquid flux."""
    for a, f, m, w in ((u, flux_x, mx, dy), (v, flux_y, my, dx)):
        for i in range(a.shape[0]):
            for j in range(a.shape[1]):
                m[i, j] = rho_gas * a[i, j] * h * w + (rho_liquid - rho_gas) * f[i, j]
