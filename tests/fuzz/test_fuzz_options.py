"""Property tests of the option parsers: any text or number a user types is a value in its
documented range or a one-line KaplaneError (or argparse's own refusal), never another
exception."""

from __future__ import annotations

import argparse
import math
from types import SimpleNamespace

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fuzz_run import no_controls

from app.cli import build_parser
from app.commands.common import check_range, trace_reading
from app.commands.report import parse_selection
from app.model.cycle_import import parse_column_option, resample_rate
from app.model.errors import KaplaneError

OPTIONS = settings(max_examples=60, deadline=None, derandomize=True, database=None,
                   suppress_health_check=[HealthCheck.too_slow])
FLOATS = st.floats(allow_nan=True, allow_infinity=True)
TEXT = st.one_of(st.text(max_size=20), st.sampled_from(
    ["nan", "inf", "-inf", "1e10", "0", "-1", "1e-9", "1 kHz", "2.5 ms", "5 m", "=", "a=b=c",
     "axis1=", "=0.1", "x@rpm", "\x1b[2J", "1e400", "0x10"]))


@OPTIONS
@given(value=st.one_of(st.none(), FLOATS), low=st.floats(-1e6, 1e6), span=st.floats(0, 1e6))
def test_check_range_keeps_values_in_range_and_names_the_option(value, low, span):
    high = low + span
    try:
        assert check_range(value, "--x", low, high, "a number") == value
        assert value is None or low <= value <= high
    except KaplaneError as exc:
        assert str(exc).startswith("--x: expected a number from") and not (low <= value <= high)


@OPTIONS
@given(value=st.one_of(FLOATS, TEXT, st.booleans(), st.none(), st.lists(st.integers())))
def test_resample_rates_are_finite_positive_hz(value):
    try:
        rate = resample_rate(value, "map.yaml", "resample")
    except KaplaneError as exc:
        assert str(exc).startswith("map.yaml: resample: expected") and no_controls(str(exc))
        return
    assert math.isfinite(rate) and rate > 0
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        assert rate == value  # a number is Hz
    if value in ("2.5 ms", "1 kHz"):
        assert rate == pytest.approx(400.0 if value == "2.5 ms" else 1000.0)


@OPTIONS
@given(text=TEXT)
def test_column_and_selection_options(text):
    for parse in (parse_column_option, parse_selection):
        try:
            parse(text)
        except KaplaneError as exc:
            assert no_controls(str(exc)) and "expected" in str(exc)


@OPTIONS
@given(columns=st.lists(TEXT, max_size=3), units=st.lists(TEXT, max_size=3),
       kt=st.lists(TEXT, max_size=3))
def test_trace_reading_options(columns, units, kt):
    try:
        reading = trace_reading(SimpleNamespace(column=columns, unit=units, kt=kt))
    except KaplaneError as exc:
        assert str(exc).startswith(("--column", "--unit", "--kt")), str(exc)
        return
    assert reading.kt is None or isinstance(reading.kt, (float, dict))


@OPTIONS
@given(command=st.sampled_from([["size"], ["plot", "cycle", "-o", "x.png"],
                                ["cycle", "import", "e.csv", "--col", "t=T", "-o", "c.csv"],
                                ["synth", "--pds", "P", "--transmission", "G", "-o", "s.csv"]]),
       option=st.sampled_from(["--limit", "--dpi", "--resample", "--period", "--rate",
                               "--periods", "--noise", "--offset"]), value=TEXT)
def test_the_parser_refuses_through_argparse_only(command, option, value):
    """Parsing never raises anything but argparse's exit 2; what it accepts the command checks."""
    try:
        build_parser().parse_args([*command, option, value])
    except SystemExit as exc:
        assert exc.code == 2
    except argparse.ArgumentError:
        pytest.fail("argparse error escaped")
