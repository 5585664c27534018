"""The pressure Poisson equation div((1/rho) grad p) = s on the MAC grid, walls impermeable.

-A (A the operator) is symmetric positive semi-definite, its null space the constants; the
constant is fixed by p = 0 in one cell k for the direct solves (row and column k replaced by
the identity, which keeps the matrix symmetric: with p_k = 0 the column's terms vanish anyway)
and by a zero mean for multigrid-CG. The corrected velocity must be divergence-free to
round-off, which the VOF advection needs to conserve volume exactly: the direct solves give it
after one step of iterative refinement, multigrid-CG after close_divergence.

- conjugate gradients preconditioned by an aggregation multigrid V-cycle (vof2d.multigrid), the
  default: in a tank sub-step iterated to a relative residual of 1e-7 (TANK_TOL) from the last
  pressure (6-7 iterations), then close_divergence. Whole tank runs, FPSO section: 0.68 against 1.07 us
  per cell-step banded at 48 x 34, 1.46 against 1.56 at 24 x 17, 0.61 against 1.28 at 64 x 44;
  from zero to 1e-14: 4.5 ms at 100 x 70 and 15.6 ms at 190 x 130 (13-14 iterations);
- banded Cholesky (LAPACK pbtrf through scipy) with the cells numbered along the shorter side,
  bandwidth b = min(n0, n1): N b^2 operations (10.3 / 66.8 ms at 100 x 70 / 190 x 130);
- sparse LU (SuperLU, minimum degree on A + A^T): 17.4 / 80.5 ms.
"""
from __future__ import annotations

import numpy as np
from numba import njit

# Relative residual multigrid-CG is iterated to inside a tank sub-step: the projected velocity's
# leftover divergence is then removed exactly by close_divergence, so the volume does not need
# the solve's round-off floor (1e-14: 12.0 iterations a solve at 100 x 70; 1e-9: 8.1; 1e-7:
# 6.3, the velocity then within about 1e-7 of its scale, the forced-roll check unchanged to
# 0.02 %). A tank at rest stays exactly at rest: its first pressure is the exact hydrostatic
# one and CG then stops before its first iteration. Not looser: at 1e-6 (5.7 iterations instead
# of 6.7 on the FPSO section at 96 x 68, about a tenth of a sub-step, benchmarks/cell_step.py) the forced
# responses move by at most 0.03 % (0.16 % at the sway tank's wall at 1.5 w1), but a tilted or
# accelerated tank settling to rest keeps spurious currents of 5.5 mm/s (tests/test_vof_tank.py
# holds 1.7) and the wall pressures' vertical force is off by 1e-6 of the weight they carry.
TANK_TOL = 1e-7


@njit(cache=True, nogil=True, error_model="numpy")
def close_divergence(u, v, dx, dy):
    """Remove the discrete divergence a pressure solve leaves in the MAC velocity (u (n0+1, n1),
    v (n0, n1+1), wall faces zero), exactly: each column's v faces carry their cells' residuals
    upwards, the top row's u faces carry the columns' sums to the right, and the last cell keeps
    their total, which the walls make zero to round-off. The change is of the order of the
    solve's residual (TANK_TOL relative), and it lets the VOF split conserve volume to round-off
    without iterating the solve to its round-off floor."""
    n0, n1 = v.shape[0], u.shape[1]
    idx, idy = 1.0 / dx, 1.0 / dy          # the divergence as vof2d.faces.pressure_system forms it
    # row by row across the columns: each column's carry depends on the face below it, so the
    # columns' chains are interleaved instead of run one after the other
    for j in range(n1 - 1):
        for i in range(n0):
            d = (u[i + 1, j] - u[i, j]) * idx + (v[i, j + 1] - v[i, j]) * idy
            v[i, j + 1] -= d * dy
    j = n1 - 1
    for i in range(n0 - 1):
        d = (u[i + 1, j] - u[i, j]) * idx + (v[i, j + 1] - v[i, j]) * idy
        u[i + 1, j] -= d * dx


def apply(p, bu, bv):
    """A p with bu (n0-1, n1), bv (n0, n1-1) the interior face coefficients 1 / (rho h^2)."""
    out = np.zeros_like(p)
    fx = bu * (p[1:] - p[:-1])
    fy = bv * (p[:, 1:] - p[:, :-1])
    out[:-1] += fx
    out[1:] -= fx
    out[:, :-1] += fy
    out[:, 1:] -= fy
    return out


def _banded(bu, bv, k):
    """Upper band storage of -A (pinned at flat cell k), numbering i * n1 + j (j fastest)."""
    n0, n1 = bv.shape[0], bu.shape[1]
    N = n0 * n1
    ab = np.zeros((n1 + 1, N))
    diag = np.zeros((n0, n1))
    diag[:-1] += bu
    diag[1:] += bu
    diag[:, :-1] += bv
    diag[:, 1:] += bv
    # neighbour j-1 -> j (offset 1): ab[n1 - 1, m] = a[m - 1, m]
    up1 = np.zeros((n0, n1))
    up1[:, 1:] = -bv
    # neighbour i-1 -> i (offset n1): ab[0, m] = a[m - n1, m]
    upn = np.zeros((n0, n1))
    upn[1:] = -bu
    d, u1, un = diag.ravel(), up1.ravel(), upn.ravel()
    scale = float(np.mean(d))
    d[k] = scale
    u1[k] = 0.0
    if k + 1 < N:
        u1[k + 1] = 0.0
    un[k] = 0.0
    if k + n1 < N:
        un[k + n1] = 0.0
    ab[n1] = d
    ab[n1 - 1] = u1
    ab[0] = un
    return ab


class PressureSolver:
    """solve(bu, bv, rhs, k, guess=None) -> p with A p = rhs, p_k = 0 (rhs_k is ignored; the
    iterative solve starts from guess, e.g. the last sub-step's pressure)."""

    def __init__(self, n0, n1, method="auto", tol=1e-14):
        if method == "auto":
            method = "multigrid"
        if method not in ("banded", "lu", "multigrid"):
            raise ValueError(f"method must be 'auto', 'banded', 'lu' or 'multigrid', got {method!r}")
        self.method, self.n0, self.n1 = method, n0, n1
        self.transpose = n1 > n0           # number along the shorter side
        if method == "multigrid":
            from .multigrid import AggregationMultigrid
            self._mg = AggregationMultigrid(n0, n1, tol=tol)

    def solve(self, bu, bv, rhs, k, guess=None):
        if self.method == "multigrid":
            # zero mean instead of p_k = 0 (the caller removes the mean); the guess is a start
            return self._mg.solve(bu, bv, rhs, guess)
        if self.method == "lu":
            return self._lu(bu, bv, rhs, k)
        if self.transpose:
            kt = (k % self.n1) * self.n0 + k // self.n1
            return self._band(bv.T, bu.T, rhs.T, kt).T
        return self._band(bu, bv, rhs, k)

    def _band(self, bu, bv, rhs, k):
        # scipy imported here, as splu below: a multigrid run (every case's default) never loads it
        from scipy.linalg import cho_solve_banded, cholesky_banded

        shape = rhs.shape
        c = cholesky_banded(_banded(bu, bv, k), lower=False, check_finite=False)
        b = -rhs.ravel().copy()
        b[k] = 0.0
        p = cho_solve_banded((c, False), b, check_finite=False)
        p[k] = 0.0
        r = b + apply(p.reshape(shape), bu, bv).ravel()
        r[k] = 0.0
        p += cho_solve_banded((c, False), r, check_finite=False)
        p[k] = 0.0
        return p.reshape(shape)

    def _lu(self, bu, bv, rhs, k):
        from scipy.sparse import coo_matrix
        from scipy.sparse.linalg import splu

        n0, n1 = self.n0, self.n1
        idx = np.arange(n0 * n1).reshape(n0, n1)
        rows, cols, vals = [], [], []
        diag = np.zeros((n0, n1))
        for a, b, w in ((idx[:-1], idx[1:], bu), (idx[:, :-1], idx[:, 1:], bv)):
            rows += [a.ravel(), b.ravel()]
            cols += [b.ravel(), a.ravel()]
            vals += [w.ravel(), w.ravel()]
        diag[:-1] -= bu
        diag[1:] -= bu
        diag[:, :-1] -= bv
        diag[:, 1:] -= bv
        rows.append(idx.ravel())
        cols.append(idx.ravel())
        vals.append(diag.ravel())
        r, cc, vv = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
        keep = r != k
        r, cc, vv = np.concatenate([r[keep], [k]]), np.concatenate([cc[keep], [k]]), np.concatenate([vv[keep], [1.0]])
        a = coo_matrix((vv, (r, cc)), shape=(n0 * n1, n0 * n1)).tocsc()
        b = rhs.ravel().copy()
        b[k] = 0.0
        lu = splu(a, permc_spec="MMD_AT_PLUS_A")     # minimum degree on A + A^T: 30 % faster than COLAMD here
        p = lu.solve(b)
        p += lu.solve(b - a @ p)
        return p.reshape(n0, n1)
