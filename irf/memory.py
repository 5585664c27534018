"""The radiation memory force mu(t) = int_0^t K(t - tau) xdot(tau) dtau on a fixed step.

Two models with one interface, so a ship integrator can treat the current step's term
implicitly (it is stiff when K(0) h is large next to the mass):

    mu_{n+1} = implicit_matrix @ xdot_{n+1} + history()          (history(): known before the step)
    memory.advance(xdot_{n+1})  -> mu_{n+1}                      (commits the step)

ConvolutionMemory: trapezoidal rule on the sampled kernel out to a horizon where K has
decayed; one tensordot per step over a ring buffer, no Python loop over the history.
StateSpaceMemory: K_ij(t) ~ Re sum_k r_k exp(s_k t) from a Hankel-SVD (ERA) realisation
of each entry, poles forced stable, residues refitted by least squares; exact
first-order-hold update per step, so the cost does not grow with the memory length.
Both are second-order accurate in the step.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def _as_matrix_kernel(kernel):
    kernel = np.asarray(kernel, float)
    if kernel.ndim == 1:
        kernel = kernel[:, None, None]
    if kernel.ndim != 3 or kernel.shape[1] != kernel.shape[2]:
        raise ValueError(f"kernel must have shape (n_t,) or (n_t, n, n); got {kernel.shape}")
    return kernel


def memory_horizon(t, kernel, tol=1e-3):
    """Smallest time after which |K| stays below tol * max|K| (over all entries)."""
    kernel = _as_matrix_kernel(kernel)
    env = np.max(np.abs(kernel), axis=(1, 2))
    above = np.nonzero(env > tol * env.max())[0]
    return float(t[min(above[-1] + 1, len(t) - 1)])


def resample_kernel(t, kernel, dt, horizon):
    """K on the step dt from 0 to horizon (linear interpolation of a finer sampling)."""
    kernel = _as_matrix_kernel(kernel)
    n = int(round(horizon / dt)) + 1
    tt = np.arange(n) * dt
    if tt[-1] > t[-1] + 1e-12:
        raise ValueError(f"horizon {horizon} s is beyond the kernel's last time {t[-1]} s")
    flat = kernel.reshape(kernel.shape[0], -1)
    out = np.stack([np.interp(tt, t, flat[:, e]) for e in range(flat.shape[1])], axis=1)
    return out.reshape((n,) + kernel.shape[1:])


class ConvolutionMemory:
    """Trapezoidal convolution with the kernel sampled at the step dt."""

    def __init__(self, t, kernel, dt, horizon=None, tol=1e-3):
        if dt <= 0:
            raise ValueError("dt must be > 0 s")
        if horizon is None:
            horizon = memory_horizon(t, kernel, tol)
        self.dt = float(dt)
        self.kernel = resample_kernel(t, kernel, dt, max(horizon, dt))   # (m+1, n, n)
        self.n_dof = self.kernel.shape[1]
        self.length = self.kernel.shape[0] - 1                           # m samples of history
        # ring buffer, doubled so that the last m samples are always one contiguous slice
        self._buf = np.zeros((2 * self.length, self.n_dof))
        self._head = 0         # where the next sample goes
        self._steps = 0
        # K_1 .. K_m in the order of buf[head-m .. head-1] (oldest first), weight dt
        self._k_hist = self.kernel[self.length:0:-1] * self.dt
        self.implicit_matrix = 0.5 * self.dt * self.kernel[0]
        self._history = None   # history() of the current step: a coupling step asks for it three times

    @property
    def horizon(self):
        return self.length * self.dt

    def history(self):
        """mu_{n+1} without its xdot_{n+1} term."""
        if self._steps == 0:
            return np.zeros(self.n_dof)
        if self._history is None:
            window = self._buf[self._head:self._head + self.length]
            self._history = np.tensordot(self._k_hist, window, axes=([0, 2], [0, 1]))
        return self._history.copy()

    def start(self, xdot0, periodic=None):
        """Initial velocity at t = 0 (default: rest). Must come before the first advance.
        periodic (omega, V): the velocity has been Re(V exp(i w t)) since before the memory's
        horizon (a run started on a periodic solution), and xdot0 is its value at 0."""
        if self._steps:
            raise RuntimeError("start() must be called before the first advance()")
        if periodic is None:
            self._push(0.5 * np.asarray(xdot0, float))   # trapezoid end weight: xdot_0 always has 1/2
            return
        omega, amp = periodic
        for k in range(self.length - 1, 0, -1):
            self._push(np.real(np.asarray(amp, complex) * np.exp(-1j * omega * k * self.dt)))
        self._push(np.asarray(xdot0, float))

    def _push(self, v):
        self._buf[self._head] = v
        self._buf[self._head + self.length] = v
        self._head = (self._head + 1) % self.length
        self._steps += 1
        self._history = None

    def advance(self, xdot_new):
        xdot_new = np.asarray(xdot_new, float)
        if self._steps == 0:
            self._push(np.zeros(self.n_dof))
        mu = self.implicit_matrix @ xdot_new + self.history()
        self._push(xdot_new)
        return mu


def _era_poles(y, dt, order):
    """Continuous poles of an order-`order` ERA realisation of the samples y_k = K(k dt)."""
    n = (len(y) - 1) // 2
    h0 = np.lib.stride_tricks.sliding_window_view(y[:2 * n], n)[:n]
    h1 = np.lib.stride_tricks.sliding_window_view(y[1:2 * n + 1], n)[:n]
    u, s, vt = np.linalg.svd(h0)
    r = min(order, int(np.count_nonzero(s > s[0] * 1e-12)))
    if r == 0:
        return np.zeros(0, complex)
    si = 1.0 / np.sqrt(s[:r])
    ad = (si[:, None] * u[:, :r].T) @ h1 @ (vt[:r].T * si[None, :])
    lam = np.linalg.eigvals(ad)
    lam = lam[np.abs(lam) > 1e-12]
    poles = np.log(lam.astype(complex)) / dt
    # a pole on the right half plane is a fitting artefact of a passive system: mirror it
    poles = np.where(poles.real >= 0, -np.abs(poles.real) - 1e-3 / dt + 1j * poles.imag, poles)
    return poles


def _fit_residues(t, y, poles):
    """Least-squares residues r of y(t) ~ Re sum r exp(s t) (real-valued by construction)."""
    e = np.exp(np.outer(t, poles))
    a = np.hstack([e.real, -e.imag])             # Re(r e) = Re r Re e - Im r Im e
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    p = len(poles)
    return coef[:p] + 1j * coef[p:]


@dataclass
class EntryFit:
    i: int
    j: int
    poles: np.ndarray
    residues: np.ndarray
    error: float          # max |K - K_fit| over max |K| of this entry


def fit_state_space(t, kernel, *, max_order=20, tol=0.01, samples=200, horizon=None, entry_tol=1e-6):
    """Modal fit of every significant entry of K: K_ij(t) ~ Re sum_k r_k exp(s_k t).

    The order grows (2, 4, ...) until the entry's max error is below tol of its peak, or
    max_order is reached. Entries below entry_tol of the largest are left out.
    """
    kernel = _as_matrix_kernel(kernel)
    t = np.asarray(t, float)
    if horizon is None:
        horizon = memory_horizon(t, kernel, 1e-4)
    sel = t <= horizon
    tt, kk = t[sel], kernel[sel]
    step = max(1, int(np.ceil(len(tt) / samples)))
    ts, ks = tt[::step], kk[::step]
    dts = ts[1] - ts[0]
    peak_all = np.max(np.abs(kernel))
    fits = []
    for i in range(kernel.shape[1]):
        for j in range(kernel.shape[2]):
            y = ks[:, i, j]
            peak = np.max(np.abs(kernel[:, i, j]))
            if peak <= entry_tol * peak_all:
                continue
            best = None
            for order in range(2, max_order + 1, 2):
                poles = _era_poles(y, dts, order)
                if poles.size == 0:
                    continue
                # conjugate pairs carry the same information under Re(.): keep one of each
                poles = poles[poles.imag >= -1e-12 * np.abs(poles)]
                res = _fit_residues(tt, kk[:, i, j], poles)
                fit = np.real(np.exp(np.outer(tt, poles)) @ res)
                err = np.max(np.abs(fit - kk[:, i, j])) / peak
                if best is None or err < best.error:
                    best = EntryFit(i, j, poles, res, err)
                if err < tol:
                    break
            fits.append(best)
    return fits


class StateSpaceMemory:
    """The memory force from a modal (state-space) fit of K; O(order) per step."""

    def __init__(self, fits, n_dof, dt):
        if dt <= 0:
            raise ValueError("dt must be > 0 s")
        self.fits = fits
        self.n_dof = n_dof
        self.dt = float(dt)
        self.fit_error = max((f.error for f in fits), default=0.0)
        self.order = sum(len(f.poles) for f in fits)
        s = np.concatenate([f.poles for f in fits]) if fits else np.zeros(0, complex)
        r = np.concatenate([f.residues for f in fits]) if fits else np.zeros(0, complex)
        self._row = np.concatenate([np.full(len(f.poles), f.i) for f in fits]).astype(int) if fits else np.zeros(0, int)
        self._col = np.concatenate([np.full(len(f.poles), f.j) for f in fits]).astype(int) if fits else np.zeros(0, int)
        h = self.dt
        sh = s * h
        ex = np.exp(sh)
        # z' = s z + u, u linear over the step: z1 = ex z0 + p0 u0 + p1 u1, exactly
        small = np.abs(sh) < 1e-6
        with np.errstate(invalid="ignore", divide="ignore"):
            p1 = np.where(small, h / 2, (ex - 1 - sh) / (s * sh))
            p0 = np.where(small, h / 2, (ex - 1) / s - p1)
        self._ex, self._p0, self._p1, self._r = ex, p0, p1, r
        self._z = np.zeros(len(s), complex)
        self._u_prev = np.zeros(n_dof)
        imp = np.zeros((n_dof, n_dof))
        np.add.at(imp, (self._row, self._col), np.real(r * p1))
        self.implicit_matrix = imp

    @classmethod
    def from_kernel(cls, t, kernel, dt, **fit_options):
        kernel = _as_matrix_kernel(kernel)
        return cls(fit_state_space(t, kernel, **fit_options), kernel.shape[1], dt)

    def start(self, xdot0, periodic=None):
        """Initial velocity; periodic (omega, V): the velocity has been Re(V exp(i w t)) for ever, and
        each mode's state is its steady response z = V_j / (i w - s) (half of it, and the conjugate
        frequency's half)."""
        self._u_prev = np.asarray(xdot0, float).copy()
        if periodic is not None:
            omega, amp = periodic
            v = np.asarray(amp, complex)[self._col]
            s = np.concatenate([f.poles for f in self.fits]) if self.fits else np.zeros(0, complex)
            self._z = 0.5 * (v / (1j * omega - s) + np.conj(v) / (-1j * omega - s))

    def _predicted(self):
        return self._ex * self._z + self._p0 * self._u_prev[self._col]

    def history(self):
        mu = np.zeros(self.n_dof)
        np.add.at(mu, self._row, np.real(self._r * self._predicted()))
        return mu

    def advance(self, xdot_new):
        xdot_new = np.asarray(xdot_new, float)
        self._z = self._predicted() + self._p1 * xdot_new[self._col]
        self._u_prev = xdot_new.copy()
        mu = np.zeros(self.n_dof)
        np.add.at(mu, self._row, np.real(self._r * self._z))
        return mu

    def kernel(self, t):
        """The fitted K(t), (n_t, n, n): for diagnostics and plots."""
        out = np.zeros((len(t), self.n_dof, self.n_dof))
        for f in self.fits:
            out[:, f.i, f.j] = np.real(np.exp(np.outer(t, f.poles)) @ f.residues)
        return out
