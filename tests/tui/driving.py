"""Driving the app with Textual's pilot. `pilot.pause()` decides the app is idle by comparing CPU
with wall-clock time, so on a loaded machine it can return before a key has been handled: tests
wait for the state a key leads to (`until`), never assume it after a pause."""

import asyncio
import io
from time import monotonic

from rich.console import Console

from app.tui.app import KaplaneApp
from app.tui.screens.triage import TriageScreen
from app.tui.widgets.sheet import Sheet

TIMEOUT = 30.0  # seconds; far above what any step takes, so only a real failure reaches it


async def until(pilot, predicate, timeout: float = TIMEOUT) -> bool:
    """Pause until `predicate()` holds; whether it did within `timeout` seconds."""
    deadline = monotonic() + timeout
    while not predicate():
        if monotonic() > deadline:
            return False
        await pilot.pause(0.02)
    await pilot.pause()
    return True


def screen_text(app) -> str:
    """The composed screen as plain text, one line per terminal row."""
    width, height = app.size
    console = Console(width=width, height=height, file=io.StringIO(), force_terminal=True,
                      color_system="truecolor", record=True, legacy_windows=False, safe_box=False)
    console.print(app.screen._compositor.render_update(full=True,
                                                       screen_stack=app._background_screens))
    return console.export_text()


def sheet_on(app, screen_type) -> Sheet | None:
    """The sheet of the current screen once a `screen_type` screen is shown and filled."""
    if not isinstance(app.screen, screen_type):
        return None
    sheets = app.screen.query(Sheet)
    return sheets.first() if sheets and sheets.first().rows_model else None


async def started(app, pilot) -> None:
    """Until the triage sheet of the study is on screen and no worker runs."""
    assert await until(pilot, lambda: sheet_on(app, TriageScreen) is not None)
    await app.workers.wait_for_complete()
    await pilot.pause()


def drive(study, scenario, size=(100, 30)) -> None:
    """Run `scenario(app, pilot)` on a started app over the test study."""
    cycle, catalog = study

    async def main():
        app = KaplaneApp([cycle], catalog)
        async with app.run_test(size=size) as pilot:
            await started(app, pilot)
            await scenario(app, pilot)
    asyncio.run(main())


async def type_text(pilot, text: str) -> None:
    for ch in text:
        await pilot.press(ch if ch != " " else "space")


async def scrolled_to_the_last_column(app, pilot) -> str:
    """The sheet's cursor moved to its last column ("first rejection") and the screen's text once
    that column is in view."""
    sheet = app.screen.query_one(Sheet)
    sheet.move_cursor(column=len(sheet.columns_spec) - 1)
    assert await until(pilot, lambda: "first rejection" in screen_text(app))
    return screen_text(app)


def cells(segments) -> list[tuple[str, object]]:
    """Each character of a line with its style, however the segments split the line."""
    return [(ch, s.style) for s in segments for ch in s.text]
