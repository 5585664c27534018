"""Sweeps: one file per run, resume without redoing, on processes and on a Dask LocalCluster."""
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from hybrid.studies.sweep import RunSpec, SweepError, run_sweep
from hybrid.timedomain.results import IrregularResult, RegularResult


def specs(omegas):
    return [RunSpec(float(w), 90.0, 1.0, model="linear", fill=0.37) for w in omegas]


def test_keys_are_unique_and_readable():
    a = RunSpec(0.5, 90.0, 0.25, model="vof", fill=0.18, vof_cells=(24, 17))
    b = RunSpec(0.5, 90.0, 1.0, model="vof", fill=0.18, vof_cells=(24, 17))
    assert a.key == "vof_fill18_h90_a0.25_c24x17_w0.5000" and a.key != b.key


def test_a_vof_solver_change_remakes_only_the_results_with_vof_tanks(monkeypatch):
    """The VOF solver's part version (hybrid.studies.provenance.PART_VERSIONS["vof"]) enters the
    solver version of every spec and collision test with VOF tanks, and of none without."""
    from hybrid.studies import provenance as pv
    from hybrid.studies.sweep import MultisineSpec, SeaStateSpec

    vof = [RunSpec(0.5, model="vof", fill=0.18), RunSpec(0.5, model="vof", fill=0.18, max_duration=100.0),
           MultisineSpec(hs=1.0, period=100.0, band=(0.3, 1.2), duration=400.0, model="vof", fill=0.18),
           SeaStateSpec(hs=4.0, tp=12.0, duration=600.0, entropy=1, index=0, model="vof", fill=0.18)]
    other = [RunSpec(0.5, model="linear", fill=0.18), RunSpec(0.5, max_duration=100.0),
             MultisineSpec(hs=1.0, period=100.0, band=(0.3, 1.2), duration=400.0, model="rigid"),
             SeaStateSpec(hs=4.0, tp=12.0, duration=600.0, entropy=1, index=0, model="linear", fill=0.18)]
    before = [pv.solver_version(s) for s in vof + other]
    monkeypatch.setitem(pv.PART_VERSIONS, "vof", "changed")
    after = [pv.solver_version(s) for s in vof + other]
    assert [a != b for a, b in zip(after, before)] == [True] * len(vof) + [False] * len(other)
    assert "vof-changed" in pv.version_of(("vof",)) and "vof" not in pv.version_of(())


def test_a_failed_run_does_not_stop_the_others(coarse_fpso, tmp_path):
    """One run of three cannot be set up: the other two finish and are on disk, and one
    SweepError names the failed run and why; a rerun of the good ones reads them back."""
    case, _ = coarse_fpso
    good = specs([0.45, 0.7])
    bad = RunSpec(0.5, 90.0, 1.0, model="no-such-model", fill=0.37)
    out = tmp_path / "sweep"
    with pytest.raises(SweepError, match=r"1 of 3 runs failed(.|\n)*no-such-model"):
        run_sweep(case.path, [good[0], bad, good[1]], out, progress=False)
    assert sorted(p.name for p in (out / "runs").glob("*.json")) == sorted(stored(out, s).name for s in good)
    stamps = [stored(out, s).stat().st_mtime_ns for s in good]
    again = run_sweep(case.path, good, out, progress=False)
    assert [r.spec["omega"] for r in again] == [0.45, 0.7]
    assert all(isinstance(r, RegularResult) and r.provenance is not None for r in again)
    assert stamps == [stored(out, s).stat().st_mtime_ns for s in good]


def raos(records):
    """The RAOs of a list of records, comparable with ==."""
    return [r.rao.tolist() for r in records]


def stored(out, spec):
    """The one result file of spec in a sweep's folder (its name: the spec's key, then the key of
    what made it)."""
    (p,) = (out / "runs").glob(f"{spec.key}_{'?' * 12}.json")
    return p


def case_copy(case, folder, roll_ratio=None):
    """The case file (and its BEM cache, which does not depend on the damping) copied to folder,
    its roll damping ratio changed if given."""
    import shutil

    folder.mkdir(parents=True, exist_ok=True)
    text = case.path.read_text()
    if roll_ratio is not None:
        assert "roll_damping_ratio = 0.10" in text
        text = text.replace("roll_damping_ratio = 0.10", f"roll_damping_ratio = {roll_ratio}")
    path = folder / case.path.name
    path.write_text(text)
    shutil.copy(case.bem_path, folder / case.bem_path.name)
    return path


def test_an_edited_case_is_run_again_and_says_why(coarse_fpso, tmp_path, capsys):
    """Issue 15's probe: the same sweep after roll_ratio went from 0.10 to 0.30 in the case file
    must not print the old curve. Linear tanks at 37 %, two frequencies near the roll peak."""
    case, _ = coarse_fpso
    path = case_copy(case, tmp_path / "a")
    todo = specs([0.45, 0.5])
    out = tmp_path / "sweep"
    before = run_sweep(path, todo, out, progress=False)
    capsys.readouterr()
    path.write_text(path.read_text().replace("roll_damping_ratio = 0.10", "roll_damping_ratio = 0.30"))
    after = run_sweep(path, todo, out, progress=False)
    assert "running 2 of 2 again: 2 because the case changed" in capsys.readouterr().out
    roll = lambda r: abs(r.rao[3])
    for b, a in zip(before, after):
        assert roll(a) < 0.9 * roll(b)            # three times the damping: a lower roll at the peak
    again = run_sweep(path, todo, out, progress=False)
    assert raos(again) == raos(after) and "again" not in capsys.readouterr().out


def test_a_callers_setup_is_shared_only_while_its_case_is_unchanged(coarse_fpso, tmp_path, monkeypatch):
    """run_sweep(setups=[...]): the runs of that Setup's variant start from it instead of building
    their own, with the same records as runs whose Setup the sweep built (two linear runs near the
    roll peak); once the case file is edited, the old Setup is not used for the new case."""
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.studies import sweep

    case, _ = coarse_fpso
    path = case_copy(case, tmp_path / "a")
    todo = specs([0.45, 0.5])
    monkeypatch.setattr(sweep, "_setups", {})
    built = run_sweep(path, todo, tmp_path / "built", progress=False)
    made = list(sweep._setups.values())
    assert len(made) == 1
    mine = Setup.for_variant(load_case(path), todo[0].variant)
    monkeypatch.setattr(sweep, "_setups", {})
    shared = run_sweep(path, todo, tmp_path / "shared", progress=False, setups=[mine])
    assert [v is mine for v in sweep._setups.values()] == [True]      # no Setup of its own was built
    assert raos(shared) == raos(built)
    path.write_text(path.read_text().replace("roll_damping_ratio = 0.10", "roll_damping_ratio = 0.30"))
    monkeypatch.setattr(sweep, "_setups", {})
    edited = run_sweep(path, todo, tmp_path / "shared", progress=False, setups=[mine])
    assert [v is mine for v in sweep._setups.values()] == [False]     # the edited case's own
    assert abs(edited[0].rao[3]) < 0.9 * abs(shared[0].rao[3])    # three times the damping, as the file now says


def test_two_cases_share_one_out_and_keep_their_own_results(coarse_fpso, tmp_path, capsys):
    case, _ = coarse_fpso
    a, b = case_copy(case, tmp_path / "a"), case_copy(case, tmp_path / "b", roll_ratio=0.3)
    todo = specs([0.45])
    out = tmp_path / "shared"
    ra = run_sweep(a, todo, out, progress=False)
    rb = run_sweep(b, todo, out, progress=False)
    assert raos(ra) != raos(rb) and len(list((out / "runs").glob("*.json"))) == 2
    stamps = sorted(p.stat().st_mtime_ns for p in (out / "runs").glob("*.json"))
    capsys.readouterr()
    assert raos(run_sweep(a, todo, out, progress=False)) == raos(ra)      # each reads its own back, nothing is redone
    assert raos(run_sweep(b, todo, out, progress=False)) == raos(rb)
    assert sorted(p.stat().st_mtime_ns for p in (out / "runs").glob("*.json")) == stamps


@pytest.mark.parametrize("damage", ["truncated", "empty", "braces"])
def test_a_damaged_result_file_is_run_again_with_a_warning(coarse_fpso, tmp_path, caplog, damage):
    case, _ = coarse_fpso
    todo = specs([0.45])
    out = tmp_path / "sweep"
    (first,) = run_sweep(case.path, todo, out, progress=False)
    p = stored(out, todo[0])
    text = p.read_text()
    p.write_text({"truncated": text[: len(text) // 2], "empty": "", "braces": "{}"}[damage])
    with caplog.at_level("WARNING"):
        (again,) = run_sweep(case.path, todo, out, progress=False)
    assert [r.message for r in caplog.records if "damaged" in r.getMessage()] != []
    assert raos([again]) == raos([first])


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
    assert [r.spec["omega"] for r in results] == [s.omega for s in todo]
    after = {p.name: p.stat().st_mtime_ns for p in runs.glob("*.json")}
    assert len(after) == len(todo)
    for name, stamp in first.items():
        assert after[name] == stamp                       # not done twice
    # the same sweep on local processes reads everything back
    again = run_sweep(case.path, todo, out, jobs=2, progress=False)
    assert raos(again) == raos(results)


def _close_after(client, cluster, runs, n):
    while len(list(runs.glob("*.json"))) < n:
        time.sleep(0.05)
    client.close()
    cluster.close()


def test_multisine_run_in_a_sweep_gives_the_frequency_domain_rao(coarse_fpso, tmp_path):
    """A one-run RAO as a sweep entry: a periodic white-noise sea on the harmonics of 2 pi / 0.05 s
    (0.30 ... 1.15 rad/s, Hs 2 m), linear tanks at 37 %, 200 s + two periods: the roll and sway RAOs
    within 5 % of the frequency domain's peak at every harmonic whose coherence exceeds 0.9 (most of
    them; measured 3.0 % for sway, 0.2 % for roll), on a coupling step that divides the period; a
    rerun reads the result back."""
    from hybrid.model.setup import Setup, frequency_domain
    from hybrid.studies.sweep import MultisineSpec

    case, db = coarse_fpso
    period = 2 * np.pi / 0.05
    spec = MultisineSpec(2.0, period, (0.29, 1.17), 200.0 + 2 * period, model="linear", fill=0.37)
    assert spec.key.startswith("linear_fill37_h90_ms-hs2-p125.66") and spec.key != specs([0.5])[0].key
    out = tmp_path / "ms"
    (r,) = run_sweep(case.path, [spec], out, progress=False)
    w = r.omega
    rao = r.rao
    coh = r.coherence
    sel = (w > 0.29) & (w < 1.17)
    assert np.allclose(w[sel], 0.05 * np.arange(6, 24))        # the harmonics, no leakage bins between
    fd = frequency_domain(Setup.build(case, fill=0.37, model="linear", db=db), w[sel])
    for i in (1, 3):
        good = coh[sel, i] > 0.9
        assert good.sum() >= 0.8 * good.size
        err = np.abs(rao[sel, i] - fd[:, i])[good].max() / np.abs(fd[:, i]).max()
        assert err < 0.05, (i, err)
    stamp = stored(out, spec).stat().st_mtime_ns
    (back,) = run_sweep(case.path, [spec], out, progress=False)
    assert isinstance(back, IrregularResult) and raos([back]) == raos([r])
    assert np.array_equal(back.coherence, r.coherence) and back.spec == r.spec
    assert stored(out, spec).stat().st_mtime_ns == stamp


def test_one_ctrl_c_stops_a_two_process_sweep_and_a_rerun_does_the_rest(coarse_fpso, tmp_path):
    """Issue 16: Ctrl-C (SIGINT to the whole process group, as a terminal sends it) while
    `hybrid rao --jobs 2` runs: the queue is dropped, the runs in flight are stopped, the command
    exits 130 with one line; the rerun reads back what finished and runs only the rest."""
    import os
    import signal
    import subprocess
    import sys

    case, _ = coarse_fpso
    out = tmp_path / "rao"
    argv = [sys.executable, "-m", "hybrid.cli", "rao", str(case.path), "--domain", "time", "--tank", "linear",
            "--fill", "0.37", "--omega", "0.3:1.1:24", "--jobs", "2", "--out", str(out), "--quiet"]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    runs = out / "runs"
    deadline = time.monotonic() + 300
    while len(list(runs.glob("*.json"))) < 3 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
    at_signal = len(list(runs.glob("*.json")))
    assert proc.poll() is None and at_signal >= 3, "the sweep ended before it could be interrupted"
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)       # a guard against a hang, not a speed limit
    assert proc.returncode == 130
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("interrupted") and "Traceback" not in err
    kept = {p.name: p.stat().st_mtime_ns for p in runs.glob("*.json")}
    assert len(kept) <= at_signal + 2 < 24        # what was queued did not run
    assert not list(runs.glob(".*.tmp"))
    rerun = subprocess.run(argv, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0, rerun.stderr
    after = {p.name: p.stat().st_mtime_ns for p in runs.glob("*.json")}
    assert len(after) == 24 and all(after[n] == t for n, t in kept.items())


def test_a_dask_worker_in_another_directory_writes_to_the_clients_out(coarse_fpso, tmp_path, monkeypatch):
    """Issue 16: a worker started in another directory, a case and an --out given relative to the
    client's directory: every run finishes and its files are in the client's --out."""
    import shutil
    import subprocess
    import sys

    distributed = pytest.importorskip("dask.distributed")
    case, _ = coarse_fpso
    client_dir, worker_dir = tmp_path / "client", tmp_path / "elsewhere"
    (client_dir / "cases").mkdir(parents=True)
    worker_dir.mkdir()
    shutil.copy(case.path, client_dir / "cases" / case.path.name)
    shutil.copy(case.bem_path, client_dir / "cases" / case.bem_path.name)
    monkeypatch.chdir(client_dir)
    todo = specs([0.45, 0.6])
    with distributed.LocalCluster(n_workers=0, processes=True, dashboard_address=None) as cluster:
        worker = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", cluster.scheduler_address,
                                   "--nthreads", "1", "--nworkers", "1", "--no-dashboard"], cwd=worker_dir,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            results = run_sweep(Path("cases") / case.path.name, todo, "out", scheduler=cluster.scheduler_address,
                                progress=False)
        finally:
            worker.terminate()
            worker.wait(timeout=30)
    assert [r.spec["omega"] for r in results] == [0.45, 0.6]
    assert len(list((client_dir / "out" / "runs").glob("*.json"))) == 2
    assert not list(worker_dir.rglob("*.json"))


@pytest.mark.parametrize("address, names", [("tcp://127.0.0.1", "tcp://127.0.0.1"),
                                            ("tcp://127.0.0.1:9", "tcp://127.0.0.1:9")])
def test_a_scheduler_that_cannot_be_reached_is_one_line(coarse_fpso, tmp_path, capsys, address, names):
    from hybrid.cli import main

    case, _ = coarse_fpso
    code = main(["rao", str(case.path), "--domain", "time", "--tank", "linear", "--omega", "0.4:0.5:2",
                 "--scheduler", address, "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(err) == 1 and names in err[0] and "Traceback" not in err[0]


def test_a_scheduler_without_workers_is_reported_not_waited_on(coarse_fpso, tmp_path, monkeypatch):
    import hybrid.studies.sweep as sweep

    distributed = pytest.importorskip("dask.distributed")
    case, _ = coarse_fpso
    monkeypatch.setattr(sweep, "NO_WORKER_WAIT_S", 1.0)
    with distributed.LocalCluster(n_workers=0, processes=True, dashboard_address=None) as cluster:
        with pytest.raises(sweep.SchedulerError, match="has had no worker for 1 s; start one with `dask worker"):
            run_sweep(case.path, specs([0.45]), tmp_path / "o", scheduler=cluster.scheduler_address, progress=False)
