"""Statistics of stationary response records and their extremes, with 95 % intervals.

Input: one quantity's records, one per independent sample (a seed's realisation after its
start-up cut; with fewer than MIN_SAMPLES seeds, each record cut into equal blocks), all at one
time step, and the duration D (s) the extremes are over (a design duration: 3 h).

  mean, std        pooled over the samples (std: the root of the mean of the per-sample variances)
  skewness         scipy.stats.skew of the pooled record
  kurtosis         scipy.stats.kurtosis, Pearson's (3 for a Gaussian)
  tz_s             the analysed time over the number of zero up-crossings of x - mean
  significant      2 std: the significant amplitude of a narrow-band Gaussian record
  mpm_rayleigh     mean + std sqrt(2 ln(D / tz)): Gaussian and narrow-band assumed
  mpm_weibull      the cycle maxima (the largest x - mean between successive zero up-crossings)
                   fitted by scipy.stats.weibull_min (location 0): mean + F^-1(1 - tz / D), the
                   level one cycle in D exceeds. The fit follows the maxima's body: on Gaussian
                   records it is right when the band is narrow and high when it is broad (the
                   fitted shape falls below Rayleigh's 2)
  mpm_gpd          peaks over the threshold u = mean + THRESHOLD_STD std, declustered: cycle
                   maxima above u closer than `gap` cycles are one cluster (gap: 3 up-crossing
                   periods or two correlation times of the envelope |hilbert(x - mean)|, the
                   longer), its largest the peak; scipy.stats.genpareto (location 0) fitted to
                   the excesses; u + G^-1(1 - 1 / (lambda D)), lambda the clusters per second
  mpm_gumbel       the per-sample maxima fitted by scipy.stats.gumbel_r; the mode of the maximum
                   over D, loc + scale ln(D / L), L the sample's length (the Gumbel law is
                   max-stable: the maximum over k L is Gumbel with loc + scale ln k)
  max_mean/max_max of the per-sample maxima (over L, not D)
The Weibull and GPD levels are the characteristic largest values (exceeded once on average in
D), which the mode of the maximum approaches as D grows (for Rayleigh peaks the two agree to
leading order: sigma sqrt(2 ln N)); the Gumbel route's is the fitted mode itself.
Intervals (95 %): std, mean and the Rayleigh, Weibull and GPD routes by Student's t on the
per-sample values (each route applied to each sample alone, about its own mean) about the
pooled value; a sample with too few clusters for its own GPD fit is left out of that interval
only. The Gumbel route by scipy.stats.bootstrap of the samples' maxima (percentile, 999
resamples; with 5-10 maxima a percentile bootstrap covers somewhat less than its nominal 95 %).
A route that cannot be fitted (too few cycles or clusters) gives NaN, and so does its interval.
`seeds_for_5pct`: the seeds that would bring the Gumbel route's interval to +-5 % of its MPM's
excursion above the mean (the half width falls as 1/sqrt(n)).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass

import numpy as np
from scipy import signal, stats

MIN_SAMPLES = 5
THRESHOLD_STD = 1.5
MIN_CLUSTERS = 10           # fewer than this in a sample: no GPD fit for it
MIN_CYCLES = 20
BOOTSTRAP_RESAMPLES = 999
COLUMNS = ("quantity", "unit", "samples", "mean", "mean_lo", "mean_hi", "std", "std_lo", "std_hi", "skewness", "kurtosis",
           "tz_s", "significant", "mpm_rayleigh", "mpm_rayleigh_lo", "mpm_rayleigh_hi", "mpm_weibull", "mpm_weibull_lo",
           "mpm_weibull_hi", "mpm_gpd", "mpm_gpd_lo", "mpm_gpd_hi", "gpd_threshold", "gpd_clusters", "mpm_gumbel",
           "mpm_gumbel_lo", "mpm_gumbel_hi", "max_mean", "max_max", "seeds_for_5pct", "spectral_std", "note")


def samples(records, min_samples=MIN_SAMPLES):
    """(list of 1-D arrays, seeds per sample): the records as they are when there are at least
    min_samples of them, else each cut into as many equal blocks as make min_samples."""
    records = [np.asarray(r, float) for r in records]
    if not records or any(r.size < 2 * MIN_CYCLES for r in records):
        raise ValueError(f"statistics need records of {2 * MIN_CYCLES} samples or more, one per seed")
    if not all(np.all(np.isfinite(r)) for r in records):
        raise ValueError("a record holds NaN or inf: its run diverged; leave it out")
    if len(records) >= min_samples:
        return records, 1.0
    k = math.ceil(min_samples / len(records))
    n = min(r.size for r in records) // k
    return [r[j * n:(j + 1) * n] for r in records for j in range(k)], 1.0 / k


def cycles(y):
    """(index of each complete cycle's start, its maximum) of a zero-mean record y: the cycles run
    from one zero up-crossing to the next."""
    up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0)) + 1
    if up.size < 2:
        return up[:0], y[:0]
    return up[:-1], np.maximum.reduceat(y, up)[:-1]


def envelope_time(y, dt):
    """s: the lag at which the autocorrelation of y's envelope first falls below 1/e."""
    e = np.abs(signal.hilbert(y))
    e = e - e.mean()
    n = 1 << int(math.ceil(math.log2(2 * e.size)))
    f = np.fft.rfft(e, n)
    r = np.fft.irfft(f * np.conj(f), n)[:e.size]
    below = np.flatnonzero(r < r[0] / math.e)
    return float(below[0] * dt) if below.size else float(e.size * dt)


def clusters(maxima, threshold, gap):
    """The declustered peaks: the largest of each run of cycle maxima above threshold whose
    successive exceedances are fewer than `gap` cycles apart."""
    k = np.flatnonzero(maxima > threshold)
    if k.size == 0:
        return maxima[:0]
    starts = np.concatenate([[0], np.flatnonzero(np.diff(k) >= gap) + 1])
    return np.maximum.reduceat(maxima[k], starts)


@dataclass
class Statistics:
    quantity: str
    unit: str
    samples: int
    mean: float
    mean_lo: float
    mean_hi: float
    std: float
    std_lo: float
    std_hi: float
    skewness: float
    kurtosis: float
    tz_s: float
    significant: float
    mpm_rayleigh: float
    mpm_rayleigh_lo: float
    mpm_rayleigh_hi: float
    mpm_weibull: float
    mpm_weibull_lo: float
    mpm_weibull_hi: float
    mpm_gpd: float
    mpm_gpd_lo: float
    mpm_gpd_hi: float
    gpd_threshold: float
    gpd_clusters: int
    mpm_gumbel: float
    mpm_gumbel_lo: float
    mpm_gumbel_hi: float
    max_mean: float
    max_max: float
    seeds_for_5pct: float
    spectral_std: float = math.nan
    note: str = ""

    def row(self):
        return [getattr(self, c) for c in COLUMNS]

    def as_dict(self):
        return asdict(self)


def _t_interval(centre, values):
    v = np.asarray([x for x in values if np.isfinite(x)], float)
    if v.size < 2 or not np.isfinite(centre):
        return math.nan, math.nan
    h = stats.t.ppf(0.975, v.size - 1) * v.std(ddof=1) / math.sqrt(v.size)
    return centre - h, centre + h


def _weibull_mpm(maxima, n_cycles):
    """The level one cycle in n_cycles exceeds, from a Weibull (location 0) of the cycle maxima."""
    if maxima.size < MIN_CYCLES or n_cycles <= 1:
        return math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        c, _, scale = stats.weibull_min.fit(maxima[maxima > 0], floc=0.0)
    return float(stats.weibull_min.ppf(1.0 - 1.0 / n_cycles, c, 0.0, scale))


def _gpd_mpm(peaks, threshold, rate, duration):
    if peaks.size < MIN_CLUSTERS or rate * duration <= 1.0:
        return math.nan
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        c, _, scale = stats.genpareto.fit(peaks - threshold, floc=0.0)
    return float(threshold + stats.genpareto.ppf(1.0 - 1.0 / (rate * duration), c, 0.0, scale))


def _gumbel_mpm(maxima, length, duration):
    if np.ptp(maxima) == 0:
        return float(maxima[0])
    loc, scale = stats.gumbel_r.fit(maxima)
    return float(loc + scale * math.log(duration / length))


def statistics(name, unit, records, dt, duration, min_samples=MIN_SAMPLES, spectral_std=math.nan):
    """Statistics of one quantity (see the module's docstring) from its records (seconds apart by
    dt), the extremes over `duration` s."""
    parts, seeds_per = samples(records, min_samples)
    n = len(parts)
    pooled = np.concatenate(parts)
    mean = float(pooled.mean())
    var = np.array([p.var() for p in parts])
    std = float(math.sqrt(var.mean()))
    means = np.array([p.mean() for p in parts])
    per_cycles = [cycles(p - mean)[1] for p in parts]           # about the pooled mean: the pooled fits
    own_cycles = [cycles(p - m)[1] for p, m in zip(parts, means)]   # about each one's own: its own estimate
    counts = np.array([c.size for c in per_cycles], float)
    lengths = np.array([p.size * dt for p in parts])
    total = float(lengths.sum())
    tz = total / counts.sum() if counts.sum() else math.nan
    tz_i = lengths / np.maximum([c.size for c in own_cycles], 1)
    maxima_all = np.concatenate(per_cycles)
    # Rayleigh
    ray = lambda m, s, t: m + s * math.sqrt(2 * math.log(duration / t)) if t < duration else math.nan  # noqa: E731
    mpm_r = ray(mean, std, tz)
    # Weibull of the cycle maxima
    mpm_w = mean + _weibull_mpm(maxima_all, duration / tz)
    w_i = [m + _weibull_mpm(c, duration / t) for m, c, t in zip(means, own_cycles, tz_i)]
    # GPD of declustered peaks over the threshold
    u = mean + THRESHOLD_STD * std
    tau = envelope_time(parts[int(np.argmax(lengths))] - mean, dt)
    gap = max(3, math.ceil(2 * tau / tz)) if np.isfinite(tz) else 3
    peaks_all = np.concatenate([clusters(c, u - mean, gap) + mean for c in per_cycles])
    mpm_g = _gpd_mpm(peaks_all, u, peaks_all.size / total, duration)
    g_i = []
    for p, m, c, L in zip(parts, means, own_cycles, lengths):
        u_i = m + THRESHOLD_STD * math.sqrt(p.var())
        pk = clusters(c, u_i - m, gap) + m
        g_i.append(_gpd_mpm(pk, u_i, pk.size / L, duration))
    # Gumbel of the per-sample maxima
    maxima = np.array([p.max() for p in parts])
    L = float(lengths.mean())
    mpm_gu = _gumbel_mpm(maxima, L, duration)
    if n >= 3 and np.ptp(maxima) > 0:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ci = stats.bootstrap((maxima,), lambda m: _gumbel_mpm(m, L, duration), vectorized=False,
                                 n_resamples=BOOTSTRAP_RESAMPLES, method="percentile",
                                 random_state=np.random.default_rng(0)).confidence_interval
        gu_lo, gu_hi = float(ci.low), float(ci.high)
    else:
        gu_lo = gu_hi = math.nan
    half = 0.5 * (gu_hi - gu_lo)
    excursion = abs(mpm_gu - mean)
    seeds5 = (n * (half / (0.05 * excursion)) ** 2 * seeds_per) if np.isfinite(half) and excursion > 0 else math.nan
    std_lo, std_hi = _t_interval(var.mean(), var)
    return Statistics(
        name, unit, n, mean, *_t_interval(mean, [p.mean() for p in parts]),
        std, math.sqrt(max(std_lo, 0.0)) if np.isfinite(std_lo) else math.nan,
        math.sqrt(std_hi) if np.isfinite(std_hi) else math.nan,
        float(stats.skew(pooled)), float(stats.kurtosis(pooled, fisher=False)), tz, 2 * std,
        mpm_r, *_t_interval(mpm_r, [ray(m, math.sqrt(v), t) for m, v, t in zip(means, var, tz_i)]),
        mpm_w, *_t_interval(mpm_w, w_i),
        mpm_g, *_t_interval(mpm_g, g_i), u, int(peaks_all.size),
        mpm_gu, gu_lo, gu_hi, float(maxima.mean()), float(maxima.max()), float(seeds5), spectral_std)
