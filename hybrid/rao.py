"""RAOs: time domain (one regular-wave run per frequency, Fourier analysis) and frequency domain.

Time domain: a least-squares fit of c0 + c1 t + Re(X exp(i w t)) to each DOF over the last whole
periods (c1 takes the slow drift of the unrestrained surge, sway and yaw). The run goes on, a
few periods at a time, until the fit over the last window and over the window before agree
within 1 % for every DOF that responds, or the case's max_duration is reached (then reported).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from irf import DOFS

from . import frequency
from .case import Case
from .radiation import build_radiation_model
from .ship import Ship
from .simulate import CoupledRun, RunRecorder
from .tanks import build_tanks, ship_for_model
from .waves import RegularWave

ROTATIONS = (3, 4, 5)


def harmonic_fit(t, y, omega):
    """Complex amplitude X (exp(+i w t)) of y over t, with a constant and a linear trend removed.
    y may be (n,) or (n, k)."""
    t = np.asarray(t, float)
    tc = t - t.mean()
    basis = np.stack([np.ones_like(t), tc, np.cos(omega * t), np.sin(omega * t)], axis=1)
    coef, *_ = np.linalg.lstsq(basis, np.asarray(y, float), rcond=None)
    return coef[2] - 1j * coef[3]


def window_fits(t, x, omega, periods):
    """X over the last `periods` periods and over the `periods` before them."""
    T = 2 * math.pi / omega
    end = t[-1]
    last = t >= end - periods * T - 1e-9
    prev = (t >= end - 2 * periods * T - 1e-9) & (t < end - periods * T - 1e-9)
    return harmonic_fit(t[last], x[last], omega), harmonic_fit(t[prev], x[prev], omega)


def responding(X, tol=0.01):
    """DOFs whose amplitude is above tol of the largest of their kind (translations, rotations)."""
    a = np.abs(X)
    out = np.zeros(6, bool)
    for group in ((0, 1, 2), ROTATIONS):
        g = list(group)
        out[g] = a[g] > tol * max(a[g].max(), 1e-300)
    return out


def window_change(x_last, x_prev, omega, amplitude, g=9.81, floor=0.05):
    """The largest window-to-window change of a responding DOF, relative to its amplitude or, if
    larger, to `floor` of the wave's own scale: the amplitude for translations, the deep-water wave
    slope k a = omega^2 a / g for rotations. Without the floor a DOF the wave hardly moves never
    settles to 1 % of itself: in beam seas the FPSO's yaw (2-4 % of the roll, 0.02 k a, driven
    by the difference between its two tanks) kept changing 13-200 % window to window, and held
    runs whose roll had settled to 0.2 % to their maximum duration."""
    k = omega**2 / g
    scale = np.array([amplitude] * 3 + [k * amplitude] * 3)
    mask = responding(x_last)
    den = np.maximum(np.abs(x_last), floor * scale)
    return float(np.max(np.abs(x_last - x_prev)[mask] / den[mask]))


@dataclass
class Setup:
    """What every run of one sweep shares: the ship for the tank model, and how to make tanks."""
    case: Case
    ship: Ship
    fill: float | None
    model: str
    damping_ratio: float | None = None
    vof_cells: tuple | None = None
    vof_max_substep: float | None = None     # s, of the VOF sections (None: CFL and body force alone)

    @classmethod
    def build(cls, case: Case, fill=None, model=None, *, damping_ratio=None, gamma=None, vof_cells=None,
              vof_max_substep=None, db=None):
        from .bem import bem_database

        model = model or case.tank_model.model
        if model != "none" and not case.tanks:
            model = "none"
        if case.tanks:
            if fill is None:
                if not case.fillings:
                    raise ValueError("the case has tanks but no fillings: give --fill F (fraction of the tank height)")
                fill = case.fillings[0]
            if not 0 < fill < 1:
                raise ValueError(f"fill {fill} is outside (0, 1); give a fraction of the tank height, e.g. 0.18")
        if db is None:
            db, _, _ = bem_database(case, progress=False)
        rad = build_radiation_model(db, correction=case.irf.correction, t_max=case.irf.t_max, dt=case.irf.dt,
                                    fit_state=False, compare=False, added_mass_inf=case.irf.added_mass_inf)
        d = case.damping
        ship = Ship.from_database(db, rad, roll_damping_ratio=d.roll_ratio if gamma is None else gamma,
                                  roll_linear_damping=d.roll_linear, roll_quadratic_damping=d.roll_quadratic)
        ship = ship_for_model(ship, case, fill, model)
        return cls(case, ship, fill, model, damping_ratio, vof_cells, vof_max_substep)

    def tanks(self, plane="transverse"):
        return build_tanks(self.case, self.fill, self.model, damping_ratio=self.damping_ratio, cells=self.vof_cells,
                           plane=plane, max_substep=self.vof_max_substep)

    def time_step(self, omega):
        sim = self.case.simulation
        return min(sim.max_dt, 2 * math.pi / omega / sim.steps_per_period)


@dataclass
class RegularResult:
    omega: float
    amplitude: float
    heading_deg: float
    rao: np.ndarray                  # (6,) complex, per metre of wave amplitude (rad/m for rotations)
    settled: bool
    change: float                    # window_change() at the end
    duration: float
    wall_time: float
    history: dict | None = None
    cost: dict | None = None         # CoupledRun.timing_attrs(): CPU time, where the wall time went

    def to_json(self):
        return {"omega_rad_s": self.omega, "amplitude_m": self.amplitude, "heading_deg": self.heading_deg,
                "rao_real": self.rao.real.tolist(), "rao_imag": self.rao.imag.tolist(), "settled": self.settled,
                "window_change": self.change, "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time}


def plane_for_heading(heading_deg):
    """The VOF sections' plane: longitudinal for head and following seas, transverse otherwise."""
    return "longitudinal" if abs(math.cos(math.radians(heading_deg))) > 0.7 else "transverse"


START_DAMPING_RATIO = 0.0     # of the linear modes a VOF run starts on: the full-scale sections hardly damp


def periodic_start(setup: Setup, tanks, omega, amplitude, heading_deg, dt, damping_ratio=START_DAMPING_RATIO):
    """Put a run on the frequency-domain periodic solution at t = 0: the ship's complex motion X
    (linear tanks: the run's own; VOF sections: linear tanks of the given modal damping ratio),
    each tank started on its linear response to X, and the linear tanks' loads at t = -dt and 0
    for the first step's prediction. Returns (X, loads0)."""
    if setup.model == "vof":
        lin = build_tanks(setup.case, setup.fill, "linear", damping_ratio=damping_ratio)
        for tk in tanks:
            tk.linear_damping_ratio = damping_ratio
    else:
        lin = tanks if setup.model == "linear" else []
    x = amplitude * frequency.response(setup.ship, [omega], heading_deg, lin)[0]
    for tk in tanks:
        tk.start_periodic(omega, x)
    if setup.model in ("vof", "linear"):
        t_mat = [tk.frequency_matrix(omega) for tk in lin]
        loads0 = [np.array([np.real(-T @ x * np.exp(1j * omega * t)) for T in t_mat]) for t in (-dt, 0.0)]
    else:
        loads0 = None
    return x, loads0


def run_regular(setup: Setup, omega, *, amplitude=None, heading_deg=90.0, path=None, tol=0.01, progress=None,
                plane="transverse", max_duration=None, start="rest"):
    """One regular-wave run, extended until the Fourier amplitudes have settled. plane: of the VOF
    tank sections (transverse for beam seas, longitudinal for head seas). start: "rest" (the wave
    ramped up over the case's ramp_periods) or "periodic" (ship and tanks on the linear
    frequency-domain solution at t = 0, the wave at full height: periodic_start)."""
    if start not in ("rest", "periodic"):
        raise ValueError(f"start must be 'rest' or 'periodic', got {start!r}")
    sim = setup.case.simulation
    amplitude = sim.wave_amplitude if amplitude is None else amplitude
    T = 2 * math.pi / omega
    dt = setup.time_step(omega)
    ramp = sim.ramp_periods * T if start == "rest" else 0.0
    wave = RegularWave(amplitude, omega, heading_deg, ramp).bind(setup.ship.database)
    tanks = setup.tanks(plane)
    periodic = loads0 = None
    if start == "periodic":
        x0, loads0 = periodic_start(setup, tanks, omega, amplitude, heading_deg, dt)
        periodic = (omega, x0)
    names = [f"{tk.geometry.spec.name}_{k}" for tk in tanks for k in tk.probes()]
    inputs = {"omega_rad_s": omega, "amplitude_m": amplitude, "heading_deg": heading_deg, "dt_s": dt,
              "tank_model": setup.model, "fill": -1.0 if setup.fill is None else setup.fill, "start": start}
    rec = RunRecorder(path, [tk.geometry.spec.name for tk in tanks], names, inputs)
    run = CoupledRun(setup.ship, tanks, wave, dt, memory=sim.memory, recorder=rec, periodic=periodic, loads0=loads0)
    max_duration = sim.max_duration if max_duration is None else max_duration
    if start == "rest":
        duration = min(ramp + max(20 * T, 150.0), max_duration)
    else:                         # two windows: what must die out is the linear model's error alone
        duration = min(2 * sim.fit_periods * T, max_duration)
    settled, change = False, math.inf
    while True:
        h = run.run(duration, progress)
        x_last, x_prev = window_fits(h["t"], h["x"], omega, sim.fit_periods)
        change = window_change(x_last, x_prev, omega, amplitude, setup.case.g)
        if change <= tol:
            settled = True
            break
        if duration >= max_duration:
            break
        duration = min(duration + 2 * sim.fit_periods * T, max_duration)
    rao = x_last / amplitude
    cost = run.timing_attrs()
    rec.flush(complete=True, settled=settled, window_change=change, rao_real=rao.real, rao_imag=rao.imag, **cost)
    return RegularResult(omega, amplitude, heading_deg, rao, settled, change, float(h["t"][-1]), run.wall_time, h,
                         cost)


def frequency_domain(setup: Setup, omegas, heading_deg=90.0):
    tanks = setup.tanks() if setup.model == "linear" else []
    return frequency.response(setup.ship, omegas, heading_deg, tanks)


def peaks_and_troughs(omega, amplitude):
    """Interior local maxima and minima of an RAO curve: lists of (omega, value), each refined by
    a parabola through the sample and its neighbours."""
    w, a = np.asarray(omega, float), np.asarray(amplitude, float)
    peaks, troughs = [], []
    for k in range(1, len(a) - 1):
        for sign, out in ((1, peaks), (-1, troughs)):
            if sign * a[k] > sign * a[k - 1] and sign * a[k] >= sign * a[k + 1]:
                c = np.polyfit(w[k - 1:k + 2] - w[k], a[k - 1:k + 2], 2)
                dw = -c[1] / (2 * c[0]) if c[0] != 0 else 0.0
                dw = float(np.clip(dw, w[k - 1] - w[k], w[k + 1] - w[k]))
                out.append((w[k] + dw, float(np.polyval(c, dw))))
    return peaks, troughs


# ----------------------------------------------------------------- sweeps

def rao_table(omegas, rao):
    """Rows for rao.csv: omega, then per DOF amplitude (m/m or deg/m) and phase (deg)."""
    header = ["omega_rad_s"]
    for i, d in enumerate(DOFS):
        header += [f"{d}_{'deg_per_m' if i in ROTATIONS else 'm_per_m'}", f"{d}_phase_deg"]
    rows = []
    for w, r in zip(omegas, rao):
        row = [w]
        for i in range(6):
            amp = abs(r[i]) * (180 / math.pi if i in ROTATIONS else 1.0)
            row += [amp, math.degrees(np.angle(r[i]))]
        rows.append(row)
    return header, rows


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(f"{v:.8g}" for v in row) + "\n")


@dataclass
class IrregularResult:
    omega: np.ndarray              # rad/s
    rao: np.ndarray                # (n, 6) complex, exp(+i w t), per metre (rad/m for rotations)
    coherence: np.ndarray          # (n, 6)
    spectrum: np.ndarray           # S_eta_eta (m^2 s / rad) of the record
    duration: float
    wall_time: float
    history: dict | None = None
    cost: dict | None = None       # CoupledRun.timing_attrs()

    def to_json(self):
        return {"omega_rad_s": self.omega.tolist(), "rao_real": self.rao.real.tolist(),
                "rao_imag": self.rao.imag.tolist(), "coherence": self.coherence.tolist(),
                "spectrum_m2s": self.spectrum.tolist(), "duration_s": self.duration, **(self.cost or {}),
                "wall_time_s": self.wall_time}


def cross_spectral_rao(t, eta, x, *, segment=None, overlap=0.5, window="hann"):
    """H(w) = S_eta_x / S_eta_eta (Welch) and the coherence |S_eta_x|^2 / (S_eta_eta S_xx), on
    one-sided frequencies in rad/s. eta (n,), x (n, k). For a periodic sea give its period as the
    segment, window "boxcar" and overlap 0: every bin is then a harmonic, without leakage."""
    from scipy.signal import csd, welch

    dt = float(t[1] - t[0])
    nper = int(round(segment / dt)) if segment else min(len(t), 4096)
    kw = dict(fs=1.0 / dt, nperseg=nper, noverlap=int(overlap * nper), window=window, axis=0)
    f, s_ee = welch(eta, **kw)
    _, s_xx = welch(x, **kw)
    # scipy's csd(a, b) averages conj(A) B: with numpy's FFT sign, B / A is the exp(+i w t) transfer
    _, s_ex = csd(eta[:, None], x, **kw)
    h = s_ex / s_ee[:, None]
    coh = np.abs(s_ex) ** 2 / (s_ee[:, None] * s_xx)
    w = 2 * np.pi * f
    return w, h, coh, s_ee / (2 * np.pi)


def run_irregular(setup: Setup, *, hs, tp=10.0, gamma=3.3, heading_deg=90.0, duration=3600.0, seed=1,
                  segment=None, path=None, progress=None, plane="transverse", dt=None, components=1000,
                  spectrum="jonswap", band=None, period=None):
    """One long irregular-sea run and its cross-spectral RAO (the first 10 % of the record, and at
    least 200 s, are dropped as the start-up transient). period: a periodic sea of that period
    (a multiple of dt), analysed over its last whole periods without leakage."""
    from .waves import IrregularWave

    dt = dt or setup.case.simulation.max_dt
    wave = IrregularWave(hs, tp, gamma, heading_deg, seed=seed, components=components, ramp_time=50.0,
                         spectrum=spectrum, band=band, period=period).bind(setup.ship.database)
    tanks = setup.tanks(plane)
    names = [f"{tk.geometry.spec.name}_{k}" for tk in tanks for k in tk.probes()]
    rec = RunRecorder(path, [tk.geometry.spec.name for tk in tanks], names,
                      {"hs_m": hs, "tp_s": tp, "gamma": gamma, "heading_deg": heading_deg, "seed": seed, "dt_s": dt,
                       "tank_model": setup.model, "fill": -1.0 if setup.fill is None else setup.fill})
    run = CoupledRun(setup.ship, tanks, wave, dt, memory=setup.case.simulation.memory, recorder=rec)
    h = run.run(duration, progress)
    start = max(0.1 * duration, 200.0)
    if period:
        n_per = int((h["t"][-1] - start) // period)
        if n_per < 1:
            raise ValueError(f"duration {duration} s leaves no whole period of {period} s after {start:.0f} s")
        keep = h["t"] > h["t"][-1] - n_per * period + 0.5 * dt
        w, rao, coh, see = cross_spectral_rao(h["t"][keep], h["eta"][keep], h["x"][keep], segment=period,
                                              overlap=0.0, window="boxcar")
    else:
        keep = h["t"] >= start
        seg = segment or min(1024.0, 0.25 * (duration - start))
        w, rao, coh, see = cross_spectral_rao(h["t"][keep], h["eta"][keep], h["x"][keep], segment=seg)
    cost = run.timing_attrs()
    rec.flush(complete=True, **cost)
    return IrregularResult(w, rao, coh, see, duration, run.wall_time, h, cost)
