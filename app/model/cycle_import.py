"""Import torque/speed histories exported by other multibody programs into the cycle format.

A mapping says which source column feeds which cycle column and in what unit:

    time: {column: "Time [ms]", unit: ms}
    period: "3.93 s"              # optional; else the span of the samples
    resample: 1000                # optional: a rate in Hz (1000, "1 kHz") or a step ("1 ms");
                                  # linear interpolation onto a uniform grid
    axes:
      axis1:
        omega: {column: "Motor 1 speed", unit: rpm}
        tau: {column: "Joint 1 torque", unit: "N*m", scale: -1}
        alpha: ...                # optional: derived from omega when absent

The source CSV may use `,`, `;` or tabs, decimal commas with `;`, any header names and `#`
comments; times are shifted to start at 0.
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from app.model.cycle import COLUMN_KINDS, MIN_SAMPLES, LoadCycle, build_cycle
from app.model.errors import KaplaneError, shorten
from app.model.files import load_yaml, read_text
from app.model.units import to_si, unit_factor


#: Most samples a resampled cycle may have (a 1 kHz grid over 2000 s): a bound on the memory a
#: rate may ask for.
MAX_RESAMPLED = 2_000_000


@dataclass(frozen=True)
class ColumnMap:
    """One cycle column from one source column: SI value = scale × factor(unit) × source."""

    target: str
    column: str
    unit: str = ""
    scale: float = 1.0


@dataclass(frozen=True)
class ImportMap:
    """Which source columns make the cycle, its period and an optional resampling rate (Hz)."""

    time: ColumnMap
    columns: tuple[ColumnMap, ...]
    period: float | None = None
    resample: float | None = None
    origin: str = "mapping"
    resample_origin: str = ""  # the option that gave the rate, when not the mapping's field


def read_foreign_csv(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """The numeric columns of another program's CSV, by header name (see `read_foreign_table`)."""
    return read_foreign_table(path)[0]


def read_foreign_table(path: str | os.PathLike) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """The numeric columns of another program's CSV, by header name, with line-exact errors, and
    the file line of every data row."""
    origin = str(path)
    text = read_text(Path(path))
    lines = [(k + 1, line) for k, line in enumerate(text.splitlines())
             if line.strip() and not line.lstrip().startswith("#")]
    if len(lines) < 2:
        raise KaplaneError(origin, None, "a header row and data rows", f"{len(lines)} rows")
    head = lines[0][1]
    delimiter = max((";", "\t", ","), key=head.count)
    decimal_comma = delimiter != ","
    rows = []
    for number, line in lines:  # one record per line, so that an error names the editor's line
        try:
            rows.append(next(csv.reader([line], delimiter=delimiter)))
        except csv.Error as exc:
            raise KaplaneError(origin, f"line {number}", "delimited values", str(exc)) from None
    header = [h.strip() for h in rows[0]]
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:]):
        number = lines[i + 1][0]
        if len(row) != len(header):
            raise KaplaneError(origin, f"line {number}", f"{len(header)} values", str(len(row)))
        for j, cell in enumerate(row):
            value = cell.strip().replace(",", ".") if decimal_comma else cell.strip()
            try:
                data[i, j] = float(value)
            except ValueError:
                raise KaplaneError(origin, f"line {number}, column {header[j]!r}", "a number",
                                   shorten(cell)) from None
    return ({h: data[:, j] for j, h in enumerate(header)},
            np.array([number for number, _ in lines[1:]], dtype=int))


def _column_map(origin: str, where: str, target: str, spec: Any) -> ColumnMap:
    if isinstance(spec, str):
        spec = {"column": spec}
    if not isinstance(spec, dict) or "column" not in spec or set(spec) - {"column", "unit", "scale"}:
        raise KaplaneError(origin, where, "{column: name, unit: ..., scale: ...} or a column name",
                           shorten(spec))
    scale = spec.get("scale", 1.0)
    if (isinstance(scale, bool) or not isinstance(scale, (int, float))
            or not (math.isfinite(scale) and 1e-12 <= abs(scale) <= 1e12)):
        raise KaplaneError(origin, f"{where}.scale", "a number like -1 (finite, of magnitude "
                           "1e-12 to 1e12)", shorten(scale))
    return ColumnMap(target, str(spec["column"]), str(spec.get("unit") or ""), float(scale))


def import_map_from_document(doc: Any, origin: str) -> ImportMap:
    """Validate a parsed mapping document (see the module docstring)."""
    if not isinstance(doc, dict) or "time" not in doc or not isinstance(doc.get("axes"), dict):
        raise KaplaneError(origin, None, "a mapping with time: and axes:", shorten(doc))
    unknown = set(doc) - {"time", "axes", "period", "resample"}
    if unknown:
        raise KaplaneError(origin, sorted(unknown)[0], "one of time, axes, period, resample",
                           "an unknown field")
    columns = []
    for axis, quantities in doc["axes"].items():
        if not isinstance(quantities, dict) or "." in str(axis):
            raise KaplaneError(origin, f"axes.{shorten(axis)}", "a mapping of quantity to column, "
                               "with an axis name without dots", shorten(quantities))
        for quantity, spec in quantities.items():
            columns.append(_column_map(origin, f"axes.{axis}.{quantity}", f"{axis}.{quantity}", spec))
    period = doc.get("period")
    rate = doc.get("resample")
    return ImportMap(_column_map(origin, "time", "t", doc["time"]), tuple(columns),
                     None if period is None else to_si(period, "time", origin, "period", positive=True),
                     None if rate is None else resample_rate(rate, origin, "resample"), origin)


def resample_rate(value: Any, origin: str, where: str) -> float:
    """A resampling rate in Hz: a number (Hz), a frequency like "1 kHz" or a step like "1 ms"."""
    expected = 'a rate in Hz like 1000 or "1 kHz", or a step like "1 ms"'
    if isinstance(value, str):  # a bare number in it is Hz, as a YAML number is
        try:
            return to_si(value, "frequency", origin, where, positive=True)
        except KaplaneError:
            pass
        try:
            return 1.0 / to_si(value, "time", origin, where, positive=True)
        except KaplaneError:
            raise KaplaneError(origin, where, expected, shorten(value)) from None
    try:
        rate = float(value) if not isinstance(value, bool) else math.nan
    except (TypeError, ValueError):
        rate = math.nan
    if not (math.isfinite(rate) and rate > 0):
        raise KaplaneError(origin, where, expected, shorten(value))
    return rate


def load_import_map(path: str | os.PathLike) -> ImportMap:
    """A mapping from a YAML file."""
    return import_map_from_document(load_yaml(Path(path)), str(path))


def parse_column_option(text: str, origin: str = "--col") -> ColumnMap:
    """`TARGET=SOURCE[@UNIT]` from the command line, e.g. `axis1.omega=Motor 1 speed@rpm`."""
    target, eq, rest = text.partition("=")
    if not eq or not target or not rest:
        raise KaplaneError(origin, shorten(text), "TARGET=SOURCE[@UNIT], e.g. axis1.tau=T1@N*m")
    column, _, unit = rest.rpartition("@") if "@" in rest else (rest, "", "")
    return ColumnMap(target.strip(), column.strip(), unit.strip())


def _factor(cmap: ColumnMap, origin: str) -> float:
    if not cmap.unit:
        return cmap.scale
    quantity = "t" if cmap.target == "t" else cmap.target.partition(".")[2]
    kind = "time" if quantity == "t" else COLUMN_KINDS.get(quantity)
    return cmap.scale * unit_factor(cmap.unit, kind, origin, f"{cmap.target} unit")


def import_cycle(path: str | os.PathLike, mapping: ImportMap, name: str | None = None,
                 command: str = "") -> LoadCycle:
    """The cycle of a foreign CSV under a mapping: SI units, t from 0, optional uniform grid."""
    origin = str(path)
    source, lines = read_foreign_table(path)
    values: dict[str, np.ndarray] = {}
    for cmap in (mapping.time, *mapping.columns):
        if cmap.column not in source:
            raise KaplaneError(mapping.origin, cmap.target, f"a column of {origin} (one of "
                               + ", ".join(repr(c) for c in source) + ")", repr(cmap.column))
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused, by line, below
            values[cmap.target] = source[cmap.column] * _factor(cmap, mapping.origin)
    t = values.pop("t")
    t = t - t[0]
    period = mapping.period
    meta: dict[str, Any] = {"imported_from": Path(origin).name,
                            "mapping": {c.target: {"column": c.column, "unit": c.unit or "SI",
                                                   "scale": c.scale}
                                        for c in (mapping.time, *mapping.columns)}}
    if mapping.resample is not None:
        where = ((mapping.resample_origin, None) if mapping.resample_origin
                 else (mapping.origin, "resample"))
        t, values = resample(t, values, mapping.resample, period, *where)
        meta["resampled"] = f"{mapping.resample:g} Hz, linear interpolation"
        lines = None  # the grid's samples are no line of the export
    return build_cycle(name or Path(origin).stem, t, values, period=period,
                       description=f"Imported from {Path(origin).name}", cycle_source=command,
                       meta=meta, origin=origin, lines=lines)


def resample(t: np.ndarray, columns: Mapping[str, np.ndarray], rate: float,
             period: float | None = None, origin: str = "resample", where: str | None = None
             ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Columns linearly interpolated onto t_k = k/rate within the samples (wrapping to the first
    sample over the period's last interval when the period exceeds the span); a rate giving
    fewer than `MIN_SAMPLES` or more than `MAX_RESAMPLED` samples is refused."""
    span = float(t[-1])
    wraps = period is not None and period > span * (1 + 1e-12)
    end = period if wraps else span
    count = end * rate
    if not MIN_SAMPLES <= count + 1 <= MAX_RESAMPLED:
        raise KaplaneError(origin, where, f"a rate giving {MIN_SAMPLES} to {MAX_RESAMPLED:,} "
                           f"samples over the {end:g} s cycle", f"{rate:g} Hz ({count + 1:.3g} "
                           "samples)")
    tt, cols = t, dict(columns)
    if wraps:
        tt = np.append(t, period)
        cols = {k: np.append(v, v[0]) for k, v in columns.items()}
    n = int(np.floor(count * (1 + 1e-12)))
    grid = np.arange(n + 1) / rate
    if wraps and grid[-1] >= period * (1 - 1e-12):
        grid = grid[:-1]
    return grid, {k: np.interp(grid, tt, v) for k, v in cols.items()}
