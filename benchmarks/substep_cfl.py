"""The CFL number of the VOF sub-step as a lever of issue 26: how many sub-steps a simulated
second takes, and how far the section's loads move, at CFL 0.2 to 0.5 (0.4 is vof2d.Tank's
default; 0.5 is the bound of the VOF sweeps and interFoam's usual maxCo).

The FPSO tank section (46.92 x 32.23 m) at 18 % and 37 % fill, rolled 2 deg at 0.6 rad/s about
its bottom centre, coupling step 0.1 s, 96 x 68 cells, --duration simulated seconds after a 3 s
start; printed per CFL: the sub-steps, the CPU (time.process_time), the first harmonics of the
roll moment and the sway force over the record and their change against CFL 0.4. The sub-step
is the CFL's share of a cell over the fastest face velocity (the gas's included), so the time
error of the first-order split moves with it: the spread over the CFL numbers is that error.

    python benchmarks/substep_cfl.py [--duration 60] [--cfl 0.2 0.3 0.4 0.5]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from cell_step import DT, W, roll  # noqa: E402  (the same forced roll as the cell-step benchmark)
from record import commit, header  # noqa: E402

from vof2d import Tank  # noqa: E402
from vof2d.checks import harmonic_fit  # noqa: E402

START = 3.0


def measure(fill, cfl, duration):
    tank = Tank(46.92, 32.23, fill * 32.23, cells=(96, 68), cfl=cfl)
    while tank.t < START - 1e-9:
        tank.advance(DT, roll(tank.t), roll(tank.t + DT))
    s0, c0 = tank.steps, time.process_time()
    t, m, f = [], [], []
    while tank.t < START + duration - 1e-9:
        loads = tank.advance(DT, roll(tank.t), roll(tank.t + DT))
        t.append(loads.t)
        m.append(loads.moment)
        f.append(loads.force_x)
    t = np.array(t)
    return (tank.steps - s0, time.process_time() - c0, abs(harmonic_fit(t, np.array(m), W, constant=True)),
            abs(harmonic_fit(t, np.array(f), W, constant=True)))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--cfl", type=float, nargs="+", default=[0.2, 0.3, 0.4, 0.5])
    a = p.parse_args(argv)
    print("\n".join(header("python benchmarks/substep_cfl.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"the checkout at {commit()}", "printed by: benchmarks/substep_cfl.py")))
    print(f"FPSO tank section, roll 2 deg at 0.6 rad/s, 96 x 68, {a.duration:g} s simulated after {START:g} s; "
          "changes against CFL 0.4")
    measure(0.18, 0.4, 1.0)                       # numba's compile outside the figures
    for fill in (0.18, 0.37):
        rows = {c: measure(fill, c, a.duration) for c in a.cfl}
        ref = rows.get(0.4)
        for c, (n, cpu, m, f) in rows.items():
            rel = (lambda x, i: f"{100 * (x / ref[i] - 1):+.2f} %") if ref else (lambda x, i: "")
            print(f"  {100 * fill:.0f} %, CFL {c:.1f}: {n / a.duration:6.1f} sub-steps per simulated s "
                  f"({rel(n, 0) if ref else ''}), {cpu:5.2f} s CPU; roll moment {m:.5e} N m/m ({rel(m, 2)}), "
                  f"sway force {f:.5e} N/m ({rel(f, 3)})", flush=True)


if __name__ == "__main__":
    main()
