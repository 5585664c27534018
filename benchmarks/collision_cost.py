"""Cost of one collision test (seed 000, S1-V7, 3 s from first contact): DOPRI5 steps and wall
time with the mass-spring tanks, and with the VOF sections at their case grid.

Run: .venv/bin/python benchmarks/collision_cost.py [--duration S]
"""
import argparse
import time

from hybrid.collision import load_collision_case, run_collision
from hybrid.collision.run import CollisionSystem

CASE = "cases/tabri_collision.toml"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=3.0)
    a = ap.parse_args()
    case = load_collision_case(CASE)
    test = case.test("S1-V7")
    for model in ("rigid", "linear", "vof"):
        calls = [0]
        rhs = CollisionSystem.rhs

        def counted(self, t, y):
            calls[0] += 1
            return rhs(self, t, y)
        CollisionSystem.rhs = counted
        t0 = time.perf_counter()
        res = run_collision(case, test, model, duration=a.duration)
        wall = time.perf_counter() - t0
        CollisionSystem.rhs = rhs
        extra = ""
        if model == "vof":
            nx, ny = case.sloshing.vof_cells
            extra = f", two {nx} x {ny} sections, coupling step {case.sloshing.vof_step:g} s"
        print(f"{model:6s}: {len(res.t) - 1} accepted steps, {calls[0]} right-hand sides, {wall:.1f} s wall for "
              f"{a.duration:g} s simulated ({wall / a.duration:.2f} s per simulated second){extra}")


if __name__ == "__main__":
    main()
