"""Filter expressions: what they keep, checked against a plain comprehension over the same
rows, and the message for each kind of bad expression (never eval)."""

import math

import pytest

from app.tui.filter_expr import FilterError, parse_filter
from app.tui.sheets import FEASIBILITY_COLUMNS, Cell, Row


def row(pds: str, tr: str, ratio: float, m_v: float, feasible: bool) -> Row:
    cells = {"pds": Cell(pds, pds), "tr": Cell(tr, tr), "ratio": Cell(ratio, f"{ratio:g}"),
             "m_v": Cell(m_v, "—" if math.isnan(m_v) else f"✓ {m_v:.2f}"),
             "verdict": Cell(float(feasible), "✓ feasible" if feasible else "✗ T2max")}
    return Row(f"{pds}/{tr}", cells, 0, 0, feasible)


ROWS = [row(p, t, r, m, f) for p, t, r, m, f in [
    ("PDS1", "G3", 3, 0.8, False), ("PDS1", "G12", 12, 1.3, True), ("PDS2", "G9", 9, 2.5, True),
    ("PDS2", "G16", 16, math.nan, False), ("PDS4", "G9", 9, 1.2, True)]]


def kept(text: str) -> list[str]:
    expr = parse_filter(text, FEASIBILITY_COLUMNS)
    return [r.key for r in ROWS if expr.keep(r)]


@pytest.mark.parametrize("text,wanted", [
    ("m_v >= 1.2 and ratio <= 12", lambda r: r["m_v"] >= 1.2 and r["ratio"] <= 12),
    ("M_v < 1.2 or i_t > 10", lambda r: r["m_v"] < 1.2 or r["ratio"] > 10),
    ("not (pds == pds1 or ratio = 9)", lambda r: not (r["pds"] == "PDS1" or r["ratio"] == 9)),
    ("pds != 'PDS2' and feasible", lambda r: r["pds"] != "PDS2" and r["feasible"]),
    ("verdict ~ t2max", lambda r: not r["feasible"]),
])
def test_expressions_keep_what_the_comparisons_say(text, wanted):
    plain = [{"pds": r.cells["pds"].value, "tr": r.cells["tr"].value, "ratio": r.cells["ratio"].value,
              "m_v": r.cells["m_v"].value, "feasible": r.feasible} for r in ROWS]
    assert kept(text) == [r.key for r, p in zip(ROWS, plain) if wanted(p)]


def test_a_check_that_does_not_apply_passes_no_comparison():
    assert "PDS2/G16" not in kept("m_v < 100") and "PDS2/G16" not in kept("m_v >= 0")
    assert "PDS2/G16" in kept("not m_v >= 0")


@pytest.mark.parametrize("text,message", [
    ("axis9.worst >= 1", "unknown column 'axis9.worst' at character 1"),
    ("ratio <= twelve", "ratio holds numbers: expected a number after '<=', found 'twelve'"),
    ("ratio <=", "the expression ends too soon"),
    ("ratio 12", "expected a comparison (< <= > >= == != ~) after 'ratio', found '12'"),
    ("(ratio < 3", "a ')' is missing for the '(' at character 1"),
    ("ratio < 3 m_v > 1", "expected 'and' or 'or' at character 11, found 'm_v'"),
    ("and ratio < 3", "expected a column name at character 1, found 'and'"),
    ("ratio < 3 and", "the expression ends too soon"),
    ("b", "unknown column 'b'"),
    ("ratio < __import__('os')", "expected a number after '<', found '__import__'"),
])
def test_bad_expressions_say_where_and_what(text, message):
    with pytest.raises(FilterError) as err:
        parse_filter(text, FEASIBILITY_COLUMNS)
    assert message in str(err.value)


def test_an_empty_text_is_no_filter():
    assert parse_filter("  ", FEASIBILITY_COLUMNS) is None
