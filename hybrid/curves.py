"""An RAO curve on a frequency grid, whichever way it is made: the frequency domain, one
regular-wave run per frequency (a resumable sweep), or one multisine run whose harmonics are the
grid's frequencies."""
from __future__ import annotations

import numpy as np

from .results import rao_of
from .setup import frequency_domain
from .sweep import MultisineSpec, RunSpec, run_sweep


def rao_curve(setup, domain, omegas, out, *, heading_deg=90.0, amplitude=None, tank_damping_ratio=None,
              roll_damping_ratio=None, start="rest", jobs=1, scheduler=None, progress=True, hs=None, periods=2):
    """(omegas, RAO (n, 6) complex, coherence (n, 6) or None, the frequencies of runs that did not
    settle). domain: "freq", "time" or "multisine"; runs are stored under `out` (hybrid.sweep)."""
    case = setup.case
    if domain == "freq":
        return omegas, frequency_domain(setup, omegas, heading_deg), None, []
    if domain == "multisine":
        if hs is not None and not hs > 0:
            raise ValueError(f"--hs {hs}: the significant wave height must be positive, in m")
        if periods < 1:
            raise ValueError(f"--periods {periods}: give at least one period to analyse")
        # harmonics 2 pi / period apart, the period from the grid's spacing, over the grid's range
        dw = float(omegas[1] - omegas[0])
        spec = MultisineSpec.on_grid(dw, float(omegas[0]), float(omegas[-1]), setup.ship.database.omega,
                                     hs=hs or 4.0, periods=periods, model=setup.model, fill=setup.fill,
                                     heading_deg=heading_deg, damping_ratio=tank_damping_ratio,
                                     gamma=roll_damping_ratio)
        if progress:
            print(f"multisine: {spec.harmonics().size} harmonics {dw:.4g} rad/s apart (period {spec.period:.1f} s), "
                  f"Hs {spec.hs:g} m, {spec.duration:.0f} s simulated")
        (r,) = run_sweep(case.path, [spec], out, jobs=1, scheduler=scheduler, progress=progress,
                         desc="RAO (multisine)")
        w, rao, coherence = spec.curve(r)
        return w, rao, coherence, []
    specs = [RunSpec(float(w), setup.model, setup.fill, heading_deg, amplitude, tank_damping_ratio, roll_damping_ratio,
                     start=start) for w in omegas]
    res = run_sweep(case.path, specs, out, jobs=jobs, scheduler=scheduler, progress=progress,
                    desc="RAO (time domain)")
    return omegas, np.array([rao_of(r) for r in res]), None, [r["omega_rad_s"] for r in res if not r["settled"]]
