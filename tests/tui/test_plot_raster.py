"""The terminal plot as data: which cells a series, marker, region or line lights up."""

import math

import numpy as np

from app.plots.spec import Markers, Panel, Polygon, RefLine, Series
from app.tui.widgets.braille import BrailleCanvas
from app.tui.widgets.panel_raster import (HIGHLIGHT_GLYPH, MARKER_GLYPHS, Zoom, default_view,
                                          draw_panel, ticks)


def loglog(**kw) -> Panel:
    return Panel("t", "K", "A", "log", "log", xlim=(1.0, 100.0), ylim=(1.0, 100.0), **kw)


def test_braille_dots_follow_the_unicode_layout():
    # U+2800 + dot bits: dot 1 (col 0, row 0) = 0x01, dot 8 (col 1, row 3) = 0x80
    c = BrailleCanvas(2, 1)
    c.set_pixels(np.array([0, 3]), np.array([0, 3]), 0)
    assert c.chars()[0, 0] == "\u2801"
    assert c.chars()[0, 1] == "\u2880"


def test_horizontal_series_lights_one_row_across_the_plot():
    s = Series(np.array([1.0, 100.0]), np.array([10.0, 10.0]), "flat", key="flat")
    r = draw_panel(loglog(series=(s,)), 40, 16, legend=False)
    r0, c0, rows, cols = r.plot_box
    # log10(10) sits half-way between log10(1) and log10(100): pixel row round(0.5 (4 rows - 1))
    expected_row = r0 + round(0.5 * (4 * rows - 1)) // 4
    cells = r.owners["flat"]
    assert {row for row, _ in cells} == {expected_row}
    assert {col for _, col in cells} == set(range(c0, c0 + cols))


def test_marker_sits_where_its_log_coordinates_say():
    m = Markers(np.array([10.0]), np.array([10.0]), "pts", marker="s", texts=("i=7",), keys=("p",))
    r = draw_panel(loglog(markers=(m,)), 41, 17, legend=False)
    r0, c0, rows, cols = r.plot_box
    px = round(0.5 * (2 * cols - 1))
    py = round(0.5 * (4 * rows - 1))
    cell = (r0 + py // 4, c0 + px // 2)
    assert r.marker_cells["p"] == cell
    assert r.chars[cell] == MARKER_GLYPHS["s"]
    assert "".join(r.chars[cell[0], cell[1] + 1: cell[1] + 4]) == "i=7"
    assert r.cell_of(10.0, 10.0) == cell
    assert r.cell_of(1000.0, 10.0) is None


def test_highlighted_marker_is_ringed_in_reverse_video():
    m = Markers(np.array([3.0, 30.0]), np.array([3.0, 30.0]), keys=("a", "b"))
    r = draw_panel(loglog(markers=(m,)), 40, 16, highlight="b", legend=False)
    assert r.chars[r.marker_cells["b"]] == HIGHLIGHT_GLYPH and r.emphasis[r.marker_cells["b"]]
    assert r.chars[r.marker_cells["a"]] == MARKER_GLYPHS["o"] and not r.emphasis[r.marker_cells["a"]]


def test_dashes_and_dots_light_fewer_pixels_than_a_solid_line():
    counts = {}
    for style in ("solid", "dashed", "dotted"):
        c = BrailleCanvas(50, 1)
        c.polyline(np.array([0.0, 99.0]), np.array([1.0, 1.0]), 0, style)
        counts[style] = sum(bin(int(b)).count("1") for b in c.bits.ravel())
    assert counts["solid"] == 100
    assert counts["dashed"] == sum(1 for k in range(100) if k % 8 < 4)
    assert counts["dotted"] == sum(1 for k in range(100) if k % 4 == 0)


def test_region_shades_inside_only():
    poly = Polygon(np.array([1.0, 10.0, 10.0, 1.0]), np.array([1.0, 1.0, 10.0, 10.0]), "bad")
    r = draw_panel(loglog(polygons=(poly,)), 40, 16, legend=False)
    r0, c0, rows, cols = r.plot_box
    cells = r.owners["bad"]
    assert cells
    # the polygon covers the lower-left quarter of the log-log box
    assert all(col < c0 + cols // 2 + 1 and row >= r0 + rows // 2 - 1 for row, col in cells)


def test_reference_line_and_legend():
    line = RefLine("y", 10.0, "A_pds,rated")
    s = Series(np.array([1.0, 100.0]), np.array([2.0, 50.0]), "A_m,rms", "blue", "dashed")
    r = draw_panel(loglog(lines=(line,), series=(s,)), 60, 18)
    text = "\n".join(r.lines())
    assert "A_pds,rated" in text and "A_m,rms" in text
    assert r.owners["A_pds,rated"]


def test_series_sharing_a_style_get_numbered_tags():
    a = Series(np.array([1.0, 100.0]), np.array([2.0, 2.0]), "first")
    b = Series(np.array([1.0, 100.0]), np.array([50.0, 50.0]), "second")
    r = draw_panel(loglog(series=(a, b)), 40, 18)
    text = "\n".join(r.lines())
    legend = text.splitlines()[-1]
    assert "1" in legend and "2" in legend
    body = "\n".join(r.lines()[1:r.plot_box[2] + 1])
    assert "1" in body and "2" in body


def test_decade_ticks_and_labels():
    assert ticks(-2.0, 1.0, "log", 8) == [(-2.0, "0.01"), (-1.0, "0.1"), (0.0, "1"), (1.0, "10")]
    lin = ticks(0.0, 10.0, "linear", 6)
    assert [t for _, t in lin] == ["0", "2", "4", "6", "8", "10"]
    sub = ticks(math.log10(2.0), math.log10(9.0), "log", 6)
    assert [t for _, t in sub] == ["2", "5"]
    # a short panel asks for two ticks: both inside the range, at a 1-2-5 step
    short = [v for v, _ in ticks(-0.05, 0.85, "linear", 2)]
    assert len(short) >= 2 and all(-0.05 <= v <= 0.85 for v in short)
    assert short[:2] == [0.0, 0.5]


def test_given_ticks_replace_the_computed_ones_at_their_log_positions():
    s = Series(np.array([1.0, 100.0]), np.array([10.0, 10.0]), "flat", key="flat")
    r = draw_panel(loglog(series=(s,), xticks=((1.0, "one"), (10.0, "ten"))), 60, 16,
                   legend=False)
    r0, c0, rows, cols = r.plot_box
    label_row = "".join(r.chars[r0 + rows + 1])
    assert "one" in label_row and "ten" in label_row and "100" not in label_row
    # "ten" centred half-way along the log axis, as its data coordinate says
    col = c0 + round(0.5 * (2 * cols - 1)) // 2
    assert label_row[col - 1: col + 2] == "ten"


def test_zoom_halves_the_span_and_pans_by_fractions():
    view = default_view(loglog())
    z = Zoom(factor=2.0, dx=0.25).apply(view)
    assert math.isclose(z.x1 - z.x0, (view.x1 - view.x0) / 2)
    assert math.isclose((z.x0 + z.x1) / 2, 1.0 + 0.25 * 2.0)


def test_panels_side_by_side_keep_their_axes_level():
    from app.plots.spec import FigureSpec
    from app.tui.widgets.plot import PlotView

    few = loglog(series=(Series(np.array([1.0, 100.0]), np.array([2.0, 50.0]), "one"),))
    many = loglog(series=tuple(Series(np.array([1.0, 100.0]), np.array([2.0 + k, 50.0]),
                                      f"a longer curve name {k}")
                               for k in range(6)))
    view = PlotView(FigureSpec("f", (few, many), rows=1, cols=2))
    for height in (14, 40):  # legend hidden (hint) when small, shown when tall
        (_, _, a), (_, _, b) = view.draw(80, height)
        assert a.plot_box[2] == b.plot_box[2]
        assert ("(L: legend)" in "\n".join(a.lines())) == (height == 14)


def test_region_fill_is_the_even_odd_rule_dot_by_dot():
    # against a ray cast per texture dot (the fill works row by row over the crossings)
    rng = np.random.default_rng(7)
    for trial in range(12):
        n = int(rng.integers(3, 40))
        angle = np.sort(rng.uniform(0, 2 * np.pi, n))
        radius = rng.uniform(5, 30, n)
        px, py = 40 + radius * np.cos(angle), 30 + radius * np.sin(angle)
        if trial % 3 == 0:  # self-crossing and partly off the canvas
            px, py = rng.uniform(-10, 90, n), rng.uniform(-10, 70, n)
        c = BrailleCanvas(40, 15)
        c.fill_polygon(px, py, 0)
        expected = BrailleCanvas(40, 15)
        for gy in range(0, 60, 2):
            for gx in range(80):
                if (gx + gy) % 4:
                    continue
                x, y, inside = gx + 0.5, gy + 0.5, False
                for k in range(n):
                    xa, ya, xb, yb = px[k], py[k], px[(k + 1) % n], py[(k + 1) % n]
                    if (ya > y) != (yb > y) and x < xa + (y - ya) * (xb - xa) / (yb - ya):
                        inside = not inside
                if inside:
                    expected.set_pixels(np.array([gx]), np.array([gy]), 0)
        assert np.array_equal(c.bits, expected.bits), trial
