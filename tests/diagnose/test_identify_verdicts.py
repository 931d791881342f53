"""The verdicts beyond single effects: controls (nothing missing), an ambiguous pair, an effect
outside the library (backlash), and the delta robot of the paper.

Thresholds were chosen on seeds 0-49; the controls here use seeds 1000-1029.
"""

from __future__ import annotations

import numpy as np
import pytest
from diagnose_cases import conveyor_cycle, run

from app import PROJECT_ROOT
from app.diagnose.study import diagnose, pair_of
from app.diagnose.synth import Hidden, SynthSettings, synthesize
from app.model.cycle import load_cycle

RATES = (1000.0, 2000.0, 4000.0, 8000.0)


def control_settings(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    return dict(periods=int(rng.integers(3, 6)), rate=float(RATES[seed % 4]) / 2,
                noise=float(rng.uniform(0.002, 0.01)), quantum=float(rng.choice([0.0, 1e-4, 1e-3])),
                offset=float(rng.uniform(0.0, 1.0)), seed=seed)


def test_controls_say_nothing_is_missing(arm, catalog):
    seeds = range(1000, 1030)
    alarms = []
    for seed in seeds:
        r = run(arm, catalog, **control_settings(seed)).axes[0].result
        if r.selected or r.unexplained or r.ambiguous or not r.nothing_missing:
            alarms.append(seed)
    assert len(alarms) / len(seeds) < 0.05, alarms


def test_noise_level_is_estimated_from_the_trace(arm, catalog):
    for seed, noise in ((1100, 0.002), (1101, 0.01)):
        r = run(arm, catalog, seed=seed, noise=noise, rate=2000, periods=4).axes[0].result
        sigma = noise * catalog.pds_by_id("PDS4").tau_rated
        assert r.noise == pytest.approx(sigma, rel=0.03)


def test_collinear_effects_come_back_ambiguous_with_the_motion_that_separates_them(catalog):
    # On a conveyor that never stops against a constant load, Coulomb friction, a static offset
    # and an efficiency loss are the same regressor: the diagnosis must not pick one.
    cycle = conveyor_cycle()
    r = run(cycle, catalog, [Hidden("coulomb", {"F_c": 0.03})], seed=1200, rate=2000,
            periods=4).axes[0].result
    assert not r.selected
    groups = [a for a in r.ambiguous if "coulomb" in a.effects]
    assert len(groups) == 1
    assert {"coulomb", "offset"} <= set(groups[0].effects)
    assert "both directions" in groups[0].separating_motion
    assert not r.unexplained and not r.nothing_missing


def test_backlash_is_left_as_unexplained_structure_at_the_reversals(arm, catalog):
    r = run(arm, catalog, [Hidden("backlash", {"gap": 0.05})], seed=1300, rate=2000,
            periods=4).axes[0].result
    assert r.unexplained and not r.nothing_missing
    assert "reversals of speed" in r.where


@pytest.fixture(scope="module")
def delta():
    return load_cycle(PROJECT_ROOT / "cycles" / "delta-payload-4kg.yaml")


def delta_run(delta, catalog, hidden, added=(), seed=0):
    pds, tr = pair_of(catalog, "PDS4", "G9")
    trace = synthesize(delta, pds, tr, hidden, SynthSettings(periods=3, rate=1000.0, seed=seed,
                                                             quantum=1e-3, offset=0.7))
    return diagnose(delta, catalog, "PDS4", "G9", trace, added)


def test_delta_robot_coulomb_friction_found_on_every_axis(delta, catalog):
    d = delta_run(delta, catalog, [Hidden("coulomb", {"F_c": 0.04})], seed=1400)
    assert d.alignment.period == pytest.approx(delta.period, rel=1e-6)
    for a in d.axes:
        r = a.result
        assert r.selected == ("coulomb",), a.axis
        got = r.candidates[0].params["F_c"]
        assert abs(got.value - 0.04) <= min(got.uncertainty, 0.004)
        assert r.ladder[-1].rms <= 1.02 * r.noise


def test_delta_robot_payload_error_through_its_sensitivity_column(delta, catalog):
    # 0.3 kg more than the model's 4 kg: ranked first and recovered; on this robot the payload
    # carries most of the torque, so it may look like an efficiency error too (named if so).
    d = delta_run(delta, catalog, [Hidden("payload", {"dm": 0.3})], seed=1401)
    for a in d.axes:
        r = a.result
        top = r.candidates[0]
        assert top.effect == "payload"
        assert abs(top.params["dm"].value - 0.3) <= top.params["dm"].uncertainty
        assert r.selected == ("payload",) or any("payload" in g.effects for g in r.ambiguous)
    after = delta_run(delta, catalog, [Hidden("payload", {"dm": 0.3})], ["payload"], seed=1401)
    assert all(a.result.nothing_missing for a in after.axes)


def test_delta_robot_control(delta, catalog):
    d = delta_run(delta, catalog, [], seed=1402)
    assert all(a.result.nothing_missing and not a.result.selected for a in d.axes)


def test_refined_nonlinear_parameters_stay_in_their_admissible_range(delta, catalog, monkeypatch):
    # scans on a subset, then Gauss-Newton on every sample: a smoothing speed pushed past the
    # range searched would turn Coulomb friction into something else
    from app.diagnose import fitting
    from app.diagnose.effects import SMOOTHING_SPAN

    monkeypatch.setattr(fitting, "SCAN_SAMPLES", 3000)
    _, tr = pair_of(catalog, "PDS4", "G9")
    d = delta_run(delta, catalog, [Hidden("coulomb", {"F_c": 0.03})], seed=1403)
    for a in d.axes:
        r = a.result
        assert r.selected == ("coulomb",) and not r.ambiguous, a.axis
        omega_m_peak = tr.ratio * float(np.max(np.abs(delta.axis(a.axis).omega)))
        c = r.candidates[0]
        k = 1.0 if c.placement.fitted == "motor" else tr.ratio
        omega_e = c.params["omega_e"].value * k
        assert SMOOTHING_SPAN[0] * omega_m_peak * (1 - 1e-9) <= omega_e \
            <= SMOOTHING_SPAN[1] * omega_m_peak * (1 + 1e-9), a.axis
