"""The time-domain radiation force of a harmonic motion is (A(w) - A(inf)) xddot + B(w) xdot."""
import analytic as an
import numpy as np
import pytest

from irf import ConvolutionMemory, StateSpaceMemory


def _coupled_kernel(t):
    """A 2x2 kernel: two analytic pairs on the diagonal, a coupling of the first off it."""
    a, b, c = an.make_pair()
    a2, b2, c2 = an.make_pair(a=(0.2, 0.6), b=(0.5, 1.1), c1=3.0e5)
    k = np.zeros((t.size, 2, 2))
    k[:, 0, 0] = an.kernel(t, a, b, c)
    k[:, 1, 1] = an.kernel(t, a2, b2, c2)
    k[:, 0, 1] = k[:, 1, 0] = 0.3 * an.kernel(t, a, b, c)
    pairs = {(0, 0): (a, b, c, 1.0), (1, 1): (a2, b2, c2, 1.0), (0, 1): (a, b, c, 0.3), (1, 0): (a, b, c, 0.3)}
    return k, pairs


def _steady_error(memory, pairs, omega, dt, t_end=120.0, periodic=False, early=False):
    """Largest error of the memory force over the last 4 periods (early: the first 4); periodic:
    the memory started as if the motion had always gone on."""
    amp = np.array([0.5, 0.02])                 # e.g. 0.5 m sway and 0.02 rad roll
    n = int(round(t_end / dt))
    tt = np.arange(n + 1) * dt
    xd = amp[None, :] * omega * np.cos(omega * tt)[:, None]
    xdd = -amp[None, :] * omega**2 * np.sin(omega * tt)[:, None]
    memory.start(xd[0], periodic=(omega, amp * omega) if periodic else None)
    mu = np.zeros((n + 1, 2))
    for k in range(1, n + 1):
        mu[k] = memory.advance(xd[k])
    ref = np.zeros_like(mu)
    for (i, j), (a, b, c, s) in pairs.items():
        da = s * an.added_mass_minus_inf([omega], a, b, c)[0]
        bb = s * an.damping([omega], a, b, c)[0]
        ref[:, i] += da * xdd[:, j] + bb * xd[:, j]
    late = (tt > 0) & (tt < 4 * 2 * np.pi / omega) if early else tt > t_end - 4 * 2 * np.pi / omega
    return np.max(np.abs(mu[late] - ref[late]), axis=0) / np.max(np.abs(ref[late]), axis=0)


@pytest.mark.parametrize("omega", [0.4, 1.1, 2.5])
@pytest.mark.parametrize("kind", ["convolution", "state_space"])
def test_harmonic_steady_state_within_one_percent(kind, omega):
    t = np.linspace(0, 100, 10001)
    k, pairs = _coupled_kernel(t)
    dt = 0.05
    mem = ConvolutionMemory(t, k, dt, tol=1e-5) if kind == "convolution" else StateSpaceMemory.from_kernel(t, k, dt)
    err = _steady_error(mem, pairs, omega, dt)
    assert np.all(err < 0.01), err


@pytest.mark.parametrize("kind", ["convolution", "state_space"])
def test_a_periodic_start_is_steady_from_the_first_step(kind):
    """Started with the past of a harmonic motion (a run begun on the frequency-domain solution),
    the memory force is the steady (A(w) - A(inf)) xddot + B(w) xdot within 1 % from the first
    step on; started from the velocity alone it is off by far more over the first periods."""
    t = np.linspace(0, 100, 10001)
    k, pairs = _coupled_kernel(t)
    dt, omega = 0.05, 1.1
    make = lambda: (ConvolutionMemory(t, k, dt, tol=1e-5) if kind == "convolution"
                    else StateSpaceMemory.from_kernel(t, k, dt))
    warm = _steady_error(make(), pairs, omega, dt, t_end=30.0, periodic=True, early=True)
    assert np.all(warm < 0.01), warm
    cold = _steady_error(make(), pairs, omega, dt, t_end=30.0, periodic=False, early=True)
    assert np.max(cold) > 0.1, cold


def test_convolution_is_second_order():
    t = np.linspace(0, 100, 20001)
    k, pairs = _coupled_kernel(t)
    errs = [np.max(_steady_error(ConvolutionMemory(t, k, dt, tol=1e-7), pairs, 1.1, dt)) for dt in (0.2, 0.1)]
    order = np.log2(errs[0] / errs[1])
    assert 1.7 < order < 2.5, (errs, order)


def test_state_space_fit_is_stable_and_accurate():
    t = np.linspace(0, 100, 10001)
    k, _ = _coupled_kernel(t)
    ss = StateSpaceMemory.from_kernel(t, k, 0.05)
    assert all(np.all(f.poles.real < 0) for f in ss.fits)
    assert ss.fit_error < 0.01
    np.testing.assert_allclose(ss.kernel(t), k, atol=0.01 * np.max(np.abs(k)))


def test_implicit_term_matches_the_force():
    """mu_{n+1} = implicit_matrix @ xdot_{n+1} + history(): what a ship integrator relies on."""
    t = np.linspace(0, 100, 10001)
    k, _ = _coupled_kernel(t)
    rng = np.random.default_rng(1)
    for mem in (ConvolutionMemory(t, k, 0.1), StateSpaceMemory.from_kernel(t, k, 0.1)):
        mem.start(np.zeros(2))
        for _ in range(50):
            mem.advance(rng.normal(size=2))
        v = rng.normal(size=2)
        predicted = mem.implicit_matrix @ v + mem.history()
        np.testing.assert_allclose(mem.advance(v), predicted, rtol=1e-12, atol=1e-6)
