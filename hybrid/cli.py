"""The `hybrid` command line: one subcommand per job, each on a case file."""
from __future__ import annotations

import math
import sys
from pathlib import Path

from hybrid.arguments import build_parser, omega_grid, refuse_ignored, start_for, writable
from hybrid.input.case import CaseError, load_case
from hybrid.input.limits import InputError
from hybrid.studies.failures import failure


class Interrupted(Exception):
    """Ctrl-C in a command whose rerun does not resume: the message says what a rerun does."""


def _out_dir(case, out):
    return writable(Path(out) if out else Path("results") / case.name)


def cmd_bem(args):
    from hybrid.hydro.bem import bem_database, bem_summary

    case = load_case(args.case)
    if args.length_scale is not None and not args.length_scale > 0:
        raise InputError(f"--length-scale {args.length_scale:g}: WAMIT's ULEN must be > 0 (m)")
    export = writable(Path(args.export), "--export") if args.export else None
    db, path, computed = bem_database(case, force=args.force, progress=not args.quiet)
    print("\n".join(bem_summary(db, case, computed)))
    print(path)
    if export is not None:
        from irf.writers import write_bemio, write_capytaine_netcdf, write_wamit

        files = write_wamit(db, export / case.name, ulen=args.length_scale)
        files.append(write_capytaine_netcdf(db, export / f"{case.name}.nc"))
        files.append(write_bemio(db, export / f"{case.name}_bemio.h5"))
        print(f"written for other tools (WAMIT ULEN {args.length_scale:g} m; Capytaine exp(-i omega t); WEC-Sim "
              "BEMIO): " + ", ".join(str(f) for f in files))


def cmd_irf(args):
    from hybrid.hydro.bem import bem_database
    from hybrid.hydro.radiation import build_radiation_model, save_radiation_model, summary_lines

    case = load_case(args.case)
    out = _out_dir(case, args.out)           # before the work: a folder that cannot be written fails now
    db, _, _ = bem_database(case, progress=not args.quiet)
    correction = case.irf.correction if args.correction is None else (
        None if args.correction == "none" else args.correction)
    model = build_radiation_model(db, correction=correction, t_max=case.irf.t_max, dt=case.irf.dt,
                                  added_mass_inf=case.irf.added_mass_inf)
    for line in summary_lines(db, model):
        print(line)
    h5 = save_radiation_model(out / ("irf.h5" if args.correction is None else f"irf_{args.correction}.h5"), db, model,
                              figure=True)
    print(h5.with_suffix(".png"))
    print(h5)


def cmd_tank(args):
    import numpy as np

    from hybrid.timedomain.tankrun import load_tank_case, plot_tank_run, run_tank
    from vof2d import TankError

    spec = load_tank_case(args.tank)
    out = Path(args.out) if args.out else Path("results") / "tank" / (Path(args.tank).stem + ".h5")
    writable(out.parent)
    if args.csv:
        writable(Path(args.csv).parent, "--csv")
    t = spec["tank"]
    print(f"tank {t.breadth:g} x {t.height:g} m, fill {t.fill_depth:g} m, {t.n0} x {t.n1} cells, "
          f"{spec['duration']:g} s")
    try:
        result = run_tank(spec, out, args.csv, progress=not args.quiet)
    except TankError as e:
        print(f"error: {e}; results up to the failure are in {out}", file=sys.stderr)
        return 1
    rows, cols = result["rows"], result["columns"]
    print(f"liquid volume drift {abs(t.liquid_volume() - t.volume0) / t.volume0:.2e}, "
          f"max |F_h| {np.abs(rows[:, cols.index('Fh_N_per_m')]).max():.4g} N/m, "
          f"max |M| {np.abs(rows[:, cols.index('M_Nm_per_m')]).max():.4g} N m/m")
    for s in result["impacts"]:
        print(s.line())
    if args.plot:
        print(plot_tank_run(out.with_suffix(".png"), result, spec["probes"]))
    if args.csv:
        print(args.csv)
    print(out)
    return 0


def _variant(args, model=None, fill=None):
    """The variant the flags give (hybrid.model.variant): --tank (or `model`), --fill (or `fill`),
    the damping ratios and --vof-cells; None where a flag is not given (the case's)."""
    from hybrid.model.variant import Variant

    return Variant(model or args.tank, args.fill if fill is None else fill, getattr(args, "tank_damping_ratio", None),
                   getattr(args, "roll_damping_ratio", None), getattr(args, "vof_cells", None))


def _setup(args, case):
    from hybrid.model.setup import Setup

    return Setup.for_variant(case, _variant(args), progress=not args.quiet)


def _run_path(args, case, spec):
    """Where `hybrid run` writes: --out as given (a folder: the default name inside it), else
    results/CASE/run_<the run's key>.h5, a name no other run has (hybrid.studies.sweep.RunSpec.key)."""
    name = f"run_{spec.key}.h5"
    if args.out is None:
        return _out_dir(case, None) / name
    out = Path(args.out)
    return writable(out) / name if out.is_dir() or args.out.endswith(("/", "\\")) else out


def cmd_run(args):
    from hybrid.model.setup import filling, plane_for_heading
    from hybrid.studies.sweep import RunSpec
    from hybrid.timedomain.recorded import refuse_overwrite
    from hybrid.timedomain.runs import duration_limits, run_regular

    case = load_case(args.case)
    model = _model(args, case)
    refuse_ignored(args, model)                      # every check before the BEM and the IRF
    pictures = args.animate or args.snapshots
    if pictures and model != "vof":
        raise CaseError(f"--animate and --snapshots draw the VOF sections; add --tank vof (the tanks are {model})")
    sim = case.simulation
    period = 2 * math.pi / args.omega
    steps = math.ceil(3 * period / min(sim.max_dt, period / sim.steps_per_period) - 1e-9)
    if args.snapshots and args.snapshots > steps:
        raise InputError(f"--snapshots {args.snapshots}: the last 3 wave periods the frames come from hold {steps} "
                         f"coupling steps at {args.omega:g} rad/s; give at most {steps}")
    start = start_for(model, args.start)
    spec = RunSpec(args.omega, heading_deg=args.heading, amplitude=args.amplitude, max_duration=args.max_duration,
                   start=start, **_variant(args, model, filling(case, args.fill)).fields())
    out = _run_path(args, case, spec)
    writable(out.parent)
    refuse_overwrite(out, {"run_key": spec.key})
    setup = _setup(args, case)
    fill = "" if setup.fill is None else f", fill {100 * setup.fill:g} %"
    grid = f", VOF sections {'x'.join(map(str, setup.inputs()['vof_cells']))} cells" if model == "vof" else ""
    dt = setup.time_step(args.omega)
    limit, max_duration = duration_limits(setup, args.omega, args.heading, start, args.max_duration)
    why = ("as given" if args.max_duration else
           f"what the run must resolve; a beating run up to {max_duration:.0f} s, the case's max_duration, if its beat needs it")
    print(f"{case.name}: omega {args.omega:g} rad/s, heading {args.heading:g} deg, tanks {setup.model}{fill}{grid}, "
          f"start {start}, dt {dt:.4g} s, until it has its answer or {limit:.0f} s ({why})", flush=True)
    from tqdm import tqdm

    bar = tqdm(desc="steps (stops once it has its answer)", unit="step", total=int(math.ceil(limit / dt)),
               disable=args.quiet)
    try:
        res = run_regular(setup, args.omega, amplitude=args.amplitude, heading_deg=args.heading, path=out,
                          progress=bar.update, plane=plane_for_heading(args.heading), start=start,
                          max_duration=args.max_duration, frames=max(24, args.snapshots or 0) if pictures else None,
                          key=spec.key)
    except KeyboardInterrupt:
        raise Interrupted(f"interrupted: the steps done so far are in {out} (complete = False); a rerun starts "
                          "the run over") from None
    except Exception as e:
        e.add_note(f"the steps done so far are in {out}" if out.exists() else "nothing was written")
        raise
    finally:
        bar.close()
    print("\n".join(res.summary_lines()))
    thresholds = [spec.impact_threshold_Pa for spec in case.tanks for _ in spec.pressure_probes]
    print("\n".join(res.pressure_lines(thresholds if res.pressures else None)))
    from hybrid.figures.pictures import write_run_pictures

    for p in write_run_pictures(out, res, f"{case.name}, omega {args.omega:g} rad/s", plot=args.plot,
                                animate=args.animate, snapshots=args.snapshots):
        print(p)
    print(out)
    return 3 if res.implausible else 0


def _model(args, case):
    """The tank model a command will run (the case's when --tank is not given; none without tanks)."""
    if not case.tanks and args.tank not in (None, "none"):
        raise InputError(f"--tank {args.tank}: {case.path} has no [[tanks]]; give --tank none or add tanks to the case")
    model = (args.tank or case.tank_model.model) if case.tanks else "none"
    if model == "vof" and 20.0 < getattr(args, "heading", 90.0) % 90.0 < 70.0:
        raise InputError(f"--heading {args.heading:g} with --tank vof: a VOF section is one plane (transverse near "
                         "beam seas, longitudinal near head or following seas) and would miss the other's sloshing; "
                         "give a heading within 20 deg of 0, 90, 180 or 270, or --tank linear")
    return model


def cmd_rao(args):
    from hybrid.studies.curves import rao_curve, write_curve
    from hybrid.studies.sweep import exact

    case = load_case(args.case)
    refuse_ignored(args, _model(args, case))     # before the BEM: a flag it would not use is refused now
    setup = _setup(args, case)
    # every flag that changes the curve is in its folder's name: no curve writes over another's
    extra = [f"{k}{v:g}" for k, v in (("a", args.amplitude), ("g", args.roll_damping_ratio),
                                       ("z", args.tank_damping_ratio), ("hs", args.hs), ("p", args.periods),
                                       ("t", args.max_duration)) if v is not None]
    extra += [f"c{args.vof_cells[0]}x{args.vof_cells[1]}"] if args.vof_cells else []
    extra += [f"s{args.start}"] if args.start else []
    tag = "_".join([args.domain, setup.model] + ([] if setup.fill is None else [f"fill{exact(setup.fill, 0, 100)}"])
                   + [f"h{exact(args.heading)}"] + extra)
    out = writable(Path(args.out) if args.out else _out_dir(case, None) / f"rao_{tag}")
    omegas, rao, coherence, notes = rao_curve(
        setup, args.domain, omega_grid(args.omega, setup.ship.database), out, heading_deg=args.heading,
        amplitude=args.amplitude, start=start_for(setup.model, args.start), jobs=args.jobs or 1,
        scheduler=args.scheduler, progress=not args.quiet, hs=args.hs, periods=args.periods or 2,
        max_duration=args.max_duration)
    if notes["unsettled"]:
        print(f"warning: no answer within the tolerance at omega = "
              f"{', '.join(f'{w:.3g} ({s})' for w, s in zip(notes['unsettled'], notes['unsettled_states']))} rad/s "
              "(rao.csv's state and uncertainty columns say how far each one is)", file=sys.stderr)
    lines, files = write_curve(out, setup, omegas, rao, coherence, args.heading, args.domain, f"{case.name}: {tag}",
                               notes)
    print("\n".join(lines + [str(f) for f in files]))
    for where, why in notes["implausible"]:
        print(f"IMPLAUSIBLE {where}: {why}", file=sys.stderr)
    return 3 if notes["implausible"] else 0


def cmd_tanks(args):
    from hybrid.model.tanks.linear import sloshing_summary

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
    from hybrid.studies.compare import compare, grid_study_line, table_lines

    case = load_case(args.case)
    folder = ("compare_quick" if args.quick else "compare") + ("" if args.amplitude is None else f"_a{args.amplitude:g}")
    out = writable(Path(args.out) if args.out else _out_dir(case, None) / folder)
    pngs, table, implausible, distances = compare(case, fills=args.fill, quick=args.quick, out=out, jobs=args.jobs,
                          scheduler=args.scheduler, amplitude=args.amplitude, progress=not args.quiet,
                          headings=tuple(args.seas or ("beam", "head")))
    print("\n".join(table_lines(table)))
    if "beam" in (args.seas or ("beam",)):
        note = grid_study_line(case, args.quick)
        if note:
            print(note)
        print("\n".join(distances))
    print("\n".join(str(p) for p in [*pngs, out / "curves.csv", out / "peaks.csv"]))
    for key, why in implausible:
        print(f"IMPLAUSIBLE run {key}: {why}", file=sys.stderr)
    return 3 if implausible else 0


def cmd_sea(args):
    from hybrid.figures.sea_plots import (
        plot_exceedance,
        plot_gumbel,
        plot_impacts,
        plot_mpm_vs_seeds,
        plot_return_level,
        plot_spectra,
    )
    from hybrid.model.seastate import components_for, start_up
    from hybrid.model.setup import plane_for_heading
    from hybrid.studies.sea import impact_line, run_sea_state, sea_state_of, table_lines, write_impacts, write_statistics
    from hybrid.studies.sweep import exact

    case = load_case(args.case)
    model = _model(args, case)
    args.domain = "sea"
    refuse_ignored(args, model)
    sea = sea_state_of(args)
    setup = _setup(args, case)
    start_up(sea, setup.free_modes(args.heading), args.duration)     # refused here, before any run
    tag = "_".join(["sea", sea.words(), setup.model] + ([] if setup.fill is None else [f"fill{exact(setup.fill, 0, 100)}"])
                   + [f"h{exact(args.heading)}", f"d{args.duration:g}", f"e{args.root_seed}"]
                   + ([f"g{args.roll_damping_ratio:g}"] if args.roll_damping_ratio is not None else [])
                   + ([f"z{args.tank_damping_ratio:g}"] if args.tank_damping_ratio is not None else [])
                   + ([f"c{args.vof_cells[0]}x{args.vof_cells[1]}"] if args.vof_cells else []))
    out = writable(Path(args.out) if args.out else _out_dir(case, None) / tag)
    lo, hi, kept = sea.band(setup.ship.database.omega)
    print(f"{case.name}: {sea.words()} (Hs {sea.significant_height:.3g} m, Tp {sea.peak_period:.3g} s), heading "
          f"{args.heading:g} deg, tanks {setup.model}" + ("" if setup.fill is None else f" at {100 * setup.fill:g} %")
          + f"; {args.seeds} seeds of {args.duration:g} s; {components_for(args.duration, (lo, hi))} components in "
          f"{lo:.3g}-{hi:.3g} rad/s ({100 * kept:.2f} % of m0)", flush=True)
    records, rows, left, impacts, spectra, specs, results, wall = run_sea_state(
        case.path, setup, sea, out, seeds=args.seeds, duration=args.duration, entropy=args.root_seed,
        heading_deg=args.heading, jobs=args.jobs, scheduler=args.scheduler, progress=not args.quiet)
    print(f"start-up cut {records.cut_why}; {records.analysed_s:.0f} s analysed per seed")
    print("\n".join(table_lines(rows, args.seeds, args.duration)))
    if left:
        print(f"not excited by this sea (std below 1e-9 of their unit), left out: {', '.join(left)}")
    files = [write_statistics(out / "statistics.csv", rows)]
    main = "pitch_deg" if plane_for_heading(args.heading) == "longitudinal" else "roll_deg"
    row = next((r for r in rows if r.quantity == main), None)
    if row is None:
        raise InputError(f"this sea does not excite {main} (std below 1e-9); statistics.csv has the rest: "
                         f"{files[0]}")
    title = f"{case.name}: {sea.words()}, {setup.model} tanks" + ("" if setup.fill is None else f" {100 * setup.fill:g} %")
    files += [plot_spectra(out / "spectra.png", records, sea, spectra, main, title),
              plot_exceedance(out / "exceedance.png", records, row, args.duration, title),
              plot_gumbel(out / "gumbel.png", records, row, title),
              plot_return_level(out / "return_level.png", records, main, title)]
    if args.seeds >= 3:                  # the MPM from 2, 3, ... seeds: needs a few to show a trend
        files.append(plot_mpm_vs_seeds(out / "mpm_vs_seeds.png", records, main, args.duration, title))
    if impacts:
        print("\n".join(impact_line(r) for r in impacts))
        files += [write_impacts(out / "impacts.csv", impacts), plot_impacts(out / "impacts.png", impacts, title)]
    for r in results:
        if r.implausible:
            print(f"IMPLAUSIBLE realisation {r.spec['index']}: {r.implausible}", file=sys.stderr)
    cpu = sum(records.cpu_s)
    print(f"cost: {cpu:.0f} CPU-s for {args.seeds} realisations ({cpu / args.seeds:.1f} CPU-s, "
          f"{args.duration / (cpu / args.seeds):.0f} s simulated per CPU-s); this command's runs {wall:.0f} s wall")
    print("\n".join(str(f) for f in files))
    return 3 if any(r.implausible for r in results) else 0


def cmd_collide(args):
    from tqdm import tqdm

    from hybrid.collision import load_collision_case
    from hybrid.collision.case import dry_twin
    from hybrid.collision.report import format_table, table_rows, wet_to_dry, write_table
    from hybrid.collision.sweep import CollisionSet

    case = load_collision_case(args.case)
    tests = [case.test(n) for n in args.test] if args.test else list(case.tests)
    if args.pair is not None:
        twin = dry_twin(args.pair)
        if args.pair not in {t.name for t in tests} or not case.test(args.pair).wet or twin not in {
                t.name for t in case.tests}:
            names = {u.name for u in case.tests}
            pairs = ", ".join(t.name for t in tests if t.wet and dry_twin(t.name) in names)
            raise InputError(f"--pair {args.pair}: give a wet test that runs here and has a dry twin in the case "
                             f"({pairs})")
    bar = None if args.quiet else (lambda t: tqdm(desc=f"{t.name} vof steps", unit="step", leave=False))
    cs = CollisionSet(case, tests, args.tank, writable(Path(args.out) if args.out else Path("results") / case.name),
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
        print(cs.fit_decrement(say=print))
    if args.decrement:
        print(cs.decrement_sensitivity(args.decrement, say=print))
    return 0


COMMANDS = {"bem": cmd_bem, "irf": cmd_irf, "tank": cmd_tank, "run": cmd_run, "rao": cmd_rao,
            "compare": cmd_compare, "tanks": cmd_tanks, "collide": cmd_collide, "sea": cmd_sea}


def _terminated(signum, frame):
    """SIGTERM ends a command as Ctrl-C does: a sweep stops its workers, finished results stay."""
    raise KeyboardInterrupt


def main(argv=None):
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return _main(argv)
    before = signal.signal(signal.SIGTERM, _terminated)
    try:
        return _main(argv)
    finally:
        signal.signal(signal.SIGTERM, before)


def _main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv                # taken anywhere on the line, not only before the command
    argv = [a for a in argv if a != "--debug"]
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:                  # a bad flag (one line, code 2) or --help (0)
        return e.code
    if not getattr(args, "command", None):
        parser.print_help()
        return 0
    try:
        return COMMANDS[args.command](args) or 0
    except Interrupted as e:
        print(e, file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("interrupted: finished runs are kept; run the same command again to do the rest", file=sys.stderr)
        return 130
    except Exception as e:                   # noqa: BLE001 - every failure is one line unless --debug
        if debug:
            raise
        code, line = failure(e)
        print(f"error: {line}", file=sys.stderr)
        return code


if __name__ == "__main__":
    sys.exit(main())
