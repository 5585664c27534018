"""The tank's pressure solve on stored systems: iterations and CPU per solve of multigrid-CG
variants, on the same right-hand sides and starts.

The FPSO tank section (46.92 x 32.23 m) at 18 and 37 % fill, rolled 4 deg at 0.6 rad/s about its
bottom centre on 96 x 68 cells, runs 20 s; of the sub-steps of the next 20 s, 40 evenly spaced
pressure systems (face coefficients, right-hand side, the last pressure as the start, the cell
densities before and after the sub-step's advection, G) are kept. Each variant then solves all
40 to the tank's tolerance (vof2d.poisson.TANK_TOL) inside one numba loop; the variants take
turns --repeat times and each pass's CPU is divided by the first variant's in the same turn
(the machine's speed moves by 10-25 % within minutes: the median of these paired ratios is
what is printed, with the least CPU per solve).

Variants:
  coarsest 3 x 3      the V-cycle down to 3 x 3 cells, solved by a dense inverse (before);
  coarsest 12 x 9     the default: the V-cycle stops at 12 x 9 (at most 120 cells), solved by
                      banded Cholesky (the levels below cost more in overhead than they solve);
  coarsest 24 x 17    stopping one level higher: fewer iterations, but its factor costs more;
  two-grid            the V-cycle's second level (48 x 34) solved exactly: the fewest iterations
                      any cycle on these aggregates can give (a K-cycle, which iterates on the
                      coarse levels, comes at best this close), at a cost no cycle would pay;
  over-correction 2.0 the coarse corrections scaled by 2.0 instead of 1.9: measured, not taken
                      (a few per cent fewer iterations; at 2 the two-grid correction no longer
                      contracts every error, which CG on a preconditioner that must stay positive
                      definite should not lean on);
  pressure kept       the default solver started from the last reduced pressure moved by
                      -(rho_new - rho_old) G.x in every cell (the pressure itself kept where
                      the advection changed a cell's density): measured, not taken (fewer
                      iterations, but the solve then stops before the error that does not show
                      in the residual is gone: tests/test_pressure_probes.py's wall-pressure
                      balance is off by 0.59 % instead of 0.09 %).

    python benchmarks/pressure_solve.py [--repeat 40]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

from vof2d import Tank, TankMotion, substep  # noqa: E402
from vof2d.multigrid import AggregationMultigrid, mg_solve  # noqa: E402
from vof2d.poisson import TANK_TOL  # noqa: E402

W, AMP, DT, CELLS, KEEP = 0.6, np.radians(4.0), 0.1, (96, 68), 40


def roll(t):
    return TankMotion(phi=AMP * np.sin(W * t), phi_dot=AMP * W * np.cos(W * t), phi_ddot=-AMP * W * W * np.sin(W * t))


class Recording(Tank):
    """A tank whose sub-steps keep their pressure systems (its stages called one by one)."""

    recording = False

    def _substep(self, h, motion, gx=None, gy=None):
        vof, mg = self.vof, self._poisson._mg
        substep.predict(*self._stage_args(h, motion, gx, gy))
        vof.advected()
        if self.recording:
            self.systems.append((self._cu.copy(), self._cv.copy(), self._rhs.copy(), self.p.copy(),
                                 self._rho_old.copy(), self.density().copy(), gx, gy))
        p = mg.solve(self._cu, self._cv, self._rhs, self.p)
        substep.finish(self._us, self._vs, p, self._cu, self._cv, h, self.dx, self.dy, self.u, self.v)
        vof.normals_at = vof.steps
        self.p = p


def systems(fill):
    tank = Recording(46.92, 32.23, fill * 32.23, cells=CELLS)
    tank.python_loop, tank.systems = True, []
    while tank.t < 20.0 - 1e-9:
        tank.advance(DT, roll(tank.t), roll(tank.t + DT))
    tank.recording = True
    while tank.t < 40.0 - 1e-9:
        tank.advance(DT, roll(tank.t), roll(tank.t + DT))
    kept = tank.systems[::max(1, len(tank.systems) // KEEP)][:KEEP]
    cu, cv, rhs, last, rho_old, rho_new = (np.array([s[k] for s in kept]) for k in range(6))
    g = np.array([s[6:] for s in kept])
    x, y = np.meshgrid(tank.x_c, tank.y_c, indexing="ij")
    kept_pressure = last - (rho_new - rho_old) * (g[:, 0, None, None] * x + g[:, 1, None, None] * y)
    return cu, cv, rhs, last, kept_pressure, len(tank.systems)


@njit(nogil=True)
def solve_all(cu, cv, rhs, start, bx0, by0, bx, by, S, F2, E2, R2, rows, bxc, byc, n1c, r, z, b, x0, tol, max_iter,
              sweeps, over, accept):
    total = 0
    for s in range(cu.shape[0]):
        _, it, _ = mg_solve(cu[s], cv[s], rhs[s], start[s], bx0, by0, bx, by, S, F2, E2, R2, rows, bxc, byc, n1c, r, z,
                            b, x0, tol, max_iter, sweeps, over, accept)
        total += it if it >= 0 else 10**6
    return total


VARIANTS = (("coarsest 3 x 3 (before)", 16, False, 1.9), ("coarsest 12 x 9 (the default)", 120, False, 1.9),
            ("coarsest 24 x 17", 500, False, 1.9), ("two-grid, 48 x 34 exact", 2000, False, 1.9),
            ("over-correction 2.0 (not taken)", 120, False, 2.0), ("pressure kept (not taken)", 120, True, 1.9))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=40)
    a = p.parse_args(argv)
    print("\n".join(header("python benchmarks/pressure_solve.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"the checkout at {commit()}", "printed by: benchmarks/pressure_solve.py")))
    print(f"FPSO tank section on {CELLS[0]} x {CELLS[1]} cells rolled {np.degrees(AMP):g} deg at {W} rad/s: {KEEP} "
          f"pressure systems of the sub-steps between 20 and 40 s, solved to {TANK_TOL:g}; {a.repeat} turns, CPU "
          f"per solve against the first variant's in the same turn (median of the paired ratios)")
    for fill in (0.18, 0.37):
        cu, cv, rhs, last, kept, n = systems(fill)
        solvers = {name: AggregationMultigrid(*CELLS, tol=TANK_TOL, coarsest=co, over=over)
                   for name, co, _, over in VARIANTS}
        starts = {name: kept if shifted else last for name, _, shifted, _ in VARIANTS}
        cpu = {name: [] for name, *_ in VARIANTS}
        iterations = {}
        for name, *_ in VARIANTS:              # compile, and count the iterations once
            iterations[name] = solve_all(cu, cv, rhs, starts[name], *solvers[name].kernel_args()) / len(rhs)
        for turn in range(a.repeat):
            order = VARIANTS if turn % 2 == 0 else VARIANTS[::-1]
            for name, *_ in order:
                c0 = time.process_time()
                solve_all(cu, cv, rhs, starts[name], *solvers[name].kernel_args())
                cpu[name].append((time.process_time() - c0) / len(rhs))
        base = np.array(cpu[VARIANTS[0][0]])
        print(f"{fill:.0%} fill ({n} sub-steps in the 20 s):")
        for name, *_ in VARIANTS:
            shapes = solvers[name].shapes
            ratio = np.median(np.array(cpu[name]) / base) - 1
            print(f"  {name:32s} {iterations[name]:.3f} iterations a solve, least {1e6 * min(cpu[name]):6.1f} us "
                  f"CPU a solve, {ratio:+.1%} against the first; coarsest {shapes[-1][0]} x {shapes[-1][1]}, "
                  f"{len(shapes)} levels")


if __name__ == "__main__":
    main()
