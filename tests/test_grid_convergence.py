"""Richardson's extrapolation and the GCI on sequences whose limit and order are known."""
import math

import pytest

from hybrid.analysis.grid_convergence import richardson


@pytest.mark.parametrize("p", [1.0, 2.0])
def test_richardson_recovers_the_limit_and_order_of_a_power_law(p):
    phi = lambda h: 1.7 + 0.4 * h**p                  # grids h, 2h, 4h
    r = richardson(phi(0.1), phi(0.2), phi(0.4))
    assert r.kind == "monotone"
    assert r.order == pytest.approx(p, rel=1e-12)
    assert r.extrapolated == pytest.approx(1.7, rel=1e-12)
    # the GCI bounds the fine grid's true error with the factor 1.25
    assert r.uncertainty == pytest.approx(1.25 * abs(phi(0.1) - 1.7), rel=1e-9)


def test_an_oscillating_sequence_is_its_range_and_an_implausible_order_is_not_determined():
    """Oscillatory: the middle of the three grids' range, +- half of it, never beyond the values;
    an observed order outside [0.5, 4] (9, or the 0.44 the FPSO's 18 % peak had on 48/96/192):
    no estimate at all, instead of an extrapolation at an assumed order."""
    r = richardson(1.0, 1.1, 0.95)                     # e21 = 0.1, e32 = -0.15
    assert r.kind == "oscillatory" and math.isnan(r.order)
    assert r.extrapolated == pytest.approx(1.025) and r.uncertainty == pytest.approx(0.075)
    assert r.extrapolated - r.uncertainty == pytest.approx(0.95) and r.extrapolated + r.uncertainty == pytest.approx(1.1)
    # the forced port-wall elevation of the old study: 8.5, 7.0, 7.9 m (coarse to fine), which the
    # old rule turned into 5.53 +- 4.4 m, outside every grid's value
    r = richardson(7.9, 7.0, 8.5)
    assert r.kind == "oscillatory" and (r.extrapolated, r.uncertainty) == pytest.approx((7.75, 0.75))
    r = richardson(1.0, 1.001, 1.5)                    # p = ln(499) / ln 2 = 9
    assert r.kind == "not determined" and r.order == pytest.approx(math.log2(499))
    assert not r.determined and math.isnan(r.extrapolated)
    slow = lambda h: 2.36 - 0.1 * h**0.44                # converging, but too slowly to extrapolate
    r = richardson(slow(1), slow(2), slow(4))
    assert r.kind == "not determined" and r.order == pytest.approx(0.44, rel=1e-9)


def test_a_grid_qualifies_only_with_the_estimates_uncertainty_and_the_runs_band_counted():
    """A second-order peak 2.0 (1 - 0.08 (24 / n)^2) on 24, 48, 96, 192 cells: Richardson on the
    three finest recovers 2.0 with the GCI 1.25 x 0.5 % x 2.0 / 3 of 96 x 68's step. 96 x 68 is
    0.5 % off, so with 2 % it qualifies (0.5 % + 0.21 %), with 0.6 % it does not; 48 x 34 (2 %
    off) fails 2 % once the uncertainty is counted; an unsettled run whose windows spread 1.5 %
    fails where the settled one passed; an undetermined point qualifies no grid."""
    from hybrid.analysis.grid_convergence import coarsest_qualifying, margin, qualifies

    f = lambda n: 2.0 * (1 - 0.08 * (24 / n) ** 2)
    grids = ((24, 17), (48, 34), (96, 68), (192, 136))
    vals = [f(g[0]) for g in grids]
    est = richardson(vals[3], vals[2], vals[1])
    assert est.extrapolated == pytest.approx(2.0, rel=1e-12)
    assert est.uncertainty == pytest.approx(1.25 * abs(vals[3] - vals[2]) / 3, rel=1e-9)
    assert margin("peak", vals[2], est) == pytest.approx(0.005 + est.uncertainty / 2.0, rel=1e-9)
    assert qualifies("peak", vals[2], est, 0.0, 0.02, 0.02) and not qualifies("peak", vals[2], est, 0.0, 0.006, 0.02)
    assert not qualifies("peak", vals[1], est, 0.0, 0.02, 0.02)           # exactly 2 % off: the GCI tips it
    assert not qualifies("peak", vals[2], est, 0.015 * vals[2], 0.02, 0.02)
    no_band = [0.0] * 4
    assert coarsest_qualifying([("peak", vals, no_band, est)], grids, 0.02, 0.02) == (96, 68)
    # a trough judged in deg/m: 0.05 + 0.16 (24 / n)^2
    tr = lambda n: 0.05 + 0.16 * (24 / n) ** 2
    tv = [tr(g[0]) for g in grids]
    test = richardson(tv[3], tv[2], tv[1])
    pts = [("peak", vals, no_band, est), ("trough", tv, no_band, test)]
    assert coarsest_qualifying(pts, grids, 0.02, 0.02) == (96, 68)          # 0.01 + 0.004 deg/m
    assert coarsest_qualifying(pts, grids, 0.02, 0.012) == (192, 136)
    undetermined = richardson(1.0, 1.001, 1.5)
    assert coarsest_qualifying(pts + [("between", [1.0] * 4, no_band, undetermined)], grids, 0.02, 0.02) is None
    assert coarsest_qualifying([("peak", vals[:2] + [None, None], no_band, est)], grids, 0.02, 0.02) is None


def test_grids_that_agree_within_the_floor_are_converged():
    r = richardson(2.0, 2.0005, 2.2, floor=0.001)
    assert r.kind == "converged" and r.extrapolated == 2.0
    assert r.uncertainty == pytest.approx(3 * 0.1995 / 2)     # the coarse step, first order, factor 3
    with pytest.raises(ValueError, match="finite"):
        richardson(float("nan"), 1.0, 1.0)


def test_a_grids_errors_and_note_come_from_the_study_points():
    """A study on a second-order power law: each grid's peak error relative to the limit and its
    trough error in deg/m, as the note that `hybrid compare` prints gives them."""
    from hybrid.analysis.grid_convergence import grid_errors, grid_note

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
    assert "uncertainty counted" in note and "not determined" not in note
    note = grid_note({"points": pts + [{"kind": "peak", "roll_deg_per_m": {}, "converged_deg_per_m": None}],
                      "default": None}, (24, 17))
    assert "no grid of the study is within" in note and "1 of 3 points without an estimate: not determined" in note


def test_the_verdict_per_filling_names_the_points_a_grid_misses():
    from hybrid.analysis.grid_convergence import grid_note, grid_verdict

    pts = [{"fill": 0.18, "omega_rad_s": 0.51, "kind": "between", "roll_deg_per_m": {"96x68": 0.635},
            "converged_deg_per_m": 0.622, "margin": {"96x68": 0.026}},
           {"fill": 0.18, "omega_rad_s": 0.60, "kind": "peak", "roll_deg_per_m": {"96x68": 2.26},
            "converged_deg_per_m": None, "margin": {"96x68": None}},
           {"fill": 0.37, "omega_rad_s": 0.60, "kind": "trough", "roll_deg_per_m": {"96x68": 0.037},
            "converged_deg_per_m": 0.038, "margin": {"96x68": 0.002}}]
    study = {"points": pts, "default": None, "peak_tolerance": 0.02, "trough_tolerance_deg_per_m": 0.02}
    v = grid_verdict(study, (96, 68))
    assert v == {0.18: "not: 0.51 rad/s 2.60 %, 0.60 rad/s not determined", 0.37: "qualifies"}
    assert grid_verdict(study, (24, 17)) == {}
    note = grid_note(study, (96, 68))
    assert "18 % not: 0.51 rad/s 2.60 %, 0.60 rad/s not determined; 37 % qualifies" in note


def test_a_curve_is_measured_against_the_estimate_in_percent_of_the_fillings_peak(tmp_path):
    """hybrid compare --quick and benchmarks/rao_cli.py print each VOF run at a study point against
    the grid-converged roll, in % of the largest estimate at that filling (the peak the issue's
    1 % and 2 % are of), and say where the study has no estimate; --quick's VOF frequencies are
    the study's points of the filling."""
    from hybrid.analysis.grid_convergence import distance_lines
    from hybrid.studies.compare import QUICK, QUICK_VOF_BEAM, vof_frequencies

    study = {"points": [
        {"fill": 0.37, "omega_rad_s": 0.42, "kind": "peak", "converged_deg_per_m": 2.0, "uncertainty_deg_per_m": 0.02},
        {"fill": 0.37, "omega_rad_s": 0.60, "kind": "trough", "converged_deg_per_m": 0.05, "uncertainty_deg_per_m": 0.001},
        {"fill": 0.37, "omega_rad_s": 0.72, "kind": "peak", "converged_deg_per_m": None, "convergence": "not determined"},
        {"fill": 0.56, "omega_rad_s": 0.45, "kind": "peak", "converged_deg_per_m": 1.0, "uncertainty_deg_per_m": 0.01}]}
    roll = {0.42: (2.01, "settled", 0.001), 0.6: (0.07, "beating", 0.01), 0.72: (1.3, "beating", 0.03)}
    lines = distance_lines(study, 0.37, roll)
    assert len(lines) == 3
    assert "+0.50 % of the peak 2.000" in lines[0]
    assert "+1.00 % of the peak 2.000" in lines[1] and "beating" in lines[1]   # 0.02 deg/m of a 2 deg/m peak
    assert "no estimate" in lines[2]
    assert distance_lines(study, 0.18, roll) == []

    class Case:
        grid_study_path = None

    import json

    Case.grid_study_path = tmp_path / "study.json"
    Case.grid_study_path.write_text(json.dumps(study))
    assert list(vof_frequencies(Case, QUICK, "beam", 0.37)) == [0.42, 0.60, 0.72]
    assert tuple(vof_frequencies(Case, QUICK, "beam", 0.18)) == QUICK_VOF_BEAM
    assert tuple(vof_frequencies(Case, QUICK, "head", 0.37)) == QUICK["vof_head"]
