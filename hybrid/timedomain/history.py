"""One writer for every run's time histories (a coupled run, a `hybrid tank` run, a collision
test): series on named dimensions, in memory and in an HDF5 file that netCDF reads, so that
`xarray.open_dataset(path)` gives the run as one labelled dataset.

A run is described, not hand-written: fixed variables (an axis's labels or values, a probe's
position) and record series (one row per output time on a record dimension such as `time` or
`snapshot_time`, each with its dimensions, short units and a long_name). The file's datasets
grow as rows come (flushed every `flush_every` rows and at the end), so a run that stops part way
leaves a readable file with `complete = False`; `atomic=True` writes a `.part` file instead and
renames it when the run is complete (a sweep then never sees half a result). The axes are HDF5
dimension scales: the name of a variable on one dimension that equals the dimension's is that
dimension's coordinate, as in netCDF.
"""
from __future__ import annotations

import errno
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np


@dataclass(frozen=True)
class Series:
    """A recorded row series: name, dimensions (the first the record dimension), units, long_name."""
    name: str
    dims: tuple
    units: str
    long_name: str


@dataclass(frozen=True)
class Fixed:
    """A variable written once: an axis (name == its one dimension) or data on the axes."""
    name: str
    dims: tuple
    values: object
    units: str = ""
    long_name: str = ""


def _readable(v):
    """An attribute value netCDF reads: booleans as 0 / 1 (HDF5 stores numpy's as an enum that
    netCDF skips)."""
    if isinstance(v, (bool, np.bool_)):
        return np.int8(v)
    if isinstance(v, np.ndarray) and v.dtype == bool:
        return v.astype(np.int8)
    return v


def or_one(values, shape=(1,)):
    """The values as floats, or zeros of `shape` where there are none: a run without tanks or
    probes keeps one unnamed column on their dimension (labels)."""
    a = np.asarray(values, float)
    return a if a.size else np.zeros(shape)


def labels(name, names, long_name=""):
    """The axis `name` labelled by strings (an empty list keeps one unnamed entry, as the rows do)."""
    return Fixed(name, (name,), np.array([n.encode() for n in (list(names) or [""])]), long_name=long_name)


class History:
    """Rows of `series` on the dimensions of `fixed`, in memory and (path given) in an HDF5 file of
    kind `kind` (its attribute `format`) with `attrs` and the inputs as `input_<key>`."""

    def __init__(self, path, kind, series, fixed=(), *, inputs=None, attrs=None, flush_every=2000, atomic=False):
        self.path = Path(path) if path else None
        self.kind, self.series, self.fixed = kind, tuple(series), tuple(fixed)
        self.flush_every, self.atomic = flush_every, atomic
        self._rows = {s.name: [] for s in self.series}
        self._records = {}                  # record dimension -> its series' names
        for s in self.series:
            self._records.setdefault(s.dims[0], []).append(s.name)
        self._written = dict.fromkeys(self._records, 0)
        self._size = {f.name: len(f.values) for f in self.fixed if f.dims == (f.name,)}    # the axes' lengths
        if not self.path:
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._room_for()
        with h5py.File(self._target, "w") as h:
            h.attrs["format"] = kind
            h.attrs["complete"] = np.int8(0)      # netCDF reads no booleans: 0 or 1
            for k, v in (attrs or {}).items():
                h.attrs[k] = _readable(v)
            for k, v in (inputs or {}).items():
                h.attrs[f"input_{k}"] = _readable(v)
            scales = {}
            for f in self.fixed:
                ds = h.create_dataset(f.name, data=f.values)
                self._describe(ds, f)
                if f.dims == (f.name,):
                    ds.make_scale(f.name)
                    scales[f.name] = ds
            for s in self.series:
                shape = tuple(self._size[d] for d in s.dims[1:])
                rows = max(1, min(1024, (1 << 20) // (8 * max(1, int(np.prod(shape))))))
                ds = h.create_dataset(s.name, shape=(0,) + shape, maxshape=(None,) + shape, dtype=float,
                                      chunks=(rows,) + shape)
                self._describe(ds, s)
                if s.dims == (s.name,):
                    ds.make_scale(s.name)
                    scales[s.name] = ds
            for v in self.fixed + self.series:
                if v.dims != (v.name,):
                    for k, dim in enumerate(v.dims):
                        h[v.name].dims[k].attach_scale(scales[dim])

    @property
    def _target(self):
        return self.path.with_name(self.path.name + ".part") if self.atomic else self.path

    @staticmethod
    def _describe(ds, v):
        if v.units:
            ds.attrs["units"] = v.units
        if v.long_name:
            ds.attrs["long_name"] = v.long_name

    def add(self, dim, **values):
        """One row of every series on record dimension `dim` (all of them, by name)."""
        names = self._records[dim]
        if len(values) != len(names) or any(n not in values for n in names):
            raise KeyError(f"a row on {dim!r} takes {', '.join(names)}; got {', '.join(values)}")
        for n in names:
            self._rows[n].append(np.array(values[n], float))      # a copy: a model may reuse its arrays
        if self.path and len(self._rows[names[0]]) - self._written[dim] >= self.flush_every:
            self.flush()

    def rows(self, dim):
        """How many rows dimension `dim` holds so far."""
        return len(self._rows[self._records[dim][0]])

    def _room_for(self):
        """OSError (ENOSPC, naming the file) before a write the disk has no room for: a write that
        fails inside HDF5 leaves its file handle broken (h5py then crashes the process at exit)."""
        need = 1 << 18                                       # metadata
        for dim, names in self._records.items():
            new = self.rows(dim) - self._written[dim] + 1024     # the rows and a chunk each
            need += sum(8 * new * int(np.prod(self._rows[n][-1].shape)) if self._rows[n] else 8 * new for n in names)
        need += sum(np.asarray(f.values).nbytes for f in self.fixed) if not any(self._written.values()) else 0
        free = shutil.disk_usage(self.path.parent).free
        if free < need:
            n = self._written.get("time", 0)
            kept = (f"the rows up to t = {float(self._rows['time'][n - 1]):.4g} s are in it" if n else
                    "nothing is in it yet")
            raise OSError(errno.ENOSPC, f"no room on the disk to write the run's time histories ({free / 1e6:.2f} MB "
                          f"free, {need / 1e6:.2f} MB needed); {kept}", str(self.path))

    def flush(self, complete=False, also=(), **attrs):
        """The rows so far into the file, with `complete` and `attrs`; also: callables given the open
        file (other writers that keep their part of the run in it, e.g. hybrid.timedomain.frames)."""
        if not self.path:
            return
        self._room_for()
        with h5py.File(self._target, "a") as h:
            for dim, names in self._records.items():
                n = self.rows(dim)
                if n > self._written[dim]:
                    for name in names:
                        ds = h[name]
                        ds.resize(n, axis=0)
                        ds[self._written[dim]:n] = np.asarray(self._rows[name][self._written[dim]:n])
                    self._written[dim] = n
            h.attrs["complete"] = np.int8(bool(complete))
            for k, v in attrs.items():
                h.attrs[k] = _readable(v)
            for write in also:
                write(h)
        if complete and self.atomic:
            os.replace(self._target, self.path)

    def arrays(self):
        """{name: array} of every series (rows first) and every fixed variable."""
        out = {f.name: np.asarray(f.values) for f in self.fixed}
        for s in self.series:
            rows = self._rows[s.name]
            out[s.name] = np.asarray(rows) if rows else np.zeros((0,) + tuple(self._size[d] for d in s.dims[1:]))
        return out


def to_dataset(arrays, series, fixed=(), attrs=None):
    """An xarray.Dataset of `arrays` ({name: array}) described by Series and Fixed variables: the
    variables named as their one dimension are its coordinates, label axes decoded to str."""
    import xarray as xr

    coords, data = {}, {}
    for v in tuple(fixed) + tuple(series):
        a = np.asarray(arrays[v.name])
        if a.dtype.kind == "S":
            a = a.astype(str)
        meta = {k: getattr(v, k) for k in ("units", "long_name") if getattr(v, k)}
        (coords if v.dims == (v.name,) else data)[v.name] = (v.dims, a, meta)
    return xr.Dataset(data, coords=coords, attrs=dict(attrs or {}))
