"""A single `hybrid run` with two VOF sections, as a user types it, with its sections advanced
side by side (HYBRID_TANK_THREADS=2: one thread a section, as the default on 2 cores) and one after
the other (HYBRID_TANK_THREADS=1), one command after the other on an otherwise idle machine; prints both wall times,
their CPU and the ratio (issue 26: a single run uses the cores that are free).

    python benchmarks/tank_threads.py [--omega 0.6] [--fill 0.18] [--max-duration 200] [--repeat 3]

The pairs are repeated (--repeat) and each printed: on 2 cores one pair's ratio moves by 10 % or
more from one pair to the next.
"""
from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

ROOT = Path(__file__).parents[1]


def timed(cmd, env):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--omega", default="0.6")
    p.add_argument("--fill", default="0.18")
    p.add_argument("--max-duration", default="200")
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args(argv)
    hybrid = str(Path(sys.executable).with_name("hybrid"))
    with tempfile.TemporaryDirectory() as tmp:
        base = [hybrid, "run", str(ROOT / "cases" / "fpso.toml"), "--omega", a.omega, "--fill", a.fill, "--tank", "vof",
                "--max-duration", a.max_duration, "--quiet"]
        # numba's cache warm before either is timed
        subprocess.run(base + ["--max-duration", "1", "--out", f"{tmp}/warm.h5"], check=True, stdout=subprocess.DEVNULL)
        pairs = []
        for k in range(a.repeat):
            rows = {}
            for name, threads in (("side by side (2 threads)", "2"), ("one after the other", "1")):
                env = dict(os.environ)
                env.pop("HYBRID_TANK_THREADS", None)
                env["HYBRID_TANK_THREADS"] = threads
                rows[name] = timed(base + ["--out", f"{tmp}/{k}_{threads}.h5"], env)
            pairs.append(rows)
    print("\n".join(header("python benchmarks/tank_threads.py " + " ".join(argv or sys.argv[1:]), commit(),
                           "printed by: benchmarks/tank_threads.py")))
    print(f"hybrid run cases/fpso.toml --omega {a.omega} --fill {a.fill} --tank vof --max-duration {a.max_duration} "
          f"(the case's 96 x 68 sections, two tanks):")
    ratios = []
    for k, rows in enumerate(pairs):
        for name, (wall, cpu) in rows.items():
            print(f"  pair {k + 1}: {name:24s} {wall:7.1f} s wall, {cpu:7.1f} s CPU")
        ratios.append(rows["one after the other"][0] / rows["side by side (2 threads)"][0])
        print(f"  pair {k + 1}: side by side is {ratios[-1]:.2f} times as fast in wall time")
    print(f"side by side over {len(ratios)} pairs: {sum(ratios) / len(ratios):.2f} times as fast on average "
          f"({min(ratios):.2f} to {max(ratios):.2f})")

if __name__ == "__main__":
    main()
