"""The statistics of hybrid.analysis.extremes on synthetic Gaussian records of known spectrum: the peak
routes to the most probable maximum bracket the exact Rayleigh answer, sigma sqrt(2 ln(D / tz)),
and the Gumbel route the true mode of the maximum (by Monte Carlo), within their stated 95 %
intervals at about the nominal rate; the declustering and the sampling rules."""
import math

import numpy as np
import pytest

from hybrid.analysis.extremes import clusters, cycles, samples, statistics

D = 10800.0       # s: 3 hours
DT = 0.25


def gaussian_record(rng, bandwidth, w0=0.5, sigma=1.0, duration=D, dt=DT):
    """A Gaussian record (complex Gaussian Fourier amplitudes: a true Gaussian process) of the
    spectrum S ~ exp(-(w - w0)^2 / (2 bandwidth^2)) with std sigma; and its exact tz (s)."""
    n = int(round(duration / dt))
    dw = 2 * math.pi / (n * dt)
    w = dw * np.arange(n // 2 + 1)
    s = np.exp(-0.5 * ((w - w0) / bandwidth) ** 2)
    s *= sigma**2 / np.sum(s * dw)
    a = np.sqrt(s * dw) * (rng.standard_normal(w.size) + 1j * rng.standard_normal(w.size))
    tz = 2 * math.pi * math.sqrt(np.sum(s) / np.sum(s * w**2))
    return np.fft.irfft(a * n / 2, n), tz


def trials(bandwidth, n_trials, seeds=10):
    out = []
    for k in range(n_trials):
        rng = np.random.default_rng(100 + k)
        recs, tzs = zip(*(gaussian_record(rng, bandwidth) for _ in range(seeds)))
        out.append((statistics("x", "m", recs, DT, D), math.sqrt(2 * math.log(D / tzs[0]))))
    return out


@pytest.fixture(scope="module")
def narrow_band():
    # a roll-like response: 0.5 rad/s, a band 0.05 rad/s wide (the FPSO's roll with 10 % damping)
    return trials(0.05, 20)


@pytest.fixture(scope="module")
def true_mode():
    """The mode of the 3-hour maximum of the same process by Monte Carlo: the Gumbel law fitted to
    the maxima of 1,500 records (its loc; +-0.3 %). A narrow band's peaks come in groups, so fewer
    are independent than sigma sqrt(2 ln(D / tz)) assumes and the true mode lies below it."""
    from scipy import stats

    rng = np.random.default_rng(7)
    maxima = [gaussian_record(rng, 0.05)[0].max() for _ in range(1500)]
    return float(stats.gumbel_r.fit(maxima)[0])


def test_a_narrow_band_s_true_mode_lies_below_the_rayleigh_answer(narrow_band, true_mode):
    exact = narrow_band[0][1]
    # the Rayleigh formula puts the 3-hour MPM 1.5-4 % above the true mode
    assert 0.015 < exact / true_mode - 1 < 0.04, (true_mode, exact)


@pytest.mark.parametrize("route", ["rayleigh", "weibull", "gpd", "gumbel"])
def test_each_route_covers_its_answer_at_about_its_nominal_rate(narrow_band, true_mode, route):
    """The Rayleigh, Weibull and GPD routes model the peaks, and bracket the exact Rayleigh answer;
    the Gumbel route models the maximum itself, and brackets the true mode."""
    answer = lambda exact: true_mode if route == "gumbel" else exact  # noqa: E731
    covered = [getattr(s, f"mpm_{route}_lo") <= answer(exact) <= getattr(s, f"mpm_{route}_hi")
               for s, exact in narrow_band]
    # nominal 95 %: 19 of 20; 15 or fewer has a probability of 1.6 % if the intervals are right
    assert sum(covered) >= 16, (route, sum(covered))
    mean = np.mean([getattr(s, f"mpm_{route}") for s, _ in narrow_band])
    assert abs(mean / answer(narrow_band[0][1]) - 1) < 0.03, (route, mean)


def test_records_of_a_quarter_of_the_duration_carry_the_extremes_to_it(true_mode):
    """10 records of D / 4: the Gumbel route's max-stability shift (loc + scale ln 4) and the other
    routes' rates carry the extremes to D; each brackets its answer in 8 of 10 trials or more."""
    hits = {k: 0 for k in ("rayleigh", "weibull", "gpd", "gumbel")}
    for k in range(10):
        rng = np.random.default_rng(500 + k)
        recs, tzs = zip(*(gaussian_record(rng, 0.05, duration=D / 4) for _ in range(10)))
        s = statistics("x", "m", recs, DT, D)
        exact = math.sqrt(2 * math.log(D / tzs[0]))
        for route in hits:
            answer = true_mode if route == "gumbel" else exact
            hits[route] += getattr(s, f"mpm_{route}_lo") <= answer <= getattr(s, f"mpm_{route}_hi")
    assert min(hits.values()) >= 8, hits


def test_the_std_and_tz_intervals_cover_the_spectrum_s(narrow_band):
    assert sum(s.std_lo <= 1.0 <= s.std_hi for s, _ in narrow_band) >= 16
    exact_tz = D / math.exp(narrow_band[0][1] ** 2 / 2)
    assert all(abs(s.tz_s / exact_tz - 1) < 0.01 for s, _ in narrow_band)
    # a Gaussian record: skewness 0, Pearson kurtosis 3
    assert all(abs(s.skewness) < 0.1 and abs(s.kurtosis - 3) < 0.2 for s, _ in narrow_band)


def test_the_weibull_of_all_cycle_maxima_is_high_on_a_broad_band_record():
    """What the docstring warns of: the fit follows the maxima's body, whose shape falls below 2
    when the band is broad, and its tail then lies above Rayleigh's."""
    broad = trials(0.2, 4)
    assert all(s.mpm_weibull > 1.04 * exact for s, exact in broad)
    assert all(s.mpm_weibull_lo > exact for s, exact in broad)


def test_cycles_and_clusters():
    t = np.arange(0, 100, 0.01)
    y = np.sin(2 * np.pi * t / 10) * (1 + (t > 50))          # up-crossings at 10, 20, ... 90 s: 8 cycles
    start, maxima = cycles(y)
    assert maxima.size == 8 and np.allclose(maxima[:4], 1, atol=1e-3) and np.allclose(maxima[-4:], 2, atol=1e-3)
    m = np.array([0.1, 3, 2.5, 0.2, 0.1, 0.3, 4, 0.1, 0.1, 0.1, 0.1, 5])
    assert list(clusters(m, 1.0, gap=3)) == [3, 4, 5]        # 3 and 2.5 one cluster; 4 and 5 apart
    assert list(clusters(m, 1.0, gap=5)) == [4, 5]           # with a longer gap 3 and 4 join
    assert list(clusters(m, 1.0, gap=6)) == [5]              # and all three


def test_fewer_than_five_seeds_are_cut_into_blocks():
    recs = [np.arange(100.0), np.arange(100.0) + 1]
    parts, per = samples(recs)
    assert len(parts) == 6 and per == pytest.approx(1 / 3) and all(p.size == 33 for p in parts)
    parts, per = samples(recs * 3)
    assert len(parts) == 6 and per == 1.0
