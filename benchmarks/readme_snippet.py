"""Run the README's Python API snippet as a user would paste it, and record what it prints.

    python benchmarks/readme_snippet.py [--record benchmarks/records/readme_api_snippet.txt]

The snippet is the README's first ```python block, run in a fresh interpreter from the project's
root (it needs cases/fpso.bem.h5: `hybrid bem cases/fpso.toml` makes it). --record writes its
output headed by the commit, the command, the machine and the wall time.
"""
from __future__ import annotations

import argparse
import re
import subprocess
import sys
import time
from pathlib import Path

from record import commit, header, machine

ROOT = Path(__file__).parents[1]


def snippet():
    text = (ROOT / "README.md").read_text()
    m = re.search(r"```python\n(.*?)```", text, flags=re.S)
    if m is None:
        raise SystemExit("README.md has no ```python block")
    return m.group(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--record", help="write the output to this file too")
    a = ap.parse_args()
    if not (ROOT / "cases" / "fpso.bem.h5").exists():
        raise SystemExit("cases/fpso.bem.h5 is missing: run `hybrid bem cases/fpso.toml` first")
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", snippet()], cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if out.returncode:
        sys.stderr.write(out.stderr)
        raise SystemExit(f"the README's snippet failed (exit {out.returncode})")
    head = header("python benchmarks/readme_snippet.py (the README's ```python block)", commit(),
                  f"wall time: {wall:.0f} s")
    head[2] = f"# machine: {machine('at the end')}"
    text = "\n".join(head) + "\n" + out.stdout
    print(text, end="")
    if a.record:
        Path(a.record).write_text(text)


if __name__ == "__main__":
    main()
