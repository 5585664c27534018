"""The Cummins ship with its tanks on the (coarse) FPSO: time domain against frequency domain,
frozen liquid against cargo, free decay, and the VOF tanks against the linear ones."""
import math

import numpy as np
import pytest

from hybrid.analysis.rao import window_fits
from hybrid.model.setup import Setup, frequency_domain
from hybrid.model.ship import Ship
from hybrid.model.tanks import TankGeometry
from hybrid.model.waves import RegularWave
from hybrid.timedomain.coupled import CoupledRun
from hybrid.timedomain.runs import run_regular
from hybrid.timedomain.simulation import run_for

OMEGAS = np.array([0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8, 1.0, 1.2])
BEAM = (1, 2, 3)                       # sway, heave, roll


def td_raos(setup, omegas):
    out = []
    for w in omegas:
        r = run_regular(setup, w)
        assert r.settled, (w, r.change)
        out.append(r.rao)
    return np.array(out)


def assert_close_to_peak(td, fd, tol, label):
    for i in BEAM:
        peak = np.abs(fd[:, i]).max()
        err = np.abs(td[:, i] - fd[:, i]).max() / peak
        assert err < tol, f"{label}: DOF {i} differs by {100 * err:.2f} % of the peak"


def test_no_tanks_time_domain_equals_frequency_domain(coarse_fpso):
    """Kernel, integrator and Fourier analysis together: complex RAOs within 1 % of the peak."""
    case, db = coarse_fpso
    setup = Setup.build(case, model="none", fill=0.18, roll_damping_ratio=0.10, db=db)
    fd = frequency_domain(setup, OMEGAS)
    td = td_raos(setup, OMEGAS)
    assert_close_to_peak(td, fd, 0.01, "no tanks")


@pytest.mark.parametrize("fill", [0.18, 0.37, 0.56])
def test_linear_tanks_time_domain_equals_frequency_domain(coarse_fpso, fill):
    """The staggered coupling loop with the modal tanks against the 6x6 tank matrices: 2 % of the peak."""
    case, db = coarse_fpso
    setup = Setup.build(case, fill=fill, model="linear", roll_damping_ratio=0.10, db=db)
    fd = frequency_domain(setup, OMEGAS)
    td = td_raos(setup, OMEGAS)
    assert_close_to_peak(td, fd, 0.02, f"linear tanks at {fill}")
    # and the tanks do something: the roll RAO differs from the frozen liquid's by more than the tolerance
    frozen = frequency_domain(Setup.build(case, fill=fill, model="rigid", roll_damping_ratio=0.10, db=db), OMEGAS)
    assert np.abs(fd[:, 3] - frozen[:, 3]).max() > 0.2 * np.abs(frozen[:, 3]).max()


def box_mass_properties(spec, fill, draught, ref, n=24):
    """The tank liquid's 6x6 mass matrix about the reference point and its centroid, by midpoint
    integration over the box: independent of the model's closed forms."""
    geo = TankGeometry(spec, fill, draught, ref)
    lo = geo.centre - np.asarray(ref) - np.array([spec.length / 2, spec.breadth / 2, 0.0])
    size = np.array([spec.length, spec.breadth, geo.depth])
    u = (np.arange(n) + 0.5) / n
    P = np.stack(np.meshgrid(*(lo[k] + size[k] * u for k in range(3)), indexing="ij"), -1).reshape(-1, 3)
    dm = spec.liquid_density * np.prod(size) / len(P)
    M = np.zeros((6, 6))
    M[:3, :3] = dm * len(P) * np.eye(3)
    for r in P:
        S = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        M[:3, 3:] -= dm * S
        M[3:, :3] += dm * S
        M[3:, 3:] += dm * (r @ r * np.eye(3) - np.outer(r, r))
    return M, P.mean(axis=0), dm * len(P)


def test_rigid_liquid_equals_liquid_counted_as_cargo(coarse_fpso):
    """`rigid` (the case's mass properties, liquid frozen) against `none` (liquid replaced by ballast
    at the reference point) with the liquid put back as cargo from a direct integration over the
    tanks: RAOs within 0.1 %. The 'none' ship really differs (roll GM and inertia)."""
    case, db = coarse_fpso
    fill = 0.37
    rigid = Setup.build(case, fill=fill, model="rigid", roll_damping_ratio=0.10, db=db)
    none = Setup.build(case, fill=fill, model="none", roll_damping_ratio=0.10, db=db)
    s = none.ship
    M, C = s.mass_matrix.copy(), s.stiffness.copy()
    for spec in case.tanks:
        Mc, centroid, m = box_mass_properties(spec, fill, case.hull.draught, tuple(case.reference_point))
        M += Mc
        M[:3, :3] -= m * np.eye(3)                 # the ballast it replaces
        C[3, 3] -= m * case.g * centroid[2]
        C[4, 4] -= m * case.g * centroid[2]
    cargo = Ship(M, s.added_mass_inf, C, rigid.ship.linear_damping, s.radiation, s.database)
    w = np.linspace(0.3, 1.2, 31)
    r_rigid = frequency_domain(rigid, w)
    r_cargo = frequency.response(cargo, w, 90.0)
    r_none = frequency_domain(none, w)
    for i in BEAM:
        peak = np.abs(r_rigid[:, i]).max()
        assert np.abs(r_rigid[:, i] - r_cargo[:, i]).max() < 1e-3 * peak
    assert np.abs(r_rigid[:, 3] - r_none[:, 3]).max() > 0.05 * np.abs(r_rigid[:, 3]).max()
    # the coupling loop with `rigid` tanks is the no-tank ship
    td = run_regular(rigid, 0.5).rao
    assert np.abs(td[3] - frequency_domain(rigid, [0.5])[0, 3]) < 0.01 * np.abs(r_rigid[:, 3]).max()


from hybrid.hydro.coefficients import radiation_coefficients  # noqa: E402
from hybrid.model import frequency  # noqa: E402


def test_roll_free_decay_period_and_energy(coarse_fpso):
    """2 deg initial heel, no tanks, radiation damping only: the period is the frequency domain's
    natural period within 1 % and the mechanical energy never exceeds its initial value."""
    case, db = coarse_fpso
    setup = Setup.build(case, model="none", fill=0.18, roll_damping_ratio=0.0, db=db)
    ship = setup.ship
    w = np.linspace(0.35, 0.7, 3501)
    # the undamped natural frequency: where the sway-roll impedance without damping is singular
    a, _ = radiation_coefficients(db, w)
    m = ship.mass_matrix
    z = [(-wi**2 * (m + ai) + ship.stiffness)[np.ix_([1, 3], [1, 3])] for wi, ai in zip(w, a)]
    det = np.array([np.linalg.det(zi) for zi in z])
    k = int(np.nonzero(np.diff(np.sign(det)))[0][0])
    wn = w[k]
    x0 = np.zeros(6)
    x0[3] = math.radians(2.0)
    dt = 0.05
    run = CoupledRun(ship, [], None, dt, x0=x0)
    h, _ = run_for(run, 8 * 2 * np.pi / wn)
    t, roll = h["time"], h["x"][:, 3]
    up = np.nonzero((roll[:-1] < 0) & (roll[1:] >= 0))[0]
    tc = t[up] - roll[up] * dt / (roll[up + 1] - roll[up])
    period = np.mean(np.diff(tc))
    assert abs(period * wn / (2 * np.pi) - 1.0) < 0.01, (period, 2 * np.pi / wn)
    # energy: kinetic with M + A(inf), potential with C
    me = ship.mass_matrix + ship.added_mass_inf
    v = np.gradient(h["x"], t, axis=0)
    energy = 0.5 * np.einsum("ni,ij,nj->n", v, me, v) + 0.5 * np.einsum("ni,ij,nj->n", h["x"], ship.stiffness, h["x"])
    assert energy.max() <= energy[0] * (1 + 2e-3)
    assert energy[-1] < 0.9 * energy[0]            # radiation does damp roll


@pytest.mark.parametrize("fill", [0.18, 0.56])
def test_vof_tanks_stable_and_close_to_linear_at_small_amplitude(coarse_fpso, fill):
    """Coupled VOF sections (48 x 34 cells, about 1 m) in 0.1 m beam waves: 30 roll periods
    without blow-up, and the roll amplitude within 3 % of the linear tanks' at 0.4 and 0.9 rad/s
    (measured -1.1 and -0.45 % at 18 %, +0.44 and -2.25 % at 56 %).
    The linear tanks carry no modal damping here: the VOF section's own free decay on this grid
    gives a damping ratio of |zeta| < 1e-3 (the physical one at 47 m scale is ~1e-4)."""
    case, db = coarse_fpso
    amp = 0.1
    roll_period = 2 * np.pi / 0.5
    for w in (0.4, 0.9):
        result = {}
        for model in ("linear", "vof"):
            setup = Setup.build(case, fill=fill, model=model, roll_damping_ratio=0.10, tank_damping_ratio=0.0, db=db,
                                vof_cells=(48, 34))
            T = 2 * np.pi / w
            wave = RegularWave(amp, w, 90.0, 3 * T).bind(db)
            run = CoupledRun(setup.ship, setup.tanks(), wave, setup.time_step(w))
            h, simulation = run_for(run, max(30 * roll_period, 30 * T))
            assert np.all(np.isfinite(h["x"]))
            result[model] = abs(window_fits(h["time"], h["x"], w, 5)[0][3])
            # the run's cost record: its parts are measured inside its wall time, the sub-steps are the tanks'
            cost = simulation.cost()
            parts = cost["time_tanks_s"] + cost["time_ship_s"] + cost["time_record_s"]
            assert 0.0 < parts <= cost["wall_time_s"]
            if model == "vof":
                assert cost["vof_substeps"] == sum(tk.tank.steps for tk in run.tanks) >= len(h["time"]) - 1
            else:
                assert "vof_substeps" not in cost
        assert abs(result["vof"] / result["linear"] - 1.0) < 0.03, (fill, w, result)


def test_liquid_given_apart_is_added_as_cargo(coarse_fpso):
    """[mass] includes_tank_liquid = false: the case's mass properties are ship and ballast only;
    the tanks' liquid is added (seed 002 eqs 28-30: the centre of gravity drops, roll restoring
    rises by m g (z_R - z_liquid) per tank) and 'none' is then the case's ship as it is."""
    import dataclasses

    case, db = coarse_fpso
    apart = dataclasses.replace(case, mass=dataclasses.replace(case.mass, includes_tank_liquid=False))
    fill = 0.56
    with_liquid = Setup.build(apart, fill=fill, model="rigid", db=db).ship
    bare = Setup.build(apart, fill=fill, model="none", db=db).ship
    assert np.array_equal(bare.stiffness, db.hydrostatic_stiffness)
    gain = 0.0
    for spec in case.tanks:
        m, c, _ = TankGeometry(spec, fill, case.hull.draught, tuple(case.reference_point)).frozen()
        gain += m * case.g * (case.reference_point[2] - (c[2] + case.reference_point[2]))
    assert abs((with_liquid.stiffness[3, 3] - bare.stiffness[3, 3]) / gain - 1.0) < 1e-12
    assert gain > 0.005 * bare.stiffness[3, 3]      # 1.2 % at 56 % (the liquid sits 0.5 m below G)


def test_one_irregular_run_gives_the_rao_of_the_regular_sweep(coarse_fpso):
    """A white-noise sea (0.2-1.2 rad/s, Hs 2 m) as a periodic random-phase multisine of period
    409.6 s, run 300 s + 4 periods with the linear tanks at 37 %: the cross-spectral RAO within
    5 % of the peak of the regular-wave sweep wherever the coherence exceeds 0.9 (the regular sweep
    is the frequency domain's to 0.4 %, checked above; three regular runs are checked directly
    too). The same record as a non-periodic sea, Welch with Hann windows of 675 s over 2,700 s,
    came to 3.9-5.7 % of the peak depending on the seed: leakage at the sharp coupled peaks."""
    from hybrid.timedomain.runs import run_irregular

    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.37, model="linear", roll_damping_ratio=0.10, db=db)
    r = run_irregular(setup, hs=2.0, spectrum="white", band=(0.2, 1.2), duration=300.0 + 4 * 409.6, seed=4,
                      period=409.6)
    sel = (r.omega > 0.3) & (r.omega < 1.2)
    w = r.omega[sel]
    fd = frequency_domain(setup, w)
    for i in BEAM:
        good = r.coherence[sel, i] > 0.9
        assert good.sum() > 0.8 * good.size
        err = np.abs(r.rao[sel, i] - fd[:, i])[good].max() / np.abs(fd[:, i]).max()
        assert err < 0.05, (i, err)
    for wr in (0.45, 0.6, 0.8):
        reg = run_regular(setup, wr).rao[3]
        est = np.interp(wr, w, r.rao[sel, 3].real) + 1j * np.interp(wr, w, r.rao[sel, 3].imag)
        assert abs(est - reg) < 0.05 * np.abs(fd[:, 3]).max()


def test_a_run_started_on_the_frequency_domain_solution_is_periodic_at_once(coarse_fpso):
    """Linear tanks at 18 %, 0.4 and 0.57 rad/s (the coupled peaks): started on the frequency-domain
    solution (ship motion, radiation memory of its past, tank modes) the first 5-period window is
    the frequency domain's within 0.5 % of the roll peak and the run settles in its first check
    (two windows); from rest the first window after the ramp is off by more than 2 % (measured
    4.7 and 16 %; the warm start 0.07 and 0.06 %)."""
    from hybrid.analysis.rao import harmonic_fit

    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.18, model="linear", roll_damping_ratio=0.10, db=db)
    peak = np.abs(frequency_domain(setup, np.linspace(0.3, 0.8, 51))[:, 3]).max()
    for w in (0.4, 0.57):
        T = 2 * np.pi / w
        fd = frequency_domain(setup, [w])[0]
        warm = run_regular(setup, w, start="periodic")
        assert warm.settled and warm.duration == pytest.approx(10 * T, abs=0.2)
        h = warm.history
        first = h["time"] <= 5 * T + 1e-9
        x_first = np.array([harmonic_fit(h["time"][first], h["x"][first, i], w) for i in range(6)])
        assert abs(x_first[3] - fd[3]) < 0.005 * peak, (w, abs(x_first[3] - fd[3]) / peak)
        cold = run_regular(setup, w)
        h = cold.history
        ramp = case.simulation.ramp_periods * T
        first = (h["time"] > ramp) & (h["time"] <= ramp + 5 * T + 1e-9)
        assert abs(harmonic_fit(h["time"][first], h["x"][first, 3], w) - fd[3]) > 0.02 * peak
        assert abs(warm.rao[3] - cold.rao[3]) < 0.005 * peak


def test_vof_sections_started_on_the_frequency_domain_solution(coarse_fpso):
    """VOF sections (24 x 17) at 37 %, 0.1 m beam waves, started on the frequency-domain solution
    (the ship's motion with undamped linear tanks; each section's surface and flow the linear
    modes' at t = 0): the first 5-period window's roll is that solution's within 3 % of its peak
    at 0.4 and 0.9 rad/s (measured 1.2 and 0.2 %), and the sections' walls start off level."""
    from hybrid.analysis.rao import harmonic_fit

    case, db = coarse_fpso
    lin = Setup.build(case, fill=0.37, model="linear", roll_damping_ratio=0.10, tank_damping_ratio=0.0, db=db)
    peak = np.abs(frequency_domain(lin, np.linspace(0.3, 0.8, 51))[:, 3]).max()
    vof = Setup.build(case, fill=0.37, model="vof", roll_damping_ratio=0.10, db=db, vof_cells=(24, 17))
    for w in (0.4, 0.9):
        T = 2 * np.pi / w
        r = run_regular(vof, w, amplitude=0.1, start="periodic", max_duration=10 * T)
        h = r.history
        assert np.any(np.abs(h["probes"][0]) > 1e-4)              # the surface is not level at t = 0
        first = h["time"] <= 5 * T + 1e-9
        roll = harmonic_fit(h["time"][first], h["x"][first, 3], w) / 0.1
        fd = frequency_domain(lin, [w])[0][3]
        assert abs(roll - fd) < 0.03 * peak, (w, abs(roll - fd) / peak)


def test_the_sections_advanced_side_by_side_give_the_same_run_to_the_bit(coarse_fpso, monkeypatch):
    """Two VOF sections (24 x 17, 18 %) advanced on two threads (hybrid.timedomain.coupled.TANK_THREADS)
    and one after the other: the same motions, loads and probes, bit for bit (the sections share
    nothing over a coupling step)."""
    from hybrid.timedomain import coupled

    case, db = coarse_fpso
    vof = Setup.build(case, fill=0.18, model="vof", db=db, vof_cells=(24, 17))
    runs = {}
    for threads in (1, 2):
        monkeypatch.setattr(coupled, "TANK_THREADS", threads)
        r = run_regular(vof, 0.6, start="periodic", max_duration=30.0)
        runs[threads] = r.history
    assert len(vof.tanks()) == 2
    for key in ("x", "tank_load", "probes", "pressure", "pressure_max"):
        assert np.array_equal(runs[1][key], runs[2][key]), key
