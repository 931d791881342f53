"""The sorted-corner regeneration curve (E5) and the envelope (E1) against brute force."""

import numpy as np
import pytest

from app.engine.envelope import envelope
from app.engine.evaluate import ORDERED_FROM, at_points
from app.engine.power import regen_curve, regen_curves, stable_order


@pytest.mark.parametrize("seed", range(20))
def test_regen_curve_is_the_sum_of_its_samples(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 300))
    p, q = rng.normal(size=n), rng.normal(size=n)
    q[rng.random(n) < 0.2] = 0.0          # samples at standstill or without acceleration
    p[rng.random(n) < 0.1] = 0.0
    w = rng.uniform(0, 1, n)
    curve = regen_curve(p, q, w)
    moving = q != 0
    corners = -p[moving] / q[moving]
    s = np.concatenate((np.abs(rng.normal(size=80)) * 5, [0.0], corners[corners >= 0]))  # s >= 0
    brute = np.array([np.sum(w * np.maximum(0.0, -p - si * q)) for si in s])
    np.testing.assert_allclose(curve(s), brute, rtol=1e-9, atol=1e-10)


@pytest.mark.parametrize("seed", range(10))
def test_curves_of_parts_from_one_sort_are_each_parts_own(seed):
    rng = np.random.default_rng(50 + seed)
    n = int(rng.integers(1, 300))
    p, q = np.round(rng.normal(size=n), 1), np.round(rng.normal(size=n), 1)  # tied corners
    q[rng.random(n) < 0.2] = 0.0
    w = rng.uniform(0, 1, n)
    forward = rng.random(n) < 0.6
    parts = (None, forward, ~forward)
    for mask, curve in zip(parts, regen_curves(p, q, w, parts)):
        alone = regen_curve(*(x if mask is None else x[mask] for x in (p, q, w)))
        for field in ("a", "b", "corners"):
            assert getattr(curve, field).tobytes() == getattr(alone, field).tobytes()


@pytest.mark.parametrize("seed", range(12))
def test_stable_order_is_the_stable_sort(seed):
    rng = np.random.default_rng(80 + seed)
    values = rng.normal(size=int(rng.integers(0, 400)))
    if seed % 3 == 1:
        values = np.round(values, 1)                  # ties
    if seed % 3 == 2 and values.size > 3:
        values[:3] = (np.nan, -0.0, 0.0)              # NaN sorts last; -0 and 0 are equal
    assert np.array_equal(stable_order(values), np.argsort(values, kind="stable"))


@pytest.mark.parametrize("seed", range(20))
def test_envelope_is_the_maximum_over_the_points(seed):
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(1, 60))
    tau, alpha = rng.normal(size=n) * 3, rng.normal(size=n) * 50
    if seed % 4 == 0:
        alpha = 0.02 * tau               # collinear points: pure inertia
    if seed % 5 == 0:
        tau, alpha = np.round(tau), np.round(alpha)  # ties
    env = envelope(tau, alpha)
    s = np.concatenate(([0.0], np.logspace(-5, 3, 400), env.breaks))
    brute = np.max(np.abs(tau[None, :] + alpha[None, :] * s[:, None]), axis=1)
    np.testing.assert_allclose(env(s), brute, rtol=1e-12)
    assert len(env.a) <= n + 1


def test_points_handed_over_in_order_give_the_same_values():
    rng = np.random.default_rng(9)
    p, q, w = rng.normal(size=2000), rng.normal(size=2000), rng.uniform(0, 1, 2000)
    curve = regen_curve(p, q, w)
    assert len(curve.a) >= ORDERED_FROM
    inertia = rng.uniform(1e-5, 1e-3, 7)
    s = (inertia[:, None] + rng.uniform(0, 1e-4, 60)) * rng.uniform(10, 400, 60)  # (P, T)
    rows = np.argsort(inertia, kind="stable")
    assert at_points(curve, s, rows).tobytes() == curve(s).tobytes()
    assert at_points(curve, s.T.copy(), np.arange(60)).tobytes() == curve(s.T).tobytes()


def long_cycle_lines(kind: str, n: int, rng) -> tuple[np.ndarray, np.ndarray]:
    """(τ, α) of n samples: a recorded-like motion (cycloidal moves, noise), random points, ties,
    one slope, or points on one line through the origin (pure inertia)."""
    if kind == "motion":
        t = np.linspace(0, 40, n)
        alpha = np.sin(2 * np.pi * t) * (1 + 0.3 * np.sin(0.7 * t)) * 300
        return 0.002 * alpha + 0.4 * np.cos(0.3 * t) + rng.normal(0, 0.01, n), alpha
    tau, alpha = rng.normal(size=n) * 3, rng.normal(size=n) * 50
    if kind == "ties":
        return np.round(tau), np.round(alpha / 10)
    if kind == "one slope":
        return tau, np.full(n, 4.0)
    if kind == "inertia":
        return 0.02 * alpha, alpha
    return tau, alpha


@pytest.mark.parametrize("kind", ["motion", "random", "ties", "one slope", "inertia"])
def test_the_prefilter_of_many_lines_keeps_the_envelope_bit_for_bit(kind, monkeypatch):
    """E1 on a long cycle: the binned prefilter drops only lines another one is nowhere below,
    so the envelope is the one built from every line, and the maximum over the points."""
    from app.engine import envelope as module

    rng = np.random.default_rng(7)
    tau, alpha = long_cycle_lines(kind, 3 * module.MANY_LINES, rng)
    filtered = envelope(tau, alpha)
    monkeypatch.setattr(module, "MANY_LINES", 10 ** 12)  # every line to the sort
    whole = envelope(tau, alpha)
    for field in ("a", "b", "breaks"):
        assert getattr(filtered, field).tobytes() == getattr(whole, field).tobytes()
    s = np.concatenate(([0.0], np.logspace(-6, 3, 50), filtered.breaks))
    brute = np.array([np.max(np.abs(tau + alpha * x)) for x in s])
    np.testing.assert_allclose(filtered(s), brute, rtol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_every_line_the_prefilter_drops_is_nowhere_above_a_kept_one(seed, monkeypatch):
    from app.engine import envelope as module

    monkeypatch.setattr(module, "MANY_LINES", 1)
    monkeypatch.setattr(module, "BINS", 16)  # a few bins: many lines share one
    rng = np.random.default_rng(200 + seed)
    tau, alpha = rng.normal(size=400), np.round(rng.normal(size=400), 1 if seed % 2 else 3)
    a, b = module._undominated(tau, alpha)
    lines = set(zip(np.concatenate((tau, -tau)).tolist(), np.concatenate((alpha, -alpha)).tolist()))
    kept = set(zip(a.tolist(), b.tolist()))
    assert kept <= lines and len(kept) < len(lines)
    for ai, bi in lines - kept:
        assert any(aj >= ai and bj > bi for aj, bj in kept), (ai, bi)
