"""The collision case file is checked on load like the ship case: each impossible input is one
CaseError line naming the file, the table and key, and the fix; the shipped case loads."""
from pathlib import Path

import pytest

from hybrid.cli import main
from hybrid.collision import load_collision_case
from hybrid.input.case import CaseError

CASE = Path(__file__).parents[1] / "cases" / "tabri_collision.toml"


def _edited(tmp_path, old, new):
    text = CASE.read_text()
    assert old in text, old
    p = tmp_path / "bad_collision.toml"
    p.write_text(text.replace(old, new, 1))       # the first occurrence only
    return p


BAD = [  # (old text, new text, the "[table] key:" the message must name)
    # a tank reaching 1.29 m from midship on a 2.29 m model
    ("x_centres = [0.45, -0.45]", "x_centres = [1.0, -0.45]", "[tanks] x_centres:"),
    # fore and aft swapped: the fore water would sit in the aft tank
    ("x_centres = [0.45, -0.45]", "x_centres = [-0.45, 0.45]", "[tanks] x_centres:"),
    # was truncated to 96 cells
    ("vof_cells = [96, 25]", "vof_cells = [96.7, 25]", "[sloshing] vof_cells:"),
    # S1-V4's 5 kg at h_w / l_T = 0.008 needs a tank 1.9 m wide on a 0.234 m ship
    ("fill_ratio = [0.08, 0.13]", "fill_ratio = [0.008, 0.13]", "[tests[0]] fill_ratio:"),
    # N1-V4: 22.1 + 80 kg against its loading's 35.1 kg
    ('water = [5.0, 8.0]\nloading = "dry_6.75"', 'water = [40.0, 40.0]\nloading = "dry_6.75"', "[tests[12]] water:"),
    # a 5 m draught on the 30.5 kg struck model (block coefficient 0.01)
    ("draught = 0.060", "draught = 5.0", "[struck] draught:"),
    # a loading at a tenth of its draught (block coefficient 9.5)
    ("draught = 0.055", "draught = 0.0055", "[loadings[0]] draught:"),
    ("name = \"S1-V10\"", "name = \"S1-V7\"", "[tests[2]] name:"),
    ("name = \"dry_6.5\"", "name = \"wet_6.5\"", "[loadings[2]] name:"),
]


def test_shipped_case_loads():
    case = load_collision_case(CASE)
    assert len(case.tests) == 21 and len({t.name for t in case.tests}) == 21
    assert case.sloshing.vof_cells == (96, 25)


@pytest.mark.parametrize("old, new, key", BAD, ids=[b[2] + b[1][:12] for b in BAD])
def test_bad_input_is_one_line_naming_the_key(tmp_path, old, new, key):
    bad = _edited(tmp_path, old, new)
    with pytest.raises(CaseError) as e:
        load_collision_case(bad)
    msg = str(e.value)
    assert "\n" not in msg, msg
    assert str(bad) in msg and key in msg, msg


@pytest.mark.parametrize("old, new, says", [
    ("draught = 0.060", "draught = 5.0", "block coefficient"),
    ('water = [5.0, 8.0]\nloading = "dry_6.75"', 'water = [40.0, 40.0]\nloading = "dry_6.75"', "within 3 %"),
    ("fill_ratio = [0.08, 0.13]", "fill_ratio = [0.008, 0.13]", "test .S1-V4.: 5 kg .* 1.91 m wide"),
    ("vof_cells = [96, 25]", "vof_cells = [96.7, 25]", "whole number"),
])
def test_messages_say_the_limit(tmp_path, old, new, says):
    with pytest.raises(CaseError, match=says):
        load_collision_case(_edited(tmp_path, old, new))


def test_cli_refuses_before_writing(tmp_path, capsys):
    bad = _edited(tmp_path, "x_centres = [0.45, -0.45]", "x_centres = [1.0, -0.45]")
    out = tmp_path / "o"
    assert main(["collide", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "[tanks] x_centres:" in err[0], err
    assert not out.exists() or not any(out.iterdir())      # nothing half-made
