"""The figures of a sea state a report carries: the target and realised wave spectra with the
response spectrum against |RAO|^2 S; the cycle maxima's exceedance on Rayleigh paper with the
fits; the seeds' maxima on Gumbel paper; the MPM against the number of seeds; the return level
against the duration; the impact rate per probe."""
from __future__ import annotations

import math

import numpy as np
from scipy import signal, stats

from hybrid.analysis.extremes import cycles, samples, statistics

from .plots import plt

RETURN_HOURS = (0.5, 1.0, 2.0, 3.0, 5.0, 10.0)
ROUTES = (("rayleigh", "Rayleigh (std, tz)"), ("weibull", "Weibull (cycle maxima)"),
          ("gpd", "GPD (declustered peaks)"), ("gumbel", "Gumbel (seeds' maxima)"))


def finish(fig, path, axes=(), legend=8, grid="major"):
    """Grid and legend on each of axes, then the figure written to path and closed: path."""
    for ax in axes:
        ax.grid(alpha=0.3, which=grid)
        ax.legend(fontsize=legend)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _welch(x, dt):
    f, p = signal.welch(x, fs=1.0 / dt, nperseg=min(len(x), int(round(1024.0 / dt))))
    return 2 * math.pi * f, p / (2 * math.pi)          # rad/s, unit^2 s/rad


def plot_spectra(path, records, sea, spectra, quantity, title=""):
    w_fd, s_fd = spectra
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    ws, ps = zip(*(_welch(e, records.dt) for e in records.eta))
    a.plot(ws[0], np.mean(ps, axis=0), label=f"realised ({len(ps)} seeds, Welch)")
    a.plot(w_fd, sea.density(w_fd), "k--", label=f"target {sea.words()}")
    a.set(xlim=(0, w_fd[-1]), xlabel="omega (rad/s)", ylabel="S (m^2 s/rad)", title="wave at the origin")
    ws, ps = zip(*(_welch(x, records.dt) for x in records.series[quantity]))
    from irf import DOFS

    k = [f"{d}_" for d in DOFS].index(quantity.split("_")[0] + "_")
    b.plot(ws[0], np.mean(ps, axis=0), label="time domain")
    b.plot(w_fd, s_fd[:, k], "k--", label="|RAO|^2 S, frequency domain (linear tanks)")
    b.set(xlim=(0, w_fd[-1]), xlabel="omega (rad/s)", ylabel=f"S ({records.units[quantity]}^2 s/rad)",
          title=quantity)
    fig.suptitle(title, fontsize=10)
    return finish(fig, path, (a, b))


def plot_exceedance(path, records, row, duration, title=""):
    """Cycle maxima on Rayleigh paper: sqrt(-2 ln P(exceed)) against the maximum, where a Rayleigh
    law is a straight line through the origin of slope 1 / std."""
    y = np.concatenate([cycles(x - row.mean)[1] for x in records.series[row.quantity]])
    y = np.sort(y[y > 0])[::-1]
    p = np.arange(1, y.size + 1) / (y.size + 1)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(y + row.mean, np.sqrt(-2 * np.log(p)), ".", ms=2, label=f"cycle maxima ({y.size})")
    grid = np.linspace(0, max(y.max(), row.mpm_rayleigh - row.mean) * 1.1, 200)
    ax.plot(grid + row.mean, grid / row.std, "k-", lw=1, label="Rayleigh (std)")
    c, _, scale = stats.weibull_min.fit(y, floc=0.0)
    ax.plot(grid + row.mean, np.sqrt(2 * (grid / scale) ** c), "C1-", lw=1, label=f"Weibull fit (shape {c:.2f})")
    n_cycles = duration / row.tz_s
    ax.axhline(math.sqrt(2 * math.log(n_cycles)), color="0.5", ls=":", lw=1, label=f"one cycle in {duration / 3600:.3g} h")
    for k, (route, name) in enumerate(ROUTES):
        v, lo, hi = (getattr(row, f"mpm_{route}{s}") for s in ("", "_lo", "_hi"))
        if math.isfinite(v):
            ax.errorbar([v], [math.sqrt(2 * math.log(n_cycles)) - 0.12 * k], xerr=[[v - lo], [hi - v]] if math.isfinite(lo)
                        else None, fmt="o", ms=4, color=f"C{k + 2}", capsize=3, label=f"MPM {name}")
    ax.set(xlabel=f"{row.quantity} ({row.unit})", ylabel="sqrt(-2 ln P(exceedance))", title=title or row.quantity)
    return finish(fig, path, [ax], legend=7)


def plot_gumbel(path, records, row, title=""):
    parts, _ = samples(records.series[row.quantity])           # the maxima the row's Gumbel route fitted
    m = np.sort([x.max() for x in parts])
    f = np.arange(1, m.size + 1) / (m.size + 1)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(m, -np.log(-np.log(f)), "o", label=f"the samples' maxima ({m.size})")
    if np.ptp(m) > 0:
        loc, scale = stats.gumbel_r.fit(m)
        g = np.linspace(m.min() - scale, m.max() + scale, 50)
        ax.plot(g, (g - loc) / scale, "k-", lw=1, label=f"Gumbel fit (loc {loc:.3g}, scale {scale:.3g})")
    ax.axvline(row.mpm_gumbel, color="C3", ls="--", lw=1, label=f"MPM over the duration {row.mpm_gumbel:.4g}")
    ax.set(xlabel=f"maximum of {row.quantity} ({row.unit}) over {records.analysed_s * len(records.cpu_s) / m.size:.0f} s",
           ylabel="-ln(-ln F)",
           title=title or row.quantity)
    return finish(fig, path, [ax])


def plot_mpm_vs_seeds(path, records, quantity, duration, title=""):
    recs = records.series[quantity]
    ns = list(range(2, len(recs) + 1))
    rows = [statistics(quantity, records.units[quantity], recs[:n], records.dt, duration) for n in ns]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (route, name) in enumerate(ROUTES):
        v = np.array([[getattr(r, f"mpm_{route}{s}") for s in ("", "_lo", "_hi")] for r in rows])
        x = np.array(ns) + 0.08 * (k - 1.5)
        ax.errorbar(x, v[:, 0], yerr=[v[:, 0] - v[:, 1], v[:, 2] - v[:, 0]], fmt="o-", ms=3, capsize=2, label=name)
    ax.set(xlabel="seeds (with fewer than 5, each cut into blocks)", ylabel=f"MPM of {quantity} ({records.units[quantity]})",
           title=title or f"MPM over {duration / 3600:.3g} h against the seeds")
    return finish(fig, path, [ax])


def plot_return_level(path, records, quantity, title=""):
    rows = [statistics(quantity, records.units[quantity], records.series[quantity], records.dt, 3600.0 * h)
            for h in RETURN_HOURS]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (route, name) in enumerate(ROUTES):
        v = np.array([[getattr(r, f"mpm_{route}{s}") for s in ("", "_lo", "_hi")] for r in rows])
        ax.plot(RETURN_HOURS, v[:, 0], "o-", ms=3, color=f"C{k}", label=name)
        ax.fill_between(RETURN_HOURS, v[:, 1], v[:, 2], color=f"C{k}", alpha=0.15)
    ax.set_xscale("log")
    ax.set(xlabel="duration (h)", ylabel=f"MPM of {quantity} ({records.units[quantity]})",
           title=title or "return level against the duration (95 % bands)")
    return finish(fig, path, [ax], grid="both")


def plot_impacts(path, rows, title=""):
    fig, ax = plt.subplots(figsize=(8, 4))
    names = [r["probe"] for r in rows]
    v = np.array([[r["per_hour"], r["per_hour_lo"], r["per_hour_hi"]] for r in rows])
    ax.bar(names, v[:, 0], yerr=[v[:, 0] - v[:, 1], v[:, 2] - v[:, 0]], capsize=3, color="C0")
    ax.set(ylabel="impacts per hour (95 %, Poisson)", title=title or "impact rate per probe")
    ax.tick_params(axis="x", rotation=45)
    ax.grid(alpha=0.3, axis="y")
    return finish(fig, path)
