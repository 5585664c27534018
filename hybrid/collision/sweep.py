"""Collision tests as a resumable set: each test's result file is read back when everything that
made it is unchanged (hybrid.studies.provenance), else the test is run again; the figures, the decrement
fit and the decrement sensitivity that `hybrid collide` offers on top."""
from __future__ import annotations

from pathlib import Path

from hybrid.studies.provenance import recompute_line, stale_reason
from hybrid.timedomain.results import write_csv

from . import run_collision
from .case import dry_twin
from .report import load_result, plot_energy_ratio, plot_pair, result_file, save_result


class CollisionSet:
    """The tests of one collision case with one tank model, stored in `out`."""

    def __init__(self, case, tests, model, out, duration=None, progress_bar=None):
        self.case, self.tests, self.model, self.out = case, list(tests), model, Path(out)
        self.duration, self.progress_bar = duration, progress_bar
        self.out.mkdir(parents=True, exist_ok=True)

    def _where(self, test, model):
        label = model if test.wet else "rigid"
        return (label,) + result_file(self.out, self.case, test, label, self.duration)

    def recompute_line(self):
        """One line: how many tests are run again because what made their stored result changed."""
        def why(test):
            _, words, prov, path = self._where(test, self.model)
            return None if path.exists() else stale_reason(self.out, words, prov, ".h5")

        return recompute_line("collide", (why(t) for t in self.tests))

    def one(self, test, model=None):
        """(result, read back?) of one test, run and stored if not on disk."""
        label, _, prov, path = self._where(test, model or self.model)
        res = load_result(path)
        if res is not None:
            return res, True
        bar = self.progress_bar(test) if (label == "vof" and self.progress_bar) else None
        progress = None if bar is None else (lambda k, n: (setattr(bar, "total", n), bar.update(k - bar.n)))
        try:
            res = run_collision(self.case, test, label, duration=self.duration, progress=progress)
        finally:
            if bar is not None:
                bar.close()
        save_result(path, res, {"case": str(self.case.path), "test": test.name, "tank_model": label}, prov)
        return res, False

    def figures(self, results, rows, pair=None):
        """The force history of one wet test beside its dry twin, and the energy ratios: paths."""
        out, by = [], {r.test: r for r in results}
        pair = pair or ("S1-V7" if "S1-V7" in by else None)
        for r in results:
            twin = dry_twin(r.test)
            if twin and (pair is None or r.test == pair) and any(t.name == twin for t in self.case.tests):
                dry = by.get(twin) or self.one(self.case.test(twin), "rigid")[0]
                out.append(plot_pair(self.out / f"force_{r.test}_{twin}_{self.model}.png", r, dry))
                break
        out.append(plot_energy_ratio(self.out / f"energy_ratio_{self.model}.png", rows, self.case))
        return out

    def fit_decrement(self, say=print):
        """Each wet tank's sloshing decrement on its VOF section after the impact (eq. 12), written
        to decrement_vof.csv, and the fit delta = c0 + c1 h_w/l_T + c2 u0, each said as it comes;
        returns the csv's path."""
        from .decrement import fit, measure_tests

        say("sloshing decrement of each wet tank on its VOF section after the impact (eq. 12):")
        runs = measure_tests(self.case, self.tests, progress=lambda r: say(
            f"  {r.test:7s} {r.tank:4s} h_w/l_T {r.fill_ratio:.2f} u0 {r.u0:.1f} m/s: speed loss {r.speed_loss:.3f} "
            f"m/s over {r.pulse:.3f} s, crests {1e3 * r.crests[0]:.1f} / {1e3 * r.crests[1]:.1f} mm (delta "
            f"{r.delta_crests:.3f}), delta from the energy {r.delta:.3f}"))
        path = write_csv(self.out / "decrement_vof.csv",
                         ["test", "tank", "fill_ratio", "u0_m_s", "speed_loss_m_s", "pulse_s", "X1_m", "X2_m",
                          "log_decrement_crests", "log_decrement"],
                         [[r.test, r.tank, r.fill_ratio, r.u0, r.speed_loss, r.pulse, r.crests[0], r.crests[1],
                           r.delta_crests, r.delta] for r in runs], [None, None, "g", "g"] + [".6g"] * 6)
        try:
            c, rms = fit(runs)
            say(f"fit: delta = {c[0]:.3f} + {c[1]:.3f} h_w/l_T + {c[2]:.3f} u0 (rms residual {rms:.3f}); "
                f"[sloshing] log_decrement_fit = [{c[0]:.4g}, {c[1]:.4g}, {c[2]:.4g}]")
        except ValueError as e:
            say(f"fit: {e}")
        return path

    def decrement_sensitivity(self, decrements, say=print):
        """E_D of each wet test with the linear tanks at each log decrement, said a test a line and
        written to decrement_sensitivity.csv; returns its path."""
        say("sensitivity of E_D to the log decrement (linear tanks):")
        rows = []
        for test in self.tests:
            if not test.wet:
                continue
            vals = []
            for d in decrements:
                r = run_collision(self.case, test, "linear", log_decrement=d, duration=self.duration)
                vals.append(r.deformation_energy)
                rows.append([test.name, d, r.deformation_energy, r.deformation_energy / r.E_K0])
            say(f"  {test.name}: " + ", ".join(f"delta {d:g}: {v:.3f} J" for d, v in zip(decrements, vals)))
        return write_csv(self.out / "decrement_sensitivity.csv", ["test", "log_decrement", "E_D_J", "E_D_over_E_K0"],
                         rows, [None, "g", ".6g", ".6g"])
