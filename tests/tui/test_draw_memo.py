"""The K–A figure of a (sizing, axis, PDS, transmission) is built once for the last few and
equals a fresh build; a plot shows a figure and view it drew before without drawing it again,
the same lines as a fresh drawing."""

import asyncio

import numpy as np
from textual.app import App

from app.model.catalog_edit import SetField
from app.plots.ka import ka_figure as build
from app.tui import figures
from app.tui.session import Session
from app.tui.widgets.plot import PlotView


def series(spec):
    return [(s.key, s.x, s.y) for p in spec.panels for s in p.series]


def same(a, b) -> bool:
    return all(ka == kb and np.array_equal(xa, xb) and np.array_equal(ya, yb)
               for (ka, xa, ya), (kb, xb, yb) in zip(series(a), series(b), strict=True))


def test_a_figure_is_built_once_and_equals_a_fresh_one(study):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    first = figures.ka_figure(s, 3)
    assert figures.ka_figure(s, 3) is first and figures.ka_figure(s, 3, 1) is not first
    assert same(first, build(s.sizing(), (s.axis_name,), "PDS4", None))
    s.apply(SetField("pds", 3, "tau_rated", "0.9 N*m"))  # a new sizing: a new figure
    edited = figures.ka_figure(s, 3)
    assert edited is not first and same(edited, build(s.sizing(), (s.axis_name,), "PDS4", None))
    for p in range(len(s.catalog.pds)):
        for t in range(len(s.catalog.transmissions)):
            figures.ka_figure(s, p, t)
    assert len(figures._KA_MEMO) <= figures.KA_MEMO_SIZE


class Host(App):
    monochrome = False

    def compose(self):
        yield PlotView(id="plot")


def test_a_plot_shows_a_figure_again_without_drawing_it(study, monkeypatch):
    cycle, catalog = study
    s = Session.open([cycle], catalog)
    a, b = figures.ka_figure(s, 3), figures.ka_figure(s, 4)
    drawn = []
    draw = PlotView.draw
    monkeypatch.setattr(PlotView, "draw", lambda self, *args: drawn.append(1) or draw(self, *args))

    def lines(plot):
        return [plot.render_line(y).text for y in range(plot.size.height)]

    async def main():
        app = Host()
        async with app.run_test(size=(100, 30)) as pilot:
            plot = app.query_one(PlotView)
            plot.figure = a
            await pilot.pause()
            shown_a = lines(plot)
            plot.figure = b
            await pilot.pause()
            shown_b = lines(plot)
            count = len(drawn)
            plot.figure = a
            await pilot.pause()
            assert lines(plot) == shown_a and len(drawn) == count  # nothing drawn
            plot.highlight = "G5"  # another view of it: drawn
            await pilot.pause()
            lines(plot)
            assert len(drawn) == count + 1 and shown_a != shown_b
    asyncio.run(main())
