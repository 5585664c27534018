"""The linear tank model against independent linear theory: Graham-Rodriguez masses (seed 000),
the free-surface term, vof2d.linear's sway force and roll moment, seed 002's Table I."""
from pathlib import Path

import numpy as np
import pytest

from hybrid.input.case import TankSpec, load_case
from hybrid.model.ship import ShipState
from hybrid.model.tanks import TankGeometry, build_tanks
from hybrid.model.tanks.linear import LinearTank, SloshPlane
from vof2d.linear import roll_moment, sway_response

ROOT = Path(__file__).parents[1]
G = 9.81


def graham_rodriguez(m_t, l_t, h_w, n):
    """Seed 000 eqs (4)-(5), with pi^3 in eq. (4): the pi^2 printed there makes k_n != w_n^2 m_n."""
    j = 2 * n - 1
    m = m_t * 8 * l_t / (np.pi**3 * j**3 * h_w) * np.tanh(j * np.pi * h_w / l_t)
    k = m_t * 8 * G / (np.pi**2 * j**2 * h_w) * np.tanh(j * np.pi * h_w / l_t) ** 2
    return m, k


@pytest.mark.parametrize("h_over_l", [0.08, 0.13, 0.35, 1.0])
def test_equivalent_masses_are_graham_rodriguez(h_over_l):
    L, w, rho = 0.6, 0.5, 1000.0
    h = h_over_l * L
    p = SloshPlane(breadth=L, depth=h, width=w, centre_height=0.0, rho=rho, modes=3)
    m_n, _ = p.equivalent_masses
    m_ref, k_ref = graham_rodriguez(rho * L * h * w, L, h, np.arange(1, 4))
    np.testing.assert_allclose(m_n, m_ref, rtol=1e-12)
    np.testing.assert_allclose(p.omega_n**2 * m_n, k_ref, rtol=1e-12)


def test_sloshing_masses_add_up_to_the_liquid_in_shallow_tanks():
    """h/l -> 0: all the liquid sloshes (sum 8 / (pi^2 j^2) over odd j = 1)."""
    p = SloshPlane(breadth=1.0, depth=1e-4, width=1.0, centre_height=0.0, modes=400)
    m_n, _ = p.equivalent_masses
    assert abs(m_n.sum() / (1000.0 * 1e-4) - 1.0) < 2e-3


def test_free_surface_term_is_rho_g_l_b3_over_12():
    L, h, w, rho = 46.92, 0.37 * 32.23, 49.68, 1000.0
    p = SloshPlane(breadth=L, depth=h, width=w, centre_height=3.0, rho=rho, modes=200)
    exact = rho * G * w * L**3 / 12.0
    assert abs(p.free_surface_moment / exact - 1.0) < 1e-6
    # the zero-frequency tank matrix: heel moment -T phi = +rho g i_t phi (destabilising), no sway force
    T0 = p.rigid_matrix(1e-9)
    assert abs(-T0[1, 1].real / exact - 1.0) < 1e-6
    assert abs(T0[0, 0]) < 1e-9 * exact / L**2


def test_fpso_free_surface_gm_loss_is_4_06_m():
    case = load_case(ROOT / "cases" / "fpso.toml")
    for fill in case.fillings:
        tanks = build_tanks(case, fill, "linear", modes=200)
        t44 = sum(tk.frequency_matrix(1e-9)[3, 3].real for tk in tanks)
        loss = -t44 / (case.rho * G * case.hull.displacement)
        assert abs(loss - 4.06) < 0.005, loss


@pytest.mark.parametrize("ratio", [0.6, 1.5])
def test_sway_force_matches_modal_solution(ratio):
    """The generalised-coordinate plane against vof2d.linear's modal sway force (Faltinsen &
    Timokha): excess over the frozen liquid = total - (-m x'')."""
    L, h, rho = 1.0, 0.35, 1000.0
    p = SloshPlane(breadth=L, depth=h, width=1.0, centre_height=0.0, rho=rho, modes=60, damping_ratio=0.0)
    w = ratio * p.omega_n[0]
    A = 0.002
    ref = sway_response(L, h, A, w, rho=rho, g=G, modes=60)["force"]
    X = -1j * A                                     # A sin(wt)
    excess_ref = ref - (-rho * L * h * (-(w**2)) * X)
    excess = -(p.rigid_matrix(w) @ np.array([X, 0.0]))[0]
    assert abs(excess / excess_ref - 1.0) < 1e-9


@pytest.mark.parametrize("ratio", [0.6, 1.5])
@pytest.mark.parametrize("yc", [0.0, 0.2, 0.9])
def test_roll_moment_matches_angular_momentum_balance(ratio, yc):
    """The plane's heel moment against vof2d.linear.roll_moment (Stokes-Joukowski inertia and the
    angular-momentum balance), less the frozen liquid's moment (rigid inertia, tilted weight)."""
    L, h, H, rho = 1.0, 0.35, 0.7, 1000.0
    p = SloshPlane(breadth=L, depth=h, width=1.0, centre_height=yc, rho=rho, modes=60, damping_ratio=0.0)
    w = ratio * p.omega_n[0]
    A = 0.004
    ref = roll_moment(L, h, H, A, w, yc, rho=rho, rho_gas=0.0, g=G, modes=60)["moment"]
    phi = -1j * A
    i_rigid = rho * (L * h * (L**2 + h**2) / 12 + L * h * (h / 2 - yc) ** 2)
    frozen = -i_rigid * (-(w**2)) * phi - G * rho * (-phi * L * h * (h / 2 - yc))
    excess = -(p.rigid_matrix(w) @ np.array([0.0, phi]))[1]
    assert abs(excess / (ref - frozen) - 1.0) < 2e-4


def test_time_domain_modes_reproduce_the_frequency_matrix():
    """The exact modal integrator driven by harmonic sway and roll gives -T(w) x at steady state."""
    spec = TankSpec("t", 50.0, 46.92, 32.23, (-50.0, 0.0), 3.3)
    geo = TankGeometry(spec, 0.37, 13.0, (0.0, 0.0, -0.15))
    tank = LinearTank(geo, g=G, modes=10, damping_ratio=0.05)
    w, dt = 0.55, 0.05
    X = np.zeros(6, complex)
    X[1], X[3] = 0.3, 0.01j
    expected = -tank.frequency_matrix(w) @ X

    def state(t):
        e = np.exp(1j * w * t)
        return ShipState(t, np.real(X * e), np.real(1j * w * X * e), np.real(-(w**2) * X * e))

    n = int(400 / dt)
    loads = np.zeros((n, 6))
    for k in range(n):
        loads[k] = tank.advance(dt, state(k * dt), state((k + 1) * dt))
    t = (np.arange(n) + 1) * dt
    sel = t > t[-1] - 5 * 2 * np.pi / w
    fit = np.linalg.lstsq(np.c_[np.cos(w * t[sel]), np.sin(w * t[sel])], loads[sel], rcond=None)[0]
    got = fit[0] - 1j * fit[1]
    for i in (1, 3, 5):
        assert abs(got[i] - expected[i]) < 2e-3 * abs(expected[i]), (i, got[i], expected[i])


def test_table_one_of_seed_002():
    """Transverse and longitudinal first-mode frequencies at 18/37/56 % (seed 002 Table I,
    printed to two decimals; front = fore tank 56.62 m, rear = aft tank 49.68 m)."""
    case = load_case(ROOT / "cases" / "fpso.toml")
    table = {0.18: (0.49, 0.41, 0.47), 0.37: (0.66, 0.56, 0.63), 0.56: (0.74, 0.64, 0.71)}
    for fill, (trans, front, rear) in table.items():
        aft, fore = build_tanks(case, fill, "linear")
        assert round(aft.natural_frequencies[0], 2) == trans == round(fore.natural_frequencies[0], 2)
        assert round(fore.natural_frequencies[1], 2) == front
        assert round(aft.natural_frequencies[1], 2) == rear
