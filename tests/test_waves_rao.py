"""Waves and the Fourier analysis on signals whose answers are known."""
import numpy as np
import pytest

from hybrid.analysis.rao import harmonic_fit, responding, window_fits
from hybrid.model.waves import IrregularWave, RegularWave, jonswap, ramp
from irf import HydroDatabase


def test_harmonic_fit_recovers_amplitude_and_phase_through_a_drift():
    w = 0.7
    t = np.arange(0, 200, 0.05)
    X = 0.8 * np.exp(1j * 0.6)
    y = np.real(X * np.exp(1j * w * t)) + 0.3 + 0.01 * t            # a sway-like drift
    assert abs(harmonic_fit(t, y, w) - X) < 1e-12
    # whole periods are not needed: the least-squares fit does not leak
    assert abs(harmonic_fit(t[:1234], y[:1234], w) - X) < 1e-12


def test_window_fits_see_a_transient():
    w, wn = 0.6, 0.5
    t = np.arange(0, 300, 0.05)
    y = np.cos(w * t) + 0.5 * np.exp(-0.005 * t) * np.cos(wn * t)
    last, prev = window_fits(t, y[:, None], w, 5)
    assert abs(last[0] - prev[0]) > 0.01
    y2 = np.cos(w * t)
    last, prev = window_fits(t, y2[:, None], w, 5)
    assert abs(last[0] - prev[0]) < 1e-12


def test_responding_ignores_dofs_at_round_off():
    X = np.array([1e-17, 0.5, 1.0, 0.02, 1e-18, 1e-4])
    assert responding(X).tolist() == [False, True, True, True, False, False]


def test_ramp_is_smooth_and_reaches_one():
    assert ramp(0.0, 10.0) == 0.0 and ramp(10.0, 10.0) == 1.0 and ramp(25.0, 10.0) == 1.0
    assert abs(ramp(5.0, 10.0) - 0.5) < 1e-15


def test_jonswap_has_the_significant_height():
    w = np.linspace(0.01, 6.0, 60001)
    for gamma in (1.0, 3.3, 7.0):
        s = jonswap(w, 4.0, 10.0, gamma)
        assert abs(4 * np.sqrt(np.trapezoid(s, w)) / 4.0 - 1.0) < 2e-3
        assert abs(w[np.argmax(s)] - 2 * np.pi / 10.0) < 2e-3


def small_db():
    w = np.linspace(0.1, 2.5, 40)
    f = np.zeros((40, 1, 6), complex)
    f[:, 0, 2] = 1.0e6
    eye = np.zeros((40, 6, 6))
    return HydroDatabase(w, eye, eye, f, [90.0], np.eye(6), np.eye(6))


def test_irregular_sea_is_reproducible_and_has_its_variance():
    db = small_db()
    a = IrregularWave(3.0, 9.0, 3.3, 90.0, seed=7, components=400).bind(db)
    b = IrregularWave(3.0, 9.0, 3.3, 90.0, seed=7, components=400).bind(db)
    c = IrregularWave(3.0, 9.0, 3.3, 90.0, seed=8, components=400).bind(db)
    t = np.arange(0, 3 * 3600, 0.5)
    ea = np.array([a.elevation(x) for x in t])
    assert np.array_equal(ea, [b.elevation(x) for x in t])
    assert not np.allclose(ea, [c.elevation(x) for x in t])
    hs = 4 * ea.std()
    assert abs(hs / 3.0 - 1.0) < 0.05, hs              # the spectrum within 0.1-2.5 rad/s holds ~all of it
    # the heave force of a unit-excitation database follows the elevation
    np.testing.assert_allclose([a.force(x)[2] for x in t[:50]], 1e6 * ea[:50], rtol=1e-9, atol=1e-6)


def test_regular_wave_rejects_bad_input():
    with pytest.raises(ValueError, match="amplitude"):
        RegularWave(-1.0, 0.5, 90.0, 10.0)
    with pytest.raises(ValueError, match="omega"):
        RegularWave(1.0, float("nan"), 90.0, 10.0)
    with pytest.raises(ValueError, match="heading 45"):
        RegularWave(1.0, 0.5, 45.0, 10.0).bind(small_db())
    with pytest.raises(ValueError, match="outside the database"):
        RegularWave(1.0, 3.0, 90.0, 10.0).bind(small_db())


def test_cross_spectral_rao_recovers_a_known_filter():
    """A linear filter applied to noise: H = S_eta_x / S_eta_eta gives its transfer function in the
    project's exp(+i w t) convention (a pure delay tau is exp(-i w tau))."""
    from scipy.signal import lfilter

    from hybrid.analysis.rao import cross_spectral_rao

    rng = np.random.default_rng(3)
    dt = 0.1
    eta = rng.standard_normal(200_000)
    delay = 7                                          # samples
    x = np.zeros((eta.size, 2))
    x[delay:, 0] = 2.0 * eta[:-delay]
    b, a = [0.2], [1.0, -0.8]                          # first-order low pass
    x[:, 1] = lfilter(b, a, eta)
    t = np.arange(eta.size) * dt
    w, h, coh, _ = cross_spectral_rao(t, eta, x, segment=102.4)
    sel = (w > 0.2) & (w < 25.0)
    expected0 = 2.0 * np.exp(-1j * w[sel] * delay * dt)
    z = np.exp(1j * w[sel] * dt)
    expected1 = 0.2 / (1 - 0.8 / z)
    assert np.max(np.abs(h[sel, 0] - expected0)) < 0.02 * 2.0
    assert np.max(np.abs(h[sel, 1] - expected1)) < 0.05 * np.abs(expected1).max()
    assert np.min(coh[sel, 1]) > 0.95


def test_a_peak_is_settled_only_when_its_three_samples_are():
    from hybrid.studies.compare import peak_settled

    w = np.array([0.3, 0.4, 0.5, 0.6, 0.7])
    settled = np.array([True, True, True, False, True])
    assert peak_settled(w, settled, 0.41)          # samples 0.3, 0.4, 0.5
    assert not peak_settled(w, settled, 0.52)      # 0.4, 0.5, 0.6: 0.6 did not settle
    assert not peak_settled(w, settled, 0.69)
