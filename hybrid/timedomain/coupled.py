"""The coupled model: the Cummins ship and its tanks, one coupling step at a time.

Per coupling step t -> t + dt (a staggered scheme with one correction):
  1. predict the ship at t + dt with the tanks' load extrapolated linearly from the last two steps;
  2. advance every tank over the step under the predicted motion: its load at t + dt;
  3. solve the ship's step again with that load, and commit it.
The tanks return only their load in excess of the frozen liquid (which the ship's mass matrix
carries), so what is lagged is small next to the rigid inertia and the scheme is stable when
the liquid is 40 % of the displacement (seed 002 eqs 26-27).
"""
from __future__ import annotations

import os
import time

import numpy as np

from hybrid.model.ship import CumminsIntegrator, Ship

# Threads a run advances its VOF sections on, side by side (each section's coupling step is one
# numba call that releases the GIL, vof2d.stepping; the sections share nothing over a step, so the
# answer is the same to the bit). None (the default): one a section up to the machine's cores
# (benchmarks/tank_threads.py: what it gives `hybrid run ... --tank vof`); a sweep's pool workers
# take 1, the cores being the pool's processes. The environment's HYBRID_TANK_THREADS sets it for
# a command (0: None; 1: one after the other).
TANK_THREADS = ((int(os.environ["HYBRID_TANK_THREADS"]) or None) if os.environ.get("HYBRID_TANK_THREADS", "").isdigit()
                else None)


_pools = {}


def tank_pool(tanks):
    """A thread pool for advancing `tanks` side by side, or None (one VOF section, or one thread);
    one pool per size for the whole process, so that the runs of a sweep share its threads."""
    from concurrent.futures import ThreadPoolExecutor

    vof = sum(getattr(tk, "kind", None) == "vof" for tk in tanks)
    n = min(vof, os.cpu_count() or 1) if TANK_THREADS is None else min(vof, TANK_THREADS)
    if n <= 1:
        return None
    if n not in _pools:
        _pools[n] = ThreadPoolExecutor(n, thread_name_prefix="tank")
    return _pools[n]


def coupling_step(tanks, dt, s0, guess, trial_with, commit_with, pool=None):
    """One step of the staggered scheme above, for any ship integrator: trial_with(load) -> the
    ship's state at t + dt under the tanks' total load extrapolated to the step's end (guess);
    every tank advanced from s0 under that predicted motion (on `pool`'s threads if given: the
    tanks are independent over the step, so the answer is the same to the bit); commit_with(load)
    solves the ship's step again with the tanks' new total load and commits it. Returns the
    tanks' loads (n, 6)."""
    trial = trial_with(guess)
    if pool is not None:
        loads = np.array(list(pool.map(lambda tank: tank.advance(dt, s0, trial), tanks)))
    else:
        loads = np.array([tank.advance(dt, s0, trial) for tank in tanks])
    commit_with(loads.sum(axis=0))
    return loads


class CoupledRun:
    """The coupled model: a ship, its tanks and a wave, advanced one coupling step at a time by
    step(). What it holds after a step (state, tank_loads, wave_elevation, wall_pressures) is what
    the writers read (hybrid.timedomain.recorded); hybrid.timedomain.simulation.Simulation runs it
    with its stop rules, writers and checks."""

    def __init__(self, ship: Ship, tanks, wave, dt, *, memory="convolution", x0=None, v0=None, periodic=None,
                 loads0=None):
        """periodic (omega, X): the ship starts on the harmonic motion Re(X exp(i w t)) (its radiation
        memory filled with that motion's past); the tanks are started by the caller. loads0 (n_tanks,
        6): the tanks' loads at t = 0 and one step before, for the first step's prediction."""
        self.ship, self.tanks, self.wave, self.dt = ship, list(tanks), wave, float(dt)
        self.integrator = CumminsIntegrator(ship, dt, memory)
        self.integrator.start(x0, v0, wave.force(0.0) if wave is not None else None, periodic=periodic)
        self._loads = [np.zeros((len(self.tanks), 6))] * 2 if loads0 is None else [np.asarray(l, float) for l in loads0]
        # where step()'s wall time goes: the tanks' advance and the ship (wave force, Cummins steps with
        # the radiation memory)
        self.timing = {"tanks_s": 0.0, "ship_s": 0.0}
        self._pool = tank_pool(self.tanks)
        self._take_pressures()

    @property
    def state(self):
        """The ship's state (hybrid.model.ship.ShipState: t, x, v, a) at the last step's end."""
        return self.integrator.state

    @property
    def tank_loads(self):
        """(n_tanks, 6): each tank's load on the ship at the last step's end (N, N m)."""
        return self._loads[-1]

    @property
    def wave_elevation(self):
        """m: the wave at the origin at the last step's end."""
        return self.wave.elevation(self.state.t) if self.wave is not None else 0.0

    def _take_pressures(self):
        # (value, sub-step peak, wetness) of every tank's pressure probes over the last step: taken
        # once a step, since taking them starts the next step's peaks
        taken = [tank.pressures() for tank in self.tanks]
        self.wall_pressures = tuple(np.concatenate([tk[i] for tk in taken]) if taken else np.zeros(0)
                                    for i in range(3))

    def step(self):
        integ, clock, timing = self.integrator, time.perf_counter, self.timing
        c0 = clock()
        s0 = integ.state
        t1 = s0.t + self.dt
        f_wave = self.wave.force(t1) if self.wave is not None else np.zeros(6)
        if not self.tanks:
            integ.commit(integ.step(f_wave))
            c1 = c2 = clock()
        else:
            marks = []                # the tanks' time lies between the trial and the commit

            def trial_with(load):
                trial = integ.step(f_wave + load)
                marks.append(clock())
                return trial

            def commit_with(load):
                marks.append(clock())
                integ.commit(integ.step(f_wave + load))

            guess = (2.0 * self._loads[-1] - self._loads[-2]).sum(axis=0)
            loads = coupling_step(self.tanks, self.dt, s0, guess, trial_with, commit_with, self._pool)
            c1, c2 = marks
            self._loads = [self._loads[-1], loads]
        self._take_pressures()
        timing["tanks_s"] += c2 - c1
        timing["ship_s"] += (c1 - c0) + (clock() - c2)

    def cost(self):
        """Where step()'s time went and the VOF tanks' sub-steps (the tanks' cost is their sub-steps
        times the cost of one)."""
        d = {f"time_{k}": v for k, v in self.timing.items()}
        sub = [t.substeps for t in self.tanks if t.kind == "vof"]
        if sub:
            d["vof_substeps"] = int(sum(sub))
        return d
