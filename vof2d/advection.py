"""Mass-conserving, bounded split advection of the volume fraction (Weymouth & Yue 2010).

Each direction is swept with geometric PLIC fluxes: the liquid a face passes in a step is
the part of the donor cell's PLIC polygon inside the strip |u| dt wide next to the face.
The divergence term of the split, c_c du/dx, uses the same cell-centred indicator
c_c = [c > 1/2] (frozen over the step) in both sweeps; for a discretely divergence-free
velocity the two terms cancel cell by cell, so the liquid volume is conserved to round-off,
and for CFL <= 1/2 per sweep c stays in [0, 1] without clipping. The sweep order alternates
from step to step. The face fluxes are returned: the momentum equation transports with them.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .plic import reconstruct, rect_area


@njit(cache=True, nogil=True, error_model="numpy")
def _donor_area(c, nx, ny, al, x0, y0, w, h):
    if c >= 1.0:
        return w * h
    if c <= 0.0:
        return 0.0
    return rect_area(nx, ny, al, x0, y0, w, h)


@njit(cache=True, nogil=True, error_model="numpy")
def sweep_x(c, u, dt, dx, dy, cc, nx, ny, al, flux):
    """One x sweep. u: (n0 + 1, n1) face velocities; flux: (n0 + 1, n1) liquid area through each
    face over dt (m^2 per metre of span, + towards +x)."""
    n0, n1 = c.shape
    flux[0, :] = 0.0
    flux[n0, :] = 0.0
    for f in range(1, n0):                 # along the rows: unit stride (each face on its own)
        for j in range(n1):
            uf = u[f, j]
            if uf > 0.0:
                d = f - 1
                w = uf * dt
                flux[f, j] = _donor_area(c[d, j], nx[d, j], ny[d, j], al[d, j], dx - w, 0.0, w, dy)
            elif uf < 0.0:
                w = -uf * dt
                flux[f, j] = -_donor_area(c[f, j], nx[f, j], ny[f, j], al[f, j], 0.0, 0.0, w, dy)
            else:
                flux[f, j] = 0.0
    inv, rate = 1.0 / (dx * dy), dt / dx
    for i in range(n0):
        for j in range(n1):
            c[i, j] += -(flux[i + 1, j] - flux[i, j]) * inv + cc[i, j] * (u[i + 1, j] - u[i, j]) * rate


@njit(cache=True, nogil=True, error_model="numpy")
def sweep_y(c, v, dt, dx, dy, cc, nx, ny, al, flux):
    """One y sweep. v: (n0, n1 + 1); flux: (n0, n1 + 1), + towards +y."""
    n0, n1 = c.shape
    for i in range(n0):
        flux[i, 0] = 0.0
        flux[i, n1] = 0.0
        for f in range(1, n1):
            vf = v[i, f]
            if vf > 0.0:
                d = f - 1
                h = vf * dt
                flux[i, f] = _donor_area(c[i, d], nx[i, d], ny[i, d], al[i, d], 0.0, dy - h, dx, h)
            elif vf < 0.0:
                h = -vf * dt
                flux[i, f] = -_donor_area(c[i, f], nx[i, f], ny[i, f], al[i, f], 0.0, 0.0, dx, h)
            else:
                flux[i, f] = 0.0
    inv, rate = 1.0 / (dx * dy), dt / dy
    for i in range(n0):
        for j in range(n1):
            c[i, j] += -(flux[i, j + 1] - flux[i, j]) * inv + cc[i, j] * (v[i, j + 1] - v[i, j]) * rate


@njit(cache=True, nogil=True, error_model="numpy")
def advect_kernel(c, u, v, dt, dx, dy, cc, nx, ny, al, flux_x, flux_y, x_first, fresh):
    """One step of c: the indicator c_c frozen, then the two sweeps (x first if x_first), each on
    the interface reconstructed for c as it is then, except the first when the normals are
    already those of c (fresh)."""
    n0, n1 = c.shape
    for i in range(n0):
        for j in range(n1):
            cc[i, j] = 1.0 if c[i, j] > 0.5 else 0.0
    for k in range(2):
        if k or not fresh:
            reconstruct(c, dx, dy, nx, ny, al)
        if (k == 0) == x_first:
            sweep_x(c, u, dt, dx, dy, cc, nx, ny, al, flux_x)
        else:
            sweep_y(c, v, dt, dx, dy, cc, nx, ny, al, flux_y)


class VolumeFraction:
    """The volume-fraction field of a closed rectangular box and its advection."""

    def __init__(self, c, dx, dy):
        self.c = np.ascontiguousarray(c, dtype=float)
        self.dx, self.dy = float(dx), float(dy)
        n0, n1 = self.c.shape
        self._nx = np.zeros_like(self.c)
        self._ny = np.zeros_like(self.c)
        self._al = np.zeros_like(self.c)
        self._cc = np.zeros_like(self.c)
        self.flux_x = np.zeros((n0 + 1, n1))
        self.flux_y = np.zeros((n0, n1 + 1))
        self.steps = 0
        # the step count at which the interface's normals (_nx, _ny, _al) were last made for c by
        # the owner (vof2d.Tank reconstructs them for its interface force after each step): the
        # next step's first sweep then reuses them (-1: not known; a third of the reconstructions)
        self.normals_at = -1

    def volume(self):
        """Liquid area (m^2 per metre of span)."""
        return float(np.sum(self.c)) * self.dx * self.dy

    def advect(self, u, v, dt):
        """Advance c by dt with MAC face velocities u (n0 + 1, n1) and v (n0, n1 + 1)."""
        advect_kernel(self.c, u, v, dt, self.dx, self.dy, *self.kernel_args())
        self.advected()

    def kernel_args(self):
        """advect_kernel's arguments after (c, u, v, dt, dx, dy), for this step."""
        return (self._cc, self._nx, self._ny, self._al, self.flux_x, self.flux_y, self.steps % 2 == 0,
                self.normals_at == self.steps)

    def advected(self):
        """Book a step made by advect_kernel: the sweeps overwrote the normals."""
        self.normals_at = -1
        self.steps += 1

