"""numba's on-disk cache, kept from outliving the code it was compiled from.

numba checks a cached function against the time stamp of its own file only: a kernel that calls
kernels of other files (vof2d.substep calls into eight) keeps their old machine code after those
files change, which gives stale answers or crashes the process (a recursive callee replaced by
an iterative one did). On import the package compares one hash of all its sources with the hash
its cache was made from, and empties the cache when they differ.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

STAMP = "numba_sources.sha256"


def guard(package=Path(__file__).parent):
    """Empty package/__pycache__ of numba's files (*.nbi, *.nbc) unless they were made from the
    package's sources as they are now; returns whether it did."""
    package = Path(package)
    digest = hashlib.sha256(b"".join(p.name.encode() + p.read_bytes() for p in sorted(package.glob("*.py")))).hexdigest()
    cache = package / "__pycache__"
    try:
        if (cache / STAMP).read_text() == digest:
            return False
    except OSError:
        pass
    for f in [*cache.glob("*.nbi"), *cache.glob("*.nbc")]:
        try:
            f.unlink()
        except OSError:
            pass
    try:
        cache.mkdir(exist_ok=True)
        (cache / STAMP).write_text(digest)
    except OSError:          # a read-only install: numba then caches elsewhere, or not at all
        pass
    return True
