"""The Table 1 work cycle, the committed delta cycles (no drift from the code), Table 3 comparison."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.defaults import DEFAULT_CATALOG, DEFAULT_CYCLE
from app.mechanics.delta import DeltaParameters
from app.mechanics.delta_cycle import TABLE1, PathChoices, delta_cycle, reference_cycle, table_point
from app.model.catalog import load_catalog
from app.model.cycle import cycle_columns, load_cycle
from app.studies.delta_table3 import TABLE3, table3_margins, with_table3_comparison

CYCLES = PROJECT_ROOT / "cycles"


@pytest.fixture(scope="module")
def committed():
    return {m: load_cycle(CYCLES / f"delta-payload-{m}kg.yaml") for m in (0, 2, 4)}


@pytest.fixture(scope="module")
def catalog():
    return load_catalog(DEFAULT_CATALOG)


def test_table1_points_map_lateral_along_vertical_to_y_x_z():
    np.testing.assert_array_equal(table_point((0.1, 1.2, -0.15)), [1.2, 0.1, -0.15])
    work = reference_cycle()
    assert work.period == pytest.approx(0.97 + 0.98 + 0.90 + 1.08)
    starts = np.cumsum([0.0] + [T for _, T, _, _ in TABLE1])
    p, pd, pdd = work.platform(starts)
    for k, (_, _, a, _) in enumerate(TABLE1 + TABLE1[:1]):
        np.testing.assert_allclose(p[k], table_point(a), atol=1e-12)   # closed loop, at rest
    np.testing.assert_allclose(pd, 0.0, atol=1e-12)
    np.testing.assert_allclose(pdd, 0.0, atol=1e-9)


def test_each_move_rises_vertically_crosses_level_and_comes_down_vertically():
    choices = PathChoices()
    work = reference_cycle(choices)
    t0 = 0.0
    for (_, T, a, b), path in zip(TABLE1, work.paths):
        t = np.linspace(t0, t0 + T, 2001)
        p, _, _ = work.platform(t)
        a, b = table_point(a), table_point(b)
        low = p[:, 2] < a[2] + choices.lift / 2              # the lower half of the lift
        near_a = low & (np.arange(len(t)) < len(t) // 2)
        assert np.count_nonzero(near_a) > 100
        np.testing.assert_allclose(p[near_a, :2] - a[:2], 0.0, atol=1e-12)   # straight up from a
        np.testing.assert_allclose(p[low & ~near_a, :2] - b[:2], 0.0, atol=1e-12)   # straight down to b
        top = p[:, 2] >= a[2] + choices.lift - 1e-12
        assert np.count_nonzero(top) > len(t) // 4           # a level crossing at the lift height
        assert np.max(p[:, 2]) == pytest.approx(a[2] + choices.lift, abs=1e-12)
        t0 += T


def test_acceleration_is_continuous_over_the_closed_loop():
    """Jumps of p̈ between samples shrink with the step (continuous), unlike a step in p̈."""
    work = reference_cycle()
    jumps = []
    for dt in (1e-4, 1e-5):
        t = np.arange(0.0, work.period, dt)
        pdd = work.platform(t)[2]
        jumps.append(np.max(np.abs(np.diff(pdd, axis=0))))
    assert jumps[1] < 0.2 * jumps[0]
    # and ṗ is the derivative of p, p̈ that of ṗ (chain rule through the time law)
    t = np.linspace(0.01, work.period - 0.01, 97)
    h = 1e-6
    p1, pd1, _ = work.platform(t + h)
    p0, pd0, _ = work.platform(t - h)
    _, pd, pdd = work.platform(t)
    np.testing.assert_allclose((p1 - p0) / (2 * h), pd, atol=1e-6)
    np.testing.assert_allclose((pd1 - pd0) / (2 * h), pdd, atol=1e-4)


def test_committed_4kg_cycle_is_what_the_code_makes(committed):
    """Regenerate the default cycle at its committed rate and compare every column and margin."""
    assert DEFAULT_CYCLE == CYCLES / "delta-payload-4kg.yaml"
    stored = committed[4]
    assert stored.source == "kaplane cycle delta --payload 4 --rate 1000 -o cycles/delta-payload-4kg.csv"
    fresh = with_table3_comparison(delta_cycle(4.0, rate=float(stored.meta["sample_rate"].split()[0])))
    old, new = cycle_columns(stored), cycle_columns(fresh)
    assert list(old) == list(new)
    for name in old:
        scale = max(float(np.max(np.abs(new[name]))), 1.0)
        np.testing.assert_allclose(old[name], new[name], rtol=0, atol=1e-9 * scale, err_msg=name)
    assert stored.meta["table3_comparison"] == fresh.meta["table3_comparison"]
    assert stored.meta["robot"] == fresh.meta["robot"]


def test_committed_payload_cycles_differ_by_dtau_dpayload(committed):
    """τ(4 kg) − τ(0 kg) = 4 ∂τ/∂m and τ(2 kg) halfway: the payload column is exact."""
    for axis in ("axis1", "axis2", "axis3"):
        a0, a2, a4 = (committed[m].axis(axis) for m in (0, 2, 4))
        d = a0.extras["dtau_dpayload"]
        np.testing.assert_allclose(a4.tau - a0.tau, 4.0 * d, atol=1e-9)
        np.testing.assert_allclose(a2.tau - a0.tau, 2.0 * d, atol=1e-9)
        np.testing.assert_array_equal(a4.omega, a0.omega)
        assert np.max(np.abs(a4.tau_static - a0.tau_static)) > 0.5   # the payload's weight


def margins_from_scratch(cycle, pds, gear, ideal: bool) -> dict[str, list[float]]:
    """τ_m = τ_l/(η i) + i (J_m + J_t) α (6) and its trapezoidal RMS, written out directly."""
    eta, j_t = (1.0, 0.0) if ideal else (gear.efficiency, gear.j_t)
    i = gear.ratio
    out: dict[str, list[float]] = {"M_v": [], "M_tau_rated": [], "M_tau_peak": []}
    for a in cycle.axes:
        tau_m = a.tau / (eta * i) + i * (pds.j_m + j_t) * a.alpha
        rms = math.sqrt(np.trapezoid(tau_m ** 2, cycle.t) / (cycle.t[-1] - cycle.t[0]))
        out["M_v"].append(pds.omega_max / (i * np.max(np.abs(a.omega))))
        out["M_tau_rated"].append(pds.tau_rated / rms)
        out["M_tau_peak"].append(pds.tau_max / np.max(np.abs(tau_m)))
    return out


def test_table3_margins_of_the_4kg_cycle(committed, catalog):
    """PDS 4, i_t = 9, paper mode: how the margins compare with Table 3 (see the manifest note).

    M_v: within 10 % on every axis (pulley radius and time law chosen for it). M_τ,rated:
    the central axis 1 is the lowest, as in the paper. M_τ,peak: higher than Table 3's on axes
    1 and 2 (the paper's peaks are sharper), and about equal over the axes (peaks in the
    vertical approach), so the paper's "axis 2 highest A_m,peak" does not hold here: axis 1 is.
    """
    cycle = committed[4]
    pds = catalog.pds_by_id("PDS4")
    gear = next(tr for tr in catalog.transmissions if tr.ratio == 9)
    ours = table3_margins(cycle, pds, gear)
    for k, label in enumerate(("ideal", "non_ideal")):
        scratch = margins_from_scratch(cycle, pds, gear, label == "ideal")
        for name in scratch:
            np.testing.assert_allclose(ours[label][name], scratch[name], rtol=1e-12)
            stored = cycle.meta["table3_comparison"]["margins"][label][name]
            np.testing.assert_allclose(stored["this_cycle"], scratch[name], atol=5e-4)
            assert stored["table3"] == list(TABLE3[name][k])
        mv, rated, peak = (np.array(ours[label][n]) for n in ("M_v", "M_tau_rated", "M_tau_peak"))
        assert np.all(np.abs(mv / np.array(TABLE3["M_v"][k]) - 1) < 0.10)
        assert np.argmin(rated) == 0                          # central axis: highest A_m,rms
        assert np.all(peak[:2] > np.array(TABLE3["M_tau_peak"][k][:2]))
        assert np.argmin(peak) == 0                           # axis 1, not the paper's axis 2
        assert np.argmin(mv) == 1                             # axis 2 fastest, as in Table 3
    # The non-ideal transmission lowers the torque margins by about η and the J_t term.
    assert all(n < i for n, i in zip(ours["non_ideal"]["M_tau_rated"], ours["ideal"]["M_tau_rated"]))


def feasible_ratios(cycle, pds, catalog) -> list[list[float]]:
    """Per axis, the catalogue ratios with every margin ≥ 1 (non-ideal, paper mode)."""
    out = []
    for gear in catalog.transmissions:
        m = margins_from_scratch(cycle, pds, gear, ideal=False)
        out.append([min(m["M_v"][j], m["M_tau_rated"][j], m["M_tau_peak"][j]) >= 1 for j in range(3)])
    return [[g.ratio for g, row in zip(catalog.transmissions, out) if row[j]] for j in range(3)]


def test_paper_qualitative_result_pds_1_and_2_cannot_serve_every_axis_3_and_4_can(committed, catalog):
    cycle = committed[4]
    serves = {p.id: all(feasible_ratios(cycle, p, catalog)) for p in catalog.pds}
    assert serves == {"PDS1": False, "PDS2": False, "PDS3": True, "PDS4": True, "PDS5": True}
    pds4 = feasible_ratios(cycle, catalog.pds_by_id("PDS4"), catalog)
    assert all({7.0, 9.0, 12.0} <= set(r) for r in pds4)      # the paper's Fig. 18 ratios


def test_pulley_radius_scales_speeds_and_torques_as_expected():
    """ω ∝ 1/R_p, α ∝ 1/R_p, τ ∝ R_p (the truck forces do not depend on R_p)."""
    a = delta_cycle(2.0, rate=200.0)
    b = delta_cycle(2.0, DeltaParameters(pulley_radius=0.05), rate=200.0)
    for x, y in zip(a.axes, b.axes):
        np.testing.assert_allclose(y.omega * 0.05, x.omega * 0.037, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(y.tau / 0.05, x.tau / 0.037, rtol=1e-10, atol=1e-10)
    assert b.meta["robot"]["pulley_radius"].startswith("0.05 m")


def test_k_a_plane_engine_agrees_with_the_time_domain_margins_on_the_delta_cycle(committed, catalog):
    """Paper §4.1: the K–A plane gives the margins of the time domain; and the engine finds the
    same PDSs able to serve every axis as the time-domain scan above."""
    from app.engine.study import serves_every_axis, size_study

    cycle = committed[4]
    sizing = size_study(cycle, catalog, "paper")
    pds = catalog.pds_by_id("PDS4")
    gear = next(tr for tr in catalog.transmissions if tr.ratio == 9)
    ours = table3_margins(cycle, pds, gear)
    p, g = [x.id for x in catalog.pds].index("PDS4"), [x.id for x in catalog.transmissions].index(gear.id)
    for label, ideal in (("ideal", True), ("non_ideal", False)):
        for j, axis in enumerate(sizing.axes):
            table = axis.table(ideal)
            for name, key in (("M_v", "m_v"), ("M_tau_rated", "m_tau_rated"), ("M_tau_peak", "m_tau_peak")):
                assert getattr(table, key)[p, g] == pytest.approx(ours[label][name][j], rel=1e-9)
    assert list(serves_every_axis(sizing)) == [False, False, True, True, True]


def test_mechanics_makes_cycles_and_knows_no_sizing():
    """No module of app/mechanics imports the engine: sizing a cycle is a study above both."""
    import re

    for path in (PROJECT_ROOT / "app" / "mechanics").glob("*.py"):
        assert not re.search(r"^\s*(from|import) app\.(engine|studies)\b", path.read_text(),
                             re.MULTILINE), path.name
