"""Pictures of the VOF sections of a coupled run (hybrid.timedomain.frames): an animation, PNG frames, the free
surface at the instants of largest heel and largest wall pressure, and the pressure histories.

Each section is drawn in the ship's frame (the tank upright, as the solver sees it); the ship's
heel shows as the true horizontal through the still-water level (dashed) and in the title. The
pressure probes are dots coloured by the row's sub-step peak pressure.
"""
from __future__ import annotations

import math

import numpy as np

from .plots import plt


def _sides(info):
    return ("starboard", "port") if info.plane == "transverse" else ("aft", "fore")


def draw_section(ax, info, c, heel, pressure=None, vmax=None):
    b, hgt = info.breadth, info.height
    ax.imshow(np.asarray(c, float).T, origin="lower", cmap="Blues", vmin=0.0, vmax=1.0, interpolation="nearest",
              extent=(-b / 2, b / 2, 0.0, hgt))
    xs = np.array([-b / 2, b / 2])
    ax.plot(xs, info.fill_depth - math.tan(heel) * xs, "k--", lw=0.8)      # the horizontal, seen from the ship
    pts = info.pressure_probes
    if len(pts) and pressure is not None:
        p = pressure[info.first_probe:info.first_probe + len(pts)] / 1e3
        ax.scatter(pts[:, 0], pts[:, 1], c=p, cmap="inferno", vmin=0.0, vmax=vmax, s=28, edgecolors="k",
                   linewidths=0.5, clip_on=False, zorder=3)
        for k, (x, y) in enumerate(pts):
            ax.annotate(f"p{k + 1}", (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6)
    ax.set_xlim(-b / 2, b / 2)
    ax.set_ylim(0.0, hgt)
    ax.set_aspect("equal")
    left, right = _sides(info)
    ax.set_xlabel(f"{left}  <-  m  ->  {right}", fontsize=7)
    ax.tick_params(labelsize=6)


def _heel_name(info):
    return "roll" if info.plane == "transverse" else "pitch"


def _heel_deg(info, heel):
    """The ship's angle the section's heel is: roll, or pitch (= -heel: the bow down is a positive heel)."""
    return math.degrees(heel if info.plane == "transverse" else -heel)


def _pressure_scale(frames):
    ps = [f.pressure for f in frames if f is not None and f.pressure.size]
    return max(1e-3, max((float(np.max(p)) for p in ps), default=0.0) / 1e3)


def plot_extremes(png, frames, title=""):
    """The free surface of every section at the instant of the largest heel, and each section at the
    instant of its own largest wall pressure."""
    n = len(frames.sections)
    rows = []
    if frames.largest_heel is not None:
        rows.append((f"largest {_heel_name(frames.sections[0])}", [frames.largest_heel] * n))
    if any(f is not None for f in frames.largest_pressure):
        rows.append(("its largest wall pressure", list(frames.largest_pressure)))
    vmax = _pressure_scale([f for _, fs in rows for f in fs])
    fig, axes = plt.subplots(len(rows), n, figsize=(4.2 * n, 3.9 * len(rows)), squeeze=False)
    for r, (what, picks) in enumerate(rows):
        for k, (info, f) in enumerate(zip(frames.sections, picks)):
            if f is None:
                axes[r, k].set_axis_off()
                continue
            draw_section(axes[r, k], info, f.c[k], f.heel, f.pressure, vmax)
            peak = ""
            if f.pressure.size and len(info.pressure_probes):
                p = f.pressure[info.first_probe:info.first_probe + len(info.pressure_probes)]
                peak = f", p{int(np.argmax(p)) + 1} {np.max(p) / 1e3:.4g} kPa"
            axes[r, k].set_title(f"{info.name}: {what}\nt = {f.t:.1f} s, {_heel_name(info)} "
                                 f"{_heel_deg(info, f.heel):.2f} deg{peak}", fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def _frame_figure(frames):
    n = len(frames.sections)
    fig = plt.figure(figsize=(4.2 * n, 4.6))
    grid = fig.add_gridspec(2, n, height_ratios=[3.2, 1.0])
    axes = [fig.add_subplot(grid[0, k]) for k in range(n)]
    hist = fig.add_subplot(grid[1, :])
    return fig, axes, hist


def _draw_frame(frames, f, axes, hist, vmax, kept):
    for ax in axes:
        ax.clear()
    for k, info in enumerate(frames.sections):
        draw_section(axes[k], info, f.c[k], f.heel, f.pressure, vmax)
        axes[k].set_title(f"{info.name}, t = {f.t:.1f} s, {_heel_name(info)} {_heel_deg(info, f.heel):+.2f} deg",
                          fontsize=8)
    hist.clear()
    info = frames.sections[0]
    hist.plot([g.t for g in kept], [_heel_deg(info, g.heel) for g in kept], lw=0.8)
    hist.plot([f.t], [_heel_deg(info, f.heel)], "ro", ms=4)
    hist.set_ylabel(f"{_heel_name(frames.sections[0])} [deg]", fontsize=7)
    hist.set_xlabel("t [s]", fontsize=7)
    hist.tick_params(labelsize=6)
    hist.grid(alpha=0.3)


def write_animation(path, frames, fps=12):
    """An animation of the kept frames: MP4 if ffmpeg is on the machine and path ends in .mp4, else a
    GIF (Pillow). Returns the path written."""
    from pathlib import Path

    from matplotlib import animation

    kept = list(frames.recent)
    if not kept:
        raise ValueError("no frames were kept: the run had no VOF tank")
    path = Path(path)
    if path.suffix == ".mp4" and not animation.writers.is_available("ffmpeg"):
        path = path.with_suffix(".gif")
    writer = animation.FFMpegWriter(fps=fps) if path.suffix == ".mp4" else animation.PillowWriter(fps=fps)
    vmax = _pressure_scale(kept)
    fig, axes, hist = _frame_figure(frames)
    anim = animation.FuncAnimation(fig, lambda i: _draw_frame(frames, kept[i], axes, hist, vmax, kept),
                                   frames=len(kept))
    anim.save(path, writer=writer, dpi=80)
    plt.close(fig)
    return path


def write_snapshots(stem, frames, count):
    """count PNG frames spread evenly over the kept frames: STEM_frame_01.png, ...; their paths."""
    kept = list(frames.recent)
    picks = np.unique(np.linspace(0, len(kept) - 1, min(count, len(kept))).round().astype(int))
    vmax = _pressure_scale(kept)
    out = []
    for n, i in enumerate(picks):
        fig, axes, hist = _frame_figure(frames)
        _draw_frame(frames, kept[i], axes, hist, vmax, kept)
        fig.tight_layout()
        png = f"{stem}_frame_{n + 1:02d}.png"
        fig.savefig(png, dpi=100)
        plt.close(fig)
        out.append(png)
    return out


def plot_pressures(png, history, title="", settled_from=None):
    """The pressure probes' histories (kPa): each row's value, and faint the largest sub-step value
    since the row before; one panel per tank. Probes that never rise above 2 % of their tank's
    largest (the gas, a dry roof) are named in the panel, not drawn on top of each other near 0.
    settled_from (s): where the analysed, settled part of the run begins (shaded before it)."""
    names = history["pressure_names"]
    tank_of = [n.rsplit("_", 1)[0] for n in names]
    tanks = list(dict.fromkeys(tank_of))
    fig, axes = plt.subplots(len(tanks), 1, figsize=(9, 2.8 * len(tanks)), sharex=True, squeeze=False)
    t = history["time"]
    for ax, tank in zip(axes[:, 0], tanks):
        mine = [i for i, n in enumerate(tank_of) if n == tank]
        top = max(float(np.max(np.abs(history["pressure_max"][:, i]))) for i in mine)
        dry = []
        for i in mine:
            probe = names[i].rsplit("_", 1)[1]
            if np.max(np.abs(history["pressure_max"][:, i])) < 0.02 * top:
                dry.append(probe)
                continue
            line, = ax.plot(t, history["pressure"][:, i] / 1e3, lw=0.8, label=probe)
            ax.plot(t, history["pressure_max"][:, i] / 1e3, lw=0.5, alpha=0.45, color=line.get_color())
        if settled_from is not None and settled_from > t[0]:
            ax.axvspan(t[0], settled_from, color="0.9", zorder=0, label="transient")
        ax.set_ylabel(f"{tank}: p (kPa)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=5, title=(f"{', '.join(dry)} below {0.02 * top / 1e3:.2g} kPa: not drawn"
                                            if dry else None), title_fontsize=7)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(title + " (faint: sub-step peak; gauge: the gas at the roof's centre)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def write_run_pictures(out, result, title, *, plot=False, animate=False, snapshots=0):
    """The figures `hybrid run` writes beside its HDF5 file `out`: with plot, the time histories (and
    the pressure histories if the tanks have probes); with animate, the animation (MP4 where ffmpeg
    is, else GIF), the pressure histories and the extremes figure; with snapshots N, N PNG frames.
    Returns the paths written."""
    from matplotlib import animation

    paths = []
    has_p = bool(result.pressures)
    if plot:
        paths.append(result.plot(out.with_suffix(".png"), title))
    if (plot or animate) and has_p:
        paths.append(plot_pressures(out.with_name(out.stem + "_pressure.png"), result.history, title,
                                    settled_from=getattr(result, "analysed_from", None)))
    if animate:
        ext = ".mp4" if animation.writers.is_available("ffmpeg") else ".gif"
        paths.append(write_animation(out.with_suffix(ext), result.frames))
        paths.append(plot_extremes(out.with_name(out.stem + "_extremes.png"), result.frames, title))
    if snapshots:
        paths += write_snapshots(str(out.with_suffix("")), result.frames, snapshots)
    return paths
