"""Bad case files give one clear error naming the key and the fix."""
import re
from pathlib import Path

import pytest

from hybrid.input.case import CaseError, load_case

FPSO = Path(__file__).parents[1] / "cases" / "fpso.toml"


def test_fpso_case_loads():
    c = load_case(FPSO)
    assert c.hull.length == 285.0 and c.hull.beam == 63.0 and c.hull.draught == 13.0
    assert c.mass.mass == pytest.approx(1025.0 * 220017.6)
    assert c.reference_point[2] == pytest.approx(12.85 - 13.0)
    assert c.fillings == (0.18, 0.37, 0.56)
    assert [t.name for t in c.tanks] == ["aft", "fore"]
    assert c.bem.omega[0] == 0.05 and c.bem.omega[-1] == 1.8
    assert 0.5 in c.bem.omega and len(set(c.bem.omega)) == len(c.bem.omega)


def _edit(tmp_path, old, new):
    text = FPSO.read_text()
    assert re.search(old, text, flags=re.M), old
    p = tmp_path / "case.toml"
    p.write_text(re.sub(old, new, text, count=1, flags=re.M))
    return p


@pytest.mark.parametrize("old,new,match", [
    (r"^draught = 13.0", "draught = -13.0", r"\[hull\] draught: must be > 0"),
    (r"^beam = 63.0.*$", "", r"\[hull\] beam: missing"),
    (r"^fillings = .*$", "fillings = [0.18, 1.2]", r"fillings: must be in \(0, 1\), got 1.2"),
    (r"^KG = 12.85", "KG = nan", r"\[mass\] KG: is NaN"),
    (r"^panel_size = 3.4", "panel_sise = 3.4", r"\[hull\] unknown key\(s\) panel_sise"),
    (r"^correction = \"kim\"", "correction = \"kimm\"", r"\[irf\] correction: must be one of"),
    (r"^x_range = \[-49.68, 0.0\]", "x_range = [-40.0, 0.0]", r"does not span the length"),
    (r"^radii_of_gyration = .*$", "radii_of_gyration = [22.05, 71.25]", r"must have 3 numbers"),
])
def test_bad_input_names_the_key(tmp_path, old, new, match):
    with pytest.raises(CaseError, match=match):
        load_case(_edit(tmp_path, old, new))


def test_older_key_names_still_read_the_same_case(tmp_path):
    """roll_ratio and damping_ratio are the older names of roll_damping_ratio and
    tank_damping_ratio: a case with them parses to the same settings; both names at once is an
    error that names them."""
    new = load_case(FPSO)
    p = _edit(tmp_path, r"^roll_damping_ratio = 0.10", "roll_ratio = 0.10")
    p.write_text(p.read_text().replace("tank_damping_ratio = 0.05", "damping_ratio = 0.05"))
    old = load_case(p)
    assert (old.damping, old.tank_model) == (new.damping, new.tank_model)
    with pytest.raises(CaseError, match=r"\[damping\] roll_ratio: is another name of roll_damping_ratio"):
        load_case(_edit(tmp_path, r"^roll_damping_ratio = 0.10", "roll_damping_ratio = 0.10\nroll_ratio = 0.2"))


def test_missing_file_and_bad_toml(tmp_path):
    with pytest.raises(CaseError, match="no such case file"):
        load_case(tmp_path / "nope.toml")
    p = tmp_path / "bad.toml"
    p.write_text("[hull\nkind = 1")
    with pytest.raises(CaseError, match="not valid TOML"):
        load_case(p)
