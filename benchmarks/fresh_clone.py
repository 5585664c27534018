"""The README's main job on a fresh clone, timed line by line (issue 24: what a newcomer sees).

    python benchmarks/fresh_clone.py [--record benchmarks/records/fresh_clone_main_job.txt] [--figures DIR]

Clones this checkout's HEAD into a temporary folder, runs the README's line there as typed

    python3 -m venv .venv && .venv/bin/pip install -e . && .venv/bin/hybrid compare cases/fpso.toml --quick --jobs 2

and prints every line it writes with the seconds since the start (pip's per-package lines and the
progress bars' intermediate states left out), then the parts: the install, the BEM, the frequency
domain, the time-domain runs, and the whole. --record also writes that to a file, headed by the
commit, the command and the machine, which docs/quotes.toml may quote from.
"""
from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from record import commit, header, machine

ROOT = Path(__file__).parents[1]
LINE = ("python3 -m venv .venv && .venv/bin/pip install -e . && "
        ".venv/bin/hybrid compare cases/fpso.toml --quick --jobs 2")
NOISE = re.compile(r"^\s*(Processing|Requirement|Collecting|Downloading|Obtaining|Looking in|WARNING: Location|\s+━|"
                   r"\s+(Building|Created|Stored)|Building|Installing build|Getting requirements|Preparing|Checking)")


def run(workdir, figures=None):
    """[(seconds, line)] of the README's line run in a fresh clone under workdir, and its exit code;
    figures: a folder to copy the job's figures and peaks.csv to."""
    clone = Path(workdir) / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    t0 = time.perf_counter()
    proc = subprocess.Popen(["bash", "-c", LINE], cwd=clone, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, bufsize=1)
    lines, buf = [], ""
    while True:
        ch = proc.stdout.read(1)
        if not ch:
            break
        if ch in "\r\n":
            if buf.strip():
                lines.append((time.perf_counter() - t0, buf))
            buf = ""
        else:
            buf += ch
    rc = proc.wait()
    lines.append((time.perf_counter() - t0, f"exit {rc}"))
    if figures:
        Path(figures).mkdir(parents=True, exist_ok=True)
        quick = clone / "results" / "fpso" / "compare_quick"
        for f in [*quick.glob("*.png"), quick / "peaks.csv"]:
            if f.exists():
                shutil.copy(f, Path(figures) / f.name)
    return lines, rc


def summary(lines):
    """The parts of the wall time, from the lines' times."""
    def first(pattern):
        return next((t for t, s in lines if re.search(pattern, s)), None)

    end = lines[-1][0]
    installed = first(r"^Successfully installed")
    fd = first(r"^frequency domain done")
    bem_done = max((t for t, s in lines if re.match(r"BEM:\s+100%", s)), default=None)
    if bem_done is None:                     # the database read from the case's file (it ships with the case)
        parts = [("install", 0.0, installed), ("start, the BEM database read, frequency domain", installed, fd),
                 ("time-domain runs and figures", fd, end)]
    else:
        parts = [("install", 0.0, installed), ("start and BEM", installed, bem_done), ("frequency domain", bem_done, fd),
                 ("time-domain runs and figures", fd, end)]
    out = [f"whole line: {end:.0f} s wall"]
    for name, a, b in parts:
        if a is not None and b is not None:
            out.append(f"  {name}: {b - a:.0f} s")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--record", help="write the timed lines to this file too")
    ap.add_argument("--figures", help="copy the job's figures and peaks.csv to this folder (e.g. docs/figures/compare_quick)")
    a = ap.parse_args()
    head = header(LINE, f"a fresh clone of {commit().split()[0]}", "printed by: benchmarks/fresh_clone.py")
    head[2] = f"# machine: {machine('at the start')}"
    with tempfile.TemporaryDirectory() as tmp:
        lines, rc = run(tmp, a.figures)
    kept, first_bar, last_bar = [], set(), {}
    for i, (t, s) in enumerate(lines):
        if NOISE.match(s):
            continue
        bar = re.match(r"^(BEM|compare \(time domain\)):\s+\d+%", s)
        if bar:                                  # of each progress bar its first and its last state
            last_bar[bar.group(1)] = (i, t, s)
            if bar.group(1) in first_bar:
                continue
            first_bar.add(bar.group(1))
        kept.append((i, t, s))
    kept = [(t, s) for _, t, s in sorted(set(kept) | set(last_bar.values()))]
    text = head + [f"{t:8.1f} s | {s}" for t, s in kept] + summary(lines)
    print("\n".join(text))
    if a.record:
        Path(a.record).parent.mkdir(parents=True, exist_ok=True)
        Path(a.record).write_text("\n".join(text) + "\n")
    sys.exit(rc)


if __name__ == "__main__":
    main()
