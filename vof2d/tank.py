"""The Tank a caller drives: two-phase Navier-Stokes with VOF in the moving tank frame.

One sub-step:
  1. VOF advection of c (vof2d.advection), keeping the face liquid fluxes;
  2. momentum transported by the mass fluxes made of them (vof2d.momentum);
  3. viscous stresses, the rotational body forces (vof2d.frame) and the uniform one as a
     well-balanced interface force (vof2d.gravity), explicit;
  4. projection with the variable-density operator div((1/rho) grad p) (vof2d.poisson:
     multigrid-preconditioned CG to a relative residual of 1e-7; banded Cholesky or sparse LU
     on request), the leftover divergence then closed exactly
     (poisson.close_divergence): the new velocity is divergence-free to round-off, so step 1
     conserves volume exactly. The face-by-face arithmetic between the stages is in
     vof2d.faces (numba, no temporaries).
     (Dodd & Ferrante's constant-coefficient split with an exact DCT solve was tried first:
     at 1000:1 its error is (rho_l/rho_g)(h w)^2, 55 % on the first sloshing frequency at 50
     cells, blow-up at 100.)
Sub-steps are chosen inside the caller's step by the CFL, viscous and body-force limits. The
stages are numba functions (vof2d.substep); on the default multigrid solver the whole step,
its sub-steps and what is booked after each, is one call that releases the GIL
(vof2d.stepping): two tanks on two threads overlap for all of it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .advection import VolumeFraction
from .faces import max_abs, pressure_system
from .frame import TankMotion
from .gravity import mean_interface_potential
from .loads import Loads, _extrapolate
from .multigrid import PressureSolveError
from .plic import reconstruct
from .poisson import TANK_TOL, PressureSolver
from .pressure import outside, point_pressures
from .stepping import (
    NAN_AFTER,
    NAN_BEFORE,
    OK,
    SOLVE_FAILED,
    TOO_FAST,
    advance_multigrid,
    book_substep,
    momenta,
    plan_substep,
    stable_step,
)
from .substep import finish, predict, substep_multigrid
from .sums import kinetic_energy


@dataclass(frozen=True)
class Fluid:
    density: float           # kg/m^3
    viscosity: float         # kinematic, m^2/s


WATER = Fluid(1000.0, 1.0e-6)
AIR = Fluid(1.0, 1.48e-5)


_blas = None


def _single_thread_blas():
    global _blas
    if _blas is None:
        from threadpoolctl import ThreadpoolController

        _blas = ThreadpoolController()
    return _blas.limit(limits=1, user_api="blas")


MAX_CELLS = 4_000_000
MAX_SUBSTEPS = 20_000      # sub-steps in one advance(): beyond, the flow is blowing up, not resolved


class TankError(RuntimeError):
    """The tank solution cannot go on (NaN, CFL blow-up); the last good state is kept."""


class Tank:
    """A rectangular tank, breadth x height (m), liquid to fill_depth (m), cells (n_x, n_y).

    Tank coordinates: origin at the centre of the bottom, x to the right, y up.
    initial_surface: optional function x -> elevation (m) of the free surface above fill_depth.
    initial_motion: the TankMotion at t = 0, for the initial pressure (default: at rest).
    walls: "no-slip" (default) or "slip" (no shear stress: for checks against inviscid-wall theory).
    pressure_probes: points (x, y) in tank coordinates, on the walls or inside, where the pressure
    is sampled every sub-step (vof2d.pressure: how, and its gauge); take_pressures() reads them.
    """

    def __init__(self, breadth, height, fill_depth, cells=(100, 70), liquid=WATER, gas=AIR, *,
                 g=9.81, cfl=0.4, max_substep=None, initial_surface=None, moment_centre=(0.0, 0.0),
                 initial_motion=None, walls="no-slip", poisson="auto", pressure_probes=()):
        for name, val in (("breadth", breadth), ("height", height), ("fill_depth", fill_depth)):
            if not (isinstance(val, (int, float)) and math.isfinite(val) and val > 0):
                raise ValueError(f"tank {name} must be a finite number > 0 m (got {val!r})")
        if fill_depth >= height:
            raise ValueError(f"fill_depth ({fill_depth} m) must be below the tank height ({height} m)")
        if any(c != int(c) for c in cells):
            raise ValueError(f"cells must be whole numbers (got {cells})")
        n0, n1 = (int(cells[0]), int(cells[1]))
        if n0 < 4 or n1 < 4:
            raise ValueError(f"cells must be at least 4 x 4 (got {cells})")
        if n0 * n1 > MAX_CELLS:
            # about 60 arrays of 8 bytes a cell, and hours a simulated second long before memory runs out
            raise ValueError(f"cells {n0} x {n1} = {n0 * n1:,} is more than this 2D solver takes ({MAX_CELLS:,}); "
                             "give fewer cells")
        if not 0 < cfl <= 0.5:
            raise ValueError(f"cfl must be in (0, 0.5] for the bounded VOF sweeps (got {cfl})")
        if liquid.density <= gas.density:
            raise ValueError(f"gas density ({gas.density:g} kg/m^3) must be below the liquid's "
                             f"({liquid.density:g} kg/m^3): the liquid lies at the bottom")
        self.breadth, self.height, self.fill_depth = float(breadth), float(height), float(fill_depth)
        # far above any sloshing speed (a few sqrt(g h)): only a blow-up gets there
        self.speed_bound = 50.0 * math.sqrt(g * (self.breadth + self.height))
        self.n0, self.n1 = n0, n1
        self.dx, self.dy = self.breadth / n0, self.height / n1
        self.liquid, self.gas, self.g, self.cfl = liquid, gas, float(g), float(cfl)
        self._nu = float(max(liquid.viscosity, gas.viscosity))      # the explicit viscous limit's
        if max_substep is not None and not (math.isfinite(max_substep) and max_substep > 0):
            raise ValueError(f"max_substep must be a finite number > 0 s, or None (got {max_substep})")
        self.max_substep = None if max_substep is None else float(max_substep)
        if walls not in ("no-slip", "slip"):
            raise ValueError(f"walls must be 'no-slip' or 'slip', got {walls!r}")
        self.walls = walls
        self.moment_centre = (float(moment_centre[0]), float(moment_centre[1]))
        self.pressure_probes = self._probe_points(pressure_probes)
        # the cell holding each probe (a wall or roof probe: the cell beside it), whose liquid
        # fraction says whether the probe is wet
        pp = self.pressure_probes
        self._probe_i = np.clip(((pp[:, 0] + 0.5 * self.breadth) / self.dx).astype(int), 0, n0 - 1)
        self._probe_j = np.clip((pp[:, 1] / self.dy).astype(int), 0, n1 - 1)
        self.x_c = -0.5 * self.breadth + (np.arange(n0) + 0.5) * self.dx
        self.y_c = (np.arange(n1) + 0.5) * self.dy
        self.x_f = -0.5 * self.breadth + np.arange(n0 + 1) * self.dx
        self.y_f = np.arange(n1 + 1) * self.dy
        c = self._initial_fraction(initial_surface)
        self.vof = VolumeFraction(c, self.dx, self.dy)
        self.u = np.zeros((n0 + 1, n1))
        self.v = np.zeros((n0, n1 + 1))
        self._nx = np.zeros_like(c)
        self._ny = np.zeros_like(c)
        self._al = np.zeros_like(c)
        self.p = self._hydrostatic_pressure(initial_motion or TankMotion())
        self._phi0 = (initial_motion or TankMotion()).phi
        self._last_motion = initial_motion or TankMotion()    # of the last sub-step: the pressure's
        self.t = 0.0
        self.steps = 0
        # (time, loads) of the last two sub-steps, kept across advance() calls: a coupling step of
        # one sub-step extrapolates its end load from the step before it (alone, its load belongs
        # to the sub-step's middle: half a step late, 1.6 % of the FPSO's roll at 56 %, 0.45 rad/s)
        self._hist = np.zeros((2, 5))      # rows (F_x, F_y, M, liquid area, t): Loads' fields
        self._nhist = 0
        self.volume0 = self.vof.volume()
        self._reset_pressure_history()
        self._poisson = PressureSolver(n0, n1, poisson, tol=TANK_TOL)
        # work arrays
        self._us = np.zeros_like(self.u)
        self._vs = np.zeros_like(self.v)
        self._fu = np.zeros_like(self.u)
        self._fv = np.zeros_like(self.v)
        self._iu = np.zeros_like(self.u)
        self._iv = np.zeros_like(self.v)
        self._ru = np.zeros_like(self.u)
        self._rv = np.zeros_like(self.v)
        self._bu = np.zeros_like(self.u)
        self._bv = np.zeros_like(self.v)
        self._cu = np.zeros((n0 - 1, n1))
        self._cv = np.zeros((n0, n1 - 1))
        self._rhs = np.zeros((n0, n1))
        self._rho_old = np.zeros((n0, n1))
        self._mu = np.zeros((n0, n1))
        self._mx = np.zeros_like(self.u)
        self._my = np.zeros_like(self.v)

    # ------------------------------------------------------------ set-up
    def _probe_points(self, points):
        pts = np.ascontiguousarray(np.array(points, float).reshape(-1, 2)) if len(points) else np.zeros((0, 2))
        for k, (x, y) in enumerate(pts):
            if outside(x, y, self.breadth, self.height):
                raise ValueError(f"pressure probe {k + 1} at ({x:g}, {y:g}) m is outside the tank "
                                 f"([-{0.5 * self.breadth:g}, {0.5 * self.breadth:g}] x [0, {self.height:g}] m)")
        return pts

    def _initial_fraction(self, surface, sub=256):
        """Volume fractions of the liquid below y = fill_depth + eta(x): exact in y, midpoint rule
        over `sub` sub-columns per cell in x (exact for a straight surface away from its kinks)."""
        xs = -0.5 * self.breadth + (np.arange(self.n0 * sub) + 0.5) * self.dx / sub
        level = self.fill_depth + (np.asarray(surface(xs), float) if surface is not None else 0.0 * xs)
        frac = np.clip((level[:, None] - self.y_f[None, :-1]) / self.dy, 0.0, 1.0)
        return frac.reshape(self.n0, sub, self.n1).mean(axis=1)

    def density(self, c=None):
        c = self.vof.c if c is None else c
        return self.gas.density + (self.liquid.density - self.gas.density) * c

    def _face_densities(self, rho):
        ru = np.empty((self.n0 + 1, self.n1))
        ru[1:-1] = 0.5 * (rho[1:] + rho[:-1])
        ru[0], ru[-1] = rho[0], rho[-1]
        rv = np.empty((self.n0, self.n1 + 1))
        rv[:, 1:-1] = 0.5 * (rho[:, 1:] + rho[:, :-1])
        rv[:, 0], rv[:, -1] = rho[:, 0], rho[:, -1]
        return ru, rv

    def _hydrostatic_pressure(self, motion):
        """Reduced pressure p' = -phi_s (rho_l - rho_g) c of the fluid at rest, phi_s = G.x on
        the interface (exact when the surface is an equipotential, as at rest)."""
        gx, gy = motion.uniform_acceleration(self.g)
        c = self.vof.c
        reconstruct(c, self.dx, self.dy, self._nx, self._ny, self._al)
        phi_s = mean_interface_potential(c, self._nx, self._ny, self._al, -0.5 * self.breadth, 0.0,
                                         self.dx, self.dy, gx, gy)
        p = -phi_s * (self.liquid.density - self.gas.density) * c
        return p - p.mean()

    # ------------------------------------------------------------ stepping
    def stable_substep(self, motion, umax=None):
        """The largest stable sub-step (s) under the motion; umax: the largest speed, if known."""
        umax = max_abs(self.u, self.v) if umax is None else umax
        if not math.isfinite(umax):
            raise TankError(f"NaN in the velocity at t = {self.t:.4g} s, before the sub-step")
        gx, gy = motion.uniform_acceleration(self.g)
        return stable_step(umax, self.cfl, self.dx, self.dy, self._nu, gx, gy, motion.phi_dot, motion.phi_ddot,
                           self.breadth, self.max_substep or 0.0)

    def _stage_args(self, h, motion, gx=None, gy=None):
        """vof2d.substep.predict's arguments for a sub-step of h under the motion (gx, gy: its
        uniform acceleration, if known)."""
        vof = self.vof
        if gx is None:
            gx, gy = motion.uniform_acceleration(self.g)
        rl, rg = self.liquid.density, self.gas.density
        return (vof.c, *vof.kernel_args(), self.u, self.v, self._rho_old, self._mu, self._mx, self._my, self._us,
                self._vs, self._ru, self._rv, self._fu, self._fv, self._bu, self._bv, self._iu, self._iv, self._cu,
                self._cv, self._rhs, self.x_f, self.y_c, self.x_c, self.y_f, h, self.dx, self.dy, rg, rl,
                rg * self.gas.viscosity, rl * self.liquid.viscosity, self.walls == "slip", motion.phi_dot,
                motion.phi_ddot, gx, gy, -0.5 * self.breadth)

    def _substep(self, h, motion, gx=None, gy=None):
        """One sub-step of h under the motion, from Python (the direct solvers' loop; on multigrid
        the fused call, vof2d.substep)."""
        vof = self.vof
        if self._poisson.method == "multigrid":
            mg = self._poisson._mg
            p, it, res = substep_multigrid(*self._stage_args(h, motion, gx, gy), self.p, *mg.kernel_args())
            vof.advected()
            mg.count(it, res)
            self.p = p
        else:
            predict(*self._stage_args(h, motion, gx, gy))
            vof.advected()
            self._solve(self._us, self._vs, h)
        vof.normals_at = vof.steps               # predict ended on the new c's normals

    def _project(self, us, vs, ru, rv, h):
        """div((1/rho) grad p) = div(u*)/h with the variable-coefficient operator (vof2d.poisson:
        direct, or multigrid-CG to a relative residual of TANK_TOL), then the leftover divergence
        closed exactly (poisson.close_divergence), so the corrected velocity is divergence-free
        to round-off (what the VOF advection needs to conserve volume exactly). For the starts
        (impulsive_start, start_flow); a sub-step projects inside vof2d.substep."""
        pressure_system(us, vs, ru, rv, h, self.dx, self.dy, self._cu, self._cv, self._rhs)
        self._solve(us, vs, h)

    def _solve(self, us, vs, h):
        """The pressure of the system in _cu, _cv, _rhs from the last one, and the velocity it
        corrects (vof2d.substep.finish)."""
        # pin the constant mode in the emptiest cell k (the direct solves): k then takes the
        # round-off of the whole system in its divergence, and its indicator c_c is 0 in the VOF
        # split, so that round-off moves no liquid
        p = self._poisson.solve(self._cu, self._cv, self._rhs, int(np.argmin(self.vof.c)), self.p)
        finish(us, vs, p, self._cu, self._cv, h, self.dx, self.dy, self.u, self.v)
        self.p = p

    def advance(self, dt, motion: TankMotion, motion_end: TankMotion | None = None) -> Loads:
        """Advance by dt (s) under the tank's motion (held, or blended linearly to motion_end)."""
        if not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"dt must be a finite number > 0 s (got {dt})")
        # the direct solves' linear algebra is small: BLAS threads cost more than they give (banded
        # Cholesky of a 24 x 17 tank: 0.65 ms with two OpenBLAS threads, 0.12 ms with one); the
        # multigrid path calls no BLAS, and the limit itself costs 24 us a call
        if self._poisson.method == "multigrid":
            return self._advance(dt, motion, motion_end)
        with _single_thread_blas():
            return self._advance(dt, motion, motion_end)

    python_loop = False          # True: sub-steps from Python also on multigrid (for checks)

    def _advance(self, dt, motion, motion_end):
        backup = (self.vof.c.copy(), self.u.copy(), self.v.copy(), self.p.copy(), self.t, self.steps,
                  self.vof.steps, self._hist.copy(), self._nhist, self._p_hist.copy(), self._p_hist_t.copy(),
                  self._n_phist, self._p_peak.copy(), self._p_wet.copy(), self._last_motion)
        start_t = self.t
        m0 = motion.as_array()
        m1 = m0 if motion_end is None else motion_end.as_array()
        step = self._step_python if self.python_loop or self._poisson.method != "multigrid" else self._step_numba
        status, umax, stable, why = step(dt, m0, m1, motion_end is not None)
        if status != OK:
            at = self.t
            self._restore(backup)
            self.vof.normals_at = -1             # the failed sub-step overwrote them
            if status == NAN_BEFORE:
                raise TankError(f"NaN in the velocity at t = {at:.4g} s, before the sub-step")
            if status == SOLVE_FAILED:
                raise TankError(f"the sub-step at t = {at:.4g} s failed ({why}); state rolled back to "
                                f"t = {start_t:.4g} s. Lower the coupling step or refine the grid") from (
                    why if isinstance(why, Exception) else None)
            if status == NAN_AFTER:
                raise TankError(f"NaN in the velocity by t = {at:.4g} s; state rolled back to "
                                f"t = {start_t:.4g} s. Lower the coupling step or refine the grid")
            cause = (f"the speed reached {umax:.3g} m/s, beyond {self.speed_bound:.3g} m/s "
                     "(50 sqrt(g (breadth + height)))" if status == TOO_FAST else
                     f"the stable sub-step fell to {stable:.3g} s, below 1/{MAX_SUBSTEPS} of the {dt:.3g} s step")
            raise TankError(f"at t = {at:.4g} s {cause}: the motion is too violent for this grid; state "
                            f"rolled back to t = {start_t:.4g} s. Check the motion's amplitude and frequency")
        return _extrapolate([Loads(*map(float, row)) for row in self._hist[:self._nhist]], start_t + dt)

    def _step_numba(self, dt, m0, m1, blend):
        """The step as one numba call (vof2d.stepping.advance_multigrid): (status, umax, stable, why)."""
        vof, mg = self.vof, self._poisson._mg
        rl, rg = float(self.liquid.density), float(self.gas.density)
        px, py = self.moment_centre
        mid = np.empty(5)
        (status, self.t, steps, vof.steps, fresh, umax, stable, p, iters, res, self._nhist,
         self._n_phist) = advance_multigrid(
            vof.c, *vof.kernel_args()[:6], vof.steps, vof.normals_at == vof.steps, self.u, self.v, self._rho_old,
            self._mu, self._mx, self._my, self._us, self._vs, self._ru, self._rv, self._fu, self._fv, self._bu,
            self._bv, self._iu, self._iv, self._cu, self._cv, self._rhs, self.x_f, self.y_c, self.x_c, self.y_f,
            self.dx, self.dy, rg, rl, rg * self.gas.viscosity, rl * self.liquid.viscosity, self.walls == "slip",
            -0.5 * self.breadth, self.p, *mg.kernel_args(), m0, m1, blend, self.t, float(dt), self.g, self.cfl,
            self._nu, self.breadth, self.height, self.max_substep or 0.0, self.speed_bound, MAX_SUBSTEPS, px, py,
            self._hist, self._nhist, self.pressure_probes, self._probe_i, self._probe_j, self._p_peak,
            self._p_wet, self._p_hist, self._p_hist_t, self._n_phist, mid)
        self.steps += steps
        mg.iterations += iters
        mg.solves += steps
        self.p = p
        vof.normals_at = vof.steps if fresh else -1
        if steps:
            self._last_motion = TankMotion.from_array(mid)
        why = (f"pressure multigrid-CG did not reach {mg.tol:g} in {mg.max_iter} iterations (residual {res:.2e})"
               if status == SOLVE_FAILED else "")
        return status, umax, stable, why

    def _step_python(self, dt, m0, m1, blend):
        """The step's sub-steps from Python around self._substep (the direct solvers; the same
        plan and booking as the numba step): (status, umax, stable, why)."""
        end, start_t = self.t + dt, self.t
        rl, rg = float(self.liquid.density), float(self.gas.density)
        px, py = self.moment_centre
        before = np.empty(3)
        momenta(self.vof.c, self.u, self.v, rl, rg, self.x_f, self.y_c, self.x_c, self.y_f, px, py, self.dx, self.dy,
                before)
        vals = np.empty(len(self.pressure_probes))
        mid = np.empty(5)
        umax, first = 0.0, True
        while self.t < end - 1e-12 * dt:
            status, h, stable, umax, gx, gy = plan_substep(
                self.u, self.v, m0, m1, blend, self.t, start_t, float(dt), umax, first, self.g, self.cfl, self.dx,
                self.dy, self._nu, self.breadth, self.max_substep or 0.0, self.speed_bound, MAX_SUBSTEPS, mid)
            if status != OK:
                return status, umax, stable, ""
            first = False
            motion = TankMotion.from_array(mid)
            try:
                self._substep(h, motion, gx, gy)
            except PressureSolveError as e:          # a NaN reached the pressure solve
                return SOLVE_FAILED, umax, stable, e
            self.t += h
            self.steps += 1
            umax = max_abs(self.u, self.v)
            if not math.isfinite(umax):
                return NAN_AFTER, umax, stable, ""
            self._last_motion = motion
            self._nhist, self._n_phist = book_substep(
                self.vof.c, self.u, self.v, self.p, self._bu, self._bv, rl, rg, self.x_f, self.y_c, self.x_c,
                self.y_f, px, py, self.dx, self.dy, self.height, h, self.t, mid, gx, gy, before, self._hist,
                self._nhist, self.pressure_probes, self._probe_i, self._probe_j, self._p_peak, self._p_wet,
                self._p_hist, self._p_hist_t, self._n_phist, vals)
        return OK, umax, 0.0, ""

    def impulsive_start(self, vx, vy, omega=0.0):
        """The tank set moving impulsively, its origin at (vx, vy) (inertial axes, m/s) and turning at
        omega (rad/s), with its contents at rest in the inertial frame: the relative velocity
        -(V + Omega x r), made divergence-free and wall-tight by the impulsive pressure (one projection)."""
        c, s = math.cos(self._phi0), math.sin(self._phi0)
        ux, uy = c * vx + s * vy, -s * vx + c * vy
        us = -(ux - omega * np.broadcast_to(self.y_c[None, :], self.u.shape))
        vs = -(uy + omega * np.broadcast_to(self.x_c[:, None], self.v.shape))
        us[0], us[-1] = 0.0, 0.0
        vs[:, 0], vs[:, -1] = 0.0, 0.0
        ru, rv = self._face_densities(self.density())
        p_keep = self.p
        self._project(us, vs, ru, rv, 1.0)
        self.p = p_keep                      # the impulse is not the pressure of the flow
        self._nhist = 0                      # the loads before the impulse do not continue
        self._reset_pressure_history()

    def start_flow(self, surface, velocity, motion=None):
        """Restart the tank at t = 0 from a free surface and a flow: surface x -> elevation (m) above
        fill_depth, velocity (x, y) -> (u, v) relative to the tank (m/s), both in tank coordinates and
        evaluated at the faces; motion: the TankMotion at t = 0. One projection then makes the flow
        divergence-free and wall-tight (a field that is both in the liquid is changed there by about
        rho_gas / rho_liquid of itself: the gas takes the rest). The liquid volume is the surface's."""
        if self.steps:
            raise RuntimeError("start_flow() comes before the first advance()")
        self.vof.c[...] = self._initial_fraction(surface)
        self.volume0 = self.vof.volume()
        us, _ = velocity(self.x_f[:, None], self.y_c[None, :])
        _, vs = velocity(self.x_c[:, None], self.y_f[None, :])
        us = np.array(np.broadcast_to(us, self.u.shape), float)
        vs = np.array(np.broadcast_to(vs, self.v.shape), float)
        us[0], us[-1] = 0.0, 0.0
        vs[:, 0], vs[:, -1] = 0.0, 0.0
        ru, rv = self._face_densities(self.density())
        self._project(us, vs, ru, rv, 1.0)
        motion = motion or TankMotion()
        self._phi0 = motion.phi
        self._last_motion = motion
        self.p = self._hydrostatic_pressure(motion)      # the first pressure solve's starting guess

    def _restore(self, b):
        (self.vof.c[...], self.u, self.v, self.p, self.t, self.steps, self.vof.steps, self._hist, self._nhist,
         self._p_hist, self._p_hist_t, self._n_phist, self._p_peak, self._p_wet, self._last_motion) = b

    # ------------------------------------------------------------ pressures

    def _reset_pressure_history(self):
        # the last two sub-steps' probe pressures (rows) and times (each at its sub-step's middle)
        self._p_hist = np.zeros((2, len(self.pressure_probes)))
        self._p_hist_t = np.zeros(2)
        self._n_phist = 0
        self._reset_pressure_peaks()

    def _reset_pressure_peaks(self):
        self._p_peak = np.full(len(self.pressure_probes), -np.inf)
        self._p_wet = np.zeros(len(self.pressure_probes))

    def probe_wetness(self):
        """The liquid volume fraction of each pressure probe's cell, now."""
        return self.vof.c[self._probe_i, self._probe_j]

    def pressure_at(self, points):
        """The pressure (Pa) at points (m, 2) in tank coordinates, relative to the gas at the roof's
        centre, in the state and under the motion of the last sub-step (vof2d.pressure)."""
        pts = np.ascontiguousarray(np.asarray(points, float).reshape(-1, 2))
        m = self._last_motion
        gx, gy = m.uniform_acceleration(self.g)
        out = np.empty(len(pts))
        point_pressures(self.p, self.vof.c, self.x_c[0], self.y_c[0], self.dx, self.dy, self.gas.density,
                        self.liquid.density, gx, gy, m.phi_dot, m.phi_ddot, 0.0, self.height, pts, out)
        return out

    def take_pressures(self, wetness=False):
        """(value, peak) at the pressure probes (Pa): the value at the end of the last advance()
        (extrapolated from the last two sub-steps, as the loads), and the largest value of any
        sub-step since the last call, which this call starts again. wetness: (value, peak, wet),
        wet the largest liquid fraction of each probe's cell over the same sub-steps."""
        n = self._n_phist
        if not n:
            value = self.pressure_at(self.pressure_probes)
        elif n == 1:
            value = self._p_hist[0].copy()
        else:
            (t0, t1), (v0, v1) = self._p_hist_t, self._p_hist
            value = v1 + (self.t - float(t1)) / (float(t1) - float(t0)) * (v1 - v0)
        peak = np.maximum(self._p_peak, value)
        wet = np.maximum(self._p_wet, self.probe_wetness())
        self._reset_pressure_peaks()
        return (value, peak, wet) if wetness else (value, peak)

    # ------------------------------------------------------------ outputs

    def liquid_volume(self):
        return self.vof.volume()

    def potential_energy(self):
        """Gravity potential of the liquid's excess density over the gas, per metre (J/m), in tank axes
        with g along -y: from the liquid column in each cell column, (rho_l - rho_g) g col^2 / 2 dx,
        exact for a single-valued surface (the cell-centre sum would carry an error of order
        rho g dy^2 per column, which swamps a small wave's energy)."""
        col = np.sum(self.vof.c, axis=1) * self.dy
        return float(0.5 * (self.liquid.density - self.gas.density) * self.g * np.sum(col**2) * self.dx)

    def kinetic_energy(self):
        """J/m: 0.5 sum rho |u|^2 over the faces, relative to the tank (vof2d.sums.kinetic_energy: the
        numpy form's value to the bit, in one pass)."""
        if getattr(self, "_ke_work", None) is None:
            self._ke_work = (np.empty_like(self.u), np.empty_like(self.v))
        return kinetic_energy(self.vof.c, self.u, self.v, self.gas.density, self.liquid.density, self.dx, self.dy,
                              *self._ke_work)

    def surface_elevation(self, x):
        """Free-surface elevation above fill_depth at the tank abscissae x (m): column liquid height."""
        col = np.sum(self.vof.c, axis=1) * self.dy
        return np.interp(np.atleast_1d(x), self.x_c, col) - self.fill_depth
