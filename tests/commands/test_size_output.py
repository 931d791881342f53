"""`kaplane size`: the order and the cut of the pairs against plain Python sorts, the streamed
outputs against the JSON document, the wording of counts and figures."""

import csv
import io
import json
import math
from dataclasses import replace

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.cli import main
from app.engine.export import (SORTS, STREAM_KEYS, limiting_keys, pair_count, pair_document,
                               pair_order, pds_order)
from app.engine.study import size_study
from app.model.catalog import load_catalog
from app.model.cycle import load_cycle
from app.wording import figure, plural

CYCLE = PROJECT_ROOT / "cycles" / "palletiser-lift.yaml"
CATALOG = PROJECT_ROOT / "catalogs" / "datasheets.yaml"


@pytest.fixture(scope="module")
def sizing():
    return size_study(load_cycle(CYCLE), load_catalog(CATALOG))


def python_order(table, sort, feasible_only):
    """The pairs as a stable Python sort by the documented keys would list them."""
    key = {"margin": lambda p, t: -table.worst[p, t],
           "size": lambda p, t: (table.tau_rated[p], table.ratio[t]),
           "pds": lambda p, t: (p, table.ratio[t]),
           "ratio": lambda p, t: (table.ratio[t], p),
           "rms": lambda p, t: -table.m_tau_rated[p, t],
           "peak": lambda p, t: -table.m_tau_peak[p, t],
           "speed": lambda p, t: -table.m_v[p, t]}[sort]
    pairs = [(p, t) for p in range(len(table.pds_ids)) for t in range(len(table.transmission_ids))
             if table.feasible[p, t] or not feasible_only]
    return sorted(pairs, key=lambda pt: (not table.feasible[pt], key(*pt)))


@pytest.mark.parametrize("sort", SORTS)
@pytest.mark.parametrize("ideal, feasible_only", [(False, False), (True, False), (False, True)])
def test_pair_order_is_the_documented_sort(sizing, sort, ideal, feasible_only):
    for a in sizing.axes:
        table = a.table(ideal)
        ps, ts = pair_order(table, feasible_only, sort)
        assert list(zip(ps.tolist(), ts.tolist())) == python_order(table, sort, feasible_only)


@pytest.mark.parametrize("sort", SORTS)
def test_the_first_pairs_are_the_head_of_the_whole_order(sizing, sort):
    table = sizing.axes[0].real
    worst = table.worst.copy()
    worst[::3, 1] = np.nan           # margins that do not apply, and ties in every key
    worst[1::4] = np.round(worst[1::4], 1)
    tied = replace(table, worst=worst, m_v=np.round(table.m_v, 1))
    for t in (table, tied):
        for feasible_only in (False, True):
            whole = pair_order(t, feasible_only, sort)
            assert pair_count(t, feasible_only) == len(whole[0])
            for limit in (1, 2, 5, 17, int(t.feasible.sum()), int(t.feasible.sum()) + 3,
                          len(whole[0]) - 1, len(whole[0]), len(whole[0]) + 5):
                head = pair_order(t, feasible_only, sort, limit)
                assert all(np.array_equal(h, w[:max(limit, 0)]) for h, w in zip(head, whole))


def test_limiting_keys_are_each_pairs_limiting_margin(sizing):
    for a in sizing.axes:
        ps, ts = pair_order(a.real)
        assert limiting_keys(a.real, ps, ts).tolist() == [a.real.limiting(p, t)
                                                          for p, t in zip(ps, ts)]


def test_pds_order_keeps_those_with_the_best_pairs(sizing):
    for a in sizing.axes:
        table = a.real
        n = len(table.pds_ids)
        assert pds_order(table, 0).tolist() == list(range(n)) == pds_order(table, n).tolist()

        def rank(p):  # a feasible pair first, then the best worst margin among those that count
            feasible = [table.worst[p, t] for t in range(table.worst.shape[1]) if table.feasible[p, t]]
            return (not feasible, -max(feasible or table.worst[p]))
        assert pds_order(table, 4).tolist() == sorted(range(n), key=rank)[:4]


def run(capsys, *args):
    assert main(["size", "--cycle", str(CYCLE), "--catalog", str(CATALOG), *args]) == 0
    return capsys.readouterr().out


def same(streamed, documented):
    if documented is None or (isinstance(documented, float) and not math.isfinite(documented)):
        return streamed is None
    return streamed == documented


@pytest.mark.parametrize("ideal", [False, True])
def test_json_lines_carry_the_documents_pairs_in_order(capsys, sizing, ideal):
    flags = ["--ideal"] if ideal else []
    lines = run(capsys, "--format", "jsonl", "--sort", "ratio", *flags).splitlines()
    doc = json.loads(run(capsys, "--json", "--limit", "0", "--sort", "ratio", *flags))
    expected = [(a["name"], pair) for a in doc["axes"] for pair in a["pairs"]]
    assert len(lines) == len(expected) == sum(a.real.feasible.size for a in sizing.axes)
    for line, (axis, pair) in zip(lines, expected):
        row = json.loads(line)
        assert row.pop("axis") == axis and set(row) == set(pair) - {"reasons"}
        assert all(same(row[k], pair[k]) for k in row), (row, pair)


def test_csv_has_one_header_and_the_same_numbers(capsys, sizing):
    rows = list(csv.DictReader(io.StringIO(run(capsys, "--format", "csv", "--feasible-only"))))
    a = sizing.axes[0]
    ps, ts = pair_order(a.real, feasible_only=True)
    mine = [r for r in rows if r["axis"] == a.name]
    assert len(rows) == sum(int(x.real.feasible.sum()) for x in sizing.axes)
    for row, p, t in zip(mine, ps, ts):
        pair = pair_document(a.real, int(p), int(t))
        assert (row["pds"], row["transmission"]) == (pair["pds"], pair["transmission"])
        for key in ("k_m", "tau_m_rms", "m_v", "m_tau_peak", "worst", "regen_energy"):
            assert float(row[key]) == pair[key]
        assert row["m_envelope"] == "" and row["feasible"] == "true"


def test_an_empty_stream_is_a_header_only(capsys):
    cycle = PROJECT_ROOT / "cycles" / "indexing-table.yaml"  # no pair of paper.yaml is feasible
    assert main(["size", "--cycle", str(cycle), "--format", "csv", "--feasible-only"]) == 0
    assert capsys.readouterr().out.splitlines() == [",".join(STREAM_KEYS)]


def test_limit_cuts_the_json_as_the_tables(capsys, sizing):
    whole = json.loads(run(capsys, "--json", "--limit", "0"))
    cut = json.loads(run(capsys, "--json", "--limit", "3"))
    for a, b, axis in zip(whole["axes"], cut["axes"], sizing.axes):
        assert b["pairs"] == a["pairs"][:3] and b["pairs_total"] == len(a["pairs"])
        assert [p["id"] for p in b["pds"]] == [axis.pds.ids[p] for p in pds_order(axis.real, 3)]
        assert b["pds_total"] == len(a["pds"]) == len(axis.pds.ids)
    text = run(capsys, "--limit", "3")
    assert f"{len(sizing.axes[0].pds.ids) - 3} more PDS" in text


def test_json_and_a_stream_together_are_refused(capsys):
    assert main(["size", "--json", "--format", "csv"]) == 2
    assert "--format csv as well" in capsys.readouterr().err


@pytest.mark.parametrize("n, text", [(0, "0 axes"), (1, "1 axis"), (2, "2 axes"),
                                     (10_000, "10,000 axes")])
def test_plural(n, text):
    assert plural(n, "axis", "axes") == text


@pytest.mark.parametrize("value, text", [(10_349.0, "10,300"), (6940.2, "6,940"), (6000.0, "6,000"),
                                         (999.6, "1,000"), (999.4, "999"), (123.456, "123"),
                                         (0.0125, "0.0125"), (2.5e-5, "2.5e-05"), (-15_000.0, "-15,000"),
                                         (3.0, "3"), (math.nan, "nan")])
def test_figure_reads_in_plain_digits(value, text):
    assert figure(value) == text
    if math.isfinite(value):  # three significant figures, whatever the layout
        assert float(text.replace(",", "")) == pytest.approx(value, rel=5e-3)


def test_the_shipped_vertical_axis_has_feasible_pairs_in_the_datasheets(capsys):
    """The example pair of cycle and catalogue shows a result (a 40 mm lead asks for i = 3-4)."""
    cycle = PROJECT_ROOT / "cycles" / "vertical-pick.yaml"
    assert main(["size", "--cycle", str(cycle), "--catalog", str(CATALOG), "--json"]) == 0
    pairs = json.loads(capsys.readouterr().out)["axes"][0]["pairs"]
    assert pairs[0]["feasible"] and {p["ratio"] for p in pairs if p["feasible"]} <= {3.0, 4.0}
