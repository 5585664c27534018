"""Case files (TOML): read, validate, and give every later stage typed settings.

Every key is checked on load; a bad one gives one CaseError that names the file, the
table and key, what was found and what is expected. Unknown keys are errors too: a typo
must not silently fall back to a default.
"""
from __future__ import annotations

import hashlib
import json
import math
import tomllib
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np

from .limits import InputError, limits, problem

BEM_VERSION = 2      # bump when the BEM front end changes its results: old caches are then redone
TANK_MODELS = ("none", "rigid", "linear", "vof")   # the one list: case files, flags, hybrid.model.tanks


class CaseError(InputError):
    """A case file that cannot be used; the message says which key and how to fix it."""


class _Table:
    """A TOML table that remembers its path and which keys were read."""

    def __init__(self, data, where, source):
        if not isinstance(data, dict):
            raise CaseError(f"{source}: [{where}] must be a table")
        self.data, self.where, self.source, self.used = data, where, source, set()

    def _err(self, key, msg):
        return CaseError(f"{self.source}: [{self.where}] {key}: {msg}")

    def get(self, key, kind, default=..., *, positive=False, nonneg=False, choices=None, length=None,
            quantity=None, **lim):
        """The value of key checked as `kind`; numbers (and lists' items) within the limits
        (hybrid.input.limits.problem: positive, nonneg, below, integer, inf, angle, ...) of `quantity`."""
        self.used.add(key)
        if key not in self.data:
            if default is ...:
                raise self._err(key, "missing; add it to the case file")
            return default
        v = self.data[key]
        lim = {**(limits(quantity) if quantity else {}), **lim}      # the quantity's limits, and these on top
        lim["positive"] = positive or lim.get("positive", False)
        lim["nonneg"] = nonneg or lim.get("nonneg", False)
        if kind is float:
            why = problem(v, **lim)
            if why:
                raise self._err(key, why)
            v = float(v)
        elif kind is int:
            if isinstance(v, bool) or not isinstance(v, int):
                raise self._err(key, f"must be an integer, got {v!r}")
            why = problem(v, **lim)
            if why:
                raise self._err(key, why)
        elif kind is str:
            if not isinstance(v, str):
                raise self._err(key, f"must be a string, got {v!r}")
            if choices and v not in choices:
                raise self._err(key, f"must be one of {', '.join(map(repr, choices))}; got {v!r}")
        elif kind is bool:
            if not isinstance(v, bool):
                raise self._err(key, f"must be true or false, got {v!r}")
        elif kind is list:
            if not isinstance(v, list) or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
                raise self._err(key, f"must be a list of numbers, got {v!r}")
            if length is not None and len(v) != length:
                raise self._err(key, f"must have {length} numbers, got {len(v)}")
            for x in v:
                why = problem(x, **lim)
                if why:
                    raise self._err(key, f"{why} (in {v})")
            v = [float(x) for x in v]
        return v

    def get_points(self, key, breadth, height):
        """Points [[horizontal, height], ...] (m) in a tank's section, origin the centre of its bottom:
        each inside breadth x height (walls included); () if the key is absent."""
        from vof2d.pressure import outside  # the tank's own rule for where a probe may be

        self.used.add(key)
        v = self.data.get(key, [])
        if not isinstance(v, list) or not all(isinstance(q, list) and len(q) == 2 for q in v):
            raise self._err(key, f"must be a list of [horizontal, height] pairs in m, e.g. [[-{breadth / 2:g}, 1.0]]; got {v!r}")
        pts = []
        for k, q in enumerate(v):
            if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in q):
                raise self._err(key, f"point {k + 1} {q!r} is not two numbers")
            x, z = (float(c) for c in q)
            if not (math.isfinite(x) and math.isfinite(z)):
                raise self._err(key, f"point {k + 1} {q!r} is not finite")
            if outside(x, z, breadth, height):
                raise self._err(key, f"point {k + 1} ({x:g}, {z:g}) m is outside the tank section, which spans "
                                     f"-{breadth / 2:g} to {breadth / 2:g} m across and 0 to {height:g} m up from "
                                     "the centre of its bottom")
            pts.append((x, z))
        return tuple(pts)

    def get_named(self, names, kind, default=..., **kw):
        """get() under the first of `names` (the project's name, then the older ones it replaces,
        which keep working); giving two of them is an error."""
        given = [n for n in names if n in self.data]
        if len(given) > 1:
            raise self._err(given[1], f"is another name of {given[0]}; give one of them")
        self.used.update(names)
        return self.get(given[0] if given else names[0], kind, default, **kw)

    def table(self, key, default=...):
        self.used.add(key)
        if key not in self.data:
            if default is ...:
                raise self._err(key, "missing table; add it to the case file")
            return _Table({} if default is None else default, f"{self.where}.{key}".strip("."), self.source)
        return _Table(self.data[key], f"{self.where}.{key}".strip("."), self.source)

    def tables(self, key):
        self.used.add(key)
        v = self.data.get(key, [])
        if not isinstance(v, list):
            raise self._err(key, "must be an array of tables ([[...]])")
        return [_Table(x, f"{self.where}.{key}[{i}]".strip("."), self.source) for i, x in enumerate(v)]

    def done(self):
        extra = sorted(set(self.data) - self.used)
        if extra:
            raise CaseError(f"{self.source}: [{self.where}] unknown key(s) {', '.join(extra)}; "
                            "check the spelling against cases/README.md")


@dataclass(frozen=True)
class Hull:
    kind: str                        # "stadium" or "mesh"
    length: float = math.nan
    beam: float = math.nan
    draught: float = math.nan
    displacement: float = math.nan   # m^3; sets the stadium's bilge radius
    mesh_file: str = ""
    panel_size: float = 3.4
    lid: bool = True
    lid_depth: float = 0.0            # m below the waterline
    depth: float = math.nan           # m, moulded depth keel to deck: the tanks' tops must be below it

    def stadium_bm(self, volume):
        """m: BM = I_T / V of the stadium waterplane (a midbody of L - B between semicircles) at
        displaced volume V (m^3)."""
        return ((self.length - self.beam) * self.beam**3 / 12 + math.pi * self.beam**4 / 64) / volume

    def stadium_gm_range(self, kg, volume):
        """(m, m): the GM a stadium hull can have at KG kg and volume V: KB between a box section's
        0.5 T and 0.6 T (a semicircular section's 0.58 T), BM its waterplane's (stadium_bm)."""
        bm = self.stadium_bm(volume)
        return 0.5 * self.draught + bm - kg, 0.6 * self.draught + bm - kg


@dataclass(frozen=True)
class Mass:
    mass: float                       # kg
    kg: float                         # m above keel
    radii_of_gyration: tuple          # (k_xx, k_yy, k_zz) m, about the centre of gravity
    xg: float = 0.0                   # m from midship, x forward
    includes_tank_liquid: bool = True # the tanks' liquid is in mass, KG and radii (frozen)


@dataclass(frozen=True)
class Bem:
    omega: tuple                      # rad/s, sorted, unique
    headings_deg: tuple
    infinite_frequency: bool = True


@dataclass(frozen=True)
class NamedDatabase:
    """[bem] database: the case's hydrodynamic database from another tool (hybrid.hydro.database_file)."""
    path: Path                         # the file (a WAMIT output: its stem, STEM.1 beside it)
    length_scale: float = 1.0          # m: WAMIT's ULEN, which its files do not carry


@dataclass(frozen=True)
class IrfSettings:
    correction: str | None = "kim"
    t_max: float = 200.0               # s
    dt: float = 0.05                   # s, time step of K(t)
    memory: str = "convolution"        # or "state_space"
    added_mass_inf: str = "ogilvie"    # or "direct" (the omega = inf BEM solve)


@dataclass(frozen=True)
class TankSpec:
    name: str
    length: float                      # m, along x
    breadth: float                     # m, along y
    height: float                      # m
    x_range: tuple                     # (x_aft, x_fore) m from midship
    bottom_above_keel: float           # m
    liquid_density: float = 1000.0
    y_centre: float = 0.0              # m, to port
    # (horizontal, height) m in the VOF section, from the centre of the tank bottom: horizontal is
    # y (to port) in the transverse section, x (forward) in the longitudinal one
    pressure_probes: tuple = ()
    impact_threshold_Pa: float | None = None     # None: hybrid.analysis.impacts.default_threshold


@dataclass(frozen=True)
class TankModelSettings:
    model: str = "linear"              # none | rigid | linear | vof
    tank_damping_ratio: float = 0.05   # of every linear sloshing mode (or from a log decrement)
    modes: int = 10                    # odd modes per tank plane
    vof_cells: tuple = (48, 34)        # VOF grid across the breadth x up the height


@dataclass(frozen=True)
class Damping:
    roll_damping_ratio: float = 0.10   # gamma, fraction of critical (seed 002 eq. 15)
    roll_linear: float = 0.0           # N m s, added to it
    roll_quadratic: float = 0.0        # N m s^2


@dataclass(frozen=True)
class Simulation:
    steps_per_period: int = 60         # the coupling step is min(max_dt, T / steps_per_period)
    max_dt: float = 0.1                # s
    ramp_periods: float = 3.0          # smooth start of the wave force
    fit_periods: int = 5               # periods in each Fourier-analysis window
    max_duration: float = 1500.0       # s, the longest a regular-wave run may go on to settle
    wave_amplitude: float = 1.0        # m, default for `hybrid run` / `hybrid rao`
    memory: str = "convolution"        # or "state_space" (overrides [irf] memory)


@dataclass(frozen=True)
class Case:
    name: str
    path: Path
    rho: float
    g: float
    water_depth: float
    hull: Hull
    mass: Mass
    bem: Bem
    irf: IrfSettings
    tanks: tuple = ()
    fillings: tuple = ()
    description: str = ""
    tank_model: TankModelSettings = TankModelSettings()
    damping: Damping = Damping()
    simulation: Simulation = Simulation()
    database: NamedDatabase | None = None       # [bem] database: used instead of the BEM

    @property
    def reference_point(self):
        """Centre of gravity in ship axes (origin on the waterline above it): motions are about it."""
        return np.array([self.mass.xg, 0.0, self.mass.kg - self.hull.draught])

    def bem_key(self):
        """Hash of everything that changes the BEM result."""
        # Capytaine's version read from its metadata: importing it costs a second of every command
        from importlib.metadata import version

        mass = {k: v for k, v in asdict(self.mass).items() if k != "includes_tank_liquid"}   # not a BEM input
        hull = {k: v for k, v in asdict(self.hull).items() if k != "depth"}     # above the waterline: not a BEM input
        payload = {"hull": hull, "mass": mass, "bem": asdict(self.bem),
                   "rho": self.rho, "g": self.g, "depth": repr(self.water_depth),
                   "capytaine": version("capytaine"), "bem_version": BEM_VERSION}
        if self.hull.kind == "mesh":
            payload["mesh_sha"] = hashlib.sha256(Path(self.hull.mesh_file).read_bytes()).hexdigest()
        return hashlib.sha256(json.dumps(payload, sort_keys=True, default=str).encode()).hexdigest()[:16]

    @property
    def bem_path(self):
        """The database's file: [bem] database's (a WAMIT stem's .1), else the BEM cache next to the case."""
        if self.database is not None:
            p = self.database.path
            return p if p.suffix.lower() in (".nc", ".h5", ".hdf5") else p.with_name(p.name + ".1")
        return self.path.with_name(self.path.stem + ".bem.h5")

    @property
    def grid_study_path(self):
        """The VOF grid study's summary (benchmarks/grid_convergence.py --summary), next to the case."""
        return self.path.with_name(self.path.stem + ".grid_study.json")


MASS_TOLERANCE = 0.01    # |mass / (rho displacement) - 1| a case may have


def _check_inside_hull(spec, hull, where):
    """A tank within the hull's envelope: its length, breadth and height inside the hull's."""
    half_l, half_b = hull.length / 2, hull.beam / 2
    lo, hi = spec.x_range
    if math.isfinite(half_l) and (lo < -half_l or hi > half_l):
        raise CaseError(f"{where} x_range {list(spec.x_range)} reaches outside the hull, which runs from "
                        f"{-half_l:g} to {half_l:g} m (x from midship); move or shorten the tank")
    if math.isfinite(half_b) and abs(spec.y_centre) + spec.breadth / 2 > half_b:
        raise CaseError(f"{where} breadth {spec.breadth:g} m at y_centre {spec.y_centre:g} m reaches "
                        f"{abs(spec.y_centre) + spec.breadth / 2:g} m from the centreline, outside the hull's "
                        f"half-beam {half_b:g} m")
    top = spec.bottom_above_keel + spec.height
    if math.isfinite(hull.depth) and top > hull.depth:
        raise CaseError(f"{where} top {top:g} m above the keel (bottom_above_keel + height) is above the "
                        f"deck ([hull] depth {hull.depth:g} m)")
    if not math.isfinite(hull.depth) and spec.bottom_above_keel >= hull.draught:
        raise CaseError(f"{where} bottom_above_keel {spec.bottom_above_keel:g} m is above the waterline "
                        f"({hull.draught:g} m); give [hull] depth if the hull is that deep")


def _default(cls, name):
    """A dataclass field's default: the one place a case key's default is written."""
    return next(f.default for f in fields(cls) if f.name == name)


def _frequencies(t):
    """omega from a list, or from ranges {start, stop, n}, merged, sorted, unique."""
    parts = []
    if "omega" in t.data:
        parts.append(np.asarray(t.get("omega", list, positive=True)))
    for r in t.tables("omega_ranges"):
        start = r.get("start", float, positive=True)
        stop = r.get("stop", float, positive=True)
        n = r.get("n", int, positive=True)
        r.done()
        if stop <= start:
            raise CaseError(f"{t.source}: [{r.where}] stop ({stop}) must be > start ({start}) rad/s")
        parts.append(np.linspace(start, stop, n))
    if not parts:
        raise CaseError(f"{t.source}: [{t.where}] needs omega = [...] or [[{t.where}.omega_ranges]] (rad/s)")
    w = np.unique(np.round(np.concatenate(parts), 10))
    if w.size < 8:
        raise CaseError(f"{t.source}: [{t.where}] needs at least 8 frequencies for K(t); got {w.size}")
    return tuple(float(x) for x in w)


def read_toml(path, what="case file"):
    """The root table of a TOML file, for validated reading; CaseError if missing or malformed."""
    path = Path(path)
    if not path.exists():
        raise CaseError(f"{path}: no such {what}")
    if path.is_dir():
        raise CaseError(f"{path}: is a directory; give the {what} (.toml) inside it")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8-sig"))     # a byte-order mark is not TOML, but harmless
    except UnicodeDecodeError:
        raise CaseError(f"{path}: not a text file (an HDF5 database or other binary?); give the {what} (.toml)") from None
    except OSError as e:
        raise CaseError(f"{path}: cannot read it ({e.strerror or e})") from None
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"{path}: not valid TOML: {' '.join(str(e).split())}") from None
    return _Table(data, "", str(path))


def load_case(path):
    path = Path(path)
    root = read_toml(path)

    c = root.table("case")
    name = c.get("name", str, path.stem)
    description = c.get("description", str, "")
    c.done()

    env = root.table("environment", None)
    rho = env.get("rho", float, 1025.0, positive=True)
    g = env.get("g", float, 9.81, positive=True)
    depth = env.get("water_depth", float, math.inf, quantity="water_depth")
    env.done()

    h = root.table("hull")
    kind = h.get("kind", str, choices=("stadium", "mesh"))
    if kind == "stadium":
        ps = h.get("panel_size", float, 3.4, positive=True)
        hull = Hull(kind, h.get("length", float, positive=True), h.get("beam", float, positive=True),
                    h.get("draught", float, positive=True), h.get("displacement", float, positive=True),
                    panel_size=ps, lid=h.get("lid", bool, True),
                    lid_depth=h.get("lid_depth", float, 0.15 * ps, nonneg=True),
                    depth=h.get("depth", float, math.nan, positive=True))
        if hull.lid_depth >= min(ps, hull.draught / 2):
            raise CaseError(f"{path}: [hull] lid_depth: {hull.lid_depth} m is too deep; keep it below "
                            f"min(panel_size, draught / 2) = {min(ps, hull.draught / 2)} m")
        if hull.length < hull.beam:
            raise CaseError(f"{path}: [hull] length ({hull.length} m) must be >= beam ({hull.beam} m)")
    else:
        f = h.get("file", str)
        mesh_file = (path.parent / f).resolve()
        if not mesh_file.exists():
            raise CaseError(f"{path}: [hull] file: {mesh_file} does not exist")
        hull = Hull(kind, draught=h.get("draught", float, positive=True),
                    displacement=h.get("displacement", float, math.nan, positive=True),
                    mesh_file=str(mesh_file), lid=h.get("lid", bool, True),
                    panel_size=h.get("panel_size", float, 3.4, positive=True),
                    depth=h.get("depth", float, math.nan, positive=True))
    h.done()
    if hull.depth <= hull.draught:
        raise CaseError(f"{path}: [hull] depth ({hull.depth} m) must be greater than the draught ({hull.draught} m)")
    # the sea floor at least one panel below the keel: Capytaine's finite-depth Green function
    # needs the image of the hull apart from it, and a floor above the keel would clip the hull
    if depth < hull.draught + hull.panel_size:
        raise CaseError(f"{path}: [environment] water_depth: {depth} m leaves the keel ({hull.draught} m draught) "
                        f"less than one panel ({hull.panel_size} m) above the sea floor; give at least "
                        f"{hull.draught + hull.panel_size:g} m, or inf for deep water")

    m = root.table("mass")
    disp = hull.displacement
    default_mass = rho * disp if math.isfinite(disp) else ...
    mass = Mass(m.get("mass", float, default_mass, positive=True), m.get("KG", float, positive=True),
                tuple(m.get("radii_of_gyration", list, positive=True, length=3)), m.get("xg", float, _default(Mass, "xg")),
                m.get("includes_tank_liquid", bool, _default(Mass, "includes_tank_liquid")))
    m.done()
    if math.isfinite(disp):
        # the hull floats at its draught only if its mass displaces the hull's volume
        ratio = mass.mass / (rho * disp)
        if abs(ratio - 1) > MASS_TOLERANCE:
            raise CaseError(f"{path}: [mass] mass {mass.mass:.6g} kg is {100 * (ratio - 1):+.1f} % off the hull's "
                            f"displacement ({disp:g} m^3 x {rho:g} kg/m^3 = {rho * disp:.6g} kg); the ship would not "
                            f"float at its {hull.draught:g} m draught. Give a mass within "
                            f"{100 * MASS_TOLERANCE:g} % of it, or leave mass out")
    if not mass.kg < (hull.depth if math.isfinite(hull.depth) else math.inf):
        raise CaseError(f"{path}: [mass] KG {mass.kg} m is above the deck ([hull] depth {hull.depth} m)")
    if kind == "stadium":
        # before any BEM: GM can be no larger than KB + BM with KB <= 0.6 T (FPSO: bound 19.5 m, BEM 18.2 m)
        _, gm_max = hull.stadium_gm_range(mass.kg, hull.displacement)
        if gm_max <= 0:
            raise CaseError(f"{path}: [mass] KG {mass.kg} m capsizes the hull: its GM is at most {gm_max:.3g} m "
                            f"(KB <= {0.6 * hull.draught:.3g} m, BM = {hull.stadium_bm(hull.displacement):.3g} m); "
                            f"lower KG below {mass.kg + gm_max:.3g} m")

    b = root.table("bem")
    bem = Bem(_frequencies(b), tuple(b.get("headings_deg", list, [90.0, 180.0], quantity="heading_deg")),
              b.get("infinite_frequency", bool, _default(Bem, "infinite_frequency")))
    named = b.get("database", str, None)
    scale = b.get("database_length_scale", float, 1.0, positive=True)
    b.done()
    database = None
    if named is not None:
        where = path.parent / named
        database = NamedDatabase(where.with_suffix("") if where.suffix == ".1" else where, scale)
        found = database.path if where.suffix.lower() in (".nc", ".h5", ".hdf5") else \
            database.path.with_name(database.path.name + ".1")
        if not found.exists():
            raise CaseError(f"{path}: [bem] database {named!r}: no file {found}; give a Capytaine NetCDF (.nc), "
                            "the project's HDF5 (.h5) or a WAMIT output stem (STEM.1 beside it)")

    i, di = root.table("irf", None), IrfSettings()     # di: the defaults, written once, in the dataclass
    corr = i.get("correction", str, di.correction, choices=("none", "kim", "fit"))
    irf = IrfSettings(None if corr == "none" else corr, i.get("t_max", float, di.t_max, positive=True),
                      i.get("dt", float, di.dt, positive=True),
                      i.get("memory", str, di.memory, choices=("convolution", "state_space")),
                      i.get("added_mass_inf", str, di.added_mass_inf, choices=("ogilvie", "direct")))
    i.done()
    if irf.added_mass_inf == "direct" and not bem.infinite_frequency:
        raise CaseError(f"{path}: [irf] added_mass_inf = \"direct\" needs the omega = inf BEM solve; set [bem] "
                        "infinite_frequency = true, or added_mass_inf = \"ogilvie\"")

    tanks = []
    for t in root.tables("tanks"):
        spec = TankSpec(t.get("name", str), t.get("length", float, positive=True),
                        t.get("breadth", float, positive=True), t.get("height", float, positive=True),
                        tuple(t.get("x_range", list, length=2)), t.get("bottom_above_keel", float, nonneg=True),
                        t.get("liquid_density", float, _default(TankSpec, "liquid_density"), positive=True),
                        t.get("y_centre", float, _default(TankSpec, "y_centre")))
        probes = t.get_points("pressure_probes", spec.breadth, spec.height)
        spec = replace(spec, pressure_probes=probes,
                       impact_threshold_Pa=t.get("impact_threshold_Pa", float, None, positive=True))
        t.done()
        if abs((spec.x_range[1] - spec.x_range[0]) - spec.length) > 1e-6 * spec.length:
            raise CaseError(f"{path}: [{t.where}] x_range {spec.x_range} does not span the length {spec.length} m")
        _check_inside_hull(spec, hull, f"{path}: [{t.where}] (tank {spec.name!r})")
        if any(o.name == spec.name for o in tanks):
            raise CaseError(f"{path}: [{t.where}] name {spec.name!r} is already the name of another tank; "
                            "give each tank its own name")
        for o in tanks:                    # two tanks cannot hold the same space (touching is fine)
            overlap = [min(a1, b1) - max(a0, b0) for (a0, a1), (b0, b1) in (
                (spec.x_range, o.x_range),
                ((spec.y_centre - spec.breadth / 2, spec.y_centre + spec.breadth / 2),
                 (o.y_centre - o.breadth / 2, o.y_centre + o.breadth / 2)),
                ((spec.bottom_above_keel, spec.bottom_above_keel + spec.height),
                 (o.bottom_above_keel, o.bottom_above_keel + o.height)))]
            if min(overlap) > 1e-9 * hull.length:
                raise CaseError(f"{path}: [{t.where}] (tank {spec.name!r}) x_range {list(spec.x_range)} overlaps tank "
                                f"{o.name!r} ({list(o.x_range)}) by {overlap[0]:.4g} m along x (and across and up); "
                                "move one of them")
        tanks.append(spec)
    tm, dt_ = root.table("tank_model", None), TankModelSettings()
    log_dec = tm.get("log_decrement", float, None, nonneg=True)
    zeta = tm.get_named(("tank_damping_ratio", "damping_ratio"), float, None, quantity="tank_damping_ratio")
    if log_dec is not None and zeta is not None:
        raise CaseError(f"{path}: [tank_model] give tank_damping_ratio or log_decrement, not both")
    if log_dec is not None:
        from vof2d.linear import damping_ratio

        zeta = float(damping_ratio(log_dec))
    zeta = dt_.tank_damping_ratio if zeta is None else zeta
    cells = tm.get("vof_cells", list, list(dt_.vof_cells), length=2, positive=True, integer=True)
    tank_model = TankModelSettings(tm.get("model", str, dt_.model, choices=TANK_MODELS),
                                   zeta, tm.get("modes", int, dt_.modes, positive=True), tuple(int(c) for c in cells))
    tm.done()
    d, dd = root.table("damping", None), Damping()
    damping = Damping(d.get_named(("roll_damping_ratio", "roll_ratio"), float, dd.roll_damping_ratio,
                                  quantity="roll_damping_ratio"),
                      d.get("roll_linear", float, dd.roll_linear, nonneg=True),
                      d.get("roll_quadratic", float, dd.roll_quadratic, nonneg=True))
    d.done()
    sm, ds = root.table("simulation", None), Simulation()
    sim = Simulation(sm.get("steps_per_period", int, ds.steps_per_period, positive=True),
                     sm.get("max_dt", float, ds.max_dt, positive=True),
                     sm.get("ramp_periods", float, ds.ramp_periods, nonneg=True),
                     sm.get("fit_periods", int, ds.fit_periods, positive=True),
                     sm.get("max_duration", float, ds.max_duration, positive=True),
                     sm.get("wave_amplitude", float, ds.wave_amplitude, positive=True),
                     sm.get("memory", str, irf.memory, choices=("convolution", "state_space")))
    sm.done()
    if sim.steps_per_period < 10:
        raise CaseError(f"{path}: [simulation] steps_per_period {sim.steps_per_period} is too few for a "
                        "second-order integrator to give 1 % RAOs; use 30 or more")
    fillings = tuple(root.get("fillings", list, [], quantity="fill"))
    root.done()
    return Case(name, path, rho, g, depth, hull, mass, bem, irf, tuple(tanks), fillings, description,
                tank_model, damping, sim, database)
