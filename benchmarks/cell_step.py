"""CPU per cell-step of the vof2d tank solver, each lever of issue 26 on its own.

The FPSO tank section (46.92 x 32.23 m, 37 % fill) rolled 2 deg at 0.6 rad/s about its bottom
centre, coupling step 0.1 s, on 96 x 68 and 192 x 136 cells; after a 3 s warm-up (numba's
compile) each configuration runs 4 x --duration simulated seconds on 96 x 68 and --duration on
192 x 136, --repeat times interleaved, and the least CPU (time.process_time) is kept (one
configuration's CPU scatters by +-10 % from one measurement to the next on this machine).
Printed per grid and configuration: CPU per
cell-step, pressure iterations per solve, and the roll moment's and sway force's first
harmonics over the record against the baseline's (what the lever moves).

Levers:
  step         the coupling step as one numba call (vof2d.stepping.advance_multigrid: the
               sub-steps, their limits, loads and probes; the default) against the same
               sub-steps driven from Python (Tank.python_loop, the direct solvers' loop, each
               sub-step one fused call): bit-identical;
  tol 1e-6     the pressure solve's relative residual (vof2d.poisson.TANK_TOL) 1e-6 instead of
               1e-7: measured and not taken (a tank settling to rest keeps spurious currents
               three times what tests/test_vof_tank.py allows; vof2d/poisson.py).

    python benchmarks/cell_step.py [--duration 20] [--repeat 5]

Levers of earlier commits are not switches here: run this script on a checkout before them
(the sub-step as one numba call: 5a4e99d; the interface normals kept for the next sweep: this
script as it was at 2f550c1, records/cell_step.txt) and after.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

import vof2d.tank as vt  # noqa: E402
from vof2d import Tank, TankMotion  # noqa: E402

W, AMP, DT = 0.6, np.radians(2.0), 0.1


def roll(t):
    return TankMotion(phi=AMP * np.sin(W * t), phi_dot=AMP * W * np.cos(W * t), phi_ddot=-AMP * W * W * np.sin(W * t))


def measure(cells, tol, fused, duration):
    vt.TANK_TOL = tol
    tank = Tank(46.92, 32.23, 0.37 * 32.23, cells=cells)
    tank.python_loop = not fused
    while tank.t < 3.0 - 1e-9:
        tank.advance(DT, roll(tank.t), roll(tank.t + DT))
    mg = tank._poisson._mg
    s0, i0, n0, c0 = tank.steps, mg.iterations, mg.solves, time.process_time()
    t, m, f = [], [], []
    while tank.t < 3.0 + duration - 1e-9:
        loads = tank.advance(DT, roll(tank.t), roll(tank.t + DT))
        t.append(loads.t)
        m.append(loads.moment)
        f.append(loads.force_x)
    cpu = time.process_time() - c0
    t = np.asarray(t)
    basis = np.stack([np.ones_like(t), np.cos(W * t), np.sin(W * t)], axis=1)
    harm = [np.linalg.lstsq(basis, np.asarray(y), rcond=None)[0] for y in (m, f)]
    return {"cpu_per_cell_step": cpu / ((tank.steps - s0) * cells[0] * cells[1]),
            "iterations": (mg.iterations - i0) / (mg.solves - n0),
            "moment": complex(harm[0][1], -harm[0][2]), "force": complex(harm[1][1], -harm[1][2])}


CONFIGS = (("the step from Python", 1e-7, False), ("the step one numba call (the default)", 1e-7, True),
           ("tol 1e-6 alone (not taken)", 1e-6, True))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=20.0, help="simulated s per measurement on 192 x 136 (4x on 96 x 68)")
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args(argv)
    default_tol = vt.TANK_TOL
    print("\n".join(header("python benchmarks/cell_step.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"the checkout at {commit()}", "printed by: benchmarks/cell_step.py")))
    print(f"FPSO tank section, 37 % fill, roll {np.degrees(AMP):g} deg at {W} rad/s, {4 * a.duration:g} s simulated on "
          f"96 x 68 and {a.duration:g} s on 192 x 136, least CPU of {a.repeat}; the solver's default tol {default_tol:g}")
    for cells, duration in (((96, 68), 4 * a.duration), ((192, 136), a.duration)):
        best = {}
        for _ in range(a.repeat):
            for name, tol, fused in CONFIGS:
                r = measure(cells, tol, fused, duration)
                if name not in best or r["cpu_per_cell_step"] < best[name]["cpu_per_cell_step"]:
                    best[name] = r
        base = best[CONFIGS[0][0]]
        print(f"{cells[0]} x {cells[1]}:")
        for name, _, _ in CONFIGS:
            r = best[name]
            dm = abs(r["moment"]) / abs(base["moment"]) - 1
            df = abs(r["force"]) / abs(base["force"]) - 1
            print(f"  {name:40s} {r['cpu_per_cell_step']:.3e} s per cell-step "
                  f"({r['cpu_per_cell_step'] / base['cpu_per_cell_step'] - 1:+.1%}), {r['iterations']:.2f} iterations "
                  f"a solve; roll moment {abs(r['moment']):.6e} N m ({dm:+.3%}), sway force {abs(r['force']):.6e} N ({df:+.3%})")
    vt.TANK_TOL = default_tol


if __name__ == "__main__":
    main()
