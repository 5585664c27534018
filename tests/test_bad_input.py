"""Nothing silently wrong (issue 16): every impossible input is refused with one line on stderr
that names the input, and a documented exit code (hybrid.studies.failures.EXIT_CODES); nothing is
computed first. One parametrised test per family: tank files, ship cases, flags, what is given
as the case or the database, output paths."""
import re
from pathlib import Path

import pytest

from hybrid.cli import main

ROOT = Path(__file__).parents[1]
FPSO = ROOT / "cases" / "fpso.toml"
TANK = ROOT / "cases" / "tank_sway.toml"


def one_error_line(capsys):
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert "Traceback" not in err[0]
    return err[0]


def _edited(path, tmp_path, old, new, name="case.toml"):
    text = path.read_text()
    assert re.search(old, text, flags=re.M), old
    p = tmp_path / name
    p.write_text(re.sub(old, new, text, count=1, flags=re.M))
    return p


# ship cases: geometry that cannot be, numbers that are not numbers; `hybrid tanks` reads the
# case and nothing else, so each refusal costs no BEM
@pytest.mark.parametrize("old, new, names", [
    (r"^x_range = \[-49.68, 0.0\]", "x_range = [200.0, 249.68]", "x_range"),                  # outside the hull
    (r"^breadth = 46.92", "breadth = 80.0", "breadth"),                                         # wider than the beam
    (r"^bottom_above_keel = 3.3", "bottom_above_keel = 300.0", "above the deck"),               # above the deck
    (r"^liquid_density = 1000.0", "liquid_density = 1000.0\ny_centre = 60.0", "y_centre 60"),   # off the side
    (r"^name = \"fore\"", "name = \"aft\"", "name 'aft' is already"),                          # two tanks, one name
    (r"^water_depth = inf", "water_depth = 5.0", "water_depth"),                                # sea floor above the keel
    (r"^KG = 12.85", "KG = 12.85\nmass = 1.0e8", "[mass] mass"),                                # does not float
    (r"^KG = 12.85", "KG = 40.0", "KG"),                                                        # above the deck
    (r"^headings_deg = .*$", "headings_deg = [400.0]", "headings_deg"),
    (r"^vof_cells = .*$", "vof_cells = [48.7, 34]", "vof_cells"),
    (r"^wave_amplitude = 1.0", "wave_amplitude = inf", "wave_amplitude"),
    (r"^roll_damping_ratio = 0.10", "roll_damping_ratio = nan", "roll_damping_ratio"),
    (r"^tank_damping_ratio = 0.05", "tank_damping_ratio = 1.5", "tank_damping_ratio"),
    (r"^beam = 63.0", "beam = inf", "beam"),
    (r"^max_duration = 1500.0", "max_duration = inf", "max_duration"),
    (r"^pressure_probes = .*$", "pressure_probes = [[30.0, 1.0]]", "pressure_probes: point 1 (30, 1) m is outside"),
    (r"^pressure_probes = .*$", "pressure_probes = [[1.0]]", "pressure_probes"),
    (r"^pressure_probes = .*$", "pressure_probes = [[23.46, 1.0]]\nimpact_threshold_Pa = -5.0", "impact_threshold_Pa"),
])
def test_a_case_that_cannot_be_is_refused(tmp_path, capsys, old, new, names):
    assert main(["tanks", str(_edited(FPSO, tmp_path, old, new))]) == 2
    assert names in one_error_line(capsys)


# tank files of `hybrid tank` (and the motion tables they name)
GOOD_TABLE = "t,sway,heave,roll\n0,0,0,0\n0.5,0,0,0\n1,0,0,0\n1.5,0,0,0\n"


@pytest.mark.parametrize("old, new, table, names", [
    (r"^breadth = 1.0", "breadth = inf", None, "breadth"),
    (r"^duration = 1.5", "duration = inf", None, "duration"),
    (r"^density = 1.0 *$", "density = 2000.0", None, "gas density"),
    (r"^cells = .*$", "cells = [100000, 100000]", None, "cells"),
    (r"^cells = .*$", "cells = [20.5, 14]", None, "cells"),
    (r"^output_interval = 0.01", "output_interval = 0.04", None, "output_interval"),
    (r"^fill_depth_m = 0.35", "fill_depth_m = -0.35", None, "fill_depth_m"),
    (r"^probes = .*$", "probes = []\npressure_probes = [[0.0, 0.8]]", None, "pressure_probes: point 1 (0, 0.8) m"),
    (r"^probes = .*$", "probes = []\npressure_probes = [[0.0, nan]]", None, "pressure_probes"),
    ("TABLE", None, "t,sway,heave,roll\n0,0,0,0\n0.5,nan,0,0\n1,0,0,0\n1.5,0,0,0\n", "'sway' row 2"),
    ("TABLE", None, "t,sway,heave,roll\n0,0,0,0\n0.5,abc,0,0\n1,0,0,0\n1.5,0,0,0\n", "'sway' row 2"),
    ("TABLE", None, "t,sway,heave,roll\n0,0,0,0\n0.5,0,0\n1,0,0,0\n1.5,0,0,0\n", "not a CSV table"),
    ("TABLE", None, "t,sway,heave,roll\n0,0,0,0\n", "1 row(s)"),
    ("TABLE", None, "t,sway,heave,roll\n", "0 row(s)"),
    ("TABLE", None, b"\x00\x80\xff" * 100, "not a CSV table"),
    ("TABLE", None, "t,sway,heave,roll\n0.2,0,0,0\n0.5,0,0,0\n1,0,0,0\n1.5,0,0,0\n", "starts at t = 0.2"),
])
def test_a_tank_file_that_cannot_be_is_refused(tmp_path, capsys, old, new, table, names):
    text = TANK.read_text().replace("duration = 20.0 ", "duration = 1.5 ")
    if old == "TABLE":
        text = re.sub(r'kind = "harmonic"(.|\n)*?start = "inertial-rest"', 'kind = "table"\nfile = "motion.csv"', text)
        (tmp_path / "motion.csv").write_bytes(table if isinstance(table, bytes) else table.encode())
        p = tmp_path / "tank.toml"
        p.write_text(text)
    else:
        base = tmp_path / "base.toml"
        base.write_text(text)
        p = _edited(base, tmp_path, old, new, "tank.toml")
    assert main(["tank", str(p), "--out", str(tmp_path / "out.h5"), "--quiet"]) == 2
    assert names in one_error_line(capsys)
    assert not (tmp_path / "out.h5").exists()              # refused before any work
    if old == "TABLE":                                     # the same table, well formed, runs
        (tmp_path / "motion.csv").write_text(GOOD_TABLE)
        text = text.replace("cells = [100, 70]", "cells = [12, 8]").replace("duration = 1.5 ", "duration = 0.05 ")
        p.write_text(text)
        assert main(["tank", str(p), "--out", str(tmp_path / "out.h5"), "--quiet"]) == 0


# flags: out of range, NaN, inf; each refused by argparse before the case is read (--animate
# without VOF tanks: as soon as the case is read, before the BEM)
@pytest.mark.parametrize("argv, names", [
    (["run", "CASE", "--omega", "0"], "--omega"),
    (["run", "CASE", "--omega", "nan"], "--omega"),
    (["run", "CASE", "--omega", "0.5", "--gamma", "nan"], "--gamma"),
    (["run", "CASE", "--omega", "0.5", "--gamma", "5"], "--gamma"),
    (["run", "CASE", "--omega", "0.5", "--heading", "nan"], "--heading"),
    (["run", "CASE", "--omega", "0.5", "--heading", "400"], "--heading"),
    (["run", "CASE", "--omega", "0.5", "--tank-damping", "2"], "--tank-damping"),
    (["run", "CASE", "--omega", "0.5", "--amplitude", "inf"], "--amplitude"),
    (["tanks", "CASE", "--fill", "2"], "--fill"),
    (["rao", "CASE", "--jobs", "0"], "--jobs"),
    (["rao", "CASE", "--hs", "-1"], "--hs"),
    (["rao", "CASE", "--periods", "1.5"], "--periods"),
    (["collide", "CASE", "--duration", "-1"], "--duration"),
    (["run", "CASE", "--omega", "0.5", "--snapshots", "0"], "--snapshots"),
    (["run", "CASE", "--omega", "0.5", "--tank", "linear", "--animate"], "--animate and --snapshots draw the VOF"),
])
def test_a_flag_out_of_range_is_refused(capsys, argv, names):
    assert main([str(FPSO) if a == "CASE" else a for a in argv]) == 2
    assert names in one_error_line(capsys)


# what is given as the case, or read from the database: refused in one line, nothing computed
@pytest.mark.parametrize("argv, names", [
    (["rao", "CASE", "--domain", "freq", "--heading", "45"], "heading 45"),
    (["rao", "CASE", "--domain", "freq", "--omega", "0.3:5:5"], "--omega"),
    (["rao", "CASE", "--domain", "freq", "--omega", "0.3:0.2:5"], "--omega"),
    (["run", "DIR", "--omega", "0.5"], "is a directory"),
    (["run", "DB", "--omega", "0.5"], "not a text file"),
    (["irf", "CASE", "--out", "FILE/sub"], "--out"),
    (["run", "CASE", "--omega", "0.5", "--out", "FILE/sub/run.h5"], "--out"),
])
def test_a_case_or_database_that_does_not_fit_is_refused(coarse_fpso, tmp_path, capsys, argv, names):
    case, _ = coarse_fpso
    (tmp_path / "file").write_text("a file, not a folder")
    subs = {"CASE": str(case.path), "DIR": str(case.path.parent), "DB": str(case.bem_path),
            "FILE": str(tmp_path / "file")}
    argv = [subs.get(a, a) for a in argv]
    argv = [a.replace("FILE", str(tmp_path / "file")) for a in argv]
    assert main(argv) == 2
    assert names in one_error_line(capsys)


def test_debug_shows_the_traceback(capsys):
    """--debug anywhere on the line re-raises the failure instead of printing one line."""
    assert main(["tanks", str(FPSO.parent / "nope.toml")]) == 2
    assert "no such case file" in one_error_line(capsys)
    with pytest.raises(Exception, match="no such case file"):
        main(["tanks", str(FPSO.parent / "nope.toml"), "--debug"])


def test_a_damaged_database_is_recomputed_with_a_warning(coarse_fpso, tmp_path, caplog):
    """The BEM cache cut to 5 kB: one warning naming the file, a new BEM run, and the same
    coefficients as before (Capytaine is deterministic on one mesh)."""
    import shutil

    import numpy as np

    from hybrid.hydro.bem import bem_database
    from hybrid.input.case import load_case

    case, db = coarse_fpso
    shutil.copy(case.path, tmp_path / case.path.name)
    (tmp_path / case.bem_path.name).write_bytes(case.bem_path.read_bytes()[:5000])
    copy = load_case(tmp_path / case.path.name)
    with caplog.at_level("WARNING"):
        again, path, computed = bem_database(copy, progress=False)
    assert computed and any(str(path) in r.getMessage() and "unreadable" in r.getMessage() for r in caplog.records)
    np.testing.assert_allclose(again.added_mass, db.added_mass, rtol=1e-10, atol=1e-6 * np.abs(db.added_mass).max())


def test_a_vof_grid_too_large_to_allocate_is_refused_before_any_array():
    from hybrid.input.case import load_case
    from hybrid.input.limits import InputError
    from hybrid.model.tanks import build_tanks

    with pytest.raises(InputError, match=r"vof_cells \[100000, 100000\].*more than this 2D solver takes"):
        build_tanks(load_case(FPSO), 0.18, "vof", vof_cells=(100000, 100000))


def test_a_sweep_whose_runs_all_fail_ends_in_one_line(tmp_path):
    from hybrid.studies.failures import failure
    from hybrid.studies.sweep import RunSpec, SweepError

    failed = {RunSpec(w, model="linear", fill=0.18): "ValueError: something\nover two lines" for w in (0.4, 0.5)}
    code, line = failure(SweepError(failed, 2, tmp_path))
    assert code == 1 and "\n" not in line
    assert line.startswith("2 of 2 runs failed, the first (linear_fill18_h90_w0.4000) with ValueError: something")


def test_a_ship_that_capsizes_is_refused(coarse_fpso, tmp_path, capsys, monkeypatch):
    """KG 35 m on the FPSO (KM about 31 m): refused in one line that names KG when the case is read,
    before any BEM (its hydrostatic bound needs none), instead of integrating a capsize. KG 31.5 m
    passes the bound (KB <= 0.6 T) and is caught by the BEM's C44 < 0 instead."""
    import hybrid.hydro.bem

    case, _ = coarse_fpso
    monkeypatch.setattr(hybrid.hydro.bem, "run_bem", lambda *a, **k: pytest.fail("the BEM ran for a hull that capsizes"))
    p = _edited(case.path, tmp_path, r"^KG = 12.85", "KG = 35.0", "capsized.toml")
    assert main(["run", str(p), "--omega", "0.5", "--tank", "none", "--quiet", "--out", str(tmp_path / "r.h5")]) == 2
    line = one_error_line(capsys)
    assert "capsizes" in line and "KG" in line and not (tmp_path / "r.h5").exists()
    monkeypatch.undo()
    p = _edited(case.path, tmp_path, r"^KG = 12.85", "KG = 31.5", case.path.name)
    assert main(["run", str(p), "--omega", "0.5", "--tank", "none", "--quiet", "--out", str(tmp_path / "r.h5")]) == 2
    line = one_error_line(capsys)
    assert "no roll stiffness" in line and "KG" in line
