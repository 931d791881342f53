"""Unit strings to SI: known conversions by hand, and the strings that must be refused."""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from app.model.errors import KaplaneError
from app.model.units import KINDS, to_si, unit_factor


@pytest.mark.parametrize("text, kind, si", [
    ("0.27 kg*cm**2", "inertia", 0.27e-4),
    ("0.27 kg·cm²", "inertia", 0.27e-4),
    ("0.0395e-4 kg*m**2", "inertia", 3.95e-6),
    ("6000 rpm", "speed", 6000 * 2 * math.pi / 60),
    ("3 rev/s", "speed", 6 * math.pi),
    ("180 deg/s", "speed", math.pi),
    ("100 rad/s^2", "acceleration", 100.0),
    ("800 mN*m", "torque", 0.8),
    ("1.5 N·m", "torque", 1.5),
    ("20 ms", "time", 0.02),
    ("15 min", "time", 900.0),
    ("97 %", "ratio", 0.97),
    ("0.9", "ratio", 0.9),
    ("-2.5e-3 N*m", "torque", -2.5e-3),
    (".5 V", "voltage", 0.5),
])
def test_strings_convert_to_si(text, kind, si):
    assert to_si(text, kind, "f.yaml", "x") == pytest.approx(si, rel=1e-12)


def test_bare_numbers_are_si():
    assert to_si(3, "speed", "f", "x") == 3.0 and to_si(2.5e-5, "inertia", "f", "x") == 2.5e-5


@pytest.mark.parametrize("value, kind, words", [
    ("0.27 N*m", "inertia", "an inertia in units of kg * m ** 2"),
    ("100 Hz", "speed", "unit names the angle"),
    ("628 1/s", "speed", "unit names the angle"),
    ("5 m/s", "speed", "a speed in units of rad / s"),
    ("1 parsec", "torque", "a torque in units of N * m"),
    ("10**10**10 m", "time", "a time like"),
    ("1 kg*cm**123", "inertia", "an inertia like"),
    ("1 m/2", "time", "a time like"),
    ("0.27 **", "inertia", 'an inertia like "1.7e-5 kg*m**2" or "0.27 kg*cm**2", found "0.27 **"'),
    ("1 m/(s", "time", 'found "1 m/(s"'),
    ("1 __import__", "time", "a time like"),
    ("1 furlongs_per_fortnight", "speed", "a speed like"),
    ("fast", "speed", "a speed like"),
    ("", "speed", "a speed like"),
    ("1e999 N*m", "torque", "a finite torque"),
    ("1e308 MN*m", "torque", "a finite torque"),
    ("inf", "time", "a finite time"),
    (10 ** 400, "torque", "a finite torque"),
    (float("nan"), "torque", "a finite torque"),
    (True, "ratio", "a ratio like"),
    (None, "ratio", "a ratio like"),
    ([1, 2], "ratio", "a ratio like"),
    ({"a": 1}, "ratio", "a ratio like"),
])
def test_bad_values_raise_kaplane_error_naming_place_and_expectation(value, kind, words):
    with pytest.raises(KaplaneError) as info:
        to_si(value, kind, "cat.yaml", "pds[2].J_m")
    assert str(info.value).startswith("cat.yaml: pds[2].J_m: expected "), str(info.value)
    assert words in str(info.value)


def test_arithmetic_in_a_number_is_not_evaluated():
    start = time.perf_counter()
    with pytest.raises(KaplaneError):
        to_si("9**9**9**9 s", "time", "f", "x")
    assert time.perf_counter() - start < 1.0       # refused by the grammar, never computed


def test_sign_checks():
    assert to_si("0 N*m", "torque", "f", "x", nonnegative=True) == 0
    with pytest.raises(KaplaneError, match="expected a positive torque"):
        to_si("0 N*m", "torque", "f", "x", positive=True)
    with pytest.raises(KaplaneError, match="expected a non-negative inertia"):
        to_si("-1 kg*cm**2", "inertia", "f", "x", nonnegative=True)


def test_unit_factor():
    assert unit_factor("rpm", "speed", "m.yaml", "units.x.omega") == pytest.approx(math.pi / 30)
    assert unit_factor("N*m/g", None, "m.yaml", "units.x.k") == pytest.approx(1000.0)
    assert unit_factor("mm", None, "m.yaml", "units.x.s") == pytest.approx(1e-3)
    with pytest.raises(KaplaneError, match=r"units\.x\.T: expected a unit that scales to SI"):
        unit_factor("degC", None, "m.yaml", "units.x.T")
    with pytest.raises(KaplaneError, match=r"units\.x\.omega: expected a speed in units of"):
        unit_factor("N*m", "speed", "m.yaml", "units.x.omega")


UNIT_ALPHABET = st.sampled_from(list("0123456789.eE+-*/^()% ·²³°µ_") + [
    "kg", "m", "cm", "s", "rpm", "rad", "rev", "N", "deg", "Hz", "min", "V", "nan", "inf", "pi"])


@settings(max_examples=300, deadline=None, database=None)
@given(text=st.one_of(st.text(max_size=20), st.lists(UNIT_ALPHABET, max_size=12).map("".join)),
       kind=st.sampled_from(sorted(KINDS)))
def test_any_string_gives_a_finite_float_or_kaplane_error(text, kind):
    try:
        value = to_si(text, kind, "f.yaml", "x")
    except KaplaneError as exc:
        assert str(exc).startswith("f.yaml: x: expected ")
    else:
        assert isinstance(value, float) and math.isfinite(value)


# The radian is a dimension here. SI factors below are computed by hand: 1 rev = 2π rad,
# 1 deg = π/180 rad, 1 min = 60 s.
@pytest.mark.parametrize("text, kind, si", [
    ("6000 rpm", "speed", 6000 * 2 * math.pi / 60),
    ("90 deg/s", "speed", 90 * math.pi / 180),
    ("2 rev/s", "speed", 2 * 2 * math.pi),
    ("1 turn/min", "speed", 2 * math.pi / 60),
    ("45 deg", "angle", math.pi / 4),
    ("0.5 N*m*s/rad", "angular damping", 0.5),
    ("30 N*m*s/rev", "angular damping", 30 / (2 * math.pi)),
    ("1 kHz", "frequency", 1000.0),
    ("97 %", "ratio", 0.97),
    ("250 mA", "current", 0.25),
])
def test_angles_where_angles_are_due(text, kind, si):
    assert to_si(text, kind, "f", "x") == pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize("text, kind, words", [
    ("50 deg", "ratio", "a ratio whose unit holds no angle"),
    ("0.9 rad", "ratio", "a ratio whose unit holds no angle"),
    ("9 rad", "ratio", "a ratio whose unit holds no angle"),
    ("0.8 N*m/rad", "torque", "a torque whose unit holds no angle"),
    ("0.8 N*m*rad", "torque", "a torque whose unit holds no angle"),
    ("1 kg*m**2/rad**2", "inertia", "an inertia whose unit holds no angle"),
    ("12 deg", "price", "a price whose unit holds no angle"),
    ("6.28 rad/s", "frequency", "a frequency whose unit holds no angle"),
    ("100 Hz", "speed", "write rev/s or rad/s"),
    ("100 1/s", "speed", "write rev/s or rad/s"),
    ("100 Hz/s", "acceleration", "write rev/s or rad/s"),
    ("0.5 N*m*s", "angular damping", "an angular damping whose unit names the angle"),
    ("1 rad**2/s", "speed", "a speed in units of rad / s"),
])
def test_an_angle_is_refused_where_none_is_due_and_required_where_one_is(text, kind, words):
    with pytest.raises(KaplaneError) as info:
        to_si(text, kind, "cat.yaml", "transmissions[0].efficiency")
    assert str(info.value).startswith("cat.yaml: transmissions[0].efficiency: expected ")
    assert words in str(info.value) and f'found "{text}"' in str(info.value)


@pytest.mark.parametrize("unit", ["s**9**9**9", "s^9^9^9", "(s**9)**9**9", "s**(9**9)", "s**10",
                                  "10**10**10*s", "s** 9 ** 9", "s**"])
def test_power_towers_are_refused_unevaluated(unit):
    start = time.perf_counter()
    with pytest.raises(KaplaneError, match="expected a time like"):
        unit_factor(unit, "time", "--unit", "t")
    assert time.perf_counter() - start < 1.0


@pytest.mark.parametrize("text, kind, fixed", [
    ("0.18 Nm", "torque", "0.18 N*m"), ("2 kNm", "torque", "2 kN*m"),
    ("5 mNm", "torque", "5 mN*m"), ("3 Nm/rad", "angular damping", "3 N*m/rad"),
])
def test_nm_gets_the_spelling_to_use(text, kind, fixed):
    with pytest.raises(KaplaneError, match=f'write "{re.escape(fixed)}"'):
        to_si(text, kind, "f", "x")


def test_nm_is_refused_even_where_any_dimension_goes():
    with pytest.raises(KaplaneError, match=re.escape('write "N*m/A"')):
        unit_factor("Nm/A", None, "m.yaml", "units.x.kt")


# The same rules in every loader that reads a unit: catalogues, manifests, traces (--unit),
# import maps and --col.
DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.mark.parametrize("section, key, value, words", [
    ("transmissions", "efficiency", "50 deg", "efficiency: expected a ratio whose unit holds no"),
    ("transmissions", "efficiency", "0.9 rad", "efficiency: expected a ratio whose unit holds no"),
    ("transmissions", "ratio", "9 rad", "ratio: expected a ratio whose unit holds no angle"),
    ("pds", "tau_rated", "0.8 N*m/rad", "tau_rated: expected a torque whose unit holds no angle"),
    ("pds", "J_m", "1e-5 kg*m**2/rad", "J_m: expected an inertia whose unit holds no angle"),
    ("pds", "omega_max", "100 Hz", "omega_max: expected a speed whose unit names the angle"),
    ("pds", "tau_max", "2.4 Nm", 'write "2.4 N*m"'),
])
def test_catalogue_fields_follow_the_angle_rules(section, key, value, words):
    from app.model.catalog import catalog_from_document

    doc = yaml.safe_load((DATA / "model_catalog_small.yaml").read_text())
    doc[section][0][key] = value
    with pytest.raises(KaplaneError) as info:
        catalog_from_document(doc, "small.yaml")
    assert f"small.yaml: {section}[0].{key}: " in str(info.value) and words in str(info.value)


def _manifest(tmp_path: Path, units: dict) -> Path:
    (tmp_path / "c.csv").write_text((DATA / "model_cycle_closed.csv").read_text())
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump({"data": "c.csv", "units": units}))
    return path


@pytest.mark.parametrize("units, words", [
    ({"a1.tau": "N*m*rad"}, "units.a1.tau: expected a torque whose unit holds no angle"),
    ({"a1.omega": "Hz"}, "units.a1.omega: expected a speed whose unit names the angle"),
    ({"a1.alpha": "1/s**2"}, "units.a1.alpha: expected an acceleration whose unit names"),
    ({"a1.tau": "N*m**9**9**9"}, "units.a1.tau: expected a torque like"),
])
def test_manifest_units_follow_the_angle_rules(tmp_path, units, words):
    from app.model.cycle import load_cycle

    with pytest.raises(KaplaneError, match=re.escape(words)):
        load_cycle(_manifest(tmp_path, units))


def test_manifest_units_with_angles_convert(tmp_path):
    from app.model.cycle import load_cycle

    plain = load_cycle(DATA / "model_cycle_closed.csv")
    cycle = load_cycle(_manifest(tmp_path, {"a1.omega": "deg/s", "a1.alpha": "rev/s**2"}))
    np.testing.assert_allclose(cycle.axis("a1").omega, plain.axis("a1").omega * math.pi / 180,
                               rtol=1e-12)
    np.testing.assert_allclose(cycle.axis("a1").alpha, plain.axis("a1").alpha * 2 * math.pi,
                               rtol=1e-12)


def _trace(tmp_path: Path) -> Path:
    path = tmp_path / "scope.csv"
    t = np.arange(20) * 1e-3
    path.write_text("t,x.omega_m,x.theta_m,x.tau_m\n" + "".join(
        f"{float(a)!r},{1000 + k},{0.1 * k},{0.5}\n" for k, a in enumerate(t)))
    return path


@pytest.mark.parametrize("unit, words", [
    ({"x.omega_m": "Hz"}, "unit of x.omega_m: expected a speed whose unit names the angle"),
    ({"x.omega_m": "rad"}, "unit of x.omega_m: expected a speed in units of rad / s"),
    ({"x.theta_m": "1"}, "unit of x.theta_m: expected an angle whose unit names the angle"),
    ({"x.tau_m": "N*m*rad"}, "unit of x.tau_m: expected a torque whose unit holds no angle"),
    ({"x.tau_m": "10**10**10*N*m"}, "unit of x.tau_m: expected a torque like"),
    ({"x.tau_m": "Nm"}, 'write "N*m"'),
])
def test_trace_units_follow_the_angle_rules(tmp_path, unit, words):
    from app.model.measurement import load_trace

    start = time.perf_counter()
    with pytest.raises(KaplaneError, match=re.escape(words)):
        load_trace(_trace(tmp_path), units=unit)
    assert time.perf_counter() - start < 5.0


def test_trace_units_with_angles_convert(tmp_path):
    from app.model.measurement import load_trace

    trace = load_trace(_trace(tmp_path), units={"x.omega_m": "rpm", "x.theta_m": "deg",
                                                 "x.tau_m": "mN*m"})
    axis = trace.axis("x")
    np.testing.assert_allclose(axis.omega_m, (1000 + np.arange(20)) * 2 * math.pi / 60, rtol=1e-12)
    np.testing.assert_allclose(axis.theta_m, 0.1 * np.arange(20) * math.pi / 180, rtol=1e-12)
    np.testing.assert_allclose(axis.tau_m, np.full(20, 0.5e-3), rtol=1e-12)


def _foreign(tmp_path: Path) -> Path:
    path = tmp_path / "export.csv"
    rows = [f"{k * 10},{600 * math.sin(2 * math.pi * k / 8)!r},{1 + k % 3}" for k in range(9)]
    path.write_text("Time [ms];n1;T1\n".replace(";", ",") + "\n".join(rows) + "\n")
    return path


@pytest.mark.parametrize("col, words", [
    ("axis1.omega=n1@Hz", "axis1.omega unit: expected a speed whose unit names the angle"),
    ("axis1.tau=T1@N*m/rad", "axis1.tau unit: expected a torque whose unit holds no angle"),
    ("axis1.tau=T1@N*m**9**9", "axis1.tau unit: expected a torque like"),
])
def test_import_columns_follow_the_angle_rules(tmp_path, col, words):
    from app.model.cycle_import import ImportMap, import_cycle, parse_column_option

    cols = [parse_column_option(c) for c in ("t=Time [ms]@ms", "axis1.omega=n1@rpm",
                                              "axis1.tau=T1", col)]
    by_target = {c.target: c for c in cols}
    mapping = ImportMap(by_target.pop("t"), tuple(by_target.values()), origin="--col")
    with pytest.raises(KaplaneError, match=re.escape(f"--col: {words}")):
        import_cycle(_foreign(tmp_path), mapping)


def test_import_map_units_follow_the_angle_rules(tmp_path):
    from app.model.cycle_import import import_cycle, load_import_map

    path = tmp_path / "map.yaml"
    path.write_text("time: {column: 'Time [ms]', unit: ms}\naxes:\n  a:\n"
                    "    omega: {column: n1, unit: Hz}\n    tau: T1\n")
    with pytest.raises(KaplaneError, match=re.escape("a.omega unit: expected a speed whose unit "
                                                     "names the angle")):
        import_cycle(_foreign(tmp_path), load_import_map(path))
    path.write_text(path.read_text().replace("unit: Hz", "unit: deg/s"))
    cycle = import_cycle(_foreign(tmp_path), load_import_map(path))
    expected = np.array([600 * math.sin(2 * math.pi * k / 8) for k in range(9)]) * math.pi / 180
    np.testing.assert_allclose(cycle.axis("a").omega, expected, rtol=1e-12, atol=1e-12)
