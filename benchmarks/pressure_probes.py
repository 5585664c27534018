"""What the pressure probes cost per VOF sub-step (vof2d.Tank(pressure_probes=...)).

The FPSO's transverse section at 18 % (46.92 x 32.23 m, 5.80 m of water) on two grids, started
on a sloshing surface and advanced 1 s of 0.1 s steps under a steady sway acceleration; the same
run without probes, with the case's 7 probes and with a probe at every wall face centre. Printed:
sub-steps, milliseconds per sub-step, and the probes' share; then the cost of one probe reading.

    python benchmarks/pressure_probes.py
"""
from __future__ import annotations

import time

import numpy as np

from vof2d import Tank, TankMotion
from vof2d.pressure import wall_points

B, H, FILL = 46.92, 32.23, 0.18 * 32.23
CASE_PROBES = [[23.46, 0.0], [23.46, 3.0], [23.46, 5.8], [23.46, 11.93], [23.46, 18.05], [23.46, 32.23], [20.0, 32.23]]


def run(cells, probes, seconds=1.0, dt=0.1):
    t = Tank(B, H, FILL, cells, initial_surface=lambda x: 0.5 * np.sin(np.pi * x / B), pressure_probes=probes)
    m = TankMotion(a_origin=(0.05, 0.0))
    t.advance(dt, m)                                  # compile, and the first pressure solve
    steps0, c0 = t.steps, time.process_time()
    for _ in range(int(round(seconds / dt))):
        t.advance(dt, m)
        if len(probes):
            t.take_pressures()
    return t.steps - steps0, time.process_time() - c0


def main():
    print("| grid | probes | sub-steps | ms per sub-step | probes' share |")
    print("|---|---:|---:|---:|---:|")
    for cells in ((48, 34), (96, 68)):
        walls = wall_points(B, H, *cells)[0]
        base = None
        for label, probes in (("none", []), ("case (7)", CASE_PROBES), (f"walls ({len(walls)})", walls)):
            best = min((run(cells, probes) for _ in range(3)), key=lambda r: r[1] / r[0])
            ms = 1e3 * best[1] / best[0]
            base = ms if base is None else base
            share = "" if label == "none" else f"{100 * (ms - base) / base:+.1f} %"
            print(f"| {cells[0]} x {cells[1]} | {label} | {best[0]} | {ms:.3f} | {share} |")
    t = Tank(B, H, FILL, (96, 68), pressure_probes=CASE_PROBES)
    pts = np.array(CASE_PROBES * 100, float)
    t.pressure_at(pts)
    c0 = time.perf_counter()
    for _ in range(200):
        t.pressure_at(pts)
    per = (time.perf_counter() - c0) / 200
    print(f"\none reading of {len(pts)} probes: {1e6 * per:.1f} us, {1e9 * per / len(pts):.0f} ns a probe "
          f"(with the call's overhead: {1e6 * per / len(pts):.2f} us)")


if __name__ == "__main__":
    main()
