"""Conjugate gradients preconditioned by an aggregation multigrid V-cycle, in numba, for the
pressure equation -div((1/rho) grad p) = f on the MAC grid with impermeable walls.

Each coarser level merges 2 x 2 cells; its face coefficients are the sums of the fine ones
between the two merged blocks, which is the Galerkin operator P^T A P of piecewise-constant
interpolation P: every level is the same 5-point operator, symmetric positive semi-definite
with the constants as its null space, whatever the density jumps. Piecewise-constant
interpolation makes the coarse correction about half what it should be; it is scaled by
`over` (1.9: 13-14 CG iterations to 1e-14 at 100 x 70 and 190 x 130 with water and air,
against 47 and 64 unscaled). The V-cycle (red-black Gauss-Seidel, reversed after the coarse
correction; the coarsest level solved exactly with one cell pinned) is symmetric, so it serves
as the preconditioner of CG on the consistent singular system; iterates are kept at zero mean.

Arrays of cells carry a halo of zeros and the wall faces have zero coefficients, so the loops
have no branches.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def _coarsen(bx, by, cx, cy):
    """Galerkin coefficients of the 2 x 2 aggregates: bx (n0+1, n1), by (n0, n1+1) with the wall
    faces zero -> cx (m0+1, m1), cy (m0, m1+1)."""
    n0, n1 = by.shape[0], bx.shape[1]
    cx[:] = 0.0
    cy[:] = 0.0
    for i in range(2, n0, 2):                   # faces between aggregates: even i
        for j in range(n1):
            cx[i // 2, j // 2] += bx[i, j]
    for i in range(n0):
        for j in range(2, n1, 2):
            cy[i // 2, j // 2] += by[i, j]


@njit(cache=True)
def _inverse_diagonal(bx, by, d):
    n0, n1 = d.shape
    for i in range(n0):
        for j in range(n1):
            d[i, j] = 1.0 / (bx[i, j] + bx[i + 1, j] + by[i, j] + by[i, j + 1])


@njit(cache=True)
def _setup(bxs, bys, idgs):
    """The coarse levels' coefficients and every level's inverse diagonal, from the finest's."""
    for lv in range(1, len(bxs)):
        _coarsen(bxs[lv - 1], bys[lv - 1], bxs[lv], bys[lv])
    for lv in range(len(bxs)):
        _inverse_diagonal(bxs[lv], bys[lv], idgs[lv])


@njit(cache=True)
def _apply(bx, by, idg, p, out):
    """out = -div(b grad p) on the interior of the haloed arrays, as differences (a pressure of
    1e5 Pa with 1 Pa variations would lose five digits in d p - sum b p_nb)."""
    n0, n1 = idg.shape
    for i in range(n0):
        for j in range(n1):
            c = p[i + 1, j + 1]
            out[i + 1, j + 1] = (bx[i, j] * (c - p[i, j + 1]) + bx[i + 1, j] * (c - p[i + 2, j + 1])
                                 + by[i, j] * (c - p[i + 1, j]) + by[i, j + 1] * (c - p[i + 1, j + 2]))


@njit(cache=True)
def _gs(bx, by, idg, p, f, colour):
    n0, n1 = idg.shape
    for i in range(n0):
        for j in range((i + colour) % 2, n1, 2):
            p[i + 1, j + 1] = (f[i + 1, j + 1] + bx[i, j] * p[i, j + 1] + bx[i + 1, j] * p[i + 2, j + 1]
                               + by[i, j] * p[i + 1, j] + by[i, j + 1] * p[i + 1, j + 2]) * idg[i, j]


@njit(cache=True)
def _coarse_inverse(bx, by):
    """Inverse of the coarsest level's matrix with its first cell pinned (the same for every
    cycle of a solve, so formed once per solve)."""
    n0, n1 = by.shape[0], bx.shape[1]
    n = n0 * n1
    A = np.zeros((n, n))
    for i in range(n0):
        for j in range(n1):
            m = i * n1 + j
            for c, q in ((bx[i, j], m - n1), (bx[i + 1, j], m + n1), (by[i, j], m - 1), (by[i, j + 1], m + 1)):
                if c != 0.0:
                    A[m, m] += c
                    A[m, q] -= c
    scale = 0.0
    for m in range(n):
        scale = max(scale, A[m, m])
    for m in range(n):
        A[0, m] = 0.0
        A[m, 0] = 0.0
    A[0, 0] = scale if scale > 0 else 1.0
    inv = np.linalg.inv(A)
    for m in range(n):
        inv[0, m] = 0.0
        inv[m, 0] = 0.0
    return inv


@njit(cache=True)
def _vcycle(bxs, bys, idgs, es, fs, cinv, sweeps, over):
    """es[0] = the V-cycle applied to fs[0] (which it leaves as it is)."""
    L = len(es) - 1
    for lv in range(L):
        bx, by, idg, e, f = bxs[lv], bys[lv], idgs[lv], es[lv], fs[lv]
        e[:] = 0.0
        for _ in range(sweeps):
            _gs(bx, by, idg, e, f, 0)
            _gs(bx, by, idg, e, f, 1)
        fc = fs[lv + 1]
        fc[:] = 0.0
        n0, n1 = idg.shape
        for i in range(n0):                    # the residual, restricted as it is formed
            for j in range(n1):
                c = e[i + 1, j + 1]
                ae = (bx[i, j] * (c - e[i, j + 1]) + bx[i + 1, j] * (c - e[i + 2, j + 1])
                      + by[i, j] * (c - e[i + 1, j]) + by[i, j + 1] * (c - e[i + 1, j + 2]))
                fc[i // 2 + 1, j // 2 + 1] += f[i + 1, j + 1] - ae
    fc, ec = fs[L], es[L]
    m1 = idgs[L].shape[1]
    for m in range(cinv.shape[0]):
        s = 0.0
        for q in range(cinv.shape[1]):
            s += cinv[m, q] * fc[q // m1 + 1, q % m1 + 1]
        ec[m // m1 + 1, m % m1 + 1] = s
    for lv in range(L - 1, -1, -1):
        bx, by, idg, e, f = bxs[lv], bys[lv], idgs[lv], es[lv], fs[lv]
        ecs = es[lv + 1]
        n0, n1 = idg.shape
        for i in range(n0):
            for j in range(n1):
                e[i + 1, j + 1] += over * ecs[i // 2 + 1, j // 2 + 1]
        for _ in range(sweeps):
            _gs(bx, by, idg, e, f, 1)
            _gs(bx, by, idg, e, f, 0)


@njit(cache=True)
def _zero_mean(a, n):
    a -= np.sum(a) / n                 # halo included in the sum (zeros), then the halo reset
    a[0, :] = 0.0
    a[-1, :] = 0.0
    a[:, 0] = 0.0
    a[:, -1] = 0.0


@njit(cache=True)
def _dot(a, b):
    s = 0.0
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            s += a[i, j] * b[i, j]
    return s


@njit(cache=True)
def _step(p, r, d, q, alpha):
    """p += alpha d, r -= alpha q; returns r.r (one pass)."""
    s = 0.0
    for i in range(p.shape[0]):
        for j in range(p.shape[1]):
            p[i, j] += alpha * d[i, j]
            x = r[i, j] - alpha * q[i, j]
            r[i, j] = x
            s += x * x
    return s


@njit(cache=True)
def _direction(z, r, d, rz_old, first):
    """z -> z - mean(z) (the preconditioned residual kept at zero mean), then d = z + beta d with
    beta = r.z / rz_old (d = z on the first pass); returns r.z. The halo stays zero."""
    n0, n1 = z.shape[0] - 2, z.shape[1] - 2
    sz = srz = sr = 0.0
    for i in range(1, n0 + 1):
        for j in range(1, n1 + 1):
            sz += z[i, j]
            srz += r[i, j] * z[i, j]
            sr += r[i, j]
    mean = sz / (n0 * n1)
    rz = srz - mean * sr
    beta = 0.0 if first else rz / rz_old
    for i in range(1, n0 + 1):
        for j in range(1, n1 + 1):
            d[i, j] = (z[i, j] - mean) + beta * d[i, j]
    return rz


@njit(cache=True)
def _pcg(bxs, bys, idgs, es, fs, cinv, b, x0, tol, max_iter, sweeps, over, accept):
    """(p haloed, iterations, relative residual); iterations = -1 if neither tol was reached nor
    the residual stalled below accept (round-off: no halving in 5 iterations). The residual
    lives in fs[0] and the preconditioned one in es[0], where the V-cycle takes and leaves them."""
    bx, by, idg = bxs[0], bys[0], idgs[0]
    n = idg.size
    bnorm = np.sqrt(_dot(b, b))
    p = x0.copy()
    if bnorm == 0.0:
        return np.zeros_like(b), 0, 0.0
    q = np.zeros_like(b)
    d = np.zeros_like(b)
    r, z = fs[0], es[0]
    _apply(bx, by, idg, p, q)
    r[:] = b - q
    _vcycle(bxs, bys, idgs, es, fs, cinv, sweeps, over)
    rz = _direction(z, r, d, 1.0, True)
    mark, since = 1.0, 0
    for it in range(1, max_iter + 1):
        _apply(bx, by, idg, d, q)
        alpha = rz / _dot(d, q)
        res = np.sqrt(_step(p, r, d, q, alpha)) / bnorm
        if res < 0.5 * mark:
            mark, since = res, 0
        else:
            since += 1
        if res <= tol or (since >= 5 and res <= accept):
            _zero_mean(p, n)
            return p, it, res
        _vcycle(bxs, bys, idgs, es, fs, cinv, sweeps, over)
        rz = _direction(z, r, d, rz, False)
    return p, -1, np.sqrt(_dot(r, r)) / bnorm


class AggregationMultigrid:
    """solve(bu, bv, rhs, guess=None) -> p with div((1/rho) grad p) = rhs, zero mean (bu, bv the
    interior face coefficients 1 / (rho h^2), as vof2d.poisson takes them); guess: a start."""

    def __init__(self, n0, n1, *, tol=1e-14, max_iter=100, accept=1e-11, sweeps=2, coarsest=64, over=1.9):
        from numba.typed import List

        # tol: the relative residual aimed at (the direct solves reach 1e-15 to 2e-14; the volume
        # error per step is of this order); accept: what is still taken when round-off stalls CG
        # first (1e-13 to 4e-13 with water and air)
        self.tol, self.max_iter, self.accept, self.sweeps, self.over = tol, max_iter, accept, sweeps, over
        shapes = [(n0, n1)]
        while shapes[-1][0] * shapes[-1][1] > coarsest and min(shapes[-1]) > 1:
            a, b = shapes[-1]
            shapes.append(((a + 1) // 2, (b + 1) // 2))
        self.shapes = shapes
        self.bx, self.by, self.idg, self.e, self.f = List(), List(), List(), List(), List()
        for a, b in shapes:
            self.bx.append(np.zeros((a + 1, b)))
            self.by.append(np.zeros((a, b + 1)))
            self.idg.append(np.zeros((a, b)))
            for lst in (self.e, self.f):
                lst.append(np.zeros((a + 2, b + 2)))
        # plain references to the arrays a solve fills (a typed list's item costs 4 us from Python)
        self._bx0, self._by0, self._bxc, self._byc = self.bx[0], self.by[0], self.bx[-1], self.by[-1]
        self._b = np.zeros((n0 + 2, n1 + 2))
        self._x0 = np.zeros((n0 + 2, n1 + 2))
        self.iterations = 0
        self.solves = 0

    def solve(self, bu, bv, rhs, guess=None):
        self._bx0[1:-1] = bu
        self._by0[:, 1:-1] = bv
        _setup(self.bx, self.by, self.idg)
        cinv = _coarse_inverse(self._bxc, self._byc)
        b = self._b
        b[1:-1, 1:-1] = rhs.mean() - rhs            # the positive operator's right-hand side, consistent
        x0 = self._x0
        # the last sub-step's pressure is a good start (-A x = -rhs: x is the pressure itself)
        x0[1:-1, 1:-1] = 0.0 if guess is None else guess - guess.mean()
        p, it, res = _pcg(self.bx, self.by, self.idg, self.e, self.f, cinv, b, x0, self.tol, self.max_iter,
                          self.sweeps, self.over, self.accept)
        if it < 0:
            raise RuntimeError(f"pressure multigrid-CG did not reach {self.tol:g} in {self.max_iter} iterations "
                               f"(residual {res:.2e})")
        self.iterations += it
        self.solves += 1
        return p[1:-1, 1:-1].copy()
