"""A sea state and its realisations: the wave spectrum S(w), the band a run carries, how many
components keep the record from repeating, the seeds of the realisations, and how much of a
record's start is cut as the start-up transient.

Spectra (one-sided, m^2 s/rad, long-crested, Hs = 4 sqrt(m0)):
  jonswap  S(w) = alpha g^2 w^-5 exp(-5/4 (wp/w)^4) gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
           sigma 0.07 below wp and 0.09 above, scaled to Hs (hybrid.model.waves.jonswap);
  pm       Pierson-Moskowitz: the same with gamma = 1;
  table    S(w) read from a CSV file (omega_rad_s, S_m2s_per_rad), interpolated linearly and zero
           outside it; its Hs and Tp are the table's own.
A realisation is a sum of cosines of random phase (hybrid.model.waves.IrregularWave) at one frequency per
bin of width dw, placed at random inside its bin: the record does not repeat within 2 pi / dw,
so the bins are made narrow enough that 2 pi / dw is at least the run's duration.
The seeds come from one numpy SeedSequence(entropy): realisation i is SeedSequence(entropy,
spawn_key=(i,)), the i-th child of root.spawn(), so any one can be rerun alone.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hybrid.input.limits import InputError, check

SPECTRA = ("jonswap", "pm", "table")
BAND_ENERGY = 1e-4          # the band is where S exceeds this fraction of its peak
MIN_COMPONENTS = 200
DECAYED = math.log(100.0)   # a free mode's start-up has died to 1 % after ln(100) / (zeta w) s
MIN_CUT_S = 100.0           # s: at least this much of a record is cut, whatever the modes say
WELL_DAMPED = 0.01          # modes damped less than this do not set the cut (they hardly decay)
RAMP_PEAK_PERIODS = 2.0     # the sea's force ramped up over this many peak periods


def read_table(path):
    """(omega rad/s, S m^2 s/rad) of a CSV spectrum; InputError naming the file if it is not one."""
    p = Path(path)
    try:
        with p.open(newline="") as f:
            rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
        body = rows[1:] if rows and not _is_number(rows[0][0]) else rows
        w, s = (np.array([float(r[k]) for r in body]) for k in (0, 1))
    except (OSError, ValueError, IndexError) as e:
        raise InputError(f"--spectrum {path}: cannot read it as a CSV of omega_rad_s, S_m2s_per_rad ({e}); give two "
                         "columns of numbers, a header line allowed") from None
    if w.size < 3 or np.any(np.diff(w) <= 0) or np.any(w <= 0) or np.any(s < 0) or not np.all(np.isfinite(s)):
        raise InputError(f"--spectrum {path}: need 3 or more rows, omega > 0 increasing and S >= 0 finite")
    return w, s


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


@dataclass(frozen=True)
class SeaState:
    hs: float | None                 # m (None with a table: its own)
    tp: float | None                 # s (None with a table: its own)
    peak_enhancement: float = 3.3    # JONSWAP gamma
    spectrum: str = "jonswap"        # jonswap | pm | table
    table: tuple | None = None       # ((omega, ...), (S, ...)) for spectrum "table"

    def __post_init__(self):
        if self.spectrum not in SPECTRA:
            raise InputError(f"spectrum {self.spectrum!r}: give jonswap, pm or a CSV file")
        if self.spectrum == "table":
            if self.table is None:
                raise InputError("spectrum table: give its (omega, S) rows")
        else:
            check("hs", self.hs, "hs")
            check("tp", self.tp, "duration")
            check("peak_enhancement", self.peak_enhancement, positive=True)

    @classmethod
    def from_file(cls, path):
        w, s = read_table(path)
        return cls(None, None, 1.0, "table", (tuple(w.tolist()), tuple(s.tolist())))

    def density(self, omega):
        """S(w), m^2 s/rad."""
        from .waves import jonswap

        w = np.asarray(omega, float)
        if self.spectrum == "table":
            tw, ts = (np.asarray(v) for v in self.table)
            return np.interp(w, tw, ts, left=0.0, right=0.0)
        return jonswap(w, self.hs, self.tp, self.peak_enhancement if self.spectrum == "jonswap" else 1.0)

    def _fine(self):
        if self.spectrum == "table":
            return np.asarray(self.table[0])
        wp = 2 * math.pi / self.tp
        return np.linspace(0.2 * wp, 8 * wp, 8001)

    @property
    def significant_height(self):
        w = self._fine()
        return 4.0 * math.sqrt(np.trapezoid(self.density(w), w))

    @property
    def peak_period(self):
        w = self._fine()
        return 2 * math.pi / w[int(np.argmax(self.density(w)))]

    def band(self, db_omega):
        """(lo, hi, energy fraction kept): where S exceeds BAND_ENERGY of its peak, inside the
        database's frequencies; InputError if the sea's peak is outside them."""
        w = self._fine()
        s = self.density(w)
        keep = s > BAND_ENERGY * s.max()
        lo, hi = max(w[keep][0], float(db_omega[0])), min(w[keep][-1], float(db_omega[-1]))
        if not lo < 2 * math.pi / self.peak_period < hi:
            raise InputError(f"the sea's peak ({2 * math.pi / self.peak_period:.3g} rad/s) is outside the database's "
                             f"{db_omega[0]:.3g}-{db_omega[-1]:.3g} rad/s; give a Tp inside it or extend [bem]")
        inside = (w >= lo) & (w <= hi)
        return float(lo), float(hi), float(np.trapezoid(s[inside], w[inside]) / np.trapezoid(s, w))

    def words(self):
        """What the sea state is, for file names and tables."""
        if self.spectrum == "table":
            return f"table-hs{self.significant_height:.3g}-tp{self.peak_period:.3g}"
        g = f"-g{self.peak_enhancement:g}" if self.spectrum == "jonswap" else ""
        return f"{self.spectrum}-hs{self.hs:g}-tp{self.tp:g}{g}"


def components_for(duration, band):
    """Components in the band so that the record does not repeat within `duration` s (2 pi / dw >=
    duration), and at least MIN_COMPONENTS."""
    return max(MIN_COMPONENTS, math.ceil((band[1] - band[0]) * duration / (2 * math.pi)))


def seed_of(entropy, index):
    """The SeedSequence of realisation `index` of a sea whose root is SeedSequence(entropy)."""
    return np.random.SeedSequence(int(entropy), spawn_key=(int(index),))


def transient_cut(free_modes, ramp_time):
    """(s, why): the start of a record cut as its start-up transient: the wave's ramp, then until
    every free mode of the coupled system (hybrid.model.setup.Setup.free_modes: (rad/s, damping ratio))
    damped by at least WELL_DAMPED has decayed to 1 % (ln 100 / (zeta w)); at least MIN_CUT_S."""
    decays = [(DECAYED / (z * w), w, z) for w, z in free_modes if z >= WELL_DAMPED and w > 0]
    slow = max(decays, default=(0.0, None, None))
    cut = max(ramp_time + slow[0], MIN_CUT_S)
    undamped = [w for w, z in free_modes if z < WELL_DAMPED]
    why = (f"{cut:.0f} s: the {ramp_time:.0f} s ramp" +
           (f" and the slowest damped free mode ({slow[1]:.3g} rad/s, zeta {slow[2]:.3g}) to 1 %" if slow[1] else "") +
           (f"; the modes at {', '.join(f'{w:.3g}' for w in undamped)} rad/s are damped too little to set it"
            if undamped else ""))
    return cut, why


def start_up(sea, free_modes, duration):
    """(ramp s, cut s, why) of a realisation of `duration` s: the force ramped up over
    RAMP_PEAK_PERIODS peak periods, the record cut by transient_cut; InputError naming --duration
    when the cut takes half the run or more."""
    ramp = RAMP_PEAK_PERIODS * sea.peak_period
    cut, why = transient_cut(free_modes, ramp)
    if cut >= 0.5 * duration:
        raise InputError(f"--duration {duration:g}: the start-up cut is {why}, more than half of it; give at "
                         f"least {2 * cut:.0f} s (10800 for 3 hours)")
    return ramp, cut, why
