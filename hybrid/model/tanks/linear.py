"""Linear potential-theory sloshing of a rectangular tank, as extra degrees of freedom of the ship.

Each tank plane (transverse: sway and roll drive the modes across the breadth; longitudinal:
surge and pitch drive them along the length) is the exact linear solution of a rectangle L x h
(vof2d.linear.odd_modes): free-surface modes a_n (odd n, the elevation at the wall x = -L/2 is
sum a_n) in generalised coordinates with the plane's rigid motion q_s = (X_C, phi), C the point
of the tank's centre line at the height of the ship's reference point. Per metre of plane times
the out-of-plane length w, with S_n = (L/2) x_n = -2 / k_n^2:

    c_x,n = rho w S_n,   c_phi,n = rho w (L/2) psi_n,   mu_n = rho w (L/2) g / w_n^2,
    kappa_n = rho w (L/2) g,   dI = rho w (I_Psi - I_rigid)   (the liquid's rotational inertia that
                                                            potential flow does not carry)
    mode n:   mu_n a_n'' + 2 zeta_n w_n mu_n a_n' + kappa_n a_n = -[c_x,n (X_C'' + g phi) + c_phi,n phi'']
    loads:    F = -sum c_x,n a_n'',   M = -dI phi'' - sum (c_phi,n a_n'' + g c_x,n a_n)

These are the symmetric mass and stiffness matrices of the liquid's kinetic and potential
energy in excess of the frozen liquid that the ship already carries. Eliminating the modes at
one frequency gives the 6x6 tank matrix T(w) of the frequency domain (load on the ship -T x,
as seed 001 eq. 14 moves it to the ship's reference point); integrating them with the ship's
motion gives the time-domain loads. The same numbers give the Graham-Rodriguez equivalent
masses m_n = rho w S_n^2 / ((L/2) g / w_n^2) and their heights above the tank bottom
h_n = h - (2 / k_n) tanh(k_n h / 2) (seed 000 eqs 4-5, whose eq. 4 prints pi^2 for pi^3).

Heave does not excite linear sloshing (the liquid heaves as a rigid body); yaw's odd-odd modes
are left out (yaw only enters through the tank's lever arm on the sway force).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from vof2d.linear import odd_modes, stokes_joukowski_inertia

from . import TankBase


@dataclass
class SloshPlane:
    """One plane of a tank: breadth L in the sloshing direction, fill depth h, out-of-plane length w."""
    breadth: float
    depth: float
    width: float
    centre_height: float                 # m, height of the ship's reference point above the tank bottom
    rho: float = 1000.0
    g: float = 9.81
    modes: int = 10
    damping_ratio: float = 0.05

    def __post_init__(self):
        L, h, w, rho = self.breadth, self.depth, self.width, self.rho
        md = odd_modes(L, h, self.centre_height, g=self.g, modes=self.modes)
        self.k, self.omega_n = md.k, np.sqrt(md.omega2)
        s = 0.5 * L * md.x
        self.c_x = rho * w * s
        self.c_phi = rho * w * 0.5 * L * md.psi
        self.mu = rho * w * 0.5 * L * self.g / md.omega2
        self.kappa = np.full_like(self.mu, rho * w * 0.5 * L * self.g)
        self.zeta = np.broadcast_to(np.asarray(self.damping_ratio, float), self.mu.shape).copy()
        # I_Psi - I_rigid does not depend on the rotation centre (both shift by A d^2)
        i_psi = stokes_joukowski_inertia(L, h, 0.5 * h)
        self.delta_inertia = rho * w * (i_psi - L * h * (L**2 + h**2) / 12.0)

    # --------------------------------------------------------------- matrices
    def matrices(self):
        """(M, C, K) over q = (X_C, phi, a_1 .. a_N), symmetric; the load on the plane's rigid
        motion is -(M q'' + C q' + K q) restricted to its first two rows."""
        n = self.mu.size
        M = np.zeros((n + 2, n + 2))
        K = np.zeros_like(M)
        C = np.zeros_like(M)
        M[1, 1] = self.delta_inertia
        M[0, 2:] = M[2:, 0] = self.c_x
        M[1, 2:] = M[2:, 1] = self.c_phi
        M[2:, 2:] = np.diag(self.mu)
        K[1, 2:] = K[2:, 1] = self.g * self.c_x
        K[2:, 2:] = np.diag(self.kappa)
        C[2:, 2:] = np.diag(2.0 * self.zeta * self.omega_n * self.mu)
        return M, C, K

    def rigid_matrix(self, omega):
        """2x2 complex matrix T(w) on (X_C, phi) with the modes eliminated: load = -T q_s."""
        M, C, K = self.matrices()
        Z = K + 1j * omega * C - omega**2 * M
        zss, zsa, zas, zaa = Z[:2, :2], Z[:2, 2:], Z[2:, :2], Z[2:, 2:]
        return zss - zsa @ np.linalg.solve(zaa, zas)

    def modal_response(self, omega, q):
        """Complex mode amplitudes a_n in steady harmonic motion q = (X_C, phi) of the plane."""
        M, C, K = self.matrices()
        Z = K + 1j * omega * C - omega**2 * M
        return -np.linalg.solve(Z[2:, 2:], Z[2:, :2] @ np.asarray(q, complex))

    @property
    def equivalent_masses(self):
        """Graham-Rodriguez sloshing masses m_n (kg) and their heights above the bottom (m)."""
        m_n = self.c_x**2 / self.mu
        h_n = self.depth - (2.0 / self.k) * np.tanh(0.5 * self.k * self.depth)
        return m_n, h_n

    @property
    def free_surface_moment(self):
        """Static moment per unit heel of the modes: g^2 sum c_x,n^2 / kappa_n = rho g w L^3 / 12
        when all modes are kept (N m/rad)."""
        return float(np.sum((self.g * self.c_x) ** 2 / self.kappa))


class ModalIntegrator:
    """The modes of one plane advanced exactly over a step with the forcing linear in time."""

    def __init__(self, plane: SloshPlane, dt):
        self.plane, self.dt = plane, float(dt)
        n = plane.mu.size
        self.a = np.zeros(n)
        self.adot = np.zeros(n)
        w, z = plane.omega_n, plane.zeta
        # per mode: [a, a', f0, f1] with f the modal force per unit modal mass, linear over the step
        self._phi = np.zeros((n, 2, 2))
        self._gam = np.zeros((n, 2, 2))
        for i in range(n):
            # [a, a', r, c]: a'' = -w^2 a - 2 zeta w a' + r, r' = c / dt. From (r, c) = (1, 0) the
            # forcing stays 1, from (0, 1) it is the ramp t / dt (Van Loan's augmented exponential)
            A = np.zeros((4, 4))
            A[0, 1] = 1.0
            A[1, 0], A[1, 1], A[1, 2] = -w[i] ** 2, -2.0 * z[i] * w[i], 1.0
            A[2, 3] = 1.0 / self.dt
            E = expm(A * self.dt)
            self._phi[i] = E[:2, :2]
            self._gam[i, :, 0] = E[:2, 2]
            self._gam[i, :, 1] = E[:2, 3]

    def modal_force(self, xc_ddot, phi, phi_ddot):
        p = self.plane
        return -(p.c_x * (xc_ddot + p.g * phi) + p.c_phi * phi_ddot) / p.mu

    def step(self, f0, f1):
        """Advance a, a' over dt with the modal force going linearly from f0 to f1 (per unit mu)."""
        s = np.stack([self.a, self.adot], axis=1)
        new = (np.einsum("nij,nj->ni", self._phi, s) + self._gam[:, :, 0] * f0[:, None]
               + self._gam[:, :, 1] * (f1 - f0)[:, None])
        self.a, self.adot = new[:, 0].copy(), new[:, 1].copy()

    def loads(self, f, phi_ddot):
        """(F, M) on the plane's rigid motion at the instant where the modal force is f."""
        p = self.plane
        addot = f - 2.0 * p.zeta * p.omega_n * self.adot - p.omega_n**2 * self.a
        force = -np.dot(p.c_x, addot)
        moment = -p.delta_inertia * phi_ddot - np.dot(p.c_phi, addot) - p.g * np.dot(p.c_x, self.a)
        return force, moment


class LinearTank(TankBase):
    """A box tank's linear sloshing on the ship: a transverse and a longitudinal SloshPlane."""
    kind = "linear"

    def __init__(self, geometry, *, g=9.81, modes=10, damping_ratio=0.05):
        if not 0 <= damping_ratio < 1:
            raise ValueError(f"tank damping ratio must be in [0, 1), got {damping_ratio}")
        if modes < 1:
            raise ValueError(f"modes must be >= 1, got {modes}")
        self.geometry = geometry
        s, h, yc = geometry.spec, geometry.depth, geometry.reference_height
        common = dict(depth=h, centre_height=yc, rho=s.liquid_density, g=g, modes=modes, damping_ratio=damping_ratio)
        self.planes = []
        for plane in ("transverse", "longitudinal"):
            breadth, width, _ = geometry.plane_size(plane)
            self.planes.append((SloshPlane(breadth=breadth, width=width, **common),
                                geometry.plane_map(plane)[[0, 2]]))
        self._integrators = None
        self._start = None            # per plane (a, a') at t = 0, from start_periodic

    def start_periodic(self, omega, x):
        """Start the modes at t = 0 on their steady response to the ship's harmonic motion x (6,)
        complex (exp(+i w t))."""
        if self._integrators is not None:
            raise RuntimeError("start_periodic() comes before the first advance()")
        self._start = []
        for p, J in self.planes:
            a = p.modal_response(omega, J @ np.asarray(x, complex))
            self._start.append((a.real.copy(), (1j * omega * a).real))

    @property
    def natural_frequencies(self):
        """(transverse, longitudinal) first-mode frequencies, rad/s."""
        return tuple(float(p.omega_n[0]) for p, _ in self.planes)

    def frequency_matrix(self, omega):
        return sum(J.T @ p.rigid_matrix(omega) @ J for p, J in self.planes)

    def _plane_motion(self, J, s):
        q, qdd = J @ s.x, J @ s.a
        return qdd[0], q[1], qdd[1]

    def advance(self, dt, s0, s1):
        if self._integrators is None or self._integrators[0].dt != dt:
            self._integrators = [ModalIntegrator(p, dt) for p, _ in self.planes]
            for integ, (a, a_dot) in zip(self._integrators, self._start or ()):
                integ.a, integ.adot = a.copy(), a_dot.copy()
        load = np.zeros(6)
        for (p, J), integ in zip(self.planes, self._integrators):
            f0 = integ.modal_force(*self._plane_motion(J, s0))
            xdd1, phi1, phidd1 = self._plane_motion(J, s1)
            f1 = integ.modal_force(xdd1, phi1, phidd1)
            integ.step(f0, f1)
            load += J.T @ np.array(integ.loads(f1, phidd1))
        return load

    def probes(self):
        """Elevation (m) at the port wall (transverse modes) and the aft wall (longitudinal modes),
        relative to the tank; zero before the first step."""
        if self._integrators is None:
            return {"eta_port_m": 0.0, "eta_aft_m": 0.0}
        t, lg = self._integrators
        # the transverse plane's x is ship y: its wall x = -L/2 is starboard; port is the other wall,
        # where odd modes have the opposite sign
        return {"eta_port_m": -float(np.sum(t.a)), "eta_aft_m": float(np.sum(lg.a))}


def sloshing_summary(case, fills):
    """Per filling: (fill, the distinct first transverse natural frequencies, each tank's first
    longitudinal one (rad/s), the free-surface GM loss (m): sum rho_l l b^3 / 12 over rho V)."""
    from . import TankGeometry

    out = []
    for f in fills:
        tanks = [LinearTank(TankGeometry(s, f, case.hull.draught, tuple(case.reference_point)), g=case.g)
                 for s in case.tanks]
        trans = sorted({round(tk.natural_frequencies[0], 4) for tk in tanks})
        loss = sum(s.liquid_density * s.length * s.breadth**3 / 12 for s in case.tanks) / (
            case.rho * case.hull.displacement)
        out.append((f, trans, [tk.natural_frequencies[1] for tk in tanks], loss))
    return out
