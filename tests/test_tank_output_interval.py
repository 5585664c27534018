"""`hybrid tank`: how often the rows are written never changes the physics.

The tank marches on its own step (hybrid.timedomain.tankrun: [run] time_step, by default from the grid and the
motion); [run] output_interval only picks the rows. Before, the output interval was the step the
tank was advanced by, so on a 10 x 8 grid F_h at t = 0.05 s read -4.63 / -3.62 / -3.03 / -2.97 N/m
for output intervals 0.05 / 0.01 / 0.001 / 0.0001 s.
"""
from pathlib import Path

import numpy as np
import pytest

from hybrid.cli import main
from hybrid.input.case import CaseError
from hybrid.timedomain.tankrun import load_tank_case, run_tank

REF = Path(__file__).parents[1] / "cases" / "tank_sway.toml"
PROBES = "probes = [-0.45, 0.45]\npressure_probes = [[-0.5, 0.1], [0.5, 0.3]]"


def _coarse(tmp_path, interval, extra="", name="tank.toml"):
    """The reference sway tank on 10 x 8 cells for 1 s, with two wall pressure probes."""
    text = (REF.read_text().replace("cells = [100, 70]", "cells = [10, 8]").replace("duration = 20.0", "duration = 1.0")
            .replace("output_interval = 0.01", f"output_interval = {interval}")
            .replace("probes = [-0.45, 0.45]   # m", PROBES + extra))
    p = tmp_path / name
    p.write_text(text)
    return p


def _run(tmp_path, interval, extra=""):
    spec = load_tank_case(_coarse(tmp_path, interval, extra, f"tank_{interval}.toml"))
    result = run_tank(spec, progress=False)
    return result, spec["tank"].steps


def test_the_output_interval_does_not_change_the_physics(tmp_path):
    """Output every 0.01, 0.05 and 0.025 s: the same march (same sub-steps), so the same elevations,
    loads and pressures at the common times 0.05, 0.10, ... s, bit for bit; the 0.025 s rows that
    fall between two 0.01 s steps are the linear interpolation of the steps' ends (to 1e-12), and no
    sub-step pressure peak is lost."""
    runs = {iv: _run(tmp_path, iv) for iv in (0.01, 0.05, 0.025)}
    (fine, steps), cols = runs[0.01], runs[0.01][0]["columns"]
    assert fine["time_step"] == 0.01
    assert {r["time_step"] for r, _ in runs.values()} == {0.01}
    assert {s for _, s in runs.values()} == {steps}                  # the same sub-steps, whatever is written
    a = fine["rows"]
    assert a.shape[0] == 100 and np.allclose(a[:, 0], 0.01 * np.arange(1, 101))
    fh, eta = cols.index("Fh_N_per_m"), cols.index("eta_1_m")
    assert np.ptp(a[:, fh]) > 10.0 and np.ptp(a[:, eta]) > 5e-3    # the liquid is sloshing
    for iv in (0.05, 0.025):
        b = runs[iv][0]["rows"]
        assert b.shape[0] == round(1.0 / iv)
        common = np.isclose(b[:, 0][:, None], a[:, 0][None, :], rtol=0, atol=1e-12)
        i, j = np.nonzero(common)
        assert len(i) == 20                                            # 0.05, 0.10, ..., 1.00
        n_value = len(cols) - 4                                        # all but the two probes' peaks and wetness
        np.testing.assert_array_equal(b[i, 1:n_value], a[j, 1:n_value])
        np.testing.assert_array_equal(b[i, fh], a[j, fh])
        np.testing.assert_array_equal(b[i, eta], a[j, eta])
        # no peak lost: the largest sub-step pressure and wetness of the run are in the rows however
        # often they are written
        np.testing.assert_array_equal(b[:, n_value:].max(axis=0), a[:, n_value:].max(axis=0))
    c = runs[0.025][0]["rows"]
    odd = c[0::2]                                                      # 0.025, 0.075, ...: mid-step
    k = np.rint(odd[:, 0] / 0.01 - 0.5).astype(int)                    # 0.02 -> row 1, 0.03 -> row 2
    mid = 0.5 * (a[k - 1] + a[k])
    np.testing.assert_allclose(odd[:, 1:-4], mid[:, 1:-4], rtol=1e-12, atol=1e-12)


def test_the_reference_case_keeps_its_step():
    """cases/tank_sway.toml (100 x 70 cells, written every 0.01 s) marches on 0.01 s, the step its
    output interval gave it before: its results are unchanged (bit for bit)."""
    assert load_tank_case(REF)["time_step"] == 0.01


def test_an_output_interval_finer_than_the_step_is_refused(tmp_path, capsys):
    """Rows the solver never computed are not made up: an output interval below the step is refused in
    one line naming [run] output_interval and the smallest interval allowed; a finer [run] time_step
    lets it through (and is the step the tank then marches on)."""
    with pytest.raises(CaseError, match=r"\[run\] output_interval \(0\.001 s\) is finer than the tank's time step "
                                        r"\(0\.01 s\).*give output_interval >= 0\.01 s"):
        load_tank_case(_coarse(tmp_path, 0.001))
    bad = _coarse(tmp_path, 0.0001)
    assert main(["tank", str(bad), "--out", str(tmp_path / "out.h5"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "output_interval" in err and ">= 0.01 s" in err
    assert not (tmp_path / "out.h5").exists()
    spec = load_tank_case(_coarse(tmp_path, 0.001, "\ntime_step = 0.001"))
    assert spec["time_step"] == 0.001
    with pytest.raises(CaseError, match="time_step: must be > 0"):
        load_tank_case(_coarse(tmp_path, 0.01, "\ntime_step = -0.01"))
