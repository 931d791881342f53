"""Series of more samples than a figure can show, thinned for drawing only: an hour at 1 kHz is
3.6 M points on a 17 cm wide panel. Each of `BUCKETS` runs of consecutive samples keeps its
first, last, lowest and highest, so every peak and the envelope of the curve are drawn where
they are; the numbers (margins, statistics, tables) are computed from every sample elsewhere."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.plots.spec import Series

#: Runs of samples a thinned series keeps four of: far more than a page has dots across.
BUCKETS = 2_000
#: Series of at most this many samples are drawn as they are.
MANY = 4 * BUCKETS


def drawn(series: Series) -> Series:
    """`series` as it is drawn: thinned when it has more than `MANY` finite samples."""
    n = len(series.y)
    if n <= MANY or not (np.all(np.isfinite(series.y)) and np.all(np.isfinite(series.x))):
        return series
    return replace(series, x=series.x[kept := _kept(series.y)], y=series.y[kept])


def _kept(y: np.ndarray) -> np.ndarray:
    """Indices of the first, lowest, highest and last sample of each run, in order."""
    run = -(-len(y) // BUCKETS)
    whole = len(y) // run * run
    blocks = y[:whole].reshape(-1, run)
    starts = np.arange(0, whole, run)
    picks = [starts, starts + blocks.argmin(axis=1), starts + blocks.argmax(axis=1),
             starts + run - 1]
    if whole < len(y):
        rest = np.arange(whole, len(y))
        picks += [rest[[0, np.argmin(y[whole:]), np.argmax(y[whole:]), -1]]]
    return np.unique(np.concatenate(picks))
