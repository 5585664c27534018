"""What a better interpolation would give the tank's pressure solve (issue 26): CG iterations to the
tank's tolerance on the FPSO section's stored pressure systems (benchmarks/pressure_solve.py's 40
systems at 18 and 37 % fill, every fourth of them), preconditioned by V-cycles on the same 2 x 2
aggregates with the piecewise-constant interpolation of vof2d.multigrid or with a smoothed one
(smoothed aggregation: P = (I - w D^-1 A) P0, Galerkin coarse operators P^T A P, which are
9-point where the constant interpolation's stay 5-point). A scipy model of the cycles, for
their iteration counts and operator complexity (the coarse operators' nonzeros over the fine
one's), not their speed:

  constant, red-black GS    vof2d.multigrid's cycle (2 red-black Gauss-Seidel sweeps, reversed
                            after the coarse correction, the correction scaled by 1.9, the
                            coarsest level of at most 120 cells solved exactly);
  constant, symmetric GS    the same with lexicographic Gauss-Seidel (forward, then backward);
  smoothed w 0.5 / 0.67 / 4/3 rho   the smoothed interpolation with that weight (rho: the
                            spectral radius of D^-1 A), symmetric GS, no scaling.

    python benchmarks/pressure_interpolation.py
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spl

sys.path.insert(0, str(Path(__file__).parent))
from pressure_solve import systems  # noqa: E402
from record import commit, header  # noqa: E402

from vof2d.poisson import TANK_TOL  # noqa: E402


def matrix(bu, bv):
    """The pressure operator sum b (p - p_nb) of the face coefficients (interior faces), sparse."""
    n0, n1 = bu.shape[0] + 1, bu.shape[1]
    idx = np.arange(n0 * n1).reshape(n0, n1)
    rows, cols, vals = [], [], []
    for a, b, w in ((idx[:-1, :], idx[1:, :], bu), (idx[:, :-1], idx[:, 1:], bv)):
        a, b, w = a.ravel(), b.ravel(), w.ravel()
        rows += [a, b, a, b]
        cols += [a, b, b, a]
        vals += [w, w, -w, -w]
    A = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n0 * n1,) * 2)
    return A, (n0, n1)


def tentative(shape):
    """The piecewise-constant interpolation from 2 x 2 aggregates, and the coarse shape."""
    n0, n1 = shape
    m0, m1 = (n0 + 1) // 2, (n1 + 1) // 2
    i, j = np.meshgrid(np.arange(n0), np.arange(n1), indexing="ij")
    agg = (i // 2) * m1 + (j // 2)
    return sp.csr_matrix((np.ones(n0 * n1), (np.arange(n0 * n1), agg.ravel())), shape=(n0 * n1, m0 * m1)), (m0, m1)


def hierarchy(A, shape, kind, coarsest=120):
    """[(A, shape, P)] per level, the last (A, shape, its pinned inverse)."""
    levels = []
    while shape[0] * shape[1] > coarsest:
        P0, cshape = tentative(shape)
        if kind == "agg":
            P = P0
        else:
            d = A.diagonal()
            DA = sp.diags(1.0 / np.where(d > 0, d, 1.0)) @ A
            if kind == "sa":
                w = 4 / 3 / spl.eigsh(DA, k=1, which="LM", return_eigenvectors=False, tol=1e-3)[0]
            else:
                w = float(kind[2:])
            P = (P0 - w * (DA @ P0)).tocsr()
        levels.append((A, shape, P))
        A, shape = (P.T @ A @ P).tocsr(), cshape
    dense = A.toarray()
    dense[0, :] = 0.0                  # the constant null space: one cell pinned
    dense[0, 0] = 1.0
    levels.append((A, shape, np.linalg.inv(dense)))
    return levels


def smooth(A, f, x, mode, colour, reverse, sweeps=2):
    if mode == "rb":
        d = A.diagonal()
        for _ in range(sweeps):
            for c in ((1, 0) if reverse else (0, 1)):
                m = colour == c
                x[m] += (f - A @ x)[m] / d[m]
        return x
    tri = sp.triu(A, format="csr") if reverse else sp.tril(A, format="csr")
    for _ in range(sweeps):
        x = x + spl.spsolve_triangular(tri, f - A @ x, lower=not reverse)
    return x


def vcycle(levels, f, lv, mode, over):
    A, shape, P = levels[lv]
    if lv == len(levels) - 1:
        g = f.copy()
        g[0] = 0.0
        e = P @ g
        return e - e.mean()
    i, j = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
    colour = ((i + j) % 2).ravel()
    x = smooth(A, f, np.zeros_like(f), mode, colour, False)
    x = x + over * (P @ vcycle(levels, P.T @ (f - A @ x), lv + 1, mode, over))
    return smooth(A, f, x, mode, colour, True)


def pcg(A, b, x0, precondition, tol=TANK_TOL, max_iter=100):
    """Iterations of CG from x0 to ||r|| <= tol ||b|| (the iterates' mean kept zero), -1 if not met."""
    bn = np.linalg.norm(b)
    x = x0.copy()
    r = b - A @ x
    if np.linalg.norm(r) <= tol * bn:
        return 0
    z = precondition(r)
    z -= z.mean()
    d, rz = z.copy(), r @ z
    for it in range(1, max_iter + 1):
        q = A @ d
        a = rz / (d @ q)
        x += a * d
        r -= a * q
        if np.linalg.norm(r) <= tol * bn:
            return it
        z = precondition(r)
        z -= z.mean()
        rz, old = r @ z, rz
        d = z + rz / old * d
    return -1


VARIANTS = (("constant, red-black GS", "agg", "rb", 1.9), ("constant, symmetric GS", "agg", "sym", 1.9),
            ("smoothed w 0.5, symmetric GS", "sa0.5", "sym", 1.0), ("smoothed w 0.67, symmetric GS", "sa0.67", "sym", 1.0),
            ("smoothed w 4/3 rho, symmetric GS", "sa", "sym", 1.0))


def main(argv=None):
    print("\n".join(header("python benchmarks/pressure_interpolation.py", f"the checkout at {commit()}",
                           "printed by: benchmarks/pressure_interpolation.py")))
    print(f"CG iterations to a relative residual of {TANK_TOL:g} from the last pressure, on every fourth of the 40 "
          "stored systems per filling (96 x 68, rolled 4 deg at 0.6 rad/s)")
    for fill in (0.18, 0.37):
        cu, cv, rhs, last, _, _ = systems(fill)
        for name, kind, mode, over in VARIANTS:
            its, cplx = [], None
            for s in range(0, len(rhs), 4):
                A, shape = matrix(cu[s], cv[s])
                b = (rhs[s].mean() - rhs[s]).ravel()
                x0 = (last[s] - last[s].mean()).ravel()
                lev = hierarchy(A, shape, kind)
                if cplx is None:
                    cplx = sum(level[0].nnz for level in lev) / lev[0][0].nnz
                its.append(pcg(A, b, x0, lambda r, lev=lev: vcycle(lev, r, 0, mode, over)))
            print(f"  {100 * fill:.0f} % {name:34s} {np.mean(its):.2f} iterations a solve (of {len(its)}), "
                  f"operator complexity {cplx:.2f}")


if __name__ == "__main__":
    main()
