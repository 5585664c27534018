"""Seed 000's collision tests with the project's models: writes docs/collision.md and its figures.

Run: .venv/bin/python docs/make_collision.py [--out results/collision_report]
Runs `hybrid collide` with the linear and the VOF tanks (the dry tests once; finished tests are
read back, so a second call only rewrites the page), then the decrement sensitivity.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from hybrid.cli import main as hybrid
from hybrid.collision import load_collision_case, run_collision
from hybrid.collision.report import load_result, plot_energy_ratio, plot_pair, result_file, table_rows, wet_to_dry
from hybrid.collision.sloshing import graham_rodriguez

HERE = Path(__file__).parent
CASE = HERE.parent / "cases" / "tabri_collision.toml"
DECREMENTS = (0.0, 0.3, 0.6, 1.0, 2.0)


# the inputs chosen to match a measured figure: listed as such, never under "what agrees"
CALIBRATED = [
    "## Inputs chosen to match (calibrated, not validated by what they match)", "",
    "- The bulb's tip radius (8.0 mm): chosen so that dry N1-V7's first force peak lasts 0.100 s.",
    "- `log_decrement_fit` (cases/tabri_collision.toml): our own fit to the decrements of the VOF sections",
    "  stopped as in each wet test (`hybrid collide --fit-decrement`), not to the paper's Fig. 11,",
    "  whose values are not in the text: the linear tanks' damping is calibrated on the VOF tanks.",
    "- The hull's damping (cross-flow drag C_D = 1.0), the tanks' height (0.15 m) and breadth: chosen",
    "  (cases/README.md says from what).", ""]

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="results/collision_report")
    out = Path(ap.parse_args().out)
    for model in ("linear", "vof"):
        extra = ["--fit-decrement"] if model == "linear" and not (out / "decrement_vof.csv").exists() else []
        assert hybrid(["collide", str(CASE), "--tank", model, "--out", str(out), "--quiet", *extra]) == 0
    case = load_collision_case(CASE)
    results = {}
    for t in case.tests:
        for model in (("linear", "vof") if t.wet else ("rigid",)):
            results[(t.name, model)] = load_result(result_file(out, case, t, model)[2])
    rows = table_rows([r for r in results.values()], case)
    figs = HERE / "figures"
    figs.mkdir(exist_ok=True)
    plot_energy_ratio(figs / "collision_energy_ratio.png", rows, case)
    plot_pair(figs / "collision_S1-V7_N1-V7_linear.png", results[("S1-V7", "linear")], results[("N1-V7", "rigid")])
    plot_pair(figs / "collision_S1-V7_N1-V7_vof.png", results[("S1-V7", "vof")], results[("N1-V7", "rigid")])

    lines = ["# Ship collision with sloshing: seed 000's model tests", "",
             "Made by `python docs/make_collision.py` from `cases/tabri_collision.toml` (what the case",
             "chooses where the paper is silent is in cases/README.md). E_K0 = 1/2 (m + a_1) u0^2 of the",
             "striking ship; E_D the contact force's work over the penetration at the end of the run",
             f"({case.simulation.duration:g} s); Minorsky is eq. (1). The measured E_D of Tables C1 and C2",
             "are withheld from this project, so the comparison with the tests is with what the paper says",
             "in words: wet E_D about 80 % of dry, the linear model up to 10 % high at the low fillings,",
             "a first force peak of about 0.1 s, a second contact after about 0.1 s without.", "",
             "## Sloshing modes of the tanks (eqs 4-5, pi^3 in eq. 4)", "",
             "| test | tank | h_w/l_T | breadth (m) | m_1, m_2, m_3 (kg) | T_1 (s) |", "|---|---|---:|---:|---|---:|"]
    for t in case.tests:
        if t.wet and t.name.endswith("-V7"):
            for tk in case.tanks_for(t):
                gr = graham_rodriguez(tk.water_mass, tk.length, tk.depth, g=case.g)
                lines.append(f"| {t.name[:2]} | {tk.name} | {tk.fill_ratio:.2f} | {tk.breadth:.3f} | "
                             + ", ".join(f"{m:.2f}" for m in gr.mass) + f" of {tk.water_mass:g} | {gr.periods[0]:.2f} |")
    lines += ["", "## All tests", "",
              "| test | tanks | E_D (J) | E_D/E_K0 | Minorsky | max penetration (mm) | first peak (N) | "
              "first peak (s) | contacts |", "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['test']} | {r['tank_model']} | {r['E_D_J']:.3f} | {r['E_D_over_E_K0']:.4f} | "
                     f"{r['minorsky']:.4f} | {1e3 * r['max_penetration_m']:.1f} | {r['first_peak_force_N']:.1f} | "
                     f"{r['first_peak_duration_s']:.3f} | {r['contacts']} |")
    dry = [r for r in rows if r["tank_model"] == "rigid"]
    rel = [r["E_D_over_E_K0"] / r["minorsky"] for r in dry]
    dur = [r["first_peak_duration_s"] for r in dry]
    ratios = {m: [x[2] for x in wet_to_dry([r for r in rows if r["tank_model"] in (m, "rigid")])] for m in ("linear", "vof")}
    by = {(r["test"], r["tank_model"]): r for r in rows}
    dv = [by[(t.name, "vof")]["E_D_J"] / by[(t.name, "linear")]["E_D_J"] - 1 for t in case.tests if t.wet]
    phases = results[("S1-V7", "vof")].contact_intervals()
    lines += [""] + CALIBRATED + ["## What agrees and what does not", "",
              f"- Dry tests: E_D/E_K0 is {100 * (min(rel) - 1):.1f} to {100 * (max(rel) - 1):.1f} % off Minorsky's eq. (1)",
              "  (about half the elastic rebound of the foam, half the struck ship's roll and the striking",
              "  ship's pitch and heave; with the contact at both centres' height and a stiff unloading the",
              "  model gives eq. (1) to 1e-4, a test). First force peak "
              f"{min(dur):.3f}-{max(dur):.3f} s (N1-V7's 0.100 s is the bulb's calibration target, not a result).",
              f"- Wet against dry: {min(ratios['linear']):.3f}-{max(ratios['linear']):.3f} with the mass-spring tanks, "
              f"{min(ratios['vof']):.3f}-{max(ratios['vof']):.3f} with the VOF",
              "  sections: the paper's \"about 80 %\" at 37 and 47 % water (S1, S2); 90 % at S4's 21 %.",
              f"- VOF against mass-spring: E_D {100 * min(dv):+.2f} to {100 * max(dv):+.2f} %. The first contact (0.09 s) is",
              "  a twentieth of the sloshing period: the water answers it linearly, whatever happens",
              "  after. So the CFD tanks do not reproduce the paper's finding that its linear model is up",
              "  to 10 % high at low fillings; where that overestimate comes from is not settled here (the",
              "  measured E_D are withheld; the bulb, the hull's damping and the tanks' height are chosen).",
              "- S1-V7 (VOF) contacts: " + ", ".join(f"{a:.3f}-{b:.3f} s" for a, b in phases[:4])
              + f"; the second starts {phases[1][0] - phases[0][1]:.2f} s after the first ends,",
              "  against the paper's \"about 0.1 s\": the gap is set by how fast the struck ship",
              "  loses its sway speed, which this model resists with cross-flow drag alone (0.40 s without it).",
              "- The decrement: the energy measure falls with filling and rises with speed as Fig. 11",
              "  does; eq. (12)'s crest ratio is erratic in these shallow tanks (the impact wave steepens",
              "  into a bore, and in several tanks the run-up reaches the 0.15 m roof: crests of 52.7 and",
              "  75.6 mm). E_D changes by under 1.2 % for delta from 0 to 2 (the paper: a minor effect).",
              "- Speed: E_D/E_K0 hardly changes with u0 (the paper's Fig. 15b), since the paraboloid bulb",
              "  makes the contact linear and the sloshing is linear in the first contact."]
    lines += ["", "## Wet against dry (same masses and speed)", "", "| wet | dry | tanks | E_D wet/dry |",
              "|---|---|---|---:|"]
    for model in ("linear", "vof"):
        sub = [r for r in rows if r["tank_model"] in (model, "rigid")]
        for wet, dry, ratio, _ in wet_to_dry(sub):
            lines.append(f"| {wet} | {dry} | {model} | {ratio:.3f} |")
    lines += ["", "![E_D / E_K0 against mass ratio](figures/collision_energy_ratio.png)", "",
              "![S1-V7 against N1-V7, linear tanks](figures/collision_S1-V7_N1-V7_linear.png)", "",
              "![S1-V7 against N1-V7, VOF tanks](figures/collision_S1-V7_N1-V7_vof.png)", "",
              "## Sensitivity to the logarithmic decrement (linear tanks)", "",
              "| test | " + " | ".join(f"delta {d:g}" for d in DECREMENTS) + " |",
              "|---|" + "---:|" * len(DECREMENTS)]
    for t in case.tests:
        if t.wet and t.name.endswith("-V7"):
            ed = [run_collision(case, t, "linear", log_decrement=d).deformation_energy for d in DECREMENTS]
            lines.append(f"| {t.name} | " + " | ".join(f"{e:.3f} J" for e in ed) + " |")
    dec = out / "decrement_vof.csv"
    if dec.exists():
        from hybrid.collision.decrement import DecrementRun, fit

        rows_d = [line.split(",") for line in dec.read_text().splitlines()[1:]]
        lines += ["", "## The decrement measured on the VOF sections (`hybrid collide --fit-decrement`)", "",
                  "Each wet tank alone, stopped by a half-sine deceleration that takes off the speed the",
                  "striking ship loses in the first contact, over that contact's duration (both from the",
                  "mass-spring run), then held. Over the first and second natural period: eq. (12) from the",
                  "largest elevations X1, X2 at a probe 5 % of l_T from the fore wall, and the equivalent",
                  "oscillator's delta = 1/2 ln(E1 / E2) from the liquid's mean mechanical energy (the fit's).", "",
                  "| test | tank | h_w/l_T | u0 (m/s) | speed loss (m/s) | X1 (mm) | X2 (mm) | delta, eq. 12 | "
                  "delta, energy |", "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
        runs = []
        for r in rows_d:
            lines.append(f"| {r[0]} | {r[1]} | {float(r[2]):.2f} | {float(r[3]):.1f} | {float(r[4]):.3f} | "
                         f"{1e3 * float(r[6]):.1f} | {1e3 * float(r[7]):.1f} | {float(r[8]):.3f} | {float(r[9]):.3f} |")
            runs.append(DecrementRun(r[0], r[1], float(r[2]), float(r[3]), float(r[4]), float(r[5]),
                                     (float(r[6]), float(r[7])), float(r[8]), float(r[9]), np.zeros(0), np.zeros(0),
                                     np.zeros(0)))
        c, rms = fit(runs)
        lines += ["", f"Least-squares fit: delta = {c[0]:.3f} + {c[1]:.3f} h_w/l_T + {c[2]:.3f} u0, rms residual "
                  f"{rms:.3f}."]
    lines.append("")
    (HERE / "collision.md").write_text("\n".join(lines))
    print(HERE / "collision.md")


if __name__ == "__main__":
    main()
