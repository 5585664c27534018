"""Rung 1 of the verification ladder: K(t) and A(inf) against closed-form transform pairs."""
import analytic as an
import numpy as np
import pytest
from scipy.integrate import quad

from irf import frequency_response, infinite_frequency_added_mass, retardation_function
from irf.kernel import fit_tail_exponent, tail_kernel_shape
from irf.quadrature import filon_transform


@pytest.fixture(scope="module")
def pair():
    a, b, c = an.make_pair()
    w = an.bem_like_grid(a, b, c, n=40, cut_fraction=0.02)
    return a, b, c, w


def test_filon_is_exact_for_linear_data():
    x = np.array([0.0, 0.3, 1.1, 2.0, 3.7])
    f = 2.0 - 0.5 * x                          # linear: the interpolant is the function
    t = np.array([0.0, 1e-4, 0.7, 5.0, 40.0])
    got = filon_transform(x, f, t, "cos")
    for k, tk in enumerate(t):
        ref = quad(lambda s: (2.0 - 0.5 * s) * np.cos(s * tk), 0, 3.7, limit=400)[0]
        assert got[k] == pytest.approx(ref, rel=1e-9, abs=1e-12)
    got = filon_transform(x, f, t, "sin")
    for k, tk in enumerate(t):
        ref = quad(lambda s: (2.0 - 0.5 * s) * np.sin(s * tk), 0, 3.7, limit=400)[0]
        assert got[k] == pytest.approx(ref, rel=1e-9, abs=1e-12)


def test_the_pair_is_consistent():
    """The closed forms themselves: B is the cosine transform of K (guards the test data)."""
    a, b, c = an.make_pair()
    for w in (0.3, 1.2, 4.0):
        ref = quad(lambda t: an.kernel([t], a, b, c)[0] * np.cos(w * t), 0, 80, limit=800)[0]
        assert an.damping([w], a, b, c)[0] == pytest.approx(ref, rel=1e-6)
    assert an.damping([0.0], a, b, c)[0] == pytest.approx(0.0, abs=1e-6 * c[0])


def test_kim_correction_accuracy(pair):
    a, b, c, w = pair
    assert w.size == 40
    bb = an.damping(w, a, b, c)
    assert abs(bb[-1]) / np.max(np.abs(bb)) == pytest.approx(0.02, abs=0.003)   # cut as BEM data are
    t = np.linspace(0, 40, 801)
    exact = an.kernel(t, a, b, c)
    scale = np.max(np.abs(exact))
    plain = np.max(np.abs(retardation_function(w, bb, t, None) - exact)) / scale
    kim, info = retardation_function(w, bb, t, "kim", return_info=True)
    kim_err = np.max(np.abs(kim - exact)) / scale
    assert kim_err < 0.02
    assert kim_err < 0.5 * plain
    assert info.cutoff == w[-1] and info.exponent == 2.0
    assert 0.05 < info.tail_share_K0 < 0.2        # the tail is a real part of K(0) here


def test_fit_tail_recovers_a_pure_power_law_and_matches_kim_at_n2():
    w = np.linspace(0.5, 6.0, 30)
    n, ok = fit_tail_exponent(w, 3.0 * w**-3.5)
    assert ok and n == pytest.approx(3.5, rel=1e-6)
    # the generalised-exponential-integral path against the sine-integral one at n = 2
    z = np.array([0.0, 0.01, 0.5, 3.0, 20.0])
    import mpmath
    gen = np.array([1.0 if zk == 0 else float(mpmath.re(mpmath.expint(2, -1j * zk))) for zk in z])
    np.testing.assert_allclose(tail_kernel_shape(2.0, z), gen, rtol=1e-10, atol=1e-12)
    # and the n = 3.5 shape against direct quadrature of int_1^inf s^-n cos(zs) ds
    for zk in (0.3, 2.0):
        ref = quad(lambda s: s**-3.5 * np.cos(zk * s), 1, np.inf, limit=2000)[0]
        assert tail_kernel_shape(3.5, np.array([zk]))[0] == pytest.approx(ref, rel=1e-6)


def test_fit_tail_on_steep_data_beats_kim():
    """A kernel whose B falls like w^-4 at the cut-off: Kim's w^-2 tail over-corrects K(0)."""
    w = np.linspace(0.1, 3.0, 40)
    wc = 1.0
    b_full = lambda x: x**2 / (1 + (x / wc) ** 6) * 1e6          # ~ w^-4 at high w, B(0) = 0
    bb = b_full(w)
    t = np.array([0.0])
    exact = (2 / np.pi) * quad(b_full, 0, np.inf, limit=400)[0]
    k_kim = retardation_function(w, bb, t, "kim")[0]
    k_fit, info = retardation_function(w, bb, t, "fit", return_info=True)
    assert info.exponent == pytest.approx(4.0, abs=0.4)
    assert abs(k_fit[0] - exact) < 0.5 * abs(k_kim - exact)


def test_infinite_frequency_added_mass(pair):
    a, b, c, w = pair
    a_inf = 4.0e5
    am = an.added_mass_minus_inf(w, a, b, c) + a_inf
    bb = an.damping(w, a, b, c)
    est = infinite_frequency_added_mass(w, am, bb, correction="kim")
    rng = np.ptp(am)
    assert abs(est.value - a_inf) < 0.005 * rng
    assert est.spread < 0.005 * rng
    plain = infinite_frequency_added_mass(w, am, bb, correction=None)
    assert plain.spread > est.spread              # the truncation shows as a spread over frequency


def test_matrix_kernels_entry_by_entry(pair):
    a, b, c, w = pair
    t = np.linspace(0, 30, 301)
    bb = np.zeros((w.size, 2, 2))
    bb[:, 0, 0] = an.damping(w, a, b, c)
    bb[:, 1, 1] = an.damping(w, 0.5 * a, 1.3 * b, 3 * c)
    bb[:, 0, 1] = bb[:, 1, 0] = 0.2 * bb[:, 0, 0]
    k = retardation_function(w, bb, t, "kim")
    assert k.shape == (t.size, 2, 2)
    for i, j in ((0, 0), (1, 1), (0, 1), (1, 0)):
        np.testing.assert_allclose(k[:, i, j], retardation_function(w, bb[:, i, j], t, "kim"), rtol=1e-12, atol=1e-9)
    exact = an.kernel(t, 0.5 * a, 1.3 * b, 3 * c)
    assert np.max(np.abs(k[:, 1, 1] - exact)) < 0.02 * np.max(np.abs(exact))


def test_round_trip_rebuilds_damping(pair):
    a, b, c, w = pair
    bb = an.damping(w, a, b, c)
    t = np.linspace(0, 60, 2401)
    k = retardation_function(w, bb, t, "kim")
    da, b_back = frequency_response(t, k, w)
    assert np.max(np.abs(b_back - bb)) < 0.01 * np.max(np.abs(bb))
    da_exact = an.added_mass_minus_inf(w, a, b, c)
    hi = w > 0.25 * w[-1]
    assert np.max(np.abs(da[hi] - da_exact[hi])) < 0.005 * np.ptp(da_exact)


def test_bad_input_is_named():
    w = np.linspace(0.1, 2, 10)
    with pytest.raises(ValueError, match="increasing"):
        retardation_function(w[::-1], np.ones(10), [0.0])
    with pytest.raises(ValueError, match="NaN"):
        retardation_function(w, np.full(10, np.nan), [0.0])
    with pytest.raises(ValueError, match="correction"):
        retardation_function(w, np.ones(10), [0.0], correction="kimm")
