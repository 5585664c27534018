"""An RAO curve on a frequency grid, whichever way it is made: the frequency domain, one
regular-wave run per frequency (a resumable sweep), or one multisine run whose harmonics are the
grid's frequencies."""
from __future__ import annotations

import numpy as np

from hybrid.analysis.rao import peaks_and_troughs
from hybrid.input.limits import check, optional
from hybrid.model.setup import frequency_domain, plane_for_heading
from hybrid.timedomain.results import rao_table, write_csv
from irf import DOFS
from irf.writers import write_orcaflex_raos, write_wamit_rao

from .sweep import MultisineSpec, RunSpec, run_sweep


def rao_curve(setup, domain, omegas, out, *, heading_deg=90.0, amplitude=None, start="rest", jobs=1, scheduler=None,
              progress=True, hs=None, periods=2, max_duration=None):
    """(omegas, RAO (n, 6) complex, coherence (n, 6) or None, notes): notes["unsettled"] the
    frequencies of runs that did not settle, notes["implausible"] (omega, why) of runs beyond
    linear theory (hybrid.analysis.rao.implausible). domain: "freq", "time" or "multisine"; the
    runs are of the setup's variant, stored under `out` (hybrid.studies.sweep)."""
    case = setup.case
    if domain == "freq":
        return omegas, frequency_domain(setup, omegas, heading_deg), None, {"unsettled": [], "implausible": [],
                                                                            "settled": np.ones(len(omegas), bool)}
    if domain == "multisine":
        hs = optional("hs", hs)
        periods = check("periods", periods, "count")
        # harmonics 2 pi / period apart, the period from the grid's spacing, over the grid's range
        dw = float(omegas[1] - omegas[0])
        spec = MultisineSpec.on_grid(dw, float(omegas[0]), float(omegas[-1]), setup.ship.database.omega,
                                     hs=hs or 4.0, periods=periods, heading_deg=heading_deg,
                                     **setup.variant.fields())
        h = spec.harmonics()
        # always said: the harmonics are the spacing's multiples, not START + k spacing
        print(f"multisine: {h.size} harmonics {dw:.4g} rad/s apart, {h[0]:.4g} to {h[-1]:.4g} rad/s (the multiples "
              f"of the spacing; period {spec.period:.1f} s), Hs {spec.hs:g} m, {spec.duration:.0f} s simulated",
              flush=True)
        (r,) = run_sweep(case.path, [spec], out, jobs=1, scheduler=scheduler, progress=progress,
                         desc="RAO (multisine)", setups=[setup])
        w, rao, coherence = spec.curve(r)
        return w, rao, coherence, {"unsettled": [], "implausible": [("in the multisine run", r.implausible)]
                                   if r.implausible else [], "hs": spec.hs, "settled": np.ones(len(w), bool)}
    specs = [RunSpec(float(w), heading_deg=heading_deg, amplitude=amplitude, max_duration=max_duration, start=start,
                     **setup.variant.fields()) for w in omegas]
    res = run_sweep(case.path, specs, out, jobs=jobs, scheduler=scheduler, progress=progress,
                    desc="RAO (time domain)", setups=[setup])
    return omegas, np.array([r.rao for r in res]), None, {
        "unsettled": [r.omega for r in res if not r.settled],
        "unsettled_states": [r.state for r in res if not r.settled],
        "states": [r.state for r in res], "uncertainty": np.array([r.uncertainty for r in res], float),
        "implausible": [(f"at omega = {r.omega:.4g} rad/s", r.implausible) for r in res if r.implausible],
        "settled": np.array([bool(r.settled) for r in res]), "amplitude": res[0].amplitude}


def way_name(domain, model):
    """The name of a way of making an RAO, the same in every figure and table (hybrid.figures.plots.WAY_COLOURS)."""
    tanks = {"none": "no tanks", "rigid": "frozen", "linear": "linear", "vof": "VOF"}[model]
    return {"freq": f"FD {tanks}", "time": f"TD {tanks}", "multisine": f"TD {tanks} multisine"}[domain]


CAPYTAINE_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def curve_dataset(setup, omegas, rao, coherence, heading_deg, domain, notes):
    """An RAO curve as one xarray.Dataset in Capytaine's layout (what capytaine.io.xarray writes and
    reads back with merge_complex_values): RAO on (omega, wave_direction, radiating_dof, complex),
    in Capytaine's time convention exp(-i omega t), so the project's exp(+i omega t) amplitudes are
    conjugated; rotations in rad/m about the case's reference point. Beside it: each frequency's
    state, settled flag and the uncertainty and coherence where the way has them; the variant,
    the wave and the conventions in the attributes."""
    import xarray as xr

    n = len(omegas)
    capy = np.conj(np.asarray(rao, complex))[:, None, :]            # exp(+i w t) -> exp(-i w t)
    states = notes.get("states") or ["settled"] * n
    unc = notes.get("uncertainty")
    data = {"RAO": (("omega", "wave_direction", "radiating_dof", "complex"), np.stack([capy.real, capy.imag], -1),
                    {"units": "m/m | rad/m", "long_name": "response per metre of wave amplitude (translations m/m, "
                                                          "rotations rad/m), Capytaine's exp(-i omega t)"}),
            "settled": ("omega", np.asarray(notes["settled"], bool).astype(np.int8),
                        {"units": "1", "long_name": "1: the run has its answer within the tolerance"}),
            "state": ("omega", np.array(states, dtype=str), {"long_name": "settled, beating, growing or short "
                                                                          "(docs/cli.md, hybrid run)"})}
    if unc is not None:
        data["uncertainty"] = (("omega", "radiating_dof"), np.asarray(unc, float),
                               {"units": "m/m | rad/m", "long_name": "95 % half-width of |RAO| (time domain)"})
    if coherence is not None:
        data["coherence"] = (("omega", "radiating_dof"), np.asarray(coherence, float),
                             {"units": "1", "long_name": "squared coherence of the wave and the motion"})
    cells = setup.inputs().get("vof_cells")
    attrs = {"way": way_name(domain, setup.model), "tank_model": setup.model,
             "fill": -1.0 if setup.fill is None else setup.fill, "vof_cells": "" if not cells else f"{cells[0]}x{cells[1]}",
             "heading_deg": float(heading_deg), "wave_amplitude_m": notes.get("amplitude", ""), "hs_m": notes.get("hs", ""),
             "conventions": "SI; ship axes x forward, y to port, z up, origin on the waterline above the case's "
                            "reference point; DOFs surge, sway, heave, roll, pitch, yaw; complex amplitudes as "
                            "Capytaine writes them (real and imaginary parts along 'complex', exp(-i omega t)); "
                            "wave_direction the direction the waves travel to, rad from +x towards +y",
             "case": str(setup.case.path)}
    coords = {"omega": ("omega", np.asarray(omegas, float), {"units": "rad/s"}),
              "wave_direction": ("wave_direction", [np.radians(heading_deg)], {"units": "rad"}),
              "radiating_dof": ("radiating_dof", list(CAPYTAINE_DOFS)), "complex": ("complex", ["re", "im"])}
    return xr.Dataset(data, coords=coords, attrs={k: v for k, v in attrs.items()})


def write_curve(out, setup, omegas, rao, coherence, heading_deg, domain, title, notes):
    """rao.csv (amplitude and phase per DOF, the coherence if any, whether each run settled, the
    wave and the VOF grid it was made with), rao.nc (the same curve as one dataset: curve_dataset),
    rao.4 (WAMIT's motion RAO file, ULEN 1 m: irf.writers.write_wamit_rao), rao.yml (an OrcaFlex
    vessel type's displacement RAOs: irf.writers.write_orcaflex_raos) and rao.png of a curve, and
    the lines that say its largest value, peaks and troughs in the DOF the tanks' plane follows:
    (lines, [png, csv, nc, rao.4, rao.yml])."""
    from hybrid.figures.plots import plot_raos

    from .compare import curve_label, tank_marks

    settled = np.asarray(notes["settled"], bool)
    amplitude, hs = notes.get("amplitude", ""), notes.get("hs", "")
    cells = setup.inputs().get("vof_cells")
    grid = f"{cells[0]}x{cells[1]}" if cells else ""
    header, rows = rao_table(omegas, rao)
    if coherence is not None:
        header += [f"{d}_coherence" for d in DOFS]
        rows = [row + list(c) for row, c in zip(rows, coherence)]
    i = 4 if plane_for_heading(heading_deg) == "longitudinal" else 3    # the DOF the VOF sections' plane follows
    states = notes.get("states") or ["settled"] * len(omegas)
    full_unc = notes.get("uncertainty")          # none for the frequency domain and multisine curves
    full_unc = np.zeros((len(omegas), 6)) if full_unc is None else np.asarray(full_unc)
    unc = np.degrees(full_unc[:, i])
    header += ["settled", "state", f"{DOFS[i]}_uncertainty_deg_per_m", "wave_amplitude_m", "hs_m", "vof_cells"]
    rows = [row + [bool(s), st, u, amplitude, hs, grid] for row, s, st, u in zip(rows, settled, states, unc)]
    csv = out / "rao.csv"
    write_csv(csv, header, rows, [None] * (len(header) - 6) + [None, None, ".3g", "g", "g", None])
    nc = out / "rao.nc"
    curve_dataset(setup, omegas, rao, coherence, heading_deg, domain, notes).to_netcdf(nc)
    four = write_wamit_rao(out / "rao.4", omegas, [heading_deg], np.asarray(rao)[:, None, :])
    orca = write_orcaflex_raos(out / "rao.yml", omegas, [heading_deg], np.asarray(rao)[:, None, :],
                               rao_origin=setup.case.reference_point, vessel=setup.case.name,
                               source=f"{way_name(domain, setup.model)}, {setup.case.path.name}")
    detail = ", ".join(filter(None, [f"VOF {cells[0]} x {cells[1]} cells" if cells else "",
                                     f"a = {amplitude:g} m" if amplitude != "" else "",
                                     f"Hs {hs:g} m" if hs != "" else "", "linear" if domain == "freq" else ""]))
    way = way_name(domain, setup.model)
    marks = tank_marks(setup.case, setup.fill, heading_deg) if setup.model in ("linear", "vof") else []
    png = plot_raos(out / "rao.png", {curve_label(way, detail, settled): (omegas, rao, settled, states, full_unc)},
                    heading_deg, marks,
                    title)
    amp = np.degrees(np.abs(rao[:, i]))
    k = int(np.argmax(amp))
    lines = [f"{way} ({detail}): {DOFS[i]} RAO maximum {amp[k]:.3f} deg/m at {omegas[k]:.3f} rad/s"
             + ("" if settled[k] else " (not settled)")]
    peaks, troughs = peaks_and_troughs(omegas, amp)
    for name, items in (("peaks", peaks), ("troughs", troughs)):
        lines.append(f"{DOFS[i]} {name}: "
                     + ("; ".join(f"{v:.3f} deg/m at {w:.3f} +- {dw:.3f} rad/s" for w, v, dw in items)
                        or "none inside the range"))
    if not settled.all():
        kinds = ", ".join(f"{states.count(k)} {k}" for k in ("beating", "growing", "short") if k in states)
        lines.append(f"{int((~settled).sum())} of {len(settled)} runs have no answer within the tolerance ({kinds}; "
                     "settled = 0 in rao.csv, hollow in rao.png; the state and uncertainty columns say how far)")
    return lines, [png, csv, nc, four, orca]
