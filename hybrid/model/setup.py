"""A case made ready to run: the ship for a tank model (database, radiation, Cummins matrices,
the liquid frozen or not) and how to make its tanks, built once and shared by every run of a
sweep; and the frequency-domain RAO of that ship, the linear tanks included.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from hybrid.hydro.radiation import build_radiation_model
from hybrid.input.case import Case
from hybrid.input.limits import InputError, check, optional

from . import frequency
from .ship import Ship
from .tanks import build_tanks, ship_for_model
from .variant import Variant


@dataclass
class Setup:
    """What every run of one sweep shares: the ship for the tank model, and how to make tanks."""
    case: Case
    ship: Ship
    variant: Variant                         # as given, its model and filling resolved (hybrid.model.variant)

    @property
    def model(self):
        return self.variant.model

    @property
    def fill(self):
        return self.variant.fill

    @property
    def tank_damping_ratio(self):
        return self.variant.tank_damping_ratio

    @property
    def vof_cells(self):
        return self.variant.vof_cells

    @property
    def vof_max_substep(self):
        return self.variant.vof_max_substep

    @classmethod
    def for_variant(cls, case: Case, variant: Variant, *, db=None, progress=True):
        """The Setup of a variant (hybrid.model.variant), passed whole."""
        return cls.build(case, db=db, progress=progress, **variant.fields())

    @classmethod
    def build(cls, case: Case, fill=None, model=None, *, tank_damping_ratio=None, roll_damping_ratio=None,
              vof_cells=None,
              vof_max_substep=None, db=None, progress=True):
        """progress: announce the BEM (and show its bar) when the case's coefficients are not cached."""
        from hybrid.hydro.bem import bem_database

        tank_damping_ratio = optional("tank_damping_ratio", tank_damping_ratio)
        roll_damping_ratio = optional("roll_damping_ratio", roll_damping_ratio)
        if not case.tanks:
            if model not in (None, "none"):
                raise InputError(f"tank model {model!r}: the case has no [[tanks]]; give --tank none or add tanks to "
                                 "the case")
            if fill is not None:
                raise InputError(f"fill {fill:g}: the case has no [[tanks]] to fill; leave --fill out")
        model = model or case.tank_model.model
        if model != "none" and not case.tanks:
            model = "none"                   # the case's default model on a tankless case: nothing to model
        fill = filling(case, fill)
        if db is None:
            db, _, _ = bem_database(case, progress=progress)
        rad = build_radiation_model(db, correction=case.irf.correction, t_max=case.irf.t_max, dt=case.irf.dt,
                                    fit_state=False, compare=False, added_mass_inf=case.irf.added_mass_inf)
        d = case.damping
        ship = Ship.from_database(db, rad, roll_damping_ratio=d.roll_damping_ratio if roll_damping_ratio is None
                                  else roll_damping_ratio,
                                  roll_linear_damping=d.roll_linear, roll_quadratic_damping=d.roll_quadratic)
        ship = ship_for_model(ship, case, fill, model)
        return cls(case, ship, Variant(model, fill, tank_damping_ratio, roll_damping_ratio, vof_cells, vof_max_substep))

    def tanks(self, plane="transverse"):
        return build_tanks(self.case, self.fill, self.model, tank_damping_ratio=self.tank_damping_ratio,
                           vof_cells=self.vof_cells,
                           plane=plane, max_substep=self.vof_max_substep)

    def free_modes(self, heading_deg=90.0):
        """[(rad/s, damping ratio)]: the free modes of the coupled ship and tanks that a wave from
        heading_deg excites, as the peaks of linear theory's heave, roll and pitch RAOs (linear
        tanks in place of VOF sections) on 300 frequencies over the database's range, each with the
        damping ratio of its width at 1 - 1/sqrt(2) of its prominence below the top (scipy.signal.peak_widths:
        about the half-power width, narrower on a sloping background; a DOF that hardly responds,
        below 1 % of the largest of its kind, is left out); and the tanks' first sloshing mode in
        the plane the heading excites, a trough of the ship's RAO, damped as the linear tanks are
        (a VOF section as undamped: what it dissipates is not known before it runs). Computed once
        per heading."""
        import numpy as np
        from scipy.signal import find_peaks, peak_widths

        cache = self.__dict__.setdefault("_free_modes", {})
        if heading_deg not in cache:
            w_db = self.ship.database.omega
            w = np.linspace(max(w_db.min(), 0.1), w_db.max(), 300)
            a = np.abs(linear_response(self, w, heading_deg))
            rot = max(a[:, 3:5].max(), 1e-300)
            modes = {}
            for d in (2, 3, 4):
                if d > 2 and a[:, d].max() < 0.01 * rot:
                    continue
                ks, _ = find_peaks(a[:, d], prominence=0.01 * a[:, d].max())
                widths = peak_widths(a[:, d], ks, rel_height=1 - 2**-0.5)[0] * (w[1] - w[0]) if len(ks) else []
                for k, width in zip(ks, widths):
                    modes[round(float(w[k]), 4)] = float(width / (2 * w[k]))
            if self.model in ("linear", "vof"):
                plane = 0 if plane_for_heading(heading_deg) == "transverse" else 1
                zeta = (self.tank_damping_ratio if self.tank_damping_ratio is not None else
                        self.case.tank_model.tank_damping_ratio) if self.model == "linear" else 0.0
                for tk in build_tanks(self.case, self.fill, "linear"):
                    modes[round(float(tk.natural_frequencies[plane]), 4)] = float(zeta)
            cache[heading_deg] = sorted(modes.items())
        return cache[heading_deg]

    def inputs(self):
        """What made this setup's ship and tanks, as a run file records it (HDF5 attributes)."""
        d = {"tank_model": self.model, "fill": -1.0 if self.fill is None else self.fill,
             "roll_damping_ratio": self.ship.roll_damping_ratio}
        if self.model == "linear":
            d["tank_damping_ratio"] = (self.case.tank_model.tank_damping_ratio if self.tank_damping_ratio is None
                                       else self.tank_damping_ratio)
        if self.model == "vof":
            d["vof_cells"] = list(self.vof_cells or self.case.tank_model.vof_cells)
            d["vof_max_substep_s"] = -1.0 if self.vof_max_substep is None else self.vof_max_substep
        return d

    def time_step(self, omega):
        sim = self.case.simulation
        return min(sim.max_dt, 2 * math.pi / omega / sim.steps_per_period)


def filling(case: Case, fill=None):
    """The filling a run of this case has: the one given, else the case's first (None without tanks)."""
    if not case.tanks:
        return None
    if fill is None:
        if not case.fillings:
            raise InputError("the case has tanks but no fillings: give --fill F (fraction of the tank height)")
        fill = case.fillings[0]
    return check("fill", fill)


def plane_for_heading(heading_deg):
    """The VOF sections' plane: longitudinal for head and following seas, transverse otherwise."""
    return "longitudinal" if abs(math.cos(math.radians(heading_deg))) > 0.7 else "transverse"


def frequency_domain(setup: Setup, omegas, heading_deg=90.0):
    """The frequency-domain RAO (n, 6) of the setup's ship with its tanks: none, frozen (rigid) or
    linear. VOF sections have no frequency-domain form: refused, not replaced (linear_response
    gives the linear tanks' answer in their place, saying so in its name)."""
    if setup.model == "vof":
        raise InputError("the frequency domain has no VOF tanks: give --tank linear (linear sloshing modes), or "
                         "--domain time / --domain multisine for the VOF sections")
    tanks = setup.tanks() if setup.model == "linear" else []
    return frequency.response(setup.ship, omegas, heading_deg, tanks)


def linear_response(setup: Setup, omegas, heading_deg=90.0):
    """The frequency-domain RAO (n, 6) that linear theory gives for this setup: its own for the
    linear, rigid and tankless models, the linear tanks' in place of VOF sections."""
    if setup.model != "vof":
        return frequency_domain(setup, omegas, heading_deg)
    tanks = build_tanks(setup.case, setup.fill, "linear", tank_damping_ratio=setup.tank_damping_ratio)
    return frequency.response(setup.ship, omegas, heading_deg, tanks)
