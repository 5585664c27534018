"""vof2d.Tank, rungs 4 of the ladder: rest, D'Alembert loads, exact volume, sloshing frequency."""
import numpy as np
import pytest

from vof2d import Fluid, Tank, TankMotion
from vof2d.checks import forced_response
from vof2d.linear import roll_moment, roll_response, sway_response


def test_rest_stays_at_rest_and_carries_its_weight():
    t = Tank(1.0, 0.7, 0.35, cells=(16, 12))
    m = TankMotion()
    umax = 0.0
    for _ in range(10_000):
        loads = t.advance(0.005, m)
        umax = max(umax, np.max(np.abs(t.u)), np.max(np.abs(t.v)))
    assert umax < 1e-8
    liquid_height = 0.35
    weight = (1000.0 * liquid_height + 1.0 * (0.7 - liquid_height)) * 1.0 * 9.81
    assert loads.force_y == pytest.approx(-weight, rel=1e-9)
    assert abs(loads.force_x) < 1e-9 * weight and abs(loads.moment) < 1e-9 * weight
    assert abs(t.liquid_volume() - 0.35) < 1e-12


@pytest.mark.parametrize("ax", [0.0, 0.6])
def test_steady_acceleration_dalembert(ax):
    """Tank accelerating steadily to the right: the free surface at slope -a/g stays put, and the
    fluid pushes on the tank with m (g - a), its weight and its inertia."""
    g, h, b = 9.81, 0.3, 1.0
    slope = -ax / g
    m = TankMotion(a_origin=(ax, 0.0))
    t = Tank(b, 0.6, h, cells=(40, 24), initial_surface=lambda x: slope * x, initial_motion=m)
    for _ in range(200):
        loads = t.advance(0.01, m)
    assert np.max(np.abs(t.u)) < 1e-3 * np.sqrt(g * h) and np.max(np.abs(t.v)) < 1e-3 * np.sqrt(g * h)
    mass = 1000.0 * h * b + 1.0 * (0.6 - h) * b
    assert loads.force_x == pytest.approx(-mass * ax, rel=5e-3, abs=1e-6)
    assert loads.force_y == pytest.approx(-mass * g, rel=5e-3)
    x = t.x_c[5:-5]
    fitted = np.polyfit(x, t.surface_elevation(x), 1)[0]
    assert fitted == pytest.approx(slope, rel=0.01, abs=1e-4)


@pytest.mark.parametrize("kind", ["acceleration", "tilt"])
def test_settles_from_a_level_start(kind):
    """From a level surface, a horizontal acceleration of 0.6 m/s^2 (or a tilt of 0.0611 rad)
    ramped smoothly in over 15 natural periods and held: two periods later the surface lies at
    the slope of the equipotential within 1 %, the wall force is the D'Alembert m G within
    0.5 %, and the currents, gas and interface faces included, stay under 1e-3 sqrt(g h).
    (With the PLIC segment's midpoint as the surface's potential they stayed at 3e-3 m/s and
    did not decay: the sliver cells where the surface crosses a row of cells pumped them.)"""
    g, h, b = 9.81, 0.3, 1.0
    k = np.pi / b
    period = 2 * np.pi / np.sqrt(g * k * np.tanh(k * h))
    ramp = 15 * period

    def motion(tt):
        s = min(tt / ramp, 1.0)
        r = s**3 * (10 - 15 * s + 6 * s * s)
        return TankMotion(a_origin=(0.6 * r, 0.0)) if kind == "acceleration" else TankMotion(phi=0.0611 * r)
    t = Tank(b, 0.6, h, cells=(40, 24))
    while t.t < ramp + 2 * period:
        loads = t.advance(0.01, motion(t.t), motion(t.t + 0.01))
    gx, gy = motion(t.t).uniform_acceleration(g)
    x = t.x_c[5:-5]
    assert np.polyfit(x, t.surface_elevation(x), 1)[0] == pytest.approx(-gx / gy, rel=0.01)
    mass = 1000.0 * h * b + 1.0 * (0.6 - h) * b
    assert loads.force_x == pytest.approx(mass * gx, rel=5e-3)
    assert loads.force_y == pytest.approx(mass * gy, rel=5e-3)
    assert np.max(np.abs(t.u)) < 1e-3 * np.sqrt(g * h)
    assert np.max(np.abs(t.v)) < 1e-3 * np.sqrt(g * h)


def test_a_surface_on_a_cell_face_does_not_grow_grid_waves():
    """A level surface exactly on a row of cell faces (sliver cells on both sides as it moves),
    perturbed by a 30 um first mode, the sub-step at the viscous limit (8.4 ms): the wave keeps
    its energy (its kinetic energy grew to 70 times that energy in 40 s when the sliver's
    potential rose as sqrt(c))."""
    b, h = 1.0, 0.3
    k = np.pi / b
    a = 30e-6
    t = Tank(b, 0.6, h, cells=(40, 24), initial_surface=lambda x: a * np.cos(k * (x + b / 2)))
    e0 = 0.25 * 1000.0 * 9.81 * a * a * b         # the mode's energy per metre
    emax = 0.0
    while t.t < 40.0:
        t.advance(0.01, TankMotion())
        if t.t > 30.0:
            emax = max(emax, t.kinetic_energy())
    assert 0.5 * e0 < emax < 1.1 * e0


def test_a_nan_inside_a_sub_step_rolls_the_tank_back():
    """A NaN that reaches the pressure solve (here through the motion's roll acceleration, which
    the sub-step limits do not catch) ends the step with a TankError naming the time, and the
    tank is left at the start of the step, finite."""
    from vof2d import TankError

    t = Tank(1.0, 0.7, 0.35, cells=(20, 14), initial_surface=lambda x: 0.01 * x)
    t.advance(0.01, TankMotion())
    c0, u0, t0 = t.vof.c.copy(), t.u.copy(), t.t
    with pytest.raises(TankError, match="rolled back to t = 0.01 s"):
        t.advance(0.01, TankMotion(phi_ddot=float("nan")))
    assert t.t == t0 and np.array_equal(t.vof.c, c0) and np.array_equal(t.u, u0)
    t.advance(0.01, TankMotion())                # and it goes on from there
    assert np.all(np.isfinite(t.u)) and t.t == pytest.approx(0.02)


def test_the_gas_is_not_spun_up_by_the_liquid_leaving_its_cells():
    """Near-resonant sway (5 mm at 0.95 w1, 20 s, 50 x 35): the gas above the sloshing water,
    pushed from one side to the other through a gap as deep as the water, runs at most about
    as fast as the liquid. With a van Leer face velocity also where both fluids meet, the
    liquid leaving a control volume handed its velocity difference to the gas left behind,
    1000 times lighter: gas 4.2 m/s against 0.62 in the liquid (and twice the sub-steps)."""
    b, h = 1.0, 0.35
    k = np.pi / b
    w = 0.95 * np.sqrt(9.81 * k * np.tanh(k * h))
    t = Tank(b, 0.7, h, cells=(50, 35))
    gas = liquid = 0.0
    while t.t < 20.0:
        tt = t.t
        t.advance(0.02, TankMotion(a_origin=(-0.005 * w * w * np.sin(w * tt), 0.0)),
                  TankMotion(a_origin=(-0.005 * w * w * np.sin(w * (tt + 0.02)), 0.0)))
        c = t.vof.c
        cu = 0.5 * (np.vstack([c[:1], c]) + np.vstack([c, c[-1:]]))
        cv = 0.5 * (np.hstack([c[:, :1], c]) + np.hstack([c, c[:, -1:]]))
        liquid = max(liquid, np.abs(t.u[cu > 0.5]).max(), np.abs(t.v[cv > 0.5]).max())
        gas = max(gas, np.abs(t.u[cu < 1e-6]).max(), np.abs(t.v[cv < 1e-6]).max())
    assert liquid > 0.4                       # it is sloshing hard
    assert gas < 2.5 * liquid


@pytest.mark.parametrize("poisson", ["banded", "multigrid"])
def test_volume_exact_and_fraction_bounded_in_violent_sloshing(poisson):
    """Large resonant sway and roll for 10,000 sub-steps (about 40 s: run-up to the roof and
    breaking): the liquid volume to 1e-10, 0 <= c <= 1 to 1e-12, with the direct pressure solve
    and with multigrid-CG (stopped at 1e-7, its leftover divergence closed exactly)."""
    b, h = 1.0, 0.3
    k = np.pi / b
    w1 = np.sqrt(9.81 * k * np.tanh(k * h))
    t = Tank(b, 0.6, h, cells=(32, 20), poisson=poisson)
    v0 = t.liquid_volume()
    dt = 0.01
    lo, hi = 0.0, 1.0
    n = 0
    while t.steps < 10_000:
        tt = n * dt
        n += 1
        amp_x, amp_phi = 0.03, 0.08
        m = TankMotion(a_origin=(-amp_x * w1**2 * np.sin(w1 * tt), 0.0), phi=amp_phi * np.sin(w1 * tt),
                       phi_dot=amp_phi * w1 * np.cos(w1 * tt), phi_ddot=-amp_phi * w1**2 * np.sin(w1 * tt))
        t.advance(dt, m)
        lo, hi = min(lo, t.vof.c.min()), max(hi, t.vof.c.max())
    assert np.max(np.abs(t.u)) > 0.3            # it is violent: run-up and breaking
    assert abs(t.liquid_volume() - v0) / v0 < 1e-10
    assert lo > -1e-12 and hi < 1 + 1e-12


@pytest.mark.parametrize("h", [0.35, 0.12])
def test_first_mode_frequency(h):
    """Free decay of a small cosine surface: w1^2 = g k tanh(k h) within 1 % at 50 cells across."""
    b, n = 1.0, 50
    k = np.pi / b
    w1 = np.sqrt(9.81 * k * np.tanh(k * h))
    a = 0.005 if h > 0.2 else 0.003
    t = Tank(b, 0.7, h, cells=(n, 35), initial_surface=lambda x: a * np.cos(k * (x + b / 2)))
    dt = 2 * np.pi / w1 / 40
    ts, eta = [], []
    for _ in range(6 * 40):
        t.advance(dt, TankMotion())
        ts.append(t.t)
        eta.append(t.surface_elevation(-b / 2 + t.dx / 2)[0])
    ts, eta = np.array(ts), np.array(eta)
    zc = [ts[i] - eta[i] * (ts[i + 1] - ts[i]) / (eta[i + 1] - eta[i]) for i in range(len(eta) - 1)
          if eta[i] * eta[i + 1] < 0]
    w_num = np.pi / np.mean(np.diff(zc))
    assert w_num == pytest.approx(w1, rel=0.01)


def test_standing_wave_keeps_its_energy():
    """An inviscid-like standing wave (nu = 1e-6) over 4 periods: energy neither grows nor falls by
    more than the scheme's small numerical damping (< 0.3 % per period at 50 cells)."""
    b, h, n, a = 1.0, 0.35, 50, 0.005
    k = np.pi / b
    w1 = np.sqrt(9.81 * k * np.tanh(k * h))
    t = Tank(b, 0.7, h, cells=(n, 35), initial_surface=lambda x: a * np.cos(k * (x + b / 2)))

    rest = 0.5 * 999.0 * 9.81 * h**2 * b

    def energy():
        return t.kinetic_energy() + t.potential_energy() - rest

    dt = 2 * np.pi / w1 / 20
    e = []
    for _ in range(80):
        t.advance(dt, TankMotion())
        e.append(energy())
    per_period = np.array(e).reshape(4, 20).mean(axis=1)
    assert per_period[0] == pytest.approx(0.25 * 999.0 * 9.81 * a**2 * b, rel=0.02)   # linear theory
    assert np.all(np.diff(per_period) <= 0)
    assert per_period[-1] > per_period[0] * (1 - 3 * 0.003)


def test_viscous_decay_against_lamb():
    """A standing wave in a viscous liquid (nu = 1e-3) between free-slip walls decays at Lamb's
    rate 2 nu k^2 (amplitude), within 10 %."""
    b, h, n, a, nu = 1.0, 0.35, 50, 0.005, 1e-3
    k = np.pi / b
    w1 = np.sqrt(9.81 * k * np.tanh(k * h))
    t = Tank(b, 0.7, h, cells=(n, 35), initial_surface=lambda x: a * np.cos(k * (x + b / 2)),
             liquid=Fluid(1000.0, nu), walls="slip")
    dt = 2 * np.pi / w1 / 40
    eta = []
    for _ in range(8 * 40):
        t.advance(dt, TankMotion())
        eta.append(t.surface_elevation(-b / 2 + t.dx / 2)[0])
    peaks = np.abs(np.array(eta)).reshape(8, 40).max(axis=1)
    rate = -np.polyfit(np.arange(8) * 2 * np.pi / w1, np.log(peaks), 1)[0]
    assert rate == pytest.approx(2 * nu * k**2, rel=0.10)


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="fill_depth"):
        Tank(1.0, 0.7, 0.8)
    with pytest.raises(ValueError, match="breadth"):
        Tank(-1.0, 0.7, 0.3)
    with pytest.raises(ValueError, match="cfl"):
        Tank(1.0, 0.7, 0.3, cfl=0.9)
    with pytest.raises(ValueError, match="dt"):
        Tank(1.0, 0.7, 0.3, cells=(8, 6)).advance(float("nan"), TankMotion())


def _forced_sway(n, ratio, b=1.0, h=0.35, height=0.7, amp=0.002):
    eta, force, w = forced_response(n, ratio, lambda x, xd, xdd: TankMotion(a_origin=(xdd, 0.0)), amp, b, h, height)
    lin = sway_response(b, h, amp, w, rigid_mass=1000.0 * b * h + 1.0 * b * (height - h))
    return eta, force, lin, 1000.0 * b * h * amp * w**2


@pytest.mark.parametrize("n,ratio", [(50, 0.6), (100, 1.5)])
def test_forced_sway_against_linear_theory(n, ratio):
    eta, force, lin, inertia = _forced_sway(n, ratio)
    assert abs(eta) == pytest.approx(abs(lin["eta_left"]), rel=0.03)
    assert abs(np.degrees(np.angle(eta / lin["eta_left"]))) < 3.0
    if ratio < 1:
        assert abs(force) == pytest.approx(abs(lin["force"]), rel=0.03)
        assert abs(np.degrees(np.angle(force / lin["force"]))) < 3.0
    else:
        # above resonance the net force is the small difference of the liquid's inertia force
        # (38.8 N) and the sloshing force: linear theory 0.593 N, the tank 0.301 / 0.357 / 0.386 N
        # on 50 / 100 / 200 cells (converging at about first order towards roughly 0.42 N: 30 %
        # below linear theory, a difference of 0.45 % of the inertia force whose cause is not
        # known). Asserted: the difference on 100 cells within 0.7 % of the inertia force
        # (measured 0.62 %) and its sign (the tank's net force smaller)
        assert abs(force - lin["force"]) < 0.007 * inertia
        assert abs(force) < abs(lin["force"])


def test_static_roll_moment_has_the_free_surface_term():
    """A tank held at a roll angle with its surface level: the moment about the bottom centre is the
    weight's, with the liquid's centroid shifted by the free surface (rho g b^3/12 phi for small phi)."""
    b, height, h, phi = 1.0, 0.6, 0.3, 0.03
    rl, rg = 1000.0, 1.0
    m = TankMotion(phi=phi)
    gx, gy = m.uniform_acceleration(9.81)
    s = -gx / gy                                  # the level surface in tank axes: y = h + s x
    t = Tank(b, height, h, cells=(40, 24), initial_surface=lambda x: s * x, initial_motion=m)
    for _ in range(100):
        loads = t.advance(0.01, m)
    x_mom = s * b**3 / 12                         # first moments of the liquid area
    y_mom = h**2 * b / 2 + s**2 * b**3 / 24
    xm = rl * x_mom + rg * (0.0 - x_mom)
    ym = rl * y_mom + rg * (height**2 * b / 2 - y_mom)
    moment = gy * xm - gx * ym
    assert loads.moment == pytest.approx(moment, rel=2e-3)
    # the free-surface part alone, against its small-angle form rho g (b^3 / 12) phi
    free_surface = gy * (rl - rg) * x_mom
    assert abs(free_surface) == pytest.approx((rl - rg) * 9.81 * b**3 / 12 * phi, rel=2e-3)
    # at rest to 1e-10 m/s (5e-11 measured): a warm start within the solve's tolerance but not
    # exact is iterated at least once (vof2d.multigrid._pcg); taken as it was, its error was
    # carried from sub-step to sub-step and the liquid drifted to 4e-7 m/s in these 100
    assert max(np.max(np.abs(t.u)), np.max(np.abs(t.v))) < 1e-10 * np.sqrt(9.81 * h)


def test_impulsive_start_moves_a_uniform_content_rigidly():
    """A closed tank of (nearly) uniform density set moving impulsively carries its contents along:
    the relative velocity -V is a gradient and the impulsive projection removes it; with water and
    air the light gas is left with a relative flow."""
    near = Tank(1.0, 0.7, 0.35, cells=(20, 14), gas=Fluid(999.0, 1e-6))
    near.impulsive_start(0.5, 0.0)
    assert near.kinetic_energy() < 1e-6 * 0.5 * 999.5 * 0.7 * 0.5**2
    real = Tank(1.0, 0.7, 0.35, cells=(20, 14))
    real.impulsive_start(0.5, 0.0)
    assert real.kinetic_energy() > 1e-4 * 0.5 * 350 * 0.5**2
    div = (real.u[1:] - real.u[:-1]) / real.dx + (real.v[:, 1:] - real.v[:, :-1]) / real.dy
    assert np.max(np.abs(div)) < 1e-10 * 0.5 / real.dx      # round-off of the velocity scale over a cell


@pytest.mark.parametrize("n,ratio", [(50, 0.6), (100, 1.5)])
def test_forced_roll_against_linear_theory(n, ratio):
    """Roll 0.004 rad about a point 0.2 m above the bottom: the wall elevation relative to the tank
    and the moment about the roll centre against the linear modal solution with the
    Stokes-Joukowski potential (vof2d.linear; its static limit holds rho g (L^3/12) phi)."""
    yc, amp = 0.2, 0.004
    # the sub-step held at T/200 or less: with the tank's own limits the count per coupling step
    # flips with the gas's largest speed and the first-order time error with it (the wall
    # elevation at 1.5 w1 then moves by +-1 % and +-1 deg with round-off)
    eta, moment, w = forced_response(n, ratio, lambda p, pd, pdd: TankMotion.about_centre((0.0, 0.0), (0.0, yc), p, pd, pdd),
                                     amp, moment_centre=(0.0, yc), signal="moment", substeps=200)
    lin_eta = roll_response(1.0, 0.35, amp, w, yc)["eta_left"]
    lin_m = roll_moment(1.0, 0.35, 0.7, amp, w, yc)["moment"]
    # the wall elevation at 1.5 w1 is 0.6 mm, 6 % of a cell at 100 cells: it converges from
    # -7.7 % (50 cells) to -3.1 % (100) and -1.0 % (150), hence 4 % there; the moment
    # (+4.9 / +2.5 / +1.8 %) is held to 3 %
    for z, ref, rel in ((eta, lin_eta, 0.03 if ratio < 1 else 0.04), (moment, lin_m, 0.03)):
        assert abs(z) == pytest.approx(abs(ref), rel=rel)
        assert abs(np.degrees(np.angle(z / ref))) < 3.0


def test_roll_moment_theory_static_limit():
    """The linear roll moment at w -> 0 is the weight's moment of the tilted contents, free-surface
    shift rho g (L^3/12) phi included (this pins the theory the roll test compares with)."""
    phi, L, h, height = 0.004, 1.0, 0.35, 0.7
    m = roll_moment(L, h, height, phi, 1e-5, 0.0)["moment"]
    static = 9.81 * phi * (1000.0 * L * h**2 / 2 + 999.0 * L**3 / 12 + 1.0 * L * (height**2 - h**2) / 2)
    assert abs(m) == pytest.approx(static, rel=1e-6)


def test_a_start_on_the_linear_solution_has_no_free_sloshing():
    """Sway 2 mm at 0.6 w1, 50 x 35 cells: started on the linear solution (the modes' surface and
    flow, vof2d.linear.start_on_linear_response, through Tank.start_flow) the wall
    elevation over the first 5 periods is the forced harmonic within 3 % of linear theory, with a
    free first mode below 5 % of it; started from rest under the same motion the free mode is as
    large as the forced one. The start keeps the volume of the still fill."""
    from vof2d.linear import forced_modes, odd_modes, start_on_linear_response

    b, h, height, amp = 1.0, 0.35, 0.7, 0.002
    md = odd_modes(b, h, modes=60)
    w1 = float(np.sqrt(md.omega2[0]))
    w = 0.6 * w1
    period = 2 * np.pi / w
    xs = -1j * amp                                    # x = amp sin(w t)
    a = forced_modes(md, w, -w**2 * xs, 0.0)
    lin = sway_response(b, h, amp, w)["eta_left"]
    assert abs(np.sum(a) - lin) < 1e-12 * abs(lin)

    def motion(tt):
        return TankMotion(a_origin=(float(np.real(-w**2 * xs * np.exp(1j * w * tt))), 0.0))

    free = {}
    for start in ("linear", "rest"):
        t = Tank(b, height, h, cells=(50, 35))
        if start == "linear":
            start_on_linear_response(t, w, -w**2 * xs, 0.0, motion(0.0))
            assert t.liquid_volume() == pytest.approx(b * h, rel=1e-6)
        dt = period / 40
        ts, eta = [], []
        for _ in range(5 * 40):
            t.advance(dt, motion(t.t), motion(t.t + dt))
            ts.append(t.t)
            eta.append(t.surface_elevation(-b / 2 + t.dx / 2)[0])
        ts, eta = np.array(ts), np.array(eta)
        basis = np.column_stack([f(wk * ts) for wk in (w, w1) for f in (np.cos, np.sin)])
        c, *_ = np.linalg.lstsq(basis, eta, rcond=None)
        forced, free[start] = c[0] - 1j * c[1], abs(c[2] - 1j * c[3])
        if start == "linear":
            assert abs(forced) == pytest.approx(abs(lin), rel=0.03)
            assert free[start] < 0.05 * abs(forced), (free, abs(forced))
    assert free["rest"] > 0.5 * abs(lin), (free, abs(lin))


def test_a_coupling_step_of_one_sub_step_returns_the_load_at_its_end():
    """Forced sway, the coupling step (0.03 s) as long as the tank's own stable sub-step, so each
    advance() is one sub-step, against the same run held to four sub-steps a step: the wall force
    at the steps' ends agrees in amplitude and phase. A sub-step's load belongs to its middle;
    alone in its step it was returned as the end's, half a step late (2.5 deg of phase here, 1.6 %
    of the FPSO's roll at 56 %); the extrapolation from the step before puts it at the end."""
    from hybrid.analysis.rao import harmonic_fit

    k = np.pi
    w = 0.6 * np.sqrt(9.81 * k * np.tanh(k * 0.35))
    amp, dt = 0.002, 0.03
    motion = lambda t: TankMotion(a_origin=(-amp * w * w * np.sin(w * t), 0.0))
    fits = []
    for cap in (None, dt / 4):
        t = Tank(1.0, 0.7, 0.35, cells=(24, 17), max_substep=cap)
        rows = []
        n_steps = int(6 * 2 * np.pi / w / dt)
        for n in range(n_steps):
            load = t.advance(dt, motion(n * dt), motion((n + 1) * dt))
            rows.append((load.t, load.force_x))
        assert t.steps == (1 if cap is None else 4) * n_steps
        h = np.array(rows)
        last = h[:, 0] > h[-1, 0] - 2 * (2 * np.pi / w)
        fits.append(harmonic_fit(h[last, 0], h[last, 1], w))
    one, four = fits
    assert abs(one) == pytest.approx(abs(four), rel=3e-3)
    assert abs(np.degrees(np.angle(one / four))) < 0.3


def test_a_motion_too_violent_for_the_grid_stops_instead_of_hanging():
    """Issue 16: a sway of 1e10 m at 1e5 rad/s (1e20 m/s^2) collapses the stable sub-step; the
    step stops with a TankError naming the time and the cause, the tank left where it was."""
    from vof2d import TankError

    t = Tank(1.0, 0.7, 0.35, cells=(20, 14))
    with pytest.raises(TankError, match=r"at t = 0 s the stable sub-step fell to .* too violent"):
        t.advance(0.01, TankMotion(a_origin=(1e20, 0.0)))
    assert t.t == 0.0 and t.steps == 0
    t.advance(0.01, TankMotion(a_origin=(1.0, 0.0)))     # a sane motion afterwards still runs
    assert t.t == pytest.approx(0.01)


def test_a_step_that_fails_part_way_leaves_no_trace():
    """A coupling step whose motion ends in an acceleration of 1e4 m/s^2 blows the flow up after
    several sub-steps (each booked: loads, probe pressures, peaks, wetness); the TankError names
    the speed, and the tank rolled back goes on exactly as a twin that never tried the step:
    fields, loads, probe values, peaks and wetness to the bit."""
    from vof2d import TankError

    probes = [(0.5, 0.0), (0.5, 0.35), (-0.5, 0.3), (-0.5, 0.6)]     # the last wetted only by the failed step
    w = 0.9 * np.sqrt(9.81 * np.pi * np.tanh(np.pi * 0.35))
    motion = lambda t: TankMotion(a_origin=(0.5 * np.sin(w * t), 0.0))
    tried, twin = (Tank(1.0, 0.7, 0.35, cells=(20, 14), pressure_probes=probes) for _ in range(2))
    dt = 0.05
    for k in range(10):
        for t in (tried, twin):
            t.advance(dt, motion(k * dt), motion((k + 1) * dt))
    for t in (tried, twin):
        t.take_pressures()        # peaks and wetness start again: the failed step's would show
    steps = tried.steps
    with pytest.raises(TankError, match=r"at t = 0.5\d* s the speed reached .* rolled back to t = 0.5 s"):
        tried.advance(dt, motion(10 * dt), TankMotion(a_origin=(1e4, 0.0)))
    assert tried.steps == steps and tried.t == twin.t
    for x, y in zip(tried.take_pressures(wetness=True), twin.take_pressures(wetness=True)):
        assert np.array_equal(x, y)
    for k in range(10, 16):
        a, b = (t.advance(dt, motion(k * dt), motion((k + 1) * dt)) for t in (tried, twin))
        assert a == b
        for x, y in zip(tried.take_pressures(wetness=True), twin.take_pressures(wetness=True)):
            assert np.array_equal(x, y)
    for name in ("u", "v", "p"):
        assert np.array_equal(getattr(tried, name), getattr(twin, name)), name


def test_the_fused_step_is_its_stages_called_one_by_one():
    """vof2d.stepping.advance_multigrid (one numba call a coupling step: its sub-steps, each the
    fused substep_multigrid, and their loads and probe pressures) against the Python loop of
    the direct solvers calling predict, the multigrid solve and finish one by one: the same
    fields, loads, probe pressures and peaks to the bit, so the fused step is only a way of
    calling the stages (a stage left out or reordered in it fails)."""
    from vof2d import substep

    def one_by_one(self, h, motion, gx, gy):
        vof, mg = self.vof, self._poisson._mg
        substep.predict(*self._stage_args(h, motion, gx, gy))
        vof.advected()
        p = mg.solve(self._cu, self._cv, self._rhs, self.p)
        substep.finish(self._us, self._vs, p, self._cu, self._cv, h, self.dx, self.dy, self.u, self.v)
        vof.normals_at = vof.steps
        self.p = p

    w = 0.9 * np.sqrt(9.81 * np.pi * np.tanh(np.pi * 0.35))
    motion = lambda t: TankMotion(a_origin=(0.3 * np.sin(w * t), 0.0), phi=0.02 * np.sin(w * t),
                                  phi_dot=0.02 * w * np.cos(w * t), phi_ddot=-0.02 * w * w * np.sin(w * t))
    probes = [(0.5, 0.0), (0.5, 0.35), (-0.5, 0.3), (0.3, 0.7)]
    fused, split = (Tank(1.0, 0.7, 0.35, cells=(40, 28), pressure_probes=probes) for _ in range(2))
    split._substep = one_by_one.__get__(split)
    split.python_loop = True
    for k in range(40):
        a = fused.advance(0.05, motion(0.05 * k), motion(0.05 * (k + 1)))
        b = split.advance(0.05, motion(0.05 * k), motion(0.05 * (k + 1)))
        assert (a.force_x, a.force_y, a.moment, a.liquid_volume) == (b.force_x, b.force_y, b.moment, b.liquid_volume)
        if k % 3 == 0:
            for x, y in zip(fused.take_pressures(wetness=True), split.take_pressures(wetness=True)):
                assert np.array_equal(x, y)
    assert fused.steps == split.steps > 40
    for name in ("u", "v", "p"):
        assert np.array_equal(getattr(fused, name), getattr(split, name)), name
    assert np.array_equal(fused.vof.c, split.vof.c)
    assert np.max(np.abs(fused.u)) > 1e-3                 # it sloshed


def test_the_kinetic_energy_is_the_face_sum_of_half_rho_u_squared_to_the_bit():
    """vof2d.sums.kinetic_energy (one numba pass) against the numpy form on the MAC faces, each face's
    density the mean of its two cells' and a wall face its cell's: the same double on random fields."""
    rng = np.random.default_rng(3)
    for cells in ((96, 68), (7, 5)):
        t = Tank(47.0, 32.23, 5.8, cells)
        t.vof.c[:] = rng.random(t.vof.c.shape)
        t.u[:] = rng.standard_normal(t.u.shape)
        t.v[:] = rng.standard_normal(t.v.shape)
        ru, rv = t._face_densities(t.density())
        assert t.kinetic_energy() == 0.5 * t.dx * t.dy * (np.sum(ru * t.u**2) + np.sum(rv * t.v**2))
