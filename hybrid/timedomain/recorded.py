"""What a coupled run records, a row per coupling step: each quantity's name in the run file, its
dimensions, units and long_name, and how it is read off the run (hybrid.timedomain.coupled.CoupledRun).
The run file's writer (RunRecorder) writes what RECORDED lists, so a new recorded quantity is one
entry here and nothing else.

The dimensions: time (the coupling steps), dof (surge ... yaw), tank (the case's tanks), probe
(the tanks' free-surface probes, TANK_NAME_PROBE) and pressure_probe (TANK_pN). A run without
tanks or probes keeps one unnamed column on those dimensions.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import h5py
import numpy as np

from irf import DOFS

from .history import History, Series, labels, or_one


@dataclass(frozen=True)
class Recorded:
    series: Series
    sample: Callable            # CoupledRun -> the row's value, on series.dims[1:]


def _kinetic_energy(run):
    """J: each VOF section's fluid kinetic energy relative to the tank (its sloshing), per metre times
    the section's out-of-plane length; zero for a tank model without a flow."""
    return or_one([tk.tank.kinetic_energy() * tk.width if tk.kind == "vof" else 0.0 for tk in run.tanks])


RECORDED = (
    Recorded(Series("time", ("time",), "s", "time"), lambda run: run.state.t),
    Recorded(Series("x", ("time", "dof"), "m | rad", "the ship's motion at the reference point: m for surge, sway, "
                                                     "heave; rad for roll, pitch, yaw"), lambda run: run.state.x),
    Recorded(Series("eta", ("time",), "m", "wave elevation at the origin"), lambda run: run.wave_elevation),
    Recorded(Series("tank_load", ("time", "tank", "dof"), "N | N m", "each tank's load on the ship about the reference "
                                                                     "point, in excess of the frozen liquid's"),
             lambda run: or_one(run.tank_loads, (1, 6))),
    Recorded(Series("probes", ("time", "probe"), "m", "the tanks' free-surface probes"),
             lambda run: or_one([v for tk in run.tanks for v in tk.probes().values()])),
    Recorded(Series("pressure", ("time", "pressure_probe"), "Pa", "wall pressure relative to the gas at the tank roof's "
                                                                  "centre"), lambda run: or_one(run.wall_pressures[0])),
    Recorded(Series("pressure_max", ("time", "pressure_probe"), "Pa", "the largest sub-step wall pressure since the "
                                                                      "last row"), lambda run: or_one(run.wall_pressures[1])),
    Recorded(Series("pressure_wet", ("time", "pressure_probe"), "1", "the largest liquid volume fraction of the "
                                                                     "probe's cell over the sub-steps since the last row"),
             lambda run: or_one(run.wall_pressures[2])),
    Recorded(Series("tank_kinetic_energy", ("time", "tank"), "J", "each VOF tank's fluid kinetic energy relative to "
                                                                  "the tank (zero for a model without a flow)"),
             _kinetic_energy),
)


def probe_names(tanks):
    """The recorded names of the tanks' free-surface probes: TANK_NAME_PROBE."""
    return [f"{tk.name}_{k}" for tk in tanks for k in tk.probes()]


def pressure_names(tanks):
    """The recorded names of the tanks' pressure probes: TANK_pN."""
    return [f"{tk.name}_{k}" for tk in tanks for k in tk.pressure_names]


def axes(tanks):
    """The run file's label axes for these tanks."""
    return (labels("dof", DOFS), labels("tank", [tk.name for tk in tanks]), labels("probe", probe_names(tanks)),
            labels("pressure_probe", pressure_names(tanks)))


def recorded_time(h5):
    """The time dataset of an open run file ("time"; "t" in files written before the axes were
    named dimensions)."""
    return h5["time"] if "time" in h5 else h5["t"]


_ATTRS_BEFORE = {"dof": "dofs", "tank": "tanks", "probe": "probes", "pressure_probe": "pressure_probes"}


def axis_labels(h5, dim):
    """The names along `dim` (dof, tank, probe, pressure_probe) of an open run file, without the
    unnamed column of a run that has none (from the attribute of the same list in files written
    before the axes were named dimensions)."""
    if dim in h5:
        return [n.decode() for n in h5[dim][()] if n]
    return [n for n in str(h5.attrs.get(_ATTRS_BEFORE[dim], "")).split(",") if n]


def refuse_overwrite(path, inputs):
    """InputError if `path` holds another run (one whose recorded inputs differ from these) or a file
    that is not a run of this tool; a damaged or empty file, or the same run, may be written over."""
    from hybrid.input.limits import InputError

    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path} is a folder; give a file name for the run (.h5), or leave --out out")
    if not path.exists() or path.stat().st_size == 0:
        return
    try:
        with h5py.File(path, "r") as h:
            if h.attrs.get("format") != "shipslosh-run":
                raise InputError(f"{path} is not a run file of this tool; give another --out (it is left as it is)")
            old = {k[len("input_"):]: h.attrs[k] for k in h.attrs if k.startswith("input_")}
    except OSError:
        return                            # not readable as HDF5: a damaged file of a run that died
    differ = [k for k, v in inputs.items() if k in old and not np.array_equal(np.asarray(old[k]).astype(str),
                                                                            np.asarray(v).astype(str))]
    if differ:
        k = differ[0]
        raise InputError(f"{path} holds another run ({k} {old[k]} there, {inputs[k]} here); give another --out or "
                         "remove that file")


class RunRecorder:
    """The coupled run's writer: a row of everything RECORDED lists after every step, in memory and,
    if a path is given, in the run's HDF5 file written as it goes (hybrid.timedomain.history: a run
    that stops part way leaves a readable file, attribute complete = False). frames:
    hybrid.timedomain.frames.Frames kept in the same file, or None."""

    def __init__(self, path, tanks, inputs=None, *, frames=None, flush_every=2000):
        self.tanks, self.frames = list(tanks), frames
        if path:
            refuse_overwrite(path, inputs or {})
        self.pressure_names = pressure_names(self.tanks)
        self.pressure_floors = [tk.impact_floor_Pa for tk in self.tanks for _ in tk.pressure_names]
        self.history = History(path, "shipslosh-run", [r.series for r in RECORDED], axes(self.tanks), inputs=inputs,
                               attrs={"pressure_impact_floor_Pa": np.asarray(self.pressure_floors, float)},
                               flush_every=flush_every)

    def record(self, run):
        self.history.add("time", **{r.series.name: r.sample(run) for r in RECORDED})
        if self.frames is not None:
            self.frames.add(run.state.t, run.state.x, run.tanks, run.wall_pressures[1])

    def flush(self, complete=False, **attrs):
        self.history.flush(complete, also=() if self.frames is None else (self.frames.write,), **attrs)

    def arrays(self):
        """{name: rows} of every recorded series, the pressure probes' names and impact floors."""
        out = self.history.arrays()
        out["pressure_names"] = list(self.pressure_names)
        out["pressure_floors"] = list(self.pressure_floors)
        return out


def as_dataset(history, attrs=None):
    """A coupled run's history ({name: rows}, RunRecorder.arrays()) as the xarray.Dataset its file
    opens as: ds.x.sel(dof="roll"), ds.tank_load.sel(tank="fore"), each row's units and long_name."""
    from .history import Fixed, to_dataset

    fixed = [Fixed(d, (d,), history[d]) for d in ("dof", "tank", "probe", "pressure_probe")]
    return to_dataset(history, [r.series for r in RECORDED if r.series.name in history], fixed, attrs)
