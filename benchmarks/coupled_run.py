"""Wall time of coupled FPSO runs in beam seas, per tank model, and where a step's time goes.

    python benchmarks/coupled_run.py [--fill 0.18] [--omega 0.4] [--amplitude 0.1] [--cells 48 34]
                                     [--periods 30]

Uses the case's BEM database (cases/fpso.bem.h5, made by `hybrid bem cases/fpso.toml`). Prints,
for the tank models none, linear and vof: the coupling step, steps, wall time, seconds per
simulated second, and the roll amplitude (deg/m) over the last 5 periods; for vof, the share of
the tank's own advance() in the wall time.
"""
from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from hybrid.analysis.rao import window_fits
from hybrid.input.case import load_case
from hybrid.model.setup import Setup
from hybrid.model.waves import RegularWave
from hybrid.timedomain.coupled import CoupledRun
from hybrid.timedomain.simulation import run_for

ROOT = Path(__file__).parents[1]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--case", default=str(ROOT / "cases" / "fpso.toml"))
    p.add_argument("--fill", type=float, default=0.18)
    p.add_argument("--omega", type=float, default=0.4)
    p.add_argument("--amplitude", type=float, default=0.1)
    p.add_argument("--cells", type=int, nargs=2, default=(48, 34))
    p.add_argument("--periods", type=float, default=30.0, help="roll periods (12.6 s) to simulate")
    p.add_argument("--tank-damping", type=float, default=0.0, help="of the linear tanks (the VOF has ~0)")
    args = p.parse_args()
    case = load_case(args.case)
    w = args.omega
    duration = max(args.periods * 2 * math.pi / 0.5, 30 * 2 * math.pi / w)
    print(f"FPSO beam seas, fill {100 * args.fill:.0f} %, omega {w} rad/s, amplitude {args.amplitude} m, "
          f"{duration:.0f} s simulated; VOF {args.cells[0]} x {args.cells[1]} cells per tank section")
    print(f"{'model':8s} {'dt (s)':>7s} {'steps':>6s} {'wall (s)':>9s} {'s/sim-s':>8s} {'roll (deg/m)':>13s} {'tank share':>10s}")
    for model in ("none", "linear", "vof"):
        setup = Setup.build(case, fill=args.fill, model=model, tank_damping_ratio=args.tank_damping,
                            vof_cells=tuple(args.cells))
        dt = setup.time_step(w)
        wave = RegularWave(args.amplitude, w, 90.0, 3 * 2 * math.pi / w).bind(setup.ship.database)
        tanks = setup.tanks()
        spent = [0.0]
        for tk in tanks:                       # time the tanks' own work
            inner = tk.advance

            def timed(dt_, s0, s1, inner=inner):
                t0 = time.perf_counter()
                out = inner(dt_, s0, s1)
                spent[0] += time.perf_counter() - t0
                return out
            tk.advance = timed
        run = CoupledRun(setup.ship, tanks, wave, dt)
        t0 = time.perf_counter()
        h, _ = run_for(run, duration)
        wall = time.perf_counter() - t0
        roll = math.degrees(abs(window_fits(h["time"], h["x"], w, 5)[0][3])) / args.amplitude
        share = f"{100 * spent[0] / wall:.0f} %" if tanks else "-"
        print(f"{model:8s} {dt:7.4f} {len(h['time']) - 1:6d} {wall:9.1f} {wall / duration:8.3f} {roll:13.4f} {share:>10s}",
              flush=True)


if __name__ == "__main__":
    main()
