"""One tank sub-step as numba functions (vof2d.Tank's order of stages; see vof2d.tank):

  predict  the VOF step, the momentum transported by its mass fluxes, the viscous, rotational
           and interface forces, the explicit update and the pressure system of the projection;
  finish   the pressure's mean removed, the velocity corrected and its divergence closed;
  substep_multigrid   predict, the multigrid-CG solve (vof2d.multigrid.mg_solve) and finish in
           one call, the Python between the ~20 kernels of a sub-step gone; the default
           solver's whole coupling step calls it from numba (vof2d.stepping). The direct
           solvers go through Python between predict and finish.

The kernels are the ones the stages were made of, called in the same order with the same
arguments, and the means are numpy's (vof2d.sums): the results are those of the sequence of
calls from Python to the bit.
"""
from __future__ import annotations

from numba import njit

from .advection import advect_kernel
from .faces import cell_fields, correct, explicit_update, mass_fluxes, pressure_system, rotation_force
from .gravity import interface_force
from .momentum import transport_momentum, viscous_forces
from .multigrid import mg_solve
from .plic import reconstruct
from .poisson import close_divergence
from .sums import mean


@njit(cache=True, nogil=True, error_model="numpy")
def predict(c, cc, nx, ny, al, flux_x, flux_y, x_first, fresh, u, v, rho_old, mu, mx, my, us, vs, ru, rv, fu, fv,
            bu, bv, iu, iv, cu, cv, rhs, x_f, y_c, x_c, y_f, h, dx, dy, rg, rl, mug, mul, slip, w, wd, gx, gy, x0):
    """Everything of a sub-step of h before the pressure solve; fields as vof2d.Tank keeps them
    (mug, mul: dynamic viscosities; w, wd: roll rate and acceleration; gx, gy: the uniform
    acceleration in tank axes; x0: the tank's left wall). The interface's normals end as those
    of the new c (the next step's first sweep may reuse them)."""
    cell_fields(c, rg, rl, mug, mul, rho_old, mu)
    advect_kernel(c, u, v, h, dx, dy, cc, nx, ny, al, flux_x, flux_y, x_first, fresh)
    mass_fluxes(u, v, flux_x, flux_y, h, dx, dy, rg, rl, mx, my)
    # the face densities carried by the same mass fluxes as the momentum (they equal the
    # averages of the new cell densities: the split's dilatation terms cancel over a step)
    transport_momentum(u, v, rho_old, mx, my, dx, dy, rg, rl, us, vs, ru, rv)
    viscous_forces(u, v, mu, dx, dy, fu, fv, slip)
    if w != 0.0 or wd != 0.0:
        rotation_force(u, v, x_f, y_c, x_c, y_f, w, wd, bu, bv)
    else:
        bu[...] = 0.0
        bv[...] = 0.0
    reconstruct(c, dx, dy, nx, ny, al)
    interface_force(c, nx, ny, al, x0, 0.0, dx, dy, gx, gy, rl - rg, iu, iv)
    explicit_update(us, vs, fu, fv, iu, iv, ru, rv, bu, bv, h)
    pressure_system(us, vs, ru, rv, h, dx, dy, cu, cv, rhs)


@njit(cache=True, nogil=True, error_model="numpy")
def finish(us, vs, p, cu, cv, h, dx, dy, u, v):
    """The projection's end: p's mean removed (in place), u and v corrected (cu, cv: the pressure
    system's face coefficients), divergence closed."""
    p -= mean(p)
    correct(us, vs, p, cu, cv, h, dx, dy, u, v)
    close_divergence(u, v, dx, dy)


@njit(cache=True, nogil=True, error_model="numpy")
def substep_multigrid(c, cc, nx, ny, al, flux_x, flux_y, x_first, fresh, u, v, rho_old, mu, mx, my, us, vs, ru, rv,
                      fu, fv, bu, bv, iu, iv, cu, cv, rhs, x_f, y_c, x_c, y_f, h, dx, dy, rg, rl, mug, mul, slip, w, wd,
                      gx, gy, x0, guess, bx0, by0, bx, by, S, F2, E2, R2, rows, bxc, byc, n1c, r, z, b, xg, tol,
                      max_iter, sweeps, over, accept):
    """predict, mg_solve from `guess` (the last pressure), finish: (p, iterations, residual);
    iterations -1: the solve failed and u, v are left as predict left them."""
    predict(c, cc, nx, ny, al, flux_x, flux_y, x_first, fresh, u, v, rho_old, mu, mx, my, us, vs, ru, rv, fu, fv,
            bu, bv, iu, iv, cu, cv, rhs, x_f, y_c, x_c, y_f, h, dx, dy, rg, rl, mug, mul, slip, w, wd, gx, gy, x0)
    p, it, res = mg_solve(cu, cv, rhs, guess, bx0, by0, bx, by, S, F2, E2, R2, rows, bxc, byc, n1c, r, z, b, xg, tol,
                          max_iter, sweeps, over, accept)
    if it >= 0:
        finish(us, vs, p, cu, cv, h, dx, dy, u, v)
    return p, it, res
