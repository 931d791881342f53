"""The triage sheet reuses the rows of entries an edit did not touch; what it shows equals rows
built from nothing, for the edited catalogue, ideal and real, and the edited entry's row changes."""

import numpy as np

from app.model.catalog_edit import SetField
from app.tui import sheets
from app.tui.session import Session


def shown(rows):
    """Every cell of every row as (key, value, text, class), NaN as None."""
    return [(r.key, r.pds, r.feasible,
             {k: (None if c.value != c.value else c.value, c.text, c.kind)
              for k, c in r.cells.items()}) for r in rows]


def assert_same_tables(sizing, fresh):
    """The two sizings' pair tables agree, real and ideal transmissions: the worst margins (NaN
    where none applies) and which pairs are feasible."""
    for a, b in zip(sizing.axes, fresh.axes, strict=True):
        for ideal in (False, True):
            x, y = a.table(ideal), b.table(ideal)
            assert np.array_equal(x.worst, y.worst, equal_nan=True)
            assert np.array_equal(x.feasible, y.feasible)


def fresh_rows(sizing, ideal):
    sheets._LAST_TRIAGE.clear()
    return sheets.build_triage_rows(sizing, ideal)


def test_rows_of_untouched_entries_are_reused_and_equal_fresh_ones(study):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    before = sheets.triage_rows(s.sizing(), False)
    s.apply(SetField("pds", 2, "tau_rated", "0.30 N*m"))
    after = sheets.triage_rows(s.sizing(), False)
    assert [a is b for a, b in zip(before, after)] == [True, True, False, True, True]
    assert after[2].cells["tau_rated"].text == "0.30 N*m"
    assert shown(after) == shown(fresh_rows(s.sizing(), False))
    for ideal in (True, False, True):  # the toggle never brings back the other's rows
        rows = sheets.triage_rows(s.sizing(), ideal)
        assert shown(rows) == shown(fresh_rows(s.sizing(), ideal))
    s.undo()
    rows = sheets.triage_rows(s.sizing(), False)
    assert shown(rows) == shown(before) and rows[2].cells["tau_rated"].text == "0.70 N*m"


def test_the_variants_figure_is_built_once_per_cycles_and_axis(study, make_cycle, tmp_path):
    import numpy as np

    from app.plots.payload import payload_figure
    from app.tui import figures
    from app.tui.session import Session

    cycle, catalog = study
    heavy = make_cycle(tmp_path / "synthetic-3kg.csv", 3.0)
    session = Session.open([cycle, heavy], catalog)
    first = figures.variants_view(session)[1]
    assert figures.variants_view(session)[1] is first  # the second `v` builds nothing
    session.set_axis(1)
    second = figures.variants_view(session)[1]
    for axis, got in (("x", first), ("z", second)):
        want = payload_figure([v.cycle for v in session.variants], (axis,))
        assert [s.key for p in got.panels for s in p.series] == \
            [s.key for p in want.panels for s in p.series]
        assert all(np.array_equal(a.y, b.y) for p, q in zip(got.panels, want.panels)
                   for a, b in zip(p.series, q.series))


def test_a_mode_toggle_keeps_the_cells_it_does_not_change(study):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    real = sheets.triage_rows(s.sizing(), False)
    ideal = sheets.triage_rows(s.sizing(), True)
    assert shown(ideal) == shown(fresh_rows(s.sizing(), True))
    kept = {k for a, b in zip(real, ideal) for k in a.cells if a.cells[k] is b.cells[k]}
    changed = {k for a, b in zip(real, ideal) for k in a.cells if a.cells[k] != b.cells[k]}
    assert {"pds", "name", "tau_rated", "J_m"} <= kept and changed
    assert all(a.cells[k] is b.cells[k] for a, b in zip(real, ideal) for k in a.cells
               if a.cells[k] == b.cells[k])  # every equal cell is the old one, none a copy


def test_the_rows_of_a_sizing_are_built_once_for_the_last_few(study, monkeypatch):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    built = []
    build = sheets.build_triage_rows
    monkeypatch.setattr(sheets, "build_triage_rows",
                        lambda *args: built.append(args[:2]) or build(*args))
    real = sheets.triage_rows(s.sizing(), False)
    s.toggle_mode()
    other = sheets.triage_rows(s.sizing(), False)
    sheets._LAST_TRIAGE.clear()
    assert shown(other) == shown(build(s.sizing(), False))
    s.toggle_mode()
    again = sheets.triage_rows(s.sizing(), False)  # m, then m back: nothing built
    assert len(built) == 2 and [a is b for a, b in zip(real, again)] == [True] * len(real)
    s.apply(SetField("pds", 2, "tau_rated", "0.30 N*m"))  # a new sizing: built
    edited = sheets.triage_rows(s.sizing(), False)
    assert len(built) == 3 and edited[2].cells["tau_rated"].text == "0.30 N*m"
    for ideal in (True, False):
        sheets.triage_rows(s.sizing(), ideal)
    assert len(sheets._TRIAGE_MEMO) <= sheets.TRIAGE_MEMO_SIZE
