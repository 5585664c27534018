"""One regular run's record window by window: each back-to-back window of the case's fit periods
(hybrid.analysis.settling.windows, ending at the record's end) with the forced harmonic's
amplitude of sway (m/m), roll and yaw (deg/m), and of each tank section's wall elevations
(m per m of wave: the probes the run file keeps), then the run's reading at a few times of
its record (hybrid.analysis.settling.read), to see what a run that did not settle was doing.

    python benchmarks/run_windows.py RUN.h5 [--at 300 450 600 ...]
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).parent))
from record import commit, header  # noqa: E402

from hybrid.analysis import settling  # noqa: E402

PERIODS = 5          # the FPSO case's fit_periods


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", type=Path)
    p.add_argument("--at", nargs="*", type=float, default=[])
    a = p.parse_args(argv)
    with h5py.File(a.run, "r") as f:
        t, x, probes = f["time"][:], f["x"][:], f["probes"][:]
        names = [n.decode() for n in f["probe"][:]]
        w, amp = float(f.attrs["input_omega_rad_s"]), float(f.attrs["input_amplitude_m"])
        fill = float(f.attrs["input_fill"])
    print("\n".join(header("python benchmarks/run_windows.py " + " ".join(argv if argv is not None else sys.argv[1:]),
                           commit(), "printed by: benchmarks/run_windows.py")))
    print(f"{a.run.name}: fill {100 * fill:.0f} %, {w:g} rad/s, {t[-1]:.1f} s; windows of {PERIODS} periods "
          f"({PERIODS * 2 * math.pi / w:.1f} s)")
    c, X = settling.windows(t, x, w, PERIODS)
    _, E = settling.windows(t, probes, w, PERIODS)
    print(" centre s | sway m/m | roll deg/m | yaw deg/m | " + " | ".join(names) + " (m/m)")
    for ci, xi, ei in zip(c, X, E):
        print(f"  {ci:7.1f} | {abs(xi[1]) / amp:8.4f} | {math.degrees(abs(xi[3])) / amp:10.4f} | "
              f"{math.degrees(abs(xi[5])) / amp:9.4f} | " + " | ".join(f"{abs(e) / amp:.3f}" for e in ei))
    for end in a.at:
        keep = t <= end + 1e-9
        r = settling.read(t[keep], x[keep], w, amp, PERIODS)
        print(f"read to {end:6.0f} s: {r.summary(3, amp)}; yaw {math.degrees(abs(r.x[5])) / amp:.4f} deg/m")


if __name__ == "__main__":
    main()
