"""The terminal plot: draws a plot-spec `FigureSpec` (the one matplotlib also draws) in braille.

Panels sit in the figure's grid, or one at a time (`r` toggles), `L` cycles the legend; `+`/`-` zoom, arrows/hjkl pan
and `0` resets; `[`/`]` step through the keyed points (table rows) and say so with a
`PointSelected` message, so the sheet can follow the plot as the plot follows the sheet.
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

import numpy as np
from rich.segment import Segment
from rich.style import Style
from textual.binding import Binding
from textual.message import Message
from textual.reactive import reactive
from textual.strip import Strip
from textual.widget import Widget

from app.plots.spec import FigureSpec
from app.tui.widgets.panel_raster import (PanelRaster, Zoom, draw_panel, legend_fits,
                                          legend_height)

#: RGB of each spec colour name, for a dark background ("black" is the foreground ink).
PALETTE: dict[str, tuple[int, int, int]] = {
    "black": (225, 225, 225), "grey": (140, 140, 140), "blue": (100, 160, 255),
    "magenta": (230, 110, 230), "red": (255, 95, 95), "cyan": (80, 215, 215),
    "green": (110, 210, 110), "orange": (255, 170, 60), "purple": (175, 130, 255),
    "brown": (200, 140, 90),
}
ZOOM_STEP = 1.5
PAN_STEP = 0.15
#: Drawings a plot keeps (figure and view), to show again without drawing.
DRAWN_KEPT = 4


@lru_cache(maxsize=None)
def rgb_style(name: str | None, emphasis: bool = False) -> Style:
    """The rich style of a spec colour name (RGB, so the theme cannot remap it); styles are
    immutable, so one per name serves every cell."""
    r, g, b = PALETTE.get(name or "", PALETTE["black"]) if name else (None, None, None)
    color = f"rgb({r},{g},{b})" if r is not None else None
    return Style(color=color, reverse=emphasis, bold=emphasis)


def raster_segments(raster: PanelRaster, base: Style) -> list[list[Segment]]:
    """Each row of a drawn panel as segments over the widget's `base` style, one per run of
    cells of equal colour and emphasis (the runs found with numpy, not cell by cell)."""
    chars, colors, emph = raster.chars, raster.colors, raster.emphasis
    width = chars.shape[1]
    change = (colors[:, 1:] != colors[:, :-1]) | (emph[:, 1:] != emph[:, :-1])
    styles: dict[tuple, Style] = {}
    out = []
    for row in range(chars.shape[0]):
        cuts = [0, *(np.flatnonzero(change[row]) + 1).tolist(), width]
        line, tint, bold = chars[row], colors[row].tolist(), emph[row].tolist()
        runs = []
        for a, b in zip(cuts, cuts[1:]):
            look = (tint[a], bold[a])
            if look not in styles:
                styles[look] = base + rgb_style(*look)
            runs.append(Segment("".join(line[a:b]), styles[look]))
        out.append(runs)
    return out


def panel_boxes(figure: FigureSpec, only: int | None, width: int,
                height: int) -> list[tuple[int, int, int, int, int]]:
    """(panel index, row, col, width, height) of each shown panel in a `width` × `height` area."""
    if only is not None:
        return [(only, 0, 0, width, height)]
    cols, rows = max(figure.cols, 1), max(figure.rows, 1)
    w, h = (width - (cols - 1)) // cols, height // rows
    return [(i, (i // cols) * h, (i % cols) * (w + 1), w, h)
            for i in range(min(len(figure.panels), rows * cols))]


class PlotView(Widget, can_focus=True):
    """A `FigureSpec` drawn with braille characters, keyboard zoom/pan, a highlighted point."""

    DEFAULT_CSS = """
    PlotView { height: 1fr; min-height: 8; }
    PlotView:focus { background: $boost; }
    """
    BINDINGS = [
        Binding("plus,equals_sign", "zoom(1)", "Zoom in", id="plot.zoom_in", show=False),
        Binding("minus", "zoom(-1)", "Zoom out", id="plot.zoom_out", show=False),
        Binding("0", "reset_view", "Reset zoom", id="plot.reset", show=False),
        Binding("left,h", "pan(-1,0)", "Pan left", id="plot.pan_left", show=False),
        Binding("right,l", "pan(1,0)", "Pan right", id="plot.pan_right", show=False),
        Binding("up,k", "pan(0,1)", "Pan up", id="plot.pan_up", show=False),
        Binding("down,j", "pan(0,-1)", "Pan down", id="plot.pan_down", show=False),
        Binding("left_square_bracket", "step_point(-1)", "Previous point", id="plot.prev_point",
                show=False),
        Binding("right_square_bracket", "step_point(1)", "Next point", id="plot.next_point",
                show=False),
        Binding("r", "toggle_panels", "Panels", id="plot.toggle_panels", show=False,
                tooltip="Show the panels side by side or one at a time"),
        Binding("L", "toggle_legend", "Legend", id="plot.legend", show=False,
                tooltip="Cycle the legend: automatic (hidden when small) → always → never"),
    ]

    class PointSelected(Message):
        """The user moved the plot's point cursor to the point with this key (a table row)."""

        def __init__(self, key: str) -> None:
            super().__init__()
            self.key = key

    figure: reactive[FigureSpec | None] = reactive(None, always_update=True)  # specs hold arrays: no ==
    highlight: reactive[str | None] = reactive(None)
    only: reactive[int | None] = reactive(None)
    zoom: reactive[Zoom] = reactive(Zoom)
    legend: reactive[bool | None] = reactive(None)

    def __init__(self, figure: FigureSpec | None = None, **kwargs) -> None:
        super().__init__(**kwargs)
        self.set_reactive(PlotView.figure, figure)
        self._rasters: list[tuple[int, int, PanelRaster]] = []
        self._lines: list[Strip] = []
        #: (figure, view state) -> (figure, rasters, lines) of the last few drawn, the figure
        #: kept so its id stays unique (m and back, the cursor back on a row: nothing drawn).
        self._drawn: dict[tuple, tuple] = {}

    def draw(self, width: int, height: int,
             mono: bool = False) -> list[tuple[int, int, PanelRaster]]:
        """Draw the shown panels for an area of `width` × `height` cells: (row, col, raster);
        `mono` for a screen without colour."""
        if self.figure is None or not self.figure.panels or width < 8 or height < 5:
            return []
        only = self.only if self.only is None or self.only < len(self.figure.panels) else 0
        boxes = panel_boxes(self.figure, only, width, height)
        panels = self.figure.panels
        # one legend decision and height for all panels, so their axes stay level
        rows = max(legend_height(panels[i], w, mono) for i, _, _, w, _ in boxes)
        legend = self.legend
        shortest = min(h for *_, h in boxes)
        if legend is None:
            legend = True if rows <= shortest // 4 else "hint"
        if legend is True and rows > 1 and not legend_fits(rows, shortest):
            legend = "hint"  # the data keeps its rows; the legend collapses first
        rows = rows if legend is True else int(legend == "hint")
        return [(r, c, draw_panel(panels[i], w, h, self.zoom, self.highlight, legend, rows, mono))
                for i, r, c, w, h in boxes]

    def render_line(self, y: int) -> Strip:
        """Row `y` of the drawn panels (Textual's line API: segments straight from the rasters,
        drawn once per figure, view and size, the last `DRAWN_KEPT` of them kept)."""
        width, height, base = self.size.width, self.size.height, self.visual_style.rich_style
        mono = self.app.monochrome
        key = (id(self.figure), self.highlight, self.only, self.zoom, self.legend, width, height,
               base, mono)
        if key not in self._drawn:
            while len(self._drawn) >= DRAWN_KEPT:
                self._drawn.pop(next(iter(self._drawn)))
            self._rasters = self.draw(width, height, mono)
            self._drawn[key] = (self.figure, self._rasters, self._strips(width, height, base))
        _, self._rasters, self._lines = self._drawn[key]
        return self._lines[y] if y < len(self._lines) else Strip.blank(width, base)

    def _strips(self, width: int, height: int, base: Style) -> list[Strip]:
        if not self._rasters:
            note = "(nothing to plot)" if self.figure is None else "(too small to plot)"
            first = Strip([Segment(note, base + Style(dim=True))]).crop_extend(0, width, base)
            return [first] + [Strip.blank(width, base)] * (height - 1)
        # the panels tile the area without overlapping: each row is its panels' runs in column
        # order with blanks between, cut to the width once
        pieces: list[list[tuple[int, int, list[Segment]]]] = [[] for _ in range(height)]
        for r, c, raster in self._rasters:
            cells = raster.chars.shape[1]
            for k, segments in enumerate(raster_segments(raster, base)):
                if r + k < height:
                    pieces[r + k].append((c, cells, segments))
        out = []
        for row in pieces:
            segments, at = [], 0
            for c, cells, runs in sorted(row, key=lambda piece: piece[0]):
                if c > at:
                    segments.append(Segment(" " * (c - at), base))
                segments += runs
                at = c + cells
            out.append(Strip(segments).crop_extend(0, width, base))
        return out

    def point_keys(self) -> list[str]:
        """Keys of the keyed points now drawn, left to right (the order `]` steps through)."""
        cells = {}
        for _, c, raster in self._rasters or self.draw(self.size.width, self.size.height):
            for key, (row, col) in raster.marker_cells.items():
                cells.setdefault(key, (col + c, row))
        return sorted(cells, key=cells.get)

    def action_zoom(self, direction: int) -> None:
        factor = self.zoom.factor * (ZOOM_STEP if direction > 0 else 1 / ZOOM_STEP)
        self.zoom = replace(self.zoom, factor=factor)

    def action_pan(self, dx: int, dy: int) -> None:
        step = PAN_STEP / self.zoom.factor
        self.zoom = replace(self.zoom, dx=self.zoom.dx + dx * step, dy=self.zoom.dy + dy * step)

    def action_reset_view(self) -> None:
        self.zoom = Zoom()

    def action_toggle_panels(self) -> None:
        """Side by side → first panel alone → second alone → … → side by side."""
        n = len(self.figure.panels) if self.figure else 0
        if n < 2:
            self.only = None
        elif self.only is None:
            self.only = 0
        else:
            self.only = None if self.only + 1 >= n else self.only + 1

    def action_toggle_legend(self) -> None:
        self.legend = {None: True, True: False, False: None}[self.legend]

    def action_step_point(self, step: int) -> None:
        keys = self.point_keys()
        if not keys:
            return
        i = keys.index(self.highlight) + step if self.highlight in keys else (0 if step > 0 else -1)
        self.highlight = keys[i % len(keys)]
        self.post_message(self.PointSelected(self.highlight))
