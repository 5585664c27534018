"""Run drivers: one regular-wave run extended until it settles (from rest, or started on the
frequency-domain periodic solution), and one irregular or multisine run with its cross-spectral
RAO. Each builds its tanks from a Setup, advances the coupled ship and tanks (hybrid.timedomain.coupled) in a
Simulation with its stop rules (hybrid.timedomain.simulation),
records the time histories and returns a record (hybrid.timedomain.results); the analysis is hybrid.analysis.rao's.
"""
from __future__ import annotations

import math

import numpy as np

from hybrid.analysis import settling
from hybrid.analysis.rao import cross_spectral_rao, implausible
from hybrid.model import frequency
from hybrid.model.setup import Setup, linear_response
from hybrid.model.tanks import build_tanks
from hybrid.model.waves import RegularWave

from .coupled import CoupledRun
from .frames import Frames
from .recorded import RunRecorder
from .results import IrregularResult, RegularResult
from .simulation import Answered, Simulation, run_for

START_DAMPING_RATIO = 0.0     # of the linear modes a VOF run starts on: the full-scale sections hardly damp


def periodic_start(setup: Setup, tanks, omega, amplitude, heading_deg, dt, tank_damping_ratio=START_DAMPING_RATIO):
    """Put a run on the frequency-domain periodic solution at t = 0: the ship's complex motion X
    (linear tanks: the run's own; VOF sections: linear tanks of the given modal damping ratio),
    each tank started on its linear response to X, and the linear tanks' loads at t = -dt and 0
    for the first step's prediction. Returns (X, loads0)."""
    if setup.model == "vof":
        lin = build_tanks(setup.case, setup.fill, "linear", tank_damping_ratio=tank_damping_ratio)
    else:
        lin = tanks if setup.model == "linear" else []
    x = amplitude * frequency.response(setup.ship, [omega], heading_deg, lin)[0]
    for tk in tanks:
        if setup.model == "vof":                 # on the same linear modes as the ship's start
            tk.start_periodic(omega, x, tank_damping_ratio=tank_damping_ratio)
        else:
            tk.start_periodic(omega, x)
    if setup.model in ("vof", "linear"):
        t_mat = [tk.frequency_matrix(omega) for tk in lin]
        loads0 = [np.array([np.real(-T @ x * np.exp(1j * omega * t)) for T in t_mat]) for t in (-dt, 0.0)]
    else:
        loads0 = None
    return x, loads0


def run_regular(setup: Setup, omega, *, amplitude=None, heading_deg=90.0, path=None, tol=settling.SETTLE_REL, progress=None,
                plane="transverse", max_duration=None, start="rest", frames=None, key=None):
    """One regular-wave run, extended until it has its answer (hybrid.analysis.settling: settled, or a
    beating run's value known to its tolerance) or its limit (duration_limits). plane: of the VOF
    tank sections (transverse for beam seas, longitudinal for head seas). start: "rest" (the wave
    ramped up over the case's ramp_periods) or "periodic" (ship and tanks on the linear
    frequency-domain solution at t = 0, the wave at full height: periodic_start). frames: how many
    pictures of the VOF sections to keep per wave period (hybrid.timedomain.frames; None: none). key: the
    run's name (hybrid.studies.sweep.RunSpec.key), recorded so that no other run overwrites its file."""
    if start not in ("rest", "periodic"):
        raise ValueError(f"start must be 'rest' or 'periodic', got {start!r}")
    sim = setup.case.simulation
    amplitude = sim.wave_amplitude if amplitude is None else amplitude
    T = 2 * math.pi / omega
    dt = setup.time_step(omega)
    ramp = sim.ramp_periods * T if start == "rest" else 0.0
    wave = RegularWave(amplitude, omega, heading_deg, ramp).bind(setup.ship.database)
    tanks = setup.tanks(plane)
    periodic = loads0 = None
    if start == "periodic":
        x0, loads0 = periodic_start(setup, tanks, omega, amplitude, heading_deg, dt)
        periodic = (omega, x0)
    limit, max_duration = duration_limits(setup, omega, heading_deg, start, max_duration)
    inputs = {"omega_rad_s": omega, "amplitude_m": amplitude, "heading_deg": heading_deg, "dt_s": dt,
              **setup.inputs(), "start": start, "max_duration_s": max_duration, "case": str(setup.case.path),
              **({"run_key": key} if key else {})}
    rec = RunRecorder(path, tanks, inputs, frames=Frames.for_run(tanks, omega, frames) if frames else None)
    run = CoupledRun(setup.ship, tanks, wave, dt, memory=sim.memory, periodic=periodic, loads0=loads0)
    window = sim.fit_periods * T
    if start == "rest":
        first = min(ramp + max(20 * T, 150.0), max_duration)
    else:                         # two windows: what must die out is the linear model's error alone
        first = min(settling.FIRST_READ_WINDOWS * window, max_duration)
    answered = Answered(rec, omega, amplitude, sim.fit_periods, ramp=ramp, rel=tol, limit=limit,
                        max_duration=max_duration, first=first, every=settling.READ_EVERY_WINDOWS * window)
    simulation = Simulation(run, stops=[answered], writers=[rec], progress=progress)
    simulation.run()
    h, reading = rec.arrays(), answered.reading
    rao = reading.x / amplitude
    cost = simulation.cost()
    why = implausible(rao, linear_response(setup, [omega], heading_deg)[0],
                      [float(np.max(np.abs(h["x"][:, i]))) for i in (3, 4)])
    state = reading.record(amplitude)
    rec.flush(complete=True, rao_real=rao.real, rao_imag=rao.imag, implausible=why or "", **state, **cost)
    return RegularResult(omega, amplitude, heading_deg, rao, reading.done, reading.change, float(h["time"][-1]),
                         simulation.wall_time, h, cost, implausible=why, frames=rec.frames,
                         analysed_from=max(float(h["time"][-1]) - reading.analysed_periods * T, float(h["time"][0])),
                         state=reading.state, uncertainty=reading.uncertainty / amplitude, band=reading.band / amplitude,
                         growth_per_period=reading.growth_per_period,
                         nearest_mode=settling.nearest(omega, setup.free_modes(heading_deg)))


def duration_limits(setup: Setup, omega, heading_deg=90.0, start="rest", max_duration=None):
    """(s, s): how long a regular run goes on before it has its answer, and the cap of a beating run
    that needs longer to hold its beat (hybrid.analysis.settling.stop_at). Given (--max-duration), that for
    both; else what the run must resolve (hybrid.analysis.settling.max_duration_for: eight windows, and per
    free mode of the coupled system the shorter of its decay and three beats with the wave, the
    longest over the modes) and the case's max_duration, which caps both."""
    if max_duration is not None:
        return max_duration, max_duration
    sim = setup.case.simulation
    ramp = sim.ramp_periods * 2 * math.pi / omega if start == "rest" else 0.0
    return (settling.max_duration_for(omega, sim.fit_periods, setup.free_modes(heading_deg), sim.max_duration, ramp),
            sim.max_duration)


def run_irregular(setup: Setup, *, hs, tp=10.0, peak_enhancement=3.3, heading_deg=90.0, duration=3600.0, seed=1,
                  segment=None, path=None, progress=None, plane="transverse", dt=None, components=1000,
                  spectrum="jonswap", band=None, period=None, key=None):
    """One long irregular-sea run and its cross-spectral RAO (the first 10 % of the record, and at
    least 200 s, are dropped as the start-up transient). period: a periodic sea of that period
    (a multiple of dt), analysed over its last whole periods without leakage."""
    from hybrid.model.waves import IrregularWave

    dt = dt or setup.case.simulation.max_dt
    wave = IrregularWave(hs, tp, peak_enhancement, heading_deg, seed=seed, components=components, ramp_time=50.0,
                         spectrum=spectrum, band=band, period=period).bind(setup.ship.database)
    tanks = setup.tanks(plane)
    rec = RunRecorder(path, tanks,
                      {"hs_m": hs, "tp_s": tp, "peak_enhancement": peak_enhancement, "heading_deg": heading_deg,
                       "seed": seed, "dt_s": dt,
                       **setup.inputs(), "spectrum": spectrum, "duration_s": duration, "case": str(setup.case.path),
                       **({"run_key": key} if key else {})})
    run = CoupledRun(setup.ship, tanks, wave, dt, memory=setup.case.simulation.memory)
    h, simulation = run_for(run, duration, rec, progress)
    start = max(0.1 * duration, 200.0)
    if period:
        n_per = int((h["time"][-1] - start) // period)
        if n_per < 1:
            raise ValueError(f"duration {duration} s leaves no whole period of {period} s after {start:.0f} s")
        keep = h["time"] > h["time"][-1] - n_per * period + 0.5 * dt
        w, rao, coh, see = cross_spectral_rao(h["time"][keep], h["eta"][keep], h["x"][keep], segment=period,
                                              overlap=0.0, window="boxcar")
    else:
        keep = h["time"] >= start
        seg = segment or min(1024.0, 0.25 * (duration - start))
        w, rao, coh, see = cross_spectral_rao(h["time"][keep], h["eta"][keep], h["x"][keep], segment=seg)
    cost = simulation.cost()
    # the plausibility test of the regular runs, on the bins that carry the sea (elsewhere the
    # cross-spectral ratio is noise over noise)
    sea = see > 0.01 * see.max()
    lin = linear_response(setup, w[sea], heading_deg)
    rotations = [float(np.max(np.abs(h["x"][:, i]))) for i in (3, 4)]
    why = next((r for r in (implausible(a, b) for a, b in zip(rao[sea], lin)) if r), None)
    why = "; ".join(filter(None, [why, implausible(np.zeros(6), np.zeros(6), rotations)])) or None
    rec.flush(complete=True, implausible=why or "", **cost)
    return IrregularResult(w, rao, coh, see, duration, simulation.wall_time, h, cost, implausible=why)


def run_sea(setup: Setup, sea, *, heading_deg=90.0, duration=10800.0, entropy=0, index=0, path=None, progress=None,
            plane="transverse", key=None):
    """One realisation of a sea state (hybrid.model.seastate.SeaState): seed SeedSequence(entropy,
    spawn_key=(index,)), its components in the band the sea carries, as many as keep the record
    from repeating within `duration`, the force ramped up and the record's start cut as
    seastate.start_up says. Returns a SeaResult whose cut_s is where the statistics start."""
    from threadpoolctl import threadpool_limits

    from hybrid.model.seastate import components_for, seed_of, start_up
    from hybrid.model.waves import IrregularWave

    from .results import SeaResult

    db = setup.ship.database
    lo, hi, kept = sea.band(db.omega)
    n = components_for(duration, (lo, hi))
    ramp, cut, why = start_up(sea, setup.free_modes(heading_deg), duration)
    dt = setup.case.simulation.max_dt
    wave = IrregularWave(sea.significant_height, sea.peak_period, sea.peak_enhancement, heading_deg,
                         seed=seed_of(entropy, index), components=n, ramp_time=ramp, band=(lo, hi),
                         density=sea.density).bind(db)
    tanks = setup.tanks(plane)
    inputs = {"sea": sea.words(), "heading_deg": heading_deg, "duration_s": duration, "seed_entropy": int(entropy),
              "seed_index": int(index), "dt_s": dt, "components": n, "band_rad_s": [lo, hi], **setup.inputs(),
              "case": str(setup.case.path), **({"run_key": key} if key else {})}
    rec = RunRecorder(path, tanks, inputs)
    run = CoupledRun(setup.ship, tanks, wave, dt, memory=setup.case.simulation.memory)
    # BLAS on one thread: the wave force's matrix product then sums in one order, so a realisation
    # is the same to the bit in a pool worker and alone (and two threads gained 9 % for twice the CPU)
    if progress is None and path is not None:
        progress = simulated_time_file(path, dt)
    with threadpool_limits(1, user_api="blas"):
        h, simulation = run_for(run, duration, rec, progress)
    cost = simulation.cost()
    bad = implausible(np.zeros(6), np.zeros(6), [float(np.max(np.abs(h["x"][:, i]))) for i in (3, 4)])
    rec.flush(complete=True, cut_s=cut, cut_why=why, band_energy=kept, implausible=bad or "", **cost)
    return SeaResult(duration, simulation.wall_time, cut, why, (lo, hi), kept, n, h, cost, implausible=bad)


PROGRESS_EVERY = 500          # steps between two writes of a run's simulated time (hybrid.studies.sea.SimulatedTime)


def simulated_time_file(path, dt):
    """A progress callback for a Simulation that keeps PATH.progress holding the simulated seconds
    so far (written whole every PROGRESS_EVERY steps, never while being read: the run's HDF5 file
    is not touched by whoever watches)."""
    import os
    from pathlib import Path

    side = Path(path).with_suffix(".progress")
    steps = [0]

    def progress(k):
        steps[0] += k
        if steps[0] % PROGRESS_EVERY == 0:
            tmp = side.with_name(f".{side.name}.tmp")
            tmp.write_text(f"{steps[0] * dt:.3f}")
            os.replace(tmp, side)
    return progress
