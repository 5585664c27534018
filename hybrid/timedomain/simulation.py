"""A simulation: a model that advances one step at a time (hybrid.timedomain.coupled.CoupledRun), run
until one of its stop rules says so, with checks after every step, writers that record it, and a
progress callback; the model knows nothing of any of them.

A stop rule names the time it wants to be asked at (`until`) and, asked there, says why the run
ends or nothing (`check`): Duration ends it at a time, Answered ends a regular-wave run once it has
its answer (hybrid.analysis.settling). The simulation advances to the earliest time any rule asks
for, in whole steps as `ceil((until - t) / dt)` counts them, so that an answer does not depend on
how the rules split the run. A check (BlowUp) runs after every step and raises; a writer
(hybrid.timedomain.recorded.RunRecorder) has record(model) after every step and flush(complete, **attrs).
"""
from __future__ import annotations

import math
import time

import numpy as np

from hybrid.analysis import settling


class Duration:
    """Ends the run at `seconds`."""

    def __init__(self, seconds):
        self.seconds = float(seconds)

    def until(self, sim):
        return self.seconds

    def check(self, sim):
        return "duration" if sim.reached >= self.seconds else None


class Answered:
    """Ends a regular-wave run (omega rad/s, wave amplitude m) once it has its answer: read by
    hybrid.analysis.settling from the recorder's rows after the ramp, first at `first` s and then
    every `every` s, until settling.stop_at's end (limit, max_duration: what the run must resolve
    and the cap of a beating run). Its last reading is `reading`; the reason is its state."""

    def __init__(self, recorder, omega, amplitude, fit_periods, *, ramp, rel, limit, max_duration, first, every):
        self.recorder, self.omega, self.amplitude, self.fit_periods = recorder, omega, amplitude, fit_periods
        self.ramp, self.rel, self.limit, self.max_duration = ramp, rel, limit, max_duration
        self.next, self.every = first, every
        self.reading = None

    def until(self, sim):
        return self.next

    def check(self, sim):
        if sim.reached < self.next:
            return None
        h = self.recorder.arrays()
        self.reading = settling.read(h["time"], h["x"], self.omega, self.amplitude, self.fit_periods, since=self.ramp,
                                     rel=self.rel)
        nxt = settling.next_reading(self.reading, self.next, self.every, self.limit, self.max_duration, self.ramp)
        if nxt is None:
            return self.reading.state
        self.next = nxt
        return None


class BlowUp:
    """FloatingPointError as soon as the ship's motion is not finite (a coupling step too large for
    the tanks, as a rule)."""

    def __call__(self, model):
        s = model.state
        if not np.all(np.isfinite(s.x)):
            raise FloatingPointError(f"ship motion is not finite at t = {s.t:.4g} s; the coupling step "
                                     f"{model.dt} s may be too large for the tanks")


class Simulation:
    """model run by `stops` (the first that says so ends it), with `checks` after every step (BlowUp
    by default), `writers` (each records the initial state at once, then every step) and
    progress(steps) called after every step. run() -> the reason it stopped; cost() -> its CPU and
    wall seconds and where they went, which the writers' last flush carries."""

    def __init__(self, model, *, stops, writers=(), checks=(BlowUp(),), progress=None):
        self.model, self.stops, self.writers, self.checks = model, list(stops), list(writers), list(checks)
        self.progress = progress
        self.reached = model.state.t          # s: the time the last advance was aimed at
        self.reason = None
        self.wall_time = 0.0
        self.cpu_time = 0.0                   # this process's CPU seconds in run(): immune to a paused or shared machine
        self.record_time = 0.0
        for w in self.writers:
            w.record(model)

    def steps_to(self, t):
        """Whole steps from the model's time to t (at least reaching t, to a billionth of a step)."""
        return max(0, int(math.ceil(round((t - self.model.state.t) / self.model.dt, 9))))

    def run(self):
        model, clock = self.model, time.perf_counter
        t0, p0 = clock(), time.process_time()
        try:
            while True:
                until = min(r.until(self) for r in self.stops)
                for _ in range(self.steps_to(until)):
                    model.step()
                    for check in self.checks:
                        check(model)
                    c = clock()
                    for w in self.writers:
                        w.record(model)
                    self.record_time += clock() - c
                    if self.progress is not None:
                        self.progress(1)
                self.reached = until
                for r in self.stops:
                    why = r.check(self)
                    if why:
                        self.reason = why
                        return why
        finally:
            self.wall_time += clock() - t0
            self.cpu_time += time.process_time() - p0
            for w in self.writers:
                w.flush(complete=False, **self.cost())

    def cost(self):
        """The run's cost for its record: wall and CPU seconds, where the wall time went (the model's
        parts, the writers), and what the model counts (the VOF tanks' sub-steps)."""
        return {"wall_time_s": self.wall_time, "cpu_time_s": self.cpu_time, **self.model.cost(),
                "time_record_s": self.record_time}


def run_for(model, duration, recorder=None, progress=None):
    """Run `model` to `duration` s recording every step (an in-memory RunRecorder unless given):
    (the recorder's arrays, the Simulation)."""
    from .recorded import RunRecorder

    recorder = recorder or RunRecorder(None, model.tanks)
    sim = Simulation(model, stops=[Duration(duration)], writers=[recorder], progress=progress)
    sim.run()
    return recorder.arrays(), sim
