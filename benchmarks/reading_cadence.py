"""How often a regular run's record is read, as a lever of issue 26: the stored runs of the three
`hybrid rao` commands (benchmarks/rao_cli.py) made when a record was read after two windows and
then after every second window, replayed under that rule and under today's (after two windows,
then after every window: hybrid.analysis.settling.READ_EVERY_WINDOWS) by
hybrid.analysis.settling.replay, which is the loop the runs' stop rule takes. The run's dynamics
do not depend on when it is read, so the record up to the earlier end is the run that ends
there, to the bit.

Printed: that the replay under the old rule ends every run where and as it did (its state and
simulated seconds); each run that ends sooner now, with its state and roll before and after; the
CPU per filling before (each run's own) and now (its CPU pro rata of the simulated seconds, which
is what it would have cost where its sub-steps per second stay as over its whole record).

    python benchmarks/reading_cadence.py [--runs DIR ...] [--made DIR ...]

DIR: run folders of `hybrid rao` (default results/fpso/rao_time_vof_fill{18,37,56}_h90/runs);
only runs whose provenance predates today's rule (their solver version without "regular_reading")
are replayed: a run read every window has no record past its end to replay the old rule on.
--made: folders of the same runs made by today's rule (benchmarks/rao_cli.py after the change):
each is compared with its replay (where it ended, its state, its answer to the bit).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

from hybrid.analysis import settling  # noqa: E402
from hybrid.input.case import load_case  # noqa: E402
from hybrid.model.setup import Setup  # noqa: E402
from hybrid.timedomain.runs import duration_limits  # noqa: E402

ROOT = Path(__file__).parents[1]
CASE = ROOT / "cases" / "fpso.toml"
DEFAULT = [ROOT / "results" / "fpso" / f"rao_time_vof_fill{f}_h90" / "runs" for f in (18, 37, 56)]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", nargs="+", type=Path, default=DEFAULT)
    p.add_argument("--made", nargs="*", type=Path, default=[])
    a = p.parse_args(argv)
    case = load_case(CASE)
    P = case.simulation.fit_periods
    setups = {}
    print("\n".join(header("python benchmarks/reading_cadence.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           commit(), "printed by: benchmarks/reading_cadence.py")))
    print(f"each run replayed from its record: read after {settling.FIRST_READ_WINDOWS} windows of {P} periods, then "
          f"after every second window (before) or every {settling.READ_EVERY_WINDOWS} (now); roll in deg/m")
    cpu = defaultdict(lambda: [0.0, 0.0, 0, 0])
    made = {}
    for folder in a.made:
        for js in folder.glob("*.json"):
            m = json.loads(js.read_text())
            if "regular_reading" in m["provenance"]["solver"]:
                made[(m["spec"]["fill"], round(m["omega_rad_s"], 6))] = m
    checked = [0, 0]
    for folder in a.runs:
        for js in sorted(folder.glob("*.json")):
            d = json.loads(js.read_text())
            if "regular_reading" in d["provenance"]["solver"] or d["spec"]["start"] != "periodic":
                continue
            fill, w = d["spec"]["fill"], d["omega_rad_s"]
            if fill not in setups:
                setups[fill] = Setup.build(case, fill=fill, model="vof", progress=False)
            limit, cap = duration_limits(setups[fill], w, d["heading_deg"], "periodic", d["spec"]["max_duration"])
            with h5py.File(js.with_suffix(".h5"), "r") as f:
                t, x = f["time"][:], f["x"][:]
            window = P * 2 * math.pi / w
            first = min(settling.FIRST_READ_WINDOWS * window, cap)
            t0, r0 = settling.replay(t, x, w, d["amplitude_m"], P, first, 2 * window, limit, cap)
            t1, r1 = settling.replay(t, x, w, d["amplitude_m"], P, first, settling.READ_EVERY_WINDOWS * window, limit,
                                     cap)
            same = abs(t0 - d["duration_s"]) < 1e-6 * (t[1] - t[0]) + 1e-9 and r0.state == d["state"]
            c = cpu[fill]
            c[0] += d["cpu_time_s"]
            c[1] += d["cpu_time_s"] * t1 / d["duration_s"]
            c[2] += 1
            c[3] += same
            a0, a1 = (math.degrees(abs(r.x[3])) / d["amplitude_m"] for r in (r0, r1))
            m = made.get((fill, round(w, 6)))
            if m is not None:
                x = (np.array(m["rao_real"]) + 1j * np.array(m["rao_imag"])) * d["amplitude_m"]
                checked[0] += 1
                checked[1] += abs(m["duration_s"] - t1) < 1e-6 and m["state"] == r1.state and np.array_equal(x, r1.x)
            if t1 < t0 or not same:
                print(f"  {100 * fill:.0f} %, {w:.2f} rad/s: before {t0:6.1f} s {r0.state:8s} {a0:.4f}"
                      f" | now {t1:6.1f} s {r1.state:8s} {a1:.4f} ({100 * (a1 - a0) / a0:+.2f} %)"
                      + ("" if same else f"  (the run itself: {d['duration_s']:.1f} s {d['state']}: NOT reproduced)"))
    total = [0.0, 0.0]
    for fill, (before, now, n, same) in sorted(cpu.items()):
        print(f"{100 * fill:.0f} %: {n} runs ({same} ended by the replay where and as they did), CPU {before:.0f} s "
              f"before, {now:.0f} s now ({100 * (now - before) / before:+.1f} %)")
        total[0] += before
        total[1] += now
    if not cpu:
        print("no run made when a record was read every second window in " + ", ".join(map(str, a.runs))
              + " (a run made by today's rule has no record past its end to replay the old rule on)")
    if total[0]:
        print(f"all: CPU {total[0]:.0f} s before, {total[1]:.0f} s now ({100 * (total[1] - total[0]) / total[0]:+.1f} %)")
    if a.made:
        print(f"made by today's rule: {checked[0]} of the replayed runs found, {checked[1]} of them ended where, as and "
              "with the answer (to the bit) their replay says")


if __name__ == "__main__":
    main()
