"""Which model of the tanks a run uses and how, as one frozen record passed whole from the command
line to the tanks: the tank model, the filling, the linear tanks' modal damping ratio, the ship's
roll damping ratio, the VOF grid and the VOF sub-step limit. None is the case's own value (a
case's `[tank_model]` and `[damping]`). Its fields carry the names of the case keys and flags
(`--tank` is `model`, `--fill` `fill`, `--tank-damping-ratio`, `--roll-damping-ratio`,
`--vof-cells`); the sweeps' specs (hybrid.studies.sweep) carry the same fields, and a spec's
`variant` is this record, the key of the Setup its runs share.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Variant:
    model: str | None = None                   # none, rigid, linear, vof
    fill: float | None = None                  # of the tank height
    tank_damping_ratio: float | None = None    # the linear tanks' modes
    roll_damping_ratio: float | None = None    # the ship's, of critical
    vof_cells: tuple | None = None             # (across, up) of each VOF section
    vof_max_substep: float | None = None       # s: the VOF sub-step held below it (None: CFL and body force alone)

    def __post_init__(self):
        if self.vof_cells is not None:         # a list from a case or a flag is the same grid as a tuple
            object.__setattr__(self, "vof_cells", tuple(int(c) for c in self.vof_cells))

    @classmethod
    def of(cls, obj):
        """The variant of anything that has its fields (a spec, a Setup, argparse's namespace)."""
        return cls(**{k: getattr(obj, k, None) for k in cls.__dataclass_fields__})

    def fields(self):
        """{field: value}: the keywords of a spec or of Setup.build."""
        return asdict(self)
