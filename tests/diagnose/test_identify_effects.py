"""Every effect of the library hidden alone, then in pairs, in synthetic traces at realistic
noise (0.2-1 % of the rated torque), quantisation, a trigger offset of a few ms and 1-8 kHz.

Thresholds of `identify` were chosen on seeds 0-29 of the arm cycle; these tests use seeds
from 100 on, which the thresholds have not seen.
"""

from __future__ import annotations

import numpy as np
import pytest
from diagnose_cases import arm_cycle, run

from app.diagnose.synth import Hidden

#: effect, its hidden parameters, the main parameter (recovered within 10 %), sampling settings.
CASES = [
    ("coulomb@motor", {"F_c": 0.03, "omega_e": 2.0}, "F_c",
     dict(rate=1000, noise=0.005, quantum=1e-3, offset=0.004)),
    ("coulomb@load", {"F_c": 0.3, "omega_e": 0.3}, "F_c",
     dict(rate=1000, noise=0.005, quantum=1e-3, offset=0.004)),
    ("viscous@motor", {"b": 1e-4}, "b", dict(rate=2000, noise=0.002, quantum=1e-4, offset=0.002)),
    ("inertia@motor", {"dJ": 1e-5}, "dJ", dict(rate=1000, noise=0.01, quantum=1e-3, offset=0.005)),
    ("inertia@load", {"dJ": 1e-3}, "dJ", dict(rate=1000, noise=0.005, quantum=1e-3, offset=0.005)),
    ("offset@motor", {"tau_0": 0.02}, "tau_0", dict(rate=2000, noise=0.005)),
    ("static", {"static_scale": 0.1}, "static_scale", dict(rate=2000, noise=0.005)),
    ("efficiency", {"eta": 0.8}, "eta_f", dict(rate=1000, noise=0.005, quantum=1e-3)),
    ("cogging", {"amplitude": 0.01, "order": 6, "phase": 0.5}, "amplitude",
     dict(rate=4000, noise=0.005, quantum=1e-3, offset=0.001)),
    ("delay", {"d": 0.002}, "d", dict(rate=8000, noise=0.005, quantum=1e-3, periods=3)),
    ("compliance", {"J_r": 5e-5, "f_r": 40.0, "zeta": 0.05}, "f_r", dict(rate=2000, noise=0.005)),
    ("kt", {"kt_error": 0.05}, "kt_error", dict(rate=1000, noise=0.005, quantum=1e-3)),
]


@pytest.fixture(scope="module")
def arm_light():
    return arm_cycle(inertia=0.002, weight=0.3)


@pytest.mark.parametrize("name, params, main, settings", CASES, ids=[c[0] for c in CASES])
def test_hidden_effect_is_found_recovered_and_explains_the_error(arm, catalog, name, params,
                                                                 main, settings):
    seed = 100 + [c[0] for c in CASES].index(name)
    settings = {"periods": 4, **settings}
    effect_id, _, side = name.partition("@")
    d = run(arm, catalog, [Hidden(name, params)], seed=seed, **settings)
    r = d.axes[0].result
    assert r.candidates[0].effect == effect_id
    first = r.candidates[0]
    if side:  # the arm brakes: the trace tells where the effect acts
        assert first.placement.side == side, first.placement
    truth = dict(params)
    if effect_id == "efficiency":
        truth = {"eta_f": params["eta"], "eta_r": params["eta"], "asymmetry": 0.0}
    for param, value in truth.items():
        got = first.params[param]
        assert abs(got.value - value) <= got.uncertainty, (param, got, value)
    assert abs(first.params[main].value - truth[main]) <= 0.1 * abs(truth[main])
    if effect_id == "kt":
        # τ_model is the engine's load share plus the rotor's inertia torque, so a torque-constant
        # error is exactly an efficiency plus an inertia error: the trace cannot tell them apart.
        assert any("kt" in a.effects for a in r.ambiguous) and not r.selected
    else:
        assert r.selected == (effect_id,)
    assert not r.unexplained and not r.nothing_missing
    after = run(arm, catalog, [Hidden(name, params)], added=[effect_id], seed=seed,
                **settings).axes[0].result
    assert after.nothing_missing and not after.selected
    assert after.ladder[-1].rms <= 1.02 * after.noise
    assert after.ladder[0].rms > 1.2 * after.noise


PAIRS = [
    (Hidden("coulomb@motor", {"F_c": 0.02, "omega_e": 2.0}),
     Hidden("inertia@motor", {"dJ": 8e-6})),
    (Hidden("viscous@motor", {"b": 8e-5}), Hidden("cogging", {"amplitude": 0.008, "order": 9})),
    (Hidden("offset@motor", {"tau_0": 0.015}), Hidden("delay", {"d": 0.003})),
    (Hidden("coulomb@motor", {"F_c": 0.02, "omega_e": 2.0}),
     Hidden("stribeck@motor", {"F_s": 0.03, "omega_s": 20.0})),
]


def kind(h: Hidden) -> str:
    return h.effect.partition("@")[0]


@pytest.mark.parametrize("pair", PAIRS, ids=["+".join(h.effect for h in p) for p in PAIRS])
def test_pairs_of_effects_are_both_found(arm, catalog, pair):
    d = run(arm, catalog, list(pair), seed=200 + PAIRS.index(pair), rate=2000, noise=0.005,
            quantum=1e-3, offset=0.003, periods=4)
    r = d.axes[0].result
    assert set(r.selected) == {kind(h) for h in pair}
    assert {c.effect for c in r.candidates[:2]} == {kind(h) for h in pair}
    assert not r.unexplained
    assert r.ladder[-1].rms <= 1.02 * r.noise
    # each rung of the ladder lowers the error
    rms = [s.rms for s in r.ladder]
    assert all(b < a for a, b in zip(rms, rms[1:]))
    for h in pair:  # the arm brakes: where each acts is decided, and right
        side = h.effect.partition("@")[2]
        assert r.sides[kind(h)] == (side or "motor"), (h, r.sides)
    params = {}
    added = [f"{k}@{r.sides[k]}" if r.sides[k] in ("load", "motor") else k for k in r.selected]
    after = run(arm, catalog, list(pair), added=added, seed=200 + PAIRS.index(pair),
                rate=2000, noise=0.005, quantum=1e-3, offset=0.003, periods=4).axes[0].result
    for fitted in after.added:
        params[fitted.effect] = fitted.params
    for h in pair:
        for name, value in h.params.items():
            got = params[kind(h)][name]
            assert abs(got.value - value) <= max(got.uncertainty, 0.1 * abs(value)), (name, got)
    assert after.nothing_missing


def test_error_figures_from_their_definitions(arm, catalog):
    d = run(arm, catalog, [Hidden("coulomb@motor", {"F_c": 0.03, "omega_e": 2.0})], seed=300,
            rate=1000, periods=3)
    a = d.axes[0]
    res = a.measured - a.model
    assert a.model_figures.rms == pytest.approx(np.sqrt(np.mean(res ** 2)), rel=1e-12)
    assert a.model_figures.peak == pytest.approx(np.max(np.abs(res)), rel=1e-12)
    assert a.model_figures.nrms == pytest.approx(a.model_figures.rms
                                                 / np.sqrt(np.mean(a.measured ** 2)), rel=1e-12)
    sst = np.sum((a.measured - a.measured.mean()) ** 2)
    assert a.model_figures.r2 == pytest.approx(1 - np.sum(res ** 2) / sst, rel=1e-12)
    assert sum(p.error_share for p in a.phases) == pytest.approx(1.0, rel=1e-12)
    assert sum(p.time_share for p in a.phases) == pytest.approx(1.0, rel=1e-12)
    # Coulomb friction is largest in share where the model's own torque is small: constant speed
    # and reversals, never at rest; the residual follows sign(ω) in every moving phase.
    rows = {p.phase: p for p in a.phases}
    assert rows["dwell"].rms < 2 * a.result.noise
    assert rows["constant speed"].with_speed_sign > 0.9
    assert a.result.ladder[0].rms == pytest.approx(a.model_figures.rms, rel=1e-9)


@pytest.mark.parametrize("name", ["coulomb@motor", "compliance"])
def test_scans_on_a_random_subset_of_a_long_trace_find_the_same(arm, catalog, monkeypatch, name):
    from app.diagnose import fitting

    _, params, _, settings = next(c for c in CASES if c[0] == name)
    monkeypatch.setattr(fitting, "SCAN_SAMPLES", 3000)
    r = run(arm, catalog, [Hidden(name, params)], seed=150, periods=4, **settings).axes[0].result
    assert r.selected == (name.partition("@")[0],)
    for name, value in params.items():
        got = r.candidates[0].params[name]
        assert abs(got.value - value) <= got.uncertainty, (name, got, value)


def test_efficiency_asymmetry_between_motoring_and_braking(arm, catalog):
    r = run(arm, catalog, [Hidden("efficiency", {"eta_f": 0.85, "eta_r": 0.7})], seed=160,
            rate=2000, periods=4, quantum=1e-3).axes[0].result
    assert r.selected == ("efficiency",)
    p = r.candidates[0].params
    for name, value in (("eta_f", 0.85), ("eta_r", 0.7), ("asymmetry", 0.15)):
        assert abs(p[name].value - value) <= p[name].uncertainty, name
    assert p["asymmetry"].value > 3 * p["asymmetry"].uncertainty  # clearly not a single η
