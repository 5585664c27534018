"""The ship's radiation model from its database: K(t), A(inf) and their diagnostics.

This is what `hybrid irf` computes and what the Cummins ship will use: the kernel with
the case's truncation correction, A(inf) taken from the direct omega = inf solve when the
database has one (Ogilvie's estimates are the cross-check), and the memory model.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from irf import (
    DOFS,
    ConvolutionMemory,
    HydroDatabase,
    StateSpaceMemory,
    fit_state_space,
    infinite_frequency_added_mass,
    retardation_function,
    round_trip,
)

# entries that a ship symmetric about its centre plane couples (i <= j)
COUPLED = [(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (0, 2), (0, 4), (2, 4), (1, 3), (1, 5), (3, 5)]


@dataclass
class RadiationModel:
    t: np.ndarray
    kernel: np.ndarray                       # with the chosen correction, (n_t, 6, 6)
    kernels: dict                            # "none" | "kim" | "fit" -> (n_t, 6, 6)
    tails: dict                              # correction -> irf.TailInfo
    correction: str | None
    added_mass_inf: np.ndarray               # the one used
    added_mass_inf_source: str
    ogilvie: dict                            # correction -> irf.InfiniteFrequencyAddedMass
    roundtrip: object                        # irf.RoundTrip of the chosen kernel
    state_space_error: float = np.nan
    state_space_order: int = 0
    extra: dict = field(default_factory=dict)

    def memory(self, dt, kind="convolution"):
        """A memory-force model on the step dt for the ship integrator."""
        if kind == "convolution":
            return ConvolutionMemory(self.t, self.kernel, dt)
        if kind == "state_space":
            return StateSpaceMemory.from_kernel(self.t, self.kernel, dt)
        raise ValueError(f"memory must be 'convolution' or 'state_space', got {kind!r}")


def build_radiation_model(db: HydroDatabase, *, correction="kim", t_max=200.0, dt=0.05, fit_state=True,
                          compare=True, added_mass_inf="ogilvie"):
    """compare=False builds only the chosen correction's kernel (what a simulation needs).

    added_mass_inf: "ogilvie" (default) uses Ogilvie's estimate with the chosen kernel, the A(inf)
    that makes A(inf) + int K(t) sin(w t) dt / w reproduce the BEM A(w) best, so that the time
    domain and the frequency domain solve the same equation; "direct" the omega = inf BEM solve
    (on the FPSO the two differ by 0.9 % in A33, which moved the heave resonance of the time domain
    enough to put its RAO 1.5 % of the peak off the frequency domain's)."""
    if added_mass_inf not in ("ogilvie", "direct"):
        raise ValueError(f"added_mass_inf must be 'ogilvie' or 'direct', got {added_mass_inf!r}")
    t = np.arange(0.0, t_max + 0.5 * dt, dt)
    w, a, b = db.omega, db.added_mass, db.radiation_damping
    kernels, tails, ogilvie = {}, {}, {}
    for corr in ((None, "kim", "fit") if compare else (correction,)):
        name = "none" if corr is None else corr
        kernels[name], tails[name] = retardation_function(w, b, t, corr, return_info=True)
        ogilvie[name] = infinite_frequency_added_mass(w, a, b, t=t, kernel=kernels[name],
                                                     direct=db.added_mass_inf)
    chosen = "none" if correction is None else correction
    if added_mass_inf == "direct" and db.added_mass_inf is not None:
        a_inf, source = db.added_mass_inf, "direct omega = inf BEM solve"
    else:
        a_inf, source = ogilvie[chosen].value, f"Ogilvie's relation ({chosen} kernel)"
    k = kernels[chosen]
    model = RadiationModel(t, k, kernels, tails, correction, a_inf, source, ogilvie,
                           round_trip(t, k, w, a, b, a_inf))
    if fit_state:
        ss = StateSpaceMemory(fit_state_space(t, k), 6, dt)
        model.state_space_error, model.state_space_order = ss.fit_error, ss.order
    return model


def roll_natural_frequency(db: HydroDatabase, sway_coupled=True):
    """Undamped roll natural frequency (rad/s) without tanks, on the BEM added-mass curve.

    Solves w^2 I_eff(w) = C44. A free-floating ship has no sway restoring, so sway follows
    roll through A24 and the effective inertia is I44 + A44 - A24^2 / (m + A22); with
    sway_coupled=False, I44 + A44 alone. None if the curve does not cross within the data.
    """
    w = db.omega
    m, a = db.inertia_matrix, db.added_mass
    inertia = m[3, 3] + a[:, 3, 3]
    if sway_coupled:
        inertia = inertia - a[:, 1, 3] * a[:, 3, 1] / (m[1, 1] + a[:, 1, 1])
    f = w**2 * inertia - db.hydrostatic_stiffness[3, 3]
    cross = np.nonzero(np.diff(np.sign(f)))[0]
    if cross.size == 0:
        return None
    k = int(cross[0])
    return float(w[k] - f[k] * (w[k + 1] - w[k]) / (f[k + 1] - f[k]))


def summary_lines(db: HydroDatabase, model: RadiationModel):
    """What a naval architect wants to read first, one fact per line."""
    lines = [f"frequencies: {db.omega.size} from {db.omega[0]:.3g} to {db.omega[-1]:.3g} rad/s "
             f"(cut-off G = {db.omega[-1]:.3g} rad/s)",
             f"A(inf) used: {model.added_mass_inf_source}"]
    for i, label in ((3, "A44(inf) [kg m^2]"), (1, "A22(inf) [kg]"), (2, "A33(inf) [kg]")):
        parts = []
        if db.added_mass_inf is not None:
            parts.append(f"direct {db.added_mass_inf[i, i]:.5g}")
        for name, est in model.ogilvie.items():
            rng = np.ptp(db.added_mass[:, i, i])
            parts.append(f"Ogilvie/{name} {est.value[i, i]:.5g} (spread {100 * est.spread[i, i] / rng:.2f} % of "
                         f"the range of A(w))")
        lines.append(f"{label}: " + "; ".join(parts))
    for i, j in ((3, 3), (1, 1), (2, 2)):
        for name in ("kim", "fit"):
            tl = model.tails[name]
            lines.append(f"tail share of K(0) {DOFS[i]}-{DOFS[j]} ({name}): {100 * tl.tail_share_K0[i, j]:.1f} % "
                         f"(n = {tl.exponent[i, j]:.2f}{'' if tl.fit_ok[i, j] else ', fit fell back to 2'})")
    lines += ["round trip (rebuilt from K(t) against the BEM input):"]
    lines += ["  " + s for s in model.roundtrip.table([(3, 3), (1, 1), (2, 2), (4, 4), (1, 3)])]
    for coupled, label in ((False, "roll alone"), (True, "roll with sway free")):
        wn = roll_natural_frequency(db, coupled)
        if wn is not None:
            lines.append(f"undamped roll natural frequency without tanks ({label}): {wn:.4f} rad/s "
                         f"(T = {2 * np.pi / wn:.2f} s)")
    if model.state_space_order:
        lines.append(f"state-space fit: {model.state_space_order} modes in all, worst entry error "
                     f"{100 * model.state_space_error:.2f} % of its peak")
    return lines


def save_radiation_model(path, db: HydroDatabase, model: RadiationModel, figure=False):
    """The radiation model as HDF5 at path (and, with figure, its diagnostics as the PNG beside it)."""
    path = Path(path)
    if figure:
        from hybrid.figures.plots import plot_radiation

        plot_radiation(path.with_suffix(".png"), db, model)
    with h5py.File(path, "w") as h:
        h.attrs["format"] = "shipslosh-irf"
        h.attrs["format_version"] = 1
        h.attrs["correction"] = str(model.correction)
        h.attrs["added_mass_inf_source"] = model.added_mass_inf_source
        h.attrs["dofs"] = ",".join(DOFS)

        def put(name, data, units):
            ds = h.create_dataset(name, data=data)
            ds.attrs["units"] = units

        put("t", model.t, "s")
        for name, k in model.kernels.items():
            put(f"kernel_{name}", k, "kg/s^2 | kg m/s^2 | kg m^2/s^2 (trans-trans | trans-rot | rot-rot)")
        put("kernel", model.kernel, "as kernel_*; the chosen correction")
        put("added_mass_inf", model.added_mass_inf, "kg | kg m | kg m^2")
        if db.added_mass_inf is not None:
            put("added_mass_inf_direct", db.added_mass_inf, "kg | kg m | kg m^2")
        put("omega", db.omega, "rad/s")
        put("added_mass_rebuilt", model.roundtrip.added_mass, "kg | kg m | kg m^2")
        put("radiation_damping_rebuilt", model.roundtrip.radiation_damping, "kg/s | kg m/s | kg m^2/s")
        put("roundtrip_error_added_mass", model.roundtrip.error_added_mass, "fraction of the range of A(w)")
        put("roundtrip_error_damping", model.roundtrip.error_damping, "fraction of max |B(w)|")
        for name, est in model.ogilvie.items():
            g = h.create_group(f"ogilvie_{name}")
            g.create_dataset("value", data=est.value).attrs["units"] = "kg | kg m | kg m^2"
            g.create_dataset("omega", data=est.omega).attrs["units"] = "rad/s"
            g.create_dataset("estimates", data=est.estimates).attrs["units"] = "kg | kg m | kg m^2"
            g.create_dataset("spread", data=est.spread).attrs["units"] = "kg | kg m | kg m^2"
        for name, tl in model.tails.items():
            g = h.create_group(f"tail_{name}")
            g.attrs["cutoff_rad_s"] = tl.cutoff
            g.create_dataset("exponent", data=tl.exponent).attrs["units"] = "1"
            g.create_dataset("tail_share_K0", data=tl.tail_share_K0).attrs["units"] = "1"
        h.attrs["state_space_error"] = model.state_space_error
        h.attrs["state_space_order"] = model.state_space_order
    return path
