"""One collision test, integrated with the embedded Dormand-Prince 5(4) scheme (scipy's RK45).

The contact force is evaluated at every stage from the ships' positions (the paper holds it
over the step); the foam's deepest crush is updated after each accepted step. With VOF tanks
the ships advance in fixed coupling steps: predict with the tank loads extrapolated, advance
the tank sections under the predicted motion, re-integrate the step with the loads going
linearly from the old to the new (as hybrid.timedomain.coupled does for the seakeeping runs).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from scipy.integrate import RK45

from hybrid.input.case import TANK_MODELS as MODELS
from hybrid.timedomain.coupled import coupling_step

from .contact import FoamContact
from .ships import ShipBody, cross, rotation
from .sloshing import graham_rodriguez

if TYPE_CHECKING:                  # the case's types name the arguments; nothing of case.py runs here
    from .case import CollisionCase, CollisionTest, ShipModel

TANK_MODELS = tuple(m for m in MODELS if m != "none")     # a collision's tanks always hold their water


def minorsky_ratio(striking: ShipModel, struck: ShipModel):
    """E_D / E_K0 of seed 000 eq. (1): the struck ship's sway inertia over the sum."""
    ma = striking.mass + striking.added_mass[0]
    mb = struck.mass + struck.added_mass[1]
    return mb / (ma + mb)


@dataclass
class CollisionResult:
    test: str
    tank_model: str
    E_K0: float                        # J, 1/2 (m + a_1) u0^2 of the striking ship
    minorsky: float                    # E_D / E_K0 of eq. (1)
    t: np.ndarray
    force: np.ndarray                  # N, contact force
    penetration: np.ndarray            # m
    E_D: np.ndarray                    # J, work of the contact force over the penetration
    u_striking: np.ndarray             # m/s, surge
    u_struck: np.ndarray               # m/s, sway
    energy: np.ndarray                 # J, ships + liquid + springs + E_D + sloshing dissipation
    momentum: np.ndarray               # kg m/s, along the striking ship's initial course
    slosh: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))   # per record: mode displacements (m) or VOF probes
    slosh_names: tuple = ()
    settings: dict = field(default_factory=dict)

    @property
    def deformation_energy(self):
        return float(self.E_D[-1])

    @property
    def max_penetration(self):
        return float(np.max(self.penetration))

    def first_peak(self):
        """(peak force N, duration s) of the first contact: from first touch to the first loss
        of contact (the force back at zero), or to the end of the run."""
        on = self.force > 0.0
        if not on.any():
            return 0.0, 0.0
        i0 = int(np.argmax(on))
        off = np.nonzero(~on[i0:])[0]
        i1 = i0 + int(off[0]) if off.size else len(on) - 1
        return float(np.max(self.force[i0:i1 + 1])), float(self.t[i1] - self.t[i0])

    def contact_intervals(self):
        """[(start s, end s), ...] of the phases with a contact force; the last may run to the end."""
        on = np.concatenate([[0], (self.force > 0).astype(int), [0]])
        d = np.diff(on)
        starts, ends = np.nonzero(d == 1)[0], np.nonzero(d == -1)[0]
        t = np.concatenate([self.t, [self.t[-1]]])
        # a phase starts at the record before the first positive force (the touch) and ends at the first zero
        return [(float(t[max(a - 1, 0)]), float(t[b])) for a, b in zip(starts, ends)]

    def contacts(self):
        """Number of separate contact phases."""
        return len(self.contact_intervals())

    def row(self):
        f, d = self.first_peak()
        return {"test": self.test, "tank_model": self.tank_model, "E_D_J": self.deformation_energy,
                "E_D_over_E_K0": self.deformation_energy / self.E_K0, "minorsky": self.minorsky,
                "max_penetration_m": self.max_penetration, "first_peak_force_N": f, "first_peak_duration_s": d,
                "contacts": self.contacts()}


class CollisionSystem:
    """Both ships and the contact: the right-hand side of the whole system."""

    def __init__(self, case: CollisionCase, test: CollisionTest, tank_model="linear", *, contact="foam",
                 log_decrement=None, coupling=None, sway_drag=True):
        if tank_model not in TANK_MODELS:
            raise ValueError(f"tank model must be one of {', '.join(TANK_MODELS)}; got {tank_model!r}")
        self.case, self.test = case, test
        coupling = coupling or case.simulation.coupling
        sa = case.striking_for(test)
        sb = case.struck
        self.models = (sa, sb)
        self.modes, self.decrements = [], []
        if tank_model == "linear":
            for tank in case.tanks_for(test):
                delta = case.sloshing.decrement(tank.fill_ratio, test.u0) if log_decrement is None else log_decrement
                self.decrements.append(delta)
                self.modes.append(graham_rodriguez(tank.water_mass, tank.length, tank.depth, modes=case.sloshing.modes,
                                                   log_decrement=delta, g=case.g))
        cat = lambda a: np.concatenate([getattr(m, a) for m in self.modes]) if self.modes else ()
        self.A = ShipBody(sa, case.rho, case.g, slosh_mass=cat("mass"), slosh_stiffness=cat("stiffness"),
                          slosh_damping=cat("damping"), coupling=coupling, sway_drag=sa.sway_drag * sway_drag)
        self.B = ShipBody(sb, case.rho, case.g, coupling=coupling, sway_drag=sb.sway_drag * sway_drag)
        self.contact = FoamContact(case.bulb, contact)
        self.z0 = (sa.kg - sa.draught, sb.kg - sb.draught)
        self.tip = np.array([0.5 * sa.length - sa.lcg, 0.0, case.bulb.height_above_base - sa.kg])
        self.nA, self.nB = self.A.size, self.B.size
        self.external = np.zeros(6)            # extra load on A (ship axes at G), e.g. the VOF tanks'

    def initial_state(self):
        u0 = self.test.u0
        ya = self.A.initial_state([0.0, 0.0, self.z0[0]], [0.0, 0.0, 0.0], [u0, 0, 0, 0, 0, 0])
        tip = ya[:3] + self.tip
        rb = [tip[0] + 0.5 * self.models[1].breadth, 0.0, self.z0[1]]
        yb = self.B.initial_state(rb, [0.0, 0.0, 0.5 * math.pi], np.zeros(6))
        return np.concatenate([ya, yb, [0.0, 0.0]])

    def split(self, y):
        return y[:self.nA], y[self.nA:self.nA + self.nB], y[-2], y[-1]

    def kinematics(self, y):
        """(penetration m, its rate m/s, the contact point in B's axes, T_A, T_B)."""
        ya, yb, _, _ = self.split(y)
        Ta, Tb = rotation(ya[3:6]), rotation(yb[3:6])
        tip = ya[:3] + Ta @ self.tip
        rho = Tb.T @ (tip - yb[:3])
        v_tip = Ta @ (ya[6:9] + cross(ya[9:12], self.tip))
        rho_dot = Tb.T @ v_tip - yb[6:9] - cross(yb[9:12], rho)
        return 0.5 * self.models[1].breadth - rho[1], -rho_dot[1], rho, Ta, Tb

    def rhs(self, t, y):
        ya, yb, _, _ = self.split(y)
        delta, ddot, rho, Ta, Tb = self.kinematics(y)
        f = self.contact.force(delta)
        n = Tb[:, 1]                                      # B's port normal, towards A
        fa = Ta.T @ (f * n)
        fb = np.array([0.0, -f, 0.0])
        da, pa = self.A.derivative(ya, self.z0[0], fa + self.external[:3], cross(self.tip, fa) + self.external[3:])
        db, pb = self.B.derivative(yb, self.z0[1], fb, cross(rho, fb))
        return np.concatenate([da, db, [f * ddot, pa + pb]])

    def energy(self, y):
        ya, yb, ed, diss = self.split(y)
        return self.A.energy(ya, self.z0[0]) + self.B.energy(yb, self.z0[1]) + ed + diss

    def momentum(self, y):
        ya, yb, _, _ = self.split(y)
        return float((self.A.inertial_momentum(ya) + self.B.inertial_momentum(yb))[0])

    @property
    def E_K0(self):
        m = self.models[0]
        return 0.5 * (m.mass + m.added_mass[0]) * self.test.u0**2

    def integrate(self, y, t0, t1, record):
        """Dormand-Prince from t0 to t1; record(t, y) after every accepted step."""
        sim = self.case.simulation
        solver = RK45(self.rhs, t0, y, t1, rtol=sim.rtol, atol=sim.rtol * 1e-3, max_step=sim.max_step)
        while solver.status == "running":
            solver.step()
            if solver.status == "failed":
                raise RuntimeError(f"{self.test.name}: the integrator failed at t = {solver.t:.4g} s: {solver.status}")
            self.contact.accept(self.kinematics(solver.y)[0])
            record(solver.t, solver.y)
        return solver.y


class _Recorder:
    def __init__(self, system: CollisionSystem, slosh):
        self.system, self.slosh = system, slosh
        self.rows, self.extra = [], []

    def __call__(self, t, y):
        s = self.system
        delta = s.kinematics(y)[0]
        ya, yb, ed, _ = s.split(y)
        self.rows.append((t, s.contact.force(delta), delta, ed, ya[6], yb[7], s.energy(y), s.momentum(y)))
        self.extra.append(self.slosh(y))

    def result(self, tank_model, names, settings):
        a = np.array(self.rows)
        s = self.system
        return CollisionResult(s.test.name, tank_model, s.E_K0, minorsky_ratio(*s.models), *a.T,
                               slosh=np.array(self.extra), slosh_names=names, settings=settings)


def run_collision(case: CollisionCase, test: CollisionTest, tank_model="linear", *, contact="foam",
                  log_decrement=None, coupling=None, duration=None, sway_drag=True, progress=None) -> CollisionResult:
    """One test of the case with the striking ship's tanks as `linear` mass-spring modes, `vof`
    sections or `rigid` masses (a dry test has its water as fixed masses whatever the model).
    sway_drag=False leaves out the hulls' cross-flow drag (a closed mechanical system)."""
    if not test.wet:
        tank_model = "rigid"
    system = CollisionSystem(case, test, tank_model if tank_model != "vof" else "rigid", contact=contact,
                             log_decrement=log_decrement, coupling=coupling, sway_drag=sway_drag)
    duration = case.simulation.duration if duration is None else duration
    settings = {"contact": contact, "coupling": system.A.coupling, "duration_s": duration, "sway_drag": sway_drag,
                "log_decrement": system.decrements}
    y0 = system.initial_state()
    if tank_model != "vof":
        J = system.A.J
        names = tuple(f"s_{tk.name}_{n + 1}_m" for tk in case.tanks_for(test) for n in range(case.sloshing.modes)) \
            if J else ()
        rec = _Recorder(system, lambda y: y[12:12 + J].copy())
        rec(0.0, y0)
        system.integrate(y0, 0.0, duration, rec)
        return rec.result(tank_model, names, settings)
    return _run_with_vof(case, test, system, y0, duration, settings, progress)


def _ship_state(system, t, y):
    """The striking ship's motion at G for hybrid.model.tanks.vof (inertial, small-angle rates)."""
    from hybrid.model.ship import ShipState

    ya = system.split(y)[0]
    d = system.rhs(t, y)[:system.nA]
    T = rotation(ya[3:6])
    om, om_dot = ya[9:12], d[9:12]
    acc = T @ (d[6:9] + cross(om, ya[6:9]))
    x = np.concatenate([ya[:3] - [0.0, 0.0, system.z0[0]], ya[3:6]])
    v = np.concatenate([T @ ya[6:9], d[3:6]])
    return ShipState(t, x, v, np.concatenate([acc, om_dot]))


def vof_tanks(case, test, system):
    """The striking ship's tanks as vof2d longitudinal sections (hybrid.model.tanks.vof.VofTank)."""
    from hybrid.input.case import TankSpec
    from hybrid.model.tanks import TankGeometry
    from hybrid.model.tanks.vof import VofTank

    sa = system.models[0]
    ref = (sa.lcg, 0.0, sa.kg - sa.draught)
    out = []
    for tk in case.tanks_for(test):
        spec = TankSpec(tk.name, tk.length, tk.breadth, tk.height,
                        (tk.x_centre - 0.5 * tk.length, tk.x_centre + 0.5 * tk.length), case.tank_bottom_above_base,
                        tk.density)
        geom = TankGeometry(spec, tk.depth / tk.height, sa.draught, ref)
        out.append(VofTank(geom, g=case.g, cells=case.sloshing.vof_cells, plane="longitudinal"))
    return out


def _run_with_vof(case, test, system, y0, duration, settings, progress):
    tanks = vof_tanks(case, test, system)
    h = case.sloshing.vof_step
    names = tuple(f"eta_{tk.name}_{side}_m" for tk in tanks for side in ("aft", "fore"))

    def probes(_y):
        out = []
        for tk in tanks:
            out.extend(tk.probes().values())
        return np.array(out)

    rec = _Recorder(system, probes)
    rec(0.0, y0)
    settings = dict(settings, vof_cells=list(case.sloshing.vof_cells), vof_step_s=h)
    y, t = y0, 0.0
    s_now = _ship_state(system, t, y)
    load, load_prev = np.zeros(6), np.zeros(6)
    nsteps = int(math.ceil(duration / h - 1e-9))

    def step_with(l0, l1, y_start, record):
        # the tank load on A goes linearly from l0 to l1 over the step: split it into the
        # DOPRI steps by holding each sub-interval's mean (the steps are far shorter than sloshing)
        sub = max(1, int(math.ceil(h / case.simulation.max_step)))
        yy = y_start
        for j in range(sub):
            a, b = t + j * h / sub, t + (j + 1) * h / sub
            w = (j + 0.5) / sub
            l = (1 - w) * l0 + w * l1
            system.external = np.array([l[0], 0.0, l[2], 0.0, l[4], 0.0])
            yy = system.integrate(yy, a, b, record)
        return yy

    for k in range(nsteps):
        deepest = system.contact.deepest
        done = []

        def trial_with(guess):
            return _ship_state(system, t + h, step_with(load, guess, y, lambda *a: None))

        def commit_with(total):
            system.contact.deepest = deepest          # the trial's crush is not the foam's
            done.append(step_with(load, total, y, rec))

        new = coupling_step(tanks, h, s_now, load + (load - load_prev), trial_with, commit_with).sum(axis=0)
        y = done[0]
        t += h
        system.external = np.array([new[0], 0.0, new[2], 0.0, new[4], 0.0])
        s_now = _ship_state(system, t, y)
        load_prev, load = load, new
        if progress:
            progress(k + 1, nsteps)
    system.external = np.zeros(6)
    return rec.result("vof", names, settings)
