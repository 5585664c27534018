"""`hybrid bem` and `hybrid irf` end to end on a small barge: cache, outputs, cross-checks."""
import subprocess
import sys

import h5py
import numpy as np
import pytest

from hybrid.cli import main
from irf import HydroDatabase

CASE = """
[case]
name = "barge"
[environment]
rho = 1025.0
water_depth = inf
[hull]
kind = "stadium"
length = 24.0
beam = 8.0
draught = 3.0
displacement = 520.0
panel_size = 1.3
[mass]
KG = 2.5
radii_of_gyration = [2.8, 6.0, 6.0]
[bem]
headings_deg = [90.0, 180.0]
[[bem.omega_ranges]]
start = 0.2
stop = 4.0
n = 20
[irf]
t_max = 60.0
dt = 0.05
"""


@pytest.fixture(scope="module")
def barge_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    case = d / "barge.toml"
    case.write_text(CASE)
    return d, case


def test_help_lists_the_subcommands():
    out = subprocess.run([sys.executable, "-m", "hybrid.cli", "--help"], capture_output=True, text=True, check=True)
    assert "bem" in out.stdout and "irf" in out.stdout


def test_bem_then_cached(barge_run, capsys):
    d, case = barge_run
    assert main(["bem", str(case), "--quiet"]) == 0
    first = capsys.readouterr().out.strip().splitlines()
    assert first[-1] == str(d / "barge.bem.h5")
    db = HydroDatabase.load(first[-1])
    assert db.displaced_volume == pytest.approx(520.0, rel=1e-4)
    assert db.added_mass_inf is not None and db.omega.size == 20
    assert main(["bem", str(case), "--quiet"]) == 0
    second = capsys.readouterr().out
    assert "cached: no BEM work done now" in second


def test_added_mass_is_symmetric_and_damping_passive(barge_run):
    """Two properties of potential flow the BEM must respect about any reference point."""
    d, case = barge_run
    main(["bem", str(case), "--quiet"])
    db = HydroDatabase.load(d / "barge.bem.h5")
    a, b = db.added_mass, db.radiation_damping
    for i, j in ((1, 3), (0, 4)):      # sway-roll, surge-pitch: coarse panels, a few % asymmetry
        assert np.max(np.abs(a[:, i, j] - a[:, j, i])) < 0.1 * np.max(np.abs(a[:, i, j]))
    for bk in b:
        assert np.min(np.linalg.eigvalsh(0.5 * (bk + bk.T))) > -1e-3 * np.max(np.abs(bk))


def test_irf_outputs_and_ogilvie_against_direct(barge_run, capsys):
    d, case = barge_run
    out_dir = d / "out"
    assert main(["irf", str(case), "--out", str(out_dir), "--quiet"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert lines[-1] == str(out_dir / "irf.h5") and lines[-2] == str(out_dir / "irf.png")
    assert any("undamped roll natural frequency" in s for s in lines)
    with h5py.File(out_dir / "irf.h5") as h:
        k = h["kernel"][()]
        assert k.shape[1:] == (6, 6) and np.all(np.isfinite(k))
        assert "units" in h["kernel"].attrs
        est = h["ogilvie_kim/value"][()]
        spread_kim = h["ogilvie_kim/spread"][()]
        spread_plain = h["ogilvie_none/spread"][()]
        direct = h["added_mass_inf_direct"][()]
        assert np.array_equal(h["added_mass_inf"][()], est)        # the time domain uses Ogilvie's
    db = HydroDatabase.load(d / "barge.bem.h5")
    # sway's B is still 22 % of its peak at the cut-off: there the truncation matters
    for i in (1, 2, 3):
        rng = np.ptp(db.added_mass[:, i, i])
        # Ogilvie's relation with the corrected kernel against the direct omega = inf BEM solve
        assert abs(est[i, i] - direct[i, i]) < 0.04 * rng, (i, est[i, i], direct[i, i])
    assert spread_kim[1, 1] < 0.5 * spread_plain[1, 1]


def test_bem_leaves_no_influence_matrices_cached(barge_run):
    """Capytaine 3.0's class-level lru_cache would keep every frequency's matrices (0.5 GB each
    for the FPSO); the front end clears it after each frequency."""
    from capytaine.tools.block_circulant_matrices import NestedBlockCirculantMatrix

    from hybrid.hydro.bem import run_bem
    from hybrid.input.case import load_case

    _, case = barge_run
    run_bem(load_case(case), progress=False)
    assert NestedBlockCirculantMatrix.to_BlockCirculantMatrix.cache_info().currsize == 0


def test_mesh_file_hull_with_symmetries(tmp_path):
    """A WAMIT .gdf quarter mesh (ISX = ISY = 1) as the hull: same body as the parametric one."""
    from bodies import SMALL_BARGE

    from hybrid.hydro.bem import build_body
    from hybrid.input.case import load_case

    hv, hf, _, _ = SMALL_BARGE.quarter_arrays(1.3)
    panels = hv[hf].reshape(-1, 3)
    lines = ["small barge quarter", "1.0 9.81", "1 1", f"{hf.shape[0]}"]
    lines += [f"{x:.9f} {y:.9f} {z:.9f}" for x, y, z in panels]
    (tmp_path / "barge.gdf").write_text("\n".join(lines) + "\n")
    text = CASE.replace('kind = "stadium"\nlength = 24.0\nbeam = 8.0\ndraught = 3.0\ndisplacement = 520.0\npanel_size = 1.3',
                        'kind = "mesh"\nfile = "barge.gdf"\ndraught = 3.0\ndisplacement = 520.0')
    assert 'kind = "mesh"' in text
    (tmp_path / "mesh.toml").write_text(text)
    body, facts = build_body(load_case(tmp_path / "mesh.toml"))
    # capytaine integrates the twisted bilge quads slightly differently: 1e-4
    assert facts["mesh_displacement_m3"] == pytest.approx(SMALL_BARGE.mesh_volume(1.3), rel=5e-4)
    assert type(body.mesh).__name__ == "ReflectionSymmetricMesh"
    assert facts["lid_panels"] > 0


def test_the_project_names_of_flags_and_their_older_names_are_one_option():
    from hybrid.arguments import build_parser

    p = build_parser()
    new = p.parse_args(["rao", "c.toml", "--fill-fraction", "0.37", "--roll-damping-ratio", "0.2",
                        "--tank-damping-ratio", "0.03"])
    old = p.parse_args(["rao", "c.toml", "--fill", "0.37", "--gamma", "0.2", "--tank-damping", "0.03"])
    assert ((new.fill, new.roll_damping_ratio, new.tank_damping_ratio)
            == (old.fill, old.roll_damping_ratio, old.tank_damping_ratio) == (0.37, 0.2, 0.03))
