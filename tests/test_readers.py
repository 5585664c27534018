"""Readers: a Capytaine dataset, its NetCDF export and its WAMIT export give one database."""
import numpy as np
import pytest
from bodies import small_barge_dataset

from irf.readers import from_capytaine, read_capytaine_netcdf, read_wamit


@pytest.fixture(scope="module")
def barge(tmp_path_factory):
    import capytaine as cpt
    from capytaine.io.wamit import export_to_wamit

    ds, body = small_barge_dataset()
    d = tmp_path_factory.mktemp("barge")
    cpt.export_dataset(str(d / "barge.nc"), ds)
    export_to_wamit(ds, str(d / "barge"), exports=("1", "3", "hst"))
    return ds, d


def _close(x, y, rel=2e-6):
    """Equal to the print precision of WAMIT files (6 significant digits), scaled per array."""
    x, y = np.asarray(x), np.asarray(y)
    scale = np.max(np.abs(x))
    np.testing.assert_allclose(x, y, rtol=0, atol=rel * scale * 10)


def test_netcdf_and_wamit_give_the_same_database(barge):
    ds, d = barge
    mem = from_capytaine(ds)
    nc = read_capytaine_netcdf(d / "barge.nc")
    wam = read_wamit(d / "barge", rho=1025.0, g=float(ds.g), ulen=1.0)
    for k in ("omega", "added_mass", "radiation_damping", "excitation_force", "added_mass_inf",
              "hydrostatic_stiffness"):
        np.testing.assert_allclose(getattr(nc, k), getattr(mem, k), rtol=1e-12, atol=0, err_msg=k)
    np.testing.assert_allclose(wam.omega, mem.omega, rtol=1e-6)
    # Capytaine 3.0 stores (influenced_dof, radiating_dof) since its PR 895, but its WAMIT .1
    # exporter still swaps the indices, so its file holds the transpose of WAMIT's A_ij (force i,
    # motion j). The reader follows WAMIT; for this exporter the transpose is what must come back.
    import capytaine
    swap = (lambda m: np.swapaxes(m, -1, -2)) if capytaine.__version__.startswith("3.0") else (lambda m: m)
    for k in ("added_mass", "radiation_damping", "added_mass_inf"):
        _close(getattr(wam, k), swap(getattr(mem, k)))
    _close(wam.hydrostatic_stiffness, mem.hydrostatic_stiffness)
    # excitation: per DOF scale (forces and moments differ by orders of magnitude)
    for i in range(6):
        _close(wam.excitation_force[..., i], mem.excitation_force[..., i])
    np.testing.assert_array_equal(wam.headings_deg, mem.headings_deg)
    assert list(mem.headings_deg) == [90.0, 180.0]


def test_conventions_are_physical(barge):
    """exp(+i w t): at low frequency the heave force is in phase with the wave crest at the origin
    and close to rho g A_wp; Capytaine's raw value is the complex conjugate."""
    ds, _ = barge
    db = from_capytaine(ds)
    f3 = db.excitation_force[0, 0, 2]            # omega = 0.3 rad/s, beam seas
    c33 = db.hydrostatic_stiffness[2, 2]
    from bodies import SMALL_BARGE
    assert c33 == pytest.approx(1025 * 9.81 * SMALL_BARGE.waterplane_area(), rel=0.01)
    assert abs(np.angle(f3)) < 0.15 and abs(f3) == pytest.approx(c33, rel=0.15)
    raw = complex(ds["excitation_force"].sel(omega=0.3, wave_direction=np.pi / 2, influenced_dof="Heave"))
    assert f3 == pytest.approx(np.conj(raw))
    # the diffraction at omega = inf is not defined: omega = inf went to added_mass_inf only
    assert np.all(np.isfinite(db.omega)) and db.added_mass_inf is not None
    assert db.check() == [] or all("spike" not in m for m in db.check())


def test_wamit_scaling_with_ulen(tmp_path):
    """ULEN = 2: A = Abar rho L^k, B = Bbar rho L^k w, C = Cbar rho g L^(k-1), X = Xbar rho g L^m."""
    per = 2 * np.pi / 0.5
    (tmp_path / "s.1").write_text(
        f"-1.0 3 3 7.0\n0.0 3 3 5.0\n0.0 4 4 9.0\n{per:.8e} 3 3 6.0 0.5\n{per:.8e} 4 4 8.0 0.25\n"
        f"{per:.8e} 2 4 1.5 0.1\n{2 * np.pi:.8e} 3 3 5.5 0.7\n")
    (tmp_path / "s.3").write_text(f"{per:.8e} 90.0 3 1 0 0.8 0.6\n{per:.8e} 90.0 4 1 0 0.1 -0.2\n"
                                  f"{2 * np.pi:.8e} 90.0 3 1 0 0.9 0.1\n{2 * np.pi:.8e} 90.0 4 1 0 0.2 0.0\n")
    (tmp_path / "s.hst").write_text("3 3 2.0\n4 4 3.0\n3 5 0.5\n")
    rho, g, L = 1000.0, 9.8, 2.0
    db = read_wamit(tmp_path / "s", rho=rho, g=g, ulen=L)
    np.testing.assert_allclose(db.omega, [0.5, 1.0], rtol=1e-8)    # omega = 0 and inf kept out of the grid
    assert db.added_mass[0, 2, 2] == pytest.approx(6.0 * rho * L**3)
    assert db.added_mass[0, 3, 3] == pytest.approx(8.0 * rho * L**5)
    assert db.added_mass[0, 1, 3] == pytest.approx(1.5 * rho * L**4)
    assert db.radiation_damping[0, 2, 2] == pytest.approx(0.5 * rho * L**3 * 0.5)
    assert db.radiation_damping[0, 3, 3] == pytest.approx(0.25 * rho * L**5 * 0.5)
    assert db.added_mass_inf[2, 2] == pytest.approx(5.0 * rho * L**3)      # PER = 0 is omega = inf
    assert db.added_mass_inf[3, 3] == pytest.approx(9.0 * rho * L**5)
    assert db.hydrostatic_stiffness[2, 2] == pytest.approx(2.0 * rho * g * L**2)
    assert db.hydrostatic_stiffness[3, 3] == pytest.approx(3.0 * rho * g * L**4)
    assert db.hydrostatic_stiffness[2, 4] == pytest.approx(0.5 * rho * g * L**3)
    assert db.excitation_force[0, 0, 2] == pytest.approx((0.8 + 0.6j) * rho * g * L**2)
    assert db.excitation_force[0, 0, 3] == pytest.approx((0.1 - 0.2j) * rho * g * L**3)
