"""Measured traces: loading with column and unit mappings, torque from current, errors, the
periodic interpolation, and the alignment of a trace to its cycle."""

from __future__ import annotations

import numpy as np
import pytest

from app.diagnose.study import pair_of
from app.diagnose.synth import SAMPLE_PHASE, SynthSettings, synthesize
from app.model.errors import KaplaneError
from app.model.measurement import (PeriodicGrid, build_trace, load_trace, trace_columns,
                                   write_trace)


def test_columns_and_units_are_mapped_and_current_becomes_torque(tmp_path):
    path = tmp_path / "scope.csv"
    t = np.arange(20) * 1e-3
    rpm = 1000 + 10 * np.arange(20)
    amps = 0.5 + 0.01 * np.arange(20)
    rows = "".join(f"{a:.17g},{b:.17g},{c:.17g}\n" for a, b, c in zip(t, rpm, amps))
    path.write_text("t,speed,cur\n" + rows)
    trace = load_trace(path, columns={"speed": "x.omega_m", "cur": "x.current"},
                       units={"x.omega_m": "rpm", "x.current": "mA"}, kt=0.2)
    axis = trace.axis("x")
    np.testing.assert_allclose(axis.omega_m, rpm * 2 * np.pi / 60, rtol=1e-12)
    np.testing.assert_allclose(axis.tau_m, amps * 1e-3 * 0.2, rtol=1e-12)
    assert trace.sample_rate == pytest.approx(1000.0)


def test_speed_from_angle_by_central_differences():
    t = np.linspace(0, 1, 2001)
    trace = build_trace(t, {"x.theta_m": np.sin(3 * t), "x.tau_m": np.zeros_like(t)})
    np.testing.assert_allclose(trace.axis("x").omega_m[1:-1], 3 * np.cos(3 * t[1:-1]), atol=2e-5)
    assert "theta_m" in trace.notes[0]


@pytest.mark.parametrize("columns, kt, where", [
    ({"x.omega_m": np.ones(20), "x.current": np.ones(20)}, None, "x.current"),
    ({"x.omega_m": np.ones(20)}, None, "axis 'x'"),
    ({"x.speed": np.ones(20), "x.tau_m": np.ones(20)}, None, "column 'x.speed'"),
    ({"x.omega_m": np.ones(20), "x.current": np.ones(20)}, -1.0, "torque constant"),
])
def test_bad_traces_are_named(columns, kt, where):
    with pytest.raises(KaplaneError) as err:
        build_trace(np.arange(20.0), columns, kt=kt, origin="scope.csv")
    assert err.value.source == "scope.csv" and where in str(err.value)


def test_time_must_increase_and_mapped_columns_must_exist(tmp_path):
    with pytest.raises(KaplaneError, match="strictly increasing"):
        build_trace(np.r_[np.arange(19.0), 3.0], {"x.omega_m": np.ones(20), "x.tau_m": np.ones(20)})
    path = tmp_path / "s.csv"
    path.write_text("t,a\n" + "".join(f"{i},{i}\n" for i in range(20)))
    with pytest.raises(KaplaneError, match="no such column"):
        load_trace(path, columns={"b": "x.omega_m"})


def test_write_and_load_round_trip(tmp_path):
    t = np.arange(30) / 100
    trace = build_trace(t, {"y.omega_m": np.sin(t), "y.theta_m": np.cos(t), "y.tau_m": t ** 2})
    write_trace(trace, tmp_path / "tr.csv", header="synthetic")
    back = load_trace(tmp_path / "tr.csv")
    for key, values in trace_columns(trace).items():
        np.testing.assert_array_equal(trace_columns(back)[key], values)


@pytest.mark.parametrize("uniform", [True, False])
def test_periodic_interpolation_matches_numpy(uniform):
    rng = np.random.default_rng(0)
    x = np.linspace(0, 2.0, 41) if uniform else np.sort(np.r_[0.0, rng.uniform(0, 2.0, 40), 2.0])
    values = np.sin(np.pi * x)
    grid = PeriodicGrid.of(x, 2.0)
    assert grid.uniform == uniform
    u = rng.uniform(-5, 9, 500)
    expected = np.interp(u, grid.x, values[: grid.x.size], period=2.0)
    np.testing.assert_allclose(grid.interp(values, u), expected, atol=1e-12)


@pytest.mark.parametrize("offset, rate", [(0.0037, 1000.0), (0.61, 3000.0)])
def test_alignment_finds_offset_and_period(arm, catalog, offset, rate):
    from app.diagnose.study import diagnose

    pds, tr = pair_of(catalog, "PDS4", "G9")
    trace = synthesize(arm, pds, tr, [], SynthSettings(periods=3, rate=rate, offset=offset, seed=4))
    d = diagnose(arm, catalog, "PDS4", "G9", trace)
    # trace time 0 is cycle time `offset` + SAMPLE_PHASE of a step (each sample that far into
    # its interval): cycle time 0 falls at trace time T - that
    start = offset + SAMPLE_PHASE / rate
    phase = np.mod(d.alignment.offset + start + 0.5 * arm.period, arm.period) - 0.5 * arm.period
    assert phase == pytest.approx(0.0, abs=2e-5)
    assert d.alignment.period == pytest.approx(arm.period, rel=1e-5)
    # the measured speed noise (0.1 % of the peak) is all that is left of the speed
    peak = np.max(np.abs(trace.axis("x").omega_m))
    assert d.alignment.speed_rms["x"] == pytest.approx(1e-3 * peak, rel=0.1)
