"""Small bodies solved by Capytaine for the reader and front-end tests (a few seconds each)."""
import numpy as np

from hybrid.hydro.hull import StadiumHull

SMALL_BARGE = StadiumHull(length=24.0, beam=8.0, draught=3.0, bilge_radius=1.0)


def small_barge_dataset(panel_size=1.2):
    """A 24 x 8 x 3 m stadium barge with its lid: 6 frequencies and omega = inf, headings 90
    and 180 deg, about a CoG 0.5 m below the waterline. Returns (capytaine dataset, body)."""
    import capytaine as cpt

    mesh, lid = SMALL_BARGE.meshes(panel_size)
    cog = (0.0, 0.0, -0.5)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=cog),
                            center_of_mass=cog, mass=1025.0 * SMALL_BARGE.mesh_volume(panel_size), name="barge")
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=1025.0)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=1025.0)
    omegas = [0.3, 0.6, 0.9, 1.2, 1.6, 2.0]
    solver = cpt.BEMSolver()
    problems = []
    for w in omegas + [np.inf]:
        problems += [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=1025.0) for d in body.dofs]
        if np.isfinite(w):
            problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=1025.0)
                         for b in (np.pi / 2, np.pi)]
    results = solver.solve_all(problems, progress_bar=False, _check_wavelength=False)
    return cpt.assemble_dataset(results), body


def coarse_fpso_case(folder):
    """cases/fpso.toml on 8 m panels and 0.05-1.2 rad/s (about 10 s of BEM): the FPSO's physics
    for tests of the time-domain machinery, not its production coefficients."""
    from pathlib import Path

    from hybrid.input.case import load_case

    text = (Path(__file__).parents[1] / "cases" / "fpso.toml").read_text()
    for old, new in (("panel_size = 3.4", "panel_size = 8.0"), ("stop = 1.8 ", "stop = 1.2 "),
                     ("n = 36", "n = 24"), ('name = "fpso"', 'name = "fpso_coarse"')):
        assert old in text, old
        text = text.replace(old, new, 1)
    path = Path(folder) / "fpso_coarse.toml"
    path.write_text(text)
    return load_case(path)
