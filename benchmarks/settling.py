"""When does a regular-wave VOF run have its answer (issue 26)? The four 18 % runs that never
settled in 1,500 s by the window-to-window rule (0.42, 0.45, 0.54 and 0.57 rad/s, 96 x 68, started
on the frequency-domain solution) are carried to 3,000 s without stopping, and each way of reading
a run is applied to the record as it stood at every time a run could have stopped:

  windows: today's rule before issue 26 (two 5-period windows agree within 1 %, else go on);
  state:   hybrid.analysis.settling.read and stop_at, the rule `hybrid rao` now uses (the forced harmonic fitted
           with the record's free sloshing modes, its uncertainty from the fits' scatter, and the
           run's state: settled, beating about a stable mean, or still growing).

    python benchmarks/settling.py [--jobs 2] [--duration 3000] [--out results/settling] [--omegas W ...]

--omegas: other 18 % runs than the four (say 0.48 rad/s, the run the three rao commands spend
the most on since the sixteenth session).

The 3,000 s records are stored (OUT/*.h5) and reused while the VOF solver's version they were
made by is this checkout's (hybrid.studies.provenance: PART_VERSIONS["vof"]); printed per run: the state each rule gives,
where it stops (simulated s), the roll there (deg/m) and its distance from the 3,000 s answer, and
the CPU the run took to get there (the CPU of the full record pro rata).
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

ROOT = Path(__file__).parents[1]
CASE = ROOT / "cases" / "fpso.toml"
FILL, CELLS = 0.18, (96, 68)
OMEGAS = (0.42, 0.45, 0.54, 0.57)


def record_path(out, omega, duration):
    return Path(out) / f"vof_fill18_c96x68_speriodic_w{omega:.4f}_t{duration:g}.h5"


def carry(args):
    """One run carried to `duration` without a stopping rule (tol 0); returns (omega, CPU s)."""
    omega, duration, out = args
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.studies.provenance import version_of
    from hybrid.timedomain.runs import run_regular

    path = record_path(out, omega, duration)
    solver = version_of(("vof",))                 # a run without a stopping rule: the VOF solver's alone
    if path.exists():
        with h5py.File(path, "r") as f:
            if f.attrs.get("complete", False) and f.attrs.get("solver") == solver:
                return omega, float(f.attrs.get("cpu_s", math.nan))
        path.unlink()                             # another solver's record, or unfinished: made again
    setup = Setup.build(load_case(CASE), fill=FILL, model="vof", vof_cells=CELLS)
    t0 = time.process_time()
    run_regular(setup, omega, path=path, tol=0.0, max_duration=duration, start="periodic")
    cpu = time.process_time() - t0
    with h5py.File(path, "a") as f:
        f.attrs["cpu_s"] = cpu
        f.attrs["solver"] = solver
    return omega, cpu


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--duration", type=float, default=3000.0)
    p.add_argument("--out", default=str(ROOT / "results" / "settling"))
    p.add_argument("--record-only", action="store_true", help="carry the runs, analyse nothing")
    p.add_argument("--omegas", nargs="+", type=float, default=list(OMEGAS))
    a = p.parse_args(argv)
    Path(a.out).mkdir(parents=True, exist_ok=True)
    todo = [(w, a.duration, a.out) for w in a.omegas]
    with ProcessPoolExecutor(a.jobs) as ex:
        cpu = dict(ex.map(carry, todo))
    if a.record_only:
        return
    from settling_report import detail, report

    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.timedomain.runs import duration_limits

    setup = Setup.build(load_case(CASE), fill=FILL, model="vof", vof_cells=CELLS)
    limits = {w: duration_limits(setup, w, 90.0, "periodic")[0] for w in a.omegas}
    print("\n".join(header("python benchmarks/settling.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           f"the checkout at {commit()}", "printed by: benchmarks/settling.py")))
    print(f"18 %, 96 x 68, started on the frequency-domain solution; before: the window rule, at most 1,500 s; "
          f"after: hybrid.analysis.settling, limits {', '.join(f'{w:g}: {v:.0f} s' for w, v in limits.items())} "
          f"(a beating run later if its beat needs it, at most 1,500 s); CPU pro rata of the {a.duration:.0f} s record's")
    report(a.out, a.duration, cpu, limits)
    print()
    detail(a.out, a.duration)


if __name__ == "__main__":
    main()
