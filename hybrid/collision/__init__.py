"""Symmetric ship-ship collision with sloshing (seed 000: Tabri, Matusiak & Varsta 2009).

A striking ship A with two partially filled tanks hits a struck ship B at right angles
amidships. Each ship obeys the 6-DOF rigid-body equations in its own axes with its
infinite-frequency added masses (seed 000 Appendix A); the tanks of A are either frozen masses
(`rigid`), Graham-Rodriguez mass-spring modes along A's surge (`linear`, Appendix B), or vof2d
longitudinal sections driven by A's surge, heave and pitch (`vof`). The contact is a rigid
axisymmetric bulb crushing a foam block (plastic loading at the foam's crushing strength over
the bulb's contact area, elastic unloading); E_D is the contact force's work over the
penetration.

Modules: case (the TOML of the test matrix), ships (equations of motion), contact (bulb and
foam), sloshing (equivalent masses and springs), run (integration), report (table, figures).
"""
from .case import CollisionCase, CollisionTest, load_collision_case
from .run import CollisionResult, minorsky_ratio, run_collision

__all__ = ["CollisionCase", "CollisionTest", "load_collision_case", "CollisionResult", "minorsky_ratio",
           "run_collision"]
