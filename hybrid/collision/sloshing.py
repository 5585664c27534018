"""Graham-Rodriguez sloshing masses and springs of a rectangular tank along one direction.

Seed 000 eqs (4)-(6), for mode n = 1, 2, 3 (the odd standing waves 2n - 1 of the tank):

    m_n = m_T 8 l_T / (pi^3 (2n-1)^3 h_w) tanh((2n-1) pi h_w / l_T)
    k_n = w_n^2 m_n,   w_n^2 = g (2n-1) pi / l_T tanh((2n-1) pi h_w / l_T)
    c_n = 2 zeta w_n m_n,   zeta = delta / sqrt(4 pi^2 + delta^2)

Eq. (4) as printed has pi^2; pi^3 is what makes k_n = w_n^2 m_n agree with eq. (5) and the
masses add up to m_T in a shallow tank (and it is what the exact potential-flow modes of
hybrid.model.tanks.linear.SloshPlane give). Eq. (6) prints c_n = w_n delta / pi, which lacks m_n
(it is 2 zeta w_n m_n for small delta).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vof2d.linear import damping_ratio


@dataclass(frozen=True)
class SloshModes:
    mass: np.ndarray               # kg, m_n
    stiffness: np.ndarray          # N/m, k_n
    damping: np.ndarray            # N s/m, c_n
    omega: np.ndarray              # rad/s, w_n

    @property
    def periods(self):
        return 2.0 * np.pi / self.omega


def graham_rodriguez(water_mass, length, depth, *, modes=3, log_decrement=0.0, g=9.81) -> SloshModes:
    if not (water_mass > 0 and length > 0 and depth > 0):
        raise ValueError(f"tank water mass, length and depth must be > 0 (got {water_mass} kg, {length} m, {depth} m)")
    j = 2 * np.arange(1, modes + 1) - 1.0
    th = np.tanh(j * np.pi * depth / length)
    m = water_mass * 8.0 * length / (np.pi**3 * j**3 * depth) * th
    w = np.sqrt(g * j * np.pi / length * th)
    return SloshModes(m, w**2 * m, 2.0 * damping_ratio(log_decrement) * w * m, w)
