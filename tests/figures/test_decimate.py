"""Long series are thinned for drawing only, keeping every run's extremes."""

import numpy as np

from app.figures.decimate import BUCKETS, MANY, drawn
from app.plots.spec import Series


def test_short_series_are_drawn_whole():
    s = Series(np.arange(MANY, dtype=float), np.sin(np.arange(MANY)))
    assert drawn(s) is s


def test_a_long_series_keeps_each_runs_first_last_lowest_and_highest():
    rng = np.random.default_rng(4)
    n = 1_000_003  # not a multiple of the run length: the tail is a run of its own
    x, y = np.arange(n) / 1000.0, rng.normal(size=n)
    y[123_457] = 9.0   # a lone spike anywhere is still drawn
    thin = drawn(Series(x, y, label="τ"))
    assert len(thin.y) <= 4 * (BUCKETS + 1) and thin.label == "τ"
    assert np.all(np.diff(thin.x) > 0)                # in order, no sample twice
    run = -(-n // BUCKETS)
    for start in range(0, n, run * 97):               # every 97th run, checked by hand
        block = slice(start, min(start + run, n))
        inside = (thin.x >= x[block][0]) & (thin.x <= x[block][-1])
        assert thin.y[inside].max() == y[block].max() and thin.y[inside].min() == y[block].min()
        assert thin.y[inside][0] == y[block][0] and thin.y[inside][-1] == y[block][-1]
    assert thin.y.max() == 9.0 and thin.y.min() == y.min()


def test_series_with_gaps_are_drawn_whole():
    y = np.ones(MANY + 10)
    y[5] = np.nan
    s = Series(np.arange(len(y), dtype=float), y)
    assert drawn(s) is s
