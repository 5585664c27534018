"""Every answer right for its flags (issue 24): a flag the command would accept and then not use
is refused in one line before any work; nothing finished is lost or overwritten; a run too short
to judge, a multisine run beyond linear theory and a damaged record are said to be so."""
import json
import re
from pathlib import Path

import h5py
import numpy as np
import pytest

from hybrid.cli import main

ROOT = Path(__file__).parents[1]
FPSO = ROOT / "cases" / "fpso.toml"


def one_error_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


def _edited(path, tmp_path, old, new, name):
    text = path.read_text()
    assert re.search(old, text, flags=re.M), old
    p = tmp_path / name
    p.write_text(re.sub(old, new, text, count=1, flags=re.M))
    return p


# each was a silent fallback: accepted, then ignored or replaced under the flags' label. Refused
# before the BEM (the shipped case has no cache in a fresh clone: a refusal after it would cost
# minutes), so the test runs on the shipped case with run_bem forbidden
@pytest.mark.parametrize("argv, names", [
    (["rao", "CASE", "--tank", "vof", "--fill", "0.18", "--omega", "0.5:0.55:2"], "--domain freq --tank vof"),
    (["rao", "CASE", "--domain", "freq", "--amplitude", "2"], "--amplitude"),
    (["rao", "CASE", "--domain", "freq", "--start", "periodic"], "--start"),
    (["rao", "CASE", "--domain", "freq", "--jobs", "2"], "--jobs"),
    (["rao", "CASE", "--domain", "freq", "--max-duration", "800"], "--max-duration"),
    (["rao", "CASE", "--domain", "time", "--hs", "2"], "--hs"),
    (["rao", "CASE", "--domain", "time", "--periods", "3"], "--periods"),
    (["rao", "CASE", "--domain", "multisine", "--amplitude", "2"], "--amplitude"),
    (["rao", "CASE", "--domain", "multisine", "--jobs", "2"], "--jobs"),
    (["rao", "CASE", "--domain", "time", "--tank", "vof", "--tank-damping-ratio", "0.05"], "--tank-damping-ratio"),
    (["run", "CASE", "--omega", "0.5", "--tank", "rigid", "--tank-damping-ratio", "0.05"], "--tank-damping-ratio"),
    (["run", "CASE", "--omega", "0.5", "--tank", "linear", "--vof-cells", "48", "34"], "--vof-cells"),
    (["run", "CASE", "--omega", "0.5", "--tank", "vof", "--heading", "135"], "--heading 135"),
    (["run", "CASE", "--omega", "0.5", "--tank", "vof", "--snapshots", "100000"], "--snapshots 100000"),
    (["run", "TANKLESS", "--omega", "0.5", "--tank", "vof"], "--tank vof"),
    (["run", "TANKLESS", "--omega", "0.5", "--fill", "0.3"], "fill 0.3"),
])
def test_a_flag_the_command_would_not_use_is_refused_before_the_bem(tmp_path, capsys, monkeypatch, argv, names):
    import hybrid.hydro.bem

    monkeypatch.setattr(hybrid.hydro.bem, "run_bem", lambda *a, **k: pytest.fail("the BEM ran before the refusal"))
    tankless = FPSO.read_text().split("[[tanks]]")[0] + "[simulation]" + FPSO.read_text().split("[simulation]")[1]
    (tmp_path / "tankless.toml").write_text(tankless)
    subs = {"CASE": str(FPSO), "TANKLESS": str(tmp_path / "tankless.toml")}
    assert main([subs.get(a, a) for a in argv] + ["--out", str(tmp_path / "out")]) == 2
    assert names in one_error_line(capsys)
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_the_frequency_domain_of_vof_tanks_is_refused_in_the_api(coarse_fpso):
    """frequency_domain() once dropped VOF tanks (roll 2.4637 deg/m, the rigid answer, as "freq
    (vof)"); linear_response() is the linear tanks' answer in their place, and says so in its name."""
    from hybrid.input.limits import InputError
    from hybrid.model.setup import Setup, frequency_domain, linear_response

    case, db = coarse_fpso
    vof = Setup.build(case, 0.18, "vof", db=db, vof_cells=(24, 17))
    with pytest.raises(InputError, match="no VOF tanks"):
        frequency_domain(vof, [0.5])
    linear = frequency_domain(Setup.build(case, 0.18, "linear", db=db, tank_damping_ratio=vof.tank_damping_ratio), [0.5])
    rigid = frequency_domain(Setup.build(case, 0.18, "rigid", db=db), [0.5])
    assert np.allclose(linear_response(vof, [0.5]), linear, rtol=1e-12)
    assert abs(abs(linear[0, 3]) - abs(rigid[0, 3])) > 0.3 * abs(rigid[0, 3])     # the tanks matter here


def test_lists_and_headings_are_given_the_same_way_everywhere():
    from hybrid.arguments import build_parser

    p = build_parser()
    a = p.parse_args(["compare", "c.toml", "--fill", "0.18", "0.37", "--fill", "0.56", "--heading", "90",
                      "--seas", "head"])
    assert a.fill == [0.18, 0.37, 0.56] and a.seas == ["beam", "head"]
    assert p.parse_args(["tanks", "c.toml", "--fill", "0.18", "0.37"]).fill == [0.18, 0.37]
    run = p.parse_args(["run", "c.toml", "--omega", "0.5", "--vof-cells", "48", "34", "--max-duration", "600"])
    assert run.vof_cells == [48, 34] and run.max_duration == 600.0
    from hybrid.arguments import start_for

    assert start_for("vof") == "periodic" and start_for("linear") == "rest" and start_for("vof", "rest") == "rest"


def test_run_names_never_collide_and_no_run_overwrites_another(coarse_fpso, tmp_path, capsys):
    """--omega 0.60004 once overwrote the finished --omega 0.6 run (omega rounded to 4 decimals in
    the name). Now each has its own file, every input is recorded in it, and an --out that holds
    another run is refused in one line, leaving that run as it was."""
    case, _ = coarse_fpso
    common = [str(case.path), "--fill", "0.18", "--tank", "linear", "--quiet", "--out", str(tmp_path) + "/"]
    assert main(["run", *common, "--omega", "0.6"]) == 0
    assert main(["run", *common, "--omega", "0.60004"]) == 0
    files = sorted(p.name for p in tmp_path.glob("run_*.h5"))
    assert files == ["run_linear_fill18_h90_w0.6000.h5", "run_linear_fill18_h90_w0.60004.h5"]
    first = tmp_path / files[0]
    with h5py.File(first) as h:
        assert h.attrs["input_omega_rad_s"] == 0.6 and h.attrs["complete"]
        assert h.attrs["input_roll_damping_ratio"] == pytest.approx(case.damping.roll_damping_ratio)
        assert h.attrs["input_tank_damping_ratio"] == pytest.approx(case.tank_model.tank_damping_ratio)
        assert h.attrs["input_run_key"] == "linear_fill18_h90_w0.6000" and h.attrs["input_start"] == "rest"
        before = h["x"][()]
    capsys.readouterr()
    assert main(["run", str(case.path), "--fill", "0.18", "--tank", "linear", "--quiet", "--omega", "0.7",
                 "--out", str(first)]) == 2
    assert "holds another run" in one_error_line(capsys)
    with h5py.File(first) as h:
        assert h.attrs["input_omega_rad_s"] == 0.6 and np.array_equal(h["x"][()], before)
    (tmp_path / "notes.h5").write_bytes(b"")        # an empty file is no run: it may be written
    with h5py.File(tmp_path / "other.h5", "w") as h:
        h["data"] = [1.0]
    assert main(["run", str(case.path), "--tank", "none", "--quiet", "--omega", "0.7", "--out",
                 str(tmp_path / "other.h5")]) == 2
    assert "not a run file" in one_error_line(capsys)


def test_a_full_disk_ends_the_run_in_one_line_with_its_rows_kept(coarse_fpso, tmp_path, capsys, monkeypatch):
    """ENOSPC from the second flush on (an injected disk_usage, as a small tmpfs gives it: there
    hybrid run once ended in a segmentation fault after dozens of h5py tracebacks): exit 1, one
    line naming the file and what it holds; the file reads back with the rows of the first flush
    and complete = False."""
    import shutil

    case, _ = coarse_fpso
    calls = {"n": 0}
    real = shutil.disk_usage

    def filling_up(path):
        calls["n"] += 1
        u = real(path)
        return u if calls["n"] <= 2 else type(u)(u.total, u.total - 1000, 1000)
    monkeypatch.setattr(shutil, "disk_usage", filling_up)
    out = tmp_path / "run.h5"
    code = main(["run", str(case.path), "--omega", "0.6", "--fill", "0.18", "--tank", "linear", "--quiet", "--out",
                 str(out)])
    line = one_error_line(capsys)
    assert code == 1 and str(out) in line and "no room on the disk" in line and "rows up to t =" in line
    with h5py.File(out) as h:
        assert not h.attrs["complete"] and h["time"].shape[0] == 2000 and np.all(np.isfinite(h["x"][()]))


def test_a_run_too_short_to_judge_is_not_settled(coarse_fpso, tmp_path, capsys):
    """max_duration 0.5 s once gave "settled: True" and a roll of 1e-4 deg/m (about 1.7 in truth)."""
    case, _ = coarse_fpso
    out = tmp_path / "short.h5"
    assert main(["run", str(case.path), "--omega", "0.6", "--fill", "0.18", "--tank", "linear", "--quiet",
                 "--max-duration", "0.5", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "not settled, too short to judge" in printed
    with h5py.File(out) as h:
        assert not h.attrs["settled"] and h.attrs["input_max_duration_s"] == 0.5


def test_a_multisine_run_beyond_linear_theory_is_marked_implausible(coarse_fpso, tmp_path, capsys):
    """--domain multisine --hs 1e3 once exited 0 with a roll of 508 deg in its record."""
    case, _ = coarse_fpso
    code = main(["rao", str(case.path), "--domain", "multisine", "--hs", "1000", "--fill", "0.37", "--tank", "linear",
                 "--omega", "0.3:0.9:13", "--periods", "1", "--quiet", "--out", str(tmp_path / "ms")])
    err = capsys.readouterr().err
    assert code == 3 and "IMPLAUSIBLE in the multisine run: roll reached" in err
    (record,) = (tmp_path / "ms" / "runs").glob("*.json")
    assert json.loads(record.read_text())["implausible"].startswith("roll reached")


def test_an_emptied_history_is_run_again_with_a_warning(coarse_fpso, tmp_path, caplog):
    """A run whose .h5 was cut to 0 bytes was read back as finished; now it is redone (a warning
    naming the file), and the curve is the same."""
    from hybrid.model.setup import Setup
    from hybrid.studies.curves import rao_curve

    case, db = coarse_fpso
    setup = Setup.build(case, 0.37, "linear", db=db)
    w = np.array([0.5, 0.6])
    _, first, _, _ = rao_curve(setup, "time", w, tmp_path, progress=False)
    victim = sorted((tmp_path / "runs").glob("*.h5"))[0]
    victim.write_bytes(b"")
    kept = sorted((tmp_path / "runs").glob("*.h5"))[1]
    stamp = kept.stat().st_mtime_ns
    with caplog.at_level("WARNING"):
        _, again, _, _ = rao_curve(setup, "time", w, tmp_path, progress=False)
    assert any(str(victim) in r.getMessage() and "running it again" in r.getMessage() for r in caplog.records)
    assert kept.stat().st_mtime_ns == stamp and victim.stat().st_size > 0
    np.testing.assert_allclose(again, first, rtol=1e-12)


def test_peaks_come_from_the_samples_and_wiggles_are_not_peaks():
    """peaks.csv once put a peak at 0.610 rad/s, 2.469 deg/m, above every sample (2.320 at 0.58),
    from a parabola, and listed 0.002 deg/m wiggles at 1.15 rad/s as peaks."""
    from hybrid.analysis.rao import peaks_and_troughs

    w = np.round(np.arange(0.30, 1.21, 0.03), 4)
    a = 2.4 / (1 + ((w - 0.61) / 0.06) ** 2) + 0.3
    a[w > 1.1] += 0.002 * np.sin(40 * w[w > 1.1])            # noise-level wiggles near the end
    peaks, troughs = peaks_and_troughs(w, a)
    assert len(peaks) == 1 and not troughs
    wp, ap, dw = peaks[0]
    k = int(np.argmax(a))
    assert (wp, ap) == (w[k], a[k]) and dw == pytest.approx(0.03)
    assert w[0] <= wp <= w[-1] and ap <= a.max()


def test_a_byte_order_mark_and_overlapping_tanks(tmp_path):
    """A case saved with a UTF-8 BOM once gave "Invalid statement (at line 1, column 1)"; two tanks
    overlapping by 40 m were accepted."""
    from hybrid.input.case import CaseError, load_case

    (tmp_path / "bom.toml").write_bytes(b"\xef\xbb\xbf" + FPSO.read_bytes())
    assert [t.name for t in load_case(tmp_path / "bom.toml").tanks] == ["aft", "fore"]
    p = _edited(FPSO, tmp_path, r"^x_range = \[0.0, 56.62\]", "x_range = [-40.0, 16.62]", "overlap.toml")
    with pytest.raises(CaseError, match=r"overlaps tank 'aft' .* by 40 m along x"):
        load_case(p)


def test_the_recompute_line_explains_against_the_newest_result(tmp_path):
    """The provenance line once gave reasons against an older unrelated file ("the case changed,
    the database changed" when only the database had)."""
    import os

    from hybrid.studies.provenance import Provenance, stale_reason

    now = Provenance("case-b", "db-2", "p")
    for name, prov, age in (("old", Provenance("case-a", "db-1", "p"), 100), ("new", Provenance("case-b", "db-1", "p"), 0)):
        f = tmp_path / f"run_{name:0<12}.json"
        f.write_text(json.dumps({"provenance": prov.to_json()}))
        os.utime(f, ns=(f.stat().st_mtime_ns - age * 10**9,) * 2)
    assert stale_reason(tmp_path, "run", now) == "the hydrodynamic database changed"


def test_sigterm_stops_a_parallel_sweep_and_its_workers(coarse_fpso, tmp_path):
    """SIGTERM to `hybrid rao --jobs 2` once left its workers running to the end of their runs. Now
    the command stops them, says so in one line (exit 130) and keeps what finished."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import psutil

    case, _ = coarse_fpso
    out = tmp_path / "sweep"
    cmd = [sys.executable, "-m", "hybrid.cli", "rao", str(case.path), "--domain", "time", "--tank", "vof",
           "--vof-cells", "24", "17", "--fill", "0.37", "--omega", "0.4:0.9:6", "--jobs", "2", "--quiet",
           "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    parent = psutil.Process(proc.pid)
    deadline = time.time() + 120
    while time.time() < deadline and len(parent.children(recursive=True)) < 2:
        time.sleep(0.2)
    workers = parent.children(recursive=True)
    assert len(workers) >= 2, "the sweep never started its workers"
    time.sleep(3.0)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("interrupted"), lines
    _, alive = psutil.wait_procs(workers, timeout=10)
    assert not alive, f"{len(alive)} worker(s) still running after SIGTERM"
    for record in (out / "runs").glob("*.json"):            # what finished is whole
        assert json.loads(record.read_text())["settled"] in (True, False)
