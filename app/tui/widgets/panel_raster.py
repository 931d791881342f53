"""Lay out one plot-spec `Panel` as a grid of terminal cells: braille data, axes, ticks, legend.

Pure numpy (no Textual), so tests can read which cells a series or marker lit. Log axes are
drawn by taking log10 here and placing decade ticks by hand. Meaning never rests on colour
alone: series carry dash patterns (and numbered tags when two share a pattern), reference lines
a pattern no series has, markers distinct glyphs, the highlighted point is a ringed glyph drawn
in reverse video. Text never overwrites text: a label goes where it has a blank cell on either
side, or is left out (points before labels, the ringed point's label first); the title keeps
the y label whole and the x label takes the tick row's right end before the tick labels.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from app.plots.spec import Panel, Series
from app.tui.elide import elide_middle as elide
from app.tui.widgets.braille import DASH_PATTERNS, BrailleCanvas

#: Terminal glyph of each spec marker; distinct shapes so that monochrome terminals still tell them apart.
MARKER_GLYPHS = {"o": "●", "s": "■", "^": "▲", "v": "▼", "x": "×", "+": "+", "D": "◆", "*": "*"}
HIGHLIGHT_GLYPH = "◉"
#: Without colour the shaded (non-acceptable) region is this glyph in every other cell that no
#: line or point lights nor touches on its row, so that it never merges with a curve's dots.
MONO_HATCH = "╱"
#: Data rows a panel keeps at least: a legend that would leave fewer collapses to its hint.
MIN_PLOT_ROWS = 6


@dataclass(frozen=True)
class View:
    """The visible window in drawn coordinates (log10 of the data on a log axis)."""

    x0: float
    x1: float
    y0: float
    y1: float


@dataclass(frozen=True)
class Zoom:
    """Keyboard zoom and pan relative to a panel's default view (pan in fractions of its span)."""

    factor: float = 1.0
    dx: float = 0.0
    dy: float = 0.0

    def apply(self, view: View) -> View:
        cx, cy = (view.x0 + view.x1) / 2, (view.y0 + view.y1) / 2
        sx, sy = (view.x1 - view.x0), (view.y1 - view.y0)
        cx, cy = cx + self.dx * sx, cy + self.dy * sy
        hx, hy = sx / (2 * self.factor), sy / (2 * self.factor)
        return View(cx - hx, cx + hx, cy - hy, cy + hy)


@dataclass
class PanelRaster:
    """The drawn panel: characters, colour names and emphasis per cell, and what drew where."""

    chars: np.ndarray
    colors: np.ndarray
    emphasis: np.ndarray
    plot_box: tuple[int, int, int, int]          # row0, col0, rows, cols of the data area
    view: View
    xscale: str
    yscale: str
    owners: dict[str, set[tuple[int, int]]] = field(default_factory=dict)
    marker_cells: dict[str, tuple[int, int]] = field(default_factory=dict)
    #: (row, col, text) of every label and tag placed in the data area, in placing order.
    placed: list[tuple[int, int, str]] = field(default_factory=list)

    def lines(self) -> list[str]:
        return ["".join(row) for row in self.chars]

    def cell_of(self, x: float, y: float) -> tuple[int, int] | None:
        """The (row, col) cell where the data point (x, y) is drawn, or None when off view."""
        px, py = _to_pixels(self, np.array([x]), np.array([y]))
        if not (np.isfinite(px[0]) and np.isfinite(py[0])):
            return None
        r0, c0, rows, cols = self.plot_box
        col, row = int(np.rint(px[0])) // 2, int(np.rint(py[0])) // 4
        if not (0 <= col < cols and 0 <= row < rows):
            return None
        return r0 + row, c0 + col


def transform(values: np.ndarray, scale: str) -> np.ndarray:
    """Data → drawn coordinate: log10 on a log axis (non-positive values become NaN)."""
    values = np.asarray(values, dtype=float)
    if scale != "log":
        return values
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(values > 0, np.log10(np.where(values > 0, values, 1.0)), np.nan)


def default_view(panel: Panel) -> View:
    """The panel's limits if it gives them, else the extent of its data with 5 % padding."""
    xs, ys = [], []
    for s in panel.series:
        xs.append(s.x), ys.append(s.y)
    for m in panel.markers:
        xs.append(m.x), ys.append(m.y)
    for p in panel.polygons:
        xs.append(p.x), ys.append(p.y)
    for line in panel.lines:
        (xs if line.axis == "x" else ys).append(np.array([line.value]))
    x0, x1 = _extent(xs, panel.xscale, panel.xlim)
    y0, y1 = _extent(ys, panel.yscale, panel.ylim)
    return View(x0, x1, y0, y1)


def _extent(arrays: list[np.ndarray], scale: str, lim: tuple[float, float] | None) -> tuple[float, float]:
    if lim is not None:
        lo, hi = transform(np.asarray(lim, dtype=float), scale)
        if np.isfinite(lo) and np.isfinite(hi) and hi > lo:
            return float(lo), float(hi)
    vals = np.concatenate([transform(np.ravel(a), scale) for a in arrays]) if arrays else np.array([])
    vals = vals[np.isfinite(vals)]
    if not vals.size:
        return (0.0, 1.0)
    lo, hi = float(vals.min()), float(vals.max())
    if hi - lo <= 1e-12 * max(1.0, abs(hi)):
        half = 0.5 if scale == "log" else max(abs(lo) * 0.1, 0.5)
        return lo - half, hi + half
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def tick_label(value: float) -> str:
    """A short tick label: plain digits for moderate values, `1e5` style otherwise."""
    if value == 0:
        return "0"
    a = abs(value)
    if 1e-3 <= a < 1e4:
        return f"{value:.4g}"
    mantissa, exponent = f"{value:.0e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def ticks(lo: float, hi: float, scale: str, max_ticks: int) -> list[tuple[float, str]]:
    """Tick positions (drawn coordinates) and labels: decades on a log axis, 1-2-5 steps otherwise."""
    max_ticks = max(max_ticks, 2)
    if scale == "log":
        decades = list(range(math.ceil(lo - 1e-9), math.floor(hi + 1e-9) + 1))
        if len(decades) >= 2:
            return [(float(d), tick_label(10.0 ** d)) for d in _thin(decades, max_ticks)]
        subs = [math.log10(m * 10.0 ** d) for d in range(math.floor(lo) - 1, math.ceil(hi) + 1)
                for m in (1, 2, 5)]
        subs = [s for s in subs if lo - 1e-9 <= s <= hi + 1e-9]
        if subs:
            return [(s, tick_label(10.0 ** s)) for s in _thin(subs, max_ticks)]
        return [(math.log10(v), tick_label(v)) for v in _linear_ticks(10 ** lo, 10 ** hi, max_ticks)
                if v > 0]
    return [(v, tick_label(v)) for v in _linear_ticks(lo, hi, max_ticks)]


def _thin(values: list, max_ticks: int) -> list:
    """At most `max_ticks` of `values`, evenly spaced, keeping the first."""
    step = math.ceil(len(values) / max_ticks)
    return values[::step]


def _linear_ticks(lo: float, hi: float, max_ticks: int) -> list[float]:
    """Ticks at a 1-2-5 step of about span / (max_ticks − 1); a finer step when that leaves
    fewer than two inside (a short panel must still show a scale)."""
    span = hi - lo
    if span <= 0:
        return [lo]
    raw = span / max(max_ticks - 1, 1)
    mag = 10 ** math.floor(math.log10(raw))
    steps = [m * mag * 10.0 ** k for k in (-1, 0, 1) for m in (1, 2, 5)]
    first = next(s for s in steps if s >= raw)
    out: list[float] = []
    for step in (first, *(s for s in reversed(steps) if s < first)):
        v = math.ceil(lo / step - 1e-9) * step
        out = []
        while v <= hi + 1e-9 * step:
            out.append(0.0 if abs(v) < 1e-12 * step else v)
            v += step
        if len(out) >= 2:
            break
    return out


def _to_pixels(r: PanelRaster | tuple[View, str, str, int, int], x: np.ndarray,
               y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(r, PanelRaster):
        view, xs, ys, rows, cols = r.view, r.xscale, r.yscale, r.plot_box[2], r.plot_box[3]
    else:
        view, xs, ys, rows, cols = r
    pw, ph = 2 * cols, 4 * rows
    tx, ty = transform(x, xs), transform(y, ys)
    px = (tx - view.x0) / (view.x1 - view.x0) * (pw - 1)
    py = (view.y1 - ty) / (view.y1 - view.y0) * (ph - 1)
    return px, py


@lru_cache(maxsize=64)
def series_sample(style: str, width: int = 4) -> str:
    """The legend swatch of a line: the same braille pattern the plot draws."""
    c = BrailleCanvas(width, 1)
    c.polyline(np.array([0.0, 2 * width - 1]), np.array([1.0, 1.0]), 0, style)
    return "".join(c.chars()[0])


@lru_cache(maxsize=8)
def polygon_sample(width: int = 2, mono: bool = False) -> str:
    """The legend swatch of a shaded region: the plot's own dot texture (its glyph without
    colour)."""
    if mono:
        return MONO_HATCH * width
    c = BrailleCanvas(width, 1)
    w = 2 * width
    c.fill_polygon(np.array([-1.0, w + 1, w + 1, -1.0]), np.array([-1.0, -1.0, 5.0, 5.0]), 0)
    return "".join(c.chars()[0])


LEGEND_HINT = [("(L: legend)", "grey")]


def legend_height(panel: Panel, width: int, mono: bool = False) -> int:
    """Lines the panel's legend takes at this width."""
    return len(_pack_legend(_legend_entries(panel, mono), width))


def legend_fits(legend_rows: int, height: int) -> bool:
    """Whether a legend of this many lines leaves the panel `MIN_PLOT_ROWS` data rows."""
    return height - 3 - legend_rows >= MIN_PLOT_ROWS


def line_styles(panel: Panel) -> list[str]:
    """The pattern each reference line is drawn with: a labelled line keeps its own unless a
    series or an earlier line has it, then takes the first pattern none has (so the legend tells
    them apart without colour); an unlabelled line (the −ω of a ±ω pair) follows the labelled
    line of its style and colour."""
    taken = {s.style for s in panel.series}
    chosen: dict[tuple[str, str], str] = {}
    out = []
    for line in panel.lines:
        style = chosen.get((line.style, line.color), line.style)
        if line.label:
            if style in taken:
                style = next((p for p in DASH_PATTERNS if p not in taken), style)
            chosen[(line.style, line.color)] = style
            taken.add(style)
        out.append(style)
    return out


def title_line(panel: Panel, width: int) -> str:
    """The panel title and "↑ y label" in `width` characters: the y label (the quantity and its
    unit) whole when it fits, the title shortened in its middle to leave it room."""
    if not panel.ylabel:
        return elide(panel.title, width)
    axis = f"↑ {panel.ylabel}"
    for gap in ("   ", " "):
        if len(panel.title) + len(gap) + len(axis) <= width:
            return panel.title + gap + axis
    room = width - len(axis) - 1
    return (elide(panel.title, room) + " " + axis) if room >= 4 else elide(axis, width)


def draw_panel(panel: Panel, width: int, height: int, zoom: Zoom = Zoom(),
               highlight: str | None = None, legend: bool | str | None = True,
               legend_rows: int = 0, mono: bool = False) -> PanelRaster:
    """Draw `panel` into `width` × `height` cells; `highlight` is the key of the marker to ring.
    `legend=None` shows the legend only if it takes at most a quarter of the height (else a
    one-line hint, which `legend="hint"` asks for directly), so small terminals keep room for
    the data; `legend_rows` reserves at least
    that many legend lines, so panels side by side keep their axes level. `mono`: drawn for a
    terminal without colour (the shaded region in `MONO_HATCH`, not braille)."""
    view = zoom.apply(default_view(panel))
    entries = _legend_entries(panel, mono) if legend not in (False, "hint") else []
    legend_lines = _pack_legend(entries, width)
    if legend == "hint" or (legend is None and len(legend_lines) > height // 4) or \
            (len(legend_lines) > 1 and not legend_fits(max(len(legend_lines), legend_rows), height)):
        legend_lines = [LEGEND_HINT]
        legend_rows = min(legend_rows, 1)
    legend_lines += [[("", None)]] * max(legend_rows - len(legend_lines), 0)
    title = title_line(panel, width)
    ylabels_probe = ticks(view.y0, view.y1, panel.yscale, 6)
    margin = min(max((len(t) for _, t in ylabels_probe), default=1) + 1, max(width // 4, 3))
    rows = max(height - 3 - len(legend_lines), 2)
    cols = max(width - margin, 4)
    chars = np.full((height, width), " ", dtype=object)
    colors = np.full((height, width), None, dtype=object)
    emphasis = np.zeros((height, width), dtype=bool)
    r0, c0 = 1, margin
    raster = PanelRaster(chars, colors, emphasis, (r0, c0, rows, cols), view, panel.xscale,
                         panel.yscale)
    _put(raster, 0, 0, title, None)

    canvas = BrailleCanvas(cols, rows)
    shade = BrailleCanvas(cols, rows) if mono else canvas  # without colour: apart, see below
    frame = (view, panel.xscale, panel.yscale, rows, cols)
    layers: list[tuple[str, str]] = []  # (key, colour) per canvas layer
    for poly in panel.polygons:
        px, py = _to_pixels(frame, poly.x, poly.y)
        shade.fill_polygon(px, py, len(layers))
        layers.append((poly.label or "region", poly.color))
    for line, style in zip(panel.lines, line_styles(panel)):
        if line.axis == "y":
            _, py = _to_pixels(frame, np.array([1.0]), np.array([line.value]))
            px = np.array([0.0, 2 * cols - 1])
            py = np.repeat(py, 2)
        else:
            px, _ = _to_pixels(frame, np.array([line.value]), np.array([1.0]))
            px, py = np.repeat(px, 2), np.array([0.0, 4 * rows - 1])
        canvas.polyline(px, py, len(layers), style)
        layers.append((line.label or f"{line.axis}={line.value:g}", line.color))
    for s in panel.series:
        px, py = _to_pixels(frame, s.x, s.y)
        canvas.polyline(px, py, len(layers), s.style)
        layers.append((s.key or s.label, s.color))

    braille = canvas.chars()
    chars[r0:r0 + rows, c0:c0 + cols] = braille
    lit = canvas.layer >= 0
    top = [layers[i][1] for i in canvas.layer[lit]]
    sub = colors[r0:r0 + rows, c0:c0 + cols]
    sub[lit] = top
    if shade is not canvas:
        grid = np.add.outer(np.arange(rows), np.arange(cols)) % 2 == 0
        beside = np.zeros_like(lit)  # a blank cell either side of a line keeps it one line
        beside[:, 1:] |= lit[:, :-1]
        beside[:, :-1] |= lit[:, 1:]
        hatch = (shade.layer >= 0) & ~lit & ~beside & grid
        chars[r0:r0 + rows, c0:c0 + cols][hatch] = MONO_HATCH
        sub[hatch] = [layers[i][1] for i in shade.layer[hatch]]
    masks = {**shade.masks, **canvas.masks}
    for i, (key, _) in enumerate(layers):
        rr, cc = np.nonzero(masks.get(i, np.zeros((0, 0), dtype=bool)))
        raster.owners.setdefault(key, set()).update(zip((rr + r0).tolist(), (cc + c0).tolist()))

    _draw_markers(raster, panel, frame, highlight)
    _draw_tags(raster, panel.series, frame)
    _draw_ref_labels(raster, panel, frame)
    _draw_axes(raster, panel, margin, rows, cols)
    for i, text in enumerate(legend_lines):
        _put_runs(raster, height - len(legend_lines) + i, text)
    return raster


def _put(r: PanelRaster, row: int, col: int, text: str, color: str | None,
         emphasis: bool = False) -> None:
    for k, ch in enumerate(text):
        c = col + k
        if 0 <= row < r.chars.shape[0] and 0 <= c < r.chars.shape[1]:
            r.chars[row, c] = ch
            r.colors[row, c] = color
            r.emphasis[row, c] = emphasis


def _place(r: PanelRaster, row: int, col: int, text: str, color: str | None,
           emphasis: bool = False) -> None:
    """Put a label or tag (in cells `_free` found) and note where."""
    _put(r, row, col, text, color, emphasis)
    r.placed.append((row, col, text))


def _blank(r: PanelRaster, row: int, col: int) -> bool:
    """Whether a cell holds no text or marker (a braille dot pattern, a space, or no cell)."""
    if not (0 <= row < r.chars.shape[0] and 0 <= col < r.chars.shape[1]):
        return True
    ch = r.chars[row, col]
    return ch in (" ", MONO_HATCH) or 0x2800 <= ord(ch[0]) <= 0x28FF


def _free(r: PanelRaster, row: int, col: int, n: int, beside: int | None = None) -> bool:
    """Whether `n` cells from (row, col) lie in the data area, hold no text or marker yet, and
    have a blank cell on either side (so the text reads as a word of its own), except the
    column `beside`: the point the text labels."""
    r0, c0, rows, cols = r.plot_box
    if not (r0 <= row < r0 + rows and c0 <= col and col + n <= c0 + cols):
        return False
    return (all(_blank(r, row, c) for c in range(col, col + n))
            and all(_blank(r, row, c) or c == beside and not r.chars[row, c].isalnum()
                    for c in (col - 1, col + n)))


def _draw_tags(r: PanelRaster, series: tuple[Series, ...], frame) -> None:
    """Number the series that share a line style (no colour needed to tell them apart); the
    j-th of n such series is tagged at the fraction (j+1)/(n+1) of its visible run, so tags
    of converging curves do not land on one cell."""
    styles = [s.style for s in series]
    _, _, rows, cols = r.plot_box
    for i, s in enumerate(series):
        same = [k for k, st in enumerate(styles) if st == s.style]
        if len(same) < 2:
            continue
        px, py = _to_pixels(frame, s.x, s.y)
        vis = np.nonzero(np.isfinite(px) & np.isfinite(py) & (px >= 0) & (px < 2 * cols)
                         & (py >= 0) & (py < 4 * rows))[0]
        if not vis.size:
            continue
        j = vis[int((same.index(i) + 1) / (len(same) + 1) * (vis.size - 1))]
        row, col = r.plot_box[0] + int(py[j]) // 4, r.plot_box[1] + int(px[j]) // 2
        tag = str(i + 1)
        for dr, dc in ((-1, 0), (1, 0), (0, 1), (0, -1), (-1, 1), (1, -1)):
            if _free(r, row + dr, col + dc, len(tag), beside=col if dr == 0 else None):
                _place(r, row + dr, col + dc, tag, s.color)
                break


def _draw_ref_labels(r: PanelRaster, panel: Panel, frame) -> None:
    r0, c0, rows, cols = r.plot_box
    for line in panel.lines:
        if not line.label:
            continue
        if line.axis == "y":
            _, py = _to_pixels(frame, np.array([1.0]), np.array([line.value]))
            if not np.isfinite(py[0]):
                continue
            row = r0 + int(np.rint(py[0])) // 4 - 1
            text = line.label[:cols]
            col = c0 + cols - len(text)
            if _free(r, row, col, len(text)):
                _place(r, row, col, text, line.color)
        else:
            px, _ = _to_pixels(frame, np.array([line.value]), np.array([1.0]))
            if not np.isfinite(px[0]):
                continue
            col = c0 + int(np.rint(px[0])) // 2 + 1
            text = line.label[: max(cols - (col - c0), 0)]
            if text and _free(r, r0, col, len(text)):
                _place(r, r0, col, text, line.color)


def _draw_markers(r: PanelRaster, panel: Panel, frame, highlight: str | None) -> None:
    """Glyphs first, then the ringed points, then text labels in the cells still free, so a
    label never hides a point."""
    r0, c0, rows, cols = r.plot_box
    rings: list[tuple[tuple[int, int], str, str]] = []
    labels: list[tuple[tuple[int, int], str, str, str]] = []
    for m in panel.markers:
        px, py = _to_pixels(frame, m.x, m.y)
        glyph = MARKER_GLYPHS.get(m.marker, "●")
        owner = m.label or "markers"
        # the cells of the points in view, as arrays: a catalogue of 2,000 PDS is 4,000 points
        shown = np.isfinite(px) & np.isfinite(py)
        col = np.where(shown, np.rint(np.where(shown, px, 0)), -1).astype(int) // 2
        row = np.where(shown, np.rint(np.where(shown, py, 0)), -1).astype(int) // 4
        shown &= (col >= 0) & (col < cols) & (row >= 0) & (row < rows)
        index = np.flatnonzero(shown).tolist()
        cells = list(zip((r0 + row[index]).tolist(), (c0 + col[index]).tolist()))
        if cells:
            r.owners.setdefault(owner, set()).update(cells)
        plain = np.zeros(len(px), dtype=bool)
        for k, cell in zip(index, cells):
            key = m.keys[k] if k < len(m.keys) else ""
            if key:
                r.marker_cells[key] = cell
                r.owners.setdefault(key, set()).add(cell)
            text = m.texts[k] if k < len(m.texts) else ""
            if m.highlight or (highlight is not None and key == highlight):
                rings.append((cell, m.color, text))
            else:
                plain[k] = True
                if text:
                    labels.append((cell, text, m.color, glyph))
        put = (r0 + row[plain], c0 + col[plain])
        r.chars[put], r.colors[put], r.emphasis[put] = glyph, m.color, False
    for cell, color, text in rings:
        _put(r, cell[0], cell[1], HIGHLIGHT_GLYPH, color, emphasis=True)
    for cell, color, text in rings:
        if text:
            _label(r, cell, text, color, emphasis=True)
    for cell, text, color, glyph in labels:
        if r.chars[cell] in (glyph, HIGHLIGHT_GLYPH):  # drawn over by another: no label
            _label(r, cell, text, color)


def _label(r: PanelRaster, cell: tuple[int, int], text: str, color: str,
           emphasis: bool = False) -> None:
    row, col = cell
    for start in (col + 1, col - len(text)):
        if _free(r, row, start, len(text), beside=col):
            _place(r, row, start, text, color, emphasis)
            return


def _draw_axes(r: PanelRaster, panel: Panel, margin: int, rows: int, cols: int) -> None:
    r0, c0 = r.plot_box[0], r.plot_box[1]
    axis_row = r0 + rows
    view = r.view
    for row in range(r0, r0 + rows):
        _put(r, row, c0 - 1, "│", "grey")
    _put(r, axis_row, c0 - 1, "└", "grey")
    _put(r, axis_row, c0, "─" * cols, "grey")
    for pos, text in ticks(view.y0, view.y1, panel.yscale, max(rows // 3, 2)):
        frac = (view.y1 - pos) / (view.y1 - view.y0)
        row = r0 + int(np.rint(frac * (4 * rows - 1))) // 4
        if r0 <= row < r0 + rows:
            _put(r, row, c0 - 1, "┤", "grey")
            label = text[-(margin - 1):] if len(text) > margin - 1 else text
            _put(r, row, c0 - 1 - len(label), label, None)
    last_end = -1
    label_row = axis_row + 1
    width = r.chars.shape[1]
    # the x label first, at the right end; the tick labels take the room left of it
    limit = width
    if panel.xlabel:
        text = elide(f"→ {panel.xlabel}", width)
        limit = width - len(text)
        _put(r, label_row, limit, text, None)
        limit -= 1
    x_ticks = ([(float(transform(np.array([x]), panel.xscale)[0]), text)
                for x, text in panel.xticks] if panel.xticks
               else ticks(view.x0, view.x1, panel.xscale, max(cols // 8, 2)))
    for pos, text in x_ticks:
        frac = (pos - view.x0) / (view.x1 - view.x0)
        col = c0 + int(np.rint(frac * (2 * cols - 1))) // 2
        if not (c0 <= col < c0 + cols):
            continue
        _put(r, axis_row, col, "┬", "grey")
        start = max(col - len(text) // 2, 0)
        if start > last_end and start + len(text) <= limit:
            _put(r, label_row, start, text, None)
            last_end = start + len(text)


def _legend_entries(panel: Panel, mono: bool = False) -> list[tuple[str, str, str]]:
    """(swatch, label, colour) for every labelled element, in drawing order."""
    out = []
    styles = [s.style for s in panel.series]
    for i, s in enumerate(panel.series):
        if s.label:
            tag = f"{i + 1}" if styles.count(s.style) > 1 else ""
            out.append((tag + series_sample(s.style), s.label, s.color))
    for m in panel.markers:
        if m.label:
            out.append((MARKER_GLYPHS.get(m.marker, "●"), m.label, m.color))
    for p in panel.polygons:
        if p.label:
            out.append((polygon_sample(mono=mono), p.label, p.color))
    for line, style in zip(panel.lines, line_styles(panel)):
        if line.label:
            out.append((series_sample(style), line.label, line.color))
    return out


def _pack_legend(entries: list[tuple[str, str, str]], width: int) -> list[list[tuple[str, str | None]]]:
    """Legend entries packed into lines of at most `width` cells, as (text, colour) runs."""
    lines: list[list[tuple[str, str | None]]] = []
    current: list[tuple[str, str | None]] = []
    used = 0
    for swatch, label, color in entries:
        item = len(swatch) + 1 + len(label)
        gap = 2 if current else 0
        if current and used + gap + item > width:
            lines.append(current)
            current, used, gap = [], 0, 0
        if gap:
            current.append(("  ", None))
        current += [(swatch, color), (" " + label[: max(width - len(swatch) - 1, 0)], None)]
        used += gap + item
    if current:
        lines.append(current)
    return lines


def _put_runs(r: PanelRaster, row: int, runs: list[tuple[str, str | None]]) -> None:
    col = 0
    for text, color in runs:
        _put(r, row, col, text, color)
        col += len(text)
