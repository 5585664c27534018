"""What a number given by a user may be: the limits of each named quantity, written once, and
used by the case loader (hybrid.input.case), the command line's flags (hybrid.arguments) and the Python
API (Setup.build, RunSpec). A value that breaks its limit gives one InputError that names the
input and what to give instead; NaN and inf are refused unless the quantity allows inf.
"""
from __future__ import annotations

import math


class InputError(ValueError):
    """An input that cannot be used; the message names it and says what to give."""


# quantity: (limits, unit). Limits: positive (> 0), nonneg (>= 0), below (< x), at_most (<= x),
# integer, inf (inf allowed), fraction (in (0, 1)), angle (degrees in [0, 360)).
QUANTITIES = {
    "omega": (dict(positive=True), "rad/s"),
    "amplitude": (dict(positive=True), "m"),
    "heading_deg": (dict(angle=True), "deg"),
    "fill": (dict(fraction=True), "a fraction of the tank height"),
    "roll_damping_ratio": (dict(nonneg=True, below=1.0), "a fraction of critical"),
    "tank_damping_ratio": (dict(nonneg=True, below=1.0), "a fraction of critical"),
    "hs": (dict(positive=True), "m"),
    "duration": (dict(positive=True), "s"),
    "water_depth": (dict(positive=True, inf=True), "m"),
    "count": (dict(positive=True, integer=True), ""),
    "seed": (dict(nonneg=True, integer=True), ""),
    "peak_enhancement": (dict(positive=True), "JONSWAP gamma, 1 for Pierson-Moskowitz"),
    "log_decrement": (dict(nonneg=True), ""),
}


def problem(v, *, positive=False, nonneg=False, below=None, at_most=None, integer=False, inf=False,
            fraction=False, angle=False):
    """What is wrong with v as a number within these limits (a phrase), or None."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return f"must be a number, got {v!r}"
    if math.isnan(v):
        return "is NaN; give a number"
    if math.isinf(v) and not (inf and v > 0):
        return f"is {v}; give a finite number"
    if integer and v != int(v):
        return f"must be a whole number, got {v}"
    if fraction and not 0 < v < 1:
        return f"must be in (0, 1), got {v}"
    if angle and not 0 <= v < 360:
        return f"must be in [0, 360) degrees, got {v}"
    if positive and not v > 0:
        return f"must be > 0, got {v}"
    if nonneg and v < 0:
        return f"must be >= 0, got {v}"
    if below is not None and not v < below:
        return f"must be < {below:g}, got {v}"
    if at_most is not None and not v <= at_most:
        return f"must be <= {at_most:g}, got {v}"
    return None


def limits(quantity):
    return QUANTITIES[quantity][0]


def complaint(v, quantity=None, **kw):
    """What is wrong with v as this quantity (a key of QUANTITIES), with its unit, or None; kw:
    further limits."""
    lim, unit = QUANTITIES[quantity] if quantity else ({}, "")
    why = problem(v, **{**lim, **kw})
    return why and why + (f" ({unit})" if unit else "")


def as_quantity(v, quantity=None, **kw):
    """v as the quantity's type: int where it is whole, float otherwise."""
    whole = (limits(quantity) if quantity else {}).get("integer") or kw.get("integer")
    return int(v) if whole else float(v)


def check(name, v, quantity=None, **kw):
    """v as a float (int where the quantity is whole), or InputError "name: what is wrong (unit)".
    quantity: a key of QUANTITIES (default: name itself if it is one); kw: further limits."""
    q = quantity or (name if name in QUANTITIES else None)
    why = complaint(v, q, **kw)
    if why:
        raise InputError(f"{name}: {why}")
    return as_quantity(v, q, **kw)


def optional(name, v, quantity=None, **kw):
    """check() unless v is None (the case's value is then used)."""
    return None if v is None else check(name, v, quantity, **kw)
