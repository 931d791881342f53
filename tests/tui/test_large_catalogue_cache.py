"""A catalogue too large for the session's pair budget still keeps both efficiency modes' sizings
(`m` and back size nothing again), and the triage rows of another mode or of the ideal
transmissions, built in between (as the warm-up does), do not stop an edit reusing the rows of
the entries it did not touch; what the sheet shows equals rows built from nothing."""

import pytest

from app.model.catalog_edit import SetField
from app.tui import session as session_module
from app.tui import sheets
from app.tui.session import Session
from tests.tui.test_triage_reuse import assert_same_tables, fresh_rows, shown


def test_both_modes_are_kept_when_one_sizing_exceeds_the_pair_budget(study, monkeypatch):
    monkeypatch.setattr(session_module, "CACHE_PAIRS", 1)  # as 10,000 x 20 x 3 axes does
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    first = s.sizing()
    s.toggle_mode()
    other = s.sizing()
    s.toggle_mode()
    assert s.sizing() is first
    s.toggle_mode()
    assert s.sizing() is other and other.mode != first.mode
    s.toggle_mode()
    s.apply(SetField("pds", 2, "tau_rated", "0.30 N*m"))
    edited = s.sizing()
    assert edited is not first and len(s._sizings) == session_module.CACHE_MIN


def test_an_edit_reuses_the_rows_after_other_rows_were_built(study):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    before = sheets.triage_rows(s.sizing(), False)
    s.toggle_mode()
    sheets.triage_rows(s.sizing(), False)  # the warm-up: the other mode's rows ...
    s.toggle_mode()
    sheets.triage_rows(s.sizing(), True)  # ... and the ideal transmissions'
    s.apply(SetField("pds", 2, "tau_rated", "0.30 N*m"))
    after = sheets.triage_rows(s.sizing(), False)
    assert [a is b for a, b in zip(before, after)] == [True, True, False, True, True]
    assert shown(after) == shown(fresh_rows(s.sizing(), False))
    assert after[2].cells["tau_rated"].text == "0.30 N*m"


def test_a_sizing_memo_keeps_no_sizing_alive_and_builds_once_while_it_lives():
    import gc
    import weakref

    from app.tui.memo import SizingMemo

    class Sizing:  # stands for the engine's (any object a weak reference can name)
        pass

    memo, built = SizingMemo(2), []
    a, b = Sizing(), Sizing()
    assert memo.get(a, ("x",), lambda: built.append("a") or "A") == "A"
    assert memo.get(a, ("x",), lambda: built.append("a again") or "?") == "A"
    assert memo.get(b, ("x",), lambda: built.append("b") or "B") == "B"
    gone = weakref.ref(a)
    del a
    gc.collect()
    assert gone() is None and len(memo) == 1  # a's entry went with it
    memo.get(b, ("y",), lambda: "B2")
    c = Sizing()
    memo.get(c, ("x",), lambda: "C")  # full: the oldest (b, x) goes
    assert built == ["a", "b"] and len(memo) == 2
    assert memo.get(b, ("x",), lambda: "B rebuilt") == "B rebuilt"


def test_after_an_edit_the_idle_app_prepares_the_other_mode_and_its_rows(study, monkeypatch):
    import asyncio
    import time


    from app.engine.study import size_study
    from app.tui.app import KaplaneApp

    async def main():
        app = KaplaneApp([study[0]], study[1])
        async with app.run_test(size=(80, 24)):
            deadline = time.monotonic() + 30
            while not app.warmed_up:
                assert time.monotonic() < deadline
                await asyncio.sleep(0.1)
            await app.workers.wait_for_complete()
            assert app.apply_edit(SetField("pds", 2, "tau_rated", "0.30 N*m"))
            while app._ahead:  # the next idle tick
                assert time.monotonic() < deadline
                await asyncio.sleep(0.1)
            await app.workers.wait_for_complete()
            computed = []
            for name in ("size_study", "update_study"):
                monkeypatch.setattr(f"app.engine.study.{name}",
                                    lambda *a: computed.append(a) or pytest.fail("sized on m"))
            monkeypatch.setattr(sheets, "build_triage_rows",
                                lambda *a: computed.append(a) or pytest.fail("rows built on m"))
            s = app.session
            s.toggle_mode()
            ahead = s.sizing()
            rows = sheets.triage_rows(ahead, s.ideal)
            s.toggle_mode()
            ideal = sheets.triage_rows(s.sizing(), not s.ideal)
            assert computed == [] and ahead.mode == "paper"
            monkeypatch.undo()
            fresh = size_study(s.cycle, s.catalog, "paper")
            assert_same_tables(ahead, fresh)
            assert shown(rows) == shown(fresh_rows(fresh, False))
            assert shown(ideal) == shown(fresh_rows(s.sizing(), True))
            assert rows[2].cells["tau_rated"].text == "0.30 N*m"
    asyncio.run(main())
