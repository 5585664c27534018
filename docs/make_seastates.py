"""Regenerate docs/seastates.md and its figures: the FPSO in irregular beam seas.

    python docs/make_seastates.py [--jobs 2] [--vof-seeds 5] [--vof-duration 5400] [--vof-full 0.18]
                                  [--skip-vof]

Runs (each a resumable `hybrid sea` sweep under results/seastates/, so a second call reads the
finished realisations back):
  1. the issue's example: Hs 2 m, Tp 12 s, linear tanks at 37 %, 10 seeds of 3 h;
  2. the design sea state Hs 4 m, Tp 12 s at 18, 37 and 56 %: frozen and linear tanks, 10 seeds of
     3 h each, and VOF sections (the case's 96 x 68 grid): at the --vof-full fillings as many seeds
     and as long as the others (the folder `benchmarks/sea_cost.py` reads as the 10 x 3 h benchmark:
     `hybrid sea cases/fpso.toml --hs 4 --tp 12 --tank vof --fill 0.18 --seeds 10 --duration 10800
     --jobs 2 --out results/seastates/hs4_vof_fill18_10x3h` makes the same runs), at the others
     --vof-seeds seeds of --vof-duration s;
  3. the design wave (hybrid.timedomain.design_wave) for each filling's linear roll MPM, through linear and
     VOF tanks.
Every figure on the page is printed by this script from those runs.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DOCS = ROOT / "docs"
FIG = DOCS / "figures" / "seastates"
RESULTS = ROOT / "results" / "seastates"
CASE = ROOT / "cases" / "fpso.toml"
FILLS = (0.18, 0.37, 0.56)
MPM_DURATION = 10800.0      # s: every most probable maximum here is over 3 hours, whatever the runs' length
MODELS = (("rigid", "frozen"), ("linear", "linear"), ("vof", "VOF 96 x 68"))


def sea_run(setup, sea, out, seeds, duration, jobs):
    from hybrid.studies.sea import run_sea_state

    t0 = time.perf_counter()
    records, rows, left, impacts, spectra, specs, results, wall = run_sea_state(
        str(CASE), setup, sea, out, seeds=seeds, duration=duration, entropy=1, jobs=jobs, progress=True,
        mpm_duration=MPM_DURATION)
    return {"records": records, "rows": {r.quantity: r for r in rows}, "impacts": impacts, "spectra": spectra,
            "cpu": sum(records.cpu_s), "wall": time.perf_counter() - t0, "seeds": seeds, "duration": duration}


def fmt_iv(v, lo, hi, spec=".3f"):
    from hybrid.studies.sea import interval_text

    return interval_text(v, lo, hi, spec) if math.isfinite(v) else "n/a"


def stats_table(runs, quantities):
    lines = ["| run | quantity | std [95 %] | spectral std | MPM Rayleigh | MPM Weibull | MPM GPD | MPM Gumbel | "
             "largest of the seeds | seeds for +-5 % |", "|---|---|---|---|---|---|---|---|---|---|"]
    for label, run in runs:
        for q in quantities:
            r = run["rows"].get(q)
            if r is None:
                continue
            lines.append(f"| {label} | {q} | {fmt_iv(r.std, r.std_lo, r.std_hi)} | "
                         f"{r.spectral_std:.3f} | " if math.isfinite(r.spectral_std) else
                         f"| {label} | {q} | {fmt_iv(r.std, r.std_lo, r.std_hi)} | - | ")
            lines[-1] += " | ".join(fmt_iv(getattr(r, f"mpm_{k}"), getattr(r, f"mpm_{k}_lo"), getattr(r, f"mpm_{k}_hi"))
                                    for k in ("rayleigh", "weibull", "gpd", "gumbel"))
            lines[-1] += f" | {r.max_max:.3f} | {r.seeds_for_5pct:.3g} |"
    return lines


def plot_models(path, runs):
    """Roll std and 3-hour MPM (Rayleigh and Gumbel routes) per filling, frozen / linear / VOF, with
    their 95 % intervals."""
    from hybrid.figures.plots import plt
    from hybrid.figures.sea_plots import finish

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for k, (model, label) in enumerate(MODELS):
        fills = [f for f in FILLS if (f, model) in runs]
        if not fills:
            continue
        rows = [runs[f, model]["rows"]["roll_deg"] for f in fills]
        x = np.array([100 * f for f in fills]) + 1.2 * (k - 1)
        for ax, names in ((axes[0], ("std",)), (axes[1], ("mpm_rayleigh", "mpm_gumbel"))):
            for j, n in enumerate(names):
                v = np.array([[getattr(r, n), getattr(r, f"{n}_lo"), getattr(r, f"{n}_hi")] for r in rows])
                ax.errorbar(x + 0.5 * j, v[:, 0], yerr=[v[:, 0] - v[:, 1], v[:, 2] - v[:, 0]], fmt="os"[j],
                            color=f"C{k}", capsize=3, label=f"{label}" + (f", {n[4:]}" if n != "std" else ""))
    axes[0].set(xlabel="filling (%)", ylabel="roll std (deg)", title="roll std, Hs 4 m, Tp 12 s, beam")
    axes[1].set(xlabel="filling (%)", ylabel="roll MPM over 3 h (deg)", title="most probable maximum")
    return finish(fig, path, axes, legend=7)


def main(argv=None):
    global FIG, RESULTS
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--vof-seeds", type=int, default=5)
    ap.add_argument("--vof-full", type=float, nargs="*", default=[0.18],
                    help="fillings whose VOF runs take --seeds seeds of --duration s, like the other tanks'")
    ap.add_argument("--vof-duration", type=float, default=5400.0)
    ap.add_argument("--skip-vof", action="store_true")
    ap.add_argument("--seeds", type=int, default=10, help="seeds of the frozen and linear runs (a smoke run: fewer)")
    ap.add_argument("--duration", type=float, default=10800.0, help="s per realisation of the frozen and linear runs")
    ap.add_argument("--results", type=Path, default=RESULTS, help="where the runs go")
    ap.add_argument("--smoke", action="store_true", help="write docs/seastates_smoke.md and its figures elsewhere")
    args = ap.parse_args(argv)
    RESULTS = args.results
    if args.smoke:
        FIG = RESULTS / "figures"

    from hybrid.figures.sea_plots import plot_exceedance, plot_gumbel, plot_spectra
    from hybrid.input.case import load_case
    from hybrid.model.seastate import SeaState
    from hybrid.model.setup import Setup
    from hybrid.timedomain.design_wave import run_design_wave

    FIG.mkdir(parents=True, exist_ok=True)
    case = load_case(CASE)
    setups = {}

    def setup(model, fill):
        if (model, fill) not in setups:
            setups[model, fill] = Setup.build(case, fill=fill, model=model, progress=False)
        return setups[model, fill]

    md = ["# The FPSO in irregular beam seas", "",
          "Generated by `python docs/make_seastates.py"
          + "".join(f" {a}" for a in (argv if argv is not None else sys.argv[1:]))
          + "` (its runs are `hybrid sea` sweeps under "
          "`results/seastates/`; every figure here is printed by that script). Long-crested JONSWAP seas "
          "(gamma 3.3), heading 90 deg, the case's roll damping ratio 0.10, linear tanks' modal damping 0.05. "
          "Intervals are 95 % (docs/cli.md, `hybrid sea`, says how each is made); the most probable maxima "
          "(MPM) are over 3 hours. Roll in deg, wall elevations in m.", ""]

    # 1. the example
    sea2 = SeaState(2.0, 12.0)
    ex = sea_run(setup("linear", 0.37), sea2, RESULTS / "hs2_linear_fill37", args.seeds, args.duration, args.jobs)
    md += ["## Hs 2 m, Tp 12 s, linear tanks at 37 %", "",
           "`hybrid sea cases/fpso.toml --hs 2 --tp 12 --tank linear --fill 0.37 --seeds 10 --duration 10800 "
           "--jobs 2`:", ""]
    md += stats_table([("linear 37 %", ex)], ["roll_deg", "heave_m", "aft_eta_port_m", "fore_eta_port_m"])
    r = ex["rows"]["roll_deg"]
    eta = np.array([e.std() for e in ex["records"].eta])
    band_std = sea2.significant_height / 4 * math.sqrt(sea2.band(setup("linear", 0.37).ship.database.omega)[2])
    md += ["", f"Cost: {ex['cpu']:.0f} CPU-s for the {args.seeds} realisations ({ex['cpu'] / args.seeds:.1f} CPU-s each). "
           f"The time domain's roll std is {100 * (r.std / r.spectral_std - 1):+.2f} % from the frequency domain's "
           f"sqrt(int |RAO|^2 S dw); the realised wave elevation's std over these {args.seeds} seeds is "
           f"{100 * (eta.mean() / band_std - 1):+.2f} % from the band's sqrt(m0) (seed to seed "
           f"{100 * eta.std(ddof=1) / eta.mean():.2f} %): what the time domain's std carries above the spectral "
           "one is mostly the realised sea's own, not the response's.", ""]
    png = plot_exceedance(FIG / "hs2_linear37_exceedance.png", ex["records"], r, MPM_DURATION,
                          "Hs 2 m, Tp 12 s, linear tanks 37 %: roll")
    md += [f"![roll exceedance](figures/seastates/{png.name})", ""]

    # 2. the design sea state per filling and model
    sea4 = SeaState(4.0, 12.0)
    runs = {}
    for model, label in MODELS:          # the VOF runs, the long ones, last
        for fill in FILLS:
            if model == "vof" and args.skip_vof:
                continue
            out = RESULTS / f"hs4_{model}_fill{round(100 * fill)}"
            seeds, dur = args.seeds, args.duration
            if model == "vof" and fill in args.vof_full:
                out = out.with_name(f"{out.name}_{seeds}x{dur / 3600:g}h")
            elif model == "vof":
                seeds, dur = args.vof_seeds, args.vof_duration
            runs[fill, model] = sea_run(setup(model, fill), sea4, out, seeds, dur, args.jobs)
    md += ["## The design sea state: Hs 4 m, Tp 12 s", "",
           f"Frozen and linear tanks: {args.seeds} seeds of {args.duration:.0f} s each; VOF sections: "
           + "; ".join(f"{round(100 * f)} % {runs[f, 'vof']['seeds']} seeds of {runs[f, 'vof']['duration']:.0f} s"
                       for f in FILLS if (f, "vof") in runs)
           + (" (fewer than 5 seeds: each record is cut into blocks for the intervals, which then hold "
              "within-record scatter only)" if any(r["seeds"] < 5 for (f, m), r in runs.items() if m == "vof") else "")
           + ". The spectral std is the frequency domain's with linear "
           "tanks in place of the VOF sections. The case counts the frozen liquid as one mass, the same at every "
           "filling (cases/fpso.toml [mass]), so the frozen rows are one run repeated. A VOF section's wall "
           "elevation is where the free surface meets the wall: in steep sloshing it follows the run-up of bores "
           "and jets, far from Gaussian, and the routes that model Gaussian peaks (Rayleigh) or extrapolate a "
           "fitted body (Weibull) then disagree with the seeds' own maxima: trust the largest of the seeds and "
           "the Gumbel route there, not the others. The VOF grid is the case's 96 x 68: the regular-wave grid "
           "study puts its roll within a few per cent of the peak of the grid-converged estimate at most "
           "points (docs/validation.md); no grid study was run in irregular seas, so the VOF rows carry that "
           "grid's error on top of their intervals.", ""]
    rows = []
    for fill in FILLS:
        rows += [(f"{label} {round(100 * fill)} %", runs[fill, model]) for model, label in MODELS
                 if (fill, model) in runs]
    md += stats_table(rows, ["roll_deg"]) + [""]
    md += stats_table(rows, ["aft_eta_port_m", "fore_eta_port_m"]) + [""]
    md += ["What the VOF tanks change against the linear tanks (roll std, and the 3-hour MPM by the Rayleigh "
           "route, whose interval rests on the std's; the Gumbel route's, from the seeds' maxima alone, is in the "
           "table above):", ""]
    for fill in FILLS:
        if (fill, "vof") not in runs:
            continue
        a, b = runs[fill, "linear"]["rows"]["roll_deg"], runs[fill, "vof"]["rows"]["roll_deg"]
        overlap = not (b.mpm_rayleigh_hi < a.mpm_rayleigh_lo or b.mpm_rayleigh_lo > a.mpm_rayleigh_hi)
        md.append(f"- {round(100 * fill)} %: roll std {b.std:.3f} deg (VOF) against {a.std:.3f} (linear), "
                  f"{100 * (b.std / a.std - 1):+.1f} %; MPM (Rayleigh) {b.mpm_rayleigh:.3f} against "
                  f"{a.mpm_rayleigh:.3f}, {100 * (b.mpm_rayleigh / a.mpm_rayleigh - 1):+.1f} %: "
                  + ("within the seeds' scatter (the intervals overlap)" if overlap else
                     "beyond the seeds' scatter (the intervals do not overlap)")
                  + (f"; the VOF interval is from blocks of {runs[fill, 'vof']['seeds']} seeds and too narrow"
                     if runs[fill, "vof"]["seeds"] < 5 else "") + ".")
    md += ["", "Cost per realisation (CPU-s; simulated seconds per CPU-second):", ""]
    for (fill, model), run in runs.items():
        per = run["cpu"] / run["seeds"]
        md.append(f"- {model} {round(100 * fill)} %: {per:.0f} CPU-s for {run['duration']:.0f} s "
                  f"({run['duration'] / per:.1f} s/CPU-s)")
    vof = {fill: run for (fill, model), run in runs.items() if model == "vof"}
    for fill, run in vof.items():
        per = run["cpu"] / run["seeds"] * 10800.0 / run["duration"]
        if run["seeds"] >= 10 and run["duration"] >= 10800.0:
            md += ["", f"VOF {round(100 * fill)} %: its {run['seeds']} realisations of {run['duration']:.0f} s took "
                   f"{run['cpu']:.0f} CPU-s, {run['cpu'] / 2 / 60:.0f} minutes of two cores (the target is 30; "
                   "the command's own wall time is in benchmarks/records/sea_vof_10x3h.txt)."]
        else:
            md += ["", f"VOF {round(100 * fill)} %: 10 realisations of 3 h would take {10 * per:.0f} CPU-s, "
                   f"{10 * per / 2 / 60:.0f} minutes of two cores (from its {run['seeds']} of {run['duration']:.0f} s)."]
    for fill in FILLS:
        if (fill, "vof") in runs and runs[fill, "vof"]["impacts"]:
            md += ["", f"Impacts, VOF {round(100 * fill)} % (threshold per probe: hybrid.analysis.impacts):", ""]
            from hybrid.studies.sea import impact_line

            md += [f"- {impact_line(r)}" for r in runs[fill, "vof"]["impacts"]]
    for fill in FILLS:
        if (fill, "vof") in runs:
            run = runs[fill, "vof"]
            png = plot_spectra(FIG / f"hs4_vof{round(100 * fill)}_spectra.png", run["records"], sea4, run["spectra"],
                               "roll_deg", f"Hs 4 m, Tp 12 s, VOF {round(100 * fill)} %")
            md += ["", f"![spectra VOF {round(100 * fill)} %](figures/seastates/{png.name})"]
    png = plot_models(FIG / "hs4_models.png", runs)
    md += ["", f"![frozen, linear and VOF tanks](figures/seastates/{png.name})"]
    for fill in FILLS:
        if (fill, "vof") in runs and runs[fill, "vof"]["impacts"]:
            from hybrid.figures.sea_plots import plot_impacts

            png = plot_impacts(FIG / f"hs4_vof{round(100 * fill)}_impacts.png", runs[fill, "vof"]["impacts"],
                               f"Hs 4 m, Tp 12 s, VOF {round(100 * fill)} %: impacts per hour")
            md += ["", f"![impacts VOF {round(100 * fill)} %](figures/seastates/{png.name})"]
    run = runs[0.18, "linear"]
    png = plot_gumbel(FIG / "hs4_linear18_gumbel.png", run["records"], run["rows"]["roll_deg"],
                      "Hs 4 m, Tp 12 s, linear tanks 18 %: roll")
    md += ["", f"![Gumbel](figures/seastates/{png.name})", ""]

    # 3. the design wave
    md += ["## The extreme through a design wave", "",
           "The most likely wave to give each filling's linear 3-hour roll MPM (the Rayleigh route of the linear "
           "tanks' row above), `hybrid.timedomain.design_wave`: run through linear tanks it must give that MPM back; "
           "through VOF sections it shows what their nonlinearity does to that extreme.", "",
           "| filling | target (linear MPM, deg) | linear tanks, TD | VOF 96 x 68, TD | VOF 3-h MPM (Rayleigh) | "
           "design wave / VOF MPM | design wave's CPU-s (VOF) |", "|---|---|---|---|---|---|---|"]
    verdicts = []
    for fill in FILLS:
        target = math.radians(runs[fill, "linear"]["rows"]["roll_deg"].mpm_rayleigh)
        _, _, lin, _ = run_design_wave(setup("linear", fill), sea4, 3, target)
        cells = [f"{round(100 * fill)} %", f"{math.degrees(target):.3f}", f"{math.degrees(lin):.3f}"]
        if not args.skip_vof:
            _, _, vpk, vcpu = run_design_wave(setup("vof", fill), sea4, 3, target)
            vr = runs.get((fill, "vof"))
            rr = vr["rows"]["roll_deg"] if vr else None
            ratio = math.degrees(vpk) / rr.mpm_rayleigh if rr else math.nan
            inside = rr is not None and rr.mpm_rayleigh_lo <= math.degrees(vpk) <= rr.mpm_rayleigh_hi
            cells += [f"{math.degrees(vpk):.3f}", fmt_iv(rr.mpm_rayleigh, rr.mpm_rayleigh_lo, rr.mpm_rayleigh_hi)
                      if rr else "-", f"{ratio:.2f}", f"{vcpu:.0f}"]
            verdicts.append(f"- {round(100 * fill)} %: the design wave through the VOF sections gives a roll "
                            f"{abs(100 * (ratio - 1)):.0f} % {'below' if ratio < 1 else 'above'} their 3-hour MPM, "
                            + ("inside its interval: the cheap route agrees" if inside else
                               "outside its interval: the cheap route does not stand in for the seeds here"))
        else:
            cells += ["-", "-", "-", "-"]
        md.append("| " + " | ".join(cells) + " |")
    md += [""] + verdicts + ["", "The design wave is made from the linear RAO and lasts a few periods: where the "
                             "VOF sections' response depends on a long build-up of sloshing, or departs from the "
                             "linear tanks' phase and amplitude, it is not the wave that makes their extreme."]
    page = RESULTS / "seastates_smoke.md" if args.smoke else DOCS / "seastates.md"
    page.write_text("\n".join(md) + "\n")
    print("\n".join(md))
    print(page)


if __name__ == "__main__":
    main()
