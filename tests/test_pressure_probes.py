"""Wall pressure probes of the VOF tank (vof2d.pressure): hydrostatics, linear sloshing theory,
and the wall pressures' integral against the tank's reported load."""

import numpy as np
import pytest

from vof2d import Tank, TankMotion
from vof2d.checks import harmonic_fit, periodic_sway
from vof2d.linear import sway_pressure
from vof2d.pressure import wall_points

G = 9.81
RL, RG = 1000.0, 1.0


@pytest.mark.parametrize("phi,cells", [(0.0, (40, 28)), (0.0, (41, 23)), (0.05, (40, 24)), (0.05, (41, 23))])
def test_at_rest_the_probes_read_the_hydrostatic_pressure(phi, cells):
    """A tank at rest, level (its surface on a cell face, or inside a cell) or heeled 0.05 rad with
    its surface level in space: every probe, on the walls, in the corners, inside the liquid, in
    the gas and on the roof, reads rho (G.x - G.x_surface) less the gas's at the roof's centre, to
    1e-6 of it; the sub-steps' peak is the value (nothing moves), and the probes in the liquid are
    wet (their cell's liquid fraction 1), those in the gas dry (0)."""
    b, height, h = 1.0, 0.6, 0.3
    m = TankMotion(phi=phi)
    gx, gy = m.uniform_acceleration(G)
    s = -gx / gy                                      # the level surface in tank axes: y = h + s x
    pts = np.array([[-0.5, 0.0], [-0.5, 0.1], [0.5, 0.2], [0.0, 0.0], [0.2, 0.1], [0.5, 0.0], [0.3, 0.2],
                    [0.5, 0.6], [-0.5, 0.55], [0.1, 0.5]])
    t = Tank(b, height, h, cells, initial_surface=lambda x: s * x, initial_motion=m, pressure_probes=pts)
    for _ in range(20):
        t.advance(0.01, m)
    value, peak, wet = t.take_pressures(wetness=True)
    pot = gx * pts[:, 0] + gy * pts[:, 1]
    pot_s, pot_roof = gy * h, gy * height              # the surface passes through (0, h)
    rho = np.where(pts[:, 1] < h + s * pts[:, 0], RL, RG)
    exact = rho * (pot - pot_s) - RG * (pot_roof - pot_s)
    assert np.all(np.abs(value - exact) <= 1e-6 * np.abs(exact) + 1e-9)
    # a probe in the gas reads the gas's own (small) hydrostatic pressure, not the liquid's
    assert 0.0 < value[-1] < 2 * RG * G * height
    assert np.all(np.abs(peak - value) <= 1e-6 * np.abs(exact) + 1e-9)
    np.testing.assert_array_equal(wet, np.where(rho == RL, 1.0, 0.0))


WALL_PROBES = np.array([[-0.5, 0.05], [-0.5, 0.2], [0.5, 0.2], [-0.5, 0.0], [0.25, 0.0]])


def test_forced_sway_wall_pressure_against_linear_theory_and_converging():
    """Sway 1 mm at 0.9 w1 of a 1.0 x 0.7 m tank with 0.35 m of water, started from rest (the
    liquid at rest in the tank: nothing of the linear answer is given to it): the first harmonic
    of the pressure at the walls (two heights on the left, one on the right) and on the bottom,
    fitted beside the free first mode and a constant over the 8 periods after the first 2,
    against the modal solution of linear potential theory (vof2d.linear.sway_pressure). Measured
    largest errors 5.6, 2.2, 1.26 % on 20, 40 and 80 cells (order about 1.3, then 0.8); asserted
    6, 2.5 and 1.4 %, and each finer grid's error below 0.6 of the coarser's."""
    errors = []
    for n, tol in ((20, 0.06), (40, 0.025), (80, 0.014)):
        ts, values, _, _, w, w1 = periodic_sway(n, 0.9, WALL_PROBES, periods=10, start="rest")
        sel = ts > 2 * (2 * np.pi / w)
        forced = harmonic_fit(ts[sel], values[sel], w, (w1,), constant=True)
        ref = sway_pressure(1.0, 0.35, 0.001, w, WALL_PROBES[:, 0], WALL_PROBES[:, 1])
        keep = np.abs(ref) > 1e-6                     # the bottom's centre line is a node
        rel = np.abs(forced[keep] - ref[keep]) / np.abs(ref[keep])
        assert np.all(rel < tol), (n, rel)
        errors.append(rel)
    errors = np.array(errors)
    assert np.all(errors[1] < 0.6 * errors[0]) and np.all(errors[2] < 0.6 * errors[1]), errors


def test_the_wall_pressures_integrate_to_the_reported_load():
    """Forced sway 1 mm at 0.9 w1, 40 x 28 cells: the pressure at every wall face centre summed
    over the walls (force: p n dS; moment about the tank's moment centre: r x p n dS) against the
    load the tank reports from its momentum balance, within 0.3 % of the amplitude of each load's
    oscillating part at every output time (measured 0.068 % for F_x, 0.087 % for F_y, whose
    3,437 N/m of weight is not counted in the scale, 0.15 % for the moment; the walls' shear
    stress is the rest). With rows a third of a period apart the probes' sub-step peak still
    finds the pressure's crest, which the rows miss by more than 3 % of its range."""
    pts, normals, lengths = wall_points(1.0, 0.7, 40, 28)
    ts, values, peaks, loads, w, _ = periodic_sway(40, 0.9, pts)
    force = values @ (normals * lengths[:, None])
    moment = values @ (lengths * (pts[:, 0] * normals[:, 1] - pts[:, 1] * normals[:, 0]))
    for k, total in enumerate((force[:, 0], force[:, 1], moment)):
        ref = loads[:, k]
        scale = np.max(np.abs(ref - ref.mean()))
        assert np.max(np.abs(total - ref)) < 0.003 * scale, (k, np.max(np.abs(total - ref)) / scale)
    # read every 8th step (a third of a period): the peak is the largest of all the sub-steps
    # between, so at least every row's last sub-step value, and it finds the crest the rows miss
    left = int(np.argmin(np.abs(pts[:, 0] + 0.5) + np.abs(pts[:, 1] - 0.05)))
    _, v8, p8, _, _, _ = periodic_sway(40, 0.9, pts[[left]], take_every=8)
    read = ~np.isnan(p8[:, 0])
    crest, rng = values[:, left].max(), np.ptp(values[:, left])
    assert p8[read, 0].max() == pytest.approx(crest, abs=0.01 * rng)
    assert v8[read, 0].max() < crest - 0.03 * rng
