"""Throughput of the vof2d tank solver: cell-steps per second and wall seconds per simulated second.

Run: .venv/bin/python benchmarks/vof_throughput.py [--duration S] [--fpso-duration S]
     .venv/bin/python benchmarks/vof_throughput.py --vs-interfoam [--duration S]
Cases (issue 3): the 1.0 x 0.7 m tank, 100 x 70 cells, water 0.35 m, sway 5 mm at 0.95 w1;
the FPSO tank section 46.92 x 32.23 m, 37 % fill, 190 x 130 cells, roll 2 deg at 0.6 rad/s about
the tank bottom centre. Reference: OpenFOAM interFoam on this machine, 4e-6 s per cell-step.

--vs-interfoam: the sway tank as a user runs it, whole commands one after the other: interFoam
through ../shared/tools/openfoam-sway/run.sh (one core; it installs Debian's openfoam package if
missing) and `hybrid tank cases/tank_sway.toml` (start-up, numba's cache and output included),
both for --duration simulated seconds; prints both wall times and their ratio.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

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


ROOT = Path(__file__).parents[1]
INTERFOAM = ROOT.parent / "shared" / "tools" / "openfoam-sway" / "run.sh"


def vs_interfoam(duration):
    """Wall time of interFoam and of `hybrid tank` on the sway tank, whole commands; returns the ratio."""
    if not INTERFOAM.exists():
        sys.exit(f"{INTERFOAM} not found: the interFoam side-by-side needs ../shared/tools/openfoam-sway")
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        foam = subprocess.run(["bash", str(INTERFOAM), "-t", f"{duration:g}", "-d", str(Path(tmp) / "foam")],
                              capture_output=True, text=True)
        foam_wall = time.perf_counter() - t0
        if foam.returncode:
            sys.exit(f"interFoam failed ({foam.returncode}): {foam.stderr.strip().splitlines()[-1:]}")
        line = re.search(r"interFoam cells=(\d+) steps=(\d+) sim_s=(\S+) wall_s=(\S+) s_per_cell_step=(\S+)",
                         foam.stdout + foam.stderr)
        case = Path(tmp) / "tank_sway.toml"
        text = (ROOT / "cases" / "tank_sway.toml").read_text()
        case.write_text(re.sub(r"(?m)^duration = \S+", f"duration = {duration:g}", text))
        hybrid = Path(sys.executable).with_name("hybrid")
        t0 = time.perf_counter()
        ours = subprocess.run([str(hybrid), "tank", str(case), "--out", str(Path(tmp) / "tank.h5"), "--quiet"],
                              capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
        ours_wall = time.perf_counter() - t0
        if ours.returncode:
            sys.exit(f"hybrid tank failed: {ours.stderr.strip().splitlines()[-1:]}")
    print(f"sway tank 1.0 x 0.7 m, 100 x 70 cells, {duration:g} s simulated, whole commands, one after the other:")
    if line:
        cells, steps, _, solver_wall, per = line.groups()
        print(f"  interFoam (run.sh): {foam_wall:.1f} s wall ({solver_wall} s in interFoam itself, {steps} steps, "
              f"{float(per):.2e} s per cell-step)")
    else:
        print(f"  interFoam (run.sh): {foam_wall:.1f} s wall")
    print(f"  hybrid tank:        {ours_wall:.1f} s wall")
    print(f"  ratio: hybrid tank {foam_wall / ours_wall:.1f}x faster than interFoam")
    return foam_wall / ours_wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=20.0, help="simulated seconds, small tank")
    ap.add_argument("--fpso-duration", type=float, default=20.0, help="simulated seconds, FPSO section")
    ap.add_argument("--vs-interfoam", action="store_true",
                    help="only the sway tank, interFoam and `hybrid tank` as whole commands, and their ratio")
    a = ap.parse_args()
    if a.vs_interfoam:
        sys.path.insert(0, str(Path(__file__).parent))
        from record import commit, header

        print("\n".join(header(f"python benchmarks/vof_throughput.py --vs-interfoam --duration {a.duration:g}",
                               f"the checkout at {commit()}", "printed by: benchmarks/vof_throughput.py")))
        vs_interfoam(a.duration)
        return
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
