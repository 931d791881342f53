"""The S1 check (E3): the cycle's RMS motor torque against the S1 curve at its mean motor speed,
against a computation by hand of the trapezoid integrals, and its place in the pair table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.engine.details import needs_sample_checks, pair_details, s1_margin
from app.engine.study import size_study
from app.model.catalog import Catalog, Pds, Transmission
from app.model.cycle import build_cycle

RPM = 2 * math.pi / 60
DIRECT = Transmission("direct", "direct", ratio=1.0, j_t=0.0, efficiency=1.0)
#: An S1 curve of three points: 4 N·m at standstill, 3 N·m at 3000 rpm, 1 N·m at 6000 rpm.
S1 = ((0.0, 4.0), (3000 * RPM, 3.0), (6000 * RPM, 1.0))


def motor(**fields) -> Pds:
    base = dict(id="m", name="m", j_m=1e-4, omega_max=6000 * RPM, tau_rated=4.0, tau_max=12.0,
                torque_speed_continuous=S1)
    return Pds(**(base | fields))


def two_levels(w1: float, w2: float, tau1: float, tau2: float):
    """Speed w1 and load torque tau1 for the first half second, w2 and tau2 for the second,
    with a 1 ms ramp between; the last row repeats the first (periodic, 1 s)."""
    t = np.array([0.0, 0.5, 0.501, 0.999, 1.0])
    omega = np.array([w1, w1, w2, w2, w1])
    tau = np.array([tau1, tau1, tau2, tau2, tau1])
    alpha = np.zeros(5)  # the steps' own acceleration is left out: τ_m is the load torque
    return build_cycle("two levels", t, {"x.omega": omega, "x.alpha": alpha, "x.tau": tau})


def trapezoid_by_hand(t, f) -> float:
    return sum((f[k] + f[k + 1]) / 2 * (t[k + 1] - t[k]) for k in range(len(t) - 1))


def test_operating_point_and_margin_by_hand():
    w1, w2, tau1, tau2 = 1000 * RPM, 6000 * RPM, 3.5, 1.5
    cycle = two_levels(w1, w2, tau1, tau2)
    t, a = cycle.t, cycle.axis("x")
    mean_speed = trapezoid_by_hand(t, np.abs(a.omega)) / 1.0
    rms = math.sqrt(trapezoid_by_hand(t, a.tau ** 2) / 1.0)
    # the S1 curve between 3000 and 6000 rpm: 3 − 2 (n − 3000)/3000 N·m
    n = mean_speed / RPM
    assert 3000 < n < 6000
    available = 3.0 - 2.0 * (n - 3000) / 3000
    d = pair_details(a, t, cycle.weights, cycle.period, motor(), DIRECT, 0.0)
    assert d.operating_point == pytest.approx((mean_speed, rms), rel=1e-12)
    assert d.m_s1 == pytest.approx(available / rms, rel=1e-12)
    assert math.isnan(d.m_peak_curve)            # no peak curve in the catalogue
    assert d.m_envelope == d.m_s1                # the E3 margin is the smaller of the two
    assert d.warnings == ()


def test_mean_speed_beyond_the_curve_is_not_checked_and_says_so():
    short = motor(torque_speed_continuous=((0.0, 4.0), (3000 * RPM, 3.0)))
    cycle = two_levels(3500 * RPM, 3500 * RPM, 1.0, 1.0)
    d = pair_details(cycle.axis("x"), cycle.t, cycle.weights, cycle.period, short, DIRECT, 0.0)
    assert math.isnan(d.m_s1) and math.isnan(d.m_envelope)
    assert d.warnings == ("the cycle's mean motor speed (3,500 rpm) is outside the S1 curve of m "
                          "(0 to 3,000 rpm): the S1 check is not made, only the RMS check (3) "
                          "against the rated torque",)


def test_curve_ends_are_inside_and_no_torque_is_infinitely_far_from_the_curve():
    assert s1_margin((0.0, 2.0), S1) == 2.0
    assert s1_margin((6000 * RPM, 0.5), S1) == pytest.approx(2.0)
    assert s1_margin((100.0, 0.0), S1) == math.inf
    assert s1_margin((6000 * RPM * (1 + 1e-15), 0.5), S1) == pytest.approx(2.0)  # rounding
    assert math.isnan(s1_margin((6000 * RPM * (1 + 1e-9), 0.5), S1))


def test_peak_and_s1_curves_together_the_smaller_counts():
    peak = ((0.0, 12.0), (6000 * RPM, 6.0))
    cycle = two_levels(1000 * RPM, 4000 * RPM, 3.5, 1.5)
    d = pair_details(cycle.axis("x"), cycle.t, cycle.weights, cycle.period,
                     motor(torque_speed=peak), DIRECT, 0.0)
    # the peak curve at the 3.5 N·m samples (1000 rpm): 11 N·m; at 1.5 N·m (4000 rpm): 8 N·m
    assert d.m_peak_curve == pytest.approx(min(11.0 / 3.5, 8.0 / 1.5), rel=1e-9)
    assert d.m_envelope == min(d.m_peak_curve, d.m_s1)


def test_a_pds_with_only_an_s1_curve_gets_the_sample_checks():
    assert needs_sample_checks(motor())
    assert not needs_sample_checks(motor(torque_speed_continuous=None))


def test_the_pair_table_fails_a_pair_above_the_curve_that_passes_the_rms_check():
    """RMS 3.5 N·m at a mean 2000 rpm: below τ_rated = 4 N·m (the curve at standstill), so the
    RMS check (3) passes, but above the 3.33 N·m the S1 curve allows at 2000 rpm."""
    cycle = two_levels(2000 * RPM, 2000 * RPM, 3.5, 3.5)
    catalog = Catalog("s1", (motor(),), (DIRECT,))
    table = size_study(cycle, catalog).axis("x").real
    allowed = 4.0 - (2000 / 3000)
    assert table.m_tau_rated[0, 0] == pytest.approx(4.0 / 3.5, rel=1e-9)
    assert table.m_envelope[0, 0] == pytest.approx(allowed / 3.5, rel=1e-9)
    assert not table.feasible[0, 0] and table.limiting(0, 0) == "m_envelope"
    assert any("S1 curve at the mean speed" in r for r in table.reasons(0, 0))
