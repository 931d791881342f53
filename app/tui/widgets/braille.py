"""A braille-dot canvas: each terminal cell holds 2×4 pixels, and remembers which layer lit it.

Pure numpy, no Textual: the plot widget draws plot specs onto it, and tests read back which
cells a series or marker lit (VisiData's idea: the canvas knows what drew each dot).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

#: Bit of each dot of a braille cell, indexed [row 0..3][column 0..1] (Unicode U+2800 block).
DOT_BITS = np.array([[0x01, 0x08], [0x02, 0x10], [0x04, 0x20], [0x40, 0x80]], dtype=np.uint8)
BRAILLE_BASE = 0x2800

#: On/off pixel pattern along a line's arc length, per line style (meaning without colour).
DASH_PATTERNS = {"solid": (1, 0), "dashed": (4, 4), "dotted": (1, 3), "short-dashed": (2, 2)}


@lru_cache(maxsize=16)
def texture_centres(pw: int, ph: int, density: int
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[int]]:
    """Pixel centres (x, y) of the region texture on a `pw` × `ph` canvas (one dot in `density`
    along every other pixel row) row by row, the y of each row and where each row's dots start
    (and the last ends); computed once per canvas size, read-only, shared by every fill."""
    gx, gy = np.meshgrid(np.arange(pw), np.arange(ph))
    texture = ((gx + gy) % density == 0) & (gy % 2 == 0)
    cx, cy = gx[texture] + 0.5, gy[texture] + 0.5
    rows, first = np.unique(cy, return_index=True)
    for a in (cx, cy, rows):
        a.flags.writeable = False
    return cx, cy, rows, [*first.tolist(), int(cx.size)]


class BrailleCanvas:
    """`width` × `height` cells = (2·width) × (4·height) pixels; pixel (0, 0) is the top left."""

    def __init__(self, width: int, height: int):
        self.width, self.height = width, height
        self.bits = np.zeros((height, width), dtype=np.uint8)
        self.layer = np.full((height, width), -1, dtype=np.int32)
        self.masks: dict[int, np.ndarray] = {}  # every cell each layer lit, even if later covered

    @property
    def pixel_size(self) -> tuple[int, int]:
        return 2 * self.width, 4 * self.height

    def set_pixels(self, px: np.ndarray, py: np.ndarray, layer: int) -> None:
        """Light the pixels (px, py) (integer arrays; those off the canvas are dropped)."""
        px = np.asarray(px, dtype=np.int64)
        py = np.asarray(py, dtype=np.int64)
        pw, ph = self.pixel_size
        keep = (px >= 0) & (px < pw) & (py >= 0) & (py < ph)
        px, py = px[keep], py[keep]
        if not px.size:
            return
        rows, cols = py // 4, px // 2
        np.bitwise_or.at(self.bits, (rows, cols), DOT_BITS[py % 4, px % 2])
        self.layer[rows, cols] = layer
        mask = self.masks.setdefault(layer, np.zeros(self.bits.shape, dtype=bool))
        mask[rows, cols] = True

    def polyline(self, px: np.ndarray, py: np.ndarray, layer: int, style: str = "solid") -> None:
        """Draw straight segments through float pixel coordinates; NaNs break the line."""
        on, off = DASH_PATTERNS.get(style, DASH_PATTERNS["solid"])
        px = np.asarray(px, dtype=float)
        py = np.asarray(py, dtype=float)
        good = np.isfinite(px) & np.isfinite(py)
        seg = good[:-1] & good[1:]
        x0, y0, x1, y1 = px[:-1][seg], py[:-1][seg], px[1:][seg], py[1:][seg]
        if not x0.size:
            isolated = good & ~np.concatenate(([False], seg)) & ~np.concatenate((seg, [False]))
            self.set_pixels(np.rint(px[isolated]), np.rint(py[isolated]), layer)
            return
        # Clip far-off segments to a margin so that zooming never makes huge pixel runs.
        pw, ph = self.pixel_size
        lim = 4.0 * max(pw, ph)
        x0, x1 = np.clip(x0, -lim, pw + lim), np.clip(x1, -lim, pw + lim)
        y0, y1 = np.clip(y0, -lim, ph + lim), np.clip(y1, -lim, ph + lim)
        steps = np.maximum(np.ceil(np.maximum(np.abs(x1 - x0), np.abs(y1 - y0))), 1).astype(int)
        total = int(steps.sum())
        owner = np.repeat(np.arange(steps.size), steps)
        start = np.repeat(np.cumsum(steps) - steps, steps)
        frac = (np.arange(total) - start) / steps[owner]
        xs = np.concatenate((x0[owner] + frac * (x1 - x0)[owner], x1[-1:]))
        ys = np.concatenate((y0[owner] + frac * (y1 - y0)[owner], y1[-1:]))
        if off:
            arc = np.concatenate(([0.0], np.cumsum(np.hypot(np.diff(xs), np.diff(ys)))))
            keep = (np.floor(arc + 1e-6) % (on + off)) < on  # 1e-6: cumsum rounding
            xs, ys = xs[keep], ys[keep]
        self.set_pixels(np.rint(xs), np.rint(ys), layer)

    def fill_polygon(self, px: np.ndarray, py: np.ndarray, layer: int, density: int = 4) -> None:
        """Shade the inside of a polygon (even-odd rule) with a sparse diagonal dot texture
        (one dot in `density` along every other pixel row), light enough for lines on top."""
        px = np.asarray(px, dtype=float)
        py = np.asarray(py, dtype=float)
        good = np.isfinite(px) & np.isfinite(py)
        px, py = px[good], py[good]
        if px.size < 3:
            return
        cx, cy, rows, starts = texture_centres(*self.pixel_size, density)
        # per texture row, where each edge crosses it; a dot is inside when an odd number of
        # crossings lie to its right (row by row: edges × rows, not edges × dots)
        y = rows[:, None]
        xa, ya, xb, yb = px, py, np.roll(px, -1), np.roll(py, -1)
        crosses = (ya > y) != (yb > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            x_at = xa + (y - ya) * (xb - xa) / (yb - ya)
        inside = np.zeros(cx.shape, dtype=bool)
        for r in np.flatnonzero(crosses.any(axis=1)).tolist():
            xs = np.sort(x_at[r][crosses[r]])
            a, b = starts[r], starts[r + 1]
            inside[a:b] = (xs.size - np.searchsorted(xs, cx[a:b], side="right")) % 2 == 1
        self.set_pixels(cx[inside] - 0.5, cy[inside] - 0.5, layer)

    def chars(self) -> np.ndarray:
        """The canvas as an array of one-character strings (a space where nothing is lit)."""
        codes = BRAILLE_BASE + self.bits.astype(np.int32)
        out = np.vectorize(chr, otypes=[object])(codes)
        out[self.bits == 0] = " "
        return out
