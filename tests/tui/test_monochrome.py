"""Without colour (NO_COLOR, or a terminal without colours) meaning rests on glyphs: the
non-acceptable region of the K–A plane is its own glyph in cells no curve lights, so a curve
never merges with it, and a failing sheet cell is reversed and bold, never dimmer than text."""

from dataclasses import replace

import numpy as np
import pytest
from driving import drive, until

from app.plots.spec import Panel, Polygon, Series
from app.tui.widgets.panel_raster import MONO_HATCH, draw_panel, polygon_sample
from app.tui.widgets.plot import PlotView
from app.tui.widgets.sheet import Sheet


def braille(ch: str) -> bool:
    return 0x2800 < ord(ch) <= 0x28FF


def check_mono(panel: Panel, width: int, height: int) -> None:
    """Every curve cell as the curves alone draw it, the hatch only in region cells no curve
    lit; and in colour those curve cells do carry the region's dots (what mono avoids)."""
    mono = draw_panel(panel, width, height, legend=False, mono=True)
    alone = draw_panel(replace(panel, polygons=()), width, height, legend=False, mono=True)
    colour = draw_panel(panel, width, height, legend=False)
    region = set().union(*(mono.owners[p.label] for p in panel.polygons))
    curves = set().union(*(mono.owners[s.key or s.label] for s in panel.series))
    assert region and curves
    for row, col in curves:
        assert mono.chars[row, col] == alone.chars[row, col]
    hatch = {(int(r), int(c)) for r, c in zip(*np.nonzero(mono.chars == MONO_HATCH))}
    assert hatch and hatch <= region - curves
    assert len(hatch) >= len(region - curves) // 3  # the region still reads as a region
    merged = [cell for cell in curves & region
              if colour.chars[cell] != alone.chars[cell] and braille(colour.chars[cell])]
    assert merged, "the test panel must have a curve crossing the region"


def test_a_curve_through_the_region_keeps_its_own_dots_without_colour():
    bad = Polygon(np.array([1.0, 100.0, 100.0, 1.0]), np.array([1.0, 1.0, 30.0, 30.0]), "bad",
                  "grey")
    curve = Series(np.geomspace(1, 100, 50), np.geomspace(2, 90, 50), "A_m,rms", "blue",
                   key="rms")
    check_mono(Panel("t", "K", "A", "log", "log", xlim=(1.0, 100.0), ylim=(1.0, 100.0),
                     series=(curve,), polygons=(bad,)), 60, 20)
    assert polygon_sample(mono=True) == MONO_HATCH * 2 and not braille(MONO_HATCH)


@pytest.mark.parametrize("size", [(80, 24), (160, 48)], ids=["80x24", "160x48"])
def test_the_default_k_a_plane_without_colour(study, size):
    async def scenario(app, pilot):
        app.no_color = True
        assert app.monochrome
        plot = app.screen.query_one(PlotView)
        plot.refresh()
        assert await until(pilot, lambda: plot._rasters
                           and any((r.chars == MONO_HATCH).any() for *_, r in plot._rasters))
        panel = plot.figure.panels[0]
        check_mono(panel, 60, 20)
        sheet = app.screen.query_one(Sheet)
        failing = next(c for r in sheet.rows_model for c in r.cells.values() if c.kind == "fail")
        style = sheet._cell(failing, sheet.columns_spec[1]).style
        assert "bold" in str(style) and "reverse" in str(style) and "dim" not in str(style)
    drive(study, scenario, size)
