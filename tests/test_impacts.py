"""Impact statistics of pressure histories (hybrid.analysis.impacts) on records whose answer is known:
records without impacts (linear seas, gas, a flat record with a blip) have none; a triangular
spike on a wet record is one, its rise and impulse above the threshold those of the triangle
(worked out by hand, not by the code's trapezoids)."""
import numpy as np
import pytest

from hybrid.analysis.impacts import default_threshold, find_impacts, impact_floor, impact_statistics

FPSO_FLOOR = impact_floor(1000.0, 9.81, 32.23)       # Pa: 0.1 rho g H of the FPSO's 32.23 m tanks
MODEL_FLOOR = impact_floor(1000.0, 9.81, 0.7)        # of a 0.7 m model tank


def test_the_floor_is_a_tenth_of_the_tanks_hydrostatic_head():
    assert FPSO_FLOOR == pytest.approx(31_617.6, rel=1e-4) and MODEL_FLOOR == pytest.approx(686.7, rel=1e-4)


def test_a_linear_multisine_sea_has_no_impacts():
    """A wet probe's record in a linear sea: the hydrostatic 58 kPa plus 300 harmonics of random
    phase, 0.3-1.2 rad/s, 8 kPa rms, 3,000 s at 10 rows/s. It is near Gaussian (its largest row is
    3.64 standard deviations up; the threshold stands at 5.0), and no row reaches the threshold,
    with or without the floor. The rule it replaced (m + 2 (q90 - m), no floor) crossed its
    threshold 15 times in this record."""
    rng = np.random.default_rng(7)
    t = np.arange(0.0, 3000.0, 0.1)
    w = np.linspace(0.3, 1.2, 300)
    a = 8e3 * np.sqrt(2.0 / 300)
    p = 58e3 + np.sum(a * np.cos(w[:, None] * t + rng.uniform(0, 2 * np.pi, 300)[:, None]), axis=0)
    assert (p.max() - p.mean()) / p.std() > 3.6            # a record with a Gaussian tail
    for floor in (0.0, FPSO_FLOOR):
        (s,) = impact_statistics(t, p[:, None], ["p1"], wet=np.ones((t.size, 1)), floor=floor)
        assert s.impacts == [] and s.wet is True
    old = np.median(p) + 2 * (np.percentile(p, 90) - np.median(p))
    rising = np.flatnonzero((p[1:] > old) & (p[:-1] <= old))
    assert len(rising) == 15                                 # what the old rule called impacts


def test_a_gas_record_and_a_flat_record_with_a_blip_have_none():
    """A probe in the gas (never wet) with 40 Pa transients every 10 s; a wet probe's flat 20 kPa
    record with a 1 Pa blip: neither is an impact (the old rule found 56 and 1)."""
    t = np.arange(0.0, 600.0, 0.1)
    gas = 5.0 * np.sin(0.6 * t)
    gas[::100] += 40.0
    (s,) = impact_statistics(t, gas[:, None], ["roof"], wet=np.zeros((t.size, 1)), floor=FPSO_FLOOR)
    assert s.impacts == [] and s.wet is False and "never wet" in s.line()
    # without a wetness record the floor alone keeps them out
    (s,) = impact_statistics(t, gas[:, None], ["roof"], floor=MODEL_FLOOR)
    assert s.impacts == [] and s.wet is None
    flat = np.full(t.size, 20e3)
    flat[3000] += 1.0
    (s,) = impact_statistics(t, flat[:, None], ["p1"], wet=np.ones((t.size, 1)), floor=MODEL_FLOOR)
    assert s.impacts == [] and s.threshold_Pa == pytest.approx(20e3 + MODEL_FLOOR)


def test_a_triangular_spike_on_a_wet_record_is_one_impact_with_the_triangles_rise_and_impulse():
    """A wet probe at a steady 20 kPa; a triangular spike of height H = 6 kPa, half-width
    w = 0.1 s at t = 5 s, rows 1 ms apart, in a 0.7 m model tank (floor F = 686.7 Pa, so the
    threshold is 20 kPa + F). Above the threshold the triangle has height h = H - F, so by
    geometry the rise from the crossing to the top takes w h / H and the impulse above the
    threshold is w h^2 / H; the code's trapezoids of the rows must give both to the row spacing."""
    dt, H, w, t0 = 1e-3, 6e3, 0.1, 5.0
    t = np.arange(0.0, 20.0, dt)
    p = 20e3 + np.clip(H * (1 - np.abs(t - t0) / w), 0.0, None)
    (s,) = impact_statistics(t, p[:, None], ["p"], wet=np.ones((t.size, 1)), floor=MODEL_FLOOR)
    h = H - MODEL_FLOOR
    assert s.threshold_Pa == pytest.approx(20e3 + MODEL_FLOOR)
    (imp,) = s.impacts
    assert imp.t_peak_s == pytest.approx(t0, abs=dt) and imp.peak_Pa == pytest.approx(20e3 + H, rel=1e-9)
    assert imp.rise_time_s == pytest.approx(w * h / H, abs=dt)
    assert imp.impulse_Pa_s == pytest.approx(w * h**2 / H, rel=1e-3)
    # the same spike where the probe is dry is no impact; wet in one row of it, it is one
    dry = np.zeros((t.size, 1))
    assert impact_statistics(t, p[:, None], ["p"], wet=dry, floor=MODEL_FLOOR)[0].impacts == []
    dry[int(round(t0 / dt)), 0] = 1.0
    assert len(impact_statistics(t, p[:, None], ["p"], wet=dry, floor=MODEL_FLOOR)[0].impacts) == 1


def test_a_peak_seen_only_by_the_sub_steps_counts_with_its_impulse():
    """Rows 0.1 s apart at 1 kPa whose sub-step peak in one row reaches 5 kPa, threshold 2 kPa: one
    impact. Joined by straight lines, the peaks cross 2 kPa a quarter of a row before and after
    the peak row, so the impulse above the threshold is 0.5 x 0.15 s x 3 kPa = 225 Pa s (the
    old rule integrated only the row values and gave 0)."""
    t = np.arange(0.0, 2.0, 0.1)
    peak = np.full(t.size, 1000.0)
    peak[7] = 5000.0
    (imp,) = find_impacts(t, peak, 2000.0)
    assert imp.peak_Pa == 5000.0 and imp.t_peak_s == pytest.approx(t[7])
    assert imp.t_start_s == pytest.approx(t[6] + 0.025) and imp.rise_time_s == pytest.approx(0.075)
    assert imp.impulse_Pa_s == pytest.approx(225.0, rel=1e-9)


def test_a_sinusoid_never_reaches_the_default_threshold():
    """For a sinusoid of amplitude A the deciles give s = 0.742 A, so the threshold stands 3.71 A
    above the median: no row of any phase gets there."""
    t = np.arange(0.0, 100.0, 0.01)
    A = 2e3
    p = 10e3 + A * np.sin(2 * np.pi * t / 2.5)
    assert default_threshold(p) == pytest.approx(10e3 + 5 * 2 * A * np.sin(0.4 * np.pi) / 2.5631, rel=1e-3)
    assert default_threshold(p) > p.max() + 2.7 * A
