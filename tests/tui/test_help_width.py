"""The help drawn at the width it is given, wrapped again when the terminal changes size: line
for line and style for style Rich's rendering of the help at that width, no line wider than the
screen (at 60 columns too), and the lines the warm-up renders are the ones the first `?` shows."""

import asyncio
import time

import pytest
from driving import cells, drive, until
from rich.console import Console

from app.tui.screens.help import HelpScreen, HelpText, help_lines, help_renderable
from app.tui.screens.triage import TriageScreen


@pytest.mark.parametrize("size", [(60, 20), (80, 24), (160, 48)])
def test_the_help_is_rich_s_rendering_at_the_screen_s_width(study, size):
    async def scenario(app, pilot):
        deadline = time.monotonic() + 30
        while not app.warmed_up:  # idle, as a user reading the sheet: no pilot repaints
            assert time.monotonic() < deadline
            await asyncio.sleep(0.05)
        await app.workers.wait_for_complete()
        await pilot.press("question_mark")
        assert await until(pilot, lambda: isinstance(app.screen, HelpScreen))
        text = app.screen.query_one(HelpText)
        width = size[0] - HelpText.GUTTER
        assert text.scrollable_content_region.width == width
        assert text.lines is help_lines(TriageScreen, width, app.console)  # the warm-up's
        console = Console(width=width, force_terminal=True, color_system="truecolor",
                          legacy_windows=False, highlight=False)
        expected = console.render_lines(help_renderable(TriageScreen), pad=False)
        assert [cells(s) for s in text.lines] == [cells(line) for line in expected]
        assert max(s.cell_length for s in text.lines) <= width
        shown = "\n".join(text.render_line(y).text for y in range(text.size.height))
        assert "Triage sheet" in shown and "Pairs" in shown
    drive(study, scenario, size=size)


def test_the_help_wraps_again_when_the_terminal_narrows(study):
    async def scenario(app, pilot):
        await pilot.press("question_mark")
        assert await until(pilot, lambda: isinstance(app.screen, HelpScreen))
        text = app.screen.query_one(HelpText)
        wide = len(text.lines)
        await pilot.resize_terminal(60, 20)
        assert await until(pilot, lambda: text.scrollable_content_region.width == 56
                           and len(text.lines) > wide)
        assert max(s.cell_length for s in text.lines) <= 56
        await pilot.press("escape")
        assert await until(pilot, lambda: isinstance(app.screen, TriageScreen))
    drive(study, scenario, size=(120, 36))
