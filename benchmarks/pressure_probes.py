"""What the pressure probes cost per VOF sub-step (vof2d.Tank(pressure_probes=...)).

The FPSO's transverse section at 18 % (46.92 x 32.23 m, 5.80 m of water) on two grids, started
on a sloshing surface and advanced under a steady sway acceleration. Printed per grid: the
sub-step's time without probes (best of 3 runs of 10 s in 0.1 s steps), and the work the probes
add to each sub-step inside the numba step (vof2d.stepping.book_substep with and without them:
the reading, the running peaks and wetness and the two-sample history, timed over 2,000 calls)
with the case's 7 probes and with one at every wall face centre, and its share.

    python benchmarks/pressure_probes.py
"""
from __future__ import annotations

import time

import numpy as np

from vof2d import Tank, TankMotion
from vof2d.pressure import wall_points

B, H, FILL = 46.92, 32.23, 0.18 * 32.23
CASE_PROBES = [[23.46, 0.0], [23.46, 3.0], [23.46, 5.8], [23.46, 11.93], [23.46, 18.05], [23.46, 32.23], [20.0, 32.23]]


def run(cells, probes, seconds=10.0, dt=0.1):
    t = Tank(B, H, FILL, cells, initial_surface=lambda x: 0.5 * np.sin(np.pi * x / B), pressure_probes=probes)
    m = TankMotion(a_origin=(0.05, 0.0))
    t.advance(dt, m)                                  # compile, and the first pressure solve
    steps0, c0 = t.steps, time.process_time()
    for _ in range(int(round(seconds / dt))):
        t.advance(dt, m)
        if len(probes):
            t.take_pressures()
    return t.steps - steps0, time.process_time() - c0


def probe_work(tank, reps=2000):
    """Seconds per sub-step of what the step does for the tank's probes after each sub-step
    (vof2d.stepping.book_substep with them, less without them: the reading, the running peaks
    and wetness, the two-sample history), timed over `reps` calls from Python."""
    from vof2d.stepping import book_substep

    rl, rg = float(tank.liquid.density), float(tank.gas.density)
    px, py = tank.moment_centre
    mid, before = np.zeros(5), np.zeros(3)
    hist, ph, pt = np.zeros((2, 5)), np.zeros((2, len(tank.pressure_probes))), np.zeros(2)
    none = np.zeros((0, 2))

    def book(probes, vals, p_hist):
        book_substep(tank.vof.c, tank.u, tank.v, tank.p, tank._bu, tank._bv, rl, rg, tank.x_f, tank.y_c, tank.x_c,
                     tank.y_f, px, py, tank.dx, tank.dy, tank.height, 0.01, 1.0, mid, 0.0, -9.81, before, hist, 2,
                     probes, tank._probe_i, tank._probe_j, tank._p_peak, tank._p_wet, p_hist, pt, 2, vals)

    cpu = []
    for probes, vals, p_hist in ((tank.pressure_probes, np.zeros(len(tank.pressure_probes)), ph),
                                 (none, np.zeros(0), np.zeros((2, 0)))):
        book(probes, vals, p_hist)                   # compile
        c0 = time.process_time()
        for _ in range(reps):
            book(probes, vals, p_hist)
        cpu.append((time.process_time() - c0) / reps)
    return cpu[0] - cpu[1]


def main():
    print("| grid | sub-steps timed | ms per sub-step, no probes | probes | us per sub-step | share |")
    print("|---|---:|---:|---|---:|---:|")
    for cells in ((48, 34), (96, 68)):
        n, cpu = min((run(cells, []) for _ in range(3)), key=lambda r: r[1] / r[0])
        sub = cpu / n
        walls = wall_points(B, H, *cells)[0]
        for label, probes in (("the case's 7", CASE_PROBES), (f"every wall face ({len(walls)})", walls)):
            t = Tank(B, H, FILL, cells, pressure_probes=probes)
            w = probe_work(t)
            print(f"| {cells[0]} x {cells[1]} | {n} | {1e3 * sub:.3f} | {label} | {1e6 * w:.1f} | {100 * w / sub:.2f} % |")


if __name__ == "__main__":
    main()
