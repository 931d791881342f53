"""The streamed pairs (`size --format jsonl|csv`) against `json.dumps` of each pair's document,
read back: every number, also NaN, ±inf, -0, tiny and huge ones, infeasible pairs, and texts
that JSON and CSV must escape."""

import csv
import io
import json
import math
from dataclasses import replace

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.commands import size_stream
from app.commands.size import _clean
from app.engine.export import STREAM_KEYS, pair_document, pair_order
from app.engine.study import size_study
from app.model.catalog import load_catalog
from app.model.cycle import load_cycle

ODD = (math.nan, math.inf, -math.inf, -0.0, 0.0, 1e-7, 5e-324, 1e16, 1.2345e20, 1 / 3, 3.0)


@pytest.fixture(scope="module")
def axis():
    """An axis of a shipped study (curves, infeasible pairs), its margins and values salted
    with the numbers above and its ids with quotes, commas, control and non-ASCII characters."""
    sizing = size_study(load_cycle(PROJECT_ROOT / "cycles" / "palletiser-lift.yaml"),
                        load_catalog(PROJECT_ROOT / "catalogs" / "datasheets.yaml"))
    a = sizing.axes[0]
    table = a.real
    salted = {}
    for i, key in enumerate(("k_m", "m_v", "worst", "regen_energy", "m_tau_peak", "price")):
        values = getattr(table, key).copy()
        values.reshape(-1)[i::3] = np.resize(ODD, values.reshape(-1)[i::3].size)
        salted[key] = values
    ids = tuple(f'{p}, "q"\t\x01é' if k % 2 else p for k, p in enumerate(table.pds_ids))
    table = replace(table, pds_ids=ids, **salted)
    assert not table.feasible.all() and table.feasible.any()
    return replace(a, real=table)


def streamed(axis, fmt: str, monkeypatch) -> str:
    monkeypatch.setattr(size_stream, "CHUNK", 7)  # many chunks, a short last one
    out = io.BytesIO()
    size_stream.write_pairs(out, [lambda: axis, lambda: axis], False, False, "margin", fmt)
    return out.getvalue().decode()


def documented(axis) -> list[dict]:
    """Each pair as `json.dumps` writes its document (non-finite as null), read back."""
    table = axis.real
    ps, ts = pair_order(table)
    return [json.loads(json.dumps(_clean({"axis": table.axis,
                                          **pair_document(table, int(p), int(t))})))
            for p, t in zip(ps, ts)]


def test_json_lines_are_the_documents_pairs(axis, monkeypatch):
    lines = streamed(axis, "jsonl", monkeypatch).splitlines()
    expected = documented(axis) * 2
    assert len(lines) == len(expected) == 2 * axis.real.feasible.size
    for line, doc in zip(lines, expected):
        row = json.loads(line)
        assert list(row) == list(STREAM_KEYS)
        for key in STREAM_KEYS:
            # the same number bit for bit (-0.0 too) or the same null, text, truth value
            assert repr(row[key]) == repr(doc[key]), (key, row[key], doc[key])


def test_csv_rows_are_the_documents_pairs(axis, monkeypatch):
    rows = list(csv.reader(io.StringIO(streamed(axis, "csv", monkeypatch), newline="")))
    assert rows[0] == list(STREAM_KEYS)
    expected = documented(axis) * 2
    assert len(rows) - 1 == len(expected)
    for row, doc in zip(rows[1:], expected):
        for key, cell in zip(STREAM_KEYS, row):
            want = doc[key]
            if want is None:
                assert cell == "", key
            elif isinstance(want, bool):
                assert cell == str(want).lower(), key
            elif isinstance(want, float):
                assert repr(float(cell)) == repr(want), key
            else:
                assert cell == want, key
