"""hybrid.analysis.settling on records of known answer: a decaying transient (settled), a free mode beating
with the forced one (beating: the mean within its interval, where one window is not), a response
still building up (growing, at the rate the envelope gives), and the duration rule."""
import math

import numpy as np
import pytest

from hybrid.analysis.settling import (
    MIN_TREND_WINDOWS,
    SETTLE_FLOOR_DEG_PER_M,
    max_duration_for,
    nearest,
    read,
    stop_at,
    tolerance,
)

W = 0.57                  # rad/s
T = 2 * math.pi / W
A = math.radians(2.0)     # rad per m of wave: a roll peak of 2 deg/m
PERIODS = 5


def record(duration, roll, dt=0.1):
    t = np.arange(0.0, duration + 1e-9, dt)
    x = np.zeros((len(t), 6))
    x[:, 1] = 0.5 * np.cos(W * t)            # a sway that has settled, so that roll is what is judged
    x[:, 3] = roll(t)
    return t, x


def test_a_decayed_transient_is_settled_on_the_forced_amplitude():
    t, x = record(12 * T, lambda t: A * np.cos(W * t) + 0.3 * A * np.exp(-t / 15.0) * np.cos(0.8 * t))
    r = read(t, x, W, 1.0, PERIODS)
    assert r.state == "settled" and r.done
    # what is left is the transient's leakage, below its size where the windows start
    # (0.3 exp(-77 / 15) = 0.0018 A); measured 1.5e-4 A
    assert abs(abs(r.x[3]) - A) < 0.3 * math.exp(-(12 - 2 * PERIODS) * T / 15.0) * A
    assert r.uncertainty[3] <= tolerance(r.x, 1.0)[3]


def test_a_beating_run_is_read_by_its_mean_and_the_interval_holds_the_answer():
    """A free mode 0.02 rad/s from the wave at 5 % of the response: 5-period windows swing by about
    +-2.5 % (one window is no answer), the mean over whole beats is within its 95 % interval of A."""
    wk = W + 0.02
    t, x = record(1600.0, lambda t: A * np.cos(W * t) + 0.05 * A * np.cos(wk * t + 0.3))
    r = read(t, x, W, 1.0, PERIODS)
    assert r.state == "beating"
    assert r.band[3] > 0.015 * A                               # measured 0.024 A
    assert abs(abs(r.x[3]) - A) <= r.uncertainty[3]
    assert r.uncertainty[3] < 0.01 * A                         # known to the tolerance: the run is done
    assert r.done
    two = t >= t[-1] - 2 * PERIODS * T - 0.2                   # the last two windows alone
    last = read(t[two], x[two], W, 1.0, PERIODS)
    assert last.windows == 2 and not last.done and abs(abs(last.x[3]) - A) > 0.01 * A


def test_a_beat_slower_than_the_record_is_no_answer():
    """A mode 0.005 rad/s from the wave (a beat of 1,257 s) at 2 % of the response, over 1,200 s:
    the windows drift, and whatever they are called, the run has no answer yet."""
    for phase in np.linspace(0, 2 * math.pi, 8, endpoint=False):
        t, x = record(1200.0, lambda t: A * np.cos(W * t) + 0.02 * A * np.cos((W + 0.005) * t + phase))
        r = read(t, x, W, 1.0, PERIODS)
        assert not r.done or abs(abs(r.x[3]) - A) <= 0.01 * A, (phase, r.state, abs(r.x[3]) / A)


def test_a_tolerance_of_zero_is_never_met_and_a_broken_record_is_refused():
    t, x = record(12 * T, lambda t: A * np.cos(W * t))
    assert read(t, x, W, 1.0, PERIODS).done and not read(t, x, W, 1.0, PERIODS, rel=0.0).done
    x[-3:, 3] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        read(t, x, W, 1.0, PERIODS)


def test_a_growing_response_is_not_an_answer_and_its_rate_is_the_envelopes():
    tau = 1500.0
    t, x = record(900.0, lambda t: A * (1 - np.exp(-(t + 200) / tau)) * np.cos(W * t))
    r = read(t, x, W, 1.0, PERIODS)
    assert r.state == "growing" and not r.done
    n = r.windows
    lo = t[-1] - (n - n // 2) * PERIODS * T                    # the later half of the windows
    mid = 0.5 * (lo + t[-1])
    env = lambda s: 1 - math.exp(-(s + 200) / tau)
    exact = (math.exp(-(mid + 200) / tau) / tau) * T / np.mean([env(s) for s in np.linspace(lo, t[-1], 50)])
    assert r.growth_per_period == pytest.approx(exact, rel=0.1)   # measured within 1 %


def test_a_trough_is_judged_to_an_absolute_floor():
    small = np.full(6, 1e-5 + 0j)
    tol = tolerance(small, 2.0)
    assert tol[3] == pytest.approx(math.radians(SETTLE_FLOOR_DEG_PER_M) * 2.0)
    big = np.full(6, math.radians(3.0) + 0j)
    assert tolerance(big, 1.0)[3] == pytest.approx(0.01 * math.radians(3.0))


def test_one_window_is_too_short_to_judge():
    t, x = record(1.5 * PERIODS * T, lambda t: A * np.cos(W * t))
    assert read(t, x, W, 1.0, PERIODS).state == "short"


def test_the_longest_a_run_goes_on_follows_from_its_modes():
    floor = 2 * MIN_TREND_WINDOWS * PERIODS * T
    assert max_duration_for(W, PERIODS, [], 1500.0) == pytest.approx(floor)
    # an undamped mode 0.01 rad/s away: three beats, 1,885 s, capped by the case
    assert max_duration_for(W, PERIODS, [(W + 0.01, 0.0)], 1500.0) == 1500.0
    assert max_duration_for(W, PERIODS, [(W + 0.01, 0.0)], 5000.0) == pytest.approx(3 * 2 * math.pi / 0.01)
    # a damped one decays first: ln(100) / (0.05 * 0.58) = 159 s < the floor
    assert max_duration_for(W, PERIODS, [(W + 0.01, 0.05)], 5000.0) == pytest.approx(floor)
    assert nearest(W, [(0.38, 0.1), (0.59, 0.0)]) == 0.59
    # several modes: the longest of their needs (here the undamped one 0.02 away: three beats, 942 s)
    modes = [(0.38, 0.08), (W + 0.02, 0.0), (W - 0.05, 0.1)]
    assert max_duration_for(W, PERIODS, modes, 5000.0, ramp=30.0) == pytest.approx(30.0 + 3 * 2 * math.pi / 0.02)


def test_a_growing_run_ends_at_its_limit_and_a_beating_one_holds_its_beat():
    """hybrid.analysis.settling.stop_at, where hybrid.timedomain.runs.run_regular ends a run: a response still building
    up ends at the limit (going on to the cap shows no answer sooner); two free modes 0.02 and
    0.035 rad/s from the wave (5 % and 3 % of the response) read over 800 s beat without an answer
    within the tolerance, and the run goes on until the later half of its record holds two turns
    of the beat it shows (measured 0.017 rad/s: 1,477 s), within the cap."""
    t, x = record(900.0, lambda t: A * (1 - np.exp(-(t + 200) / 1500.0)) * np.cos(W * t))
    growing = read(t, x, W, 1.0, PERIODS)
    assert growing.state == "growing" and stop_at(growing, 900.0, 1500.0) == 900.0
    t, x = record(800.0, lambda t: A * np.cos(W * t) + 0.05 * A * np.cos((W + 0.02) * t + 0.3)
                  + 0.03 * A * np.cos((W + 0.035) * t + 1.0))
    beating = read(t, x, W, 1.0, PERIODS)
    assert beating.state == "beating" and not beating.done
    assert 0.01 < beating.beat < 0.04
    turns = 2 * 2 * 2 * math.pi / beating.beat
    assert turns > 800.0
    assert stop_at(beating, 800.0, 5000.0, ramp=30.0) == pytest.approx(30.0 + turns)
    assert stop_at(beating, 800.0, 1000.0) == 1000.0
