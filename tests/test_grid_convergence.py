"""Richardson's extrapolation and the GCI on sequences whose limit and order are known."""
import math

import pytest

from hybrid.grid_convergence import richardson


@pytest.mark.parametrize("p", [1.0, 2.0])
def test_richardson_recovers_the_limit_and_order_of_a_power_law(p):
    phi = lambda h: 1.7 + 0.4 * h**p                  # grids h, 2h, 4h
    r = richardson(phi(0.1), phi(0.2), phi(0.4))
    assert r.kind == "monotone"
    assert r.order == pytest.approx(p, rel=1e-12)
    assert r.extrapolated == pytest.approx(1.7, rel=1e-12)
    # the GCI bounds the fine grid's true error with the factor 1.25
    assert r.uncertainty == pytest.approx(1.25 * abs(phi(0.1) - 1.7), rel=1e-9)


def test_oscillating_or_implausible_orders_fall_back_to_first_order_with_factor_three():
    r = richardson(1.0, 1.1, 0.95)                     # e21 = 0.1, e32 = -0.15
    assert r.kind == "oscillatory" and math.isnan(r.order) and r.order_used == 1.0
    assert r.extrapolated == pytest.approx(0.9) and r.uncertainty == pytest.approx(0.3)
    r = richardson(1.0, 1.001, 1.5)                    # p = ln(499) / ln 2 = 9
    assert r.kind == "order out of range" and r.order == pytest.approx(math.log2(499))


def test_grids_that_agree_within_the_floor_are_converged():
    r = richardson(2.0, 2.0005, 2.2, floor=0.001)
    assert r.kind == "converged" and r.extrapolated == 2.0
    assert r.uncertainty == pytest.approx(3 * 0.1995 / 2)     # the coarse step, first order, factor 3
    with pytest.raises(ValueError, match="finite"):
        richardson(float("nan"), 1.0, 1.0)


def test_a_grids_errors_and_note_come_from_the_study_points():
    """A study on a second-order power law: each grid's peak error relative to the limit and its
    trough error in deg/m, as the note that `hybrid compare` prints gives them."""
    from hybrid.grid_convergence import grid_errors, grid_note

    peak = lambda n: 2.0 * (1 - (24 / n) ** 2 * 0.08)          # 8 % low on 24, 2 % on 48
    trough = lambda n: 0.05 + 0.16 * (24 / n) ** 2              # +0.16 deg/m on 24, +0.04 on 48
    grids = ((24, 17), (48, 34), (96, 68))
    pts = []
    for kind, f in (("peak", peak), ("trough", trough)):
        vals = {f"{a}x{b}": f(a) for a, b in grids}
        est = richardson(f(96), f(48), f(24)).extrapolated
        pts.append({"kind": kind, "roll_deg_per_m": vals, "converged_deg_per_m": est})
    assert pts[0]["converged_deg_per_m"] == pytest.approx(2.0, rel=1e-12)
    p, t = grid_errors(pts, (48, 34))
    assert p == pytest.approx(0.02, rel=1e-9) and t == pytest.approx(0.04, rel=1e-9)
    assert grid_errors(pts, (190, 130)) == (None, None)
    note = grid_note({"points": pts, "default": [96, 68]}, (24, 17))
    assert "peaks up to 8.0 %" in note and "troughs up to 0.160 deg/m" in note and "96 x 68" in note
