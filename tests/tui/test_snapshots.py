"""Snapshots of the main screens at 60×20, 80×24 and 160×48, as the text Textual composes (the same
compositor output its SVG screenshots are made of). A changed screen fails the test; after a
deliberate change, regenerate with `KAPLANE_UPDATE_SNAPSHOTS=1 pytest tests/tui/test_snapshots.py`
and review the diff of tests/tui/snapshots/."""

import os
from pathlib import Path

import pytest
from driving import drive, screen_text, sheet_on, until

from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.triage import TriageScreen
from app.tui.widgets.plot import PlotView
from app.tui.widgets.sheet import Sheet

SNAPSHOTS = Path(__file__).parent / "snapshots"
UPDATE = os.environ.get("KAPLANE_UPDATE_SNAPSHOTS") == "1"


def triage_ready(app) -> bool:
    """The triage sheet is shown and its K–A plane marks the row under the cursor (PDS4)."""
    return bool(sheet_on(app, TriageScreen)) and app.screen.query_one(PlotView).highlight == "PDS4"


def pairs_ready(app) -> bool:
    """The pairs sheet is shown and its K–A plane marks the ratio of the row under the cursor."""
    sheet = sheet_on(app, FeasibilityScreen)
    return (sheet is not None and sheet.current_row is not None
            and app.screen.query_one(PlotView).highlight == sheet.current_row.cells["tr"].value)


def capture(study, size, keys, ready):
    out = {}

    async def scenario(app, pilot):
        app.screen.query_one(Sheet).move_to_key("PDS4")
        for key in keys:
            await pilot.press(key)
        assert await until(pilot, lambda: ready(app))
        await app.workers.wait_for_complete()
        await pilot.pause()
        out["text"] = screen_text(app)
    drive(study, scenario, size)
    return out["text"].replace(str(study[1].parent), "<tmp>")


@pytest.mark.parametrize("size", [(60, 20), (80, 24), (160, 48)], ids=["60x20", "80x24", "160x48"])
@pytest.mark.parametrize("screen,keys,ready", [("triage", [], triage_ready),
                                               ("pairs", ["enter"], pairs_ready)])
def test_screen_snapshot(study, screen, keys, ready, size):
    text = capture(study, size, keys, ready)
    lines = text.splitlines()
    assert len(lines) == size[1] and all(len(line) <= size[0] for line in lines)
    # the footer keeps help, quit and the palette in reach at any width, no key without its label
    assert "? Help" in lines[-1] and "q Quit" in lines[-1] and lines[-1].rstrip().endswith("^p palette")
    path = SNAPSHOTS / f"{screen}-{size[0]}x{size[1]}.txt"
    if UPDATE or not path.exists():
        path.write_text(text, encoding="utf-8")
        if not UPDATE:
            pytest.fail(f"snapshot {path.name} was missing and has been written; review it")
    assert text == path.read_text(encoding="utf-8")
