"""Momentum on the MAC grid: transport with the VOF mass fluxes, and viscous stresses.

Consistent transport: the momentum of each face control volume and the mass it holds are
carried by the same mass fluxes, built from the VOF face fluxes of the step
(m = rho_g U + (rho_l - rho_g) F_liquid) averaged onto the control volume's faces. A
uniform velocity then stays uniform exactly whatever the density jump, which is what keeps
a 1000:1 interface free of the spurious momentum exchange of a non-conservative scheme.
The transported velocity at a control-volume face is upwind-biased with van Leer's limiter
(second order where smooth, no new extrema).
Viscous term: div(mu (grad u + grad u^T)) with no-slip walls (mirror ghosts).
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _limited(um, u0, up):
    """Face value upwind of the flux: u0 is the upwind cell, um the one behind it, up downwind."""
    d1 = u0 - um
    d2 = up - u0
    if d1 * d2 <= 0.0:
        return u0
    # van Leer: u0 + phi(r) d2 / 2, phi = (r + |r|) / (1 + |r|), r = d1 / d2 > 0 here, which is
    # the harmonic mean d1 d2 / (d1 + d2) (one division)
    return u0 + d1 * d2 / (d1 + d2)


@njit(cache=True)
def transport_momentum(u, v, rho_c, mx, my, dx, dy, rho_min, rho_max, u_out, v_out, ru_out, rv_out):
    """u_out, v_out: velocities after transport; ru_out, rv_out: the face control volumes' densities
    after transport (the same fluxes moved them). rho_c: cell densities at the start of the step;
    mx (n0 + 1, n1), my (n0, n1 + 1): masses through the cell faces over the step."""
    n0, n1 = rho_c.shape
    vol = dx * dy
    # ---------------- x momentum, control volume around x-face f
    for f in range(1, n0):
        for j in range(n1):
            rho0 = 0.5 * (rho_c[f - 1, j] + rho_c[f, j])
            mom = rho0 * u[f, j]
            mass = rho0
            # x-direction boundaries at the centres of cells f - 1 (left) and f (right)
            for side in range(2):
                i = f - 1 + side
                m = 0.5 * (mx[i, j] + mx[i + 1, j])
                if m > 0.0:
                    ub = _limited(u[i - 1, j], u[i, j], u[i + 1, j]) if i >= 1 else u[i, j]
                else:
                    ub = _limited(u[i + 2, j], u[i + 1, j], u[i, j]) if i + 2 <= n0 else u[i + 1, j]
                sgn = 1.0 if side == 1 else -1.0       # out through the right, in through the left
                mom -= sgn * m * ub / vol
                mass -= sgn * m / vol
            # y-direction boundaries at the corners below (j) and above (j + 1)
            for side in range(2):
                g = j + side
                if g == 0 or g == n1:
                    continue
                m = 0.5 * (my[f - 1, g] + my[f, g])
                if m > 0.0:
                    ub = _limited(u[f, g - 2], u[f, g - 1], u[f, g]) if g >= 2 else u[f, g - 1]
                else:
                    ub = _limited(u[f, g + 1], u[f, g], u[f, g - 1]) if g + 1 < n1 else u[f, g]
                sgn = 1.0 if side == 1 else -1.0
                mom -= sgn * m * ub / vol
                mass -= sgn * m / vol
            mass = min(max(mass, rho_min), rho_max)
            u_out[f, j] = mom / mass
            ru_out[f, j] = mass
    for j in range(n1):
        u_out[0, j] = 0.0
        u_out[n0, j] = 0.0
        ru_out[0, j] = rho_c[0, j]
        ru_out[n0, j] = rho_c[n0 - 1, j]
    # ---------------- y momentum, control volume around y-face g
    for i in range(n0):
        for g in range(1, n1):
            rho0 = 0.5 * (rho_c[i, g - 1] + rho_c[i, g])
            mom = rho0 * v[i, g]
            mass = rho0
            for side in range(2):
                jc = g - 1 + side
                m = 0.5 * (my[i, jc] + my[i, jc + 1])
                if m > 0.0:
                    vb = _limited(v[i, jc - 1], v[i, jc], v[i, jc + 1]) if jc >= 1 else v[i, jc]
                else:
                    vb = _limited(v[i, jc + 2], v[i, jc + 1], v[i, jc]) if jc + 2 <= n1 else v[i, jc + 1]
                sgn = 1.0 if side == 1 else -1.0
                mom -= sgn * m * vb / vol
                mass -= sgn * m / vol
            for side in range(2):
                fx = i + side
                if fx == 0 or fx == n0:
                    continue
                m = 0.5 * (mx[fx, g - 1] + mx[fx, g])
                if m > 0.0:
                    vb = _limited(v[fx - 2, g], v[fx - 1, g], v[fx, g]) if fx >= 2 else v[fx - 1, g]
                else:
                    vb = _limited(v[fx + 1, g], v[fx, g], v[fx - 1, g]) if fx + 1 < n0 else v[fx, g]
                sgn = 1.0 if side == 1 else -1.0
                mom -= sgn * m * vb / vol
                mass -= sgn * m / vol
            mass = min(max(mass, rho_min), rho_max)
            v_out[i, g] = mom / mass
            rv_out[i, g] = mass
    for i in range(n0):
        v_out[i, 0] = 0.0
        v_out[i, n1] = 0.0
        rv_out[i, 0] = rho_c[i, 0]
        rv_out[i, n1] = rho_c[i, n1 - 1]


@njit(cache=True)
def viscous_forces(u, v, mu_c, dx, dy, fu, fv, slip):
    """fu, fv: div(mu (grad u + grad u^T)) at the x- and y-faces (N/m^3); walls no-slip, or
    free-slip (zero shear stress) when slip is True."""
    n0, n1 = mu_c.shape
    # shear stress at the cell corners (f, g), f in 0..n0, g in 0..n1, each once
    txy = np.empty((n0 + 1, n1 + 1))
    for f in range(n0 + 1):
        for g in range(n1 + 1):
            txy[f, g] = _txy(u, v, mu_c, f, g, dx, dy, slip)
    for f in range(1, n0):
        for j in range(n1):
            txx_r = 2.0 * mu_c[f, j] * (u[f + 1, j] - u[f, j]) / dx
            txx_l = 2.0 * mu_c[f - 1, j] * (u[f, j] - u[f - 1, j]) / dx
            fu[f, j] = (txx_r - txx_l) / dx + (txy[f, j + 1] - txy[f, j]) / dy
    for i in range(n0):
        for g in range(1, n1):
            tyy_t = 2.0 * mu_c[i, g] * (v[i, g + 1] - v[i, g]) / dy
            tyy_b = 2.0 * mu_c[i, g - 1] * (v[i, g] - v[i, g - 1]) / dy
            fv[i, g] = (tyy_t - tyy_b) / dy + (txy[i + 1, g] - txy[i, g]) / dx


@njit(cache=True)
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
