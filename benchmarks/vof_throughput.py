"""Throughput of the vof2d tank solver: cell-steps per second and wall seconds per simulated second.

Run: .venv/bin/python benchmarks/vof_throughput.py [--duration S] [--fpso-duration S]
Cases (issue 3): the 1.0 x 0.7 m tank, 100 x 70 cells, water 0.35 m, sway 5 mm at 0.95 w1;
the FPSO tank section 46.92 x 32.23 m, 37 % fill, 190 x 130 cells, roll 2 deg at 0.6 rad/s about
the tank bottom centre. Reference: OpenFOAM interFoam on this machine, 4e-6 s per cell-step.
"""
import argparse
import time

import numpy as np

from vof2d import Tank, TankMotion


def sway(t, amp, w):
    return TankMotion(a_origin=(-amp * w * w * np.sin(w * t), 0.0))


def roll(t, amp, w):
    return TankMotion(phi=amp * np.sin(w * t), phi_dot=amp * w * np.cos(w * t), phi_ddot=-amp * w * w * np.sin(w * t))


def run(name, tank, motion, duration, coupling_dt):
    tank.advance(coupling_dt, motion(0.0), motion(coupling_dt))          # compile and warm up
    steps0, t0, sim0 = tank.steps, time.perf_counter(), tank.t
    while tank.t < sim0 + duration - 1e-9:
        tank.advance(coupling_dt, motion(tank.t), motion(tank.t + coupling_dt))
    wall = time.perf_counter() - t0
    steps = tank.steps - steps0
    cells = tank.n0 * tank.n1
    print(f"{name}: {tank.n0} x {tank.n1} = {cells} cells, {steps} sub-steps for {duration:.1f} s simulated, "
          f"{wall:.1f} s wall: {wall / (steps * cells):.2e} s per cell-step "
          f"({steps * cells / wall:.3g} cell-steps/s), {wall / duration:.2f} s per simulated second")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=20.0, help="simulated seconds, small tank")
    ap.add_argument("--fpso-duration", type=float, default=20.0, help="simulated seconds, FPSO section")
    a = ap.parse_args()
    k = np.pi / 1.0
    w1 = np.sqrt(9.81 * k * np.tanh(k * 0.35))
    run("sway tank", Tank(1.0, 0.7, 0.35, cells=(100, 70)), lambda t: sway(t, 0.005, 0.95 * w1), a.duration, 0.01)
    run("FPSO tank section", Tank(46.92, 32.23, 0.37 * 32.23, cells=(190, 130)),
        lambda t: roll(t, np.radians(2.0), 0.6), a.fpso_duration, 0.1)
    for cells in ((48, 34), (24, 17)):          # the grids of coupled runs (hybrid compare, --quick)
        run("FPSO tank section", Tank(46.92, 32.23, 0.37 * 32.23, cells=cells),
            lambda t: roll(t, np.radians(2.0), 0.6), 10 * a.fpso_duration, 0.1)


if __name__ == "__main__":
    main()
