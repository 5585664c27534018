"""Tank models behind one interface.

Every model is built for one tank of the case at one filling and offers (TankModel, the
interface as a Protocol; TankBase gives the name and the sub-step count):
  kind: its model ("rigid", "linear", "vof"); name: the case's name of its tank;
  substeps: the CFD sub-steps taken so far (0 for models without);
  frozen: the liquid as a rigid mass (mass, centroid relative to the ship's reference point,
          inertia about its centroid), which the ship's mass matrix already carries;
  advance(dt, s0, s1) -> (6,) the liquid's load on the ship about the reference point at the
          end of the step, in excess of the frozen liquid's, for the ship's motion going from
          state s0 to s1 (hybrid.model.ship.ShipState);
  frequency_matrix(w) -> (6, 6) complex T(w) (load -T x), for the models that have one;
  probes() -> dict of named scalars to record (free-surface elevations at the walls, m);
  pressure_names, pressures() -> (value Pa, peak Pa, wet) at the tank's pressure probes (VOF
          sections only: the others have none), wet the largest liquid fraction of each probe's
          cell since the last call, and impact_floor_Pa (hybrid.analysis.impacts.impact_floor of the tank);
  start_periodic(w, x): before the first step, put the liquid on its linear steady response to
          the ship's harmonic motion Re(x exp(i w t)) (x (6,) complex), for runs that start on
          the frequency-domain solution instead of from rest.

Models: "none" (no liquid: the ship's frozen liquid is replaced by ballast at the reference
point, see Ship.with_cargo), "rigid" (frozen: adds nothing), "linear" (hybrid.model.tanks.linear),
"vof" (hybrid.model.tanks.vof: a vof2d transverse section).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from hybrid.input.case import TANK_MODELS as MODELS
from hybrid.input.case import TankSpec


@dataclass(frozen=True)
class TankGeometry:
    """A box tank at a filling, placed relative to the ship's reference point (ship axes)."""
    spec: TankSpec
    fill: float                       # fraction of the tank height
    draught: float                    # m, to place the tank bottom (above the keel) in ship axes
    reference_point: tuple            # m, ship axes

    def __post_init__(self):
        if not 0.0 < self.fill < 1.0:
            raise ValueError(f"tank {self.spec.name!r}: fill {self.fill} is outside (0, 1); give a fraction "
                             "of the tank height, e.g. 0.18")

    @property
    def depth(self):
        return self.fill * self.spec.height

    @property
    def z_bottom(self):
        return self.spec.bottom_above_keel - self.draught

    @property
    def centre(self):
        """Centre of the tank bottom, ship axes (m)."""
        return np.array([0.5 * sum(self.spec.x_range), self.spec.y_centre, self.z_bottom])

    @property
    def lever(self):
        """Tank bottom centre relative to the reference point (m)."""
        return self.centre - np.asarray(self.reference_point, float)

    @property
    def reference_height(self):
        """Height of the reference point above the tank bottom (m)."""
        return float(self.reference_point[2] - self.z_bottom)

    @property
    def liquid_mass(self):
        s = self.spec
        return s.liquid_density * s.length * s.breadth * self.depth

    def frozen(self):
        """(mass kg, centroid relative to the reference point m, inertia about the centroid kg m^2)."""
        s, m, h = self.spec, self.liquid_mass, self.depth
        centroid = self.lever + np.array([0.0, 0.0, 0.5 * h])
        inertia = (m / 12.0) * np.diag([s.breadth**2 + h**2, s.length**2 + h**2, s.length**2 + s.breadth**2])
        return m, centroid, inertia

    def plane_map(self, plane):
        """J (3, 6): the motion (horizontal, vertical, heel) of the plane's point C from the ship's
        DOFs, C the point of the tank's centre line in the plane at the reference point's position
        in that plane. Transverse plane: tank x = ship y, tank y = ship z, heel = roll; longitudinal:
        tank x = ship x, tank y = ship z, heel = -pitch. The plane's loads (F_h, F_v, M about C) go
        back to the ship as J^T (F_h, F_v, M)."""
        dx, dy = self.lever[0], self.lever[1]
        J = np.zeros((3, 6))
        if plane == "transverse":                   # C - R = (dx, 0, 0)
            J[0, 1], J[0, 5] = 1.0, dx
            J[1, 2], J[1, 4] = 1.0, -dx
            J[2, 3] = 1.0
        elif plane == "longitudinal":               # C - R = (0, dy, 0)
            J[0, 0], J[0, 5] = 1.0, -dy
            J[1, 2], J[1, 3] = 1.0, dy
            J[2, 4] = -1.0
        else:
            raise ValueError(f"plane must be 'transverse' or 'longitudinal', got {plane!r}")
        return J

    def plane_size(self, plane):
        """(breadth in the plane, out-of-plane length, horizontal position of C in tank coordinates)."""
        s = self.spec
        if plane == "transverse":
            return s.breadth, s.length, -float(self.lever[1])
        return s.length, s.breadth, -float(self.lever[0])


@runtime_checkable
class TankModel(Protocol):
    """What the coupling loop, the recorder and the runs use of every tank model (the module's
    text says what each member means); tests/test_tank_models.py holds each model to it."""
    kind: str
    geometry: TankGeometry
    pressure_names: tuple

    @property
    def name(self) -> str: ...

    @property
    def substeps(self) -> int: ...

    def advance(self, dt, s0, s1) -> np.ndarray: ...

    def probes(self) -> dict: ...

    def pressures(self) -> tuple: ...

    def start_periodic(self, omega, x) -> None: ...


@runtime_checkable
class FrequencyDomainTank(TankModel, Protocol):
    """A tank model with a frequency-domain counterpart (rigid, linear): what the frequency-domain
    solution (hybrid.model.frequency) and a periodic start's first loads use."""

    def frequency_matrix(self, omega) -> np.ndarray: ...


class TankBase:
    """What every tank model has from its geometry."""
    substeps = 0
    pressure_names = ()

    def pressures(self):
        return np.zeros(0), np.zeros(0), np.zeros(0)

    @property
    def name(self):
        return self.geometry.spec.name


class RigidTank(TankBase):
    """Frozen liquid: the ship carries it, so no excess load."""
    kind = "rigid"

    def __init__(self, geometry: TankGeometry):
        self.geometry = geometry

    def advance(self, dt, s0, s1):
        return np.zeros(6)

    def frequency_matrix(self, omega):
        return np.zeros((6, 6), complex)

    def probes(self):
        return {}

    def start_periodic(self, omega, x):
        pass


def build_tanks(case, fill, model, *, tank_damping_ratio=None, modes=None, vof_cells=None, plane="transverse",
                max_substep=None):
    """The tank models of the case at one filling (one per [[tanks]] entry). plane: the VOF
    section's, transverse for beam seas, longitudinal for head seas; max_substep (s): the VOF
    sub-step held below it (None: the CFL and body-force limits alone)."""
    from .linear import LinearTank

    if model not in MODELS:
        raise ValueError(f"tank model must be one of {', '.join(MODELS)}; got {model!r}")
    if model == "none":
        return []
    opts = case.tank_model
    geoms = [TankGeometry(spec, fill, case.hull.draught, tuple(case.reference_point)) for spec in case.tanks]
    if model == "rigid":
        return [RigidTank(gm) for gm in geoms]
    zeta = opts.tank_damping_ratio if tank_damping_ratio is None else tank_damping_ratio
    if model == "linear":
        return [LinearTank(gm, g=case.g, modes=modes or opts.modes, damping_ratio=zeta) for gm in geoms]
    from .vof import VofTank

    return [VofTank(gm, g=case.g, cells=tuple(vof_cells or opts.vof_cells), plane=plane, max_substep=max_substep)
            for gm in geoms]


def ship_for_model(ship, case, fill, model):
    """The ship that goes with a tank model. With [mass] includes_tank_liquid = true (the default)
    the case's mass properties carry the frozen liquid; 'none' then replaces it by ballast at the
    reference point. With false they are the ship and ballast without the liquid (seed 002's
    experiments, displacement kept by ballast); every model but 'none' then adds the liquid as
    cargo, which lowers the centre of gravity: the restoring correction of seed 002 eqs 28-30."""
    if not case.tanks:
        return ship
    included = case.mass.includes_tank_liquid
    if (model == "none") != included:
        return ship
    for spec in case.tanks:
        m, c, i = TankGeometry(spec, fill, case.hull.draught, tuple(case.reference_point)).frozen()
        ship = ship.with_cargo(m, c, i, sign=-1.0 if included else 1.0)
    return ship
