"""The realistic trace generator of the diagnosis benchmark checked against independent routes:
the engine's τ_m, the E2 power-flow law written out by hand, the sampler, the noise law, sizes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.engine.timedomain import pair_trace
from app.model.catalog import load_catalog
from benchmarks.realistic_traces import (Hidden, Recording, ar1_noise, bench_catalog, machines,
                                         motor_torque, record, side_evidence, sized,
                                         time_stamps)


@pytest.fixture(scope="module")
def bench():
    catalog = bench_catalog(load_catalog(PROJECT_ROOT / "catalogs" / "paper.yaml"),
                            load_catalog(PROJECT_ROOT / "catalogs" / "datasheets.yaml"))
    return machines(catalog, PROJECT_ROOT / "cycles")


@pytest.mark.parametrize("name", ["delta-2kg", "delta-4kg-eta_r", "belt", "ball-screw",
                                  "indexing-table", "lift", "joint"])
def test_no_effect_is_the_engines_motor_torque_on_the_cycle_rows(bench, name):
    m = bench[name]
    rows = m.cycle.t[:-1] - m.cycle.t[0]  # the open period (the closing row is the first again)
    for axis in m.cycle.axes:
        engine = pair_trace(axis, m.pds, m.transmission).tau_m[:-1]
        got = motor_torque(m, axis.name, rows)
        assert np.max(np.abs(got - engine)) <= 1e-12 * max(1.0, np.max(np.abs(engine)))


def test_paper_mode_is_the_engines_too(bench):
    m = bench["delta-4kg-eta_r"]
    axis = m.cycle.axes[1]
    rows = m.cycle.t[:-1]
    engine = pair_trace(axis, m.pds, m.transmission, mode="paper").tau_m[:-1]
    got = motor_torque(m, axis.name, rows, mode="paper")
    assert np.max(np.abs(got - engine)) <= 1e-12


def test_load_side_coulomb_reaches_the_motor_through_ratio_and_power_flow(bench):
    """F at the load: F/(i η) at the motor while the motor drives the load (τ_l' ω_l ≥ 0),
    F η_r / i while the load drives the motor back; decided by the total load torque."""
    m = bench["delta-4kg-eta_r"]
    tr = m.transmission
    assert tr.eta_r != tr.efficiency
    s = np.linspace(0.0, m.cycle.period, 5001)[:-1]
    f = 1.5  # large enough to turn the power flow of part of the cycle
    h = Hidden("coulomb", "load", {"F": f, "eps": 0.2})
    for axis in m.axes:
        load = m.axes[axis].state(s)
        friction = f * np.tanh(load.omega / 0.2)
        total = load.tau + friction
        drives = total * load.omega >= 0
        got = (motor_torque(m, axis, s, (h,)) - motor_torque(m, axis, s))
        # the change of τ_m where the nominal flow keeps its direction is the friction's share
        same = (load.tau * load.omega >= 0) == drives
        want = np.where(drives, friction / (tr.ratio * tr.efficiency),
                        friction * tr.eta_r / tr.ratio)
        assert np.max(np.abs(got[same] - want[same])) < 1e-12
        assert np.count_nonzero(same & drives) > 100 and np.count_nonzero(same & ~drives) > 100
        # where the friction turns the flow, the whole load torque changes its factor
        c_new = np.where(drives, 1 / tr.efficiency, tr.eta_r)
        c_old = np.where(load.tau * load.omega >= 0, 1 / tr.efficiency, tr.eta_r)
        flip = (c_new * total - c_old * load.tau) / tr.ratio
        assert np.count_nonzero(~same) > 10
        assert np.max(np.abs(got[~same] - flip[~same])) < 1e-12


def test_motor_side_coulomb_adds_to_the_motor_torque_in_both_directions(bench):
    m = bench["delta-4kg-eta_r"]
    s = np.linspace(0.0, m.cycle.period, 3001)
    h = Hidden("coulomb", "motor", {"F": 0.05, "eps": 2.0, "atan": 1.0})
    axis = "axis2"
    omega_m = m.transmission.ratio * m.axes[axis].state(s).omega
    got = motor_torque(m, axis, s, (h,)) - motor_torque(m, axis, s)
    assert np.allclose(got, 0.05 * (2 / math.pi) * np.arctan(omega_m / 2.0), rtol=0, atol=1e-14)


def test_time_stamps_stay_increasing_with_jitter_drops_and_a_burst():
    rec = Recording(rate=2000.0, samples=20_000, jitter=0.3, dropped=0.02, burst=200, seed=4)
    t = time_stamps(rec, np.random.default_rng(4))
    assert np.all(np.diff(t) > 0)
    assert 20_000 - 200 - 3 * 0.02 * 20_000 < t.size < 20_000 - 200
    assert np.max(np.diff(t)) >= 200 / 2000.0  # the burst left its gap


def test_ar1_noise_has_the_drawn_lag_one_correlation_and_sigma():
    n, rho, sigma = 50_000, 0.7, 0.01
    x = ar1_noise(n, sigma, rho, np.random.default_rng(11))
    r1 = float(np.corrcoef(x[:-1], x[1:])[0, 1])
    assert abs(r1 - rho) < 4 * (1 - rho ** 2) / math.sqrt(n)  # the estimator's standard error
    # the marginal σ: var of an AR(1) mean has a longer memory, give it its effective samples
    n_eff = n * (1 - rho) / (1 + rho)
    assert abs(np.std(x) / sigma - 1) < 4 / math.sqrt(2 * n_eff)


@pytest.mark.parametrize("kind,side,params", [
    ("coulomb", "load", {"F": 1.0, "eps": 0.3}),
    ("inertia", "load", {"dJ": 1e-3}),
    ("payload", "load", {"dm": 1.0}),
    ("delay", "motor", {"d": 1e-3}),
])
def test_effect_size_in_sigma_is_what_was_asked(bench, kind, side, params):
    m = bench["delta-2kg"]
    s = np.linspace(0.3, 0.3 + 2.5 * m.cycle.period, 8000)
    sigma = 2e-3
    h, got = sized(m, "axis1", s, Hidden(kind, side, params), 4.0, sigma, "power-flow")
    if kind == "delay":
        c = motor_torque(m, "axis1", s - h.params["d"])
    else:
        c = motor_torque(m, "axis1", s, (h,))
    c = c - motor_torque(m, "axis1", s)
    assert math.sqrt(np.mean(c ** 2)) / sigma == pytest.approx(4.0, rel=1e-3)
    assert got == pytest.approx(4.0, rel=1e-3)


def test_backlash_size_is_what_it_reports(bench):
    """The RMS of backlash grows by steps (whole samples enter the gap; a gap wider than a slow
    stretch of motion takes it all at once), so the asked size is reached as near as a step
    allows; the size it reports is the one it has."""
    m = bench["delta-2kg"]
    s = np.linspace(0.3, 0.3 + 2.5 * m.cycle.period, 8000)
    sigma = 2e-3
    h, got = sized(m, "axis1", s, Hidden("backlash", "motor", {"gap": 0.02}), 4.0, sigma,
                   "power-flow")
    c = motor_torque(m, "axis1", s, (h,)) - motor_torque(m, "axis1", s)
    assert math.sqrt(np.mean(c ** 2)) / sigma == pytest.approx(got, rel=1e-12)
    nominal = motor_torque(m, "axis1", s)
    for factor in np.geomspace(0.5, 2.0, 101):  # no gap nearby comes closer to the asked size
        c = motor_torque(m, "axis1", s, (h.scaled(factor),)) - nominal
        assert abs(math.sqrt(np.mean(c ** 2)) / sigma - 4.0) >= abs(got - 4.0) - 1e-9


def test_recorded_trace_is_reproducible_and_its_noise_is_the_recordings(bench):
    m = bench["belt"]
    rec = Recording(rate=2000.0, samples=6000, start=0.4, period_error=1e-4, jitter=0.1,
                    dropped=0.01, noise=2e-3, rho=0.5, quantum=0.0, seed=9)
    hidden = {"x": (Hidden("viscous", "load", {"b": 1.0}),)}
    a = record(m, hidden, rec, {"x": (5.0,)})
    b = record(m, hidden, rec, {"x": (5.0,)})
    assert np.array_equal(a.trace.axes[0].tau_m, b.trace.axes[0].tau_m)
    noise = a.trace.axes[0].tau_m - a.axes["x"].clean
    assert abs(np.std(noise) / 2e-3 - 1) < 0.1
    assert a.axes["x"].sizes == pytest.approx((5.0,), rel=1e-3)


def test_side_evidence_is_nil_where_the_trace_cannot_tell(bench):
    """η = η_r = 1 (the direct joint) gives no evidence; a braking cycle with η_r < η does."""
    h = Hidden("coulomb", "load", {"F": 1.0, "eps": 0.05})
    joint = bench["joint"]
    s = np.linspace(0.0, 2 * joint.cycle.period, 4000)
    assert side_evidence(joint, "joint", s, h, 1e-3) < 1e-18
    delta = bench["delta-4kg-eta_r"]
    s = np.linspace(0.0, 2 * delta.cycle.period, 4000)
    assert side_evidence(delta, "axis1", s, h, 1e-3) > 1e3


def test_the_benchmark_scores_verdicts_by_the_truth():
    from benchmarks.diagnose_realistic import Verdict, categorise, expected

    ids = ("coulomb", "viscous", "kt", "efficiency", "inertia", "offset", "static")

    def v(selected=(), ambiguous=(), unexplained=False):
        return Verdict(frozenset(selected), tuple(frozenset(a) for a in ambiguous), unexplained,
                       {}, 1.0)

    coulomb = expected("coulomb", "load", ids)
    assert categorise(coulomb, v({"coulomb"})) == "exact"
    assert categorise(coulomb, v({"coulomb", "viscous"})) == "superset"
    assert categorise(coulomb, v()) == "subset"
    assert categorise(coulomb, v({"viscous"})) == "wrong"
    assert categorise(coulomb, v({"coulomb"}, unexplained=True)) == "superset"
    assert categorise(coulomb, v(ambiguous=[{"coulomb", "viscous"}])) == "ambiguous"
    kt = expected("kt", "motor", ids) + expected("coulomb", "motor", ids)
    assert categorise(kt, v({"coulomb"}, [{"kt", "efficiency", "inertia"}])) == "ambiguous-ok"
    assert categorise(expected("bump", "load", ids), v(unexplained=True)) == "exact"
    stribeck = expected("stribeck", "motor", ids)  # a Stribeck curve is Coulomb + its excess
    assert categorise(stribeck, v({"coulomb", "stribeck"})) == "exact"
    assert categorise(stribeck, v({"coulomb"})) == "subset"
    assert categorise([], v()) == "clean"
    assert categorise([], v(unexplained=True)) == "false-alarm"
    assert expected("offset", "motor", ("gravity",)) == [("gravity", "motor")]
    assert expected("static", "load", ids) == [("static", "load")]


def test_the_coarse_cycle_is_every_kth_row_of_the_fine_one_over_the_same_period(bench):
    fine = bench["delta-2kg"].cycle
    for k in (5, 7):
        coarse = bench["delta-2kg"].coarse(k)
        rows = np.arange(0, fine.t.size - 1, k)
        if (fine.t.size - 1) % k == 0:
            rows = np.append(rows, fine.t.size - 1)  # closed: the last row is the first again
        assert coarse.period == fine.period
        assert np.array_equal(coarse.t, fine.t[rows])
        for a, b in zip(coarse.axes, fine.axes):
            assert np.array_equal(a.tau, b.tau[rows])
            assert np.array_equal(a.extras["dtau_dpayload"], b.extras["dtau_dpayload"][rows])
    assert bench["delta-2kg"].coarse(7).t[-1] < fine.period  # 3930 rows: 7 wraps, 5 closes
    assert bench["delta-2kg"].coarse(5).t[-1] == fine.t[-1]


def test_a_stribeck_curve_falls_from_breakaway_to_its_coulomb_level_and_scales_whole():
    from benchmarks.realistic_traces import friction

    p = {"F": 2.0, "F_s": 1.0, "omega_s": 1.0, "eps": 1e-3}
    w = np.array([0.02, 10.0, -10.0])
    assert np.allclose(friction("stribeck", p, w), [2.0 + np.exp(-4e-4), 2.0, -2.0], rtol=1e-9)
    h = Hidden("stribeck", "load", p).scaled(3.0)
    assert (h.params["F"], h.params["F_s"], h.params["omega_s"]) == (6.0, 3.0, 1.0)
