"""The header of a record in benchmarks/records/: what made it (command, commit, machine, date),
which tests/test_docs_quotes.py asks of every record a doc quotes from."""
from __future__ import annotations

import os
import platform
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).parents[1]


def commit(root=ROOT):
    """The short commit of the checkout at root (default this one; "... with uncommitted changes"
    when tracked files differ from it: the figures are then not that commit's), or "unknown"
    outside git."""
    try:
        sha = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True, text=True,
                             check=True).stdout.strip()
        # the records themselves left out: a record being written by `> records/x.txt` is one
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                                ":(exclude)benchmarks/records"], cwd=root, capture_output=True, text=True,
                               check=True).stdout.strip()
        return f"{sha} with uncommitted changes" if dirty else sha
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine(when="now"):
    return (f"{os.cpu_count()} cores, {os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES') / 2**30:.0f} GiB, "
            f"{platform.machine()}, Python {platform.python_version()}, load average "
            f"{' '.join(f'{x:.2f}' for x in os.getloadavg())} {when}")


def header(command, where, *extra):
    """The record's '# ...' lines."""
    return ([f"# command: {command}", f"# in: {where}", f"# machine: {machine()}",
             f"# date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}"] + [f"# {e}" for e in extra])
