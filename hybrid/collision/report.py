"""Collision runs to files: one HDF5 per test and model (written whole, then renamed, so a
sweep stopped part way keeps every finished test and a rerun skips them), the table of
results (CSV and printed), the measured sloshing decrement and the figures."""
from __future__ import annotations

import json
import logging
from pathlib import Path

import h5py
import numpy as np

from hybrid.timedomain.history import History, Series, labels, or_one

from .case import dry_twin
from .run import CollisionResult

COLUMNS = ("test", "E_D_J", "E_D_over_E_K0", "max_penetration_m", "first_peak_force_N", "first_peak_duration_s")
EXTRA = ("tank_model", "minorsky", "contacts", "E_K0_J", "mass_ratio", "log_decrement")
SERIES = (("t", "s"), ("force", "N"), ("penetration", "m"), ("E_D", "J"), ("u_striking", "m/s"),
          ("u_struck", "m/s"), ("energy", "J"), ("momentum", "kg m/s"))


def result_file(out, case, test, model, duration=None):
    """(words, provenance, path) of a test's result: the file says what it is in words, then the
    key of everything that made it (hybrid.studies.provenance)."""
    from hybrid.studies.provenance import collision_provenance

    words = f"{test.name}_{model}" if duration is None else f"{test.name}_{model}_{duration:g}s"
    prov = collision_provenance(case, test, model, duration)
    return words, prov, Path(out) / f"{words}_{prov.key}.h5"


def _series():
    units = dict(SERIES)
    longs = {"time": "time from the start of the test", "force": "contact force", "penetration": "penetration of the bulb",
             "E_D": "work of the contact force over the penetration", "u_striking": "the striking ship's surge speed",
             "u_struck": "the struck ship's sway speed",
             "energy": "ships, liquid, springs, E_D and the sloshing dissipation",
             "momentum": "along the striking ship's initial course"}
    return tuple(Series(FILE_NAMES.get(n, n), ("time",), units[n], longs[FILE_NAMES.get(n, n)]) for n, _ in SERIES) + (
        Series("slosh", ("time", "slosh_column"), "m", "the sloshing modes' displacements (linear tanks) or the "
                                                       "sections' free-surface probes (vof)"),)


FILE_NAMES = {"t": "time"}         # the result's t is the file's time dimension


def save_result(path, res: CollisionResult, inputs: dict, prov):
    """The test's time histories through the runs' one writer (hybrid.timedomain.history), written
    whole as PATH.part and renamed, so xarray.open_dataset(path) reads a finished test."""
    history = History(path, "shipslosh-collision", _series(), (labels("slosh_column", res.slosh_names),),
                      inputs=inputs, atomic=True,
                      attrs={"row": json.dumps(res.row(), default=float), "E_K0_J": res.E_K0, "minorsky": res.minorsky,
                             "settings": json.dumps(res.settings, default=float),
                             "provenance": json.dumps(prov.to_json())})
    slosh = np.asarray(res.slosh, float).reshape(len(res.t), -1)
    for k in range(len(res.t)):
        history.add("time", **{FILE_NAMES.get(n, n): getattr(res, n)[k] for n, _ in SERIES},
                    slosh=or_one(slosh[k]))
    history.flush(complete=True)


def load_result(path) -> CollisionResult | None:
    """A finished test's result, or None if the file is missing or incomplete (a damaged file:
    with a one-line warning). Files written before the one writer (time as "t", the slosh
    columns' names in an attribute) read too."""
    path = Path(path)
    if not path.exists():
        return None
    try:
        with h5py.File(path, "r") as h:
            if not h.attrs.get("complete", False):
                return None
            row = json.loads(h.attrs["row"])
            data = {name: h[FILE_NAMES.get(name, name) if FILE_NAMES.get(name, name) in h else name][...]
                    for name, _ in SERIES}
            if "slosh_column" in h:
                names = tuple(n.decode() for n in h["slosh_column"][()] if n)
            else:
                names = tuple(x for x in h["slosh"].attrs["columns"].split(",") if x)
            slosh = h["slosh"][...][:, :len(names)]
            return CollisionResult(row["test"], row["tank_model"], float(h.attrs["E_K0_J"]), float(h.attrs["minorsky"]),
                                   slosh=slosh, slosh_names=names, settings=json.loads(h.attrs["settings"]), **data)
    except (OSError, KeyError, ValueError) as e:
        logging.getLogger("hybrid").warning("%s is damaged (%s): running it again", path, e)
        return None


def table_rows(results, case):
    rows = []
    for r in results:
        test = case.test(r.test)
        row = r.row()
        dec = r.settings.get("log_decrement") or []
        row.update(E_K0_J=r.E_K0, mass_ratio=test.mass / case.struck.mass,
                   log_decrement=float(np.mean(dec)) if r.tank_model == "linear" and len(dec) else float("nan"))
        rows.append(row)
    return rows


def write_table(path, rows):
    from hybrid.timedomain.results import write_csv

    cols = COLUMNS + EXTRA
    return write_csv(path, cols, [[row[c] if isinstance(row[c], str) else float(row[c]) for c in cols] for row in rows],
                     [".6g"] * len(cols))


def format_table(rows):
    head = f"{'test':8s} {'model':7s} {'E_D (J)':>8s} {'E_D/E_K0':>9s} {'Minorsky':>9s} {'pen (mm)':>9s} " \
           f"{'F1 (N)':>7s} {'T1 (s)':>7s} {'contacts':>8s}"
    lines = [head]
    for r in rows:
        lines.append(f"{r['test']:8s} {r['tank_model']:7s} {r['E_D_J']:8.3f} {r['E_D_over_E_K0']:9.4f} {r['minorsky']:9.4f} "
                     f"{1e3 * r['max_penetration_m']:9.2f} {r['first_peak_force_N']:7.1f} {r['first_peak_duration_s']:7.3f} "
                     f"{r['contacts']:8d}")
    return "\n".join(lines)


def wet_to_dry(rows):
    """(wet test, dry twin, E_D wet / E_D dry, (E_D/E_K0) wet / dry) for the pairs in rows."""
    by = {r["test"]: r for r in rows}
    out = []
    for r in rows:
        twin = dry_twin(r["test"])
        if twin in by:
            d = by[twin]
            out.append((r["test"], twin, r["E_D_J"] / d["E_D_J"], r["E_D_over_E_K0"] / d["E_D_over_E_K0"]))
    return out


def plot_pair(path, wet: CollisionResult, dry: CollisionResult | None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for r, style in ((wet, "-"), (dry, "--")):
        if r is None:
            continue
        lab = f"{r.test} ({r.tank_model})"
        ax[0].plot(r.t, r.force, style, label=lab)
        ax[1].plot(1e3 * r.penetration, r.force, style, label=lab)
    ax[0].set_xlim(0, min(1.0, wet.t[-1]))
    deepest = max(r.max_penetration for r in (wet, dry) if r is not None)
    ax[1].set_xlim(-0.1e3 * deepest, 1.05e3 * deepest)        # the ships' separation after contact is not of interest
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel("contact force (N)")
    ax[1].set_xlabel("penetration (mm)")
    ax[1].set_ylabel("contact force (N)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend()
    fig.suptitle("Contact force: wet test and its dry twin")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_energy_ratio(path, rows, case):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .run import minorsky_ratio

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    marks = {"rigid": ("s", "dry (fixed masses)"), "linear": ("o", "wet, linear sloshing"), "vof": ("^", "wet, VOF tanks")}
    for model, (m, lab) in marks.items():
        sel = [r for r in rows if r["tank_model"] == model]
        if sel:
            ax.plot([r["mass_ratio"] for r in sel], [r["E_D_over_E_K0"] for r in sel], m, label=lab, alpha=0.8)
    ratios = np.array(sorted({r["mass_ratio"] for r in rows}))
    if ratios.size:
        mk = [minorsky_ratio(case.striking_for(case.test(r["test"])), case.struck) for r in rows]
        mr = [r["mass_ratio"] for r in rows]
        order = np.argsort(mr)
        ax.plot(np.array(mr)[order], np.array(mk)[order], "k-", lw=1, label="Minorsky, eq. (1)")
    ax.set_xlabel("mass ratio m_A / m_B")
    ax.set_ylabel("E_D / E_K0")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
