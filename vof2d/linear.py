"""Linear potential-flow sloshing of a rectangular tank under forced sway and roll (the checks of vof2d).

Tank breadth L, depth h, sway x_T(t) of the tank. With xi = x + L/2 and odd modes n only,
eta = sum a_n cos(k_n xi), k_n = n pi / L, w_n^2 = g k_n tanh(k_n h), and

    a_n'' + w_n^2 a_n = (w_n^2 / g) (4 / (L k_n^2)) x_T''

(Faltinsen & Timokha, Sloshing, 2009, ch. 5). The force of the fluid on the tank along x is

    F = -m x_T'' - 2 rho sum (g a_n - (4 / (L k_n^2)) x_T'') tanh(k_n h) / k_n.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np


@dataclass(frozen=True)
class OddModes:
    """The antisymmetric sloshing modes of a rectangle L x h that sway and roll excite.

    k_n = n pi / L for odd n, w_n^2 = g k_n tanh(k_n h); x_n = -4 / (L k_n^2) is the projection
    of the abscissa x on cos(k_n xi) (xi = x + L/2), so (L/2) x_n = int x cos(k_n xi) dx; psi_n the
    projection of the Stokes-Joukowski potential for rotation about the point (0, y_C) at the
    surface. The ship's linear tank model (hybrid.model.tanks.linear) is built on these too."""
    n: np.ndarray
    k: np.ndarray
    omega2: np.ndarray
    x: np.ndarray
    psi: np.ndarray


def damping_ratio(log_decrement):
    """zeta of a linear oscillator whose successive peaks fall by exp(-delta):
    delta = 2 pi zeta / sqrt(1 - zeta^2), so zeta = delta / sqrt(4 pi^2 + delta^2)."""
    d = float(log_decrement)
    return d / np.sqrt(4.0 * np.pi**2 + d**2)


def odd_modes(breadth, depth, centre_height=0.0, *, g=9.81, modes=60):
    L, h = breadth, depth
    n = np.arange(1, 2 * modes, 2)
    k = n * np.pi / L
    xn = -4.0 / (L * k**2)
    psin = xn * (-(h - centre_height) + (2.0 / k) * np.tanh(0.5 * k * h))
    return OddModes(n, k, g * k * np.tanh(k * h), xn, psin)


def forced_modes(md: OddModes, omega, x_ddot, phi, *, g=9.81, damping_ratio=0.0):
    """Complex amplitudes a_n (exp(+i w t)) of the odd modes in steady harmonic motion of the tank:
    x_ddot the horizontal acceleration of the point (0, y_C) and phi the heel about it (complex
    amplitudes), a modal damping ratio zeta:

        a_n'' + 2 zeta w_n a_n' + w_n^2 a_n = -(w_n^2 / g) [x_n (x_C'' + g phi) + psi_n phi'']."""
    wn2 = md.omega2
    forcing = -(wn2 / g) * (md.x * (x_ddot + g * phi) - omega**2 * md.psi * phi)
    return forcing / (wn2 - omega**2 + 2j * damping_ratio * np.sqrt(wn2) * omega)


def _cosh_ratio(k, y, h):
    """cosh(k y) / cosh(k h), written with non-positive exponents only (k h is large for high modes)."""
    return (np.exp(k * (y - h)) + np.exp(-k * (y + h))) / (1.0 + np.exp(-2.0 * k * h))


def start_on_linear_response(tank, omega, x_ddot, phi, motion, *, centre_height=0.0, g=9.81, damping_ratio=0.0,
                             modes=60):
    """Start a vof2d.Tank, before its first advance(), at t = 0 on the steady linear response to the
    harmonic motion of its point (0, centre_height): x_ddot the horizontal acceleration of that
    point and phi the heel about it (complex amplitudes, exp(+i w t)), the modes damped by
    damping_ratio; motion: the tank's TankMotion at t = 0. The odd modes' surface and flow
    (forced_modes, relative_velocity) go in through tank.start_flow. Returns the modes' a_n."""
    md = odd_modes(tank.breadth, tank.fill_depth, centre_height, g=g, modes=modes)
    a = forced_modes(md, omega, x_ddot, phi, g=g, damping_ratio=damping_ratio)
    a0, a_dot = a.real, (1j * omega * a).real
    xi = lambda xs: np.asarray(xs, float)[..., None] + 0.5 * tank.breadth
    surface = lambda xs: np.sum(a0 * np.cos(md.k * xi(xs)), axis=-1)
    phi_dot = float((1j * omega * phi).real)
    velocity = lambda xs, ys: relative_velocity(md, tank.fill_depth, a_dot, phi_dot, xs, ys)
    tank.start_flow(surface, velocity, motion)
    return a


def relative_velocity(md: OddModes, depth, a_dot, phi_dot, x, y):
    """The liquid's velocity (u, v) relative to the tank at the points (x, y) (tank coordinates,
    broadcast) of the linear solution whose modes move at a_n' while the tank turns at phi_dot about
    (0, y_C): the modes' potentials R_n cos(k_n xi) cosh(k_n y) / cosh(k_n h), R_n = a_n' /
    (k_n tanh k_n h), whose vertical velocity at y = h is the surface's a_n' cos(k_n xi), plus the
    Stokes-Joukowski flow less the rigid turn, phi_dot (chi_x, chi_y - 2 x) with
    chi = sum (2 x_n / k_n) cos(k_n xi) (cosh k_n y - cosh k_n (h - y)) / sinh k_n h (zero normal
    velocity on the walls, the bottom and the mean surface). The series hold in 0 <= y <= h: above
    the mean surface y is taken as h."""
    h = depth
    xi = np.asarray(x, float)[..., None] + 0.5 * np.pi / md.k[0]      # x + L/2, as k_1 = pi / L
    yy = np.clip(np.asarray(y, float), 0.0, h)[..., None]
    k, xn = md.k, md.x
    sn, cs = np.sin(k * xi), np.cos(k * xi)
    # ratios of hyperbolic functions with non-positive exponents only
    e2h = np.exp(-2.0 * k * h)
    ch_y = _cosh_ratio(k, yy, h)                                                  # cosh(k y) / cosh(k h)
    sh_y = (np.exp(k * (yy - h)) - np.exp(-k * (yy + h))) / (1.0 + e2h)          # sinh(k y) / cosh(k h)
    r = np.asarray(a_dot, float) / np.tanh(k * h)                                 # R_n k_n
    u = -np.sum(r * sn * ch_y, axis=-1)
    v = np.sum(r * cs * sh_y, axis=-1)
    if phi_dot:
        d = 1.0 - e2h
        c_plus = (np.exp(k * (yy - h)) + np.exp(-k * (yy + h))) / d                # cosh(k y) / sinh(k h)
        c_minus = (np.exp(-k * yy) + np.exp(k * (yy - 2.0 * h))) / d               # cosh(k (h - y)) / sinh(k h)
        s_plus = (np.exp(k * (yy - h)) - np.exp(-k * (yy + h))) / d                # sinh(k y) / sinh(k h)
        s_minus = (np.exp(-k * yy) - np.exp(k * (yy - 2.0 * h))) / d               # sinh(k (h - y)) / sinh(k h)
        chi_x = -np.sum(2.0 * xn * sn * (c_plus - c_minus), axis=-1)
        chi_y = np.sum(2.0 * xn * cs * (s_plus + s_minus), axis=-1)
        u = u + phi_dot * chi_x
        v = v + phi_dot * (chi_y - 2.0 * np.asarray(x, float))
    return u, v


def sway_response(breadth, depth, amplitude, omega, *, rho=1000.0, g=9.81, modes=60, rigid_mass=None):
    """Steady response to the sway x_T = amplitude sin(omega t): complex amplitudes Z with
    signal(t) = Re(Z exp(i omega t)) of the elevation at the left wall (x = -L/2, m) and of the
    force of the fluid on the tank along x (N/m). rigid_mass: the fluid mass per metre
    (default rho L h). Returns {"eta_left": Z, "force": Z}."""
    L, h = breadth, depth
    md = odd_modes(L, h, g=g, modes=modes)
    k, xn = md.k, md.x
    # x_T = A sin(wt) = Re(-i A e^{iwt}); x_T'' = Re(i A w^2 e^{iwt})
    xdd = 1j * amplitude * omega**2
    a = forced_modes(md, omega, xdd, 0.0, g=g)
    m = rho * L * h if rigid_mass is None else rigid_mass
    force = -m * xdd - 2.0 * rho * np.sum((g * a + xn * xdd) * np.tanh(k * h) / k)
    return {"eta_left": complex(np.sum(a)), "force": complex(force)}


def sway_pressure(breadth, depth, amplitude, omega, x, y, *, rho=1000.0, g=9.81, modes=60):
    """Complex amplitude Z (signal = Re(Z exp(i omega t))) of the dynamic pressure (Pa) at the points
    (x, y) of the liquid (tank coordinates, broadcast) in the steady response to the sway
    x_T = amplitude sin(omega t): linearised Bernoulli in the tank frame,

        p = rho g (h - y) - rho x_T'' x - rho dphi/dt,
        phi = sum R_n cos(k_n xi) cosh(k_n y) / cosh(k_n h),  R_n k_n tanh(k_n h) = a_n',

    gauge zero at the mean free surface, less the hydrostatic rho g (h - y) (the modes' free-surface
    condition g a_n + R_n' + x_n x_T'' = 0 is then the projection of p = 0 at y = h + eta)."""
    L, h = breadth, depth
    md = odd_modes(L, h, g=g, modes=modes)
    xdd = 1j * amplitude * omega**2
    a = forced_modes(md, omega, xdd, 0.0, g=g)
    k = md.k
    xi = np.asarray(x, float)[..., None] + 0.5 * L
    yy = np.asarray(y, float)[..., None]
    ch_y = _cosh_ratio(k, yy, h)
    r_dot = -(omega**2) * a / (k * np.tanh(k * h))                                       # R_n'
    return -rho * xdd * np.asarray(x, float) - rho * np.sum(r_dot * np.cos(k * xi) * ch_y, axis=-1)


def roll_response(breadth, depth, amplitude, omega, centre_height, *, g=9.81, modes=60):
    """Steady response to the roll phi = amplitude sin(omega t) about the point (0, centre_height)
    of the tank (m above the bottom): complex amplitude Z of the free-surface elevation at the
    left wall relative to the tank, signal(t) = Re(Z exp(i omega t)), and the odd modes' complex
    amplitudes a_n ("modes").

    With the Stokes-Joukowski potential Psi of the rotating rectangle (dPsi/dn = (z x r).n on
    every boundary, the surface taken as a rigid lid), psi_n its projection on cos(k_n xi) at the
    surface, the odd modes obey

        a_n'' + w_n^2 a_n = -(w_n^2 / g) (g x_n phi + psi_n phi''),
        x_n = -4 / (L k_n^2),  psi_n = x_n [-(h - y_C) + (2 / k_n) tanh(k_n h / 2)];

    at omega -> 0 the surface stays level in space (eta = -phi x in the tank).
    """
    md = odd_modes(breadth, depth, centre_height, g=g, modes=modes)
    phi = -1j * amplitude                   # amplitude sin(wt) = Re(-i A e^{iwt})
    a = forced_modes(md, omega, 0.0, phi, g=g)
    return {"eta_left": complex(np.sum(a)), "modes": a}


@lru_cache(maxsize=256)
def stokes_joukowski_inertia(L, h, yc, modes=400, points=4001):
    """int |grad Psi|^2 dA over the liquid = boundary integral of Psi dPsi/dn (m^4): the moment of
    inertia per unit density of the liquid rotating about (0, y_C) under a rigid lid."""
    md = odd_modes(L, h, yc, modes=modes)
    k, xn = md.k, md.x

    def psi(x, y):
        # Psi = -x (y - y_C) + sum (2 x_n / k_n) cos(k_n xi) (cosh k_n y - cosh k_n (h - y)) / sinh k_n h,
        # written with non-positive exponents only
        xi = np.asarray(x) + L / 2
        ky = np.outer(y, k)
        kh = k * h
        den = 1.0 - np.exp(-2.0 * kh)
        shape = (np.exp(ky - kh) + np.exp(-ky - kh) - np.exp(-ky) - np.exp(ky - 2.0 * kh)) / den
        chi = np.cos(np.outer(xi, k)) * (2.0 * xn / k) * shape
        return -np.asarray(x) * (np.asarray(y) - yc) + chi.sum(axis=1)

    s = np.linspace(0.0, 1.0, points)
    w = np.full(points, 1.0 / (points - 1))
    w[[0, -1]] *= 0.5
    ys, xs = s * h, (s - 0.5) * L
    total = 0.0
    total += np.sum(w * psi(np.full(points, L / 2), ys) * (-(ys - yc))) * h      # right wall
    total += np.sum(w * psi(np.full(points, -L / 2), ys) * (ys - yc)) * h        # left wall
    total += np.sum(w * psi(xs, np.zeros(points)) * (-xs)) * L                   # bottom
    total += np.sum(w * psi(xs, np.full(points, h)) * xs) * L                    # surface (lid)
    return float(total)


def roll_moment(breadth, depth, height, amplitude, omega, centre_height, *, rho=1000.0, rho_gas=1.0,
                g=9.81, modes=60):
    """Complex amplitude of the moment of the fluid on the tank about the roll centre (N m/m) for
    phi = amplitude sin(omega t): the fluid's angular-momentum balance,

        M = -rho [I_Psi phi'' + (L/2) sum psi_n a_n''] - g [first moment of mass about C, in space],

    the first moment including the tilted rigid contents and the free-surface shift (L/2) sum x_n a_n
    (whose static part is the free-surface term rho g (L^3/12) phi). The gas counts in the
    weight only."""
    L, h, yc = breadth, depth, centre_height
    md = odd_modes(L, h, yc, g=g, modes=modes)
    xn, psin = md.x, md.psi
    a = roll_response(breadth, depth, amplitude, omega, centre_height, g=g, modes=modes)["modes"]
    phi = -1j * amplitude
    inertia = stokes_joukowski_inertia(L, h, yc)
    dyn = -rho * (-(omega**2) * inertia * phi + (L / 2) * np.sum(psin * (-(omega**2)) * a))
    first = (rho * (-phi * L * h * (h / 2 - yc)) + rho_gas * (-phi * L * ((height**2 - h**2) / 2 - yc * (height - h)))
             + (rho - rho_gas) * (L / 2) * np.sum(a * xn))
    return {"moment": complex(dyn - g * first), "inertia_psi": inertia}
