"""The terminal K–A plane of the default study never overprints: every label and tag placed
stays whole, has a blank cell on either side but for the point it names, and leaves every point's
glyph in place; titles keep their y label, the K axis its label; a legend that would squeeze the
data collapses to its hint first. At 80×24 and 160×48, on the triage and the pairs sheet."""

import asyncio

import pytest
from driving import sheet_on, until

from app.defaults import DEFAULT_CATALOG, default_cycles
from app.tui.app import KaplaneApp
from app.tui.screens.feasibility import FeasibilityScreen
from app.tui.screens.triage import TriageScreen
from app.tui.widgets.panel_raster import (HIGHLIGHT_GLYPH, MARKER_GLYPHS, MIN_PLOT_ROWS,
                                          series_sample)
from app.tui.widgets.plot import PlotView
from app.tui.widgets.sheet import Sheet

POINTS = set(MARKER_GLYPHS.values()) | {HIGHLIGHT_GLYPH}


def blank(ch: str) -> bool:
    return ch == " " or 0x2800 <= ord(ch) <= 0x28FF


def check_raster(raster, panel) -> None:
    chars = raster.chars
    r0, c0, rows, cols = raster.plot_box
    for row, col, text in raster.placed:
        assert "".join(chars[row, col:col + len(text)]) == text, f"{text!r} overwritten"
        sides = [chars[row, c] for c in (col - 1, col + len(text)) if c0 <= c < c0 + cols]
        inked = [ch for ch in sides if not blank(ch)]
        assert len(inked) <= 1 and all(ch in POINTS for ch in inked), \
            f"{text!r} abuts {inked} in {''.join(chars[row])!r}"
    for key, (row, col) in raster.marker_cells.items():
        assert chars[row, col] in POINTS, f"the point of {key} is covered by text"
    title = "".join(chars[0]).rstrip()
    assert title.endswith(f"↑ {panel.ylabel}") and title.startswith(panel.title[:4])
    assert f"→ {panel.xlabel}" in "".join(chars[r0 + rows + 1])
    assert rows >= MIN_PLOT_ROWS


def run(size, scenario):
    cycles, start = default_cycles()

    async def main():
        app = KaplaneApp(cycles, DEFAULT_CATALOG, start_variant=start)
        async with app.run_test(size=size) as pilot:
            assert await until(pilot, lambda: sheet_on(app, TriageScreen) is not None)
            await app.workers.wait_for_complete()
            await scenario(app, pilot)
    asyncio.run(main())


def drawn(app):
    plot = app.screen.query_one(PlotView)
    plot.draw(plot.size.width, plot.size.height)
    return plot, plot.draw(plot.size.width, plot.size.height)


@pytest.mark.parametrize("size", [(80, 24), (160, 48)], ids=["80x24", "160x48"])
def test_no_label_overprints_on_the_default_study(size):
    async def scenario(app, pilot):
        sheet = app.screen.query_one(Sheet)
        for key in ("PDS1", "PDS2", "PDS3", "PDS4", "PDS5"):
            sheet.move_to_key(key)
            plot = app.screen.query_one(PlotView)
            assert await until(pilot, lambda: plot.highlight == key)
            _, rasters = drawn(app)
            assert len(rasters) == 2
            for (_, _, raster), panel in zip(rasters, plot.figure.panels):
                check_raster(raster, panel)
            assert any(text == key for _, _, r in rasters for *_, text in r.placed)
        sheet.move_to_key("PDS4")
        await pilot.press("enter")
        assert await until(pilot, lambda: sheet_on(app, FeasibilityScreen) is not None)
        pairs = app.screen.query_one(Sheet)
        for i in range(len(pairs.rows_model)):
            pairs.move_cursor(row=i)
            plot = app.screen.query_one(PlotView)
            want = pairs.rows_model[i].cells["tr"].value
            assert await until(pilot, lambda: plot.highlight == want)
            _, rasters = drawn(app)
            for (_, _, raster), panel in zip(rasters, plot.figure.panels):
                check_raster(raster, panel)
    run(size, scenario)


def test_a_legend_that_would_squeeze_the_plot_collapses_first():
    async def scenario(app, pilot):
        app.screen.query_one(Sheet).move_to_key("PDS4")
        plot = app.screen.query_one(PlotView)
        plot.legend = True  # "always", as L asks
        assert await until(pilot, lambda: plot.highlight == "PDS4")
        _, rasters = drawn(app)
        for _, _, raster in rasters:
            assert raster.plot_box[2] >= MIN_PLOT_ROWS
            assert any(text == "PDS4" for *_, text in raster.placed)
            assert "(L: legend)" in "".join(raster.chars[-1])
    run((80, 24), scenario)


def test_legend_samples_differ_for_every_line_of_the_time_view():
    from app.defaults import DEFAULT_CYCLE
    from app.tui import figures
    from app.tui.session import Session
    from app.tui.widgets.panel_raster import _legend_entries

    s = Session.open([DEFAULT_CYCLE], DEFAULT_CATALOG)
    _, spec = figures.time_view(3, 4)(s)
    for panel in spec.panels:
        swatches = [swatch for swatch, label, _ in _legend_entries(panel)]
        assert len(set(swatches)) == len(swatches), swatches
        assert series_sample("solid") in swatches
