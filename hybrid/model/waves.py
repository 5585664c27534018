"""Incident waves and their excitation forces on the ship, in time.

The wave elevation is given at the origin of ship axes (where the BEM excitation phases are
referred): eta(t) = Re(A exp(i w t)) for a regular wave, a sum of such for an irregular sea.
Forces start from zero through a smooth ramp so that the run does not begin with an impulse.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybrid.hydro.coefficients import excitation
from hybrid.input.limits import check


def ramp(t, duration):
    """0 -> 1 over duration with zero slope at both ends."""
    if duration <= 0:
        return 1.0
    s = min(max(t / duration, 0.0), 1.0)
    return 0.5 * (1.0 - math.cos(math.pi * s))


@dataclass
class RegularWave:
    amplitude: float          # m
    omega: float              # rad/s
    heading_deg: float        # direction the waves travel to: 90 beam, 180 head
    ramp_time: float          # s

    def __post_init__(self):
        check("wave amplitude", self.amplitude, "amplitude")
        check("wave omega", self.omega, "omega")
        check("wave heading_deg", self.heading_deg, "heading_deg")

    def bind(self, db):
        self._f = self.amplitude * excitation(db, self.omega, self.heading_deg)[0]
        return self

    def elevation(self, t):
        return ramp(t, self.ramp_time) * self.amplitude * math.cos(self.omega * t)

    def force(self, t):
        return ramp(t, self.ramp_time) * np.real(self._f * np.exp(1j * self.omega * t))


def harmonics(period, band):
    """The frequencies (rad/s) of a periodic sea: the multiples of 2 pi / period inside band."""
    dw = 2 * math.pi / period
    return dw * np.arange(math.ceil(band[0] / dw), math.floor(band[1] / dw) + 1)


def jonswap(omega, hs, tp, peak_enhancement=3.3):
    """JONSWAP spectral density S(w) (m^2 s/rad) for significant height hs (m) and peak period tp (s),
    normalised so that 4 sqrt(m0) = hs over the whole frequency axis."""
    w = np.asarray(omega, float)
    wp = 2.0 * np.pi / tp
    sigma = np.where(w <= wp, 0.07, 0.09)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        pm = np.where(w > 0, w**-5.0 * np.exp(-1.25 * (wp / np.maximum(w, 1e-12)) ** 4), 0.0)
        peak = peak_enhancement ** np.exp(-((w - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    s = pm * peak
    wf = np.linspace(0.05 * wp, 20 * wp, 40001)        # normalisation on a fine grid
    sf = wf**-5.0 * np.exp(-1.25 * (wp / wf) ** 4) * peak_enhancement ** np.exp(
        -((wf - wp) ** 2) / (2.0 * np.where(wf <= wp, 0.07, 0.09) ** 2 * wp**2))
    m0 = np.trapezoid(sf, wf)
    return s * (hs**2 / 16.0) / m0


@dataclass
class IrregularWave:
    """Long-crested sea by superposition of n components with random phases (seeded, so a run is
    reproducible), frequencies spread inside the database range (or `band`) with a random offset
    within each bin so the record does not repeat within 2 pi / (bin width) seconds.
    spectrum "jonswap" (hs, tp, peak_enhancement: the peak factor gamma) or "white": a flat spectrum over `band` (rad/s) with
    significant height hs, for a one-run RAO that is equally well determined at every frequency."""
    hs: float
    tp: float
    peak_enhancement: float
    heading_deg: float
    seed: int = 1
    components: int = 200
    ramp_time: float = 0.0
    spectrum: str = "jonswap"
    band: tuple | None = None
    period: float | None = None      # s: components on the harmonics of this period (a periodic
                                     # random-phase multisine, for leakage-free one-run RAOs)
    density: object = None           # S(w) (m^2 s/rad), a callable in place of the named spectrum
                                     # (hybrid.model.seastate.SeaState.density); seed may then be a SeedSequence

    def bind(self, db):
        rng = np.random.default_rng(self.seed)
        lo, hi = self.band or (db.omega[0], db.omega[-1])
        if not (db.omega[0] <= lo < hi <= db.omega[-1]):
            raise ValueError(f"wave band {lo}-{hi} rad/s must lie inside the database's "
                             f"{db.omega[0]:.3g}-{db.omega[-1]:.3g} rad/s")
        if self.period:
            dw = 2 * np.pi / self.period
            self.omegas = harmonics(self.period, (lo, hi))
            rng.uniform(size=self.omegas.size)            # keep the phase draw independent of the grid
        else:
            edges = np.linspace(lo, hi, self.components + 1)
            dw = edges[1] - edges[0]
            self.omegas = edges[:-1] + dw * rng.uniform(0.05, 0.95, self.components)
        n = self.omegas.size
        if self.density is not None:
            s = np.asarray(self.density(self.omegas), float)
        elif self.spectrum == "white":
            s = np.full(n, self.hs**2 / 16.0 / (hi - lo))
        elif self.spectrum == "jonswap":
            s = jonswap(self.omegas, self.hs, self.tp, self.peak_enhancement)
        else:
            raise ValueError(f"spectrum must be 'jonswap' or 'white', got {self.spectrum!r}")
        self.amplitudes = np.sqrt(2.0 * s * dw)
        self.phases = rng.uniform(0.0, 2.0 * np.pi, n)
        self._c = self.amplitudes * np.exp(1j * self.phases)
        self._f = self._c[:, None] * excitation(db, self.omegas, self.heading_deg)
        return self

    def elevation(self, t):
        return ramp(t, self.ramp_time) * float(np.real(np.sum(self._c * np.exp(1j * self.omegas * t))))

    def force(self, t):
        return ramp(t, self.ramp_time) * np.real(np.exp(1j * self.omegas * t) @ self._f)


@dataclass
class ComponentWave:
    """A long-crested wave given by its components: eta(t) = sum Re(c_k exp(i w_k t)), c_k complex
    amplitudes (m) at omegas (rad/s); a design wave (hybrid.timedomain.design_wave) is one."""
    omegas: np.ndarray
    amplitudes: np.ndarray            # complex, m
    heading_deg: float
    ramp_time: float = 0.0

    def bind(self, db):
        self._c = np.asarray(self.amplitudes, complex)
        self._f = self._c[:, None] * excitation(db, self.omegas, self.heading_deg)
        return self

    elevation = IrregularWave.elevation
    force = IrregularWave.force
