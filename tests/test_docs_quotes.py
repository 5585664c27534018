"""The docs quote what was measured (issue 25): every quote in docs/quotes.toml is in its doc, and
every number in it is in its source, a record a script printed (benchmarks/records/) or the test
that asserts it. A script run again that prints other figures, a test whose tolerance changed, or
a doc edited away from its source fails here."""
import ast
import re
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[1]
QUOTES = tomllib.loads((ROOT / "docs" / "quotes.toml").read_text())["quote"]
NUMBER = re.compile(r"(?<![\w.])[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def flat(text):
    return " ".join(text.split())


def numbers(text):
    text = re.sub(r"(?<=\d),(?=\d{3}\b)", "", text)          # 3,379 as 3379
    return {n.lstrip("+-") for n in NUMBER.findall(text)}


def function_source(spec):
    """The source of FILE::FUNCTION, its docstring and comments included."""
    path, name = spec.split("::")
    text = (ROOT / path).read_text()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.FunctionDef) and node.name == name:
            return "\n".join(text.splitlines()[node.lineno - 1 - len(node.decorator_list):node.end_lineno])
    raise AssertionError(f"{spec}: no such test")


@pytest.mark.parametrize("q", QUOTES, ids=[f"{q['doc']}: {q['says'][:40]}" for q in QUOTES])
def test_a_quoted_figure_is_what_its_source_says(q):
    doc = flat((ROOT / q["doc"]).read_text())
    assert flat(q["says"]) in doc, f"{q['doc']} no longer says: {q['says']}"
    if "record" in q:
        record = (ROOT / q["record"]).read_text()
        for key in ("# command:", "# in:", "# machine:", "# date:"):
            assert key in record, f"{q['record']} has no '{key}' line: a record says what made it"
        source = record
    else:
        source = function_source(q["test"])
    missing = numbers(q["says"]) - numbers(source)
    assert not missing, f"{q['doc']} quotes {sorted(missing)} which {q.get('record') or q['test']} does not hold"


def test_the_check_finds_a_stale_figure(tmp_path):
    """The check itself can fail: a figure changed in the quote is not in the record."""
    q = next(q for q in QUOTES if "record" in q)
    record = (ROOT / q["record"]).read_text()
    figure = sorted(numbers(q["says"]))[0]
    stale = re.sub(rf"(?<![\d.]){re.escape(figure)}(?![\d.])", "98765", q["says"], count=1)
    assert numbers(stale) - numbers(record) == {"98765"}
