"""The cogging order screen: the least-squares periodogram against a fit per order, and an order
whose period the angle crosses only 2.3 times (a part of a revolution) found as itself."""

import numpy as np

from app.diagnose.effects import sinusoid_gains


def brute_gain(theta: np.ndarray, r: np.ndarray, n: float) -> float:
    x = np.column_stack((np.sin(n * theta), np.cos(n * theta)))
    q = np.linalg.lstsq(x, r, rcond=None)[0]
    return float(r @ r - np.sum((r - x @ q) ** 2))


def test_periodogram_matches_a_least_squares_fit_per_order():
    rng = np.random.default_rng(3)
    theta = np.cumsum(rng.uniform(0.0, 2e-3, 5000))  # 5 rad: under one revolution
    r = 0.2 * np.sin(12 * theta + 0.7) + rng.normal(0.0, 1.0, theta.size)
    orders = np.arange(1, 61, dtype=float)
    got = sinusoid_gains(theta, r, orders)
    want = np.array([brute_gain(theta, r, n) for n in orders])
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(want)


def test_an_order_crossed_only_twice_in_the_travel_stands_out():
    rng = np.random.default_rng(4)
    theta = np.linspace(0.0, 1.2, 20000)  # 12 periods per revolution: 2.3 periods travelled
    r = 0.01 * np.sin(12 * theta + 2.4) + rng.normal(0.0, 0.001, theta.size)
    orders = np.arange(11, 60, dtype=float)
    assert orders[np.argmax(sinusoid_gains(theta, r, orders))] == 12
