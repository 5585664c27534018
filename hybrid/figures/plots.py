"""Figures a naval architect would rather look at than read. Agg backend: no screen needed."""
from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from irf import DOFS  # noqa: E402


def _units(i, j, quantity):
    """SI units of an entry: 0, 1 or 2 rotational indices."""
    n_rot = (i >= 3) + (j >= 3)
    length = ("", " m", " m^2")[n_rot]
    return {"A": f"kg{length}", "B": f"kg{length}/s", "K": f"kg{length}/s^2"}[quantity]


def _finish(ax, title, xlabel, legend):
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=8)


def plot_radiation(path, db, model, entries=((3, 3), (1, 1), (2, 2), (1, 3))):
    """K(t) with and without the tail correction; A(w) and B(w) rebuilt against the BEM input."""
    n = len(entries)
    fig, axes = plt.subplots(3, n, figsize=(4.2 * n, 9.5), squeeze=False)
    t = model.t
    t_show = t <= min(t[-1], 120.0)
    for c, (i, j) in enumerate(entries):
        label = f"{DOFS[i]}-{DOFS[j]}"
        ax = axes[0, c]
        for name, style in (("none", ":"), ("kim", "-"), ("fit", "--")):
            ax.plot(t[t_show], model.kernels[name][t_show, i, j], style,
                    label={"none": "no correction", "kim": "Kim (w^-2 tail)", "fit": "fitted tail"}[name])
        _finish(ax, f"K {label} [{_units(i, j, 'K')}]", "t [s]", c == 0)
        for row, (name, bem, rebuilt) in enumerate((
                ("A", db.added_mass, model.roundtrip.added_mass),
                ("B", db.radiation_damping, model.roundtrip.radiation_damping)), start=1):
            ax = axes[row, c]
            ax.plot(db.omega, bem[:, i, j], "o", ms=3, label="BEM")
            ax.plot(db.omega, rebuilt[:, i, j], "-", label="from K(t)")
            if name == "A":
                ax.axhline(model.added_mass_inf[i, j], color="k", lw=0.8, ls="--", label="A(inf)")
            _finish(ax, f"{name} {label} [{_units(i, j, name)}]", "omega [rad/s]", c == 0)
    fig.suptitle(f"{db.name}: retardation functions (correction: {model.correction}) and round trip")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# one colour per way of computing an RAO, in every figure (hybrid.studies.curves.way_name gives the names)
WAY_COLOURS = {"FD no tanks": "0.55", "FD frozen": "k", "FD linear": "C0", "TD no tanks": "C7", "TD frozen": "C5",
               "TD linear": "C1", "TD VOF": "C3", "TD linear multisine": "C9", "TD VOF multisine": "C2"}


def way_colour(label):
    """The colour of the way a curve's label begins with (the longest such name), else None."""
    ways = [w for w in WAY_COLOURS if label == w or label.startswith(w + " ")]
    return WAY_COLOURS[max(ways, key=len)] if ways else None


def plot_raos(path, curves, heading_deg, marks=(), title="", dofs=None):
    """RAO amplitudes (m/m, deg/m). curves: {label: (omega, rao (n, 6)[, settled (n,) bool[, states,
    uncertainty (n, 6)]])}, each in its way's colour (WAY_COLOURS, by the label's first words), the
    points of runs without their answer drawn hollow with their uncertainty as an error bar (the
    label should say how many); marks: frequencies to mark (tank natural
    frequencies), as (omega, label); dofs: default those the heading excites."""
    if dofs is None:
        beam = abs(math.sin(math.radians(heading_deg))) > 0.7
        dofs = (1, 2, 3) if beam else (0, 2, 4)
    fig, axes = plt.subplots(1, len(dofs), figsize=(4.2 * len(dofs) if len(dofs) > 1 else 7.2, 4.4), squeeze=False)
    axes = axes[0]
    for ax, i in zip(axes, dofs):
        scale, unit = (180.0 / np.pi, "deg/m") if i >= 3 else (1.0, "m/m")
        for label, (w, r, *settled) in curves.items():
            style = "o-" if len(w) < 25 else "-"
            amp = scale * np.abs(np.asarray(r)[:, i])
            line, = ax.plot(w, amp, style, ms=3, label=label, color=way_colour(label))
            if settled and not np.all(settled[0]):
                off = ~np.asarray(settled[0], bool)
                ax.plot(np.asarray(w)[off], amp[off], "o", ms=6, mfc="white", mec=line.get_color())
                if len(settled) >= 3:
                    unc = scale * np.asarray(settled[2], float)[off, i]
                    ok = np.isfinite(unc)
                    ax.errorbar(np.asarray(w)[off][ok], amp[off][ok], yerr=unc[ok], fmt="none", capsize=2,
                                ecolor=line.get_color(), lw=0.8)
        for w0, lab in marks:
            ax.axvline(w0, color="0.6", lw=0.8, ls="--")
            ax.text(w0, ax.get_ylim()[1] * 0.95, lab, rotation=90, fontsize=7, va="top", ha="right", color="0.4")
        ax.set_ylim(bottom=0)
        ax.set_ylabel(f"{DOFS[i]} amplitude per wave amplitude ({unit})")
        _finish(ax, f"{DOFS[i]} RAO ({unit})", "wave frequency omega (rad/s)", legend=(i == dofs[0]))
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def plot_run(path, h, title=""):
    """Time histories of one coupled run: wave, sway, heave, roll, and the tanks' excess roll moment."""
    t = h["time"]
    fig, axes = plt.subplots(4, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(t, h["eta"], lw=0.8)
    axes[0].set_ylabel("wave (m)")
    axes[1].plot(t, h["x"][:, 1], lw=0.8, label="sway")
    axes[1].plot(t, h["x"][:, 2], lw=0.8, label="heave")
    axes[1].set_ylabel("m")
    axes[1].legend(fontsize=8)
    axes[2].plot(t, np.degrees(h["x"][:, 3]), lw=0.8)
    axes[2].set_ylabel("roll (deg)")
    loads = h["tank_load"]
    for k in range(loads.shape[1]):
        axes[3].plot(t, loads[:, k, 3], lw=0.8, label=f"tank {k}")
    axes[3].set_ylabel("tank roll moment (N m)")
    axes[3].set_xlabel("t (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
