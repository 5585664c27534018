"""Ship collision with sloshing (seed 000): sloshing masses, conservation laws, Minorsky's
limit, VOF against the mass-spring tanks, the case file and the CLI."""
import dataclasses
from pathlib import Path

import numpy as np
import pytest

from hybrid.cli import main
from hybrid.collision import load_collision_case, minorsky_ratio, run_collision
from hybrid.collision.sloshing import damping_ratio, graham_rodriguez
from hybrid.input.case import CaseError
from hybrid.model.tanks.linear import SloshPlane

CASE = Path(__file__).parent.parent / "cases" / "tabri_collision.toml"


@pytest.fixture(scope="module")
def case():
    return load_collision_case(CASE)


def test_sloshing_masses_and_frequencies(case):
    """Eqs (4)-(5) against the exact potential-flow modes of the rectangle (SloshPlane, an
    independent derivation: m_n = c_x,n^2 / mu_n); the first period of the S1 tanks is the
    paper's measured 1.7 s."""
    for tank in case.tanks_for(case.test("S1-V7")):
        gr = graham_rodriguez(tank.water_mass, tank.length, tank.depth, modes=3, g=case.g)
        plane = SloshPlane(tank.length, tank.depth, tank.breadth, 0.0, rho=tank.density, g=case.g, modes=3)
        m_exact, _ = plane.equivalent_masses
        np.testing.assert_allclose(gr.mass, m_exact, rtol=1e-10)
        np.testing.assert_allclose(gr.omega, plane.omega_n, rtol=1e-12)
        np.testing.assert_allclose(gr.stiffness, gr.omega**2 * gr.mass, rtol=1e-12)
    fore = case.tanks_for(case.test("S1-V7"))[0]
    t1 = graham_rodriguez(fore.water_mass, fore.length, fore.depth).periods[0]
    assert t1 == pytest.approx(1.7, rel=0.03)
    # shallow tank: the sloshing masses take up the whole liquid (sum 8 / (pi^2 (2n-1)^2) = 1)
    shallow = graham_rodriguez(1.0, 1.0, 0.001, modes=400)
    assert shallow.mass.sum() == pytest.approx(1.0, abs=2e-3)
    # eq. (6) with the mass: successive peaks of a free mode fall by exp(-delta)
    assert damping_ratio(0.3) * 2 * np.pi / np.sqrt(1 - damping_ratio(0.3) ** 2) == pytest.approx(0.3, rel=1e-12)


def test_energy_conserved_with_elastic_contact_and_no_damping(case):
    """Ships, added masses, sloshing modes, hydrostatic springs and an elastic contact: the total
    mechanical energy is a constant of the Kirchhoff form (only the integrator's error)."""
    res = run_collision(case, case.test("S1-V7"), "linear", contact="elastic", log_decrement=0.0, duration=0.6)
    e0 = res.energy[0]
    assert np.max(np.abs(res.energy - e0)) < 1e-7 * e0
    assert res.contacts() >= 1 and res.first_peak()[0] > 100.0          # a real collision happened
    # the elastic contact returns what it took: E_D is back near zero once the ships part
    assert abs(res.E_D[-1]) < 1e-3 * res.E_K0 or res.force[-1] > 0


def test_momentum_conserved_during_contact(case):
    """Contact forces are internal: the inertial momentum of both ships with their added masses
    and the liquid's modes stays at its initial value through plastic contact and damping (the
    hulls' drag, an external force, left out)."""
    res = run_collision(case, case.test("S2-V10"), "linear", duration=0.5, sway_drag=False)
    p0 = res.momentum[0]
    assert np.max(np.abs(res.momentum - p0)) < 1e-9 * abs(p0)
    # and the energy balance closes with the deformation energy and the modes' dissipation
    assert np.max(np.abs(res.energy - res.energy[0])) < 1e-7 * res.energy[0]
    # with the drag the energy balance still closes (its dissipation is booked), the momentum falls
    dragged = run_collision(case, case.test("S2-V10"), "linear", duration=0.5)
    assert np.max(np.abs(dragged.energy - dragged.energy[0])) < 1e-7 * dragged.energy[0]
    assert dragged.momentum[-1] < p0 * (1 - 1e-4)


def test_one_dimensional_limit_is_minorsky(case):
    """Contact at both centres' height and a stiff unloading: no rotation, no elastic rebound, so
    the ships end with a common speed and E_D / E_K0 is eq. (1) exactly."""
    test = case.test("N1-V7")
    a = case.striking_for(test)
    struck = dataclasses.replace(case.struck, kg=a.kg - a.draught + case.struck.draught)
    c = dataclasses.replace(case, struck=struck,
                            bulb=dataclasses.replace(case.bulb, height_above_base=a.kg, unloading_stiffness=1e10))
    res = run_collision(c, test, duration=0.4, sway_drag=False)
    assert res.deformation_energy / res.E_K0 == pytest.approx(minorsky_ratio(a, struck), rel=1e-4)


def test_dry_tests_near_minorsky_and_first_peak(case):
    """Dry N1-V7 with the case's bulb: E_D / E_K0 a few per cent under eq. (1) (elastic recovery
    and the rotations take the rest) and the first force peak about 0.1 s (the paper)."""
    res = run_collision(case, case.test("N1-V7"), duration=0.4)
    ratio = res.deformation_energy / res.E_K0
    assert 0.90 * res.minorsky < ratio < res.minorsky
    assert res.first_peak()[1] == pytest.approx(0.10, rel=0.05)


def test_sloshing_lowers_the_deformation_energy(case):
    """Wet S1-V7 against dry N1-V7 (same masses and speed): the liquid's delayed momentum makes
    the striking ship lighter; seed 000 measured about 80 % and its linear model a little more."""
    wet = run_collision(case, case.test("S1-V7"), "linear", duration=0.6)
    dry = run_collision(case, case.test("N1-V7"), duration=0.6)
    assert 0.75 < wet.deformation_energy / dry.deformation_energy < 0.90
    # the velocity terms as printed in eq. A.5 change E_D by little
    seed = run_collision(case, case.test("S1-V7"), "linear", coupling="seed", duration=0.6)
    assert seed.deformation_energy == pytest.approx(wet.deformation_energy, rel=2e-3)


def test_vof_tanks_against_mass_spring_in_the_first_contact(case):
    """The VOF sections and the Graham-Rodriguez modes give the same first contact (the water's
    response to the impact is linear until the first peak is over)."""
    test = case.test("S1-V7")
    lin = run_collision(case, test, "linear", log_decrement=0.0, duration=0.14)
    vof = run_collision(case, test, "vof", duration=0.14)
    assert vof.deformation_energy == pytest.approx(lin.deformation_energy, rel=0.02)
    assert vof.first_peak()[0] == pytest.approx(lin.first_peak()[0], rel=0.02)
    assert vof.slosh.shape[1] == 4 and np.all(np.isfinite(vof.slosh))


def test_bad_collision_case_is_named(tmp_path):
    text = CASE.read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("fill_ratio = [0.08, 0.13]", "fill_ratio = [0.08, -0.13]", 1))
    with pytest.raises(CaseError, match=r"tests\[0\]\] fill_ratio"):
        load_collision_case(bad)
    bad.write_text(text.replace("crushing_strength = 0.121e6", "crushing_strenght = 0.121e6"))
    with pytest.raises(CaseError, match="crushing_strength: missing"):
        load_collision_case(bad)


def test_collide_cli_writes_table_and_resumes(tmp_path, capsys):
    args = ["collide", str(CASE), "--test", "S3-V4", "--test", "N1-V4", "--test", "S1-V4", "--duration", "0.3",
            "--out", str(tmp_path), "--quiet"]
    assert main(args) == 0
    csv = (tmp_path / "collision_linear.csv").read_text().splitlines()
    assert csv[0].startswith("test,E_D_J,E_D_over_E_K0,max_penetration_m,first_peak_force_N,first_peak_duration_s")
    assert len(csv) == 4
    assert (tmp_path / "energy_ratio_linear.png").exists()
    assert (tmp_path / "force_S1-V4_N1-V4_linear.png").exists()
    # each test's file is one labelled dataset (the runs' one writer), the same numbers read back
    import xarray as xr

    from hybrid.collision.report import load_result

    (path,) = tmp_path.glob("S1-V4_linear_*.h5")
    res = load_result(path)
    with xr.open_dataset(path) as ds:
        assert ds.force.dims == ("time",) and ds.force.attrs["units"] == "N" and ds.time.attrs["units"] == "s"
        assert ds.slosh.dims == ("time", "slosh_column") and list(ds.slosh_column.values) == list(res.slosh_names)
        assert np.array_equal(ds.penetration.values, res.penetration) and np.array_equal(ds.slosh.values, res.slosh)
        assert ds.attrs["complete"] == 1 and ds.E_D.values[-1] == res.deformation_energy > 0
    capsys.readouterr()
    assert main(args) == 0
    assert "3 test(s) read back" in capsys.readouterr().out


def test_collide_after_an_edit_of_the_case_runs_again_and_says_why(tmp_path, capsys):
    """A softer foam is another collision: results of the old case are not read back for it, and
    both stay in the folder for their own case."""
    soft = tmp_path / "soft.toml"
    text = CASE.read_text()
    assert "crushing_strength = 0.121e6" in text
    soft.write_text(text.replace("crushing_strength = 0.121e6", "crushing_strength = 0.08e6"))
    out = tmp_path / "out"
    base = ["--test", "N1-V4", "--duration", "0.3", "--out", str(out), "--quiet"]
    assert main(["collide", str(CASE), *base]) == 0
    stiff = (out / "collision_linear.csv").read_text()
    capsys.readouterr()
    assert main(["collide", str(soft), *base]) == 0
    assert "collide: running 1 of 1 again: 1 because the case changed" in capsys.readouterr().out
    assert (out / "collision_linear.csv").read_text() != stiff     # the softer foam is crushed deeper
    assert main(["collide", str(CASE), *base]) == 0
    assert "1 test(s) read back" in capsys.readouterr().out
    assert (out / "collision_linear.csv").read_text() == stiff


def test_decrement_of_a_gentle_stop_is_small_and_positive(case):
    """A tank stopped gently (1 cm/s) then held sloshes almost linearly and without forcing: its
    mechanical energy only falls, slowly (laminar boundary layers), so the equivalent decrement is
    small and positive; a fit through exact data returns its coefficients."""
    from hybrid.collision.decrement import DecrementRun, fit, measure

    tank = case.tanks_for(case.test("S1-V7"))[1]
    crests, _, delta, ts, eta, energy = measure(tank, 0.01, 0.09, cells=(48, 13), g=case.g)
    assert 0.0 < delta < 0.05
    assert np.max(energy[ts > 0.2]) <= energy[np.searchsorted(ts, 0.2)] * (1 + 0.01)   # within its 0.7 % wobble
    runs = [DecrementRun("x", "t", f, u, 0, 0, (0, 0), 0, 0.1 + 0.5 * f + 0.2 * u, None, None, None)
            for f, u in ((0.08, 0.4), (0.13, 0.7), (0.1, 1.0), (0.17, 0.4))]
    c, rms = fit(runs)
    np.testing.assert_allclose(c, (0.1, 0.5, 0.2), atol=1e-12)
