"""The `hybrid` command line: one subcommand per job, each on a case file."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from irf import DOFS

from .case import CaseError, load_case


def _out_dir(case, out):
    d = Path(out) if out else Path("results") / case.name
    d.mkdir(parents=True, exist_ok=True)
    return d


def cmd_bem(args):
    from .bem import bem_database

    case = load_case(args.case)
    db, path, computed = bem_database(case, force=args.force, progress=not args.quiet)
    m = db.meta
    print(f"hull panels {m.get('hull_panels')}, lid panels {m.get('lid_panels')}, "
          f"bilge radius {float(m.get('bilge_radius_m', 'nan')):.3f} m")
    print(f"displacement {db.displaced_volume:.1f} m^3 (case: {case.hull.displacement:.1f}), "
          f"GM {float(m.get('gm_transverse_m', 'nan')):.3f} m")
    print(f"BEM wall time {float(m.get('bem_wall_time_s', 'nan')):.1f} s "
          f"({float(m.get('bem_seconds_per_frequency', 'nan')):.2f} s per frequency)"
          + ("" if computed else " [cached: no BEM work done now]"))
    print(path)


def cmd_irf(args):
    from .bem import bem_database
    from .plots import plot_radiation
    from .radiation import build_radiation_model, save_radiation_model, summary_lines

    case = load_case(args.case)
    db, _, _ = bem_database(case, progress=not args.quiet)
    correction = case.irf.correction if args.correction is None else (
        None if args.correction == "none" else args.correction)
    model = build_radiation_model(db, correction=correction, t_max=case.irf.t_max, dt=case.irf.dt,
                                  added_mass_inf=case.irf.added_mass_inf)
    for line in summary_lines(db, model):
        print(line)
    out = _out_dir(case, args.out)
    h5 = save_radiation_model(out / "irf.h5", db, model)
    png = plot_radiation(out / "irf.png", db, model)
    print(png)
    print(h5)


def cmd_tank(args):
    from vof2d import TankError

    from .tankrun import load_tank_case, plot_tank_run, run_tank

    spec = load_tank_case(args.tank)
    out = Path(args.out) if args.out else Path("results") / "tank" / (Path(args.tank).stem + ".h5")
    out.parent.mkdir(parents=True, exist_ok=True)
    t = spec["tank"]
    print(f"tank {t.breadth:g} x {t.height:g} m, fill {t.fill_depth:g} m, {t.n0} x {t.n1} cells, "
          f"{spec['duration']:g} s")
    try:
        result = run_tank(spec, out, args.csv, progress=not args.quiet)
    except TankError as e:
        print(f"error: {e}; results up to the failure are in {out}", file=sys.stderr)
        return 3
    v = result["rows"]
    print(f"liquid volume drift {abs(t.liquid_volume() - t.volume0) / t.volume0:.2e}, "
          f"max |F_h| {abs(v[:, -3]).max():.4g} N/m, max |M| {abs(v[:, -1]).max():.4g} N m/m")
    if args.plot:
        print(plot_tank_run(out.with_suffix(".png"), result, spec["probes"]))
    if args.csv:
        print(args.csv)
    print(out)
    return 0


def _omega_grid(text):
    try:
        start, stop, n = text.split(":")
        start, stop, n = float(start), float(stop), int(n)
    except ValueError:
        raise CaseError(f"--omega {text!r}: give START:STOP:N in rad/s, e.g. 0.3:1.2:19") from None
    if not (0 < start < stop) or n < 2:
        raise CaseError(f"--omega {text!r}: need 0 < START < STOP and N >= 2")
    return np.linspace(start, stop, n)


def _setup(args, case):
    from .setup import Setup

    try:
        return Setup.build(case, args.fill, args.tank, damping_ratio=getattr(args, "tank_damping", None),
                           gamma=getattr(args, "gamma", None))
    except ValueError as e:
        raise CaseError(str(e)) from None


def cmd_run(args):
    from .plots import plot_run
    from .runs import run_regular
    from .setup import plane_for_heading

    case = load_case(args.case)
    setup = _setup(args, case)
    fill_tag = "" if setup.fill is None else f"_fill{100 * setup.fill:.0f}"
    out = Path(args.out) if args.out else (_out_dir(case, None) / f"run_{setup.model}{fill_tag}_h{args.heading:.0f}_w{args.omega:.4f}.h5")
    out.parent.mkdir(parents=True, exist_ok=True)
    fill = "" if setup.fill is None else f", fill {100 * setup.fill:.0f} %"
    print(f"{case.name}: omega {args.omega:g} rad/s, heading {args.heading:g} deg, tanks {setup.model}{fill}, "
          f"dt {setup.time_step(args.omega):.4g} s")
    from tqdm import tqdm

    bar = tqdm(desc="steps", unit="step", disable=args.quiet)
    try:
        res = run_regular(setup, args.omega, amplitude=args.amplitude, heading_deg=args.heading, path=out,
                          progress=bar.update, plane=plane_for_heading(args.heading), start=args.start)
    except Exception as e:
        bar.close()
        print(f"error: {e}; the steps done so far are in {out}", file=sys.stderr)
        return 3
    bar.close()
    for i, d in enumerate(DOFS):
        amp = abs(res.rao[i]) * (np.degrees(1.0) if i >= 3 else 1.0)
        unit = "deg/m" if i >= 3 else "m/m"
        print(f"  {d:5s} {amp:10.4g} {unit:5s} phase {np.degrees(np.angle(res.rao[i])):7.1f} deg")
    print(f"settled: {res.settled} (window-to-window change {100 * res.change:.3f} %), {res.duration:.0f} s "
          f"simulated in {res.wall_time:.1f} s")
    if args.plot:
        print(plot_run(out.with_suffix(".png"), res.history, f"{case.name}, omega {args.omega:g} rad/s"))
    print(out)
    return 0


def cmd_rao(args):
    from .compare import tank_marks
    from .curves import rao_curve
    from .plots import plot_raos
    from .rao import peaks_and_troughs
    from .results import rao_table, write_csv
    from .setup import plane_for_heading

    case = load_case(args.case)
    setup = _setup(args, case)
    tag = f"{args.domain}_{setup.model}" + ("" if setup.fill is None else f"_fill{100 * setup.fill:.0f}")
    out = Path(args.out) if args.out else _out_dir(case, None) / f"rao_{tag}"
    out.mkdir(parents=True, exist_ok=True)
    try:
        omegas, rao, coherence, unsettled = rao_curve(
            setup, args.domain, _omega_grid(args.omega), out, heading_deg=args.heading, amplitude=args.amplitude,
            tank_damping_ratio=args.tank_damping, roll_damping_ratio=args.gamma, start=args.start, jobs=args.jobs,
            scheduler=args.scheduler, progress=not args.quiet, hs=args.hs, periods=args.periods)
    except ValueError as e:
        raise CaseError(str(e)) from None
    if unsettled:
        print(f"warning: not settled within max_duration at omega = {', '.join(f'{w:.3g}' for w in unsettled)} rad/s",
              file=sys.stderr)
    header, rows = rao_table(omegas, rao)
    if coherence is not None:
        header += [f"{d}_coherence" for d in DOFS]
        rows = [row + list(c) for row, c in zip(rows, coherence)]
    write_csv(out / "rao.csv", header, rows)
    marks = tank_marks(case, setup.fill, args.heading) if setup.model in ("linear", "vof") else []
    png = plot_raos(out / "rao.png", {f"{args.domain} ({setup.model})": (omegas, rao)}, args.heading,
                    marks, f"{case.name}: {tag}")
    i = 4 if plane_for_heading(args.heading) == "longitudinal" else 3    # the DOF the VOF sections' plane follows
    amp = np.degrees(np.abs(rao[:, i]))
    k = int(np.argmax(amp))
    print(f"{DOFS[i]} RAO maximum {amp[k]:.3f} deg/m at {omegas[k]:.3f} rad/s")
    peaks, troughs = peaks_and_troughs(omegas, amp)
    for label, items in (("peaks", peaks), ("troughs", troughs)):
        print(f"{DOFS[i]} {label}: " + ("; ".join(f"{v:.3f} deg/m at {w:.3f} rad/s" for w, v in items) or "none inside the range"))
    print(png)
    print(out / "rao.csv")
    return 0


def cmd_tanks(args):
    from .tanks.linear import sloshing_summary

    case = load_case(args.case)
    if not case.tanks:
        raise CaseError(f"{args.case}: the case has no [[tanks]]")
    fills = args.fill or list(case.fillings)
    if not fills:
        raise CaseError(f"{args.case}: no fillings; give --fill F")
    names = [t.name for t in case.tanks]
    print("natural frequencies of the first sloshing modes, rad/s (linear theory, w^2 = g k tanh k h, k = pi / l)")
    print(f"{'filling':>8s} {'transverse':>11s} " + " ".join(f"{'long. ' + n:>13s}" for n in names)
          + f" {'GM loss (m)':>12s}")
    for f, trans, longitudinal, loss in sloshing_summary(case, fills):
        print(f"{100 * f:7.0f}% {'/'.join(f'{w:.3f}' for w in trans):>11s} "
              + " ".join(f"{w:13.3f}" for w in longitudinal) + f" {loss:12.2f}")
    return 0


def cmd_compare(args):
    from .compare import compare

    case = load_case(args.case)
    out = Path(args.out) if args.out else _out_dir(case, None) / ("compare_quick" if args.quick else "compare")
    try:
        pngs, table = compare(case, fills=args.fill, quick=args.quick, out=out, jobs=args.jobs,
                              scheduler=args.scheduler, amplitude=args.amplitude, progress=not args.quiet,
                              headings=tuple(args.seas or ("beam", "head")))
    except ValueError as e:
        raise CaseError(str(e)) from None
    print(f"{'seas':5s} {'dof':5s} {'fill':>5s} {'way':10s} {'kind':6s} {'omega':>7s} {'deg/m':>7s}")
    unsettled = False
    for seas, dof, fill, way, kind, w, a, settled in table:
        if a > 1e-3:
            unsettled |= not settled
            print(f"{seas:5s} {dof:5s} {100 * fill:4.0f}% {way:10s} {kind:6s} {w:7.3f} {a:7.3f}{'' if settled else ' *'}")
    if unsettled:
        print("* from runs that did not settle within their longest duration: the amplitude of the last "
              "Fourier window of a run still beating")
    if "beam" in (args.seas or ("beam",)):
        from .compare import QUICK
        from .grid_convergence import grid_note, load_study

        cells = QUICK["cells"] if args.quick else case.tank_model.vof_cells
        note = grid_note(load_study(case.grid_study_path), cells)
        if note:
            print(f"{note} (roll in 1 m beam waves; {case.grid_study_path.name})")
    for p in pngs:
        print(p)
    print(out / "curves.csv")
    print(out / "peaks.csv")
    return 0


def cmd_collide(args):
    from tqdm import tqdm

    from .collision import load_collision_case
    from .collision.report import format_table, table_rows, wet_to_dry, write_table
    from .collision.sweep import CollisionSet

    case = load_collision_case(args.case)
    tests = [case.test(n) for n in args.test] if args.test else list(case.tests)
    if args.duration is not None and not args.duration > 0:
        raise CaseError(f"--duration must be > 0 s, got {args.duration}")
    bar = None if args.quiet else (lambda t: tqdm(desc=f"{t.name} vof steps", unit="step", leave=False))
    cs = CollisionSet(case, tests, args.tank, Path(args.out) if args.out else Path("results") / case.name,
                      args.duration, bar)
    line = cs.recompute_line()
    if line:
        print(line)
    done = [cs.one(t) for t in tqdm(tests, desc="tests", unit="test", disable=args.quiet)]
    results = [r for r, _ in done]
    rows = table_rows(results, case)
    print(format_table(rows))
    skipped = sum(old for _, old in done)
    if skipped:
        print(f"({skipped} test(s) read back from {cs.out}: already done)")
    for wet, dry, r_ed, r_rel in wet_to_dry(rows):
        print(f"{wet} / {dry}: E_D wet / dry {r_ed:.3f}, (E_D / E_K0) wet / dry {r_rel:.3f}")
    print(write_table(cs.out / f"collision_{args.tank}.csv", rows))
    for png in cs.figures(results, rows, args.pair):
        print(png)
    if args.fit_decrement:
        print("sloshing decrement of each wet tank on its VOF section after the impact (eq. 12):")
        csv, fitted = cs.fit_decrement(progress=lambda r: print(
            f"  {r.test:7s} {r.tank:4s} h_w/l_T {r.fill_ratio:.2f} u0 {r.u0:.1f} m/s: speed loss {r.speed_loss:.3f} m/s "
            f"over {r.pulse:.3f} s, crests {1e3 * r.crests[0]:.1f} / {1e3 * r.crests[1]:.1f} mm (delta {r.delta_crests:.3f}), "
            f"delta from the energy {r.delta:.3f}"))
        if isinstance(fitted, str):
            print(f"fit: {fitted}")
        else:
            (c, rms) = fitted
            print(f"fit: delta = {c[0]:.3f} + {c[1]:.3f} h_w/l_T + {c[2]:.3f} u0 (rms residual {rms:.3f}); "
                  f"[sloshing] log_decrement_fit = [{c[0]:.4g}, {c[1]:.4g}, {c[2]:.4g}]")
        print(csv)
    if args.decrement:
        print("sensitivity of E_D to the log decrement (linear tanks):")
        table, csv = cs.decrement_sensitivity(args.decrement)
        for name, vals in table.items():
            print(f"  {name}: " + ", ".join(f"delta {d:g}: {v:.3f} J" for d, v in zip(args.decrement, vals)))
        print(csv)
    return 0


def build_parser():
    p = argparse.ArgumentParser(prog="hybrid", description=(
        "Ship motions in waves coupled with tank sloshing: BEM coefficients, retardation functions, "
        "Cummins time domain with VOF tanks, frequency-domain RAOs."))
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    b = sub.add_parser("bem", help="run Capytaine for the case's hull (cached next to the case)")
    b.add_argument("case", help="case file (TOML), e.g. cases/fpso.toml")
    b.add_argument("--force", action="store_true", help="recompute even if the cache matches")
    b.add_argument("--quiet", action="store_true", help="no progress bar")
    b.set_defaults(func=cmd_bem)
    r = sub.add_parser("irf", help="retardation functions, A(inf) and diagnostics (HDF5 + PNG)")
    r.add_argument("case")
    r.add_argument("--correction", choices=("none", "kim", "fit"), help="override the case's [irf] correction")
    r.add_argument("--out", help="output folder (default results/CASE_NAME)")
    r.add_argument("--quiet", action="store_true")
    r.set_defaults(func=cmd_irf)
    k = sub.add_parser("tank", help="one VOF tank under a prescribed motion (HDF5, CSV, plot)")
    k.add_argument("tank", help="tank file (TOML), e.g. cases/tank_sway.toml")
    k.add_argument("--out", help="HDF5 results (default results/tank/NAME.h5)")
    k.add_argument("--csv", help="also write the time series as CSV")
    k.add_argument("--plot", action="store_true", help="PNG of elevations, loads and snapshots")
    k.add_argument("--quiet", action="store_true")
    k.set_defaults(func=cmd_tank)

    def tank_options(q, damping=True):
        q.add_argument("--fill-fraction", "--fill", dest="fill", type=float,
                       help="filling, a fraction of the tank height (default: the case's first)")
        q.add_argument("--tank", choices=("none", "rigid", "linear", "vof"), help="tank model (default: the case's)")
        q.add_argument("--heading", type=float, default=90.0, help="deg, direction waves travel to: 90 beam, 180 head")
        q.add_argument("--amplitude", type=float, help="wave amplitude, m (default: the case's)")
        q.add_argument("--roll-damping-ratio", "--gamma", dest="gamma", type=float,
                       help="roll damping ratio, a fraction of critical (default: the case's)")
        if damping:
            q.add_argument("--tank-damping-ratio", "--tank-damping", dest="tank_damping", type=float,
                           help="damping ratio of the linear sloshing modes, a fraction of critical")
        q.add_argument("--out", help="output path")
        q.add_argument("--quiet", action="store_true")
        q.add_argument("--start", choices=("rest", "periodic"), default="rest",
                       help="time domain: from rest with the wave ramped up (default), or on the linear "
                            "frequency-domain solution (ship, radiation memory, tanks) with the full wave")

    u = sub.add_parser("run", help="one regular-wave run of the ship with its tanks (HDF5)")
    u.add_argument("case")
    u.add_argument("--omega", type=float, required=True, help="wave frequency, rad/s")
    u.add_argument("--plot", action="store_true", help="PNG of the time histories")
    tank_options(u)
    u.set_defaults(func=cmd_run)
    a = sub.add_parser("rao", help="RAOs in the time domain (one run per frequency) or the frequency domain")
    a.add_argument("case")
    a.add_argument("--domain", choices=("time", "freq", "multisine"), default="freq",
                   help="time: one regular-wave run per frequency; multisine: one run in a periodic white-noise "
                        "sea on the grid's spacing, its cross-spectral RAO and coherence")
    a.add_argument("--omega", default="0.3:1.2:19", help="START:STOP:N in rad/s (default 0.3:1.2:19)")
    a.add_argument("--hs", type=float, help="multisine: significant wave height, m (default 4)")
    a.add_argument("--periods", type=int, default=2, help="multisine: periods analysed after 200 s (default 2)")
    a.add_argument("--jobs", type=int, default=1, help="parallel processes for the time domain")
    a.add_argument("--scheduler", help="address of a Dask distributed scheduler to run the time domain on "
                                       "(pip install dask[distributed])")
    tank_options(a)
    a.set_defaults(func=cmd_rao)
    c = sub.add_parser("compare", help="RAOs per filling four ways: FD frozen, FD linear, TD linear, "
                                        "TD VOF; and TD VOF from one multisine run")
    c.add_argument("case")
    c.add_argument("--fill-fraction", "--fill", dest="fill", type=float, action="append",
                   help="filling, a fraction of the tank height (repeatable; default the case's)")
    c.add_argument("--quick", action="store_true", help="coarse VOF grids and about 12 frequencies")
    c.add_argument("--seas", action="append", choices=("beam", "head"), help="default both")
    c.add_argument("--amplitude", type=float, help="wave amplitude of the time-domain runs, m")
    c.add_argument("--jobs", type=int, default=1)
    c.add_argument("--scheduler", help="Dask scheduler address")
    c.add_argument("--out")
    c.add_argument("--quiet", action="store_true")
    c.set_defaults(func=cmd_compare)
    n = sub.add_parser("tanks", help="natural frequencies of the tanks (seed 002 Table I) and the free-surface GM loss")
    n.add_argument("case")
    n.add_argument("--fill-fraction", "--fill", dest="fill", type=float, action="append",
                   help="filling, a fraction of the tank height (repeatable; default the case's)")
    n.set_defaults(func=cmd_tanks)
    x = sub.add_parser("collide", help="ship collision tests with sloshing (seed 000): table, histories, figures")
    x.add_argument("case", help="collision case file, e.g. cases/tabri_collision.toml")
    x.add_argument("--tank", choices=("linear", "vof", "rigid"), default="linear",
                   help="the striking ship's tanks in the wet tests (dry tests always carry fixed masses)")
    x.add_argument("--test", action="append", help="test name (repeatable; default all)")
    x.add_argument("--duration", type=float, help="s simulated from first contact (default the case's)")
    x.add_argument("--decrement", type=float, nargs="+", help="log decrements for a sensitivity run of E_D (linear)")
    x.add_argument("--fit-decrement", action="store_true",
                   help="measure each wet tank's sloshing decrement on a VOF section and fit delta(h_w/l_T, u0)")
    x.add_argument("--pair", help="wet test whose force figure to draw with its dry twin (default the first)")
    x.add_argument("--out", help="output folder (default results/CASE_NAME)")
    x.add_argument("--quiet", action="store_true")
    x.set_defaults(func=cmd_collide)
    return p


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return args.func(args) or 0
    except CaseError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
