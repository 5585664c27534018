"""Sweeps: sets of independent runs (regular waves: frequencies x fillings x amplitudes x headings x
tank models; or one-run RAOs from periodic white-noise seas), one result file per run, run
serially, on local processes, or on a Dask cluster.

A run's result is DIR/runs/<key>_<provenance>.json (RAO, run facts and what made them) next to
the .h5 of the same name (time histories), the JSON written last and atomically: <key> says in
words what the run is, <provenance> is the key of everything that determines its result (the
parsed case, the database, the parameters, the solver version: hybrid.studies.provenance). A rerun reads
a run back only when both match, so an edited case, a new database or solver recomputes, and
two cases can share one DIR. A sweep killed part way loses at most the runs in flight; a
damaged result file is run again with a warning.
"""
from __future__ import annotations

import json
import logging
import math
from dataclasses import asdict, dataclass
from pathlib import Path

from hybrid.input.limits import check, optional
from hybrid.model.variant import Variant
from hybrid.timedomain.results import load, save

from .provenance import for_run, recompute_line, stale_reason


def _check_spec(spec):
    """A spec's numbers within their limits (hybrid.input.limits), before anything runs."""
    for name in ("omega", "amplitude", "heading_deg", "fill", "tank_damping_ratio", "roll_damping_ratio", "hs"):
        if hasattr(spec, name):
            optional(name, getattr(spec, name))
    for name in ("max_duration", "vof_max_substep", "period", "duration"):
        if hasattr(spec, name):
            optional(name, getattr(spec, name), "duration")
    if spec.vof_cells is not None:
        for c in spec.vof_cells:
            check("vof_cells", c, "count")


def exact(x, decimals=0, scale=1):
    """x * scale with at least `decimals` decimals and as many more as it takes to read back as x:
    two runs whose inputs differ never share a name (omega 0.60004 is not 0.6000), and the usual
    names keep their short form (w0.5800, fill18, h90)."""
    for d in range(decimals, 18):
        text = f"{x * scale:.{d}f}"
        if abs(float(text) / scale - x) <= 1e-13 * abs(x):      # the product's round-off is not a difference
            return text
    return repr(float(x * scale))


def _key_parts(spec, after_heading=()):
    """What a run's file name says of its ship and tanks (the same words for every kind of run)."""
    parts = [spec.model]
    if spec.fill is not None:
        parts.append(f"fill{exact(spec.fill, 0, 100)}")
    parts.append(f"h{exact(spec.heading_deg)}")
    parts += after_heading
    if spec.tank_damping_ratio is not None:
        parts.append(f"z{spec.tank_damping_ratio:g}")
    if spec.roll_damping_ratio is not None:
        parts.append(f"g{spec.roll_damping_ratio:g}")
    if spec.vof_cells is not None:
        parts.append(f"c{spec.vof_cells[0]}x{spec.vof_cells[1]}")
    if spec.vof_max_substep is not None:
        parts.append(f"hs{spec.vof_max_substep:g}")
    return parts


@dataclass(frozen=True, kw_only=True)
class OfVariant:
    """The fields of a variant (hybrid.model.variant.Variant, the same names) that every spec has,
    given by keyword. A spec keeps them as its own fields rather than one Variant field, so that
    its provenance digest (hybrid.studies.provenance.digest: the fields by name) and the results
    stored under it stay what they were."""
    model: str = "linear"            # tank model
    fill: float | None = None
    tank_damping_ratio: float | None = None
    roll_damping_ratio: float | None = None
    vof_cells: tuple | None = None
    vof_max_substep: float | None = None   # s: the VOF sub-step held below this (None: CFL and body force alone)

    @property
    def variant(self):
        """Its ship and tanks as one record (hybrid.model.variant.Variant): the key of the Setup it shares."""
        return Variant.of(self)

    @property
    def solver_parts(self):
        """The parts of hybrid.studies.provenance.PART_VERSIONS its result depends on: the VOF solver's
        where its tanks are VOF sections."""
        return ("vof",) if self.model == "vof" else ()


@dataclass(frozen=True)
class RunSpec(OfVariant):
    omega: float                     # rad/s
    heading_deg: float = 90.0
    amplitude: float | None = None   # m (None: the case's)
    max_duration: float | None = None   # s (None: the case's)
    start: str = "rest"              # or "periodic": on the frequency-domain solution (runs.run_regular)

    __post_init__ = _check_spec

    @property
    def solver_parts(self):
        """The parts of hybrid.studies.provenance.PART_VERSIONS its result depends on: the tanks' (OfVariant),
        when its record is read (every regular run), and the stop rule's limit only where no
        max_duration is given (a given one is where the run ends, whatever its state)."""
        return super().solver_parts + ("regular_reading",) + (("regular_stop",) if self.max_duration is None else ())

    @property
    def key(self):
        parts = _key_parts(self, [f"a{self.amplitude:g}"] if self.amplitude is not None else [])
        if self.max_duration is not None:
            parts.append(f"t{self.max_duration:g}")
        if self.start != "rest":
            parts.append(f"s{self.start}")
        parts.append(f"w{exact(self.omega, 4)}")
        return "_".join(parts)


@dataclass(frozen=True)
class MultisineSpec(OfVariant):
    """A one-run RAO: a periodic white-noise sea (random-phase multisine on the harmonics of
    `period` inside `band`, significant height hs) run for `duration` and analysed over its last
    whole periods (hybrid.timedomain.runs.run_irregular). The coupling step is the largest that divides the
    period and is no larger than the case's max_dt."""
    hs: float                        # m
    period: float                    # s: the RAO's frequency spacing is 2 pi / period
    band: tuple                      # rad/s
    duration: float                  # s
    heading_deg: float = 90.0
    seed: int = 1

    __post_init__ = _check_spec

    @property
    def key(self):
        parts = _key_parts(self)
        parts.append(f"ms-hs{self.hs:g}-p{self.period:.2f}-b{self.band[0]:g}-{self.band[1]:g}-s{self.seed}-d{self.duration:g}")
        return "_".join(parts)


    @classmethod
    def on_grid(cls, spacing, lo, hi, db_omega, *, hs=4.0, periods=2, **kw):
        """The multisine whose harmonics are the multiples of `spacing` (rad/s) in [lo, hi], its band
        kept inside the database's frequencies, analysed over `periods` periods after 200 s."""
        period = 2 * math.pi / spacing
        band = (max(lo - 0.25 * spacing, float(db_omega[0])), min(hi + 0.25 * spacing, float(db_omega[-1])))
        return cls(hs, period, band, 200.0 + periods * period, **kw)

    def harmonics(self):
        from hybrid.model.waves import harmonics

        return harmonics(self.period, self.band)

    def curve(self, result):
        """(omega, RAO (n, 6), coherence (n, 6)) of a finished run (an IrregularResult) at its harmonics."""
        keep = (result.omega >= self.band[0]) & (result.omega <= self.band[1])
        return result.omega[keep], result.rao[keep], result.coherence[keep]


@dataclass(frozen=True)
class SeaStateSpec(OfVariant):
    """One realisation of a sea state (hybrid.timedomain.runs.run_sea): the sea (hybrid.model.seastate.SeaState's
    fields), its heading and duration, and the seed: SeedSequence(entropy, spawn_key=(index,))."""
    hs: float | None                 # m (None: a table's own)
    tp: float | None                 # s
    duration: float                  # s
    entropy: int                     # the root seed of the sea's realisations
    index: int                       # which realisation
    peak_enhancement: float = 3.3
    spectrum: str = "jonswap"
    table: tuple | None = None       # ((omega, ...), (S, ...)) rad/s, m^2 s/rad for spectrum "table"
    heading_deg: float = 90.0

    __post_init__ = _check_spec

    def sea(self):
        from hybrid.model.seastate import SeaState

        return SeaState(self.hs, self.tp, self.peak_enhancement, self.spectrum, self.table)

    @property
    def key(self):
        parts = _key_parts(self)
        parts.append(f"sea-{self.sea().words()}-d{self.duration:g}-e{self.entropy}-r{self.index}")
        return "_".join(parts)



_setups = {}


def _share(setups, specs, provs):
    """Put the caller's Setups where run_one looks for them, under the key it would build them for:
    only a Setup of the case and database as they are now (a case edited since it was built is not
    shared: its runs build their own)."""
    from .provenance import case_hash, database_hash

    for st in setups:
        made = (case_hash(st.case), database_hash(st.ship.database))
        for s in specs:
            if s.variant == st.variant and (provs[s].case, provs[s].database) == made:
                _setups[made + (s.variant,)] = st


def _free_modes_before_fork(todo, provs):
    """The free modes of the shared Setups (Setup.free_modes), which every regular or sea run asks
    for first, found here once for the pool's workers to inherit instead of each finding them (1.5
    s of the FPSO's; the scipy.signal it imports is the one the caller's curve needs afterwards)."""
    for s in todo:
        st = _setups.get((provs[s].case, provs[s].database, s.variant))
        if st is not None and not isinstance(s, MultisineSpec):
            st.free_modes(s.heading_deg)


def _stem(spec, prov):
    return f"{spec.key}_{prov.key}"


def run_one(case_path, spec: RunSpec, run_dir, prov=None):
    """Run one spec (in whatever process) and write its files; returns its record (hybrid.timedomain.results)."""
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup, plane_for_heading
    from hybrid.timedomain.runs import run_regular

    run_dir = Path(run_dir)
    prov = prov or for_run(case_path, spec)
    stem = _stem(spec, prov)
    ck = (prov.case, prov.database, spec.variant)      # an edited case builds a new Setup
    if ck not in _setups:
        _setups[ck] = Setup.for_variant(load_case(case_path), spec.variant)
    setup, path, plane = _setups[ck], run_dir / f"{stem}.h5", plane_for_heading(spec.heading_deg)
    if isinstance(spec, SeaStateSpec):
        from hybrid.timedomain.runs import run_sea

        res = run_sea(setup, spec.sea(), heading_deg=spec.heading_deg, duration=spec.duration, entropy=spec.entropy,
                      index=spec.index, path=path, plane=plane, key=spec.key)
    elif isinstance(spec, MultisineSpec):
        from hybrid.timedomain.runs import run_irregular

        dt = spec.period / math.ceil(spec.period / setup.case.simulation.max_dt - 1e-9)
        res = run_irregular(setup, hs=spec.hs, spectrum="white", band=tuple(spec.band), period=spec.period,
                            duration=spec.duration, seed=spec.seed, heading_deg=spec.heading_deg, dt=dt,
                            path=path, plane=plane, key=spec.key)
    else:
        res = run_regular(setup, spec.omega, amplitude=spec.amplitude, heading_deg=spec.heading_deg, path=path,
                          plane=plane, max_duration=spec.max_duration, start=spec.start, key=spec.key)
    res.history = None                 # in the .h5; a record carries what the JSON does
    # as the JSON file holds them (tuples as lists): a record run now equals the one read back later
    res.spec, res.provenance = json.loads(json.dumps(asdict(spec))), prov.to_json()
    save(res, run_dir / f"{stem}.json")
    return res


def _read(path):
    """A stored record, or None with a one-line warning if the file is damaged."""
    try:
        rec = load(path)
        if rec.provenance is None:
            raise ValueError(f"{path} is damaged (no provenance)")
        return rec
    except ValueError as e:
        logging.getLogger("hybrid").warning("%s: running it again", e)
        return None


def _complete_histories(h5):
    """Whether h5 is a readable run file its run finished writing (attribute complete)."""
    import h5py

    from hybrid.timedomain.recorded import recorded_time

    try:
        with h5py.File(h5, "r") as h:
            return bool(h.attrs.get("complete", False)) and recorded_time(h).shape[0] > 0
    except (OSError, KeyError):
        return False


def lookup(run_dir, spec, prov):
    """(the stored result made by exactly this provenance or None, why the run must be redone or
    None): why names what changed if the directory holds the same run made otherwise."""
    run_dir = Path(run_dir)
    p = run_dir / f"{_stem(spec, prov)}.json"
    if p.exists():
        d = _read(p)
        if d is None:
            return None, "its result file was damaged"
        if not _complete_histories(p.with_suffix(".h5")):
            logging.getLogger("hybrid").warning("%s: its time histories are missing, emptied or incomplete; running it "
                                                "again", p.with_suffix(".h5"))
            return None, "its time histories were damaged"
        return d, None
    return None, stale_reason(run_dir, spec.key, prov)


def done(run_dir, spec, case_path):
    """The stored result of spec on this case as it is now, or None."""
    return lookup(run_dir, spec, for_run(case_path, spec))[0]


class SweepError(RuntimeError):
    """Some runs of a sweep failed; the others finished and are on disk. str(): every failed run
    and why, a line each; summary(): one line."""

    def __init__(self, failed, total, run_dir):
        self.failed, self.total, self.run_dir = failed, total, run_dir
        lines = "\n".join(f"  {s.key}: {why}" for s, why in failed.items())
        super().__init__(f"{len(failed)} of {total} runs failed (the other runs are in {run_dir}; "
                         f"a rerun tries only the failed and missing ones):\n{lines}")

    def summary(self):
        spec, why = next(iter(self.failed.items()))
        return (f"{len(self.failed)} of {self.total} runs failed, the first ({spec.key}) with {why}; the others "
                f"are in {self.run_dir}, and a rerun tries only the failed and missing ones")


NO_WORKER_WAIT_S = 60.0    # how long a Dask sweep waits for its first worker before it says so and stops


def _ignore_interrupt():
    """A pool worker leaves Ctrl-C to the client, which cancels the queue and stops the workers,
    and advances its runs' tanks one after the other."""
    import signal

    from threadpoolctl import threadpool_limits

    from hybrid.timedomain import coupled

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)     # the client's terminate() ends a worker at once
    coupled.TANK_THREADS = 1                         # the cores are the pool's processes, whatever the environment
    # and BLAS's threads too: two workers each spinning two OpenBLAS threads on 2 cores ran a sea
    # state's 2,600-component wave force 3.4 times slower than one worker alone
    threadpool_limits(1, user_api="blas")


def _run_on_dask_worker(case_path, spec, run_dir, prov):
    """run_one on a Dask worker, its tanks one after the other: the worker's threads are the cores."""
    from hybrid.timedomain import coupled

    coupled.TANK_THREADS = 1
    return run_one(case_path, spec, run_dir, prov)


def _run_caught(args):
    """run_one in a pool worker: (index, record or None, why it failed or None)."""
    i, call = args
    try:
        return i, run_one(*call), None
    except Exception as e:             # noqa: BLE001 - reported with the others at the end
        return i, None, f"{type(e).__name__}: {e}"


def _on_processes(jobs, todo, call_of, collect):
    import multiprocessing

    pool = multiprocessing.Pool(jobs, initializer=_ignore_interrupt)
    try:
        for i, rec, why in pool.imap_unordered(_run_caught, [(i, call_of(s)) for i, s in enumerate(todo)]):
            collect(todo[i], rec, why)
        pool.close()
    except BaseException:
        # Ctrl-C (or any failure here): the queue is dropped and the runs in flight are stopped;
        # their JSON is written last, so a stopped run leaves none and a rerun does it again
        pool.terminate()
        raise
    finally:
        pool.join()


def _on_dask(scheduler, todo, submit, collect):
    from dask.distributed import Client
    from dask.distributed import as_completed as dask_completed

    if hasattr(scheduler, "submit"):
        client = scheduler
    else:
        try:
            client = Client(scheduler, timeout=10)
        except (OSError, TimeoutError, ValueError, TypeError) as e:
            raise SchedulerError(f"--scheduler {scheduler}: cannot reach a Dask scheduler there ({type(e).__name__}: "
                                 f"{e}); give its address as tcp://HOST:PORT and check that it runs") from None
    futs = {}
    try:
        try:
            client.wait_for_workers(1, timeout=NO_WORKER_WAIT_S)
        except TimeoutError:
            raise SchedulerError(f"the Dask scheduler at {client.scheduler.address} has had no worker for "
                                 f"{NO_WORKER_WAIT_S:.0f} s; start one with `dask worker {client.scheduler.address}`"
                                 ) from None
        futs = {submit(client, s): s for s in todo}
        for f in dask_completed(list(futs)):
            try:
                collect(futs[f], f.result(), None)
            except Exception as e:     # noqa: BLE001 - any failure of one run is reported at the end
                collect(futs[f], None, f"{type(e).__name__}: {e}")
    except KeyboardInterrupt:
        client.cancel(list(futs))
        raise
    finally:
        if client is not scheduler:    # a client this sweep opened
            client.close()


class SchedulerError(RuntimeError):
    """The Dask scheduler cannot be reached or has no worker."""


def run_sweep(case_path, specs, out, *, jobs=1, scheduler=None, progress=True, desc="runs", setups=()):
    """All specs' records (hybrid.timedomain.results) in the order given; finished ones are read back. A run that
    fails does not stop the others: they go on, and at the end one SweepError names every failed
    run and why (its time histories so far stay in its .h5; a rerun tries it again). Ctrl-C drops
    what is queued, stops the runs in flight and raises KeyboardInterrupt; what finished is kept.
    Paths are made absolute here, so workers in any directory read the case and write to `out`.
    setups: Setups the caller built of this case for some of the specs' variants; the runs of those
    variants start from them here and in the pool's workers forked from this process (Linux's way
    of starting them; where they are spawned, each builds its own), instead of building their own:
    a Setup of the FPSO is 1.7 s of database, IRF and tanks."""
    from tqdm import tqdm

    case_path = str(Path(case_path).resolve())
    run_dir = Path(out).resolve() / "runs"
    run_dir.mkdir(parents=True, exist_ok=True)
    provs = {s: for_run(case_path, s) for s in specs}
    _share(setups, specs, provs)
    found = {s: lookup(run_dir, s, provs[s]) for s in specs}
    results = {s: r for s, (r, _) in found.items()}
    todo = [s for s in specs if results[s] is None]
    line = recompute_line(desc, (why for _, why in found.values()))
    if line:
        print(line, flush=True)
    failed = {}
    bar = tqdm(total=len(specs), initial=len(specs) - len(todo), desc=desc, unit="run", disable=not progress)

    def collect(spec, rec, why):
        if why is None:
            results[spec] = rec
        else:
            failed[spec] = why
        bar.update(1)
    try:
        if not todo:
            pass
        elif scheduler is not None:
            _on_dask(scheduler, todo, lambda c, s: c.submit(_run_on_dask_worker, case_path, s, str(run_dir), provs[s],
                                                            pure=False, key=f"run-{s.key}"), collect)
        elif jobs <= 1:
            for i, s in enumerate(todo):
                collect(s, *_run_caught((i, (case_path, s, run_dir, provs[s])))[1:])
        else:
            _free_modes_before_fork(todo, provs)
            _on_processes(jobs, todo, lambda s: (case_path, s, str(run_dir), provs[s]), collect)
    finally:
        bar.close()
    if failed:
        raise SweepError(failed, len(specs), run_dir)
    return [results[s] for s in specs]
