"""What made a stored result: the case as parsed, the hydrodynamic database, the run's parameters
and the solver's version, each as a hash, and one key over all four.

A result is reused only when its key matches the one its run would have now; otherwise the run
is done again and `why` says which of the four changed. The case is hashed from its parsed
settings, not its file: two files that say the same thing share results, and an edit that
changes nothing the runs read (the description, the list of fillings a run does not take) does
not throw them away. The database is hashed from its arrays (an HDF5 file's bytes carry
time stamps).
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, fields, is_dataclass
from pathlib import Path

import numpy as np

# Bump when a change to the physics or numerics changes a result (not for speed-ups that give
# the same answers to the bit): every stored run made before is then recomputed.
SOLVER_VERSION = "2026.12-2"    # -2: runs end by hybrid.analysis.settling (state, mean of a beating run)
# Versions of parts that only some results use (a spec names its parts in `solver_parts`): a
# change to one recomputes just the results that use it, its name and version joining the
# solver's. Empty: unchanged since results carried SOLVER_VERSION alone.
PART_VERSIONS = {
    "regular_stop": "2",        # 2: a regular run still growing at its limit ends there (hybrid.analysis.settling.stop_at)
    "regular_reading": "1",     # 1: a regular run's record read after every window, not every second one
                                #    (hybrid.analysis.settling.READ_EVERY_WINDOWS): it ends up to a window sooner
    "vof": "4",                 # 2: the VOF pressure solve's coarsest level 12 x 9 by banded Cholesky, and a warm
                                #    start iterated at least once (vof2d.multigrid): the answers move within its tolerance;
                                # 3: CG's dot products in four partial sums (the answers move at round-off);
                                # 4: the V-cycle restricts colour 0's residual only (colour 1's is zero after its
                                #    pre-smoothing), the correction by the pressure system's coefficients, the
                                #    spacings' reciprocals multiplied: round-off in each, which the flow carries to
                                #    1-3e-4 of the forced roll's loads and 0.04 % of a peak in the rao curves
}


def solver_version(parameters) -> str:
    """The solver version a result of `parameters` (a spec) carries: SOLVER_VERSION and the
    versions of the parts it names."""
    return version_of(getattr(parameters, "solver_parts", ()))


def version_of(parts) -> str:
    """SOLVER_VERSION and the versions of the named parts (PART_VERSIONS)."""
    return "+".join([SOLVER_VERSION, *(f"{name}-{PART_VERSIONS[name]}" for name in parts if PART_VERSIONS[name])])

# fields of the parsed case that no run reads (where the file is, what it is called, the
# fillings `hybrid compare` iterates over: every run names its own filling), and where a named
# database is (what is in it enters as the database hash)
_CASE_IGNORED = ("path", "name", "description", "fillings", "database")


def _plain(v):
    """JSON-ready, exact: floats by repr (inf and nan too), arrays as lists, dataclasses as dicts."""
    if is_dataclass(v) and not isinstance(v, type):
        return {f.name: _plain(getattr(v, f.name)) for f in fields(v)}
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return _plain(v.tolist())
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, Path):
        return str(v)
    return v


def digest(obj) -> str:
    """A short stable hash of a JSON-able object (dataclasses and arrays included)."""
    return hashlib.sha256(json.dumps(_plain(obj), sort_keys=True).encode()).hexdigest()[:16]


def case_hash(case) -> str:
    return digest({f.name: getattr(case, f.name) for f in fields(case) if f.name not in _CASE_IGNORED})


def database_hash(db) -> str:
    """From the database's arrays and scalars (not its file, nor its free-text meta)."""
    h = hashlib.sha256()
    for f in fields(db):
        if f.name == "meta":
            continue
        v = getattr(db, f.name)
        if v is None:
            h.update(f"{f.name}:none".encode())
        elif isinstance(v, np.ndarray):
            a = np.ascontiguousarray(v)
            h.update(f"{f.name}:{a.dtype.str}:{a.shape}".encode())
            h.update(a.tobytes())
        else:
            h.update(f"{f.name}:{v!r}".encode())
    return h.hexdigest()[:16]


@dataclass(frozen=True)
class Provenance:
    case: str
    database: str
    parameters: str
    solver: str = SOLVER_VERSION

    @property
    def key(self) -> str:
        return digest(asdict(self))[:12]

    def to_json(self):
        return {**asdict(self), "key": self.key}

    def why(self, old) -> str:
        """Which of the four differs from `old` (a stored to_json() dict), in words."""
        if not isinstance(old, dict):
            return "it has no provenance (made before results carried one)"
        what = {"case": "the case changed", "database": "the hydrodynamic database changed",
                "parameters": "the run's parameters changed", "solver": "the solver version changed"}
        diff = [msg for k, msg in what.items() if old.get(k) != getattr(self, k)]
        return ", ".join(diff) if diff else "its key differs"


_per_case = {}


def case_provenance(case_path):
    """(case hash, database hash) of a case file as it is now (cached per file and modification
    time). The database is the case's BEM cache; if there is none yet, or it is stale, it is
    computed here, once, before any run needs it."""
    from hybrid.hydro.bem import bem_database
    from hybrid.input.case import load_case

    p = Path(case_path).resolve()
    case = load_case(p)
    bem = case.bem_path
    stamp = (str(p), p.stat().st_mtime_ns, bem.stat().st_mtime_ns if bem.exists() else None)
    if stamp not in _per_case:
        db, _, _ = bem_database(case, progress=False)
        stamp = (str(p), p.stat().st_mtime_ns, bem.stat().st_mtime_ns)
        _per_case[stamp] = (case_hash(case), database_hash(db))
    return _per_case[stamp]


def for_run(case_path, parameters) -> Provenance:
    """The provenance a run of `parameters` (a spec dataclass or dict) on this case has now."""
    c, d = case_provenance(case_path)
    return Provenance(c, d, digest(parameters), solver_version(parameters))


def stored_provenance(path):
    """The provenance dict stored in a result file (.json: its "provenance"; .h5: the attribute),
    or None if the file has none or cannot be read."""
    path = Path(path)
    try:
        if path.suffix == ".h5":
            import h5py

            with h5py.File(path, "r") as h:
                text = h.attrs.get("provenance")
            return json.loads(text) if text else None
        d = json.loads(path.read_text())
        return d.get("provenance") if isinstance(d, dict) else None
    except (OSError, ValueError):
        return None


def stale_reason(directory, words, prov, suffix=".json"):
    """Why the result `words`_<prov.key><suffix> must be made although the directory holds the same
    result made otherwise (another key, or a file from before results carried a key); None if it
    holds no such result."""
    directory = Path(directory)
    legacy = directory / f"{words}{suffix}"
    others = list(directory.glob(f"{words}_{'?' * 12}{suffix}")) + ([legacy] if legacy.exists() else [])
    if not others:
        return None
    # against the newest of them (the one made last is what the user last ran), and of the ways
    # it differs the fewest: an old result made twice over is not the one to explain against
    stored = [stored_provenance(q) for q in others]
    reasons = [(prov.why(d), -q.stat().st_mtime_ns) for q, d in zip(others, stored)]
    return min(reasons, key=lambda r: (r[1], r[0].count(",")))[0]


def collision_provenance(case, test, model, duration):
    """A collision test's provenance: the collision case as parsed (without its other tests), no
    database, the test, the tank model and the duration."""
    c = digest({f.name: getattr(case, f.name) for f in fields(case) if f.name not in ("path", "name", "tests")})
    return Provenance(c, "none", digest({"test": test, "model": model, "duration": duration}),
                      version_of(("vof",) if model == "vof" else ()))


def recompute_line(what, reasons):
    """One line: how many of the results are made again and why (reasons: one per result, None
    where it is read back or new), or None if none is made again."""
    reasons = list(reasons)
    counts = {}
    for r in reasons:
        if r:
            counts[r] = counts.get(r, 0) + 1
    if not counts:
        return None
    return (f"{what}: running {sum(counts.values())} of {len(reasons)} again: "
            + "; ".join(f"{n} because {r}" for r, n in counts.items()))
