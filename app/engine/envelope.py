"""Upper envelope of lines, for the exact peak of E1: E(s) = max_i |τ_i + α_i s| over s ≥ 0.

The maximum of a linear function over the points ±(τ_i, α_i) is reached on their convex hull;
as a function of s the maximum is the upper envelope of the lines τ + α s, convex and piecewise
linear, built once per axis (O(N log N)) and evaluated per pair by bisection (O(log V)).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Envelope:
    """E(s) = a[k] + b[k] s on breaks[k-1] ≤ s < breaks[k]; zero for an empty point set."""

    a: np.ndarray
    b: np.ndarray
    breaks: np.ndarray

    def __call__(self, s: np.ndarray | float) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        k = np.searchsorted(self.breaks, s, side="right")
        return self.a[k] + self.b[k] * s


def envelope(tau: np.ndarray, alpha: np.ndarray) -> Envelope:
    """The envelope of max_i |τ_i + α_i s| for s ≥ 0 (the lines of the points ±(τ_i, α_i))."""
    tau = np.asarray(tau, dtype=float)
    alpha = np.asarray(alpha, dtype=float)
    if tau.size == 0:
        return Envelope(np.zeros(1), np.zeros(1), np.zeros(0))
    a, b = _undominated(tau, alpha)
    order = np.lexsort((a, b))  # by slope, then intercept
    a, b = a[order], b[order]
    last = np.ones(a.size, dtype=bool)
    last[:-1] = b[1:] != b[:-1]  # among equal slopes keep the highest intercept
    a, b = a[last], b[last]
    # Lines with a slope below the one that is highest at s = 0 can never be on top for s > 0.
    # Of the lines highest at s = 0, the steepest is on top just after it (slopes are sorted).
    start = int(np.nonzero(a == a.max())[0][-1])
    a, b = a[start:], b[start:]
    # A line below a steeper one at s = 0 is below it for every s > 0: keep the Pareto front.
    above_steeper = np.append(np.maximum.accumulate(a[::-1])[::-1][1:], -np.inf)
    keep = a > above_steeper
    a, b = _drop_dominated(a[keep], b[keep])
    if a.size < 3 or not _dominated(a, b).any():  # a convex chain already: the loop keeps it all
        return _envelope_of_chain(a, b)
    hull_a: list[float] = []
    hull_b: list[float] = []
    for ai, bi in zip(a.tolist(), b.tolist()):
        while hull_a:
            # drop the last line if the new one is at least as high where the last one starts
            if len(hull_a) == 1:
                if ai >= hull_a[0]:
                    hull_a.pop(); hull_b.pop()
                    continue
                break
            a1, b1, a2, b2 = hull_a[-2], hull_b[-2], hull_a[-1], hull_b[-1]
            # x12 = (a1-a2)/(b2-b1), x13 = (a1-ai)/(bi-b1); line 2 is useless if x13 <= x12
            if (a1 - ai) * (b2 - b1) <= (a1 - a2) * (bi - b1):
                hull_a.pop(); hull_b.pop()
                continue
            break
        hull_a.append(ai)
        hull_b.append(bi)
    return _envelope_of_chain(np.array(hull_a), np.array(hull_b))


#: Slope bins of `_undominated`, and the smallest number of lines worth it (below, the sort that
#: follows is quicker than the binning).
BINS = 4096
MANY_LINES = 20_000


def _undominated(tau: np.ndarray, alpha: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lines ±(τ_i, α_i) without most of those another line of the same sign is nowhere
    below (a_j ≥ a_i and b_j > b_i): with the slopes binned (the bin order is the slopes'
    order), a line of sign + goes when a line in a higher bin starts at least as high, one of
    sign − (lines −(τ, α)) when a line in a lower bin starts at most as high. Only
    comparisons: every line the envelope keeps is still there, and the sort that follows has
    tens of lines, not the millions of a long cycle. One pass over the samples, no copy of them."""
    if tau.size < MANY_LINES:
        return np.concatenate((tau, -tau)), np.concatenate((alpha, -alpha))
    lo, hi = float(alpha.min()), float(alpha.max())
    if not hi > lo:  # one slope: the highest and the lowest intercepts are all that count
        return np.array([tau.max(), -tau.min()]), np.array([lo, -lo])
    k = (alpha - lo) * (BINS / (hi - lo))
    k = k.astype(np.int64)
    np.minimum(k, BINS - 1, out=k)
    top, bottom = np.full(BINS + 1, -np.inf), np.full(BINS + 1, np.inf)
    np.maximum.at(top, k, tau)
    np.minimum.at(bottom[1:], k, tau)
    above = np.maximum.accumulate(top[::-1])[::-1][1:]  # highest start in the bins above
    below = np.minimum.accumulate(bottom)[:-1]  # lowest start in the bins below
    plus, minus = tau > above[k], tau < below[k]
    return (np.concatenate((tau[plus], -tau[minus])),
            np.concatenate((alpha[plus], -alpha[minus])))


#: Passes of `_drop_dominated` before the exact loop takes over (each pass is a few array
#: operations; a recorded hour of samples needs a handful).
PASSES = 64


def _dominated(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(n-2,) whether each inner line of a chain (slopes rising, intercepts falling) is nowhere
    above its two neighbours: the loop's test, for every line at once."""
    a1, b1, a2, b2, a3, b3 = a[:-2], b[:-2], a[1:-1], b[1:-1], a[2:], b[2:]
    return (a1 - a3) * (b2 - b1) <= (a1 - a2) * (b3 - b1)


def _drop_dominated(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The chain without lines that are nowhere above their neighbours, removed all at once
    and repeated: such a line is on top nowhere, so none of the envelope's lines is lost, and
    the exact loop that follows has only the few lines left to settle (long cycles, E1)."""
    for _ in range(PASSES):
        if a.size < 3:
            break
        drop = _dominated(a, b)
        if not drop.any():
            break
        keep = np.concatenate(([True], ~drop, [True]))
        a, b = a[keep], b[keep]
    return a, b


def _envelope_of_chain(ha: np.ndarray, hb: np.ndarray) -> Envelope:
    """The envelope whose pieces are the lines of a convex chain, in order."""
    breaks = (ha[:-1] - ha[1:]) / (hb[1:] - hb[:-1])
    return Envelope(ha, hb, breaks)
