"""Energy figures of E5 for every pair at once, without a loop over samples.

The motor-shaft power is τ_m ω_m = c τ_l ω_l + u α_l ω_l with u = i_t² (J_m + J_t) (eq. 6 times
ω_m = i_t ω_l). The regenerated energy R(s) = Σ_i w_i max(0, −p_i − s q_i) is convex and
piecewise linear in s, with a corner at s = −p_i/q_i per sample: sorted once per axis, it is
evaluated for any s ≥ 0 by bisection.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RegenCurve:
    """R(s) = a[k] + b[k] s between the corners k-1 and k (ascending), for s ≥ 0: the pieces
    left of 0 are dropped (E5 evaluates R at u/c ≥ 0; most corners of a long cycle lie there)."""

    a: np.ndarray
    b: np.ndarray
    corners: np.ndarray

    def __call__(self, s: np.ndarray | float) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        k = np.searchsorted(self.corners, s, side="right")
        return self.a[k] + self.b[k] * s


def regen_curve(p: np.ndarray, q: np.ndarray, w: np.ndarray) -> RegenCurve:
    """The curve R(s) of the samples (p_i, q_i) with integration weights w_i.

    A sample with q > 0 contributes −w(p + s q) for s below its corner −p/q, one with q < 0 above
    it, one with q = 0 always (if p < 0) or never. Left of every corner the q > 0 samples are all
    active; each corner crossed switches one sample off (q > 0) or on (q < 0).
    """
    return regen_curves(p, q, w, (None,))[0]


def regen_curves(p: np.ndarray, q: np.ndarray, w: np.ndarray,
                 parts: tuple[np.ndarray | None, ...]) -> tuple[RegenCurve, ...]:
    """`regen_curve` of the samples each boolean mask of `parts` selects (None: all of them),
    from one stable sort of all the corners: restricted to a subset, it is the subset's own
    stable sort, so each curve is the subset's alone, bit for bit (a long cycle sorts once,
    not once per power-flow part)."""
    moving = q != 0
    index = np.flatnonzero(moving)
    corners = -p[index] / q[index]
    order = stable_order(corners)
    index, corners = index[order], corners[order]
    del order
    wp_all, wq_all = (w * p)[index], (w * q)[index]  # in corner order, for each part to take
    keeps = [None if part is None else part[index] for part in parts]
    del index
    curves = []
    for part, keep in zip(parts, keeps):
        if part is None:
            at, wp, wq, zero = corners, wp_all, wq_all, ~moving
        else:
            at, wp, wq, zero = corners[keep], wp_all[keep], wq_all[keep], part & ~moving
        constant = float(np.sum(w[zero] * np.maximum(0.0, -p[zero])))
        up = wq > 0
        # crossing a corner from the left: an up sample leaves (−), a down sample joins (+)
        sign = np.where(up, -1.0, 1.0)
        start = int(np.searchsorted(at, 0.0, side="left"))  # the pieces for s >= 0 only
        a = _pieces(-np.sum(wp[up]), np.cumsum(sign * wp), start) + constant
        b = _pieces(-np.sum(wq[up]), np.cumsum(sign * wq), start)
        curves.append(RegenCurve(a, b, at[start:].copy()))
    return tuple(curves)


def _pieces(first: float, crossed: np.ndarray, start: int) -> np.ndarray:
    """[first, first − crossed[0], first − crossed[1], …][start:]: the value left of every
    corner, then after each one crossed; only those from `start` on are made."""
    tail = first - crossed[max(start - 1, 0):]
    return np.concatenate(([first], tail)) if start == 0 else tail


def stable_order(values: np.ndarray) -> np.ndarray:
    """`np.argsort(values, kind="stable")`, through the unstable sort (3x quicker on an hour
    of corners) when it is the same order: when no two values compare equal and none is NaN,
    every order that sorts them is the stable one."""
    order = np.argsort(values)
    ordered = values[order]
    if ordered.size and (np.isnan(ordered[-1]) or np.any(ordered[1:] == ordered[:-1])):
        return np.argsort(values, kind="stable")
    return order
