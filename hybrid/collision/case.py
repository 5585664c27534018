"""The collision case file: the two ship models, the striking ship's loadings (seed 000 Table 1),
its tanks, the bulb and foam, and the test matrix (Tables C1 and C2). See cases/README.md."""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from hybrid.input.case import CaseError, _default, read_toml


@dataclass(frozen=True)
class ShipModel:
    """One ship model: main dimensions, mass properties about G and added-mass coefficients."""
    name: str
    length: float                  # m
    breadth: float                 # m
    draught: float                 # m
    mass: float                    # kg, everything on board (the tanks' water included)
    kg: float                      # m, G above the base line
    lcg: float                     # m, G from midship, forward positive
    radii: tuple                   # (k_xx, k_yy, k_zz) m about G
    mu: tuple                      # (mu_1 .. mu_6): mu_1-3 of the mass, mu_4-6 of mass k^2 (seed 000 eqs 10-11)
    sway_drag: float = 0.0         # C_D of the cross-flow drag 1/2 rho C_D L T |v| v

    @property
    def inertia(self):
        return self.mass * np.asarray(self.radii) ** 2

    @property
    def added_mass(self):
        """Diagonal infinite-frequency added masses (kg, kg m^2) in G's axes."""
        m, k = self.mass, np.asarray(self.radii)
        mu = np.asarray(self.mu)
        return np.concatenate([mu[:3] * m, mu[3:] * m * k**2])

    def restoring(self, rho, g):
        """Hydrostatic stiffness (heave N/m, roll and pitch N m/rad) of a box hull of the model's
        length, breadth and draught holding the model's displacement mass / rho."""
        vol = self.mass / rho
        awp = self.length * self.breadth
        kb = 0.5 * self.draught
        gm_t = kb + self.breadth**3 * self.length / 12.0 / vol - self.kg
        gm_l = kb + self.length**3 * self.breadth / 12.0 / vol - self.kg
        return np.array([rho * g * awp, self.mass * g * gm_t, self.mass * g * gm_l])


@dataclass(frozen=True)
class CollisionTank:
    """One tank of the striking ship in one test: a box of length l_T along the ship."""
    name: str
    length: float                  # m, l_T (the sloshing direction)
    height: float                  # m
    x_centre: float                # m from midship
    water_mass: float              # kg
    fill_ratio: float              # h_w / l_T
    density: float = 1000.0

    @property
    def depth(self):
        return self.fill_ratio * self.length

    @property
    def breadth(self):
        """Derived from the water mass and h_w / l_T: m / (rho l_T h_w)."""
        return self.water_mass / (self.density * self.length * self.depth)


@dataclass(frozen=True)
class Bulb:
    """Axisymmetric rigid bulb: a paraboloid nose r^2 = 2 R d (d behind the tip) up to the
    radius r_max, then a cylinder; the foam crushes at sigma over the bulb's section at the
    side, pi r(delta)^2, and unloads elastically at a constant stiffness."""
    height_above_base: float       # m, the bulb's axis above the striking ship's base line
    nose_radius: float             # m, R
    radius: float                  # m, r_max
    crushing_strength: float       # Pa
    unloading_stiffness: float     # N/m


@dataclass(frozen=True)
class CollisionTest:
    name: str
    u0: float                      # m/s
    lightship_mass: float          # kg
    water: tuple                   # (fore, aft) kg
    fill_ratio: tuple | None       # (fore, aft) h_w / l_T; None for a dry test (water as fixed masses)
    loading: str                   # the row of [[loadings]] giving KG, LCG, radii, mu

    @property
    def wet(self):
        return self.fill_ratio is not None

    @property
    def mass(self):
        return self.lightship_mass + sum(self.water)



def dry_twin(name):
    """The dry test with the same masses and speed as a wet one (S1-V7 -> N1-V7), else None."""
    return ("N" + name[1:]) if name.startswith("S") else None


@dataclass(frozen=True)
class Sloshing:
    modes: int = 3                 # Graham-Rodriguez modes per tank
    log_decrement: float = 0.3     # delta of eq. (6), when no fit is given
    log_decrement_fit: tuple | None = None   # (c0, c1, c2): delta = c0 + c1 h_w / l_T + c2 u0 per tank

    def decrement(self, fill_ratio, u0):
        if self.log_decrement_fit is None:
            return self.log_decrement
        c0, c1, c2 = self.log_decrement_fit
        return max(0.0, c0 + c1 * fill_ratio + c2 * u0)
    vof_cells: tuple = (96, 25)    # the VOF section's grid, along the tank x up
    vof_step: float = 2.0e-3       # s, the coupling step with VOF tanks


@dataclass(frozen=True)
class Simulation:
    duration: float = 2.0          # s after first contact
    output_interval: float = 1.0e-3
    rtol: float = 1.0e-9
    max_step: float = 1.0e-3       # s, DOPRI5's largest step
    coupling: str = "kirchhoff"    # velocity terms: kirchhoff (energy-exact) or "seed" (eq. A.5 as printed)


@dataclass(frozen=True)
class CollisionCase:
    name: str
    path: Path
    rho: float
    g: float
    struck: ShipModel
    loadings: dict                 # name -> ShipModel of the striking ship
    tank_length: float
    tank_height: float
    tank_x: tuple                  # (fore, aft) centres from midship
    bulb: Bulb
    sloshing: Sloshing
    simulation: Simulation
    tests: tuple
    # m: the tanks' bottoms above the striking ship's base line (not in seed 000's text; it only
    # sets the heave and pitch lever arms of the VOF sections, the surge load does not depend on it)
    tank_bottom_above_base: float = 0.01

    def test(self, name):
        for t in self.tests:
            if t.name == name:
                return t
        raise CaseError(f"{self.path}: no test {name!r}; the case has {', '.join(t.name for t in self.tests)}")

    def striking_for(self, test: CollisionTest) -> ShipModel:
        """The striking ship of a test: the loading's KG, LCG, radii, draught and mu, the test's mass."""
        return replace(self.loadings[test.loading], mass=test.mass, name=f"striking {test.name}")

    def tanks_for(self, test: CollisionTest):
        names = ("fore", "aft")
        if not test.wet:
            return []
        return [CollisionTank(n, self.tank_length, self.tank_height, x, m, f)
                for n, x, m, f in zip(names, self.tank_x, test.water, test.fill_ratio) if m > 0]


# m / (rho L B T) of a model on the box of its length, breadth and draught. Hulls lie in about
# 0.35..1.0, but Table 1's own rows give 0.82 (struck) to 1.02 (striking, dry 7.5 cm; the paper gives
# no waterline dimensions), so 1.1 keeps every row with margin; a draught or mass off by a factor is refused.
BLOCK_COEFFICIENT = (0.35, 1.1)
# |test mass / loading mass - 1|: Tables C1/C2 against Table 1 agree within 0.74 % (S2, 41.0 vs
# 40.7 kg); 3 % keeps that with margin and refuses water that does not belong to the loading.
TEST_MASS_TOLERANCE = 0.03


def _ship(t, name, rho, dims=None):
    """A ShipModel from its table; dims: (length, breadth) defaults, the striking ship's."""
    length = t.get("length", float, dims[0] if dims else ..., positive=True)
    breadth = t.get("breadth", float, dims[1] if dims else ..., positive=True)
    draught = t.get("draught", float, ..., positive=True)
    mass = t.get("mass", float, ..., positive=True)
    kg = t.get("KG", float, ..., positive=True)
    lcg = t.get("LCG", float, 0.0)
    radii = tuple(t.get("radii_of_gyration", list, ..., length=3, positive=True))
    mu1 = t.get("surge_added_mass", float, 0.05, nonneg=True)
    mu = t.get("added_mass", list, ..., length=5)
    if any(x < 0 for x in mu):
        raise CaseError(f"{t.source}: [{t.where}] added_mass: coefficients must be >= 0, got {mu}")
    cd = t.get("sway_drag_coefficient", float, 0.0, nonneg=True)
    cb = mass / (rho * length * breadth * draught)
    lo, hi = BLOCK_COEFFICIENT
    if not lo <= cb <= hi:
        raise CaseError(f"{t.source}: [{t.where}] draught: {draught:g} m for {mass:g} kg on a {length:g} x {breadth:g} m "
                        f"hull in {rho:g} kg/m^3 water gives a block coefficient m / (rho L B T) = {cb:.3g}, "
                        f"outside {lo:g}..{hi:g}; give the "
                        f"draught at which this mass floats (about {mass / (rho * length * breadth * 0.9):.3g} m at 0.9)")
    return ShipModel(name, length, breadth, draught, mass, kg, lcg, radii, (mu1, *mu), cd)


def load_collision_case(path) -> CollisionCase:
    path = Path(path)
    root = read_toml(path, "collision case file")
    c = root.table("case")
    name = c.get("name", str, path.stem)
    c.get("description", str, "")
    c.done()
    env = root.table("environment", None)
    rho = env.get("rho", float, 1000.0, positive=True)
    g = env.get("g", float, 9.81, positive=True)
    env.done()

    s = root.table("striking")
    length = s.get("length", float, ..., positive=True)
    breadth = s.get("breadth", float, ..., positive=True)
    s.done()
    dims = (length, breadth)
    b = root.table("struck")
    struck = _ship(b, "struck", rho, None)
    b.done()
    loadings = {}
    for t in root.tables("loadings"):
        nm = t.get("name", str)
        if nm in loadings:      # a second row would silently replace the first
            raise CaseError(f"{path}: [{t.where}] name: {nm!r} is already the name of another loading; "
                            "give each loading its own name")
        loadings[nm] = _ship(t, nm, rho, dims)
        t.done()
    if not loadings:
        raise CaseError(f"{path}: [[loadings]]: none given; add the striking ship's mass properties (Table 1)")

    tk = root.table("tanks")
    tank_length = tk.get("length", float, ..., positive=True)
    tank_height = tk.get("height", float, ..., positive=True)
    tank_x = tuple(tk.get("x_centres", list, ..., length=2))
    tank_bottom = tk.get("bottom_above_base", float, _default(CollisionCase, "tank_bottom_above_base"), nonneg=True)
    tk.done()
    for side, x in zip(("fore", "aft"), tank_x):
        reach = abs(x) + tank_length / 2
        if reach > length / 2:
            raise CaseError(f"{path}: [tanks] x_centres: the {side} tank at {x:g} m, {tank_length:g} m long, reaches "
                            f"{reach:g} m from midship, outside the striking ship ([striking] length {length:g} m, "
                            f"{length / 2:g} m each way); move or shorten the tank")
    if tank_x[0] - tank_x[1] < tank_length:   # the water is given [fore, aft]: a swapped pair is wrong too
        raise CaseError(f"{path}: [tanks] x_centres: {list(tank_x)} must be [fore, aft] centres at least the tank "
                        f"length {tank_length:g} m apart, fore first; the tanks overlap or are swapped")

    bl = root.table("bulb")
    bulb = Bulb(bl.get("height_above_base", float, ..., positive=True), bl.get("nose_radius", float, ..., positive=True),
                bl.get("radius", float, ..., positive=True), bl.get("crushing_strength", float, ..., positive=True),
                bl.get("unloading_stiffness", float, ..., positive=True))
    bl.done()

    sl = root.table("sloshing", None)
    cells = sl.get("vof_cells", list, [96, 25], length=2, positive=True, quantity="count")
    fit = sl.get("log_decrement_fit", list, None, length=3)
    sloshing = Sloshing(sl.get("modes", int, 3, positive=True), sl.get("log_decrement", float, 0.3, nonneg=True),
                        None if fit is None else tuple(fit), (int(cells[0]), int(cells[1])),
                        sl.get("vof_step", float, 2.0e-3, positive=True))
    sl.done()
    sm = root.table("simulation", None)
    sim = Simulation(sm.get("duration", float, 2.0, positive=True), sm.get("output_interval", float, 1e-3, positive=True),
                     sm.get("rtol", float, 1e-9, positive=True), sm.get("max_step", float, 1e-3, positive=True),
                     sm.get("coupling", str, "kirchhoff", choices=("kirchhoff", "seed")))
    sm.done()

    tests = []
    for t in root.tables("tests"):
        nm = t.get("name", str)
        if any(o.name == nm for o in tests):
            raise CaseError(f"{path}: [{t.where}] name: {nm!r} is already the name of another test; "
                            "give each test its own name")
        water = tuple(t.get("water", list, ..., length=2))
        if any(w < 0 for w in water):
            raise CaseError(f"{t.source}: [{t.where}] water: masses must be >= 0 kg, got {water}")
        fill = t.get("fill_ratio", list, None, length=2)
        if fill is not None:
            for w, f in zip(water, fill):
                if (w > 0) != (f > 0) or f < 0 or f * tank_length > tank_height:
                    raise CaseError(f"{t.source}: [{t.where}] fill_ratio: {fill} does not fit water {water} "
                                    f"in tanks {tank_length} m long and {tank_height} m high; give h_w / l_T "
                                    "> 0 exactly where there is water")
            for side, w, f in zip(("fore", "aft"), water, fill):
                b_t = CollisionTank(side, tank_length, tank_height, 0.0, w, f).breadth if w > 0 else 0.0
                if b_t > breadth:
                    raise CaseError(f"{path}: [{t.where}] fill_ratio: test {nm!r}: {w:g} kg of water at h_w / l_T = {f:g} in the "
                                    f"{side} tank needs a tank {b_t:.3g} m wide (m / (rho l_T h_w)), wider than the "
                                    f"striking ship ([striking] breadth {breadth:g} m); raise fill_ratio or lower water")
        loading = t.get("loading", str, choices=tuple(loadings))
        test = CollisionTest(nm, t.get("u0", float, ..., positive=True), t.get("lightship_mass", float, ..., positive=True),
                             water, None if fill is None else tuple(fill), loading)
        t.done()
        # the run takes the test's mass with the loading's draught, KG and radii: they must be one condition
        lm = loadings[loading].mass
        if abs(test.mass / lm - 1) > TEST_MASS_TOLERANCE:
            raise CaseError(f"{path}: [{t.where}] water: test {nm!r}: lightship_mass {test.lightship_mass:g} kg + water "
                            f"{list(water)} kg = {test.mass:g} kg is {100 * (test.mass / lm - 1):+.1f} % off the mass "
                            f"{lm:g} kg of its loading {loading!r}; make them agree within "
                            f"{100 * TEST_MASS_TOLERANCE:g} % (fix water, lightship_mass or loading)")
        tests.append(test)
    if not tests:
        raise CaseError(f"{path}: [[tests]]: none given")
    root.done()
    return CollisionCase(name, path, rho, g, struck, loadings, tank_length, tank_height, tank_x, bulb,
                         sloshing, sim, tuple(tests), tank_bottom)
