"""vof2d: a 2D two-phase VOF Navier-Stokes tank solver in the moving tank frame.

Driven by a prescribed rigid motion of its tank (TankMotion), it returns the fluid's loads on
the walls (Loads); it knows nothing of ships.
"""
from ._cache import guard

guard()                      # before any kernel is loaded from numba's cache (vof2d._cache)

from .frame import TankMotion  # noqa: E402
from .loads import Loads  # noqa: E402
from .tank import AIR, WATER, Fluid, Tank, TankError  # noqa: E402

__all__ = ["Tank", "TankMotion", "Loads", "Fluid", "WATER", "AIR", "TankError"]
