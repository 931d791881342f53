"""`heap.settle`: what is garbage when it runs is collected, not frozen with the rest; a frozen
cycle dropped later is reclaimed by the next settle; reference counting frees frozen objects.
`heap.IdleCollector`: full collections (or a settle, when asked) on an idle tick, not on a busy
one; thresholds restored."""

import gc
import time
import weakref

from app.tui import heap


class Node:
    def __init__(self) -> None:
        self.me = self  # a reference cycle: only the cycle collector frees it


class Leaf:
    """No cycle: freed by reference counting."""


def test_settle_collects_first_then_freezes_the_survivors():
    try:
        garbage, kept = Node(), Node()
        dead, frozen = weakref.ref(garbage), weakref.ref(kept)
        del garbage
        heap.settle()
        assert dead() is None and gc.get_freeze_count() > 0
        del kept
        gc.collect()
        assert frozen() is not None  # a frozen cycle outlives full collections …
        heap.settle()
        assert frozen() is None      # … until the next settle unfreezes and collects it
    finally:
        gc.unfreeze()


def test_reference_counting_frees_a_frozen_object():
    try:
        leaf = Leaf()
        ref = weakref.ref(leaf)
        heap.settle()
        del leaf
        assert ref() is None
    finally:
        gc.unfreeze()


def test_full_collections_wait_for_an_idle_tick():
    collector = heap.IdleCollector()
    before = gc.get_threshold()
    collector.start()
    try:
        assert gc.get_threshold() == (before[0], before[1], heap.FULL_EVERY)
        old = Node()
        gc.collect(1)  # `old` reaches the oldest generation; one young collection counted
        ref = weakref.ref(old)
        del old
        end = time.process_time() + 2 * heap.IDLE_SHARE * heap.IDLE_TICK
        while time.process_time() < end:  # a busy tick: no collection
            pass
        assert not collector.tick() and ref() is not None
        assert collector.tick() and ref() is None  # an idle one collects
        gc.unfreeze()
        collector.settle_when_idle()
        assert collector.tick() and gc.get_freeze_count() > 0  # … or settles, when asked
    finally:
        collector.stop()
        gc.unfreeze()
    assert gc.get_threshold() == before


def test_the_app_warms_up_then_freezes_the_study(study, monkeypatch):
    import asyncio


    from app.engine.study import size_study
    from app.tui.app import KaplaneApp
    from app.tui.screens.feasibility import FeasibilityScreen
    from app.tui.screens.help import help_renderable
    from app.tui.screens.triage import TriageScreen
    from tests.tui.test_triage_reuse import assert_same_tables

    before = gc.get_threshold()

    async def main():
        gc.unfreeze()
        help_renderable.cache_clear()
        app = KaplaneApp([study[0]], study[1])
        async with app.run_test(size=(80, 24)):
            deadline = time.monotonic() + 30
            while not (app.warmed_up and gc.get_freeze_count() > 0):  # idle: no pilot repaints
                assert time.monotonic() < deadline
                await asyncio.sleep(0.1)
            await app.workers.wait_for_complete()
            assert gc.get_threshold()[2] == heap.FULL_EVERY
            assert help_renderable.cache_info().currsize == 2
            assert help_renderable(TriageScreen) is help_renderable(TriageScreen)
            assert help_renderable(FeasibilityScreen) is not help_renderable(TriageScreen)
            s = app.session
            computed = []
            monkeypatch.setattr("app.engine.study.size_study",
                                lambda *a: computed.append(a) or size_study(*a))
            s.toggle_mode()  # the warm-up sized the other mode: m computes nothing
            ahead = s.sizing()
            assert computed == [] and ahead.mode == s.mode == "paper"
            fresh = size_study(s.cycle, s.catalog, "paper")
            assert_same_tables(ahead, fresh)
    try:
        asyncio.run(main())
        assert gc.get_threshold() == before  # CPython's thresholds back when the app ends
    finally:
        gc.unfreeze()
