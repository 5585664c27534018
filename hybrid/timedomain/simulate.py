"""The coupling loop: the Cummins ship and its tanks, step by step.

Per coupling step t -> t + dt (a staggered scheme with one correction):
  1. predict the ship at t + dt with the tanks' load extrapolated linearly from the last two steps;
  2. advance every tank over the step under the predicted motion: its load at t + dt;
  3. solve the ship's step again with that load, and commit it.
The tanks return only their load in excess of the frozen liquid (which the ship's mass matrix
carries), so what is lagged is small next to the rigid inertia and the scheme is stable when
the liquid is 40 % of the displacement (seed 002 eqs 26-27).
"""
from __future__ import annotations

import math
import os
import time
from pathlib import Path

import h5py
import numpy as np

from hybrid.model.ship import CumminsIntegrator, Ship
from irf import DOFS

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


def probe_names(tanks):
    """The recorded names of the tanks' free-surface probes: TANK_NAME_PROBE."""
    return [f"{tk.name}_{k}" for tk in tanks for k in tk.probes()]


def pressure_names(tanks):
    """The recorded names of the tanks' pressure probes: TANK_NAME_pN."""
    return [f"{tk.name}_{k}" for tk in tanks for k in tk.pressure_names]


def pressure_columns(tanks):
    """RunRecorder's keywords for the tanks' pressure probes: their names and the floor (Pa) of each
    probe's impact threshold (hybrid.analysis.impacts.impact_floor of its tank)."""
    return {"pressure_names": pressure_names(tanks),
            "pressure_floors": [tk.impact_floor_Pa for tk in tanks for _ in tk.pressure_names]}


# what a run file records, a row per coupling step: (name in the rows, dimensions, units, what it is)
RECORDED = (
    ("t", ("time",), "s", "time"),
    ("x", ("time", "dof"), "m | rad", "the ship's motion at the reference point: m for surge, sway, heave; "
                                      "rad for roll, pitch, yaw"),
    ("eta", ("time",), "m", "wave elevation at the origin"),
    ("tank_load", ("time", "tank", "dof"), "N | N m", "each tank's load on the ship about the reference point, "
                                                      "in excess of the frozen liquid's"),
    ("probes", ("time", "probe"), "m", "the tanks' free-surface probes"),
    ("pressure", ("time", "pressure_probe"), "Pa", "wall pressure relative to the gas at the tank roof's centre"),
    ("pressure_max", ("time", "pressure_probe"), "Pa", "the largest sub-step wall pressure since the last row"),
    ("pressure_wet", ("time", "pressure_probe"), "1", "the largest liquid volume fraction of the probe's cell over "
                                                      "the sub-steps since the last row"),
)
FILE_NAMES = {"t": "time"}       # the rows' "t" is the file's time dimension


def recorded_time(h5):
    """The time dataset of an open run file ("time"; "t" in files written before the axes were
    named dimensions)."""
    return h5["time"] if "time" in h5 else h5["t"]


def refuse_overwrite(path, inputs):
    """InputError if `path` holds another run (one whose recorded inputs differ from these) or a file
    that is not a run of this tool; a damaged or empty file, or the same run, may be written over."""
    from hybrid.input.limits import InputError

    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path} is a folder; give a file name for the run (.h5), or leave --out out")
    if not path.exists() or path.stat().st_size == 0:
        return
    try:
        with h5py.File(path, "r") as h:
            if h.attrs.get("format") != "shipslosh-run":
                raise InputError(f"{path} is not a run file of this tool; give another --out (it is left as it is)")
            old = {k[len("input_"):]: h.attrs[k] for k in h.attrs if k.startswith("input_")}
    except OSError:
        return                            # not readable as HDF5: a damaged file of a run that died
    differ = [k for k, v in inputs.items() if k in old and not np.array_equal(np.asarray(old[k]).astype(str),
                                                                            np.asarray(v).astype(str))]
    if differ:
        k = differ[0]
        raise InputError(f"{path} holds another run ({k} {old[k]} there, {inputs[k]} here); give another --out or "
                         "remove that file")


class RunRecorder:
    """Time histories in memory and, if a path is given, in an HDF5 file written as it goes: a run
    that stops part way leaves a readable file (attribute complete = False)."""

    def __init__(self, path=None, tank_names=(), probe_names=(), inputs=None, flush_every=2000, pressure_names=(),
                 frames=None, pressure_floors=()):
        self.path = Path(path) if path else None
        self.rows = {"t": [], "x": [], "eta": [], "tank_load": [], "probes": [], "pressure": [], "pressure_max": [],
                     "pressure_wet": []}
        self.tank_names, self.probe_names = list(tank_names), list(probe_names)
        self.pressure_names = list(pressure_names)
        self.pressure_floors = list(pressure_floors) or [0.0] * len(self.pressure_names)
        self.frames = frames                 # hybrid.timedomain.frames.Frames, or None
        self.flush_every = flush_every
        self._written = 0
        if self.path:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            refuse_overwrite(self.path, inputs or {})
            self._room_for(0)
            with h5py.File(self.path, "w") as h:
                h.attrs["format"] = "shipslosh-run"
                h.attrs["complete"] = False
                h.attrs["dofs"] = ",".join(DOFS)
                h.attrs["tanks"] = ",".join(self.tank_names)
                h.attrs["probes"] = ",".join(self.probe_names)
                h.attrs["pressure_probes"] = ",".join(self.pressure_names)
                h.attrs["pressure_impact_floor_Pa"] = np.asarray(self.pressure_floors, float)
                for k, v in (inputs or {}).items():
                    h.attrs[f"input_{k}"] = v
                # the axes as named dimensions (HDF5 dimension scales, which netCDF reads): the file
                # opens as one labelled dataset, xarray.open_dataset(path); a model without tanks or
                # probes keeps one unnamed column, as the rows do
                axes = {"dof": list(DOFS), "tank": self.tank_names or [""], "probe": self.probe_names or [""],
                        "pressure_probe": self.pressure_names or [""]}
                scales = {}
                for dim, names in axes.items():
                    scales[dim] = h.create_dataset(dim, data=np.array([n.encode() for n in names]))
                    scales[dim].make_scale(dim)
                for name, dims, units, long_name in RECORDED:
                    shape = tuple(len(axes[d]) for d in dims[1:])
                    ds = h.create_dataset(FILE_NAMES.get(name, name), shape=(0,) + shape, maxshape=(None,) + shape,
                                          dtype=float, chunks=(1024,) + shape)
                    ds.attrs["units"] = units
                    ds.attrs["long_name"] = long_name
                h["time"].make_scale("time")
                scales["time"] = h["time"]
                for name, dims, _, _ in RECORDED[1:]:          # every row but the time itself
                    ds = h[FILE_NAMES.get(name, name)]
                    for k, dim in enumerate(dims):
                        ds.dims[k].attach_scale(scales[dim])

    def add(self, t, x, eta, tank_loads, probes, pressure=(), pressure_max=(), pressure_wet=()):
        self.rows["t"].append(t)
        self.rows["x"].append(np.array(x))
        self.rows["eta"].append(eta)
        self.rows["tank_load"].append(np.array(tank_loads) if len(tank_loads) else np.zeros((1, 6)))
        self.rows["probes"].append(np.array(probes) if len(probes) else np.zeros(1))
        self.rows["pressure"].append(np.array(pressure) if len(pressure) else np.zeros(1))
        self.rows["pressure_max"].append(np.array(pressure_max) if len(pressure_max) else np.zeros(1))
        self.rows["pressure_wet"].append(np.array(pressure_wet) if len(pressure_wet) else np.zeros(1))
        if self.path and len(self.rows["t"]) - self._written >= self.flush_every:
            self.flush()

    def _room_for(self, n):
        """OSError (ENOSPC, naming the file) before a write the disk has no room for: a write that
        fails inside HDF5 leaves its file handle broken (h5py then crashes the process at exit)."""
        import errno
        import shutil

        width = sum(int(np.prod(np.shape(rows[-1]))) if rows else 1 for rows in self.rows.values())
        need = 8 * width * (max(n - self._written, 0) + 1024) + (1 << 18)    # the rows, a chunk each, metadata
        if self.frames is not None:
            need += sum(c.nbytes for f in self.frames.recent for c in f.c)
        free = shutil.disk_usage(self.path.parent).free
        if free < need:
            kept = (f"the rows up to t = {self.rows['t'][self._written - 1]:.4g} s are in it" if self._written else
                    "nothing is in it yet")
            raise OSError(errno.ENOSPC, f"no room on the disk to write the run's time histories ({free / 1e6:.2f} MB "
                          f"free, {need / 1e6:.2f} MB needed); {kept}", str(self.path))

    def flush(self, complete=False, **attrs):
        if not self.path:
            return
        n = len(self.rows["t"])
        self._room_for(n)
        with h5py.File(self.path, "a") as h:
            for name, rows in self.rows.items():
                if n > self._written:
                    ds = h[FILE_NAMES.get(name, name)]
                    ds.resize(n, axis=0)
                    ds[self._written:n] = np.asarray(rows[self._written:n])
            h.attrs["complete"] = complete
            for k, v in attrs.items():
                h.attrs[k] = v
            if self.frames is not None:
                self.frames.write(h)
        self._written = n

    def arrays(self):
        out = {k: np.asarray(v) for k, v in self.rows.items()}
        out["pressure_names"] = list(self.pressure_names)
        out["pressure_floors"] = list(self.pressure_floors)
        return out


class CoupledRun:
    """A ship, its tanks and a wave, advanced on a fixed coupling step."""

    def __init__(self, ship: Ship, tanks, wave, dt, *, memory="convolution", recorder=None, x0=None, v0=None,
                 periodic=None, loads0=None):
        """periodic (omega, X): the ship starts on the harmonic motion Re(X exp(i w t)) (its radiation
        memory filled with that motion's past); the tanks are started by the caller. loads0 (n_tanks,
        6): the tanks' loads at t = 0 and one step before, for the first step's prediction."""
        self.ship, self.tanks, self.wave, self.dt = ship, list(tanks), wave, float(dt)
        self.integrator = CumminsIntegrator(ship, dt, memory)
        self.integrator.start(x0, v0, wave.force(0.0) if wave is not None else None, periodic=periodic)
        self._loads = [np.zeros((len(self.tanks), 6))] * 2 if loads0 is None else [np.asarray(l, float) for l in loads0]
        self.recorder = recorder or RunRecorder(tank_names=[t.name for t in self.tanks], probe_names=probe_names(self.tanks),
                                                **pressure_columns(self.tanks))
        self._record()
        self.wall_time = 0.0
        self.cpu_time = 0.0          # this process's CPU seconds in run(): immune to a paused or shared machine
        # where run()'s wall time goes: the tanks' advance, the ship (wave force, Cummins steps with the
        # radiation memory), the recorder; the rest of run() is the loop itself
        self.timing = {"tanks_s": 0.0, "ship_s": 0.0, "record_s": 0.0}
        self._pool = tank_pool(self.tanks)

    def _probe_values(self):
        return [v for tank in self.tanks for v in tank.probes().values()]

    def _record(self):
        s = self.integrator.state
        eta = self.wave.elevation(s.t) if self.wave is not None else 0.0
        taken = [tank.pressures() for tank in self.tanks]
        value, peak, wet = (np.concatenate([tk[i] for tk in taken]) if taken else () for i in range(3))
        self.recorder.add(s.t, s.x, eta, self._loads[-1], self._probe_values(), value, peak, wet)
        if self.recorder.frames is not None:
            self.recorder.frames.add(s.t, s.x, self.tanks, peak)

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
        x = integ.state.x
        if not np.all(np.isfinite(x)):
            raise FloatingPointError(f"ship motion is not finite at t = {t1:.4g} s; the coupling step "
                                     f"{self.dt} s may be too large for the tanks")
        c3 = clock()
        self._record()
        timing["tanks_s"] += c2 - c1
        timing["ship_s"] += (c1 - c0) + (c3 - c2)
        timing["record_s"] += clock() - c3

    def timing_attrs(self):
        """The run's cost for its record: wall and CPU seconds, where the wall time went, and the VOF
        tanks' sub-steps (the tanks' cost is their sub-steps times the cost of one)."""
        d = {"wall_time_s": self.wall_time, "cpu_time_s": self.cpu_time}
        d.update({f"time_{k}": v for k, v in self.timing.items()})
        sub = [t.substeps for t in self.tanks if t.kind == "vof"]
        if sub:
            d["vof_substeps"] = int(sum(sub))
        return d

    def run(self, duration, progress=None):
        n = int(math.ceil(round((duration - self.integrator.state.t) / self.dt, 9)))
        t0, p0 = time.perf_counter(), time.process_time()
        try:
            for k in range(n):
                self.step()
                if progress is not None:
                    progress(1)
        finally:
            self.wall_time += time.perf_counter() - t0
            self.cpu_time += time.process_time() - p0
            self.recorder.flush(complete=False, **self.timing_attrs())
        return self.recorder.arrays()
