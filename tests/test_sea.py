"""`hybrid sea`: a sea state's realisations and their statistics. With linear tanks the time
domain's std of roll and heave equals the frequency domain's sqrt(int |RAO|^2 S dw) within its
sampling interval; a realisation rerun alone is the same to the bit; bad input is one line."""
import csv
import math
from pathlib import Path

import h5py
import numpy as np
import pytest

from hybrid.cli import main
from hybrid.model.seastate import SeaState, components_for, seed_of
from hybrid.model.waves import jonswap

CASE = str(Path(__file__).resolve().parents[1] / "cases" / "fpso.toml")


@pytest.fixture(scope="module")
def linear_sea(tmp_path_factory):
    out = tmp_path_factory.mktemp("sea")
    code = main(["sea", CASE, "--hs", "2", "--tp", "12", "--tank", "linear", "--fill", "0.37", "--seeds", "3",
                 "--duration", "1800", "--jobs", "2", "--out", str(out), "--quiet"])
    assert code == 0
    with open(out / "statistics.csv", newline="") as f:
        rows = {r["quantity"]: r for r in csv.DictReader(f)}
    return out, rows


@pytest.mark.parametrize("quantity", ["roll_deg", "heave_m"])
def test_linear_tanks_time_domain_std_is_the_spectral_std(linear_sea, quantity):
    _, rows = linear_sea
    r = {k: float(v) for k, v in rows[quantity].items() if k not in ("quantity", "unit", "note")}
    assert r["std_lo"] <= r["spectral_std"] <= r["std_hi"], r
    assert abs(r["std"] / r["spectral_std"] - 1) < 0.08, r
    # the most probable maxima of a linear sea: the routes agree with Rayleigh's within their intervals
    for route in ("weibull", "gumbel"):
        assert r[f"mpm_{route}_lo"] <= r["mpm_rayleigh"] <= r[f"mpm_{route}_hi"], (route, r)


def test_the_command_writes_its_table_and_figures(linear_sea):
    out, rows = linear_sea
    for name in ("statistics.csv", "spectra.png", "exceedance.png", "gumbel.png", "return_level.png",
                 "mpm_vs_seeds.png"):
        assert (out / name).stat().st_size > 0, name
    # beam seas: pitch and surge are not excited, the free sway is marked as drifting
    assert "pitch_deg" not in rows and "surge_m" not in rows
    assert rows["sway_m"]["note"].startswith("no restoring")
    assert set(rows) >= {"roll_deg", "heave_m", "aft_eta_port_m", "fore_eta_port_m"}


def test_a_realisation_rerun_alone_is_the_same_to_the_bit(linear_sea, tmp_path):
    out, _ = linear_sea
    root = np.random.SeedSequence(1).spawn(3)
    assert np.array_equal(seed_of(1, 2).generate_state(8), root[2].generate_state(8))
    # the third seed alone, in this process (the command ran it in a pool worker), in a folder of its own
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.studies.sea import specs_for
    from hybrid.studies.sweep import run_sweep

    setup = Setup.build(load_case(CASE), fill=0.37, model="linear", progress=False)
    spec = specs_for(SeaState(2.0, 12.0), setup, seeds=3, duration=1800.0, entropy=1)[2]
    alone = tmp_path / "alone"
    run_sweep(CASE, [spec], alone, progress=False)
    (a,) = (alone / "runs").glob(f"{spec.key}_*.h5")
    (b,) = (out / "runs").glob(f"{spec.key}_*.h5")
    with h5py.File(a) as fa, h5py.File(b) as fb:
        xa, xb = fa["x"][:], fb["x"][:]
        assert np.array_equal(fa["eta"][:], fb["eta"][:])
        # sway, heave, roll and yaw to the bit; surge and pitch, which a beam sea does not excite,
        # are round-off (1e-16 m, 1e-18 rad) that differs in its last bits between a pool worker
        # and this process
        assert np.array_equal(xa[:, [1, 2, 3, 5]], xb[:, [1, 2, 3, 5]])
        assert np.abs(xa[:, [0, 4]]).max() < 1e-12 and np.abs(xa[:, [0, 4]] - xb[:, [0, 4]]).max() < 1e-24
    (c,) = (out / "runs").glob(f"{spec.key.replace('-r2', '-r1')}_*.h5")
    with h5py.File(a) as fa, h5py.File(c) as fc:
        assert not np.array_equal(fa["eta"][:], fc["eta"][:])


def test_a_spectrum_file_carries_its_own_height_and_the_record_does_not_repeat(tmp_path):
    w = np.linspace(0.2, 2.0, 200)
    p = tmp_path / "s.csv"
    p.write_text("omega_rad_s,S_m2s_per_rad\n" + "\n".join(f"{a},{b}" for a, b in zip(w, jonswap(w, 3.0, 10.0))))
    sea = SeaState.from_file(p)
    assert sea.significant_height == pytest.approx(3.0, rel=0.01)
    assert sea.peak_period == pytest.approx(10.0, rel=0.01)
    lo, hi, kept = sea.band([0.05, 1.8])
    n = components_for(10800.0, (lo, hi))
    assert 2 * math.pi / ((hi - lo) / n) >= 10800.0 and kept > 0.99


def test_the_fpso_s_3_hour_sea_needs_2584_components_over_0_297_to_1_8_rad_s():
    """The figures docs/cli.md quotes: Tp 12 s, the band where S exceeds 1e-4 of its peak inside the
    FPSO database's 0.05-1.8 rad/s, the bins no wider than 2 pi / 10800 s."""
    lo, hi, kept = SeaState(2.0, 12.0).band([0.05, 1.8])
    assert (round(lo, 3), hi) == (0.297, 1.8) and components_for(10800.0, (lo, hi)) == 2584
    assert round(100 * kept, 2) == 99.43


def test_the_design_wave_gives_its_target_through_the_linear_time_domain():
    """The MLER wave is built from the frequency domain's RAO to give a roll of `target` at t0; the
    Cummins time domain with linear tanks, an independent model of the same ship, must give it back
    (to the TD-FD agreement of a transient group, here 2 %) at t0 and within a tenth of a period."""
    from hybrid.input.case import load_case
    from hybrid.model.setup import Setup
    from hybrid.timedomain.design_wave import run_design_wave

    setup = Setup.build(load_case(CASE), fill=0.37, model="linear", progress=False)
    sea = SeaState(4.0, 12.0)
    target = math.radians(3.0)
    t0, h, peak, _ = run_design_wave(setup, sea, 3, target)
    assert peak == pytest.approx(target, rel=0.02)
    k = int(np.argmax(np.abs(h["x"][:, 3]) * (np.abs(h["time"] - t0) <= 12.0)))
    assert abs(h["time"][k] - t0) <= 0.1 * 12.0
    # away from t0 the group is small: a focused wave, not a steady sea
    early = np.abs(h["time"] - 0.5 * t0) <= 12.0
    assert np.max(np.abs(h["x"][early, 3])) < 0.5 * target


@pytest.mark.parametrize("flags, named", [
    (["--hs", "2"], "--tp"),
    (["--hs", "2", "--tp", "12", "--spectrum", "pm", "--peak-enhancement", "2"], "--peak-enhancement"),
    (["--hs", "2", "--tp", "12", "--duration", "100"], "--duration"),
    (["--hs", "2", "--tp", "12", "--spectrum", "nosuch.txt"], "--spectrum"),
    (["--hs", "2", "--tp", "12", "--tank", "vof", "--tank-damping-ratio", "0.05"], "--tank-damping-ratio"),
    (["--hs", "-2", "--tp", "12"], "--hs"),
    (["--hs", "2", "--tp", "200"], "peak"),
    (["--hs", "2", "--tp", "12", "--peak-enhancement", "0.5"], "--peak-enhancement"),
    (["--hs", "2", "--tp", "12", "--gamma", "3.3"], "--gamma"),
])
def test_bad_input_is_one_line(flags, named, capsys, tmp_path):
    code = main(["sea", CASE, "--out", str(tmp_path), "--quiet"] + flags)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and named in err[0], err
