"""The extreme through a design wave: the most likely wave to give a response maximum a at t0
(the MLER, or response-conditioned NewWave, of a linear Gaussian sea).

For a linear response x = Re sum R_k c_k exp(i w_k t) to a Gaussian sea of spectrum S, the
expected wave given x(t0) = a and dx/dt(t0) = 0 is (x(t0) and its slope are uncorrelated, so the
slope's condition adds nothing):
  eta(t) = a / m0 sum_k S_k |R_k| dw cos(w_k (t - t0) - arg R_k),   m0 = sum_k S_k |R_k|^2 dw,
and its linear response x(t) = a / m0 sum_k S_k |R_k|^2 dw cos(w_k (t - t0)) peaks at t0 with a:
the response's autocorrelation, scaled. R is the frequency domain's RAO (linear tanks in place of
VOF sections); run through the time domain with VOF tanks, the wave shows how far their
nonlinearity moves the extreme that linear theory expects (Dietz 2004, Quon et al. 2016).
"""
from __future__ import annotations

import numpy as np

COMPONENTS = 800              # over the sea's band: the group repeats after 2 pi / dw >> the run
LEAD_PERIODS = 12.0           # peak periods from rest to t0
AFTER_PERIODS = 4.0


def design_wave(setup, sea, dof, target, heading_deg=90.0, band=None):
    """(omegas, complex amplitudes (m) at t = 0, t0 s): the MLER wave that gives `target` (the DOF's
    unit: m or rad) in `dof` at t0 by linear theory."""
    from hybrid.model.setup import linear_response

    lo, hi = band or sea.band(setup.ship.database.omega)[:2]
    edges = np.linspace(lo, hi, COMPONENTS + 1)
    w = 0.5 * (edges[1:] + edges[:-1])
    dw = edges[1] - edges[0]
    r = linear_response(setup, w, heading_deg)[:, dof]
    s = sea.density(w)
    m0 = float(np.sum(s * np.abs(r) ** 2 * dw))
    t0 = LEAD_PERIODS * sea.peak_period
    # cos(w (t - t0) - arg R) = Re(exp(i w t) exp(-i (w t0 + arg R)))
    c = target / m0 * s * np.abs(r) * dw * np.exp(-1j * (w * t0 + np.angle(r)))
    return w, c, t0


def run_design_wave(setup, sea, dof, target, *, heading_deg=90.0, path=None):
    """The design wave through the time domain: (t0, the run's history, its largest |x_dof| within
    one peak period of t0, the CPU s it took)."""
    from hybrid.model.setup import plane_for_heading
    from hybrid.model.waves import ComponentWave

    from .coupled import CoupledRun
    from .recorded import RunRecorder
    from .simulation import run_for

    w, c, t0 = design_wave(setup, sea, dof, target, heading_deg)
    wave = ComponentWave(w, c, heading_deg, ramp_time=2 * sea.peak_period).bind(setup.ship.database)
    tanks = setup.tanks(plane_for_heading(heading_deg))
    rec = RunRecorder(path, tanks, {"design_wave": sea.words(), "dof": dof, "target": target, **setup.inputs()})
    run = CoupledRun(setup.ship, tanks, wave, setup.case.simulation.max_dt, memory=setup.case.simulation.memory)
    h, simulation = run_for(run, t0 + AFTER_PERIODS * sea.peak_period, rec)
    near = np.abs(h["time"] - t0) <= sea.peak_period
    peak = float(np.max(np.abs(h["x"][near, dof])))
    rec.flush(complete=True, **simulation.cost())
    return t0, h, peak, simulation.cpu_time
