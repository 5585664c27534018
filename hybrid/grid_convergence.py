"""Grid convergence of a CFD answer: observed order, Richardson's extrapolation and the grid
convergence index (Roache; the procedure of Celik et al., J. Fluids Eng. 130, 2008, for a
constant refinement ratio r).

Three grids, fine to coarse, phi_1, phi_2, phi_3: e21 = phi_2 - phi_1, e32 = phi_3 - phi_2.
Monotone convergence (e32 / e21 > 0): p = ln(e32 / e21) / ln r, phi_ext = phi_1 + (phi_1 - phi_2)
/ (r^p - 1), GCI_fine = 1.25 |phi_1 - phi_2| / (r^p - 1) (an uncertainty in the units of phi, not
relative, so that a near-zero trough is judged on its own scale). Where the observed order is
not believable (oscillatory convergence, or p outside [p_min, p_max]) the extrapolation takes
the scheme's formal order and the safety factor 3 instead of 1.25 (Roache's advice for two-grid
estimates): the answer then says which it did.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Richardson:
    order: float                 # observed order (nan where e32 / e21 <= 0)
    order_used: float            # the order behind the extrapolation
    extrapolated: float          # the grid-converged estimate
    uncertainty: float           # GCI of the finest grid, in the units of the values
    kind: str                    # "monotone", "oscillatory", "order out of range", "converged"


def richardson(fine, medium, coarse, ratio=2.0, *, formal_order=1.0, p_min=0.5, p_max=4.0, floor=0.0):
    """Richardson's estimate from three grids refined by `ratio` each time. floor: a difference
    below which two grids count as equal (round-off, or the settling tolerance of the runs)."""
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
    p = math.log(q) / math.log(ratio) if q > 0 else math.nan
    if q > 0 and p_min <= p <= p_max:
        p_used, safety, kind = p, 1.25, "monotone"
    else:
        p_used, safety = formal_order, 3.0
        kind = "oscillatory" if q <= 0 else "order out of range"
    gain = ratio**p_used - 1.0
    return Richardson(p, p_used, fine - e21 / gain, safety * abs(e21) / gain, kind)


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


def grid_note(study, cells):
    """One line: how far the grid `cells` is from the study's grid-converged roll, or None."""
    if study is None:
        return None
    peak, trough = grid_errors(study["points"], cells)
    chosen = study.get("default")
    tol = f"{100 * study.get('peak_tolerance', 0.02):g} % / {study.get('trough_tolerance_deg_per_m', 0.02):g} deg/m"
    tail = (f"; the coarsest grid within {tol} of it: {chosen[0]} x {chosen[1]}" if chosen
            else f"; no grid of the study is within {tol} of it")
    if peak is None and trough is None:
        return f"VOF sections {cells[0]} x {cells[1]}: not in the grid study{tail}"
    parts = []
    if peak is not None:
        parts.append(f"peaks up to {100 * peak:.1f} %")
    if trough is not None:
        parts.append(f"troughs up to {trough:.3f} deg/m")
    return (f"VOF sections {cells[0]} x {cells[1]}: the grid study puts its roll {' and '.join(parts)} from the "
            f"grid-converged estimate{tail}")
