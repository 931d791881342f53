"""Text shortened in its middle to fit a width, so both ends still say something ("kaplane —
delta-pay…ower-flow", "axis1…RMS"): titles, axis titles and labels of the terminal screens."""

from __future__ import annotations

from rich.cells import cell_len


def elide_middle(text: str, width: int) -> str:
    """`text` in at most `width` cells, its middle replaced by "…" when it does not fit."""
    if cell_len(text) <= width:
        return text
    if width < 2:
        return "…"[:width]
    head, tail = width // 2, (width - 1) // 2
    out = text[:head]
    while cell_len(out) > head:
        out = out[:-1]
    end = text[len(text) - tail:] if tail else ""
    while cell_len(end) > tail:
        end = end[1:]
    return out + "…" + end
