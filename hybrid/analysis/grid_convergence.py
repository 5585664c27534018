"""Grid convergence of a CFD answer: observed order, Richardson's extrapolation and the grid
convergence index (Roache; the procedure of Celik et al., J. Fluids Eng. 130, 2008, for a
constant refinement ratio r), and the judgement of a grid against the estimate.

Three grids, fine to coarse, phi_1, phi_2, phi_3: e21 = phi_2 - phi_1, e32 = phi_3 - phi_2.
Monotone convergence (e32 / e21 > 0) with the observed order p = ln(e32 / e21) / ln r in
[p_min, p_max]: phi_ext = phi_1 + (phi_1 - phi_2) / (r^p - 1), GCI_fine = 1.25 |phi_1 - phi_2| /
(r^p - 1) (an uncertainty in the units of phi, not relative, so that a near-zero trough is
judged on its own scale). Otherwise nothing is extrapolated:
  - oscillatory (e32 / e21 < 0): the estimate is the middle of the three grids' range and its
    uncertainty half the range, an answer inside the values the grids gave, never beyond them;
  - order out of [p_min, p_max] ("not determined"): no estimate (nan): the grids are not yet in
    the asymptotic range (p < p_min), or the coarse grid is off by chance (p > p_max); refine.
Grids that agree within `floor` (round-off, the runs' settling tolerance) are "converged".

A grid qualifies at a point when its error plus the estimate's uncertainty plus the band of an
unsettled run's last windows is within the tolerance: relative at peaks and between them, in the
value's units at troughs. A point whose estimate is not determined qualifies no grid.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Richardson:
    order: float                 # observed order (nan where e32 / e21 <= 0)
    order_used: float            # the order behind the extrapolation (nan where none)
    extrapolated: float          # the grid-converged estimate (nan where not determined)
    uncertainty: float           # GCI of the finest grid, or half the range: in the units of the values
    kind: str                    # "monotone", "oscillatory", "not determined", "converged"

    @property
    def determined(self):
        return math.isfinite(self.extrapolated)


def richardson(fine, medium, coarse, ratio=2.0, *, formal_order=1.0, p_min=0.5, p_max=4.0, floor=0.0):
    """Richardson's estimate from three grids refined by `ratio` each time. floor: a difference
    below which two grids count as equal (round-off, or the settling tolerance of the runs);
    formal_order: the order that sets the uncertainty where only the two finest agree."""
    for v in (fine, medium, coarse, ratio):
        if not math.isfinite(v):
            raise ValueError(f"grid values must be finite, got {fine}, {medium}, {coarse} (ratio {ratio})")
    if ratio <= 1.0:
        raise ValueError(f"the refinement ratio must be > 1, got {ratio}")
    e21, e32 = medium - fine, coarse - medium
    if abs(e21) <= floor and abs(e32) <= floor:
        return Richardson(math.nan, formal_order, fine, floor, "converged")
    if abs(e21) <= floor:
        # the two finest agree: the coarse grid's difference sets the scale at the formal order
        gain = ratio**formal_order - 1.0
        return Richardson(math.nan, formal_order, fine, 3.0 * abs(e32) / gain / ratio**formal_order, "converged")
    q = e32 / e21
    if q <= 0:
        lo, hi = min(fine, medium, coarse), max(fine, medium, coarse)
        return Richardson(math.nan, math.nan, 0.5 * (lo + hi), 0.5 * (hi - lo), "oscillatory")
    p = math.log(q) / math.log(ratio)
    if not p_min <= p <= p_max:
        return Richardson(p, math.nan, math.nan, math.nan, "not determined")
    gain = ratio**p - 1.0
    return Richardson(p, p, fine - e21 / gain, 1.25 * abs(e21) / gain, "monotone")


def margin(kind, value, est, band=0.0):
    """|value - estimate| + the estimate's uncertainty + band (an unsettled run's window spread,
    in the value's units): relative to the estimate at peaks and between, absolute at troughs;
    inf where the estimate is not determined."""
    if est is None or not est.determined:
        return math.inf
    total = abs(value - est.extrapolated) + est.uncertainty + abs(band)
    return total if kind == "trough" else total / abs(est.extrapolated)


def qualifies(kind, value, est, band, peak_tol, trough_tol):
    """Whether a grid's value at a study point is within the tolerance once the estimate's
    uncertainty and the run's band are counted (margin)."""
    return margin(kind, value, est, band) <= (trough_tol if kind == "trough" else peak_tol)


def coarsest_qualifying(points, grids, peak_tol, trough_tol):
    """The coarsest of grids that qualifies at every point, or None. points: (kind, values per
    grid (None where not run), bands per grid, Richardson estimate or None)."""
    for gi, g in enumerate(grids):
        if all(vals[gi] is not None and qualifies(kind, vals[gi], est, bands[gi], peak_tol, trough_tol)
               for kind, vals, bands, est in points):
            return g
    return None


def point_error(kind, value, converged):
    """A grid's error at a study point: relative to the converged value at peaks (and between),
    in deg/m at troughs (a near-zero trough is judged on its own scale)."""
    return abs(value - converged) if kind == "trough" else abs(value - converged) / abs(converged)


def grid_errors(points, cells):
    """(largest peak error relative to the converged estimate, largest trough error in deg/m) of the
    grid `cells` over a grid study's points (the summary's "points"); None where the study did not
    run that grid or has no estimate."""
    key = f"{cells[0]}x{cells[1]}"
    peak = trough = None
    for pt in points:
        v, est = pt["roll_deg_per_m"].get(key), pt.get("converged_deg_per_m")
        if v is None or est is None:
            continue
        if pt["kind"] == "peak":
            peak = max(peak or 0.0, point_error("peak", v, est))
        elif pt["kind"] == "trough":
            trough = max(trough or 0.0, point_error("trough", v, est))
    return peak, trough


def load_study(path):
    """A grid study's summary (dict) or None if there is none at path."""
    path = Path(path)
    return json.loads(path.read_text()) if path.exists() else None


def grid_verdict(study, cells):
    """Per filling (fraction -> text) whether the grid `cells` qualifies at every point of the
    study (its stored margins, the uncertainty counted), and where not, the worst point; {} where
    the study has no margins for that grid."""
    key = f"{cells[0]}x{cells[1]}"
    tol = {"peak": study.get("peak_tolerance", 0.02), "between": study.get("peak_tolerance", 0.02),
           "trough": study.get("trough_tolerance_deg_per_m", 0.02)}
    out = {}
    for fill in sorted({pt["fill"] for pt in study["points"] if "fill" in pt}):
        pts = [pt for pt in study["points"] if pt.get("fill") == fill and key in pt.get("margin", {})]
        if not pts:
            continue
        bad = []
        for pt in pts:
            m = pt["margin"][key]
            where = f"{pt['omega_rad_s']:.2f} rad/s"
            if m is None:
                bad.append(f"{where} not determined")
            elif m > tol[pt["kind"]]:
                bad.append(f"{where} {m:.3f} deg/m" if pt["kind"] == "trough" else f"{where} {100 * m:.2f} %")
        out[fill] = "qualifies" if not bad else "not: " + ", ".join(bad)
    return out


def grid_note(study, cells):
    """One line: how far the grid `cells` is from the study's grid-converged roll, or None."""
    if study is None:
        return None
    peak, trough = grid_errors(study["points"], cells)
    chosen = study.get("default")
    tol = f"{100 * study.get('peak_tolerance', 0.02):g} % / {study.get('trough_tolerance_deg_per_m', 0.02):g} deg/m"
    open_ = sum(1 for pt in study["points"] if pt.get("converged_deg_per_m") is None)
    tail = (f"; the coarsest grid within {tol} of it, the estimate's uncertainty counted: {chosen[0]} x {chosen[1]}"
            if chosen else f"; no grid of the study is within {tol} of it, the estimate's uncertainty counted")
    if open_:
        tail += f" ({open_} of {len(study['points'])} points without an estimate: not determined)"
    if peak is None and trough is None:
        return f"VOF sections {cells[0]} x {cells[1]}: not in the grid study{tail}"
    parts = []
    if peak is not None:
        parts.append(f"peaks up to {100 * peak:.1f} %")
    if trough is not None:
        parts.append(f"troughs up to {trough:.3f} deg/m")
    verdict = grid_verdict(study, cells)
    if verdict:
        tail += "; this grid by filling: " + "; ".join(f"{100 * f:.0f} % {v}" for f, v in verdict.items())
    return (f"VOF sections {cells[0]} x {cells[1]}: the grid study puts its roll {' and '.join(parts)} from the "
            f"grid-converged estimate{tail}")


def distance_lines(study, fill, roll):
    """Lines, one per point of the study at `fill`: a curve's roll there (roll: {omega rad/s
    rounded to 4 places: (deg/m, state, uncertainty deg/m)}) against the grid-converged estimate,
    the difference in % of the largest estimate at that filling (the peak the issue's tolerances
    are of). Points the curve lacks are left out; points without an estimate say so."""
    pts = points_at(study, fill)
    peak = max((pt["converged_deg_per_m"] for pt in pts if pt.get("converged_deg_per_m") is not None), default=None)
    out = []
    for pt in pts:
        w = round(pt["omega_rad_s"], 4)
        if w not in roll:
            continue
        v, state, u = roll[w]
        head = f"{100 * fill:.0f} %, {w:.2f} rad/s ({pt['kind']}): {v:.4f} deg/m ({state}, +- {u:.2g})"
        est = pt.get("converged_deg_per_m")
        if est is None or peak is None:
            out.append(f"{head}; the grid study has no estimate here ({pt.get('convergence', 'not determined')})")
            continue
        out.append(f"{head} against {est:.4f} +- {pt['uncertainty_deg_per_m']:.4f}: "
                   f"{100 * (v - est) / peak:+.2f} % of the peak {peak:.3f}")
    return out


def points_at(study, fill):
    """The study's points at `fill` (a study may be None: none)."""
    return [pt for pt in (study or {}).get("points", []) if abs(pt["fill"] - fill) < 1e-9]


def study_frequencies(study, fill):
    """The study's points' frequencies at `fill` (rad/s, ascending), [] where it has none."""
    return sorted(pt["omega_rad_s"] for pt in points_at(study, fill))
