"""Impact statistics of pressure histories (hybrid.impacts) on records whose answer is known."""
import numpy as np
import pytest

from hybrid.impacts import default_threshold, find_impacts, impact_statistics


def test_a_sinusoid_has_no_impact_and_a_spike_on_it_is_one():
    """A 10 kPa +- 2 kPa sinusoid has none above the default threshold; a triangular spike of 6 kPa
    over 0.2 s rising in 0.1 s added at t = 5 s is one impact: its peak, rise time and impulse
    above the threshold are those of the triangle, to the row spacing."""
    t = np.arange(0.0, 20.0, 0.01)
    base = 10e3 + 2e3 * np.sin(2 * np.pi * t / 2.5)
    assert not impact_statistics(t, base[:, None], base[:, None], ["p"])[0].impacts
    spike = np.clip(6e3 * (1 - np.abs(t - 5.0) / 0.1), 0.0, None)
    p = base + spike
    (s,) = impact_statistics(t, p[:, None], p[:, None], ["p"])
    assert len(s.impacts) == 1
    imp = s.impacts[0]
    assert imp.t_peak_s == pytest.approx(5.0, abs=0.011)
    assert imp.peak_Pa == pytest.approx(p.max())
    # the time above the threshold and the area there, from the sampled record itself
    above = p > s.threshold_Pa
    assert imp.rise_time_s == pytest.approx(5.0 - t[above][0], abs=0.011)
    fine = np.linspace(4.8, 5.2, 400001)             # the row values joined by straight lines
    pf = np.interp(fine, t, p)
    assert imp.impulse_Pa_s == pytest.approx(np.sum(pf[pf > s.threshold_Pa]) * (fine[1] - fine[0]), rel=1e-3)
    assert s.threshold_Pa == pytest.approx(default_threshold(p))


def test_a_peak_seen_only_by_the_sub_steps_counts():
    """Rows 0.1 s apart whose values stay below the threshold while the sub-step peak of one row
    crosses it: one impact, starting at that row's start, its peak the sub-step's."""
    t = np.arange(0.0, 2.0, 0.1)
    value = np.full(t.size, 1000.0)
    peak = value.copy()
    peak[7] = 5000.0
    (imp,) = find_impacts(t, value, peak, 2000.0)
    assert imp.peak_Pa == 5000.0 and imp.t_start_s == pytest.approx(t[6]) and imp.t_peak_s == pytest.approx(t[7])
    assert imp.impulse_Pa_s == 0.0          # the rows' values never crossed: what the rows cannot resolve
