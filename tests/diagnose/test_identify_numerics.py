"""The numerical pieces of `identify` against independent routes: bounded least squares against
scipy, the block covariance against the AR(1) formula, canonical correlations against principal
angles, noise level and structure test on known noise, folds, and phase labels."""

from __future__ import annotations

import numpy as np
import pytest
from diagnose_cases import PDS_ID, TR_ID
from scipy.linalg import subspace_angles
from scipy.optimize import lsq_linear
from scipy.signal import lfilter

from app.diagnose.fitting import (AxisProblem, correlation_length, folds_of, robust_covariance,
                                  solve_with_folds)
from app.diagnose.linalg import orthonormal, solve_bounded
from app.diagnose.residuals import PHASES, noise_level, phase_labels, structure_test
from app.diagnose.signals import CycleSignals
from app.diagnose.study import pair_of
from app.model.measurement import PeriodicGrid


def test_bounded_solution_equals_scipy():
    rng = np.random.default_rng(1)
    for _ in range(40):
        p = int(rng.integers(1, 6))
        a = rng.normal(size=(50, p))
        y = rng.normal(size=50) * 3
        lo = -rng.uniform(0, 1, p) * rng.integers(0, 2, p)
        hi = rng.uniform(0.1, 1, p)
        got = solve_bounded(a.T @ a, a.T @ y, lo, hi)
        want = lsq_linear(a, y, bounds=(lo, hi), method="bvls", tol=1e-12).x
        np.testing.assert_allclose(got, want, atol=1e-7)


@pytest.mark.parametrize("p", [1, 3])
def test_held_out_errors_equal_a_refit_without_each_fold(p):
    # the folds' bounded fits come from the Gram matrices less each fold's (batched): against
    # scipy's bounded least squares on the data without that fold, with bounds that bind
    rng = np.random.default_rng(4)
    n = 3000
    x = rng.normal(size=(n, p))
    z = x @ np.linspace(1.0, -1.5, p) + rng.normal(size=n)
    folds = [slice(i, i + 300) for i in range(0, n, 300)]
    for lo, hi in ((np.full(p, -np.inf), np.full(p, np.inf)),
                   (np.full(p, 0.0), np.full(p, 0.5)), (np.full(p, 1.2), np.full(p, 2.0))):
        _, heldout, _ = solve_with_folds(x, z, lo, hi, folds)
        want = []
        for f in folds:
            rest = np.ones(n, dtype=bool)
            rest[f] = False
            q = lsq_linear(x[rest], z[rest], bounds=(lo, hi), method="bvls", tol=1e-13).x
            want.append(np.sum((z[f] - x[f] @ q) ** 2))
        np.testing.assert_allclose(heldout, want, rtol=1e-9)


@pytest.mark.parametrize("rho", [0.0, 0.8])
def test_block_covariance_allows_for_correlated_residuals(rho):
    # the mean of AR(1) noise: Var = σ²/n (1 + ρ)/(1 − ρ) for n much longer than 1/(1 − ρ)
    n, sigma = 200_000, 1.0
    rng = np.random.default_rng(2)
    e = lfilter([np.sqrt(1 - rho ** 2)], [1, -rho], rng.normal(0, sigma, n))
    cov = robust_covariance([np.ones((n, 1))], e - e.mean(), correlation_length(e))
    expected = sigma ** 2 / n * (1 + rho) / (1 - rho)
    assert cov[0, 0] == pytest.approx(expected, rel=0.2)


def test_block_covariance_of_column_blocks_is_the_sandwich_of_the_whole_jacobian():
    # the Jacobian in blocks (design, then one derivative column each), the design's Gram
    # matrix given: the batch-means sandwich written out on the stacked matrix
    rng = np.random.default_rng(5)
    n = 4000
    blocks = [rng.normal(size=(n, 2)), rng.normal(size=(n, 1)), rng.normal(size=(n, 1))]
    r = rng.normal(size=n)
    jac = np.hstack(blocks)
    edges = np.linspace(0, n, n // 16 + 1).astype(int)
    g = np.array([jac[a:b].T @ r[a:b] for a, b in zip(edges[:-1], edges[1:])])
    a_inv = np.linalg.inv(jac.T @ jac)
    nb = edges.size - 1
    want = a_inv @ g.T @ g @ a_inv * nb / (nb - 1)
    for gram in (None, blocks[0].T @ blocks[0]):
        np.testing.assert_allclose(robust_covariance(blocks, r, 1, gram), want, rtol=1e-9)


def test_spanned_share_is_the_squared_cosine_of_the_largest_principal_angle():
    # how much of a candidate's columns others span, beyond the model's (exact equivalence at 1)
    from app.diagnose.selection import Beyond

    rng = np.random.default_rng(3)
    basis = orthonormal(rng.normal(size=(300, 2)))
    a = rng.normal(size=(300, 2))
    b = np.column_stack((a @ rng.normal(size=(2, 2)) + 0.5 * rng.normal(size=(300, 2)),
                         rng.normal(size=300)))
    project = np.eye(300) - basis @ basis.T
    want = np.cos(np.max(subspace_angles(project @ a, project @ b))) ** 2
    beyond = Beyond.of([a, b[:, :2], b[:, 2:]], basis, rng.normal(size=300))
    assert beyond.spanned(0, [1, 2]) == pytest.approx(want, rel=1e-9)
    same = Beyond.of([a, a @ np.array([[2.0, 1.0], [0.0, 1.0]])], basis, rng.normal(size=300))
    assert same.spanned(0, [1]) == pytest.approx(1.0, abs=1e-9)


def test_noise_level_and_structure_on_known_noise():
    period, rate = 1.0, 2000.0
    u = np.arange(int(5 * period * rate)) / rate + 0.123
    smooth = np.sin(2 * np.pi * u) + 0.3 * np.cos(6 * np.pi * u)
    rng = np.random.default_rng(4)
    noise = rng.normal(0, 0.01, u.size)
    assert noise_level(smooth + noise, u, period) == pytest.approx(0.01, rel=0.03)
    assert noise_level((smooth + noise)[: int(rate * 0.9)], u[: int(rate * 0.9)], period) == \
        pytest.approx(0.01, rel=0.05)  # one period: second differences
    white = structure_test(noise, u, period, 0.01)
    assert not white.structured and white.mse_ratio == pytest.approx(1.0, abs=0.05)
    # a ripple of mean square 12.5 % of σ² repeats every period: structure; one of 2 % is
    # significant on 10,000 samples but below the margin every real comparison needs
    ripple = structure_test(noise + 0.005 * np.sin(2 * np.pi * u), u, period, 0.01)
    assert ripple.structured and ripple.p_phase < 1e-6
    assert ripple.repeatable == pytest.approx(0.125, abs=0.03)
    small = structure_test(noise + 0.002 * np.sin(2 * np.pi * u), u, period, 0.01)
    assert small.p_phase < 1e-3 and not small.structured


@pytest.mark.parametrize("rho", [0.5, 0.95])
def test_coloured_noise_is_noise(rho):
    # AR(1) noise of marginal σ = 0.01: its level is estimated, and it is not called structure
    # (its Ljung-Box p-value is tiny: whiteness is reported, not required)
    period, rate = 1.0, 2000.0
    u = np.arange(int(6 * period * rate)) / rate + 0.3
    rng = np.random.default_rng(5)
    e = lfilter([np.sqrt(1 - rho ** 2)], [1, -rho], rng.normal(0, 0.01, u.size))
    smooth = np.sin(2 * np.pi * u)
    assert noise_level(smooth + e, u, period) == pytest.approx(0.01, rel=0.06)
    test = structure_test(e, u, period, 0.01)
    assert test.p_white < 1e-6 and not test.structured
    bump = structure_test(e + 0.015 * np.exp(-((np.mod(u, 1) - 0.5) / 0.05) ** 2), u, period,
                          0.01)
    assert bump.structured


def test_folds_are_periods_with_short_ends_merged():
    u = np.arange(0, 4.05, 0.01) + 0.02
    folds = folds_of(u, 1.0)
    assert len(folds) == 4 and folds[0].start == 0 and folds[-1].stop == u.size
    starts = [u[f.start] for f in folds[1:]]
    np.testing.assert_allclose(starts, [1.0, 2.0, 3.0], atol=0.011)
    short = folds_of(np.arange(0, 1.5, 0.01), 1.0)
    assert len(short) == 5


def test_phase_labels_of_the_arm(arm, catalog):
    pds, tr = pair_of(catalog, PDS_ID, TR_ID)
    grid = PeriodicGrid.of(arm.t, arm.period)
    source = CycleSignals(arm.axes[0], grid, pds, tr)
    # out-move 0-0.3 s (accelerating to 0.15, decelerating after), dwell to 0.5 s, back-move,
    # dwell; the speed never changes sign without a dwell between, so no reversals
    times = np.array([0.05, 0.25, 0.4, 0.55, 0.75, 0.9])
    labels = [PHASES[i] for i in phase_labels(source, source.at(times, times))]
    assert labels == ["accelerating", "decelerating", "dwell", "accelerating", "decelerating",
                      "dwell"]


def test_phase_labels_of_a_swing_that_reverses(catalog):
    from app.model.cycle import build_cycle

    pds, tr = pair_of(catalog, PDS_ID, TR_ID)
    t = np.linspace(0, 1, 1000, endpoint=False)
    w = 2 * np.pi
    cycle = build_cycle("swing", t, {"x.omega": np.sin(w * t), "x.alpha": w * np.cos(w * t),
                                     "x.tau": 0.1 * np.cos(w * t)}, period=1.0)
    grid = PeriodicGrid.of(t, 1.0)
    source = CycleSignals(cycle.axes[0], grid, pds, tr)
    # |ω| < 10 % of its peak within asin(0.1)/2π = 0.016 s of each crossing
    times = np.array([0.1, 0.25, 0.4, 0.5, 0.51, 0.53, 0.99])
    labels = [PHASES[i] for i in phase_labels(source, source.at(times, times))]
    assert labels == ["accelerating", "constant speed", "decelerating", "reversal", "reversal",
                      "accelerating", "reversal"]


@pytest.mark.parametrize("uneven", [False, True])
def test_lag_column_slope_is_exact_on_a_quadratic_inside(uneven):
    # second-order differences inside (exact on a quadratic), first order at the two ends, on an
    # even and an uneven sampling; the same numbers as numpy's gradient
    rng = np.random.default_rng(6)
    t = np.cumsum(rng.uniform(0.5, 1.5, 400)) * 1e-3 if uneven else np.arange(400) * 1e-3
    problem = object.__new__(AxisProblem)
    problem.t, problem._slope = t, None
    f = 3.0 * t ** 2 - 2.0 * t + 0.5
    got = problem.slope(f)
    np.testing.assert_allclose(got[1:-1], 6.0 * t[1:-1] - 2.0, rtol=1e-9, atol=1e-9)
    assert got[0] == pytest.approx((f[1] - f[0]) / (t[1] - t[0]))
    np.testing.assert_array_equal(got, np.gradient(f, t))
