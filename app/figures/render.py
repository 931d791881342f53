"""Draw a plot spec with matplotlib (Agg, never a display) and save it as PNG, SVG or PDF.

The renderer only draws: every number on the figure comes from the spec, which the builders in
`app.plots` made from engine results. Artists carry the spec's keys as their `gid`, so tests can
find a curve and compare its data with the engine's arrays.
"""

from __future__ import annotations

import io
import os
import textwrap
from dataclasses import replace
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: figures are files, never windows

import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.axis import Axis  # noqa: E402
from matplotlib.figure import Figure, FigureBase  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator  # noqa: E402

from app.figures import style  # noqa: E402
from app.figures.decimate import drawn  # noqa: E402
from app.model.errors import KaplaneError  # noqa: E402
from app.model.files import atomic_write  # noqa: E402
from app.plots.spec import FigureSpec, Markers, Panel  # noqa: E402

#: File formats by extension; matplotlib picks the writer from the format.
FORMATS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}
CAPTION_SIZE = 7.5
#: Height of the shared legend's row, as a fraction of a panel row.
LEGEND_ROW = 0.22
#: Below this many decades a log axis also labels its minor ticks 2 and 5.
LABEL_MINOR_DECADES = 2.0


def figure_size(spec: FigureSpec) -> tuple[float, float]:
    """Inches for a stand-alone figure: one `style.PANEL_SIZE` per grid cell (never narrower
    than `style.MIN_WIDTH`), plus the title and the wrapped caption."""
    width, height = style.PANEL_SIZE
    width = max(spec.cols * width, style.MIN_WIDTH)
    caption = 0.15 * len(caption_lines(spec.notes, width))
    return width, spec.rows * height + 0.4 + caption


def caption_lines(notes: tuple[str, ...], width: float) -> list[str]:
    """The notes wrapped to a figure `width` inches wide at the caption's font size."""
    chars = max(40, int(width * 72 / (CAPTION_SIZE * 0.56)))
    return [line for note in notes for line in textwrap.wrap(note, chars)]


def render(spec: FigureSpec, size: tuple[float, float] | None = None) -> Figure:
    """A matplotlib Figure showing `spec` (panels in a rows × cols grid, title, caption notes)."""
    with matplotlib.rc_context(style.RC):
        fig = Figure(figsize=size or figure_size(spec), layout="constrained")
        draw(fig, spec)
    return fig


def draw(target: FigureBase, spec: FigureSpec) -> None:
    """Draw `spec` into a Figure or SubFigure (the report places one on an A4 page)."""
    if spec.rows * spec.cols < len(spec.panels):
        raise ValueError(f"{len(spec.panels)} panels do not fit a {spec.rows}×{spec.cols} grid")
    below = spec.legend_below
    grid = target.add_gridspec(spec.rows + below, spec.cols,
                               height_ratios=[1.0] * spec.rows + [LEGEND_ROW] * below)
    for i, panel in enumerate(spec.panels):
        draw_panel(target.add_subplot(grid[i // spec.cols, i % spec.cols]),
                   replace(panel, legend=False) if below else panel)
    if below:
        entries: dict[str, object] = {}
        for ax in target.axes:
            for handle, label in zip(*ax.get_legend_handles_labels()):
                entries.setdefault(label, handle)
        holder = target.add_subplot(grid[spec.rows, :])
        holder.axis("off")
        if entries:
            holder.legend(list(entries.values()), list(entries), loc="center",
                          ncols=min(4, len(entries)), frameon=False)
    if spec.title:
        target.suptitle(spec.title, fontweight="bold")
    if spec.notes:
        width = target.bbox.width / target.dpi
        target.supxlabel("\n".join(caption_lines(spec.notes, width)), x=0.01, ha="left",
                         fontsize=CAPTION_SIZE)


def draw_panel(ax: Axes, panel: Panel) -> None:
    """One panel: polygons under curves, curves under points, reference lines, legend, notes."""
    ax.set_title(panel.title)
    ax.set_xlabel(panel.xlabel)
    ax.set_ylabel(panel.ylabel)
    ax.set_xscale(panel.xscale)
    ax.set_yscale(panel.yscale)
    for scale, axis in ((panel.xscale, ax.xaxis), (panel.yscale, ax.yaxis)):
        if scale == "log":
            plain_log_ticks(axis)
    for poly in panel.polygons:
        ax.fill(poly.x, poly.y, color=style.color(poly.color), alpha=poly.alpha,
                label=poly.label or None, linewidth=0, zorder=1)
    for s in map(drawn, panel.series):  # thinned for drawing only
        ax.plot(s.x, s.y, color=style.color(s.color), linestyle=style.LINESTYLES[s.style],
                linewidth=s.width, label=s.label or None, gid=s.key or None, zorder=2)
    for line in panel.lines:
        draw = ax.axhline if line.axis == "y" else ax.axvline
        draw(line.value, color=style.color(line.color), linestyle=style.LINESTYLES[line.style],
             linewidth=1.0, label=line.label or None, zorder=2)
    for m in panel.markers:
        draw_markers(ax, m)
    if panel.xticks:
        ax.set_xticks([x for x, _ in panel.xticks], [text for _, text in panel.xticks])
    if panel.xlim is not None:
        ax.set_xlim(panel.xlim)
    if panel.ylim is not None:
        ax.set_ylim(panel.ylim)
    if panel.legend and any(a.get_label() and not a.get_label().startswith("_")
           for a in (*ax.lines, *ax.patches, *ax.collections)):
        ax.legend(loc=panel.legend_at)
    if panel.notes:
        ax.text(0.02, 0.02, "\n".join(panel.notes), transform=ax.transAxes, fontsize=7,
                va="bottom", ha="left",
                bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "alpha": 0.85,
                      "edgecolor": "#bbbbbb"}, zorder=5)


def plain_log_ticks(axis: Axis) -> None:
    """Log-axis ticks at 1, 2, 5 × 10^n, labelled as plain numbers (0.5, 1, 2, 100); the minor
    ones labelled only when the axis spans less than `LABEL_MINOR_DECADES` decades, so labels
    never crowd (and few ticks keep drawing fast)."""
    def major(value: float, _pos: int) -> str:
        return f"{value:g}"

    def minor(value: float, _pos: int) -> str:
        lo, hi = sorted(axis.get_view_interval())
        if lo <= 0 or np.log10(hi / lo) >= LABEL_MINOR_DECADES:
            return ""
        mantissa = round(value / 10 ** np.floor(np.log10(value) + 1e-9), 6)
        return f"{value:g}" if mantissa in (2.0, 5.0) else ""

    axis.set_major_formatter(FuncFormatter(major))
    axis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
    axis.set_minor_formatter(FuncFormatter(minor))


def draw_markers(ax: Axes, m: Markers) -> None:
    """Points (a highlighted set gets a black ring around), each text just above-right of it."""
    colour = style.color(m.color)
    ax.plot(m.x, m.y, linestyle="none", marker=m.marker, color=colour, markersize=m.size,
            label=m.label or None, gid=m.label or None, zorder=4)
    if m.highlight:
        ax.plot(m.x, m.y, linestyle="none", marker="o", markersize=m.size * 2.2,
                markerfacecolor="none", markeredgecolor="black", markeredgewidth=1.2, zorder=4)
    for x, y, text in zip(m.x, m.y, m.texts):
        if text and np.isfinite(x) and np.isfinite(y):
            ax.annotate(text, (x, y), xytext=(3, 3), textcoords="offset points", fontsize=7,
                        color=colour, zorder=5)


def output_format(path: Path, dpi: float = style.DEFAULT_DPI) -> str:
    """The file format of `path` by its extension; a KaplaneError for others or a bad dpi."""
    fmt = FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise KaplaneError(str(path), "file extension", "one of " + ", ".join(FORMATS),
                           path.suffix or "none")
    if not dpi > 0:
        raise KaplaneError(str(path), "--dpi", "a positive resolution in dots per inch", f"{dpi:g}")
    return fmt


def save(spec: FigureSpec, path: str | os.PathLike, dpi: float = style.DEFAULT_DPI,
         size: tuple[float, float] | None = None) -> Path:
    """Render `spec` and write it to `path` (atomically), as PNG, SVG or PDF by the file's
    extension."""
    path = Path(path)
    fmt = output_format(path, dpi)
    fig = render(spec, size)
    out = io.BytesIO()
    with matplotlib.rc_context(style.RC):
        fig.savefig(out, format=fmt, dpi=dpi)
    atomic_write(path, out.getvalue())
    return path
