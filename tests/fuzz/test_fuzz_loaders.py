"""Property tests of the loaders (cycle + manifest, trace, import map, catalogue) and of what the
engine makes of whatever they accept: the only exception is a one-line KaplaneError naming the
file, no warning is printed, and an accepted input gives finite numbers that an independent
route confirms."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fuzz_run import no_controls

from app.engine.study import size_study
from app.engine.timedomain import pair_trace
from app.model.catalog import MAGNITUDES, load_catalog
from app.model.cycle import MAX_MAGNITUDE, load_cycle
from app.model.cycle_import import import_cycle, import_map_from_document
from app.model.errors import KaplaneError
from app.model.measurement import load_trace

DATA = Path(__file__).resolve().parent.parent / "data"
#: Bounded, derandomised and without a database: the same examples on every machine, in seconds.
FUZZ = settings(max_examples=25, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10, 10),
                    st.sampled_from([0, -0.0, 1e300, -1e300, 1e-300, 1e10, 2.5e9, 1e-9]))
CELLS = st.one_of(NUMBERS.map(repr), st.sampled_from(["nan", "inf", "", "1,5", "\x1b[2J", "=1+1",
                                                      '"', "9" * 400]))
pytestmark = pytest.mark.filterwarnings("error")  # a RuntimeWarning fails the property


def one_line_error(exc: KaplaneError, path: Path) -> str:
    text = str(exc)
    assert path.name in text, text
    assert no_controls(text), repr(text)
    return text


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fuzz-loaders")


@st.composite
def small_cycle(draw):
    """A closed one-axis cycle of 5 to 12 samples with any speeds, torques and accelerations."""
    n = draw(st.integers(5, 12))
    steps = draw(st.lists(st.sampled_from([0.001, 0.01, 0.1, 1.0, 1e-7]), min_size=n - 1,
                          max_size=n - 1))
    t = np.concatenate(([0.0], np.cumsum(steps)))
    cols = {"t": t}
    for q in ("omega", "tau", "alpha"):
        values = draw(st.lists(st.one_of(st.floats(-1e3, 1e3), st.sampled_from([0.0, 1e-12])),
                               min_size=n, max_size=n))
        cols[f"a.{q}"] = np.array(values)
    if draw(st.booleans()):
        del cols["a.alpha"]
    return cols


def write_csv(path: Path, cols: dict[str, np.ndarray], comments: int = 0) -> None:
    lines = ["# a comment"] * comments + [",".join(cols)]
    lines += [",".join(repr(float(v)) for v in row) for row in zip(*cols.values())]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


@FUZZ
@given(cols=small_cycle(), ideal=st.booleans(), mode=st.sampled_from(["power-flow", "paper"]))
def test_any_accepted_cycle_sizes_to_the_time_domain_margins(folder, cols, ideal, mode):
    """Whatever speeds and torques a cycle has (constant, zero, tiny steps), sizing is silent and
    every ideal or real RMS and speed margin equals the one from the pair's τ_m(t), ω_m(t)."""
    path = folder / "cycle.csv"
    write_csv(path, cols)
    try:
        cycle = load_cycle(path)
    except KaplaneError as exc:
        one_line_error(exc, path)
        return
    for a in cycle.axes:
        for arr in (a.omega, a.alpha, a.tau):
            assert np.all(np.abs(arr) <= MAX_MAGNITUDE)
    catalog = load_catalog(DATA / "model_catalog_small.yaml")
    sizing = size_study(cycle, catalog, mode)
    axis = sizing.axis("a")
    table = axis.table(ideal)
    for p, pds in enumerate(catalog.pds):
        for t, tr in enumerate(catalog.transmissions):
            trace = pair_trace(cycle.axis("a"), pds, tr, ideal=ideal, mode=mode)
            rms = math.sqrt(np.sum(cycle.weights * trace.tau_m ** 2) / cycle.period)
            peak_speed = float(np.max(np.abs(trace.omega_m)))
            assert table.m_v[p, t] == pytest.approx(pds.omega_max / peak_speed, rel=1e-9)
            if rms > 0:
                assert table.m_tau_rated[p, t] == pytest.approx(pds.tau_rated / rms, rel=1e-6)


@FUZZ
@given(cols=small_cycle(), period=NUMBERS, data=st.sampled_from(
    ["cycle.csv", "../cycle.csv", "/etc/passwd", "sub/../cycle.csv", "", "cycle.yaml"]),
    unit=st.sampled_from(["rpm", "rad/s", "Hz", "deg/s", "N*m", "1e9 rpm", "kg", ""]))
def test_manifests_refuse_or_load_finite_cycles(folder, cols, period, data, unit):
    write_csv(folder / "cycle.csv", cols)
    path = folder / "manifest.yaml"
    path.write_text(yaml.safe_dump({"data": data, "period": period,
                                    "units": {"a.omega": unit}}), encoding="utf-8")
    try:
        cycle = load_cycle(path)
    except KaplaneError as exc:
        text = one_line_error(exc, path) if "manifest" in str(exc) else str(exc)
        assert "root:" not in text
        return
    assert data in ("cycle.csv", "sub/../cycle.csv") and math.isfinite(cycle.period)


@FUZZ
@given(rows=st.integers(16, 40), comments=st.lists(st.integers(0, 40), max_size=5),
       bad_row=st.integers(0, 39), bad=CELLS, column=st.sampled_from([0, 1, 2]))
def test_trace_errors_name_the_file_line(folder, rows, comments, bad_row, bad, column):
    """A bad cell on data row k is reported on the line an editor shows, comments counted."""
    t = np.arange(rows) * 0.01
    body = [f"{x!r},{math.sin(10 * x)!r},{math.cos(10 * x)!r}" for x in t.tolist()]
    bad_row %= rows
    cells = body[bad_row].split(",")
    cells[column] = bad
    body[bad_row] = ",".join(cells)
    lines = ["t,a.omega_m,a.tau_m"] + body
    for c in sorted(comments, reverse=True):
        lines.insert(min(c, len(lines)), "# scope export")
    path = folder / "trace.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    try:
        trace = load_trace(path)
    except KaplaneError as exc:
        text = one_line_error(exc, path)
        if column == 1 and not bad.startswith('"'):
            number = 1 + lines.index(body[bad_row])
            assert re.search(rf"line {number}\b", text), (text, number)
        return
    assert np.all(np.isfinite(trace.t)) and all(np.all(np.abs(a.omega_m) <= MAX_MAGNITUDE)
                                                 for a in trace.axes)


SCALARS = st.one_of(NUMBERS, st.text(max_size=8), st.booleans(), st.none(),
                    st.sampled_from(["1 kHz", "1 ms", "1e-9", "1e9", "0 Hz", "5 m", ".nan"]))
VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=3)
                      | st.dictionaries(st.text(max_size=4), inner, max_size=3), max_leaves=5)
EXPORT = "time;w;T\n0;0;1\n0,01;5;2\n0,02;10;3\n0,03;5;2\n0,04;0;1\n"


@FUZZ
@given(time=VALUES, axes=VALUES, period=VALUES, resample=VALUES,
       scale=st.one_of(NUMBERS, VALUES), axis=st.sampled_from(["j1", "=x", "+1", "@a", "ok\x07"]),
       replace=st.lists(st.booleans(), min_size=4, max_size=4))
def test_import_maps_refuse_or_import_a_bounded_cycle(folder, time, axes, period, resample,
                                                      scale, axis, replace):
    """Any field of a valid mapping replaced by any value: a bounded cycle or a clear error."""
    export = folder / "export.csv"
    export.write_text(EXPORT, encoding="utf-8")
    doc = {"time": {"column": "time", "unit": "s"},
           "axes": {axis: {"omega": "w", "tau": {"column": "T", "scale": scale}}}}
    for (key, value), use in zip((("period", period), ("resample", resample), ("axes", axes),
                                  ("time", time)), replace):
        if use:
            doc[key] = value
    try:
        mapping = import_map_from_document(doc, "map.yaml")
        cycle = import_cycle(export, mapping)
    except KaplaneError as exc:
        assert str(exc).startswith(("map.yaml", str(export))) and no_controls(str(exc)), str(exc)
        return
    assert 4 <= cycle.t.size <= 2_000_000
    assert all(not a.name.startswith(("=", "+", "-", "@")) for a in cycle.axes)


@FUZZ
@given(entry=st.sampled_from([("pds", k) for k in ("J_m", "omega_max", "tau_rated", "tau_max",
                                                   "price")]
                             + [("transmissions", k) for k in ("ratio", "J_t", "efficiency",
                                                               "T2max", "n1max", "price")]),
       value=st.one_of(NUMBERS, st.sampled_from(["1e-300 kg*m**2", "1e300 N*m", "1e30 rpm"])))
def test_catalogue_values_stay_where_the_engine_cannot_overflow(folder, entry, value):
    section, key = entry
    doc = yaml.safe_load((DATA / "model_catalog_small.yaml").read_text(encoding="utf-8"))
    doc[section][1][key] = value
    path = folder / "catalog.yaml"
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    try:
        catalog = load_catalog(path)
    except KaplaneError as exc:
        assert f"{section}[1].{key}" in one_line_error(exc, path)
        return
    kinds = {"J_m": "inertia", "omega_max": "speed", "tau_rated": "torque", "tau_max": "torque"}
    if section == "pds" and key in kinds:
        low, high = MAGNITUDES[kinds[key]]
        field = {"J_m": "j_m"}.get(key, key)
        assert low <= getattr(catalog.pds[1], field) <= high
    cycle = load_cycle(DATA / "model_cycle_closed.csv")
    sizing = size_study(cycle, catalog, "power-flow")
    for a in sizing.axes:
        assert np.all(np.isfinite(a.real.m_tau_rated)) and np.all(np.isfinite(a.real.m_v))
