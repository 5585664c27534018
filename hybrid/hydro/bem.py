"""BEM front end: the case's hull through Capytaine into an irf.HydroDatabase, cached.

Coefficients are about the case's reference point (the centre of gravity); the inertia
matrix comes from the case's mass properties (not from a uniform-density hull), the
hydrostatic stiffness from Capytaine's integration over the mesh with that mass and CoG.
The cache file sits next to the case and carries the hash of every input: a second run
with the same inputs does no BEM work.
"""
from __future__ import annotations

import logging
import math
import time

import numpy as np

from hybrid.input.case import BEM_VERSION, Case
from irf import HydroDatabase
from irf.readers import from_capytaine

from .hull import StadiumHull


def stadium_for(case: Case) -> StadiumHull:
    h = case.hull
    return StadiumHull.with_displacement(h.length, h.beam, h.draught, h.displacement, panel_size=h.panel_size)


def inertia_matrix(case: Case):
    """Rigid-body mass matrix about the centre of gravity, from mass and radii of gyration."""
    m = case.mass.mass
    kx, ky, kz = case.mass.radii_of_gyration
    return np.diag([m, m, m, m * kx**2, m * ky**2, m * kz**2])


def build_body(case: Case):
    """(capytaine FloatingBody, facts about the mesh) for the case's hull."""
    import capytaine as cpt

    facts = {}
    if case.hull.kind == "stadium":
        hull = stadium_for(case)
        mesh, lid = hull.meshes(case.hull.panel_size, lid=case.hull.lid, lid_depth=case.hull.lid_depth)
        facts["bilge_radius_m"] = hull.bilge_radius
        facts["bilge_radius_exact_surface_m"] = StadiumHull.with_displacement(
            hull.length, hull.beam, hull.draught, case.hull.displacement).bilge_radius
    else:
        mesh = cpt.load_mesh(case.hull.mesh_file)
        mesh = mesh.immersed_part() if hasattr(mesh, "immersed_part") else mesh
        lid = mesh.generate_lid(z=0.0) if case.hull.lid else None
        if lid is not None:
            logging.getLogger(__name__).warning(
                "lid from capytaine's generate_lid(): along a curved waterline it leaves gaps; check the "
                "coefficients for irregular-frequency spikes (HydroDatabase.check warns)")
    max_radius = float(np.max(mesh.faces_radiuses))
    facts["max_panel_radius_m"] = max_radius
    # Capytaine's own rule: a wavelength of at least 8 panel radii
    facts["highest_resolved_omega_rad_s"] = float(np.sqrt(2 * np.pi * case.g / (8 * max_radius)))
    cog = case.reference_point
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=cog),
                            center_of_mass=cog, mass=case.mass.mass, name=case.name)
    body.inertia_matrix = body.add_dofs_labels_to_matrix(inertia_matrix(case))
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=case.rho, g=case.g)
    facts["hull_panels"] = int(mesh.nb_faces)
    facts["lid_panels"] = int(lid.nb_faces) if lid is not None else 0
    facts["mesh_displacement_m3"] = float(body.disp_volume)
    return body, facts


def _free_capytaine_matrix_cache():
    """Capytaine 3.0 caches NestedBlockCirculantMatrix.to_BlockCirculantMatrix with a class-level
    lru_cache, which keeps every frequency's influence matrices alive (about 0.5 GB per frequency
    for the FPSO with both symmetries: the 24 GiB machine runs out before 46 frequencies)."""
    try:
        from capytaine.tools.block_circulant_matrices import NestedBlockCirculantMatrix
    except ImportError:
        return
    cached = getattr(NestedBlockCirculantMatrix.to_BlockCirculantMatrix, "cache_clear", None)
    if cached is not None:
        cached()


def run_bem(case: Case, progress=True) -> HydroDatabase:
    """Solve radiation and diffraction at every case frequency (and radiation at omega = inf)."""
    import capytaine as cpt
    from tqdm import tqdm

    body, facts = build_body(case)
    w_ok = facts["highest_resolved_omega_rad_s"]
    if max(case.bem.omega) > w_ok:
        logging.getLogger(__name__).warning(
            "frequencies above %.3g rad/s are shorter than 8 panel radii (%.2f m panels): their "
            "coefficients are unreliable; lower [bem] omega or [hull] panel_size", w_ok, facts["max_panel_radius_m"])
    solver = cpt.BEMSolver()
    depth = case.water_depth
    headings = np.radians(case.bem.headings_deg)
    omegas = list(case.bem.omega) + ([math.inf] if case.bem.infinite_frequency else [])
    results = []
    t0 = time.perf_counter()
    bar = tqdm(omegas, desc="BEM", unit="freq", disable=not progress)
    for w in bar:
        bar.set_postfix_str(f"omega = {w:.3g} rad/s")
        problems = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, water_depth=depth,
                                         rho=case.rho, g=case.g) for d in body.dofs]
        if math.isfinite(w):
            problems += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, water_depth=depth,
                                                rho=case.rho, g=case.g) for b in headings]
        results += solver.solve_all(problems, progress_bar=False, _check_wavelength=False, keep_details=False)
        _free_capytaine_matrix_cache()
    wall = time.perf_counter() - t0
    ds = cpt.assemble_dataset(results)
    db = from_capytaine(ds, name=case.name)
    db.inertia_matrix = inertia_matrix(case)
    db.reference_point = case.reference_point
    db.center_of_gravity = case.reference_point
    db.displaced_volume = facts["mesh_displacement_m3"]
    c44 = db.hydrostatic_stiffness[3, 3]
    facts.update(bem_wall_time_s=wall, bem_seconds_per_frequency=wall / len(omegas),
                 gm_transverse_m=c44 / (case.rho * case.g * db.displaced_volume),
                 gm_longitudinal_m=db.hydrostatic_stiffness[4, 4] / (case.rho * case.g * db.displaced_volume),
                 panels_per_shortest_wavelength=2 * np.pi * case.g / max(case.bem.omega) ** 2
                 / (2 * float(body.mesh.faces_radiuses.max())))
    db.meta.update({k: f"{v:.6g}" if isinstance(v, float) else str(v) for k, v in facts.items()})
    return db


def bem_database(case: Case, *, force=False, progress=True):
    """(database, path, computed): the case's named database ([bem] database: hybrid.hydro.database_file,
    no BEM), else the cached database if its key matches, else a new BEM run, announced (with its
    bar) unless progress is False: the first run of a case spends minutes here."""
    if case.database is not None:
        from .database_file import read_named

        return read_named(case), case.bem_path, False
    path = case.bem_path
    key = case.bem_key()
    why = "--force" if force else "no cached coefficients"
    if path.exists() and not force:
        try:
            db = HydroDatabase.load(path, check=False)
            if db.meta.get("case_key") == key:
                return db, path, False
            why = "the hull, mass or [bem] section changed since the cache was made"
        except Exception as e:           # a damaged or foreign file: say so and recompute
            logging.getLogger(__name__).warning("cache %s unreadable (%s); recomputing", path, e)
            why = "the cache is unreadable"
    if progress:
        n = len(case.bem.omega) + bool(case.bem.infinite_frequency)
        print(f"BEM ({why}): Capytaine on the {case.name} hull at {n} frequencies, done once and cached in "
              f"{path} (a few minutes on 2 cores)", flush=True)
    db = run_bem(case, progress=progress)
    db.meta["case_key"] = key
    db.meta["bem_version"] = str(BEM_VERSION)
    tmp = path.with_suffix(".tmp.h5")
    db.save(tmp)
    tmp.replace(path)                    # never leave a half-written cache behind
    db.check()
    return db, path, True


def bem_summary(db, case, computed=True):
    """What `hybrid bem` prints of a database: panels, displacement and GM, the BEM's cost (a named
    database: where it is from, its frequencies and headings, its GM)."""
    m = db.meta
    if case.database is not None:
        gm = db.hydrostatic_stiffness[3, 3] / (case.g * case.mass.mass)
        return [f"database {case.database.path} ({m.get('source')}): {db.omega.size} frequencies "
                f"{db.omega[0]:.4g}-{db.omega[-1]:.4g} rad/s, headings {', '.join(f'{h:g}' for h in db.headings_deg)} "
                f"deg, GM {gm:.3f} m from its C44 and the case's mass",
                "checked against the case (hybrid.hydro.database_file); no BEM: the case's hull and panels are unused"]
    return [f"hull panels {m.get('hull_panels')}, lid panels {m.get('lid_panels')}, "
            f"bilge radius {float(m.get('bilge_radius_m', 'nan')):.3f} m",
            f"displacement {db.displaced_volume:.1f} m^3 (case: {case.hull.displacement:.1f}), "
            f"GM {float(m.get('gm_transverse_m', 'nan')):.3f} m",
            f"BEM wall time {float(m.get('bem_wall_time_s', 'nan')):.1f} s "
            f"({float(m.get('bem_seconds_per_frequency', 'nan')):.2f} s per frequency)"
            + ("" if computed else " [cached: no BEM work done now]")]

