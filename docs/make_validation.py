"""Regenerate docs/validation.md and its figures from the project's own runs.

    python docs/make_validation.py [--full] [--jobs 2]

Runs (cached where the project caches: the BEM database, the sweeps' per-run files):
  1. the FPSO's retardation functions and A(inf) three ways (hybrid irf);
  2. the VOF tank against linear theory: free decay, forced sway and roll, volume;
  3. the time domain against the frequency domain, without tanks and with linear tanks;
  4. hybrid compare on the FPSO (--quick grids unless --full), the four ways per filling;
  5. seed 002's Table I;
and takes in, without running it, the VOF grid study that benchmarks/grid_convergence.py
--summary wrote next to the case (cases/fpso.grid_study.json) with its figure.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
FIG = DOCS / "figures"


def radiation_section(case, db):
    from hybrid.figures.plots import plot_radiation
    from hybrid.hydro.radiation import build_radiation_model

    model = build_radiation_model(db, correction="kim", t_max=case.irf.t_max, dt=case.irf.dt)
    plot_radiation(FIG / "irf.png", db, model)
    rows = []
    for i, name, unit in ((3, "A44", "kg m^2"), (1, "A22", "kg"), (2, "A33", "kg")):
        rng = np.ptp(db.added_mass[:, i, i])
        cells = [f"{db.added_mass_inf[i, i]:.5g}"]
        for k in ("none", "kim", "fit"):
            est = model.ogilvie[k]
            cells.append(f"{est.value[i, i]:.5g} ({100 * est.spread[i, i] / rng:.2f} %)")
        rows.append(f"| {name} ({unit}) | " + " | ".join(cells) + " |")
    tails = {k: model.tails[k] for k in ("kim", "fit")}
    lines = ["| entry | direct omega = inf | Ogilvie, no correction (spread) | Ogilvie + Kim | Ogilvie + fitted tail |",
             "|---|---:|---:|---:|---:|", *rows, "",
             "Tail share of K(0) with Kim's correction: roll {:.1f} %, sway {:.1f} %, heave {:.1f} %.".format(
                 *(100 * tails["kim"].tail_share_K0[i, i] for i in (3, 1, 2)))]
    return lines, model


def vof_section():
    import matplotlib.pyplot as plt

    from vof2d import Tank, TankMotion
    from vof2d.checks import forced_response
    from vof2d.linear import roll_moment, roll_response, sway_response

    L, H, h, n = 1.0, 0.7, 0.35, 50
    k = math.pi / L
    w1 = math.sqrt(9.81 * k * math.tanh(k * h))
    out = []
    # free decay
    a0 = 0.002
    t = Tank(L, H, h, cells=(n, 35), initial_surface=lambda x: a0 * np.cos(k * (x + L / 2)))
    T1 = 2 * math.pi / w1
    dt = T1 / 40
    ts, es = [], []
    for _ in range(10 * 40):
        t.advance(dt, TankMotion())
        ts.append(t.t)
        es.append(t.surface_elevation([-L / 2 + t.dx / 2])[0])
    ts, es = np.array(ts), np.array(es)
    up = np.nonzero((es[:-1] < 0) & (es[1:] >= 0))[0]
    tc = ts[up] - es[up] * dt / (es[up + 1] - es[up])
    w_num = 2 * math.pi / np.mean(np.diff(tc))
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(ts, 1e3 * es, label="vof2d, 50 x 35")
    ax.plot(ts, 1e3 * a0 * np.cos(k * (-L / 2 + t.dx / 2 + L / 2)) * np.cos(w1 * ts), "--", label="linear, w1")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("wall elevation (mm)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(FIG / "vof_free_decay.png", dpi=110)
    plt.close(fig)
    drift = abs(t.liquid_volume() - t.volume0) / t.volume0
    out.append(f"- Free decay of the first mode (1.0 x 0.7 m tank, 0.35 m water, 50 x 35 cells, 2 mm): "
               f"w = {w_num:.4f} rad/s against w1 = {w1:.4f} ({100 * (w_num / w1 - 1):+.2f} %); liquid volume "
               f"drift {drift:.1e} over {t.steps} sub-steps. Figure: `figures/vof_free_decay.png`.")

    for ratio in (0.6, 1.5):
        eta, force, w = forced_response(n, ratio, lambda a, b, c: TankMotion(a_origin=(c, 0.0)), 0.002)
        lin = sway_response(L, h, 0.002, w, rigid_mass=1000.0 * L * h + 1.0 * L * (H - h))
        out.append(f"- Forced sway 2 mm at {ratio} w1: wall elevation {100 * (abs(eta) / abs(lin['eta_left']) - 1):+.1f} % "
                   f"/ {np.degrees(np.angle(eta / lin['eta_left'])):+.1f} deg, "
                   f"force {100 * (abs(force) / abs(lin['force']) - 1):+.2f} % "
                   f"/ {np.degrees(np.angle(force / lin['force'])):+.1f} deg against the linear modal solution.")
    yc = 0.2
    for ratio in (0.6,):
        eta, mom, w = forced_response(n, ratio, lambda p, pd, pdd: TankMotion.about_centre((0.0, 0.0), (0.0, yc), p, pd, pdd),
                                      0.004, moment_centre=(0.0, yc), signal="moment")
        le = roll_response(L, h, 0.004, w, yc)["eta_left"]
        lm = roll_moment(L, h, H, 0.004, w, yc)["moment"]
        out.append(f"- Forced roll 0.004 rad about 0.2 m at {ratio} w1: elevation {100 * (abs(eta) / abs(le) - 1):+.1f} % / "
                   f"{np.degrees(np.angle(eta / le)):+.1f} deg, moment {100 * (abs(mom) / abs(lm) - 1):+.2f} % / "
                   f"{np.degrees(np.angle(mom / lm)):+.1f} deg (the moment includes the free-surface term rho g L^3/12 phi).")
    return out


def td_fd_section(case):
    from hybrid.figures.plots import plot_raos
    from hybrid.model.setup import Setup, frequency_domain
    from hybrid.timedomain.runs import run_regular

    W = np.array([0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8, 1.0, 1.2])
    fine = np.linspace(0.3, 1.2, 181)
    out = ["| configuration | sway | heave | roll |", "|---|---:|---:|---:|"]
    for model, fill in (("none", 0.18), ("linear", 0.18), ("linear", 0.37), ("linear", 0.56)):
        st = Setup.build(case, fill, model, roll_damping_ratio=0.10)
        fd = frequency_domain(st, W)
        td = np.array([run_regular(st, w).rao for w in W])
        err = [np.abs(td[:, i] - fd[:, i]).max() / np.abs(fd[:, i]).max() for i in (1, 2, 3)]
        label = "no tanks" if model == "none" else f"linear tanks, {100 * fill:.0f} %"
        out.append(f"| {label} | " + " | ".join(f"{100 * e:.2f} %" for e in err) + " |")
        if model == "none" or fill == 0.18:
            plot_raos(FIG / f"td_fd_{model}.png", {"frequency domain": (fine, frequency_domain(st, fine)),
                                                   "time domain (Fourier)": (W, td)}, 90.0,
                      title=f"FPSO beam seas, {label}, gamma 0.10")
    out.append("")
    out.append("Largest difference over 0.3-1.2 rad/s as a fraction of the frequency-domain peak of each DOF "
               "(complex RAOs). Figures: `figures/td_fd_none.png`, `figures/td_fd_linear.png`.")
    return out


def amplitude_section(case, jobs, cells=(24, 17)):
    """The VOF tanks' roll RAO near the 18 % tank resonance at 0.25, 1 and 2 m waves."""
    import matplotlib.pyplot as plt

    from hybrid.model.setup import Setup, frequency_domain
    from hybrid.studies.sweep import RunSpec, run_sweep

    ws = (0.40, 0.44, 0.48, 0.51, 0.55, 0.58, 0.62)
    amps = (0.25, 1.0, 2.0)
    specs = [RunSpec(w, "vof", 0.18, 90.0, a, vof_cells=cells, max_duration=500.0) for a in amps for w in ws]
    res = run_sweep(case.path, specs, ROOT / "results" / "fpso" / "amplitude", jobs=jobs, desc="amplitudes")
    fine = np.linspace(0.35, 0.7, 141)
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for label, model, z in (("FD linear, zeta 0.05", "linear", None), ("FD linear, zeta 0", "linear", 0.0)):
        st = Setup.build(case, 0.18, model, tank_damping_ratio=z)
        ax.plot(fine, np.degrees(np.abs(frequency_domain(st, fine)[:, 3])), label=label)
    lines = ["| wave amplitude | " + " | ".join(f"{w:.2f}" for w in ws) + " |", "|---|" + "---:|" * len(ws)]
    for a in amps:
        r = [x for s, x in zip(specs, res) if s.amplitude == a]
        roll = [math.degrees(abs(x.rao[3])) for x in r]
        flag = ["" if x.settled else "*" for x in r]
        ax.plot(ws, roll, "o-", ms=3, label=f"TD VOF, {a:g} m")
        lines.append(f"| {a:g} m | " + " | ".join(f"{v:.3f}{f}" for v, f in zip(roll, flag)) + " |")
    ax.set_xlabel("omega (rad/s)")
    ax.set_ylabel("roll RAO (deg/m)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("FPSO, 18 % filling, beam seas: VOF tanks at three wave amplitudes", fontsize=10)
    fig.tight_layout()
    fig.savefig(FIG / "amplitude_fill18.png", dpi=120)
    plt.close(fig)
    lines += ["", "Roll RAO (deg/m) of the VOF tanks (24 x 17 cells) against frequency (rad/s); * not settled "
              "to 1 % within 500 s. Figure: `figures/amplitude_fill18.png`."]
    return lines


def grid_study_section(case):
    """The grid study's tables as benchmarks/grid_convergence.py printed them, and its choice."""
    from hybrid.analysis.grid_convergence import load_study

    study = load_study(case.grid_study_path)
    if study is None:
        return (f"(no grid study: run `python benchmarks/grid_convergence.py --jobs 2 --summary "
                f"--plot docs/figures/grid_convergence.png`, which writes {case.grid_study_path.name})")
    cells = tuple(case.tank_model.vof_cells)
    chosen = study.get("default")
    lines = [study["markdown"].rstrip(), ""]
    if chosen and tuple(chosen) == cells:
        lines.append(f"The case's `vof_cells` is {cells[0]} x {cells[1]}: the grid the study chose.")
    else:
        lines.append(f"The case's `vof_cells` is {cells[0]} x {cells[1]}; the study chose "
                     + (f"{chosen[0]} x {chosen[1]}." if chosen else "none (no grid met the tolerances)."))
    return "\n".join(lines)


def refresh_grid_study(case):
    """Put today's grid study section into validation.md between the template's text around
    {{GRID_STUDY}}, leaving the rest of the page (and what made it) as it is."""
    before, after = (DOCS / "validation_template.md").read_text().split("{{GRID_STUDY}}")
    head, tail = before[-300:], after[:60]
    page = (DOCS / "validation.md").read_text()
    i, j = page.find(head), page.find(tail)
    if i < 0 or j < i:
        raise SystemExit("validation.md does not hold the template's grid-study section: run the whole script")
    (DOCS / "validation.md").write_text(page[:i + len(head)] + grid_study_section(case) + page[j:])
    print(DOCS / "validation.md", "(grid study section)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--full", action="store_true", help="hybrid compare on the production grids")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--grid-study-only", action="store_true",
                    help="only put the grid study's tables (cases/fpso.grid_study.json) into validation.md as it is")
    a = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    sys.path.insert(0, str(ROOT / "benchmarks"))
    if a.grid_study_only:
        from hybrid.input.case import load_case

        refresh_grid_study(load_case(ROOT / "cases" / "fpso.toml"))
        return
    from record import commit

    from hybrid.hydro.bem import bem_database
    from hybrid.input.case import load_case
    from hybrid.studies.compare import QUICK, WAYS, compare

    FIG.mkdir(parents=True, exist_ok=True)
    case = load_case(ROOT / "cases" / "fpso.toml")
    bem_cached = case.bem_path.exists()
    db, _, _ = bem_database(case)
    runs_before = set((ROOT / "results").glob("**/runs/*.json"))
    t0 = time.time()
    rad_lines, _ = radiation_section(case, db)
    vof_lines = vof_section()
    tdfd_lines = td_fd_section(case)
    out = ROOT / "results" / "fpso" / ("compare" if a.full else "compare_quick")
    pngs, table, _, _ = compare(case, quick=not a.full, out=out, jobs=a.jobs)
    for p in pngs:
        target = FIG / Path(p).name
        target.write_bytes(Path(p).read_bytes())
    peak_lines = ["| seas | fill | way | peaks (rad/s: deg/m) | troughs (rad/s: deg/m) |", "|---|---:|---|---|---|"]
    for seas in ("beam", "head"):
        for fill in case.fillings:
            for way in WAYS:
                sel = [r for r in table if r[0] == seas and r[2] == fill and r[3] == way and r[6] > 1e-3]
                pk = "; ".join(f"{r[5]:.3f}: {r[6]:.3f}{'' if r[7] else '*'}" for r in sel if r[4] == "peak") or "-"
                tr = "; ".join(f"{r[5]:.3f}: {r[6]:.3f}{'' if r[7] else '*'}" for r in sel if r[4] == "trough") or "-"
                peak_lines.append(f"| {seas} | {100 * fill:.0f} % | {way} | {pk} | {tr} |")
    from hybrid.model.tanks import build_tanks

    table_one = ["| filling | transverse | longitudinal, front (fore, 56.62 m) | longitudinal, rear (aft, 49.68 m) | seed 002 |",
                 "|---:|---:|---:|---:|---|"]
    seed = {0.18: "0.49 / 0.41 / 0.47", 0.37: "0.66 / 0.56 / 0.63", 0.56: "0.74 / 0.64 / 0.71"}
    for fill in case.fillings:
        aft, fore = build_tanks(case, fill, "linear")
        table_one.append(f"| {100 * fill:.0f} % | {aft.natural_frequencies[0]:.3f} | {fore.natural_frequencies[1]:.3f} | "
                         f"{aft.natural_frequencies[1]:.3f} | {seed[fill]} |")
    amp_lines = amplitude_section(case, a.jobs)
    text = (DOCS / "validation_template.md").read_text()
    for key, lines in (("AMPLITUDE", amp_lines), ("RADIATION", rad_lines), ("VOF", vof_lines), ("TDFD", tdfd_lines),
                       ("PEAKS", peak_lines),
                       ("TABLE_ONE", table_one)):
        text = text.replace("{{" + key + "}}", "\n".join(lines))
    cells = (None if a.full else QUICK["cells"]) or case.tank_model.vof_cells
    text = text.replace("{{GRIDS}}", f"{'production grids (--full)' if a.full else 'the --quick grids'}: "
                                     f"VOF sections of {cells[0]} x {cells[1]}")
    text = text.replace("{{GRID_STUDY}}", grid_study_section(case))
    figs = "\n".join(f"![{Path(p).stem}](figures/{Path(p).name})" for p in pngs)
    text = text.replace("{{COMPARE_FIGURES}}", figs)
    text = text.replace("{{WALL}}", f"{time.time() - t0:.0f}").replace("{{JOBS}}", str(a.jobs))
    runs_after = set((ROOT / "results").glob("**/runs/*.json"))
    made = len(runs_after - runs_before)
    bem = "the BEM database read from its cache" if bem_cached else "the BEM database computed"
    text = text.replace("{{REUSED}}", f"{bem}, {made} runs made and {len(runs_after & runs_before)} of those on disk "
                                      f"read back, at commit {commit()}")
    (DOCS / "validation.md").write_text(text)
    print(DOCS / "validation.md")


if __name__ == "__main__":
    main()
