"""The diagnosis on traces it did not make (issue 9): the benchmark's independent generator
(benchmarks/realistic_traces.py, its own physics: load-side effects in τ_l through the power flow
of the total load torque) hides one effect at a time, and each case the diagnosis got wrong before
must come back right: the effect, where it acts, and one verdict the ladder agrees with.

Seeds and sizes here were not used to choose any threshold of the identification.
"""

from __future__ import annotations

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.diagnose.study import diagnose
from app.model.catalog import load_catalog
from benchmarks.diagnose_realistic import plan, run_case, setting
from benchmarks.realistic_traces import Hidden, Recording, bench_catalog, machines, record


@pytest.fixture(scope="module")
def bench():
    catalog = bench_catalog(load_catalog(PROJECT_ROOT / "catalogs" / "paper.yaml"),
                            load_catalog(PROJECT_ROOT / "catalogs" / "datasheets.yaml"))
    return catalog, machines(catalog, PROJECT_ROOT / "cycles")


def run(bench, machine: str, axis: str, hidden: list[Hidden], size: float, samples: int = 30000,
        seed: int = 9001, **recording):
    catalog, ms = bench
    m = ms[machine]
    rec = Recording(samples=samples, seed=seed, noise=2e-3, start=0.37, jitter=0.2, **recording)
    made = record(m, {axis: hidden}, rec, {axis: [size] * len(hidden)})
    d = diagnose(m.cycle, catalog, m.pds.id, m.transmission.id, made.trace)
    return d.axis(axis).result, made


def consistent(r) -> None:
    """One verdict: the ladder is the added effects then the selected ones, each selected one
    passed every acceptance rule in the round that selected it."""
    assert [s.label for s in r.ladder] == (["model"] + [f"+ {f.effect}" for f in r.added]
                                          + [f"+ {e}" for e in r.selected])
    by_id = {c.effect: c for c in r.candidates}
    assert all(by_id[e].accepted for e in r.selected)
    kept = {g.kept for g in r.ambiguous}
    assert not kept & {e for s in r.ladder for e in s.effects}


@pytest.mark.parametrize("machine, axis", [("belt", "x"), ("delta-4kg-eta_r", "axis2")])
def test_load_side_friction_comes_back_as_load_side_coulomb(bench, machine, axis):
    # friction on the guide: F/η at the motor while it drives, η_r F while the load drives back
    r, _ = run(bench, machine, axis, [Hidden("coulomb", "load", {"F": 1.0, "eps": 0.02})], 12.0)
    consistent(r)
    assert r.selected == ("coulomb",) and not r.ambiguous
    assert r.sides["coulomb"] == "load"
    assert not r.unexplained
    assert r.ladder[-1].rms <= 1.1 * r.noise


def test_load_inertia_error_is_inertia_at_the_load_not_ambiguous_with_kt(bench):
    r, _ = run(bench, "belt", "x", [Hidden("inertia", "load", {"dJ": 1e-3})], 10.0)
    consistent(r)
    assert r.selected == ("inertia",) and not r.ambiguous
    assert r.sides["inertia"] == "load"
    assert not r.unexplained


def test_a_clearly_better_candidate_is_selected_with_its_runner_up(bench):
    # a payload error on the delta robot: efficiency and kt explain much of it, payload all of it
    r, _ = run(bench, "delta-4kg-eta_r", "axis1", [Hidden("payload", "load", {"dm": 0.6})], 12.0,
               samples=60000)
    consistent(r)
    assert r.selected == ("payload",) and not r.ambiguous
    c = next(c for c in r.candidates if c.effect == "payload")
    assert c.runner_up is not None and c.runner_up.comparison.decisive
    assert c.runner_up.effect in ("efficiency", "kt", "static", "inertia")


def test_a_small_effect_and_a_big_one_are_credited_each_for_its_own(bench):
    # the ladder credits only what was selected; an effect that fails a rule is never marked +
    r, _ = run(bench, "lift", "lift", [Hidden("offset", "motor", {"tau_0": 0.2}),
                                      Hidden("delay", "motor", {"d": 0.002})], 8.0)
    consistent(r)
    assert set(r.selected) == {"offset", "delay"}


@pytest.mark.parametrize("seed", [9101, 9102, 9103])
def test_nothing_missing_at_the_noise_floor_with_dwells_and_coloured_noise(bench, seed):
    # no hidden effect, AR(1) noise, a trace 4x denser than the cycle rows: nothing is missing
    r, made = run(bench, "indexing-table", "table", [], 0.0, seed=seed, rho=0.6)
    consistent(r)
    assert r.nothing_missing and not r.selected and not r.unexplained and not r.ambiguous
    assert r.structure.mse_ratio == pytest.approx(1.0, abs=0.1)


def test_zero_model_torque_and_a_direct_joint_sensor(bench):
    # a compensated robot joint (ratio 1, η = 1): the trace is what the model misses; Coulomb,
    # viscous and an offset come back as exactly that, the side as 'either', and the error falls
    # to what a least-squares fit of those three terms reaches
    hidden = [Hidden("coulomb", "load", {"F": 0.3, "eps": 0.01}),
              Hidden("viscous", "load", {"b": 0.5}), Hidden("offset", "load", {"tau_0": 0.1})]
    catalog, ms = bench
    m = ms["joint"]
    rec = Recording(samples=30000, seed=9201, noise=0.01, start=1.3, jitter=0.3, rho=0.3)
    made = record(m, {"joint": hidden}, rec, {"joint": [10.0, 6.0, 4.0]})
    d = diagnose(m.cycle, catalog, m.pds.id, m.transmission.id, made.trace)
    r = d.axis("joint").result
    consistent(r)
    assert set(r.selected) == {"coulomb", "viscous", "offset"}
    assert all(r.sides[k] == "either" for k in r.selected)
    a = d.axis("joint")
    omega = np.interp(a.u % m.cycle.period, m.cycle.t, m.cycle.axis("joint").omega)
    eps = next(c for c in r.candidates if c.effect == "coulomb").params["omega_e"].value
    x = np.column_stack((np.tanh(omega / eps), omega, np.ones_like(omega)))
    best = a.measured - x @ np.linalg.lstsq(x, a.measured, rcond=None)[0]
    assert r.ladder[-1].rms <= 1.01 * float(np.sqrt(np.mean(best ** 2)))


def test_one_verdict_over_the_benchmark_smoke_cases():
    # the benchmark's own small plan: on every axis the ladder is the added and the selected
    # effects, each selected one passed every rule, an ambiguous group's kept effect is not in it
    from benchmarks.diagnose_realistic import smoke

    for case, scores, d in smoke():
        for a in d.axes:
            consistent(a.result)


def test_no_false_alarm_on_controls_it_did_not_make(bench):
    # no hidden effect, over machines, noise colours, jitter, dropped samples and a period
    # error: nothing selected, nothing ambiguous, no structure called unexplained (the benchmark
    # holds the ≥ 100-trace rate; this is its fast part, run on every change)
    catalog, ms = bench
    rng = np.random.default_rng(9300)
    alarms = []
    names = ["belt", "ball-screw", "indexing-table", "lift", "joint", "delta-2kg"]
    for k in range(36):
        name = names[k % len(names)]
        m = ms[name]
        periods = float(rng.uniform(3.0, 5.0))
        rec = Recording(rate=1000.0, samples=int(periods * m.cycle.period * 1000), seed=9300 + k,
                        noise=float(rng.uniform(1e-3, 5e-3)), rho=float(rng.choice([0, 0.5, 0.9])),
                        start=float(rng.uniform(0, 2)), jitter=float(rng.uniform(0, 0.3)),
                        dropped=float(rng.choice([0, 0.01])),
                        period_error=float(rng.uniform(-1e-4, 1e-4)))
        made = record(m, {}, rec)
        d = diagnose(m.cycle, catalog, m.pds.id, m.transmission.id, made.trace)
        for a in d.axes:
            r = a.result
            consistent(r)
            if r.selected or r.ambiguous or r.unexplained:
                alarms.append((name, a.axis, r.selected, r.unexplained))
    assert not alarms, alarms


def test_friction_with_a_sharp_reversal_hiding_an_offset(bench):
    # a compensated joint: Coulomb friction whose mean over the cycle cancels an offset, until
    # the friction is in; its reversal much sharper than the first smoothing chosen alone
    r, _ = run(bench, "joint", "joint", [Hidden("coulomb", "motor", {"F": 1.0, "eps": 0.026}),
                                         Hidden("viscous", "load", {"b": 1.0}),
                                         Hidden("offset", "load", {"tau_0": -1.0})], 8.0)
    consistent(r)
    assert set(r.selected) == {"coulomb", "viscous", "offset"} and not r.ambiguous
    assert not r.unexplained
    assert r.ladder[-1].rms <= 1.05 * r.noise


def test_cogging_crossed_only_twice_in_the_travel_is_found_at_its_order(bench):
    r, _ = run(bench, "joint", "joint",
               [Hidden("cogging", "motor", {"A": 1.0, "order": 12.0, "phase": 2.4})], 7.0)
    consistent(r)
    assert r.selected == ("cogging",) and not r.unexplained
    fitted = next(c for c in r.candidates if c.effect == "cogging")
    assert fitted.params["order"].value == 12


def test_a_stribeck_curve_through_a_slow_reversal_is_coulomb_and_stribeck(bench):
    # the breakaway excess rides on the same atan pre-sliding transition as the Coulomb level
    r, _ = run(bench, "belt", "x", [Hidden("stribeck", "load", {"F_s": 1.0, "F": 1.2,
                                                                 "omega_s": 19.5, "eps": 1.3,
                                                                 "atan": 1.0})], 10.0)
    consistent(r)
    assert set(r.selected) == {"coulomb", "stribeck"} and not r.ambiguous
    assert not r.unexplained
    coulomb = next(c for c in r.candidates if c.effect == "coulomb")
    assert coulomb.params["shape"].value == 1


def test_inertia_and_kt_on_an_all_inertia_load_are_equivalent_not_undecided(bench):
    # an indexing table's load is its inertia: a torque-constant error differs from an inertia
    # error by far less than the acceptance standard names, whatever the folds say
    r, _ = run(bench, "indexing-table", "table", [Hidden("inertia", "load", {"dJ": 1.0})], 4.0)
    consistent(r)
    assert not r.selected and len(r.ambiguous) == 1 and not r.unexplained
    group = r.ambiguous[0]
    assert {"inertia", "kt"} <= set(group.effects) and group.equivalent
    assert "same model on this trace" in group.evidence



def test_a_tanh_reversal_is_not_atan_plus_a_stribeck_excess():
    # benchmark case 198: an atan reversal plus a small Stribeck bump imitated the tanh one;
    # re-tested last, with the Coulomb shape chosen again without it, the excess is not needed
    catalog, ms = setting()
    scores, d = run_case(plan(240, 2026, ms)[198], ms, catalog)
    assert [s.category for s in scores] == ["exact"]
    r = d.axis("joint").result
    consistent(r)
    coulomb = next(c for c in r.candidates if c.effect == "coulomb")
    assert coulomb.params["shape"].value == 0
