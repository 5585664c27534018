"""`hybrid tank TANK.toml`: one vof2d tank under a prescribed motion, to CSV, HDF5 and a plot.

The TOML (every key validated):

    [tank]    breadth, height, fill_depth_m (older name fill_depth), cells = [nx, ny], walls = "no-slip" | "slip"
    [liquid]  density (kg/m^3), viscosity (m^2/s, kinematic); default fresh water
    [gas]     the same; default air
    [motion]  kind = "harmonic": dof = "sway" | "heave" | "roll", amplitude (m or rad), omega (rad/s),
              start = "inertial-rest" | "tank-rest", centre = [x, y] (roll centre, tank coordinates)
              kind = "table": file = "motion.csv" (columns t, sway, heave, roll), centre
    [run]     duration (s), output_interval (s), probes = [x, ...] (m, free-surface elevation), snapshots (count),
              pressure_probes = [[x, y], ...] (m, tank coordinates, walls included), impact_threshold_Pa,
              time_step (s, optional: the march step below; default chosen from the grid and the motion)

Time stepping. The tank marches on a fixed step of its own, and nothing about the output enters it:
output_interval only says when rows are written (it used to be the step the tank was advanced by,
capping its sub-steps, so on a coarse grid the answer depended on how often it was written). The
step is [run] time_step or, by default, the smaller of the tank's stability limits
(vof2d.Tank.stable_substep: viscous, body force and CFL at the rigid motion's speed, over one
period of the harmonic motion or the whole table) and 1/100 of the shorter of the motion's period
(max|x''| / max|x'| of each degree of freedom) and the first sloshing mode's, rounded down to 1, 2
or 5 x 10^k s: 0.01 s for cases/tank_sway.toml and for its coarser grids (10 x 8 to 100 x 70 cells).
The tank still splits a step into equal sub-steps where its CFL limit asks (that depends on the flow
alone); the motion is exact at each step's ends and linear between (vof2d.Tank.advance). A row
at a whole number of steps (0.01, 0.05 or 0.1 s on a 0.01 s step) is the solver's own state at that
step's end; a row in between (an output_interval that is not a multiple of the step, or the last
row when the duration is not: the run then marches to the first step's end beyond it) is
interpolated linearly between the two steps' ends, and its p_max columns take the sub-step peaks of
the steps that ended since the row before (a step across a row gives its peak to the next row,
the last row takes the last step's).
An output_interval finer than the step would be rows the solver never computed: it is refused,
naming the smallest interval allowed; give a smaller time_step to get finer rows (and a finer march).

Results are written as they come (HDF5 datasets grow and are flushed, the CSV is flushed line by
line), so a run that stops early leaves everything up to that point readable.
"""
from __future__ import annotations

import csv
import math
import time
from pathlib import Path

import numpy as np

from hybrid.input.case import CaseError, read_toml
from vof2d import Fluid, Tank, TankMotion
from vof2d.frame import origin_offset

from .history import Fixed, History, Series, labels, or_one

WATER = (1000.0, 1.0e-6)
AIR = (1.0, 1.48e-5)
STEPS_PER_PERIOD = 100      # default march steps per period of the motion or the first sloshing mode
MAX_STABILITY_SAMPLES = 5000


class PrescribedMotion:
    """Tank motion as functions of time: sway x(t), heave z(t) (m), roll phi(t) (rad) about a centre."""

    def __init__(self, sway, heave, roll, centre):
        self.sway, self.heave, self.roll, self.centre = sway, heave, roll, tuple(centre)

    def at(self, t):
        """TankMotion at time t; each of sway, heave, roll is a callable t, d -> d-th derivative."""
        a_c = (self.sway(t, 2), self.heave(t, 2))
        return TankMotion.about_centre(a_c, self.centre, self.roll(t, 0), self.roll(t, 1), self.roll(t, 2))

    def velocity(self, t):
        """Inertial velocity of the tank origin at t (for the impulsive 'inertial-rest' start)."""
        w = self.roll(t, 1)
        d = origin_offset(self.centre, self.roll(t, 0))
        return self.sway(t, 1) - w * d[1], self.heave(t, 1) + w * d[0]


def _harmonic(amplitude, omega):
    def f(t, d):
        return amplitude * omega**d * math.sin(omega * t + d * math.pi / 2)
    return f


def _zero(t, d):
    return 0.0


def _table(path, where):
    from scipy.interpolate import CubicSpline

    try:
        data = np.genfromtxt(path, delimiter=",", names=True, invalid_raise=True, encoding="utf-8")
    except OSError as e:
        raise CaseError(f"{where} file: cannot read {path}: {e}") from None
    except (ValueError, UnicodeDecodeError) as e:
        why = str(e).strip().splitlines()[-1] if str(e).strip() else type(e).__name__
        raise CaseError(f"{where} file {path}: not a CSV table of t, sway, heave, roll ({why})") from None
    names = data.dtype.names or ()
    for col in ("t", "sway", "heave", "roll"):
        if col not in names:
            raise CaseError(f"{where} file {path}: column {col!r} missing (need t, sway, heave, roll)")
    data = np.atleast_1d(data)
    if data.size < 4:
        raise CaseError(f"{where} file {path}: {data.size} row(s); a motion table needs at least 4 for its spline")
    for col in ("t", "sway", "heave", "roll"):
        bad = ~np.isfinite(data[col])
        if bad.any():
            raise CaseError(f"{where} file {path}: column {col!r} row {int(np.argmax(bad)) + 1} is not a finite "
                            f"number (text, NaN or inf)")
    t = data["t"]
    if np.any(np.diff(t) <= 0):
        raise CaseError(f"{where} file {path}: times must increase")
    if t[0] > 1e-12:
        raise CaseError(f"{where} file {path}: the table starts at t = {t[0]:g} s; the run starts at 0, so the "
                        "table must too (no motion is made up before its first row)")
    out = []
    for col in ("sway", "heave", "roll"):
        sp = CubicSpline(t, data[col])
        f = lambda tt, d, sp=sp: float(sp(tt, d))
        f.spline = sp                        # for sampling many times at once (march_step)
        out.append(f)
    return out, t


def _round_down(h):
    """The largest 1, 2 or 5 x 10^k (s) not above h: a step that divides the usual output intervals."""
    k = math.floor(math.log10(h))
    for m, e in ((5, k), (2, k), (1, k), (5, k - 1)):
        v = float(f"{m}e{e}")
        if v <= h * (1 + 1e-12):
            return v
    return h


def _sample(f, times, d):
    sp = getattr(f, "spline", None)
    return np.asarray(sp(times, d), float) if sp is not None else np.array([f(t, d) for t in times])


def march_step(tank, motion, times):
    """The default march step (s) of `tank` under `motion` (a PrescribedMotion), from the motion at
    `times` (s: one period of a harmonic motion, the knots and midpoints of a table): the tank's
    stability limits and STEPS_PER_PERIOD steps in the shorter of the motion's period and the first
    sloshing mode's, rounded down to 1, 2 or 5 x 10^k s. Independent of the output interval."""
    times = np.asarray(times, float)
    k1 = math.pi / tank.breadth                      # the first sloshing mode, linear theory
    period = 2 * math.pi / math.sqrt(tank.g * k1 * math.tanh(k1 * tank.fill_depth))
    for f in (motion.sway, motion.heave, motion.roll):
        v, a = np.max(np.abs(_sample(f, times, 1))), np.max(np.abs(_sample(f, times, 2)))
        if v > 0 and a > 0:
            period = min(period, 2 * math.pi * v / a)        # 2 pi / omega for a harmonic
    h = period / STEPS_PER_PERIOD
    reach = math.hypot(0.5 * tank.breadth, tank.height)
    for t in times[::max(1, math.ceil(len(times) / MAX_STABILITY_SAMPLES))]:
        speed = math.hypot(*motion.velocity(t)) + abs(motion.roll(t, 1)) * reach
        h = min(h, tank.stable_substep(motion.at(t), umax=speed))
    return _round_down(h)


def load_tank_case(path):
    path = Path(path)
    root = read_toml(path, "tank file")
    tk = root.table("tank")
    breadth = tk.get("breadth", float, positive=True)
    height = tk.get("height", float, positive=True)
    fill = tk.get_named(("fill_depth_m", "fill_depth"), float, positive=True)
    cells = tk.get("cells", list, positive=True, length=2, integer=True)
    walls = tk.get("walls", str, "no-slip", choices=("no-slip", "slip"))
    tk.done()
    if fill >= height:
        raise CaseError(f"{path}: [tank] fill_depth_m ({fill} m) must be below height ({height} m)")
    fluids = {}
    for name, (rho0, nu0) in (("liquid", WATER), ("gas", AIR)):
        t = root.table(name, None)
        fluids[name] = Fluid(t.get("density", float, rho0, positive=True), t.get("viscosity", float, nu0, positive=True))
        t.done()
    mo = root.table("motion")
    kind = mo.get("kind", str, choices=("harmonic", "table"))
    centre = mo.get("centre", list, [0.0, 0.0], length=2)
    start = "tank-rest"
    table_end = math.inf
    if kind == "harmonic":
        dof = mo.get("dof", str, choices=("sway", "heave", "roll"))
        amp = mo.get("amplitude", float, nonneg=True)
        omega = mo.get("omega", float, positive=True)
        start = mo.get("start", str, "inertial-rest", choices=("inertial-rest", "tank-rest"))
        parts = {"sway": _zero, "heave": _zero, "roll": _zero}
        parts[dof] = _harmonic(amp, omega)
        motion = PrescribedMotion(parts["sway"], parts["heave"], parts["roll"], centre)
        motion_times = np.linspace(0.0, 2 * math.pi / omega, 201)
    else:
        f = mo.get("file", str)
        (sw, hv, rl), knots = _table(path.parent / f, f"{path}: [motion]")
        motion = PrescribedMotion(sw, hv, rl, centre)
        table_end = float(knots[-1])
        motion_times = np.sort(np.concatenate([knots, 0.5 * (knots[1:] + knots[:-1])]))
    mo.done()
    run = root.table("run")
    duration = run.get("duration", float, positive=True)
    interval = run.get("output_interval", float, positive=True)
    probes = run.get("probes", list, [])
    snapshots = run.get("snapshots", int, 8, positive=True)
    pressure_probes = run.get_points("pressure_probes", breadth, height)
    threshold = run.get("impact_threshold_Pa", float, None, positive=True)
    time_step = run.get("time_step", float, None, positive=True)
    run.done()
    root.done()
    if duration > table_end + 1e-9:
        raise CaseError(f"{path}: [run] duration {duration} s is beyond the motion table's last time {table_end} s")
    if interval > duration:
        raise CaseError(f"{path}: [run] output_interval ({interval} s) exceeds the duration ({duration} s)")
    rows = duration / interval
    if abs(rows - round(rows)) > 1e-6 * rows:
        raise CaseError(f"{path}: [run] output_interval ({interval} s) does not divide the duration ({duration} s: "
                        f"{rows:.4g} intervals); give an interval that does, e.g. {duration / math.ceil(rows):.6g} s")
    for p in probes:
        if not -breadth / 2 < p < breadth / 2:
            raise CaseError(f"{path}: [run] probe at x = {p} m is outside the tank (-{breadth / 2}, {breadth / 2})")
    try:
        tank = Tank(breadth, height, fill, cells=(int(cells[0]), int(cells[1])), liquid=fluids["liquid"],
                    gas=fluids["gas"], moment_centre=tuple(centre), initial_motion=motion.at(0.0), walls=walls,
                    pressure_probes=pressure_probes)
    except ValueError as e:
        raise CaseError(f"{path}: [tank] {e}") from None
    if time_step is None:
        time_step = march_step(tank, motion, motion_times)
    _check_interval(interval, time_step, f"{path}: ")
    return {"tank": tank, "motion": motion, "start": start, "duration": duration, "interval": interval,
            "time_step": time_step, "probes": probes, "snapshots": snapshots, "impact_threshold_Pa": threshold,
            "source": path.read_text()}


def _check_interval(interval, step, where=""):
    if interval < step * (1 - 1e-9):
        raise CaseError(f"{where}[run] output_interval ({interval:g} s) is finer than the tank's time step "
                        f"({step:g} s): rows between steps would not be computed; give output_interval >= "
                        f"{step:g} s, or a smaller [run] time_step")


# the HDF5 file is written at most this often (and at the end, or when the run stops): a row at
# a time, with a resize and a flush each, was a noticeable part of `hybrid tank` on the sway tank
WRITE_EVERY_S = 1.0


def tank_series():
    """What a `hybrid tank` file records: a row per output time, and the volume fraction field at
    the snapshots (the CSV holds the same rows as columns t_s, eta_<i>_m, Fh_N_per_m, Fv_N_per_m,
    M_Nm_per_m, p_<i>_Pa, p_<i>_max_Pa, p_<i>_wet)."""
    return (Series("time", ("time",), "s", "time"),
            Series("eta", ("time", "probe"), "m", "free-surface elevation at the probes"),
            Series("horizontal_force", ("time",), "N/m", "the liquid's and gas's horizontal force on the tank, tank axes"),
            Series("vertical_force", ("time",), "N/m", "the liquid's and gas's vertical force on the tank, tank axes"),
            Series("moment", ("time",), "N m/m", "their moment about the motion's centre"),
            Series("pressure", ("time", "pressure_probe"), "Pa", "wall pressure relative to the gas at the roof's centre"),
            Series("pressure_max", ("time", "pressure_probe"), "Pa", "the largest sub-step wall pressure since the "
                                                                     "last row"),
            Series("pressure_wet", ("time", "pressure_probe"), "1", "the largest liquid volume fraction of the probe's "
                                                                    "cell since the last row"),
            Series("liquid_volume", ("time",), "m^2", "liquid volume per metre of tank length"),
            Series("kinetic_energy", ("time",), "J/m", "the fluids' kinetic energy in the tank's frame"),
            Series("snapshot_time", ("snapshot_time",), "s", "time of a snapshot of the volume fraction"),
            Series("volume_fraction", ("snapshot_time", "x", "y"), "1", "liquid volume fraction of each cell"))


def tank_axes(tank, probes):
    """The file's axes: cell centres x, y (m, tank coordinates), the probes and the pressure probes
    (named eta_<i> and p<i>, their positions beside)."""
    pts = np.asarray(tank.pressure_probes, float).reshape(-1, 2)
    return (Fixed("x", ("x",), np.asarray(tank.x_c, float), "m", "cell centre, across the tank from its centre line"),
            Fixed("y", ("y",), np.asarray(tank.y_c, float), "m", "cell centre, up from the tank's bottom"),
            labels("probe", [f"eta_{i + 1}" for i in range(len(probes))], "free-surface probe"),
            Fixed("probe_x", ("probe",), or_one(probes), "m", "the probe's position across the tank"),
            labels("pressure_probe", [f"p{i + 1}" for i in range(len(pts))], "wall pressure probe"),
            Fixed("pressure_probe_x", ("pressure_probe",), or_one(pts[:, 0]), "m", "the probe's position, x"),
            Fixed("pressure_probe_y", ("pressure_probe",), or_one(pts[:, 1]), "m", "the probe's position, y"))


def run_tank(spec, out_h5=None, out_csv=None, progress=True):
    """Run the tank case; returns the arrays written (dict). The tank marches on spec["time_step"]
    (march_step() over the run's duration if the spec has none), whatever spec["interval"] is."""
    from tqdm import tqdm

    tank, motion, probes = spec["tank"], spec["motion"], spec["probes"]
    interval, duration = spec["interval"], spec["duration"]
    step = spec.get("time_step") or march_step(tank, motion, np.linspace(0.0, duration, 2001))
    _check_interval(interval, step)
    if spec["start"] == "inertial-rest":
        tank.impulsive_start(*motion.velocity(0.0), omega=motion.roll(0.0, 1))
    n_out = int(round(duration / interval))
    n_steps = math.ceil(duration / step - 1e-9)
    snap_every = max(1, n_out // spec["snapshots"])
    n_p = len(tank.pressure_probes)
    columns = (["t_s"] + [f"eta_{i + 1}_m" for i in range(len(probes))] + ["Fh_N_per_m", "Fv_N_per_m", "M_Nm_per_m"]
               + [f"p_{i + 1}_Pa" for i in range(n_p)] + [f"p_{i + 1}_max_Pa" for i in range(n_p)]
               + [f"p_{i + 1}_wet" for i in range(n_p)])
    fcsv = open(out_csv, "w", newline="") if out_csv else None
    writer = csv.writer(fcsv) if fcsv else None
    rows = []
    history = History(out_h5, "shipslosh-tank", tank_series(), tank_axes(tank, probes),
                      attrs={"input_toml": spec["source"], "time_step_s": step}, flush_every=1 << 30)
    written = [time.perf_counter()]                  # when the file was last written
    k = 0                                            # the next row, at (k + 1) * interval
    try:
        if writer:
            writer.writerow(columns)
            fcsv.flush()
        tol = 1e-9 * step
        last = None                  # (t, row values, [volume, kinetic energy]) at the last step's end
        pending = np.full(n_p, -np.inf)      # sub-step peaks of the steps ended since the last row
        pending_wet = np.zeros(n_p)          # and the largest wetness
        for _ in tqdm(range(n_steps), desc="tank", unit="step", disable=not progress):
            t0 = tank.t
            loads = tank.advance(step, motion.at(t0), motion.at(t0 + step))
            vals = list(tank.surface_elevation(probes)) if probes else []
            vals += [loads.force_x, loads.force_y, loads.moment]
            peak = wet = np.zeros(0)
            if n_p:
                value, peak, wet = tank.take_pressures(wetness=True)
                vals += list(value)
            now = (tank.t, np.array(vals), np.array([tank.liquid_volume(), tank.kinetic_energy()]))
            while k < n_out and (k + 1) * interval <= tank.t + tol:
                t_row = (k + 1) * interval
                if abs(t_row - tank.t) <= tol or last is None:       # the solver's own state
                    v, extra = now[1], now[2]
                    p_max = np.maximum(np.maximum(pending, peak), v[len(v) - n_p:])
                    p_wet = np.maximum(pending_wet, wet)
                    peak, wet = np.full(n_p, -np.inf), np.zeros(n_p)   # given to this row
                else:                                                  # between two steps' ends
                    w = (t_row - last[0]) / (tank.t - last[0])
                    v, extra = (1 - w) * last[1] + w * now[1], (1 - w) * last[2] + w * now[2]
                    p_max = np.maximum(pending, v[len(v) - n_p:])
                    p_wet = pending_wet
                    if k == n_out - 1:                                 # the last row: no next one
                        p_max, p_wet = np.maximum(p_max, peak), np.maximum(p_wet, wet)
                pending, pending_wet = np.full(n_p, -np.inf), np.zeros(n_p)
                row = [t_row] + list(v) + list(p_max) + list(p_wet)
                rows.append(row)
                if writer:
                    writer.writerow([f"{x:.9g}" for x in row])
                    fcsv.flush()
                history.add("time", time=t_row, eta=or_one(v[:len(probes)]), horizontal_force=v[len(probes)],
                            vertical_force=v[len(probes) + 1], moment=v[len(probes) + 2], pressure=or_one(v[len(v) - n_p:]),
                            pressure_max=or_one(p_max), pressure_wet=or_one(p_wet), liquid_volume=extra[0],
                            kinetic_energy=extra[1])
                if k % snap_every == 0 or k == n_out - 1:         # the history keeps its own copy
                    history.add("snapshot_time", snapshot_time=tank.t, volume_fraction=tank.vof.c)
                if out_h5 and time.perf_counter() - written[0] > WRITE_EVERY_S:
                    history.flush()
                    written[0] = time.perf_counter()
                k += 1
            pending, pending_wet = np.maximum(pending, peak), np.maximum(pending_wet, wet)
            last = now
    finally:
        history.flush(complete=k == n_out)       # a run stopped mid-way keeps every row it made
        if fcsv:
            fcsv.close()
    rows = np.array(rows)
    kept = history.arrays()
    result = {"columns": columns, "rows": rows, "snapshots": list(kept["volume_fraction"]),
              "snapshot_times": list(kept["snapshot_time"]), "time_step": step,
              "x": tank.x_c, "y": tank.y_c, "breadth": tank.breadth, "height": tank.height,
              "pressure_probes": tank.pressure_probes, "impacts": []}
    if n_p and len(rows):
        from hybrid.analysis.impacts import impact_floor, impact_statistics

        k = len(columns) - 2 * n_p                    # the peaks, then the wetness
        result["impacts"] = impact_statistics(rows[:, 0], rows[:, k:k + n_p], [f"p_{i + 1}" for i in range(n_p)],
                                              spec.get("impact_threshold_Pa"), rows[:, k + n_p:],
                                              impact_floor(tank.liquid.density, tank.g, tank.height))
    return result


def plot_tank_run(path, result, probes):
    from hybrid.figures.plots import plt

    rows = result["rows"]
    t = rows[:, 0]
    pick = np.unique(np.linspace(0, len(result["snapshots"]) - 1, 6).round().astype(int))
    snaps = [result["snapshots"][i] for i in pick]
    times = [result["snapshot_times"][i] for i in pick]
    fig = plt.figure(figsize=(12, 7))
    ax1 = fig.add_subplot(2, 2, 1)
    for i in range(len(probes)):
        ax1.plot(t, 1e3 * rows[:, 1 + i], label=f"x = {probes[i]:g} m")
    ax1.set_xlabel("t [s]")
    ax1.set_ylabel("elevation [mm]")
    ax1.grid(alpha=0.3)
    if probes:
        ax1.legend(fontsize=8)
    ax2 = fig.add_subplot(2, 2, 2)
    pts = result.get("pressure_probes", np.zeros((0, 2)))
    n_p = len(pts)
    if n_p:                                          # the pressures, rather than the loads
        k = len(result["columns"]) - 2 * n_p
        for i in range(n_p):
            line, = ax2.plot(t, rows[:, k + i] / 1e3, lw=1.0, label=f"p{i + 1} at ({pts[i][0]:g}, {pts[i][1]:g}) m")
            ax2.plot(t, rows[:, k + n_p + i] / 1e3, lw=0.6, alpha=0.5, color=line.get_color())
        ax2.set_ylabel("pressure [kPa] (faint: sub-step peak)")
    else:
        cols = result["columns"]
        ax2.plot(t, rows[:, cols.index("Fh_N_per_m")], label="F_h [N/m]")
        ax2.plot(t, rows[:, cols.index("M_Nm_per_m")], label="M [N m/m]")
    ax2.set_xlabel("t [s]")
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=8)
    for k, (c, ts) in enumerate(zip(snaps, times)):
        ax = fig.add_subplot(2, 6, 7 + k)
        ax.imshow(c.T, origin="lower", cmap="Blues", vmin=0, vmax=1, aspect="equal",      # the tank's true shape
                  extent=(-result["breadth"] / 2, result["breadth"] / 2, 0, result["height"]))
        ax.set_title(f"t = {ts:.2f} s", fontsize=8)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
