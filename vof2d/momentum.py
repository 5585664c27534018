"""Momentum on the MAC grid: transport with the VOF mass fluxes, and viscous stresses.

Consistent transport: the momentum of each face control volume and the mass it holds are
carried by the same mass fluxes, built from the VOF face fluxes of the step
(m = rho_g U + (rho_l - rho_g) F_liquid) averaged onto the control volume's faces. A
uniform velocity then stays uniform exactly whatever the density jump, which is what keeps
a 1000:1 interface free of the spurious momentum exchange of a non-conservative scheme.
The transported velocity at a control-volume face is upwind-biased with van Leer's limiter
(second order where smooth, no new extrema) inside each fluid, and plain upwind where both
fluids are near: there only the donor's own velocity leaves it, so the gas left behind when
liquid leaves a control volume keeps its velocity (with the limited value it received the
difference times the liquid's mass: spurious gas jets of 3-16 times the liquid's speed in
sloshing, gas at 150-300 m/s and a blow-up on the FPSO section, and twice the CFL sub-steps).
Viscous term: div(mu (grad u + grad u^T)) with no-slip walls (mirror ghosts).
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def _limited(um, u0, up):
    """Face value upwind of the flux: u0 is the upwind cell, um the one behind it, up downwind."""
    d1 = u0 - um
    d2 = up - u0
    if d1 * d2 <= 0.0:
        return u0
    # van Leer: u0 + phi(r) d2 / 2, phi = (r + |r|) / (1 + |r|), r = d1 / d2 > 0 here, which is
    # the harmonic mean d1 d2 / (d1 + d2) (one division)
    return u0 + d1 * d2 / (d1 + d2)


@njit(cache=True, nogil=True, error_model="numpy")
def _upwind(m, um2, um1, up1, up2, has_m2, has_p2, mixed):
    """Value carried by the mass flux m through a control-volume face between the velocities
    um1 (behind, towards -) and up1 (ahead): upwind of the flux, van Leer-limited with the next
    value further upwind (um2 or up2) where it exists, except where the face's neighbourhood
    holds both fluids (mixed): there plain upwind. A limited value is not the donor's own
    velocity: when liquid leaves a control volume, the difference times the liquid's mass
    goes to the gas left behind, 1000 times lighter."""
    if m > 0.0:
        return _limited(um2, um1, up1) if has_m2 and not mixed else um1
    return _limited(up2, up1, um1) if has_p2 and not mixed else up1


@njit(cache=True, nogil=True, error_model="numpy")
def _mixed(a, b, c, d):
    """Whether densities a..d differ by more than 1 % of the largest (both fluids near)."""
    hi = max(max(a, b), max(c, d))
    lo = min(min(a, b), min(c, d))
    return hi - lo > 0.01 * hi


@njit(cache=True, nogil=True, error_model="numpy")
def transport_momentum(u, v, rho_c, mx, my, dx, dy, rho_min, rho_max, u_out, v_out, ru_out, rv_out):
    """u_out, v_out: velocities after transport; ru_out, rv_out: the face control volumes' densities
    after transport (the same fluxes moved them). rho_c: cell densities at the start of the step;
    mx (n0 + 1, n1), my (n0, n1 + 1): masses through the cell faces over the step.
    Each control-volume face's mass and momentum flux is formed once and shared by the two
    control volumes it separates (it was formed for each: 1.7x the work)."""
    n0, n1 = rho_c.shape
    inv = 1.0 / (dx * dy)
    # ---------------- x momentum, control volume around x-face f (1 .. n0 - 1)
    # its x-boundaries at the cell centres i, its y-boundaries at the corners (f, g)
    gm = np.zeros((n0 + 1, n1 + 1))
    gp = np.zeros((n0 + 1, n1 + 1))
    for f in range(1, n0):
        for g in range(1, n1):
            m = 0.5 * (my[f - 1, g] + my[f, g])
            gm[f, g] = m
            mix = _mixed(rho_c[f - 1, g - 1], rho_c[f, g - 1], rho_c[f - 1, g], rho_c[f, g])
            gp[f, g] = m * _upwind(m, u[f, g - 2] if g >= 2 else 0.0, u[f, g - 1], u[f, g],
                                   u[f, g + 1] if g + 1 < n1 else 0.0, g >= 2, g + 1 < n1, mix)
    # the cell-centred boundaries, row by row (C order: a column-by-column pass strides the arrays)
    cm2 = np.empty((n0, n1))
    cp2 = np.empty((n0, n1))
    for i in range(n0):
        for j in range(n1):
            m = 0.5 * (mx[i, j] + mx[i + 1, j])
            cm2[i, j] = m
            # the cells of the two control volumes this face separates (the middle one twice)
            mix = _mixed(rho_c[max(i - 1, 0), j], rho_c[i, j], rho_c[min(i + 1, n0 - 1), j], rho_c[i, j])
            cp2[i, j] = m * _upwind(m, u[i - 1, j] if i >= 1 else 0.0, u[i, j], u[i + 1, j],
                                    u[i + 2, j] if i + 2 <= n0 else 0.0, i >= 1, i + 2 <= n0, mix)
    for f in range(1, n0):
        for j in range(n1):
            rho0 = 0.5 * (rho_c[f - 1, j] + rho_c[f, j])
            mom = rho0 * u[f, j] + (cp2[f - 1, j] - cp2[f, j] + gp[f, j] - gp[f, j + 1]) * inv
            mass = rho0 + (cm2[f - 1, j] - cm2[f, j] + gm[f, j] - gm[f, j + 1]) * inv
            mass = min(max(mass, rho_min), rho_max)
            u_out[f, j] = mom / mass
            ru_out[f, j] = mass
    for j in range(n1):
        u_out[0, j] = 0.0
        u_out[n0, j] = 0.0
        ru_out[0, j] = rho_c[0, j]
        ru_out[n0, j] = rho_c[n0 - 1, j]
    # ---------------- y momentum, control volume around y-face g (1 .. n1 - 1)
    # its y-boundaries at the cell centres jc, its x-boundaries at the corners (fx, g)
    cm = np.empty(n1)
    cp = np.empty(n1)
    gm[...] = 0.0
    gp[...] = 0.0
    for fx in range(1, n0):
        for g in range(1, n1):
            m = 0.5 * (mx[fx, g - 1] + mx[fx, g])
            gm[fx, g] = m
            mix = _mixed(rho_c[fx - 1, g - 1], rho_c[fx, g - 1], rho_c[fx - 1, g], rho_c[fx, g])
            gp[fx, g] = m * _upwind(m, v[fx - 2, g] if fx >= 2 else 0.0, v[fx - 1, g], v[fx, g],
                                    v[fx + 1, g] if fx + 1 < n0 else 0.0, fx >= 2, fx + 1 < n0, mix)
    for i in range(n0):
        for jc in range(n1):
            m = 0.5 * (my[i, jc] + my[i, jc + 1])
            cm[jc] = m
            # the cells of the two control volumes this face separates (the middle one twice)
            mix = _mixed(rho_c[i, max(jc - 1, 0)], rho_c[i, jc], rho_c[i, min(jc + 1, n1 - 1)], rho_c[i, jc])
            cp[jc] = m * _upwind(m, v[i, jc - 1] if jc >= 1 else 0.0, v[i, jc], v[i, jc + 1],
                                 v[i, jc + 2] if jc + 2 <= n1 else 0.0, jc >= 1, jc + 2 <= n1, mix)
        for g in range(1, n1):
            rho0 = 0.5 * (rho_c[i, g - 1] + rho_c[i, g])
            mom = rho0 * v[i, g] + (cp[g - 1] - cp[g] + gp[i, g] - gp[i + 1, g]) * inv
            mass = rho0 + (cm[g - 1] - cm[g] + gm[i, g] - gm[i + 1, g]) * inv
            mass = min(max(mass, rho_min), rho_max)
            v_out[i, g] = mom / mass
            rv_out[i, g] = mass
        v_out[i, 0] = 0.0
        v_out[i, n1] = 0.0
        rv_out[i, 0] = rho_c[i, 0]
        rv_out[i, n1] = rho_c[i, n1 - 1]


@njit(cache=True, nogil=True, error_model="numpy")
def viscous_forces(u, v, mu_c, dx, dy, fu, fv, slip):
    """fu, fv: div(mu (grad u + grad u^T)) at the x- and y-faces (N/m^3); walls no-slip, or
    free-slip (zero shear stress) when slip is True."""
    n0, n1 = mu_c.shape
    # shear stress at the cell corners (f, g), f in 0..n0, g in 0..n1, each once
    txy = np.empty((n0 + 1, n1 + 1))
    idx, idy = 1.0 / dx, 1.0 / dy       # multiplications: the loops are bound by divisions
    for f in range(1, n0):              # interior corners: _txy without its wall branches
        for g in range(1, n1):
            dudy = (u[f, g] - u[f, g - 1]) * idy
            dvdx = (v[f, g] - v[f - 1, g]) * idx
            txy[f, g] = 0.25 * (mu_c[f - 1, g - 1] + mu_c[f, g - 1] + mu_c[f - 1, g] + mu_c[f, g]) * (dudy + dvdx)
    for f in range(n0 + 1):
        for g in (0, n1):
            txy[f, g] = _txy(u, v, mu_c, f, g, dx, dy, slip)
    for f in (0, n0):
        for g in range(1, n1):
            txy[f, g] = _txy(u, v, mu_c, f, g, dx, dy, slip)
    for f in range(1, n0):
        for j in range(n1):
            txx_r = 2.0 * mu_c[f, j] * (u[f + 1, j] - u[f, j]) * idx
            txx_l = 2.0 * mu_c[f - 1, j] * (u[f, j] - u[f - 1, j]) * idx
            fu[f, j] = (txx_r - txx_l) * idx + (txy[f, j + 1] - txy[f, j]) * idy
    for i in range(n0):
        for g in range(1, n1):
            tyy_t = 2.0 * mu_c[i, g] * (v[i, g + 1] - v[i, g]) * idy
            tyy_b = 2.0 * mu_c[i, g - 1] * (v[i, g] - v[i, g - 1]) * idy
            fv[i, g] = (tyy_t - tyy_b) * idy + (txy[i + 1, g] - txy[i, g]) * idx


@njit(cache=True, nogil=True, error_model="numpy", inline="always")     # a call per corner with three arrays cost 2.6x the loop
def _txy(u, v, mu_c, f, g, dx, dy, slip):
    """mu (du/dy + dv/dx) at the corner (f, g); no-slip walls by mirror ghosts, free-slip: 0."""
    n0, n1 = mu_c.shape
    if slip and (f == 0 or f == n0 or g == 0 or g == n1):
        return 0.0
    if g == 0:
        dudy = 2.0 * u[f, 0] / dy
    elif g == n1:
        dudy = -2.0 * u[f, n1 - 1] / dy
    else:
        dudy = (u[f, g] - u[f, g - 1]) / dy
    if f == 0:
        dvdx = 2.0 * v[0, g] / dx
    elif f == n0:
        dvdx = -2.0 * v[n0 - 1, g] / dx
    else:
        dvdx = (v[f, g] - v[f - 1, g]) / dx
    a = mu_c[min(max(f - 1, 0), n0 - 1), min(max(g - 1, 0), n1 - 1)]
    b = mu_c[min(f, n0 - 1), min(max(g - 1, 0), n1 - 1)]
    c = mu_c[min(max(f - 1, 0), n0 - 1), min(g, n1 - 1)]
    d = mu_c[min(f, n0 - 1), min(g, n1 - 1)]
    return 0.25 * (a + b + c + d) * (dudy + dvdx)
