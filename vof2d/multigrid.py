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

The coarsening stops at `coarsest` cells or fewer (120: 12 x 9 from 96 x 68 and 192 x 136),
solved by banded Cholesky along the shorter side, factored once a solve. The levels below cost
more in per-level overhead than they do (a 6 x 5 level's smoothing 1.3 us a cycle for 30 cells),
and the exact solve higher up saves iterations: on the FPSO section's stored systems at 96 x 68,
6.30 / 6.45 iterations a solve instead of 6.40 / 6.80 (18 / 37 % fill) and 3.8 / 6.7 % less CPU
a solve than down to 3 x 3 (benchmarks/pressure_solve.py, records/pressure_solve.txt). Stopping
at 24 x 17 saves more iterations (5.90 / 6.03) but its factor (0.12 Mflop) takes the gain back.

Arrays of cells carry a halo of zeros and the wall faces have zero coefficients, so the loops
have no branches. The V-cycle works in a colour-split storage (each row's red and black cells
in two arrays, _split), where a Gauss-Seidel half-sweep has unit stride: 130 us a cycle
at 100 x 70, against 220 us on the natural storage with the stride-2 loop. That storage is in
single precision: the V-cycle is only CG's preconditioner (its vectors, residuals and the
coarsest solve stay double), the iterations are the same (8.08 a solve at 100 x 70 in a sloshing
run, to 1e-9) and twice as many values fit a vector register: multigrid-CG 12 % faster.
"""
from __future__ import annotations

import numpy as np
from numba import njit
from numba.typed import List

from .sums import mean


@njit(cache=True, nogil=True, error_model="numpy")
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


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _split_row(row, e_out, o_out, ev, od):
    """One haloed row's cells at even j to e_out, at odd j to o_out (ev and od of them), each from
    position 1."""
    for k in range(ev):
        e_out[k + 1] = row[2 * k + 1]
    for k in range(od):
        o_out[k + 1] = row[2 * k + 2]


@njit(cache=True, nogil=True, error_model="numpy")
def _split(a, out):
    """Cell array a, haloed (n0 + 2, n1 + 2) -> out (2, n0 + 2, ceil(n1 / 2) + 2): cell (i, j) of
    colour (i + j) % 2 at [colour, i + 1, j // 2 + 1]. Halo and padding are left as they are (zero)."""
    n0, n1 = a.shape[0] - 2, a.shape[1] - 2
    ev, od = (n1 + 1) // 2, n1 // 2            # cells at even and at odd j in a row
    for i in range(n0):
        ce = i % 2                             # the colour of the even j in row i
        _split_row(a[i + 1], out[ce, i + 1], out[1 - ce, i + 1], ev, od)


@njit(cache=True, nogil=True, error_model="numpy")
def _merge(sp, a):
    """The inverse of _split."""
    n0, n1 = a.shape[0] - 2, a.shape[1] - 2
    ev, od = (n1 + 1) // 2, n1 // 2
    for i in range(n0):
        ce = i % 2
        row, e_in, o_in = a[i + 1], sp[ce, i + 1], sp[1 - ce, i + 1]
        for k in range(ev):
            row[2 * k + 1] = e_in[k + 1]
        for k in range(od):
            row[2 * k + 2] = o_in[k + 1]


@njit(cache=True, nogil=True, error_model="numpy")
def _split_coefficients(bx, by, S):
    """S[0..4, colour] = each cell's left, right, lower and upper face coefficient and inverse
    diagonal in the colour-split storage (zero in the padding, so padded cells stay zero). Row by
    row, each colour's cells written with unit stride (as _split): 14 instead of 21 us at 96 x 68,
    the same values."""
    n0, n1 = by.shape[0], bx.shape[1]
    ev, od = (n1 + 1) // 2, n1 // 2            # cells at even and at odd j in a row
    for i in range(n0):
        ce = i % 2                             # the colour of the even j in row i
        left, right, low = bx[i], bx[i + 1], by[i]
        for c, j0, count in ((ce, 0, ev), (1 - ce, 1, od)):
            L, R, D, U, I = S[0, c, i + 1], S[1, c, i + 1], S[2, c, i + 1], S[3, c, i + 1], S[4, c, i + 1]
            for k in range(count):
                j = j0 + 2 * k
                a, b, d, u = left[j], right[j], low[j], low[j + 1]
                L[k + 1] = a
                R[k + 1] = b
                D[k + 1] = d
                U[k + 1] = u
                I[k + 1] = 1.0 / (a + b + d + u)


@njit(cache=True, nogil=True, error_model="numpy")
def _setup(bxs, bys, Ss):
    """The coarse levels' coefficients from the finest's, and every level's split storage."""
    for lv in range(1, len(bxs)):
        _coarsen(bxs[lv - 1], bys[lv - 1], bxs[lv], bys[lv])
    for lv in range(len(bxs)):
        _split_coefficients(bxs[lv], bys[lv], Ss[lv])


@njit(cache=True, nogil=True, error_model="numpy")
def _apply(bx, by, p, out):
    """out = -div(b grad p) on the interior of the haloed arrays, as differences (a pressure of
    1e5 Pa with 1 Pa variations would lose five digits in d p - sum b p_nb); returns p.out (CG's
    step length), summed apart (_dot) so that the loop vectorises."""
    n0, n1 = p.shape[0] - 2, p.shape[1] - 2
    for i in range(n0):
        pc, pl, pr, o = p[i + 1], p[i], p[i + 2], out[i + 1]
        bl, br, bd = bx[i], bx[i + 1], by[i]
        for j in range(n1):
            c = pc[j + 1]
            o[j + 1] = (bl[j] * (c - pl[j + 1]) + br[j] * (c - pr[j + 1])
                        + bd[j] * (c - pc[j]) + bd[j + 1] * (c - pc[j + 2]))
    return _dot(p, out)


@njit(cache=True, nogil=True, error_model="numpy")
def _k_lower(i, colour):
    """Offset of the other colour's lower neighbour in the split storage's row i (1-based): -1
    where this colour's cells are the even j, 0 where they are the odd."""
    return -1 if (i - 1 + colour) % 2 == 0 else 0


@njit(cache=True, nogil=True, error_model="numpy")
def _gs_colour(L, R, D, U, I, F, E, O, colour):
    """Gauss-Seidel on one colour's cells E from the other colour's O, in the split storage: the
    inner loop has unit stride (8 instead of 18 us a half-sweep at 100 x 70 with the strided loop
    over the natural storage, the same updates in the same arithmetic order). In row i the other
    colour's lower and upper neighbours of cell k are k - 1 and k where the colour's cells are the
    even j, k and k + 1 where they are odd."""
    n0, m = E.shape[0] - 2, E.shape[1] - 2
    for i in range(1, n0 + 1):
        if _k_lower(i, colour) == -1:         # the two loops differ by a constant offset only,
            for k in range(1, m + 1):          # which lets them vectorise
                E[i, k] = (F[i, k] + L[i, k] * O[i - 1, k] + R[i, k] * O[i + 1, k]
                           + D[i, k] * O[i, k - 1] + U[i, k] * O[i, k]) * I[i, k]
        else:
            for k in range(1, m + 1):
                E[i, k] = (F[i, k] + L[i, k] * O[i - 1, k] + R[i, k] * O[i + 1, k]
                           + D[i, k] * O[i, k] + U[i, k] * O[i, k + 1]) * I[i, k]


@njit(cache=True, nogil=True, error_model="numpy")
def _smooth(S, F2, E2, sweeps, first):
    """sweeps red-black Gauss-Seidel sweeps, colour `first` first, in the split storage."""
    for _ in range(sweeps):
        for c in (first, 1 - first):
            _gs_colour(S[0, c], S[1, c], S[2, c], S[3, c], S[4, c], F2[c], E2[c], E2[1 - c], c)


@njit(cache=True, nogil=True, error_model="numpy")
def _smooth_from_zero(S, F2, E2, sweeps):
    """_smooth(S, F2, E2, sweeps, 0) from E2 = 0 without zeroing it: the first half-sweep's
    neighbours are all zero, so it is e = f / diagonal (the same values; the halo and padding
    are never written, so they are still zero)."""
    n0, m = E2.shape[1] - 2, E2.shape[2] - 2
    F, I, E = F2[0], S[4, 0], E2[0]
    for i in range(1, n0 + 1):
        for k in range(1, m + 1):
            E[i, k] = F[i, k] * I[i, k]
    _gs_colour(S[0, 1], S[1, 1], S[2, 1], S[3, 1], S[4, 1], F2[1], E2[1], E2[0], 1)
    _smooth(S, F2, E2, sweeps - 1, 0)


@njit(cache=True, nogil=True, error_model="numpy")
def _coarse_numbering(n0, n1):
    """(number of cell (i, j), bandwidth): along the shorter side, so the band is min(n0, n1)."""
    if n1 <= n0:
        return n1, 1, n1
    return 1, n0, n0


@njit(cache=True, nogil=True, error_model="numpy")
def _coarse_factor(bx, by):
    """Banded Cholesky factor U (U^T U = A) of the coarsest level's matrix with its first cell
    pinned (its row and column the identity times the largest diagonal), the same for every cycle
    of a solve, so made once per solve: Ub[m, d] = U[m, m + d], cells numbered m = i si + j sj
    along the shorter side (N b^2 operations). Right-looking, so the inner loops run along rows
    of Ub and vectorise."""
    n0, n1 = by.shape[0], bx.shape[1]
    si, sj, bw = _coarse_numbering(n0, n1)
    n = n0 * n1
    Ub = np.zeros((n + bw, bw + 1))       # rows beyond n: padding the updates may touch
    scale = 0.0
    for i in range(n0):
        for j in range(n1):
            m = i * si + j * sj
            Ub[m, 0] = bx[i, j] + bx[i + 1, j] + by[i, j] + by[i, j + 1]
            scale = max(scale, Ub[m, 0])
            if i < n0 - 1:
                Ub[m, si] = -bx[i + 1, j]
            if j < n1 - 1:
                Ub[m, sj] = -by[i, j + 1]
    Ub[0, 1:] = 0.0                      # the pinned cell's row (and so its column)
    Ub[0, 0] = scale if scale > 0 else 1.0
    for k in range(n):
        row = Ub[k]
        piv = np.sqrt(row[0])
        row[0] = piv
        for d in range(1, bw + 1):
            row[d] /= piv
        for d1 in range(1, bw + 1):
            a, target = row[d1], Ub[k + d1]
            if a != 0.0:
                for d2 in range(d1, bw + 1):
                    target[d2 - d1] -= a * row[d2]
    return Ub


@njit(cache=True, nogil=True, error_model="numpy")
def _coarse_solve(Ub, fc, ec, n0, n1, x):
    """ec = the pinned coarsest level's solution of fc (both split storage; x: work, n0 n1 + b)."""
    si, sj, bw = _coarse_numbering(n0, n1)
    n = n0 * n1
    x[:] = 0.0
    for i in range(n0):
        for j in range(n1):
            x[i * si + j * sj] = fc[(i + j) % 2, i + 1, j // 2 + 1]
    x[0] = 0.0
    for k in range(n):                   # U^T y = f, column by column
        row = Ub[k]
        y = x[k] / row[0]
        x[k] = y
        for d in range(1, bw + 1):
            x[k + d] -= row[d] * y
    for k in range(n - 1, -1, -1):       # U e = y
        row = Ub[k]
        s = x[k]
        for d in range(1, bw + 1):
            s -= row[d] * x[k + d]
        x[k] = s / row[0]
    x[0] = 0.0
    for i in range(n0):
        for j in range(n1):
            ec[(i + j) % 2, i + 1, j // 2 + 1] = x[i * si + j * sj]


@njit(cache=True, nogil=True, error_model="numpy")
def _residual_colour(S, F, E, c, Rc):
    """Rc = f - A e on colour c's cells (Rc shaped as one colour of the split storage), rows with
    unit stride (as _gs_colour)."""
    n0, m = E.shape[1] - 2, E.shape[2] - 2
    L, Rt, D, U, Fc, Ec, O = S[0, c], S[1, c], S[2, c], S[3, c], F[c], E[c], E[1 - c]
    for i in range(1, n0 + 1):
        lo = _k_lower(i, c)
        for k in range(1, m + 1):
            e = Ec[i, k]
            Rc[i, k] = Fc[i, k] - (L[i, k] * (e - O[i - 1, k]) + Rt[i, k] * (e - O[i + 1, k])
                                   + D[i, k] * (e - O[i, k + lo]) + U[i, k] * (e - O[i, k + lo + 1]))


@njit(cache=True, nogil=True, error_model="numpy")
def _restrict_residual(S, F, E, R, fc):
    """The residual f - A e of every cell summed into its 2 x 2 aggregate's entry of the coarse
    right-hand side fc (split storage both; fc's halo and padding are left zero), after a
    pre-smoothing that ended on colour 1: that half-sweep solved colour 1's equations, so their
    residual is zero (to round-off) and only colour 0's is formed, half the work. An aggregate's
    two colour-0 cells, (i, 2 jc) and (i + 1, 2 jc + 1) or their mirror, sit at the same place
    jc + 1 of the colour's rows i1 and i2: a unit-stride pass."""
    _residual_colour(S, F, E, 0, R)                    # R: one colour's storage
    m0, mc = fc.shape[1] - 2, R.shape[1] - 2           # coarse rows; aggregates along a row
    for ic in range(m0):
        i1, i2 = 2 * ic + 1, 2 * ic + 2                # 1-based fine rows (i2 may be the zero halo)
        even, odd = fc[ic % 2, ic + 1], fc[1 - ic % 2, ic + 1]
        for jc in range(0, mc, 2):
            even[jc // 2 + 1] = R[i1, jc + 1] + R[i2, jc + 1]
        for jc in range(1, mc, 2):
            odd[jc // 2 + 1] = R[i1, jc + 1] + R[i2, jc + 1]


@njit(cache=True, nogil=True, error_model="numpy")
def _prolong(E, ec, row, over):
    """e += over e_c of the cell's aggregate on colour 0's cells (split storage both): the coarse
    row in natural order first (row: work array), then the colour's two fine rows from it with
    unit stride. Colour 1's cells are left as they are: the post-smoothing's first half-sweep
    (colour 1) sets them from colour 0's alone, whatever they held."""
    n0, m = E.shape[1] - 2, E.shape[2] - 2
    E0 = E[0]
    for ic in range((n0 + 1) // 2):
        even, odd = ec[ic % 2, ic + 1], ec[1 - ic % 2, ic + 1]
        for jc in range(0, m, 2):
            row[jc] = even[jc // 2 + 1]
        for jc in range(1, m, 2):
            row[jc] = odd[jc // 2 + 1]
        for i in range(2 * ic + 1, min(2 * ic + 2, n0) + 1):
            for k in range(1, m + 1):
                E0[i, k] += over * row[k - 1]


@njit(cache=True, nogil=True, error_model="numpy")
def _vcycle(Ss, F2s, E2s, R2s, rows, Lb, n0c, n1c, xc, sweeps, over):
    """E2s[0] = the V-cycle applied to F2s[0], all in the colour-split storage (Lb: the coarsest
    level's factor, n0c x n1c cells; R2s, rows, xc: work arrays)."""
    L = len(E2s) - 1
    for lv in range(L):
        E2, F2 = E2s[lv], F2s[lv]
        _smooth_from_zero(Ss[lv], F2, E2, sweeps)
        _restrict_residual(Ss[lv], F2, E2, R2s[lv], F2s[lv + 1])
    _coarse_solve(Lb, F2s[L], E2s[L], n0c, n1c, xc)
    for lv in range(L - 1, -1, -1):
        _prolong(E2s[lv], E2s[lv + 1], rows[lv], over)
        _smooth(Ss[lv], F2s[lv], E2s[lv], sweeps, 1)      # colour 1 first: see _prolong


@njit(cache=True, nogil=True, error_model="numpy")
def _zero_mean(a, n):
    a -= np.sum(a) / n                 # halo included in the sum (zeros), then the halo reset
    a[0, :] = 0.0
    a[-1, :] = 0.0
    a[:, 0] = 0.0
    a[:, -1] = 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def _dot(a, b):
    """a.b over the whole haloed arrays (their halos zero), in four interleaved partial sums: one
    running sum waits on its last addition at every cell, four let the additions overlap (6 %
    less CPU a solve on stored 96 x 68 systems, 1.4 % and 3.1 % per cell-step at 96 x 68 and
    192 x 136 in benchmarks/step_ab.py against a3b540b; measured in scratch, not recorded). A
    fixed order, so the same sum on every machine."""
    x, y = a.ravel(), b.ravel()
    n = x.shape[0]
    m = n - n % 4
    s0 = s1 = s2 = s3 = 0.0
    for k in range(0, m, 4):
        s0 += x[k] * y[k]
        s1 += x[k + 1] * y[k + 1]
        s2 += x[k + 2] * y[k + 2]
        s3 += x[k + 3] * y[k + 3]
    for k in range(m, n):
        s0 += x[k] * y[k]
    return (s0 + s1) + (s2 + s3)


@njit(cache=True, nogil=True, error_model="numpy")
def _three_sums(z, r):
    """(sum z, r.z, sum r) over haloed arrays whose halos are zero, in one pass, each in _dot's
    order: _dot(z, ones), _dot(r, z) and _dot(r, ones) to the bit, ones being 1 on the interior
    and 0 on the halo (a x 1 = a, a x 0 = 0 = the halo's a)."""
    x, y = z.ravel(), r.ravel()
    n = x.shape[0]
    m = n - n % 4
    a0 = a1 = a2 = a3 = 0.0
    b0 = b1 = b2 = b3 = 0.0
    c0 = c1 = c2 = c3 = 0.0
    for k in range(0, m, 4):
        a0 += x[k]
        a1 += x[k + 1]
        a2 += x[k + 2]
        a3 += x[k + 3]
        b0 += y[k] * x[k]
        b1 += y[k + 1] * x[k + 1]
        b2 += y[k + 2] * x[k + 2]
        b3 += y[k + 3] * x[k + 3]
        c0 += y[k]
        c1 += y[k + 1]
        c2 += y[k + 2]
        c3 += y[k + 3]
    for k in range(m, n):
        a0 += x[k]
        b0 += y[k] * x[k]
        c0 += y[k]
    return (a0 + a1) + (a2 + a3), (b0 + b1) + (b2 + b3), (c0 + c1) + (c2 + c3)


@njit(cache=True, nogil=True, error_model="numpy")
def _step(p, r, d, q, alpha, out):
    """p += alpha d, r -= alpha q on the interior (the halos stay zero), the new r written to the
    V-cycle's split storage `out` row by row while the row is at hand (_split's values);
    returns r.r."""
    n0, n1 = r.shape[0] - 2, r.shape[1] - 2
    ev, od = (n1 + 1) // 2, n1 // 2
    for i in range(1, n0 + 1):
        pi, ri, di, qi = p[i], r[i], d[i], q[i]
        for j in range(1, n1 + 1):
            pi[j] += alpha * di[j]
            ri[j] -= alpha * qi[j]
        ce = (i - 1) % 2
        _split_row(ri, out[ce, i], out[1 - ce, i], ev, od)
    return _dot(r, r)


@njit(cache=True, nogil=True, error_model="numpy")
def _direction(z, r, d, rz_old, first):
    """z -> z - mean(z) (the preconditioned residual kept at zero mean), then d = z + beta d with
    beta = r.z / rz_old (d = z on the first pass); returns r.z. The halos stay zero."""
    n0, n1 = z.shape[0] - 2, z.shape[1] - 2
    sz, szr, sr = _three_sums(z, r)
    mean = sz / (n0 * n1)
    rz = szr - mean * sr
    beta = 0.0 if first else rz / rz_old
    for i in range(1, n0 + 1):
        zi, di = z[i], d[i]
        for j in range(1, n1 + 1):
            di[j] = (zi[j] - mean) + beta * di[j]
    return rz


@njit(cache=True, nogil=True, error_model="numpy")
def _pcg(bx, by, Ss, F2s, E2s, R2s, rows, Lb, n0c, n1c, r, z, b, x0, tol, max_iter, sweeps, over, accept):
    """(p haloed, iterations, relative residual); iterations = -1 if neither tol was reached nor
    the residual stalled below accept (round-off: no halving in 5 iterations). r, z: work arrays
    for the residual and the preconditioned residual, haloed."""
    n = (r.shape[0] - 2) * (r.shape[1] - 2)
    xc = np.empty(n0c * n1c + min(n0c, n1c))
    bnorm = np.sqrt(_dot(b, b))
    p = x0.copy()
    if not np.isfinite(bnorm):         # a NaN or overflow upstream: fail at once
        return p, -1, bnorm
    if bnorm == 0.0:
        return np.zeros_like(b), 0, 0.0
    q = np.zeros_like(b)
    d = np.zeros_like(b)
    _apply(bx, by, p, q)
    rf, bf, qf = r.ravel(), b.ravel(), q.ravel()
    for k in range(rf.shape[0]):
        rf[k] = bf[k] - qf[k]
    res = np.sqrt(_dot(r, r)) / bnorm
    # the start taken as it is only where it is exact to round-off (accept), not merely within tol:
    # a warm start's error below tol would then be carried from sub-step to sub-step uncorrected,
    # and it grows (a tilted tank at rest drifted to 4e-6 m/s in 100 sub-steps)
    if res <= min(tol, accept):
        _zero_mean(p, n)
        return p, 0, res
    _split(r, F2s[0])
    _vcycle(Ss, F2s, E2s, R2s, rows, Lb, n0c, n1c, xc, sweeps, over)
    _merge(E2s[0], z)
    rz = _direction(z, r, d, 1.0, True)
    mark, since = 1.0, 0
    for it in range(1, max_iter + 1):
        alpha = rz / _apply(bx, by, d, q)
        res = np.sqrt(_step(p, r, d, q, alpha, F2s[0])) / bnorm
        if res < 0.5 * mark:
            mark, since = res, 0
        else:
            since += 1
        if res <= tol or (since >= 5 and res <= accept):
            _zero_mean(p, n)
            return p, it, res
        _vcycle(Ss, F2s, E2s, R2s, rows, Lb, n0c, n1c, xc, sweeps, over)
        _merge(E2s[0], z)
        rz = _direction(z, r, d, rz, False)
    return p, -1, np.sqrt(_dot(r, r)) / bnorm


@njit(cache=True, nogil=True, error_model="numpy")
def _levels(shapes):
    """Zeroed face coefficients (n0+1, n1), (n0, n1+1) and V-cycle split storage of each level
    (shapes (L, 2)), as typed lists, with the finest and coarsest levels' coefficients apart (a
    typed list's item costs 4 us from Python)."""
    bx = List()
    by = List()
    S = List()
    F2 = List()
    E2 = List()
    R2 = List()
    rows = List()
    for lv in range(shapes.shape[0]):
        a, b = shapes[lv, 0], shapes[lv, 1]
        m = (b + 1) // 2
        bx.append(np.zeros((a + 1, b)))
        by.append(np.zeros((a, b + 1)))
        S.append(np.zeros((5, 2, a + 2, m + 2), dtype=np.float32))
        F2.append(np.zeros((2, a + 2, m + 2), dtype=np.float32))
        E2.append(np.zeros((2, a + 2, m + 2), dtype=np.float32))
        R2.append(np.zeros((a + 2, m + 2), dtype=np.float32))        # colour 0's residual alone
        rows.append(np.zeros(m + 2, dtype=np.float32))
    return bx, by, S, F2, E2, R2, rows, bx[0], by[0], bx[-1], by[-1]


class PressureSolveError(RuntimeError):
    """The iterative pressure solve did not converge (a NaN in its right-hand side, or stalled)."""


class AggregationMultigrid:
    """solve(bu, bv, rhs, guess=None) -> p with div((1/rho) grad p) = rhs, zero mean (bu, bv the
    interior face coefficients 1 / (rho h^2), as vof2d.poisson takes them); guess: a start."""

    def __init__(self, n0, n1, *, tol=1e-14, max_iter=100, accept=1e-11, sweeps=2, coarsest=120, over=1.9):
        # tol: the relative residual aimed at (the direct solves reach 1e-15 to 2e-14; the volume
        # error per step is of this order); accept: what is still taken when round-off stalls CG
        # first (1e-13 to 4e-13 with water and air), and how close a start must be to be taken
        # without an iteration; coarsest: the most cells of the level solved directly
        if int(sweeps) != sweeps or sweeps < 1:
            # the restriction takes colour 0's residual alone, which holds after a sweep ends on colour 1
            raise ValueError(f"sweeps must be a whole number >= 1 (got {sweeps})")
        self.tol, self.max_iter, self.accept, self.sweeps, self.over = tol, max_iter, accept, sweeps, over
        shapes = [(n0, n1)]
        while shapes[-1][0] * shapes[-1][1] > coarsest and min(shapes[-1]) > 1:
            a, b = shapes[-1]
            shapes.append(((a + 1) // 2, (b + 1) // 2))
        self.shapes = shapes
        # the levels' arrays in typed lists built by a cached numba function: a typed list filled
        # from Python compiles its append anew in every process (1.2 s of a `hybrid tank` start-up)
        (self.bx, self.by, self.S, self.F2, self.E2, self.R2, self.rows,
         self._bx0, self._by0, self._bxc, self._byc) = _levels(np.array(shapes, dtype=np.int64))
        self._b = np.zeros((n0 + 2, n1 + 2))
        self._x0 = np.zeros((n0 + 2, n1 + 2))
        self._r = np.zeros((n0 + 2, n1 + 2))       # CG's residual and preconditioned residual
        self._z = np.zeros((n0 + 2, n1 + 2))
        self.iterations = 0
        self.solves = 0

    def kernel_args(self):
        """What mg_solve takes besides the system and the guess, in its order (for a caller that
        solves inside its own numba function: vof2d.substep)."""
        return (self._bx0, self._by0, self.bx, self.by, self.S, self.F2, self.E2, self.R2, self.rows, self._bxc,
                self._byc, self.shapes[-1][1], self._r, self._z, self._b, self._x0, self.tol, self.max_iter,
                self.sweeps, self.over, self.accept)

    def count(self, it, res):
        """Book one solve's iterations; a solve that failed (it < 0) raises PressureSolveError."""
        if it < 0:
            raise PressureSolveError(f"pressure multigrid-CG did not reach {self.tol:g} in {self.max_iter} iterations "
                                     f"(residual {res:.2e})")
        self.iterations += it
        self.solves += 1

    def solve(self, bu, bv, rhs, guess=None):
        p, it, res = mg_solve(bu, bv, rhs, np.zeros(rhs.shape) if guess is None else guess, *self.kernel_args())
        self.count(it, res)
        return p


@njit(cache=True, nogil=True, error_model="numpy")
def mg_solve(bu, bv, rhs, guess, bx0, by0, bx, by, S, F2, E2, R2, rows, bxc, byc, n1c, r, z, b, x0, tol, max_iter,
             sweeps, over, accept):
    """(p (n0, n1) zero mean, iterations, relative residual) of the system AggregationMultigrid.solve
    describes, from `guess` (its mean removed); iterations -1: not solved."""
    bx0[1:-1] = bu
    by0[:, 1:-1] = bv
    _setup(bx, by, S)
    Lb = _coarse_factor(bxc, byc)
    m = mean(rhs)
    n0, n1 = rhs.shape
    for i in range(n0):                     # the positive operator's right-hand side, consistent
        for j in range(n1):
            b[i + 1, j + 1] = m - rhs[i, j]
    # the last sub-step's pressure is a good start (-A x = -rhs: x is the pressure itself)
    g = mean(guess)
    for i in range(n0):
        for j in range(n1):
            x0[i + 1, j + 1] = guess[i, j] - g
    p, it, res = _pcg(bx0, by0, S, F2, E2, R2, rows, Lb, byc.shape[0], n1c, r, z, b, x0, tol, max_iter, sweeps, over,
                      accept)
    return p[1:-1, 1:-1].copy(), it, res
