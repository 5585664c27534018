"""The parametric stadium hull: exact volume, mesh convergence, a lid that closes the waterplane."""
import numpy as np
import pytest
from scipy.integrate import dblquad

from hybrid.hydro.hull import StadiumHull


def test_exact_volume_against_direct_integration():
    """Volume as the integral of the local draught over the waterplane (independent of Pappus)."""
    h = StadiumHull(length=30.0, beam=10.0, draught=4.0, bilge_radius=1.5)
    R, half_mid, r, T = h.end_radius, h.midbody / 2, h.bilge_radius, h.draught

    def depth(dist_to_edge):                # local draught at a distance from the waterline
        if dist_to_edge >= r:
            return T
        return T - r + np.sqrt(r**2 - (r - dist_to_edge) ** 2)

    def local(y, x):
        e = (R - abs(y)) if abs(x) <= half_mid else R - np.hypot(abs(x) - half_mid, y)
        return depth(e) if e > 0 else 0.0

    quarter = dblquad(local, 0, half_mid + R, lambda x: 0, lambda x: R if x <= half_mid else
                      np.sqrt(max(R**2 - (x - half_mid) ** 2, 0)), epsabs=1e-6)[0]
    assert h.volume() == pytest.approx(4 * quarter, rel=1e-5)


def test_mesh_volume_converges_to_the_exact_surface_at_second_order():
    h = StadiumHull(length=285.0, beam=63.0, draught=13.0, bilge_radius=3.8)
    errs = [abs(h.mesh_volume(ps) - h.volume()) for ps in (2.0, 1.0, 0.5)]
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 1.7), rates


def test_displacement_is_matched_on_the_mesh():
    h = StadiumHull.with_displacement(285.0, 63.0, 13.0, 220017.6, panel_size=3.4)
    assert h.mesh_volume(3.4) == pytest.approx(220017.6, rel=1e-9)
    exact = StadiumHull.with_displacement(285.0, 63.0, 13.0, 220017.6)
    assert exact.volume() == pytest.approx(220017.6, rel=1e-9)
    assert 3.0 < h.bilge_radius < exact.bilge_radius < 4.5


def test_capytaine_sees_the_same_body_and_the_lid_closes_the_waterplane():
    import capytaine as cpt

    h = StadiumHull.with_displacement(285.0, 63.0, 13.0, 220017.6, panel_size=6.0)
    hull, lid = h.meshes(6.0, lid_depth=0.9)
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid)
    assert body.disp_volume == pytest.approx(220017.6, rel=1e-4)
    wl_area = body.waterplane_area                      # from the hull alone
    lid_area = float(np.sum(lid.faces_areas))
    assert lid_area == pytest.approx(wl_area, rel=1e-6)   # no gap along the curved ends
    assert np.all(lid.merged().vertices[:, 2] == -0.9)
    # the lid's rim is a row of hull vertices: the lid closes the hull exactly at its depth
    hull_pts = {tuple(np.round(v, 9)) for v in hull.merged().vertices}
    on_hull = sum(tuple(np.round(v, 9)) in hull_pts for v in lid.merged().vertices)
    n_quarter = len(h._waterline(6.0)[0])               # waterline points of one quarter
    assert on_hull == 4 * (n_quarter - 1)                # the whole rim, and nothing else
    n = hull.merged().faces_normals
    c = hull.merged().faces_centers
    outward = np.einsum("ij,ij->i", n[:, :2], c[:, :2])
    assert np.mean(outward[np.abs(c[:, 2]) < 6.0] > 0) > 0.99    # wall normals point into the water


def test_bad_geometry_is_refused():
    with pytest.raises(ValueError, match="draught must be > 0"):
        StadiumHull(100.0, 20.0, -5.0, 1.0)
    with pytest.raises(ValueError, match="not reachable"):
        StadiumHull.with_displacement(100.0, 20.0, 5.0, 1e9)
