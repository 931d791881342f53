"""The effect library: texts and parameters of every effect, and each regressor against an
independent route (a hand formula, or the engine run on a changed cycle or catalogue entry)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from diagnose_cases import PDS_ID, TR_ID
from scipy.integrate import cumulative_trapezoid
from scipy.signal import lsim

from app.diagnose.effects import EFFECT_NAMES, EFFECTS, CycleSignals, effect
from app.diagnose.study import pair_of
from app.engine.timedomain import pair_trace
from app.model.cycle import build_cycle
from app.model.measurement import PeriodicGrid


@pytest.fixture(scope="module")
def pair(catalog):
    return pair_of(catalog, PDS_ID, TR_ID)


@pytest.fixture(scope="module")
def signals(arm, pair):
    grid = PeriodicGrid.of(arm.t, arm.period)
    source = CycleSignals(arm.axes[0], grid, *pair)
    return source, source.at(grid.x, grid.x)


def test_every_effect_documents_itself():
    assert list(EFFECTS) == ["coulomb", "viscous", "stribeck", "inertia", "offset", "payload",
                             "static", "efficiency", "cogging", "delay", "kt", "compliance"]
    for name in EFFECT_NAMES:
        e = effect(name)
        assert e.meaning.endswith(".") and e.signature.endswith(".") and e.follows
        for p in e.params:
            assert p.unit and p.meaning and p.admissible
        assert set(e.nonlinear) <= {p.name for p in e.params}
    assert effect("coulomb@load").side == "load" and effect("coulomb").side == "motor"
    assert effect("coulomb@motor").params[0].meaning.endswith("motor shaft")
    for bad in ("backlash", "payload@motor", "coulomb@rail"):
        with pytest.raises(KeyError, match="known: coulomb"):
            effect(bad)


def test_friction_and_inertia_regressors_are_their_formulas(signals):
    source, sig = signals
    w = source.omega_m
    eps = 0.01 * np.max(np.abs(w))
    np.testing.assert_allclose(effect("coulomb@motor").contribution(sig, {"F_c": 0.2,
                                                                         "omega_e": 3.0}),
                               0.2 * np.tanh(w / 3.0), rtol=1e-12)
    np.testing.assert_allclose(effect("viscous@motor").contribution(sig, {"b": 3e-4}), 3e-4 * w,
                               rtol=1e-12)
    np.testing.assert_allclose(
        effect("stribeck@motor").contribution(sig, {"F_s": 0.1, "omega_s": 30}),
        0.1 * np.tanh(w / eps) * np.exp(-(w / 30) ** 2), rtol=1e-12)
    np.testing.assert_allclose(effect("inertia@motor").contribution(sig, {"dJ": 2e-5}),
                               2e-5 * source.alpha_m, rtol=1e-12)
    np.testing.assert_allclose(effect("offset@motor").contribution(sig, {"tau_0": 0.01}),
                               np.full(w.size, 0.01), rtol=1e-12)
    np.testing.assert_allclose(effect("kt").contribution(sig, {"kt_error": 0.1}),
                               0.1 * source.tau_m, rtol=1e-12)


@pytest.mark.parametrize("name, values, load_torque", [
    ("coulomb@load", {"F_c": 2.0, "omega_e": 0.05}, lambda w, a: 2.0 * np.tanh(w / 0.05)),
    ("viscous@load", {"b": 0.4}, lambda w, a: 0.4 * w),
    ("inertia@load", {"dJ": 3e-3}, lambda w, a: 3e-3 * a),
    ("offset@load", {"tau_0": 0.5}, lambda w, a: np.full(w.size, 0.5))])
def test_load_side_effects_equal_the_engine_with_that_load_torque(arm, pair, name, values,
                                                                  load_torque):
    # a torque at the load shaft is load torque: the engine run on τ_l + Δτ_l gives the motor
    # torque, through the ratio and the power-flow efficiency (1/η motoring, η_r braking)
    pds, tr = pair
    axis = arm.axes[0]
    extra = load_torque(axis.omega, axis.alpha)
    changed = replace(axis, tau=axis.tau + extra)
    grid = PeriodicGrid.of(arm.t, arm.period)
    sig = CycleSignals(axis, grid, pds, tr).at(grid.x, grid.x)
    got = effect(name).contribution(sig, values)
    want = (pair_trace(changed, pds, tr).tau_m - pair_trace(axis, pds, tr).tau_m)[: grid.x.size]
    same = (np.sign(changed.tau * changed.omega) == np.sign(axis.tau * axis.omega))[: grid.x.size]
    assert same.mean() > 0.8
    np.testing.assert_allclose(got[same], want[same], atol=1e-12)
    assert np.ptp(sig.factor) > 0  # the arm brakes: the two sides differ on it


def test_efficiency_regressor_equals_the_engine_with_another_efficiency(arm, pair, signals):
    _, sig = signals
    pds, tr = pair
    before = pair_trace(arm.axes[0], pds, tr).tau_m
    for eta_f, eta_r in ((0.8, 0.8), (0.85, 0.95)):
        changed = replace(tr, efficiency=eta_f, efficiency_reverse=eta_r)
        after = pair_trace(arm.axes[0], pds, changed).tau_m
        got = effect("efficiency").contribution(sig, {"eta_f": eta_f, "eta_r": eta_r})
        np.testing.assert_allclose(got, after - before, atol=1e-12)


def test_payload_and_static_regressors_equal_the_engine_on_a_changed_load(pair):
    pds, tr = pair
    t = np.linspace(0, 1, 400, endpoint=False)
    omega = 5 * np.sin(2 * np.pi * t)
    alpha = 10 * np.pi * np.cos(2 * np.pi * t)
    sens = 0.3 + 0.1 * np.cos(2 * np.pi * t)
    static = 0.8 * np.sin(4 * np.pi * t)
    cols = {"x.omega": omega, "x.alpha": alpha, "x.tau": 0.02 * alpha + static,
            "x.tau_static": static, "x.dtau_dpayload": sens}
    cycle = build_cycle("c", t, cols, period=1.0)
    heavier = build_cycle("c", t, dict(cols, **{"x.tau": cols["x.tau"] + 0.5 * sens}), period=1.0)
    scaled = build_cycle("c", t, dict(cols, **{"x.tau": cols["x.tau"] + 0.1 * static}), period=1.0)
    grid = PeriodicGrid.of(t, 1.0)
    sig = CycleSignals(cycle.axes[0], grid, pds, tr).at(grid.x, grid.x)
    base = pair_trace(cycle.axes[0], pds, tr).tau_m
    # exact while the extra torque does not flip the power flow anywhere
    flow = lambda c: np.sign(c.axes[0].tau * c.axes[0].omega)  # noqa: E731
    same = (flow(heavier) == flow(cycle)) & (flow(scaled) == flow(cycle))
    # where ω is zero to the last digit (sin 2πt at t = 1/2), the engine's flow is a coin toss of
    # rounding; the diagnosis takes such a row as at rest (motoring)
    power = np.abs(cycle.axes[0].tau * cycle.axes[0].omega)
    same &= power > 1e-9 * power.max()
    heavier_tau = pair_trace(heavier.axes[0], pds, tr).tau_m
    np.testing.assert_allclose(effect("payload").contribution(sig, {"dm": 0.5})[same],
                               (heavier_tau - base)[same], atol=1e-12)
    np.testing.assert_allclose(
        effect("static").contribution(sig, {"static_scale": 0.1})[same],
        (pair_trace(scaled.axes[0], pds, tr).tau_m - base)[same], atol=1e-12)
    assert same.mean() > 0.9


def test_cogging_follows_the_motor_angle(signals):
    source, sig = signals
    theta = cumulative_trapezoid(source.omega_m, source.grid.x, initial=0.0)
    got = effect("cogging").contribution(sig, {"amplitude": 0.02, "order": 7, "phase": 0.3})
    np.testing.assert_allclose(got, 0.02 * np.sin(7 * theta + 0.3), atol=1e-9)


def test_compliance_is_the_periodic_response_of_a_resonance(pair):
    # α_m = sin(2π t / T) on a 1 s cycle: the steady state of ω²/(s² + 2ζωs + ω²) minus the
    # input, simulated over many periods with scipy, must equal the FFT-based regressor.
    pds, tr = pair
    t = np.linspace(0, 1, 1000, endpoint=False)
    alpha_l = np.sin(2 * np.pi * t) + 0.5 * np.sin(6 * np.pi * t)
    omega_l = -np.cos(2 * np.pi * t) / (2 * np.pi) - 0.5 * np.cos(6 * np.pi * t) / (6 * np.pi)
    cycle = build_cycle("c", t, {"x.omega": omega_l, "x.alpha": alpha_l, "x.tau": 0 * t},
                        period=1.0)
    grid = PeriodicGrid.of(t, 1.0)
    source = CycleSignals(cycle.axes[0], grid, pds, tr)
    f, zeta = 7.0, 0.1
    wr = 2 * np.pi * f
    many = np.arange(20000) / 1000
    alpha_m = tr.ratio * np.interp(np.mod(many, 1.0), t, alpha_l, period=1.0)
    _, y, _ = lsim(([wr ** 2], [1, 2 * zeta * wr, wr ** 2]), alpha_m, many)
    expected = (y - alpha_m)[-1000:]
    got = effect("compliance").contribution(source.at(t, t), {"J_r": 1.0, "f_r": f, "zeta": zeta})
    np.testing.assert_allclose(got, expected, atol=2e-3 * np.max(np.abs(expected)))


def test_every_linear_effect_round_trips_its_parameters(signals):
    """coefficients → report gives the user's parameters back (what `identify` reports)."""
    _, sig = signals
    cases = {"coulomb@motor": {"F_c": 0.1, "omega_e": 2.0}, "coulomb@load": {"F_c": 1.0,
                                                                          "omega_e": 0.2},
             "viscous@load": {"b": 1e-2}, "stribeck@motor": {"F_s": 0.1, "omega_s": 9},
             "inertia@load": {"dJ": -3e-4}, "offset@motor": {"tau_0": 0.01},
             "offset@load": {"tau_0": 0.2},
             "efficiency": {"eta_f": 0.8, "eta_r": 0.7}, "kt": {"kt_error": 0.03},
             "cogging": {"amplitude": 0.01, "order": 5, "phase": -1.0},
             "compliance": {"J_r": 1e-5, "f_r": 30, "zeta": 0.05}}
    for eid, values in cases.items():
        e = effect(eid)
        nl, q = e.coefficients(sig, values)
        back = e.report(sig, q, np.zeros((q.size, q.size)), nl, {})
        for name, value in values.items():
            assert back[name][0] == pytest.approx(value, rel=1e-12), (eid, name)
        if eid.endswith("@load"):  # the same at the motor, as it sees it while driving
            main = e.params[0].name
            assert back[f"{main}_at_motor"][0] == pytest.approx(
                values[main] / (sig.source.ratio ** e.ratio_power * sig.source.eta), rel=1e-12)
