"""A case that names its database ([bem] database, hybrid.hydro.database_file): the FPSO's written as
WAMIT files and as Capytaine NetCDF (irf.writers) and read back through the case gives the
native path's RAOs, frequency and time domain; a database from Capytaine's own WAMIT exporter
reads as the native Capytaine solution of the same body; bad databases are refused in one line."""
import math
from pathlib import Path

import numpy as np
import pytest

from hybrid.input.case import CaseError, load_case
from hybrid.model.setup import Setup, frequency_domain
from hybrid.timedomain.runs import run_regular
from irf.writers import write_bemio, write_capytaine_netcdf, write_wamit

DATA = Path(__file__).parent / "data"

W = np.linspace(0.3, 1.1, 41)


def _named(case, folder, name, extra=""):
    """The case file with [bem] database = name (and extra [bem] lines), in folder."""
    text = case.path.read_text().replace("[bem]\n", f"[bem]\ndatabase = \"{name}\"\n{extra}", 1)
    path = folder / f"named_{name.replace('.', '_').replace('/', '_')}.toml"
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def native(coarse_fpso):
    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.18, model="linear", db=db)
    return case, db, frequency_domain(setup, W, 90.0), frequency_domain(setup, W, 180.0)


@pytest.mark.parametrize("kind", ["capytaine", "bemio", "wamit", "wamit_ulen"])
def test_the_fpso_database_written_out_and_named_gives_the_native_raos(native, tmp_path, kind):
    """Frequency domain at 41 frequencies and both headings: every DOF the heading moves within
    1e-12 of its peak through Capytaine NetCDF and BEMIO HDF5 (doubles); through WAMIT's files, whose 7
    printed digits (periods included) are the limit, within 5e-6 (measured 2.4e-6 in pitch in head
    seas, below 1e-6 in beam seas), with ULEN 1 m and 10 m alike."""
    case, db, beam, head = native
    if kind == "capytaine":
        write_capytaine_netcdf(db, tmp_path / "fpso.nc")
        path, tol = _named(case, tmp_path, "fpso.nc"), 1e-12
    elif kind == "bemio":
        write_bemio(db, tmp_path / "fpso_bemio.h5")
        path, tol = _named(case, tmp_path, "fpso_bemio.h5"), 1e-12
    else:
        ulen = 10.0 if kind == "wamit_ulen" else 1.0
        write_wamit(db, tmp_path / "fpso", ulen=ulen)
        path, tol = _named(case, tmp_path, "fpso", f"database_length_scale = {ulen}\n"), 5e-6
    named = load_case(path)
    setup = Setup.build(named, fill=0.18, model="linear", progress=False)
    assert setup.ship.database.meta["source"] == kind.removesuffix("_ulen")
    for ref, heading in ((beam, 90.0), (head, 180.0)):
        got = frequency_domain(setup, W, heading)
        peak = np.abs(ref).max(axis=0)
        big = peak > 1e-6 * peak.max()            # the DOFs this heading moves
        err = (np.abs(got - ref).max(axis=0) / np.where(big, peak, 1.0))[big]
        assert err.max() < tol, (kind, heading, err)


def test_a_time_domain_run_on_a_named_database_is_the_native_run(native, tmp_path):
    """The radiation memory comes from the named database too: a linear-tank run at 0.6 rad/s
    (200 s) through the Capytaine NetCDF is the native run to 1e-9 of its roll."""
    case, db, _, _ = native
    write_capytaine_netcdf(db, tmp_path / "fpso.nc")
    named = load_case(_named(case, tmp_path, "fpso.nc"))
    a = run_regular(Setup.build(case, fill=0.18, model="linear", db=db), 0.6, max_duration=200.0)
    b = run_regular(Setup.build(named, fill=0.18, model="linear", progress=False), 0.6, max_duration=200.0)
    assert abs(b.rao[3] - a.rao[3]) < 1e-9 * abs(a.rao[3])


def test_capytaines_own_wamit_export_reads_as_its_own_solution(tmp_path):
    """A small box solved by Capytaine in the test, written by capytaine.io.wamit.export_to_wamit and
    read by the project's WAMIT reader, against the same solution read directly
    (irf.readers.from_capytaine): excitation (exp(+i w t) both) and hydrostatics to WAMIT's printed
    digits. Capytaine 3.0.0 writes the .1 file's I as the radiating DOF, the transpose of what the
    reader takes (WAMIT's A_ij: the force in mode i from motion in mode j): read back transposed,
    A and B are the solution's to 1e-6; as read, their symmetric parts are, and the rest is the
    BEM's own asymmetry on this mesh (0.24 % of A, 0.64 % of B), which a zero-speed body has none
    of in theory."""
    import capytaine as cpt
    from capytaine.io.wamit import export_to_wamit

    from irf.readers import from_capytaine, read_wamit

    mesh = cpt.mesh_parallelepiped(size=(10.0, 4.0, 3.0), resolution=(12, 6, 4), center=(0, 0, -0.5))
    body = cpt.FloatingBody(mesh=mesh.immersed_part(), dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, -0.5)),
                            center_of_mass=(0, 0, -0.5), mass=1025.0 * 80.0)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0, g=9.81)
    omegas = np.linspace(0.5, 2.0, 4)
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=1025.0) for w in omegas for d in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=1025.0) for w in omegas
                 for b in (0.0, math.pi / 2)]
    ds = cpt.assemble_dataset(cpt.BEMSolver().solve_all(problems, progress_bar=False))
    ds = ds.assign(hydrostatic_stiffness=body.hydrostatic_stiffness)
    direct = from_capytaine(ds)
    export_to_wamit(ds, str(tmp_path / "box"), exports=("1", "3", "hst"))
    wamit = read_wamit(tmp_path / "box", rho=1025.0, g=9.81)
    np.testing.assert_allclose(wamit.omega, direct.omega, rtol=1e-6)
    sym = lambda m: 0.5 * (m + np.swapaxes(m, 1, 2))
    for name in ("added_mass", "radiation_damping"):
        a, b = getattr(wamit, name), getattr(direct, name)
        scale = np.abs(b).max()
        assert np.abs(np.swapaxes(a, 1, 2) - b).max() <= 1e-6 * scale, name
        assert np.abs(sym(a) - sym(b)).max() <= 1e-6 * scale, name
        assert 1e-4 * scale < np.abs(a - b).max() < 0.01 * scale, name          # the BEM's asymmetry, as read
    assert list(wamit.headings_deg) == [0.0, 90.0]
    f, g = wamit.excitation_force, direct.excitation_force
    assert np.abs(f - g).max() <= 1e-6 * np.abs(g).max()
    c, d = wamit.hydrostatic_stiffness, direct.hydrostatic_stiffness
    assert np.abs(c - d).max() <= 1e-6 * np.abs(d).max()


def _bad(case, folder, db, edit):
    import copy

    db = copy.deepcopy(db)               # the session's database stays as it is
    edit(db)
    write_capytaine_netcdf(db, folder / "bad.nc")
    return _named(case, folder, "bad.nc")


@pytest.mark.parametrize("edit, says", [
    (lambda d: (setattr(d, "omega", d.omega[:10]), setattr(d, "added_mass", d.added_mass[:10]),
                setattr(d, "radiation_damping", d.radiation_damping[:10]),
                setattr(d, "excitation_force", d.excitation_force[:10])), "its frequencies span"),
    (lambda d: (setattr(d, "headings_deg", d.headings_deg[:1]), setattr(d, "excitation_force", d.excitation_force[:, :1])),
     "no excitation force at heading 180 deg"),
    (lambda d: setattr(d, "displaced_volume", 1.05 * d.displaced_volume), "+5.00 %, 1 % allowed"),
    (lambda d: d.hydrostatic_stiffness.__setitem__((3, 3), 3.0 * d.hydrostatic_stiffness[3, 3]), "its roll stiffness"),
])
def test_a_bad_database_is_refused_in_one_line(native, tmp_path, edit, says):
    case, db, _, _ = native
    path = _bad(case, tmp_path, db, edit)
    with pytest.raises(CaseError) as e:
        Setup.build(load_case(path), fill=0.18, model="linear", progress=False)
    line = str(e.value)
    assert says in line and "bad.nc" in line and "\n" not in line


def test_a_truncated_or_missing_database_is_refused_in_one_line(native, tmp_path):
    from hybrid.cli import main

    case, db, _, _ = native
    write_wamit(db, tmp_path / "fpso")
    text = (tmp_path / "fpso.1").read_text()
    (tmp_path / "fpso.1").write_text(text[: len(text) // 2 - 7])      # cut inside a line
    path = _named(case, tmp_path, "fpso")
    with pytest.raises(CaseError, match="cannot be read as a wamit database") as e:
        Setup.build(load_case(path), fill=0.18, model="linear", progress=False)
    assert "\n" not in str(e.value)
    with pytest.raises(CaseError, match="no file .*nothere.nc"):
        load_case(_named(case, tmp_path, "nothere.nc"))
    assert main(["bem", str(_named(case, tmp_path, "nothere.nc"))]) == 2


def test_hybrid_bem_exports_the_database_and_a_case_runs_on_the_export(native, tmp_path, capsys):
    """`hybrid bem CASE --export DIR` writes the WAMIT files and the Capytaine NetCDF; `hybrid bem`
    on a case naming the NetCDF says where its database is from and that no BEM ran, and
    `hybrid rao` on it gives the native case's frequency-domain roll to 1e-12."""
    from hybrid.cli import main

    case, _, _, _ = native
    assert main(["bem", str(case.path), "--export", str(tmp_path / "out"), "--quiet"]) == 0
    printed = capsys.readouterr().out
    names = [f"{case.name}{s}" for s in (".1", ".3", ".hst", ".nc", "_bemio.h5")]
    assert all((tmp_path / "out" / n).exists() for n in names) and "written for other tools" in printed
    named = _named(case, tmp_path, "out/fpso_coarse.nc")
    assert main(["bem", str(named), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "(capytaine): 29 frequencies" in printed and "no BEM" in printed
    rows = {}
    for name, path in (("native", case.path), ("named", named)):
        assert main(["rao", str(path), "--tank", "linear", "--fill", "0.18", "--omega", "0.4:0.8:5", "--quiet",
                     "--out", str(tmp_path / name)]) == 0
        rows[name] = np.loadtxt(tmp_path / name / "rao.csv", delimiter=",", skiprows=1, usecols=range(13))
    np.testing.assert_allclose(rows["named"], rows["native"], rtol=1e-12, atol=1e-12)


def test_a_barge_exported_by_capytaine_runs_through_the_case_key(tmp_path):
    """A 24 x 8 x 3 m stadium barge solved by Capytaine in the test (8 frequencies, 90 and 180 deg),
    written by capytaine.io.wamit.export_to_wamit and named by a case: its frequency-domain RAOs
    (no tanks, roll damping 10 %) against the same solution read directly (from_capytaine) with
    the case's mass. Heave in head seas within 1e-5 of its peak; pitch, sway and roll within 1 %
    (measured 0.36 %, 0.06 % and 0.83 %): the export's .1 file is the transpose of WAMIT's A_ij
    (above), and the BEM's asymmetry of the couplings on this mesh is what moves them. The same
    files with the .1 file's I and J swapped give every one of them within 1e-5."""
    import capytaine as cpt
    from bodies import SMALL_BARGE
    from capytaine.io.wamit import export_to_wamit

    from irf.readers import from_capytaine

    mesh, lid = SMALL_BARGE.meshes(1.2)
    volume = SMALL_BARGE.mesh_volume(1.2)
    cog = (0.0, 0.0, -0.5)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=cog),
                            center_of_mass=cog, mass=1025.0 * volume)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0)
    omegas = np.linspace(0.3, 2.0, 8)
    problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=1025.0) for w in omegas for d in body.dofs]
    problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=1025.0) for w in omegas
                 for b in (math.pi / 2, math.pi)]
    ds = cpt.assemble_dataset(cpt.BEMSolver().solve_all(problems, progress_bar=False, _check_wavelength=False))
    ds = ds.assign(hydrostatic_stiffness=body.hydrostatic_stiffness)
    export_to_wamit(ds, str(tmp_path / "barge"), exports=("1", "3", "hst"))
    text = f"""[case]
name = "barge"
[environment]
rho = 1025.0
g = 9.81
water_depth = inf
[hull]
kind = "stadium"
length = 24.0
beam = 8.0
draught = 3.0
depth = 6.0
displacement = {volume!r}
panel_size = 1.2
[mass]
KG = 2.5
radii_of_gyration = [2.8, 6.0, 6.0]
[bem]
database = "barge"
headings_deg = [90.0, 180.0]
infinite_frequency = false
omega = [{", ".join(repr(float(w)) for w in omegas)}]
[irf]
t_max = 60.0
"""
    (tmp_path / "barge.toml").write_text(text)
    case = load_case(tmp_path / "barge.toml")
    named = Setup.build(case, model="none", roll_damping_ratio=0.1, progress=False)
    direct = from_capytaine(ds)
    direct.inertia_matrix = named.ship.database.inertia_matrix          # the case's mass, as the named one
    native = Setup.build(case, model="none", roll_damping_ratio=0.1, db=direct)
    w = np.linspace(0.35, 1.9, 32)
    for heading, i, tol in ((180.0, 2, 1e-5), (180.0, 4, 0.01), (90.0, 1, 0.01), (90.0, 3, 0.01)):
        a, b = frequency_domain(named, w, heading)[:, i], frequency_domain(native, w, heading)[:, i]
        err = np.abs(a - b).max() / np.abs(b).max()
        assert err < tol, (heading, i, err)
    # the cause: I and J of the .1 file swapped back, the named database is the solution itself
    rows = [ln.split() for ln in (tmp_path / "barge.1").read_text().splitlines() if ln.strip()]
    (tmp_path / "swapped.1").write_text("\n".join(" ".join([r[0], r[2], r[1], *r[3:]]) for r in rows) + "\n")
    for ext in (".3", ".hst"):
        (tmp_path / f"swapped{ext}").write_text((tmp_path / f"barge{ext}").read_text())
    (tmp_path / "swapped.toml").write_text(text.replace('database = "barge"', 'database = "swapped"'))
    swapped = Setup.build(load_case(tmp_path / "swapped.toml"), model="none", roll_damping_ratio=0.1, progress=False)
    for heading, i in ((180.0, 2), (180.0, 4), (90.0, 1), (90.0, 3)):
        a, b = frequency_domain(swapped, w, heading)[:, i], frequency_domain(native, w, heading)[:, i]
        assert np.abs(a - b).max() < 1e-5 * np.abs(b).max(), (heading, i)


def test_a_bemio_file_from_wec_sim_reads_as_the_wamit_run_it_was_made_from():
    """WEC-Sim's own BEMIO file of the WECCCOMP Wavestar float (tests/data/README.md: written by
    WEC-Sim's MATLAB BEMIO from a WAMIT 7.2 run, 10 of its 420 frequencies kept) read by
    irf.readers.bemio: the coefficients of the WAMIT run's own printed output (wavestar.out, at
    T = 31.41593 s, ULEN 1 m, g 9.80665) in SI with rho 1000, exp(+i w t), WAMIT's row I and
    column J."""
    from irf.readers import is_bemio, read_bemio

    path = DATA / "wavestar_bemio.h5"
    assert is_bemio(path)
    db = read_bemio(path)
    rho, g = 1000.0, 9.80665
    assert (db.rho, db.g, db.water_depth) == (rho, g, 0.65) and db.headings_deg.tolist() == [0.0]
    assert db.omega[0] == pytest.approx(2 * np.pi / 31.41593, rel=1e-6) and np.all(np.diff(db.omega) > 0)
    w = db.omega[0]
    out = {  # (I, J): A(I,J), B(I,J) as wavestar.out prints them at T = 31.41593 s
        (3, 3): (5.326885e-03, 1.026362e-03), (1, 3): (4.880422e-07, -5.476241e-09),
        (3, 1): (4.855655e-07, -8.495877e-09), (3, 5): (2.653915e-04, 5.114188e-05), (4, 4): (1.496946e-06, 1.443060e-09)}
    for (i, j), (a, b) in out.items():
        assert db.added_mass[0, i - 1, j - 1] == pytest.approx(rho * a, rel=1e-6)
        assert db.radiation_damping[0, i - 1, j - 1] == pytest.approx(rho * w * b, rel=1e-5)
    for i, (mod, pha) in {1: (3.959275e-04, 90.0), 3: (5.161206e-02, 0.0), 5: (2.571765e-03, 0.0)}.items():
        x = db.excitation_force[0, 0, i - 1]             # WAMIT's Xh(I) at heading 0: modulus, phase (deg)
        assert abs(x) == pytest.approx(rho * g * mod, rel=1e-6)
        assert np.degrees(np.angle(x)) == pytest.approx(pha, abs=0.5)
    c = db.hydrostatic_stiffness                         # C(3,3), C(3,5), C(4,4) of the .out
    assert (c[2, 2], c[2, 4], c[3, 3]) == pytest.approx((rho * g * 0.51648e-01, rho * g * 0.25735e-02,
                                                         rho * g * -0.10652e-03), rel=1e-4)
    assert db.added_mass_inf[2, 2] == pytest.approx(rho * 2.145409e-03, rel=1e-6)    # the .out's period zero
    assert db.meta["bem_code"] == "WAMIT" and db.meta["scaled"] is False


def test_the_bemio_writer_lays_its_file_out_as_wec_sim_does(native, tmp_path):
    """irf.writers.write_bemio against WEC-Sim's own file (tests/data/wavestar_bemio.h5): every
    dataset WEC-Sim's file has that the project writes, at the same path, of the same kind and
    rank, its axes in the same order (frequency last, as (n, 1) columns for vectors); the reader
    takes both the same way."""
    import h5py

    _, db, _, _ = native
    mine = write_bemio(db, tmp_path / "fpso_bemio.h5")
    theirs = DATA / "wavestar_bemio.h5"
    n_w, n_h = db.omega.size, db.headings_deg.size
    with h5py.File(mine) as a, h5py.File(theirs) as b:
        def shapes(h):
            found = {}
            h.visititems(lambda k, v: found.update({k: v.shape}) if isinstance(v, h5py.Dataset) else None)
            return found

        ours, wec = shapes(a), shapes(b)
        n_theirs = b["simulation_parameters/w"].shape[0]
        shared = set(ours) & set(wec)
        assert shared >= {"simulation_parameters/w", "simulation_parameters/rho", "simulation_parameters/scaled",
                          "body1/hydro_coeffs/added_mass/all", "body1/hydro_coeffs/radiation_damping/all",
                          "body1/hydro_coeffs/excitation/re", "body1/hydro_coeffs/excitation/im",
                          "body1/hydro_coeffs/linear_restoring_stiffness", "body1/properties/disp_vol"}
        for k in shared:
            if k == "simulation_parameters/water_depth" and not np.isfinite(db.water_depth):
                assert a[k][()] == b"infinite"             # as WEC-Sim's writer puts deep water
                continue
            want = tuple(n_w if size == n_theirs else size for size in wec[k])
            if k.startswith("body1/hydro_coeffs/excitation/"):
                want = (6, n_h, n_w)                       # WEC-Sim's file has one heading
            elif k.endswith("wave_dir"):
                want = (n_h, 1)
            assert ours[k] == want, (k, ours[k], wec[k])
            assert a[k].dtype.kind == b[k].dtype.kind, k
    from irf.readers import read_bemio

    back = read_bemio(mine)
    for name in ("omega", "added_mass", "radiation_damping", "excitation_force", "hydrostatic_stiffness"):
        np.testing.assert_allclose(getattr(back, name), getattr(db, name), rtol=1e-13, atol=0)


def test_a_bemio_file_the_case_cannot_take_is_refused_in_one_line(native, tmp_path):
    """Two bodies, no `scaled` flag, a dimensional file solved with another rho, or the wrong ship
    (WEC-Sim's Wavestar float named by the FPSO case, refused on its frequencies first): one line
    each, naming the file."""
    import shutil

    import h5py

    case, db, _, _ = native
    cases = {}
    for what in ("two bodies", "no scaled", "rho", "another ship"):
        if what == "another ship":
            path = tmp_path / "wavestar_bemio.h5"
            shutil.copy(DATA / "wavestar_bemio.h5", path)
        else:
            path = write_bemio(db, tmp_path / f"{what.replace(' ', '_')}.h5")
            with h5py.File(path, "a") as h:
                if what == "two bodies":
                    h.copy("body1", "body2")
                elif what == "no scaled":
                    del h["simulation_parameters/scaled"]
                else:
                    h["simulation_parameters/scaled"][...] = 1
                    h["simulation_parameters/rho"][...] = 1000.0
        cases[what] = _named(case, tmp_path, path.name)
        cases[what] = (cases[what], path.name)
    says = {"two bodies": "holds 2 bodies", "no scaled": "whether its coefficients are normalised",
            "rho": "solved with rho 1000", "another ship": "its frequencies span 0.2-84"}
    for what, (named, db_name) in cases.items():
        with pytest.raises(CaseError) as e:
            Setup.build(load_case(named), fill=0.18, model="linear", progress=False)
        line = str(e.value)
        assert says[what] in line and db_name in line and "\n" not in line, (what, line)
