"""catalogs/curves.yaml: the figures as the datasheets print them, and the thermal check (E8)
against the printed thermal time constant, by hand.

No entry prints the speed where its peak torque starts to fall, so there is no E3 test against a
datasheet here: the catalogue's comment lists what was searched for and not found."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.engine.details import THERMAL_FRACTION, pair_details
from app.engine.study import size_study
from app.model.catalog import load_catalog
from app.model.cycle import build_cycle

CURVES = PROJECT_ROOT / "catalogs" / "curves.yaml"
RPM = 2 * math.pi / 60
#: Siemens 1FT7044-AK7, Table 4-8 of the 1FT7 configuration manual 01/2009, as printed.
M0_100K, M_RATED, N_RATED, T_TH = 5.0, 2.0, 6000.0, 35.0   # N*m, N*m, rpm, min


def test_every_entry_prints_a_curve_and_a_thermal_time_constant_with_its_source():
    catalog = load_catalog(CURVES)
    for pds in catalog.pds:
        assert pds.thermal_time_constant is not None
        assert pds.torque_speed is not None or pds.torque_speed_continuous is not None
        assert "http" in pds.source
    assert all(t.ratio == 1 and t.j_t == 0 and t.efficiency == 1 for t in catalog.transmissions)


def test_siemens_1ft7044_figures_are_the_printed_ones():
    motor = load_catalog(CURVES).pds_by_id("1FT7044-AK7")
    assert motor.j_m == pytest.approx(5.43e-4) and motor.omega_max == pytest.approx(9000 * RPM)
    assert motor.thermal_time_constant == pytest.approx(T_TH * 60)
    (n0, m0), (n_r, m_r) = motor.torque_speed_continuous
    assert (n0, m0) == (0.0, M0_100K) and n_r == pytest.approx(N_RATED * RPM) and m_r == M_RATED
    # the rated torque is the S1 curve at the rated speed: two figures of the table agree
    assert motor.tau_rated == m_r
    assert motor.torque_speed is None and motor.peak_time_limit is None   # not printed


def hour_with_a_burst(burst: float, high: float, low: float, period: float = 3600.0):
    """One axis at 10 rad/s, no acceleration, τ_l = `high` N*m for the first `burst` s of each
    period and `low` after it (steps 1 ms wide)."""
    t = np.array([0.0, burst, burst + 1e-3, period - 1e-3, period])
    columns = {"x.omega": np.full(5, 10.0), "x.alpha": np.zeros(5),
               "x.tau": np.array([high, high, low, low, high])}
    return build_cycle("burst", t, columns)


def test_thermal_window_is_the_printed_time_constant():
    """A 10 min burst of 4 N*m in an hour at 1 N*m through a direct coupling: the cycle RMS
    passes the rated 2 N*m, but the worst 35 min window (the burst and 25 min after it) does not."""
    catalog = load_catalog(CURVES)
    cycle = hour_with_a_burst(600.0, 4.0, 1.0)
    window = T_TH * 60
    rms_cycle = math.sqrt((600 * 16 + 3000 * 1) / 3600)
    rms_window = math.sqrt((600 * 16 + (window - 600) * 1) / window)
    sizing = size_study(cycle, catalog)
    table = sizing.axis("x").real
    p, t = table.index("1FT7044-AK7", "direct")
    assert table.m_tau_rated[p, t] == pytest.approx(M_RATED / rms_cycle, rel=1e-5)
    assert table.m_tau_rated[p, t] > 1
    assert table.m_thermal[p, t] == pytest.approx(M_RATED / rms_window, rel=1e-5)
    assert table.m_thermal[p, t] < 1
    assert not table.feasible[p, t] and table.limiting(p, t) == "m_thermal"


@pytest.mark.parametrize("period, warned", [(200.0, False), (220.0, True)])
def test_thermal_warning_at_a_tenth_of_the_printed_time_constant(period, warned):
    """A cycle longer than 0.1 × 35 min = 210 s is not short against the motor's heating."""
    catalog = load_catalog(CURVES)
    motor, coupling = catalog.pds_by_id("1FT7044-AK7"), catalog.transmission_by_id("direct")
    assert THERMAL_FRACTION * motor.thermal_time_constant == pytest.approx(210.0)
    cycle = hour_with_a_burst(20.0, 4.0, 1.0, period)
    details = pair_details(cycle.axis("x"), cycle.t, cycle.weights, cycle.period, motor, coupling,
                           0.0)
    said = [w for w in details.warnings if "thermal time constant of 1FT7044-AK7 (2.1e+03 s)" in w]
    assert bool(said) == warned
