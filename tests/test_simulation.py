"""The simulation apart from the model (hybrid.timedomain.simulation): how the stop rules split a
run does not change it, a blow-up ends it with one error naming the time, a writer added to a
simulation records without the model knowing, and a regular run stops where its answer is."""
import math

import numpy as np
import pytest

from hybrid.model.setup import Setup
from hybrid.model.waves import RegularWave
from hybrid.timedomain.coupled import CoupledRun
from hybrid.timedomain.recorded import RunRecorder
from hybrid.timedomain.simulation import Duration, Simulation


@pytest.fixture(scope="module")
def ship_in_waves(coarse_fpso):
    case, db = coarse_fpso
    setup = Setup.build(case, model="linear", fill=0.18, db=db)

    def make():
        w = 0.6
        return CoupledRun(setup.ship, setup.tanks(), RegularWave(1.0, w, 90.0, 30.0).bind(db), setup.time_step(w))
    return make


class Every:
    """A stop rule that asks every `dt` s and never stops (it only splits the run)."""

    def __init__(self, dt):
        self.dt, self.next, self.asked = dt, dt, 0

    def until(self, sim):
        return self.next

    def check(self, sim):
        self.asked += 1
        self.next += self.dt


def test_how_the_stop_rules_split_a_run_does_not_change_it(ship_in_waves):
    """40 s in one advance, and in advances of 3.7 s (a split between steps): the same rows to the
    bit, the same number of steps (400 of 0.1 s, and the initial row)."""
    runs = []
    for extra in ([], [Every(3.7)]):
        rec = RunRecorder(None, [])
        sim = Simulation(ship_in_waves(), stops=[Duration(40.0)] + extra, writers=[rec])
        assert sim.run() == "duration"
        runs.append(rec.arrays())
    assert len(runs[0]["time"]) == 401 and runs[0]["time"][-1] == pytest.approx(40.0)
    for key in ("time", "x", "eta", "tank_load", "probes"):
        assert np.array_equal(runs[0][key], runs[1][key]), key


def test_a_blow_up_stops_the_run_with_one_error_and_keeps_its_rows(ship_in_waves):
    model = ship_in_waves()
    real = model.step

    def step():
        real()
        if model.state.t > 2.05:
            model.integrator.state.x[3] = math.nan
    model.step = step
    rec = RunRecorder(None, model.tanks)
    sim = Simulation(model, stops=[Duration(10.0)], writers=[rec])
    with pytest.raises(FloatingPointError, match=r"not finite at t = 2\.1 s; the coupling step 0\.1 s"):
        sim.run()
    h = rec.arrays()
    assert len(h["time"]) == 21 and np.all(np.isfinite(h["x"]))     # the rows before the blow-up, none after


def test_a_writer_added_to_a_simulation_records_every_step(ship_in_waves):
    """A quantity the recorder does not know (the roll velocity) is one writer of its own."""
    class RollRate:
        def __init__(self):
            self.rows, self.flushed = [], None

        def record(self, model):
            self.rows.append((model.state.t, model.state.v[3]))

        def flush(self, complete=False, **attrs):
            self.flushed = attrs

    rate, rec = RollRate(), RunRecorder(None, [])
    Simulation(ship_in_waves(), stops=[Duration(20.0)], writers=[rec, rate]).run()
    t, v = np.array(rate.rows).T
    h = rec.arrays()
    assert np.array_equal(t, h["time"])
    roll = h["x"][:, 3]
    # the recorded rate is the derivative of the recorded roll (central differences, 0.1 s steps)
    assert np.max(np.abs(np.gradient(roll, t)[5:-5] - v[5:-5])) < 0.02 * np.max(np.abs(v))
    assert rate.flushed["cpu_time_s"] > 0 and "time_tanks_s" in rate.flushed


def test_a_regular_run_ends_at_the_first_reading_that_has_its_answer(coarse_fpso):
    """Linear tanks at 18 %, 0.57 rad/s from rest: the record is read after the ramp and 20
    periods (not yet within 1 %), then after every 5-period window; the run ends at the next
    reading, one window later. The same run never judged done (tol 0) and carried two windows
    past the first reading has the same rows to the bit up to that end (when a run is read does
    not change it), and hybrid.analysis.settling.replay of that longer record ends where the run
    ended, with the same reading; read every second window it would have gone a window longer.
    Both answers are within the 1 % tolerance of the frequency domain's (measured 0.33 % off at
    the end, 0.06 % a window later: the run stops once its answer is within the tolerance, not
    as far inside it as a longer record would take it)."""
    from hybrid.analysis import settling
    from hybrid.model.setup import frequency_domain
    from hybrid.timedomain.runs import duration_limits, run_regular

    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.18, model="linear", db=db)
    w, P = 0.57, case.simulation.fit_periods
    T = 2 * math.pi / w
    ramp, window = case.simulation.ramp_periods * T, P * T
    first = ramp + max(20 * T, 150.0)
    r = run_regular(setup, w)
    assert r.settled and r.duration == pytest.approx(first + window, abs=0.1)
    h = run_regular(setup, w, tol=0.0, max_duration=first + 2 * window + 1.0).history
    n = len(r.history["time"])
    assert np.array_equal(h["x"][:n], r.history["x"])
    early = h["time"] <= first + 0.1
    assert not settling.read(h["time"][early], h["x"][early], w, 1.0, P, since=ramp).done
    limit, cap = duration_limits(setup, w)
    end, reading = settling.replay(h["time"], h["x"], w, 1.0, P, first, window, limit, cap, since=ramp)
    assert end == pytest.approx(r.duration, abs=1e-9) and reading.state == r.state
    assert np.array_equal(reading.x, r.rao)
    later, slow = settling.replay(h["time"], h["x"], w, 1.0, P, first, 2 * window, limit, cap, since=ramp)
    assert later == pytest.approx(first + 2 * window, abs=0.1) and slow.done
    fd = abs(frequency_domain(setup, [w])[0][3])
    for x in (r.rao[3], slow.x[3]):
        assert abs(abs(x) - fd) < 0.01 * fd, abs(abs(x) / fd - 1)
