"""The help, written whole-width without being measured, lays out line for line and style for
style as the measured Group it holds does (in the RichLog the help screen shows it in)."""

import asyncio

import pytest
from textual.app import App
from textual.widgets import RichLog

from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.help import help_renderable
from app.tui.screens.triage import TriageScreen


class Host(App):
    def compose(self):
        yield RichLog(id="measured", wrap=True)
        yield RichLog(id="whole", wrap=True)


@pytest.mark.parametrize("size", [(60, 20), (80, 24), (160, 48)])
def test_the_help_lays_out_as_the_measured_group(size):
    async def main():
        app = Host()
        async with app.run_test(size=size) as pilot:
            for screen in (TriageScreen, FeasibilityScreen):
                measured, whole = app.query_one("#measured"), app.query_one("#whole")
                measured.clear()
                whole.clear()
                measured.write(help_renderable(screen).renderable, scroll_end=False)
                whole.write(help_renderable(screen), scroll_end=False)
                await pilot.pause()
                assert len(whole.lines) > 50
                assert [list(s) for s in whole.lines] == [list(s) for s in measured.lines]
    asyncio.run(main())
