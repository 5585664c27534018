"""`hybrid tank`: validated input, CSV and HDF5 with units, results kept when a run fails."""
import csv
from pathlib import Path

import h5py
import numpy as np
import pytest
import xarray as xr

from hybrid.cli import main
from hybrid.input.case import CaseError
from hybrid.timedomain.tankrun import load_tank_case, run_tank

REF = Path(__file__).parents[1] / "cases" / "tank_sway.toml"


def _quick(tmp_path, **edits):
    text = REF.read_text().replace("cells = [100, 70]", "cells = [20, 14]").replace("duration = 20.0", "duration = 0.5")
    for old, new in edits.items():
        assert old in text, old
        text = text.replace(old, new)
    p = tmp_path / "tank.toml"
    p.write_text(text)
    return p


def test_run_writes_csv_hdf5_and_plot(tmp_path):
    case = _quick(tmp_path)
    out, out_csv = tmp_path / "run.h5", tmp_path / "run.csv"
    assert main(["tank", str(case), "--out", str(out), "--csv", str(out_csv), "--plot", "--quiet"]) == 0
    with open(out_csv) as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["t_s", "eta_1_m", "eta_2_m", "Fh_N_per_m", "Fv_N_per_m", "M_Nm_per_m"]
    assert len(rows) == 1 + 50
    # the file is one labelled dataset on named dimensions, its rows the CSV's to the printed digits
    with xr.open_dataset(out) as ds:
        assert dict(ds.sizes) == {"time": 50, "probe": 2, "pressure_probe": 1, "x": 20, "y": 14, "snapshot_time": 10}
        assert ds.eta.dims == ("time", "probe") and ds.eta.attrs["units"] == "m"
        assert list(ds.probe.values) == ["eta_1", "eta_2"] and list(ds.probe_x.values) == [-0.45, 0.45]
        assert ds.volume_fraction.dims == ("snapshot_time", "x", "y") and ds.time.attrs["units"] == "s"
        vol = ds.liquid_volume.values
        assert np.max(np.abs(vol - vol[0])) < 1e-10 * vol[0]
        assert ds.attrs["input_toml"].startswith("# The reference sway tank") and ds.attrs["complete"]
        series = np.column_stack([ds.time, ds.eta, ds.horizontal_force, ds.vertical_force, ds.moment])
    np.testing.assert_allclose(series, np.array(rows[1:], float), rtol=1e-8, atol=1e-12)
    # the tank sways left first (x = A sin wt): the liquid is left behind and pushes the left wall
    assert np.allclose(series[:, 0], np.arange(1, 51) * 0.01)
    assert series[:, 4].mean() == pytest.approx(-(1000 * 0.35 + 0.35) * 9.81, rel=1e-3)
    assert (tmp_path / "run.png").exists()


def test_pressure_probes_in_csv_and_hdf5_read_the_hydrostatic_pressure_at_rest(tmp_path, capsys):
    """A tank held still (sway amplitude 0): the CSV's p_i_Pa and p_i_max_Pa columns and the HDF5
    series read rho g (h - y) + rho_gas g (H - h) in the liquid, the gas's rho_gas g (H - y) above,
    to 1e-6, and so does each row's sub-step peak (nothing moves); the wetness columns are 1 in
    the liquid, 0 in the gas; the probe positions are in the file with their units; the summary
    names each probe."""
    case = _quick(tmp_path, **{"amplitude = 0.005": "amplitude = 0.0",
                               "probes = [-0.45, 0.45]   # m": "probes = [-0.45, 0.45]\n"
                               "pressure_probes = [[-0.5, 0.0], [0.5, 0.2], [0.1, 0.1], [-0.5, 0.6]]"})
    out, out_csv = tmp_path / "run.h5", tmp_path / "run.csv"
    assert main(["tank", str(case), "--out", str(out), "--csv", str(out_csv), "--plot", "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "p_1: peak" in text and "p_4: peak" in text
    with open(out_csv) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    assert header[6:] == ([f"p_{i}_Pa" for i in range(1, 5)] + [f"p_{i}_max_Pa" for i in range(1, 5)]
                          + [f"p_{i}_wet" for i in range(1, 5)])
    data = np.array(rows[1:], float)
    ys = np.array([0.0, 0.2, 0.1, 0.6])
    exact = np.where(ys < 0.35, 1000.0 * 9.81 * (0.35 - ys) + 1.0 * 9.81 * 0.35, 1.0 * 9.81 * (0.7 - ys))
    assert np.all(np.abs(data[:, 6:10] - exact) <= 1e-6 * exact)
    assert np.all(np.abs(data[:, 10:14] - exact) <= 1e-6 * exact)
    np.testing.assert_array_equal(data[:, 14:], np.tile([1.0, 1.0, 1.0, 0.0], (50, 1)))
    with xr.open_dataset(out) as ds:
        assert ds.pressure.shape == ds.pressure_max.shape == ds.pressure_wet.shape == (50, 4)
        np.testing.assert_allclose(ds.pressure.values, data[:, 6:10], rtol=1e-8)
        np.testing.assert_allclose(np.column_stack([ds.pressure_probe_x, ds.pressure_probe_y]),
                                   [[-0.5, 0.0], [0.5, 0.2], [0.1, 0.1], [-0.5, 0.6]])
        assert ds.pressure_probe_x.attrs["units"] == "m" and ds.pressure.attrs["units"] == "Pa"
    assert (tmp_path / "run.png").exists()


@pytest.mark.parametrize("old,new,match", [
    ("fill_depth_m = 0.35", "fill_depth_m = 0.9", "fill_depth_m"),
    ("fill_depth_m = 0.35", "fill_depth_m = 0.35\nfill_depth = 0.35", "fill_depth"),
    ('dof = "sway"', 'dof = "surge"', "dof: must be one of"),
    ("amplitude = 0.005", "amplitud = 0.005", "amplitude: missing"),
    ("output_interval = 0.01", "output_interval = 0.01\noutput_every = 2", r"unknown key\(s\) output_every"),
    ("probes = [-0.45, 0.45]", "probes = [-0.6]", "outside the tank"),
    ("breadth = 1.0 ", "breadth = -1.0 ", "breadth: must be > 0"),
])
def test_bad_input_is_named(tmp_path, old, new, match):
    with pytest.raises(CaseError, match=match):
        load_tank_case(_quick(tmp_path, **{old: new}))


def test_the_older_key_fill_depth_still_loads(tmp_path):
    old = load_tank_case(_quick(tmp_path, **{"fill_depth_m = 0.35": "fill_depth = 0.30"}))
    assert old["tank"].fill_depth == 0.30


def test_a_failed_run_keeps_what_it_wrote(tmp_path, monkeypatch):
    from vof2d import TankError

    spec = load_tank_case(_quick(tmp_path))
    tank = spec["tank"]
    real = tank.advance
    calls = {"n": 0}

    def failing(*a, **k):
        calls["n"] += 1
        if calls["n"] > 20:
            raise TankError("simulated blow-up")
        return real(*a, **k)

    monkeypatch.setattr(tank, "advance", failing)
    with pytest.raises(TankError):
        run_tank(spec, tmp_path / "r.h5", tmp_path / "r.csv", progress=False)
    with h5py.File(tmp_path / "r.h5") as h:
        assert h["time"].shape[0] == h["eta"].shape[0] == 20 and not h.attrs["complete"]
    assert len((tmp_path / "r.csv").read_text().splitlines()) == 21


def test_roll_and_table_motions_run(tmp_path):
    """A harmonic roll about a centre above the bottom, and the same roll read from a motion table,
    give the same loads (the table is splined; its accelerations follow the sine closely)."""
    w, amp = 3.0, 0.02
    tt = np.linspace(0, 1.0, 401)
    table = tmp_path / "motion.csv"
    np.savetxt(table, np.column_stack([tt, 0 * tt, 0 * tt, amp * np.sin(w * tt)]), delimiter=",",
               header="t,sway,heave,roll", comments="")
    roll = _quick(tmp_path, **{'dof = "sway"': 'dof = "roll"', "amplitude = 0.005": f"amplitude = {amp}",
                               "omega = 4.718": f"omega = {w}", 'start = "inertial-rest"': 'start = "tank-rest"',
                               "centre = [0.0, 0.0]": "centre = [0.0, 0.35]"})
    a = run_tank(load_tank_case(roll), progress=False)["rows"]
    text = roll.read_text()
    start = text.index("[motion]")
    end = text.index("[run]")
    tab = tmp_path / "tab.toml"
    tab.write_text(text[:start] + '[motion]\nkind = "table"\nfile = "motion.csv"\ncentre = [0.0, 0.35]\n\n' + text[end:])
    b = run_tank(load_tank_case(tab), progress=False)["rows"]
    scale = np.max(np.abs(a[:, -1]))
    assert scale > 0.5                                   # the roll moment is there
    assert np.max(np.abs(a[:, -1] - b[:, -1])) < 0.02 * scale
    bad = tmp_path / "bad.toml"
    bad.write_text(tab.read_text().replace("duration = 0.5", "duration = 2.0"))
    with pytest.raises(CaseError, match="beyond the motion table"):
        load_tank_case(bad)
