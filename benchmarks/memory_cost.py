"""Cost per step of the radiation memory force, convolution against state space, by memory length.

Run: .venv/bin/python benchmarks/memory_cost.py
A 6x6 kernel with the coupling pattern of a ship symmetric about its centre plane (12
non-zero entries), each a decaying oscillation; step 0.05 s. The convolution's cost grows
with the memory length; the state space's does not.
"""
import time

import numpy as np

from hybrid.hydro.radiation import COUPLED
from irf import ConvolutionMemory, StateSpaceMemory


def kernel(t, horizon):
    """Entries that decay to 1e-3 of their peak at the horizon (so the horizon is the memory)."""
    k = np.zeros((t.size, 6, 6))
    decay = np.log(1e3) / horizon
    for n, (i, j) in enumerate(COUPLED):
        e = np.exp(-decay * t) * np.cos((0.4 + 0.05 * n) * t) * 10.0 ** (6 + n % 3)
        k[:, i, j] = k[:, j, i] = e
    return k


def time_per_step(mem, steps=4000):
    rng = np.random.default_rng(0)
    v = rng.normal(size=(steps, 6))
    mem.start(np.zeros(6))
    for s in range(200):                       # warm up
        mem.advance(v[s])
    t0 = time.perf_counter()
    for s in range(steps):
        mem.history()
        mem.advance(v[s])
    return (time.perf_counter() - t0) / steps


def main():
    dt = 0.05
    print(f"{'memory s':>9} {'samples':>8} {'convolution us/step':>20} {'state space us/step':>20} {'modes':>6} {'fit err %':>9}")
    for horizon in (10.0, 25.0, 50.0, 100.0, 200.0, 400.0):
        t = np.arange(0.0, horizon * 1.2, dt / 4)
        k = kernel(t, horizon)
        conv = ConvolutionMemory(t, k, dt, horizon=horizon)
        ss = StateSpaceMemory.from_kernel(t, k, dt)
        tc = time_per_step(conv)
        ts = time_per_step(ss)
        print(f"{horizon:9.0f} {conv.length:8d} {1e6 * tc:20.1f} {1e6 * ts:20.1f} {ss.order:6d} {100 * ss.fit_error:9.3f}")
    fpso()


def fpso():
    """The same on the FPSO's own kernel, if `hybrid bem cases/fpso.toml` has been run."""
    from pathlib import Path

    from hybrid.hydro.radiation import build_radiation_model
    from hybrid.input.case import load_case
    from irf import HydroDatabase

    case = load_case(Path(__file__).parents[1] / "cases" / "fpso.toml")
    if not case.bem_path.exists():
        print("(no FPSO database: run `hybrid bem cases/fpso.toml` for the FPSO line)")
        return
    db = HydroDatabase.load(case.bem_path, check=False)
    model = build_radiation_model(db, correction="kim", t_max=case.irf.t_max, dt=case.irf.dt)
    for dt in (0.05, 0.1, 0.2):
        conv, ss = model.memory(dt, "convolution"), model.memory(dt, "state_space")
        print(f"FPSO kernel, dt {dt} s: convolution horizon {conv.horizon:.1f} s ({conv.length} samples) "
              f"{1e6 * time_per_step(conv):.1f} us/step; state space {ss.order} modes, fit error "
              f"{100 * ss.fit_error:.2f} %, {1e6 * time_per_step(ss):.1f} us/step")


if __name__ == "__main__":
    main()
