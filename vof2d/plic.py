"""Interface geometry: PLIC lines n . x = alpha in rectangular cells, exactly.

The liquid in a cell is the half-plane n . x <= alpha (n points out of the liquid, as
-grad c does). Volumes come from the closed forms of Scardovelli & Zaleski (2000) for a
line cutting a rectangle, and the line constant from their inverse, so a reconstructed
cell holds exactly its volume fraction, and a flux strip exactly what it cuts off.
Normals: centred columns in the direction Youngs' 3x3 gradient picks (exact for straight
lines), the stencil extrapolated across the walls.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def unit_area(alpha, m1, m2):
    """Area of {m1 x + m2 y <= alpha} in the unit square, m1, m2 >= 0, m1 + m2 = 1."""
    if alpha <= 0.0:
        return 0.0
    if alpha >= 1.0:
        return 1.0
    m = min(m1, m2)
    big = max(m1, m2)
    if alpha < m:
        return alpha * alpha / (2.0 * m1 * m2)
    if alpha <= big:
        return (alpha - 0.5 * m) / big
    r = 1.0 - alpha
    return 1.0 - r * r / (2.0 * m1 * m2)


@njit(cache=True, nogil=True, error_model="numpy")
def unit_alpha(v, m1, m2):
    """Inverse of unit_area: the alpha whose half-plane holds the area v of the unit square."""
    if v <= 0.0:
        return 0.0
    if v >= 1.0:
        return 1.0
    m = min(m1, m2)
    big = max(m1, m2)
    v1 = 0.5 * m / big
    if v < v1:
        return np.sqrt(2.0 * m1 * m2 * v)
    if v <= 1.0 - v1:
        return v * big + 0.5 * m
    return 1.0 - np.sqrt(2.0 * m1 * m2 * (1.0 - v))


@njit(cache=True, nogil=True, error_model="numpy")
def rect_area(nx, ny, alpha, x0, y0, w, h):
    """Area of {nx x + ny y <= alpha} inside the rectangle [x0, x0 + w] x [y0, y0 + h]."""
    if w <= 0.0 or h <= 0.0:
        return 0.0
    c = alpha - nx * x0 - ny * y0
    if nx < 0.0:
        c -= nx * w
        nx = -nx
    if ny < 0.0:
        c -= ny * h
        ny = -ny
    a = nx * w
    b = ny * h
    s = a + b
    if s <= 0.0:
        return w * h if c >= 0.0 else 0.0
    return w * h * unit_area(c / s, a / s, b / s)


@njit(cache=True, nogil=True, error_model="numpy")
def cell_alpha(nx, ny, c, dx, dy):
    """alpha of the line with normal (nx, ny) holding the fraction c of a dx x dy cell whose
    lower-left corner is the origin."""
    a = abs(nx) * dx
    b = abs(ny) * dy
    s = a + b
    if s <= 0.0:
        return 0.0
    al = unit_alpha(c, a / s, b / s) * s
    # undo the reflections of rect_area: the corner where the line enters
    if nx < 0.0:
        al += nx * dx
    if ny < 0.0:
        al += ny * dy
    return al


@njit(cache=True, nogil=True, error_model="numpy")
def _extrapolated(c, i, j):
    n0, n1 = c.shape
    ii = min(max(i, 0), n0 - 1)
    jj = min(max(j, 0), n1 - 1)
    val = c[ii, jj]
    if i < 0 and n0 > 1:
        val += c[ii, jj] - c[1, jj]
    elif i >= n0 and n0 > 1:
        val += c[ii, jj] - c[n0 - 2, jj]
    if j < 0 and n1 > 1:
        val += c[ii, jj] - c[ii, 1]
    elif j >= n1 and n1 > 1:
        val += c[ii, jj] - c[ii, n1 - 2]
    return min(max(val, 0.0), 1.0)


@njit(cache=True, nogil=True, error_model="numpy")
def _clamped(v):
    return min(max(v, 0.0), 1.0)


@njit(cache=True, nogil=True, error_model="numpy")
def _normal(s00, s01, s02, s10, s12, s20, s21, s22, dx, dy):
    """The unit normal -grad c of a cell from its 3 x 3 neighbourhood s[a][b] (a along x, b along
    y; the centre is not used): Youngs' gradient picks the direction, centred columns the slope."""
    gx = ((s20 + 2.0 * s21 + s22) - (s00 + 2.0 * s01 + s02)) / (8.0 * dx)
    gy = ((s02 + 2.0 * s12 + s22) - (s00 + 2.0 * s10 + s20)) / (8.0 * dy)
    # centred columns (the CC half of Aulisa et al.'s mixed Youngs-centred scheme): in the
    # direction Youngs says the surface faces, the slope from 3-cell column sums, which is
    # exact for a straight line crossing the stencil
    if abs(gy) >= abs(gx):
        sy = 1.0 if gy < 0.0 else -1.0           # +1: liquid below
        dh = ((s20 + s21 + s22) - (s00 + s01 + s02)) * dy / (2.0 * dx)
        ax, ay = -dh, sy
    else:
        sx = 1.0 if gx < 0.0 else -1.0           # +1: liquid to the left
        dh = ((s02 + s12 + s22) - (s00 + s10 + s20)) * dx / (2.0 * dy)
        ax, ay = sx, -dh
    norm = np.sqrt(ax * ax + ay * ay)
    if norm < 1e-300:
        return 0.0, 1.0
    return ax / norm, ay / norm


@njit(cache=True, nogil=True, error_model="numpy")
def _cell_normal(c, i, j, dx, dy):
    """_normal of cell (i, j) of c: inside, its neighbours clamped to [0, 1]; next to a wall,
    the stencil linearly extrapolated beyond it (clamped), so a tilted surface meets the wall
    with its own slope rather than a forced right angle."""
    n0, n1 = c.shape
    if 0 < i < n0 - 1 and 0 < j < n1 - 1:
        a, b, e = c[i - 1], c[i], c[i + 1]
        return _normal(_clamped(a[j - 1]), _clamped(a[j]), _clamped(a[j + 1]), _clamped(b[j - 1]),
                       _clamped(b[j + 1]), _clamped(e[j - 1]), _clamped(e[j]), _clamped(e[j + 1]), dx, dy)
    return _normal(_extrapolated(c, i - 1, j - 1), _extrapolated(c, i - 1, j), _extrapolated(c, i - 1, j + 1),
                   _extrapolated(c, i, j - 1), _extrapolated(c, i, j + 1), _extrapolated(c, i + 1, j - 1),
                   _extrapolated(c, i + 1, j), _extrapolated(c, i + 1, j + 1), dx, dy)


@njit(cache=True, nogil=True, error_model="numpy")
def reconstruct(c, dx, dy, nxo, nyo, alpha):
    """Normals and line constants (cell-local coordinates, origin at the lower-left corner); one
    pass over the cells, full and empty ones zero."""
    n0, n1 = c.shape
    for i in range(n0):
        ci, nx_i, ny_i, al_i = c[i], nxo[i], nyo[i], alpha[i]
        for j in range(n1):
            cij = ci[j]
            if cij <= 0.0 or cij >= 1.0:
                nx_i[j] = 0.0
                ny_i[j] = 0.0
                al_i[j] = 0.0
            else:
                nx, ny = _cell_normal(c, i, j, dx, dy)
                nx_i[j] = nx
                ny_i[j] = ny
                al_i[j] = cell_alpha(nx, ny, cij, dx, dy)


@njit(cache=True, nogil=True, error_model="numpy")
def segment_midpoint(nx, ny, alpha, dx, dy):
    """Midpoint of the PLIC segment nx x + ny y = alpha (n a unit vector) inside the cell
    [0, dx] x [0, dy] (cell-local coordinates); returns (x, y, ok). The line p0 + s t, p0 = alpha n,
    t = (-ny, nx), clipped to the cell axis by axis."""
    p0x, p0y = alpha * nx, alpha * ny
    tx, ty = -ny, nx
    s0, s1 = -np.inf, np.inf
    for p, t, w in ((p0x, tx, dx), (p0y, ty, dy)):
        if t == 0.0:
            if p < 0.0 or p > w:
                return 0.5 * dx, 0.5 * dy, False
            continue
        a, b = -p / t, (w - p) / t
        if a > b:
            a, b = b, a
        s0, s1 = max(s0, a), min(s1, b)
    if not s0 <= s1:
        return 0.5 * dx, 0.5 * dy, False
    sm = 0.5 * (s0 + s1)
    return p0x + sm * tx, p0y + sm * ty, True
