"""Retardation functions K(t) = (2/pi) int_0^inf B(w) cos(w t) dw from BEM damping.

BEM damping comes on a non-uniform grid that starts above 0 and stops at a cut-off G
where B is still a few percent of its peak. The finite part int_0^G is done on a smooth
interpolant of B (B(0) = 0 added), integrated exactly per segment (irf.quadrature), so
no frequency spacing aliases the result. What lies beyond G is the truncation error that
seed 002 corrects with Kim's term, eqs (23)-(24): the tail B(w) ~ B(G) (G/w)^2, i.e.
R'(0) = -G^2 B(G). On real hulls the tail often falls faster than w^-2 and the fixed
exponent over-corrects K(0); correction="fit" fits the exponent n to the data's last
clean part and integrates B(G)(G/w)^n in closed form (generalised exponential integral).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from .quadrature import filon_transform

CORRECTIONS = (None, "kim", "fit")
MIN_TAIL_EXPONENT = 1.5    # K(0) is finite only for n > 1; below 1.5 the fit is not trusted
MAX_TAIL_EXPONENT = 12.0


@dataclass
class TailInfo:
    """What the truncation correction did, per kernel entry."""
    cutoff: float                 # G, rad/s
    correction: str | None
    exponent: np.ndarray          # n of the tail B(G)(G/w)^n per entry (nan where no tail)
    tail_share_K0: np.ndarray     # tail's contribution to K(0) over the corrected K(0)
    fit_ok: np.ndarray            # False where the fit fell back to n = 2


def _as_entries(damping):
    damping = np.asarray(damping, dtype=float)
    if damping.ndim == 1:
        return damping[:, None], ()
    if damping.ndim == 3 and damping.shape[1] == damping.shape[2]:
        n = damping.shape[1]
        return damping.reshape(damping.shape[0], n * n), (n, n)
    raise ValueError(f"damping must have shape (n_omega,) or (n_omega, n, n); got {damping.shape}")


def _check_frequencies(omega):
    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or omega.size < 4:
        raise ValueError("omega must be a 1-D array of at least 4 frequencies (rad/s)")
    if not np.all(np.isfinite(omega)) or np.any(omega <= 0):
        raise ValueError("omega must hold finite, positive frequencies (rad/s); put omega = 0 and inf elsewhere")
    if np.any(np.diff(omega) <= 0):
        raise ValueError("omega must be strictly increasing (sort the database and drop duplicates)")
    return omega


def fit_tail_exponent(omega, values, fraction=0.25, min_points=4):
    """Exponent n of |B| ~ w^-n over the last `fraction` of the data.

    Returns (n, ok). ok is False where the end of the data is not a clean decay
    (sign change, growth, or too few points); n is then the Kim value 2.
    """
    omega = np.asarray(omega, float)
    m = max(min_points, int(round(fraction * omega.size)))
    w, b = omega[-m:], np.asarray(values, float)[-m:]
    if np.any(b == 0) or np.any(np.sign(b) != np.sign(b[-1])):
        return 2.0, False
    a = np.abs(b)
    if np.any(np.diff(a) > 0.02 * a.max()):      # not decaying: a peak or an irregular-frequency spike
        return 2.0, False
    slope = np.polyfit(np.log(w), np.log(a), 1)[0]
    n = float(np.clip(-slope, MIN_TAIL_EXPONENT, MAX_TAIL_EXPONENT))
    return n, True


def tail_kernel_shape(n, z):
    """J_n(z) = int_1^inf s^-n cos(z s) ds for z >= 0 (n > 1); J_n(0) = 1/(n - 1).

    n = 2 is Kim's case, J_2(z) = cos z + z si(z), si(z) = Si(z) - pi/2. Other n go through
    the generalised exponential integral, J_n(z) = Re E_n(-i z) = Re[exp(i z) g_n(z)] with
    g_n(z) = exp(-i z) E_n(-i z) = int_0^inf exp(i z u) (1 + u)^-n du, which is smooth and
    slowly varying in z: it is evaluated (mpmath) on a logarithmic grid and interpolated,
    so the cost does not grow with the number of times.
    """
    from scipy.interpolate import CubicSpline  # here: scipy.interpolate is 0.4 s of an import
    from scipy.special import sici

    z = np.asarray(z, dtype=float)
    if abs(n - 2.0) < 1e-12:
        si_, _ = sici(z)
        return np.cos(z) + z * (si_ - np.pi / 2)
    zmax = float(np.max(z)) if z.size else 0.0
    out = np.full(z.shape, 1.0 / (n - 1.0))
    pos = z > 0
    if not np.any(pos):
        return out
    zmin = float(np.min(z[pos]))
    zg, g = _smooth_tail_factor(float(n), min(zmin, 1e-3), max(zmax, 1.0))
    lz = np.log(z[pos])
    re = CubicSpline(zg, g.real)(lz)
    im = CubicSpline(zg, g.imag)(lz)
    out[pos] = np.cos(z[pos]) * re - np.sin(z[pos]) * im
    return out


def _smooth_tail_factor(n, zmin, zmax, per_decade=60):
    """(log z grid, g_n on it) with g_n(z) = exp(-i z) E_n(-i z)."""
    import mpmath

    m = max(8, int(np.ceil(per_decade * np.log10(zmax / zmin))) + 1)
    lz = np.linspace(np.log(zmin), np.log(zmax), m)
    g = np.array([complex(mpmath.exp(-1j * zk) * mpmath.expint(n, -1j * zk)) for zk in np.exp(lz)])
    return lz, g


def retardation_function(omega, damping, t, correction="kim", *, b_at_zero=0.0,
                         fine_points=2048, return_info=False):
    """K(t) from radiation damping B(omega).

    omega: (n_omega,) increasing, > 0 (rad/s). damping: (n_omega,) or (n_omega, n, n).
    t: times (s), >= 0. correction: None (plain truncated transform), "kim" (seed 002
    eq. 24, w^-2 tail) or "fit" (power-law tail with fitted exponent).
    b_at_zero: B(0) added to the data (0 for a body in deep water); None adds nothing.
    Returns K of shape (n_t,) or (n_t, n, n); with return_info=True, (K, TailInfo).
    """
    if correction not in CORRECTIONS:
        raise ValueError(f"correction must be one of {CORRECTIONS}, got {correction!r}")
    omega = _check_frequencies(omega)
    b, shape = _as_entries(damping)
    if b.shape[0] != omega.size:
        raise ValueError(f"damping has {b.shape[0]} frequencies, omega has {omega.size}")
    if not np.all(np.isfinite(b)):
        raise ValueError("damping contains NaN or inf")
    t = np.atleast_1d(np.asarray(t, dtype=float))
    if np.any(t < 0):
        raise ValueError("t must be >= 0 s")
    cutoff = omega[-1]
    if t.size > 1 and np.max(np.diff(t)) > np.pi / cutoff:
        warnings.warn(f"time step {np.max(np.diff(t)):.3g} s does not resolve the cut-off frequency "
                      f"{cutoff:.3g} rad/s (needs <= pi/G = {np.pi / cutoff:.3g} s)", stacklevel=2)

    w_nodes, b_nodes = omega, b
    if b_at_zero is not None:
        w_nodes = np.concatenate([[0.0], omega])
        b_nodes = np.vstack([np.full((1, b.shape[1]), float(b_at_zero)), b])
    # The spline only carries the data's shape between BEM points; the fine grid makes its
    # piecewise-linear image indistinguishable from it.
    from scipy.interpolate import CubicSpline

    spline = CubicSpline(w_nodes, b_nodes, axis=0, bc_type="not-a-knot")
    w_fine = np.linspace(w_nodes[0], cutoff, fine_points)
    w_fine = np.union1d(w_fine, omega)
    k = (2.0 / np.pi) * filon_transform(w_fine, spline(w_fine), t, "cos")

    n_entries = b.shape[1]
    exponent = np.full(n_entries, np.nan)
    fit_ok = np.ones(n_entries, bool)
    tail0 = np.zeros(n_entries)
    if correction is not None:
        for e in range(n_entries):
            b_g = b[-1, e]
            if b_g == 0.0:
                continue
            if correction == "kim":
                n = 2.0
            else:
                n, fit_ok[e] = fit_tail_exponent(omega, b[:, e])
            exponent[e] = n
            tail = (2.0 / np.pi) * b_g * cutoff * tail_kernel_shape(n, cutoff * t)
            k[:, e] += tail
            tail0[e] = (2.0 / np.pi) * b_g * cutoff / (n - 1.0)
    k0 = (2.0 / np.pi) * filon_transform(w_fine, spline(w_fine), [0.0], "cos")[0] + tail0
    with np.errstate(invalid="ignore", divide="ignore"):
        share = np.where(k0 != 0, tail0 / k0, 0.0)

    k = k.reshape((t.size,) + shape)
    if not return_info:
        return k
    info = TailInfo(cutoff, correction, exponent.reshape(shape), share.reshape(shape), fit_ok.reshape(shape))
    return k, info


def default_time_grid(omega, t_max=None):
    """A time grid that resolves the cut-off frequency (8 points per pi/G) out to t_max.

    Without t_max: 2 pi / (median frequency spacing), the longest memory the data can describe.
    """
    omega = _check_frequencies(omega)
    dt = np.pi / (8.0 * omega[-1])
    if t_max is None:
        t_max = 2.0 * np.pi / np.median(np.diff(omega))
    n = int(np.ceil(t_max / dt)) + 1
    return np.linspace(0.0, (n - 1) * dt, n)


def frequency_response(t, kernel, omega):
    """A(w) - A(inf) and B(w) rebuilt from K(t): the inverse of the transforms above.

    B(w) = int_0^T K cos(w t) dt,  A(w) - A(inf) = -(1/w) int_0^T K sin(w t) dt.
    Returns (dA, B) with shape (n_omega,) + kernel.shape[1:].
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    if np.any(omega <= 0):
        raise ValueError("omega must be > 0 to rebuild A(w) from K(t)")
    kernel = np.asarray(kernel, float)
    bb = filon_transform(t, kernel, omega, "cos")
    ss = filon_transform(t, kernel, omega, "sin")
    da = -ss / omega.reshape((-1,) + (1,) * (kernel.ndim - 1))
    return da, bb
