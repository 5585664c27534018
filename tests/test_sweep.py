"""Sweeps: one file per run, resume without redoing, on processes and on a Dask LocalCluster."""
import threading
import time

import numpy as np
import pytest

from hybrid.sweep import RunSpec, SweepError, run_sweep


def specs(omegas):
    return [RunSpec(float(w), "linear", 0.37, 90.0, 1.0) for w in omegas]


def test_keys_are_unique_and_readable():
    a = RunSpec(0.5, "vof", 0.18, 90.0, 0.25, vof_cells=(24, 17))
    b = RunSpec(0.5, "vof", 0.18, 90.0, 1.0, vof_cells=(24, 17))
    assert a.key == "vof_fill18_h90_a0.25_c24x17_w0.5000" and a.key != b.key


def test_a_failed_run_does_not_stop_the_others(coarse_fpso, tmp_path):
    """One run of three cannot be set up: the other two finish and are on disk, and one
    SweepError names the failed run and why; a rerun of the good ones reads them back."""
    case, _ = coarse_fpso
    good = specs([0.45, 0.7])
    bad = RunSpec(0.5, "no-such-model", 0.37, 90.0, 1.0)
    out = tmp_path / "sweep"
    with pytest.raises(SweepError, match=r"1 of 3 runs failed(.|\n)*no-such-model"):
        run_sweep(case.path, [good[0], bad, good[1]], out, progress=False)
    assert sorted(p.name for p in (out / "runs").glob("*.json")) == sorted(f"{s.key}.json" for s in good)
    stamps = [(out / "runs" / f"{s.key}.json").stat().st_mtime_ns for s in good]
    again = run_sweep(case.path, good, out, progress=False)
    assert [r["spec"]["omega"] for r in again] == [0.45, 0.7]
    assert stamps == [(out / "runs" / f"{s.key}.json").stat().st_mtime_ns for s in good]


def test_dask_sweep_killed_halfway_then_rerun(coarse_fpso, tmp_path):
    """A LocalCluster sweep stopped after some runs, then run again on a new cluster: the runs
    already written are read back (files untouched), the others are run, every result is there."""
    distributed = pytest.importorskip("dask.distributed")
    case, _ = coarse_fpso
    ws = np.linspace(0.4, 0.8, 6)
    todo = specs(ws)
    out = tmp_path / "sweep"
    runs = out / "runs"
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        client = distributed.Client(cluster)
        stopper = threading.Thread(target=_close_after, args=(client, cluster, runs, 2), daemon=True)
        stopper.start()
        with pytest.raises(Exception):
            run_sweep(case.path, todo, out, scheduler=client, progress=False)
        stopper.join(timeout=60)
    first = {p.name: p.stat().st_mtime_ns for p in runs.glob("*.json")}
    assert 2 <= len(first) < len(todo)
    assert not list(runs.glob(".*.tmp"))                # no half-written result is left as done
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            results = run_sweep(case.path, todo, out, scheduler=client, progress=False)
    assert [r["spec"]["omega"] for r in results] == [s.omega for s in todo]
    after = {p.name: p.stat().st_mtime_ns for p in runs.glob("*.json")}
    assert len(after) == len(todo)
    for name, stamp in first.items():
        assert after[name] == stamp                       # not done twice
    # the same sweep on local processes reads everything back
    again = run_sweep(case.path, todo, out, jobs=2, progress=False)
    assert again == results


def _close_after(client, cluster, runs, n):
    while len(list(runs.glob("*.json"))) < n:
        time.sleep(0.05)
    client.close()
    cluster.close()
