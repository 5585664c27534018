"""`hybrid tanks`, `hybrid rao`, `hybrid run` end to end, and their errors."""
import json
import re
from pathlib import Path

import h5py
import numpy as np
import pytest

from hybrid.cli import main
from hybrid.timedomain.recorded import axis_labels

ROOT = Path(__file__).parents[1]


def test_tanks_prints_table_one(capsys):
    assert main(["tanks", str(ROOT / "cases" / "fpso.toml")]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = {ln.split()[0]: ln.split()[1:] for ln in lines if ln.strip().endswith("4.06")}
    assert rows["18%"][:3] == ["0.493", "0.467", "0.412"]
    assert rows["37%"][:3] == ["0.660", "0.629", "0.562"]
    assert rows["56%"][:3] == ["0.741", "0.711", "0.644"]


def _number(v):
    try:
        return float(v)
    except ValueError:                 # an empty cell (not applicable) or text such as vof_cells 24x17
        return np.nan


def read_csv(path):
    lines = Path(path).read_text().splitlines()
    return lines[0].split(","), np.array([[_number(v) for v in ln.split(",")] for ln in lines[1:]])


def test_rao_time_domain_resumes_and_matches_frequency_domain(coarse_fpso, tmp_path, capsys):
    case, _ = coarse_fpso
    fd_dir, td_dir = tmp_path / "fd", tmp_path / "td"
    common = [str(case.path), "--fill", "0.37", "--tank", "linear", "--omega", "0.4:0.8:3", "--quiet"]
    assert main(["rao", *common, "--domain", "freq", "--out", str(fd_dir)]) == 0
    assert main(["rao", *common, "--domain", "time", "--out", str(td_dir), "--jobs", "2"]) == 0
    header, fd = read_csv(fd_dir / "rao.csv")
    _, td = read_csv(td_dir / "rao.csv")
    assert header[:3] == ["omega_rad_s", "surge_m_per_m", "surge_phase_deg"] and "roll_deg_per_m" in header
    k = header.index("roll_deg_per_m")
    assert np.abs(td[:, k] - fd[:, k]).max() < 0.02 * fd[:, k].max()
    assert (td_dir / "rao.png").exists()
    runs = sorted((td_dir / "runs").glob("*.h5"))
    assert len(runs) == 3
    with h5py.File(runs[0]) as h:
        assert h.attrs["complete"] and h["x"].attrs["units"].startswith("m | rad")
        assert h["tank_load"].shape[1:] == (2, 6)
    # a rerun does not redo finished frequencies: delete one and only that one is run again
    stamp = {p.name: p.stat().st_mtime_ns for p in runs}
    (td_dir / "runs" / runs[1].name).unlink()
    (td_dir / "runs" / runs[1].name.replace(".h5", ".json")).unlink()
    assert main(["rao", *common, "--domain", "time", "--out", str(td_dir)]) == 0
    after = {p.name: p.stat().st_mtime_ns for p in sorted((td_dir / "runs").glob("*.h5"))}
    assert after[runs[0].name] == stamp[runs[0].name] and after[runs[2].name] == stamp[runs[2].name]
    assert runs[1].name in after
    _, td2 = read_csv(td_dir / "rao.csv")
    np.testing.assert_allclose(td2, td, rtol=1e-9)
    # the curve is one dataset too, in Capytaine's layout and time convention (exp(-i w t): the phase
    # is minus the CSV's), read back by Capytaine's own merge of the complex parts
    import xarray as xr
    from capytaine.io.xarray import merge_complex_values

    with xr.open_dataset(td_dir / "rao.nc") as ds:
        assert ds.RAO.dims == ("omega", "wave_direction", "radiating_dof", "complex")
        assert ds.omega.attrs["units"] == "rad/s" and ds.RAO.attrs["units"] == "m/m | rad/m"
        assert float(ds.wave_direction[0]) == pytest.approx(np.pi / 2) and list(ds.state.values) == ["settled"] * 3
        rao = merge_complex_values(ds).RAO.isel(wave_direction=0)
        assert np.iscomplexobj(rao.values) and ds.attrs["tank_model"] == "linear" and ds.attrs["fill"] == 0.37
        roll = rao.sel(radiating_dof="Roll").values
        np.testing.assert_allclose(np.degrees(abs(roll)), td2[:, k], rtol=1e-7)
        p = header.index("roll_phase_deg")
        np.testing.assert_allclose(-np.degrees(np.angle(roll)), td2[:, p], atol=1e-5)
    # and WAMIT's .4 motion RAO file: PER BETA I Mod Pha Re Im, ULEN 1 m, exp(+i w t) as the CSV's
    four = np.loadtxt(td_dir / "rao.4")
    assert four.shape == (3 * 6, 7) and np.all(four[:, 1] == 90.0)
    roll4 = four[four[:, 2] == 4]
    np.testing.assert_allclose(2 * np.pi / roll4[:, 0], td2[:, 0], rtol=1e-6)
    np.testing.assert_allclose(np.degrees(roll4[:, 3]), td2[:, k], rtol=1e-6)
    np.testing.assert_allclose(roll4[:, 4], td2[:, p], atol=1e-4)
    # and an OrcaFlex vessel type's displacement RAOs: deg/m, phases leading the crest as the CSV's
    from irf.writers import read_orcaflex_raos

    w_orca, heads, rao_orca = read_orcaflex_raos(td_dir / "rao.yml")
    assert heads.tolist() == [90.0] and rao_orca.shape == (3, 1, 6)
    np.testing.assert_allclose(w_orca, td2[:, 0], rtol=1e-9)
    # to the CSV's 8 significant digits (its rounding is up to 5e-8 of a value)
    np.testing.assert_allclose(np.degrees(np.abs(rao_orca[:, 0, 3])), td2[:, k], rtol=6e-8)
    np.testing.assert_allclose(np.degrees(np.angle(rao_orca[:, 0, 3])), td2[:, p], atol=1e-6)


def test_run_writes_history_and_plot(coarse_fpso, tmp_path, capsys):
    case, _ = coarse_fpso
    out = tmp_path / "run.h5"
    assert main(["run", str(case.path), "--omega", "0.6", "--fill", "0.18", "--tank", "linear", "--out", str(out),
                 "--plot", "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "roll" in text and "deg/m" in text and "settled: its last windows agree" in text
    with h5py.File(out) as h:
        assert h.attrs["input_omega_rad_s"] == 0.6 and h["time"].shape[0] == h["x"].shape[0] > 1000
        assert axis_labels(h, "probe") == ["aft_eta_port_m", "aft_eta_aft_m", "fore_eta_port_m", "fore_eta_aft_m"]
    assert out.with_suffix(".png").exists()


@pytest.mark.parametrize("argv, message", [
    (["--omega", "0.3:0.2:5"], "START < STOP"),
    (["--omega", "abc"], "START:STOP:N"),
    (["--fill", "1.2"], "--fill-fraction/--fill: must be in (0, 1), got 1.2"),
])
def test_bad_input_gives_one_clear_error(coarse_fpso, argv, message, capsys):
    case, _ = coarse_fpso
    assert main(["rao", str(case.path), "--domain", "freq", "--tank", "linear", *argv]) == 2
    assert message in capsys.readouterr().err


def test_compare_four_ways(coarse_fpso, tmp_path):
    """The four curves per filling and seas (and in beam seas the fifth, one multisine VOF run on
    0.40 ... 0.80 rad/s), the CSV of all of them and the peak table; the time-domain linear points
    lie on the frequency-domain linear curve, the multisine VOF curve on the regular VOF points."""
    from hybrid.studies.compare import compare

    case, _ = coarse_fpso
    grid = {"beam": [0.45, 0.6], "head": [0.5], "cells": (24, 17), "multisine": {"beam": (0.05, 0.40, 0.80)}}
    pngs, table, implausible, _ = compare(case, fills=[0.56], out=tmp_path, jobs=2, grid=grid, progress=False)
    assert implausible == []                  # 1 m waves: every run within what linear theory allows
    assert sorted(p.split("/")[-1] for p in pngs) == ["pitch_head_fill56.png", "roll_beam_fill56.png"]
    lines = (tmp_path / "curves.csv").read_text().splitlines()
    assert lines[0] == ("seas,fill,way,omega_rad_s,amplitude_deg_per_m,phase_deg,settled,state,uncertainty_deg_per_m,"
                        "wave_amplitude_m,hs_m,vof_cells")
    rows = [ln.split(",") for ln in lines[1:]]
    # the same rows as one dataset on (seas, fill, way, omega), NaN where a way has no point
    import xarray as xr

    with xr.open_dataset(tmp_path / "curves.nc") as ds:
        assert ds.amplitude.dims == ("seas", "fill", "way", "omega") and ds.amplitude.attrs["units"] == "deg/m"
        assert list(ds.dof.values) == ["roll", "pitch"] and list(ds.fill.values) == [0.56]
        for r in rows:
            way = ds.sel(seas=r[0], fill=float(r[1]), way=r[2]).dropna("omega", subset=["amplitude"])
            at = way.sel(omega=float(r[3]), method="nearest")
            assert abs(float(at.omega) - float(r[3])) <= 1e-5 * float(r[3])        # the CSV's 5 digits
            assert abs(float(at.amplitude) - float(r[4])) <= 1e-5 * max(float(r[4]), 1e-3) and str(at.state.values) == r[7]
        assert int(ds.amplitude.notnull().sum()) == len(rows)
    # every row says what made it: the regular runs' 1 m amplitude, the multisine's Hs, the VOF grid
    assert {r[9] for r in rows if r[2] in ("TD linear", "TD VOF")} == {"1"}
    assert {(r[9], r[10]) for r in rows if r[2] == "TD VOF multisine"} == {("", "4")}
    assert {r[11] for r in rows if "VOF" in r[2]} == {"24x17"} and {r[11] for r in rows if "VOF" not in r[2]} == {""}
    # a run's state is its record's, and one with its answer is settled or a beating run's known mean
    states = {(round(r["omega_rad_s"], 5), r["spec"]["model"], r["spec"]["heading_deg"]): r["state"]
              for r in records if "state" in r} if (records := [json.loads(p.read_text()) for p in
                                                                (tmp_path / "runs").glob("*.json")]) else {}
    for r in rows:
        if r[2] in ("TD linear", "TD VOF"):
            st = states[(round(float(r[3]), 5), "linear" if r[2] == "TD linear" else "vof",
                         90.0 if r[0] == "beam" else 180.0)]
            assert r[7] == st and (r[6] == "0" or st in ("settled", "beating"))
    # the frequency-domain and multisine curves are settled by nature; a run's flag is its record's
    assert {r[6] for r in rows if r[2] in ("FD frozen", "FD linear", "TD VOF multisine")} == {"1"}
    records = [json.loads(p.read_text()) for p in (tmp_path / "runs").glob("*.json")]
    flags = {(round(r["omega_rad_s"], 5), r["spec"]["model"], r["spec"]["heading_deg"]): str(int(r["settled"]))
             for r in records if "settled" in r}
    for r in rows:
        if r[2] in ("TD linear", "TD VOF"):
            model = "linear" if r[2] == "TD linear" else "vof"
            assert r[6] == flags[(round(float(r[3]), 5), model, 90.0 if r[0] == "beam" else 180.0)]
    ways = {(r[0], r[2]) for r in rows}
    assert ways == {(s, w) for s in ("beam", "head") for w in ("FD frozen", "FD linear", "TD linear", "TD VOF")} | {
        ("beam", "TD VOF multisine")}
    ms = {round(float(r[3]), 5): float(r[4]) for r in rows if r[2] == "TD VOF multisine"}
    assert sorted(ms) == [round(0.05 * k, 5) for k in range(8, 17)]
    vof = {float(r[3]): float(r[4]) for r in rows if r[0] == "beam" and r[2] == "TD VOF"}
    # at 56 % the sloshing answers nearly linearly: one run of all frequencies and the regular runs
    # agree: within 1 % of the peak (measured 0.2 % and 0.2 % at 0.45 and 0.6 rad/s)
    for w, a in vof.items():
        assert abs(ms[round(w, 5)] - a) < 0.01 * max(ms.values()), (w, ms[round(w, 5)], a)
    fd = {float(r[3]): float(r[4]) for r in rows if r[0] == "beam" and r[2] == "FD linear"}
    td = {float(r[3]): float(r[4]) for r in rows if r[0] == "beam" and r[2] == "TD linear"}
    peak = max(fd.values())
    for w, a in td.items():
        assert abs(a - fd[round(w, 5)]) < 0.02 * peak, (w, a, fd[round(w, 5)])
    assert (tmp_path / "peaks.csv").read_text().startswith(
        "seas,dof,fill,way,kind,omega_rad_s,amplitude_deg_per_m,settled,state,uncertainty_deg_per_m,"
        "omega_resolution_rad_s")


def test_rao_multisine_one_run_matches_frequency_domain(coarse_fpso, tmp_path, capsys):
    """`hybrid rao --domain multisine`: one run on the --omega grid's harmonics (0.4 ... 1.0 rad/s,
    0.05 apart: period 125.7 s), linear tanks at 18 %: the roll column of rao.csv within 3 % of the
    frequency domain's peak where the coherence column exceeds 0.9; a bad --hs is one clear error."""
    case, _ = coarse_fpso
    fd_dir, ms_dir = tmp_path / "fd", tmp_path / "ms"
    common = [str(case.path), "--fill", "0.18", "--tank", "linear", "--omega", "0.4:1.0:13"]
    assert main(["rao", *common, "--domain", "freq", "--out", str(fd_dir), "--quiet"]) == 0
    assert main(["rao", *common, "--domain", "multisine", "--out", str(ms_dir)]) == 0
    assert "13 harmonics 0.05 rad/s apart, 0.4 to 1 rad/s (the multiples of the spacing; period 125.7 s), Hs 4 m" \
        in capsys.readouterr().out
    header, fd = read_csv(fd_dir / "rao.csv")
    h2, ms = read_csv(ms_dir / "rao.csv")
    k, c = header.index("roll_deg_per_m"), h2.index("roll_coherence")
    np.testing.assert_allclose(ms[:, 0], fd[:, 0], atol=1e-9)
    good = ms[:, c] > 0.9
    assert good.sum() >= 10
    assert np.abs(ms[good, k] - fd[good, k]).max() < 0.03 * fd[:, k].max()
    assert main(["rao", *common, "--domain", "multisine", "--hs", "-1", "--quiet"]) == 2
    assert "argument --hs: must be > 0, got -1.0 (m)" in capsys.readouterr().err


def test_a_run_beyond_linear_theory_is_marked_implausible(coarse_fpso, tmp_path, capsys):
    """Issue 16: a 100 m wave at the roll resonance rolls the ship through 200+ degrees; the run
    finishes, its record and printed table say IMPLAUSIBLE, and the exit code is 3. The same run in
    a 1 m wave is plausible (exit 0)."""
    case, _ = coarse_fpso
    common = ["run", str(case.path), "--omega", "0.5", "--tank", "none", "--quiet"]
    assert main([*common, "--amplitude", "100", "--out", str(tmp_path / "big.h5")]) == 3
    out = capsys.readouterr().out
    assert "IMPLAUSIBLE: roll reached" in out
    with h5py.File(tmp_path / "big.h5") as h:
        assert h.attrs["implausible"].startswith("roll reached")
    assert main([*common, "--amplitude", "1", "--out", str(tmp_path / "small.h5")]) == 0
    assert "IMPLAUSIBLE" not in capsys.readouterr().out
    with h5py.File(tmp_path / "small.h5") as h:
        assert h.attrs["implausible"] == ""


def test_run_with_vof_tanks_records_pressures_and_animates(coarse_fpso, tmp_path, capsys):
    """`hybrid run --tank vof --animate --snapshots 3` on 24 x 17 sections for 100 s at 0.58 rad/s
    and 18 %: the HDF5 holds each tank's probe pressures (value and sub-step peak, in Pa) and the
    frames; at t = 0, the ship at rest, the wall's foot reads the hydrostatic pressure of the
    filling (and the gas above it) to 1e-6; the GIF has 24 frames a period over the last 3
    periods, in time order; the pressure and extremes figures and 3 PNG frames are written; the
    probes below the still level (5.8 m) are wet at t = 0, those above dry, and the roof's two
    stay dry all run: they report no impacts ("never wet"); the record exposes the same
    pressures and the frames (the Python API)."""
    from PIL import Image

    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.timedomain.runs import run_regular

    case, _ = coarse_fpso
    text = case.path.read_text().replace("vof_cells = [96, 68]", "vof_cells = [24, 17]").replace(
        "max_duration = 1500.0", "max_duration = 100.0")
    path = case.path.with_name("fpso_coarse_vof.toml")
    path.write_text(text)
    (case.path.with_name("fpso_coarse_vof.bem.h5")).write_bytes(case.path.with_suffix(".bem.h5").read_bytes())
    out = tmp_path / "run.h5"
    assert main(["run", str(path), "--omega", "0.58", "--fill", "0.18", "--tank", "vof", "--animate",
                 "--snapshots", "3", "--out", str(out), "--quiet", "--start", "rest"]) == 0
    printed = capsys.readouterr().out
    assert "aft_p1: peak" in printed and "fore_p7: peak" in printed
    assert re.search(r"aft_p7: peak [^;]*; never wet, no impacts", printed)
    with h5py.File(out) as h:
        names = axis_labels(h, "pressure_probe")
        assert names[:2] == ["aft_p1", "aft_p2"] and len(names) == 14
        assert h["pressure"].attrs["units"].startswith("Pa") and h["pressure"].shape == h["pressure_max"].shape
        p0 = h["pressure"][0]
        wet = h["pressure_wet"][()]
        np.testing.assert_array_equal(wet[0, [0, 1, 7, 8]], 1.0)
        np.testing.assert_array_equal(wet[0, [3, 4, 5, 6, 10, 11, 12, 13]], 0.0)
        assert wet[:, [5, 6, 12, 13]].max() < 0.5
        frames = h["frames/recent"]
        assert frames["c_aft"].shape == (72, 24, 17) and np.all(np.diff(frames["t"][()]) > 0)
        assert "largest_heel" in h["frames"]
        # each section's extremes frame is the instant of its own largest wall pressure, not the other tank's
        for k, tank in enumerate(("aft", "fore")):
            own = h["pressure_max"][:, 7 * k:7 * k + 7]
            f = h[f"frames/largest_pressure_{tank}"]
            assert f["pressure_max"][0, 7 * k:7 * k + 7].max() == own.max()
            assert f["t"][0] == h["time"][int(np.argmax(own.max(axis=1)))]
    depth, height = 0.18 * 32.23, 32.23
    hydro = 1000.0 * 9.81 * depth + 1.0 * 9.81 * (height - depth)
    assert abs(p0[0] - hydro) < 1e-6 * hydro and abs(p0[7] - hydro) < 1e-6 * hydro
    gif = Image.open(out.with_suffix(".gif"))
    assert gif.n_frames == 72
    for name in ("run_pressure.png", "run_extremes.png", "run_frame_01.png", "run_frame_03.png"):
        assert (tmp_path / name).exists(), name
    # the API: the same run, stopped at 40 s, gives the same pressure histories and keeps its frames
    setup = Setup.build(load_case(path), 0.18, "vof")
    res = run_regular(setup, 0.58, frames=24, max_duration=40.0)
    t, value, peak = res.pressures["aft_p1"]
    assert value[0] == pytest.approx(hydro, rel=1e-6)
    roof = {s.name: s for s in res.impacts()}["fore_p6"]
    assert roof.wet is False and roof.impacts == []
    with h5py.File(out) as h:
        np.testing.assert_allclose(value, h["pressure"][:len(value), 0], rtol=1e-12)
    assert len(res.frames.recent) == 72 and all(f is not None for f in res.frames.largest_pressure)
    assert res.impacts()[0].name == "aft_p1"
