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
