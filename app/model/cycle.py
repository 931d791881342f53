"""Load cycles at the transmission's output shaft (section l): domain objects, CSV/YAML I/O, checks.

A cycle file is a CSV with a header row: `t` (s), then per axis `<axis>.omega` (rad/s),
`<axis>.alpha` (rad/s²), `<axis>.tau` (N·m), optionally `<axis>.tau_static` and any other
`<axis>.<name>` columns (kept as extras). A YAML manifest beside it may name and document it.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
import os
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

from app.model.errors import KaplaneError, plain_text, shorten
from app.model.fast_csv import read_plain_table
from app.model.files import atomic_write, load_yaml, read_text

REQUIRED = ("omega", "tau")
KNOWN = ("omega", "alpha", "tau", "tau_static")
MIN_SAMPLES = 4
#: alpha may disagree with d(omega)/dt by this fraction of its peak before a warning.
ALPHA_TOLERANCE = 0.05
#: Largest magnitude of a cycle value in SI: far above any machine (1e9 rad/s, N·m, s), far below
#: where the engine's squares and products would overflow.
MAX_MAGNITUDE = 1e9
#: Smallest nonzero magnitude of a cycle value: far below any physical one, far above the
#: subnormal numbers whose reciprocals overflow.
MIN_MAGNITUDE = 1e-100
#: First characters a spreadsheet reads as a formula: refused at the start of an axis name, which
#: kaplane writes back into CSV headers.
FORMULA_STARTS = ("=", "+", "-", "@")
#: SI units of the known columns, for manifests that state other units.
COLUMN_KINDS = {"omega": "speed", "alpha": "acceleration", "tau": "torque", "tau_static": "torque"}


@dataclass(frozen=True)
class AxisCycle:
    """One axis over one period: speed, acceleration and total torque at section (l)."""

    name: str
    omega: np.ndarray
    alpha: np.ndarray
    tau: np.ndarray
    tau_static: np.ndarray | None = None
    extras: Mapping[str, np.ndarray] = field(default_factory=dict)

    @property
    def tau_dynamic(self) -> np.ndarray | None:
        """The torque without its static part, when the static part is known (paper Figs 11-16)."""
        return None if self.tau_static is None else self.tau - self.tau_static


@dataclass(frozen=True)
class LoadCycle:
    """A periodic load cycle of one machine: shared time stamps, one `AxisCycle` per axis.

    `period` is T_c. When it exceeds t[-1] - t[0] the last interval wraps to the first sample;
    otherwise the last row is the first state again. `notes` hold everything the loader has to
    say (e.g. alpha derived); `warnings` the subset the user should check (alpha off, not periodic).
    """

    name: str
    t: np.ndarray
    period: float
    axes: tuple[AxisCycle, ...]
    description: str = ""
    source: str = ""
    notes: tuple[str, ...] = ()
    meta: Mapping[str, Any] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()

    @property
    def axis_names(self) -> tuple[str, ...]:
        """The axes' names, in file order."""
        return tuple(a.name for a in self.axes)

    def axis(self, name: str) -> AxisCycle:
        """The axis of that name (KeyError if none)."""
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(name)

    @cached_property
    def weights(self) -> np.ndarray:
        """Trapezoidal weights over the closed period: ∫ f dt ≈ Σ w_i f_i (§2, real time stamps);
        made once (read-only): an hour of samples asked for them again by each figure and check
        allocated ~90 MB each time."""
        w = trapezoid_weights(self.t, self.period)
        w.flags.writeable = False
        return w


def trapezoid_weights(t: np.ndarray, period: float) -> np.ndarray:
    """Weights of the trapezoidal rule on [t0, t0+T], wrapping the last interval when T > tN - t0."""
    dt = np.diff(t)
    gap = period - (t[-1] - t[0])
    w = np.empty_like(t, dtype=float)
    w[1:-1] = 0.5 * (dt[:-1] + dt[1:])
    w[0] = 0.5 * (dt[0] + gap)
    w[-1] = 0.5 * (dt[-1] + gap)
    return w


def periodic_derivative(t: np.ndarray, y: np.ndarray, period: float) -> np.ndarray:
    """dy/dt by central differences on a (possibly non-uniform) periodic grid.

    The three-point formula weights the backward and forward differences by the opposite step,
    which is exact for parabolas; the neighbours of the ends are taken across the period.
    """
    backward, forward, h1, h2 = _one_sided_differences(t, y, period)
    return (h2 * backward + h1 * forward) / (h1 + h2)


def _one_sided_differences(t: np.ndarray, y: np.ndarray, period: float
                           ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Backward and forward differences of y at every sample, and the steps h1, h2 they span.

    On a closed period the last row repeats the first state, so its neighbours are the first
    row's; on a wrapped one the last sample's forward neighbour is the first, one period later.
    Each array is filled in place (an hour at 1 kHz is 29 MB a column: no shifted copies).
    """
    gap = period - (t[-1] - t[0])
    closed = gap <= 1e-12 * max(period, 1.0)
    n = len(t) - 1 if closed else len(t)  # the samples of one period
    h1, h2, backward, forward = (np.empty(len(t)) for _ in range(4))
    np.subtract(t[1:n], t[:n - 1], out=h1[1:n])
    h1[0] = t[0] - (t[n - 1] - period)
    h2[:n - 1] = h1[1:n]
    h2[n - 1] = (t[0] + period) - t[n - 1]
    np.subtract(y[1:n], y[:n - 1], out=backward[1:n])
    backward[0] = y[0] - y[n - 1]
    forward[:n - 1] = backward[1:n]
    forward[n - 1] = y[0] - y[n - 1]
    np.divide(backward[:n], h1[:n], out=backward[:n])
    np.divide(forward[:n], h2[:n], out=forward[:n])
    if closed:
        for a in (backward, forward, h1, h2):
            a[n] = a[0]
    return backward, forward, h1, h2


def alpha_mismatch(t: np.ndarray, omega: np.ndarray, alpha: np.ndarray, period: float
                   ) -> np.ndarray:
    """How far each alpha sample lies outside the range of omega's backward and forward slopes.

    The true derivative lies between the two one-sided differences up to O(h²), and at a jump
    of alpha (a trapezoidal speed profile) the given value equals one of them, so a correct
    alpha scores ~0 where a pointwise comparison with the central difference would not.
    """
    backward, forward, _, _ = _one_sided_differences(t, omega, period)
    high = np.maximum(backward, forward)
    low = np.minimum(backward, forward, out=backward)
    below = np.maximum(np.subtract(low, alpha, out=low), 0.0, out=low)
    above = np.maximum(np.subtract(alpha, high, out=high), 0.0, out=high)
    return np.add(below, above, out=below)


def build_cycle(name: str, t: np.ndarray, columns: Mapping[str, np.ndarray], *,
                period: float | None = None, description: str = "", cycle_source: str = "",
                meta: Mapping[str, Any] | None = None, origin: str = "<cycle>",
                lines: np.ndarray | None = None) -> LoadCycle:
    """Validate named columns (`<axis>.<quantity>`) into a `LoadCycle`; `origin` names the file.

    `lines` holds the file line of every sample, for messages; without it they name the sample.
    """
    t = np.asarray(t, dtype=float)
    place = SamplePlaces(lines)
    notes: list[str] = []
    warnings: list[str] = []
    if t.ndim != 1 or len(t) < MIN_SAMPLES:
        raise KaplaneError(origin, "column t", f"at least {MIN_SAMPLES} samples", str(t.size))
    check_values(origin, "t", t, place)
    bad = np.nonzero(~(np.diff(t) > 0))[0]
    if bad.size:
        i = int(bad[0])
        raise KaplaneError(origin, f"{place(i + 1)}, column t",
                           f"time strictly increasing (after t={t[i]:g} s)", f"t={t[i + 1]:g} s")
    span = float(t[-1] - t[0])
    if period is None:
        period = span
    elif not period >= span * (1 - 1e-12):
        raise KaplaneError(origin, "period", f"a period of at least t_N - t_0 = {span:g} s",
                           f"{period:g} s")
    wraps = period - span > 1e-12 * max(period, 1.0)

    by_axis: dict[str, dict[str, np.ndarray]] = {}
    for key, values in columns.items():
        if key == "t":
            continue
        axis, dot, quantity = str(key).partition(".")
        if not dot or not axis.strip() or not quantity.strip() or "." in quantity:
            raise KaplaneError(origin, f"column {shorten(key)}",
                               "a column named <axis>.<quantity>, e.g. axis1.omega")
        if axis.lstrip().startswith(FORMULA_STARTS) or not str(key).isprintable():
            raise KaplaneError(origin, f"column {shorten(key)}", "an axis name of printable "
                               "characters not starting with " + " ".join(FORMULA_STARTS)
                               + " (a spreadsheet would run it as a formula)")
        arr = np.asarray(values, dtype=float)
        if arr.shape != t.shape:
            raise KaplaneError(origin, f"column {key}", f"{len(t)} values", str(arr.size))
        check_values(origin, key, arr, place)
        by_axis.setdefault(axis, {})[quantity] = arr
    if not by_axis:
        raise KaplaneError(origin, "header", "columns <axis>.omega and <axis>.tau for at least one "
                           "axis", "only t")

    axes = []
    for axis, cols in by_axis.items():
        missing = [q for q in REQUIRED if q not in cols]
        if missing:
            raise KaplaneError(origin, f"axis {axis!r}",
                               "columns " + ", ".join(f"{axis}.{q}" for q in REQUIRED),
                               "no " + ", ".join(f"{axis}.{q}" for q in missing))
        omega, tau = cols["omega"], cols["tau"]
        if "alpha" in cols:
            alpha = cols["alpha"]
            scale = max(float(np.max(np.abs(alpha))), 1e-12)
            with np.errstate(over="ignore", invalid="ignore"):
                off = np.nan_to_num(alpha_mismatch(t, omega, alpha, period), nan=np.inf)
            k = int(np.argmax(off))
            if off[k] > ALPHA_TOLERANCE * scale:
                warnings.append(f"{axis}: alpha differs from d(omega)/dt by up to {off[k]:.3g} "
                                f"rad/s² ({100 * off[k] / scale:.0f} % of its peak) at t={t[k]:g} s"
                                f" ({place(k)})")
        else:
            with np.errstate(over="ignore", invalid="ignore"):
                alpha = periodic_derivative(t, omega, period)
            if not np.all(np.abs(alpha) <= MAX_MAGNITUDE):
                raise KaplaneError(origin, f"column {axis}.omega", "speeds and time steps whose "
                                   f"derivative alpha is at most {MAX_MAGNITUDE:g} rad/s²",
                                   "a larger one")
            notes.append(f"{axis}: alpha derived from omega by periodic central differences")
        if not wraps:
            jump = abs(omega[-1] - omega[0])
            if jump > 1e-3 * max(float(np.max(np.abs(omega))), 1e-12):
                warnings.append(f"{axis}: not periodic: omega ends at {omega[-1]:.4g} rad/s but "
                                f"starts at {omega[0]:.4g} rad/s (the last row should repeat the "
                                "first, or the manifest give a longer period)")
        extras = {q: v for q, v in cols.items() if q not in KNOWN}
        axes.append(AxisCycle(axis, omega, alpha, tau, cols.get("tau_static"), extras))
    return LoadCycle(name, t, float(period), tuple(axes), description, cycle_source,
                     tuple(notes + warnings), dict(meta or {}), tuple(warnings))


class SamplePlaces:
    """Names sample i in messages: its file line when known, else "sample i"."""

    def __init__(self, lines: np.ndarray | None):
        self.lines = lines

    def __call__(self, i: int) -> str:
        return f"line {int(self.lines[i])}" if self.lines is not None else f"sample {i + 1}"


def check_values(origin: str, column: str, arr: np.ndarray, place: SamplePlaces) -> None:
    """Refuse NaN, infinite, absurdly large and subnormal values, naming the first one's line
    (cycles and traces alike)."""
    size = np.abs(arr)
    bad = np.nonzero(~(size <= MAX_MAGNITUDE) | ((size > 0) & (size < MIN_MAGNITUDE)))[0]
    if bad.size:
        value = float(arr[bad[0]])
        expected = ("a finite number" if not math.isfinite(value)
                    else f"0 or a number of magnitude {MIN_MAGNITUDE:g} to {MAX_MAGNITUDE:g} (SI)")
        raise KaplaneError(origin, f"{place(int(bad[0]))}, column {column}", expected, f"{value:g}")


def read_csv_columns(path: Path, text: str | None = None) -> dict[str, np.ndarray]:
    """The columns of a numeric CSV with a header row (see `read_csv_table`)."""
    return read_csv_table(path, text)[0]


def read_csv_table(path: Path, text: str | None = None
                   ) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """The columns of a numeric CSV with a header row, and the file line of every data row.

    Blank lines and lines starting with `#` are skipped; each line is one record (no quoted
    newlines), so the line numbers in messages are the editor's. A large plain file is read by
    polars (`read_plain_table`), anything else line by line here, which names any fault's line.
    """
    origin = str(path)

    def check_header(head_line: int, header: list[str]) -> None:
        if header[0] != "t":
            raise KaplaneError(origin, f"line {head_line}, column 1", "the time column t (s)",
                               shorten(header[0]))
        for j, h in enumerate(header):
            if not h:
                raise KaplaneError(origin, f"line {head_line}, column {j + 1}", "a column name",
                                   "an empty cell")
            if header.index(h) != j:
                raise KaplaneError(origin, f"line {head_line}", "distinct column names",
                                   f"{shorten(h)} twice")

    if text is None:
        fast = read_plain_table(Path(path), check_header)
        if fast is not None:
            return fast
        text = read_text(path)
    records: list[tuple[int, list[str]]] = []
    for number, line in enumerate(text.replace("\r\n", "\n").replace("\r", "\n").split("\n"), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            cells = next(csv.reader([line]))
        except (csv.Error, StopIteration) as exc:
            raise KaplaneError(origin, f"line {number}", "comma-separated values",
                               str(exc) or "nothing") from None
        records.append((number, cells))
    if not records:
        raise KaplaneError(origin, "line 1", "a header row starting with t", "an empty file")
    head_line, header = records[0][0], [h.strip() for h in records[0][1]]
    check_header(head_line, header)
    data = np.empty((len(records) - 1, len(header)))
    for i, (number, row) in enumerate(records[1:]):
        if len(row) != len(header):
            raise KaplaneError(origin, f"line {number}", f"{len(header)} values", str(len(row)))
        for j, cell in enumerate(row):
            try:
                data[i, j] = float(cell)
            except ValueError:
                raise KaplaneError(origin, f"line {number}, column {header[j]}", "a number",
                                   shorten(cell)) from None
    lines = np.array([number for number, _ in records[1:]], dtype=int)
    return {h: data[:, j] for j, h in enumerate(header)}, lines


def load_cycle(path: str | os.PathLike) -> LoadCycle:
    """A cycle from a CSV file, or from a YAML manifest that points at one (`data:`).

    A CSV with a manifest of the same stem beside it that names it is read through the manifest.
    An axis that never moves is refused: the K–A plane scales by its peak speed.
    """
    path = Path(path)
    manifest = path if path.suffix.lower() in (".yaml", ".yml") else _manifest_beside(path)
    if manifest is not None:
        cycle = _load_manifest(manifest)
    else:
        cols, lines = read_csv_table(path)
        cycle = build_cycle(path.stem, cols["t"], cols, origin=str(path), lines=lines)
    for a in cycle.axes:
        if not np.any(a.omega):
            raise KaplaneError(str(path), f"column {a.name}.omega",
                               "a speed that is not zero in every sample", "zero throughout")
    return cycle


def _manifest_beside(csv_path: Path) -> Path | None:
    """The manifest `<stem>.yaml` (or `.yml`) beside a CSV, if there is one that names it."""
    for suffix in (".yaml", ".yml"):
        candidate = csv_path.with_suffix(suffix)
        if candidate.is_file():
            doc = load_yaml(candidate)
            if isinstance(doc, dict) and doc.get("data") == csv_path.name:
                return candidate
    return None


MANIFEST_FIELDS = ("name", "description", "source", "period", "data", "data_sha256", "units")


def _load_manifest(path: Path) -> LoadCycle:
    """A cycle from its YAML manifest: the CSV it names, its units, period and description."""
    from app.model.units import unit_factor, to_si

    origin = str(path)
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise KaplaneError(origin, None, "a mapping with at least `data: file.csv`",
                           type(doc).__name__ if doc is not None else "an empty document")
    data = doc.get("data")
    if not isinstance(data, str) or not data.strip():
        raise KaplaneError(origin, "data", "the name of the cycle's CSV file", shorten(data))
    texts = {}
    for key in ("name", "description", "source"):
        value = doc.get(key)
        if isinstance(value, (dict, list, bool)):
            raise KaplaneError(origin, key, "a text", shorten(value))
        texts[key] = "" if value is None else plain_text(origin, key, str(value), key != "name")
    csv_path = path.parent / data
    if Path(data).is_absolute() or not csv_path.resolve().is_relative_to(path.parent.resolve()):
        raise KaplaneError(origin, "data", "the name of a CSV file in the manifest's own folder "
                           "(or below it)", shorten(data))
    _check_digest(origin, doc.get("data_sha256"), csv_path)
    cols, lines = read_csv_table(csv_path)
    units = doc.get("units")
    if units is not None and not isinstance(units, dict):
        raise KaplaneError(origin, "units", "a mapping of column name to unit", shorten(units))
    for column, unit in (units or {}).items():
        if column not in cols:
            label = column if isinstance(column, str) else shorten(column)
            raise KaplaneError(origin, f"units.{label}", f"a column of {data}", "no such column")
        if not isinstance(unit, str):
            raise KaplaneError(origin, f"units.{column}", 'a unit like "rpm" or "N*m"',
                               shorten(unit))
        quantity = "t" if column == "t" else column.partition(".")[2]
        kind = "time" if quantity == "t" else COLUMN_KINDS.get(quantity)
        factor = unit_factor(unit, kind, origin, f"units.{column}")
        with np.errstate(over="ignore"):  # an overflowing value is refused by its line below
            cols[column] = cols[column] * factor
    period = doc.get("period")
    if period is not None:
        period = to_si(period, "time", origin, "period", positive=True)
    meta = {k: v for k, v in doc.items() if k not in MANIFEST_FIELDS}
    return build_cycle(texts["name"] or csv_path.stem, cols["t"], cols, period=period,
                       description=texts["description"], cycle_source=texts["source"], meta=meta,
                       origin=str(csv_path), lines=lines)


def _check_digest(origin: str, digest: Any, csv_path: Path) -> None:
    """Refuse a CSV whose SHA-256 is not the one its manifest was written with: the pair was
    half-written (a write stopped between the two files) or the CSV was changed since."""
    if digest is None:
        return
    try:
        actual = hashlib.sha256(csv_path.read_bytes()).hexdigest()
    except OSError:
        return  # reading the CSV names the problem
    if actual != str(digest):
        raise KaplaneError(origin, "data_sha256", f"the checksum of {csv_path.name} as written "
                           "with this manifest", "another file (a write stopped between the CSV "
                           "and its manifest, or the CSV was changed since: write the pair again, "
                           "or delete data_sha256 to take the CSV as it is)")


def cycle_files(path: str | os.PathLike) -> tuple[Path, ...]:
    """The files a cycle path stands for: a CSV and the manifest beside it, or a manifest and
    the CSV it names (to keep outputs off a run's inputs)."""
    path = Path(path)
    if path.suffix.lower() == ".csv":
        manifest = _manifest_beside(path) if path.is_file() else None
        return (path,) if manifest is None else (path, manifest)
    try:
        doc = load_yaml(path)
    except KaplaneError:
        return (path,)
    data = doc.get("data") if isinstance(doc, dict) else None
    return (path, path.parent / data) if isinstance(data, str) and data else (path,)


def cycle_columns(cycle: LoadCycle) -> dict[str, np.ndarray]:
    """The cycle as named CSV columns, in the file's order (t, then per axis)."""
    cols: dict[str, np.ndarray] = {"t": cycle.t}
    for a in cycle.axes:
        cols[f"{a.name}.omega"] = a.omega
        cols[f"{a.name}.alpha"] = a.alpha
        cols[f"{a.name}.tau"] = a.tau
        if a.tau_static is not None:
            cols[f"{a.name}.tau_static"] = a.tau_static
        for q, v in a.extras.items():
            cols[f"{a.name}.{q}"] = v
    return cols


def write_cycle(cycle: LoadCycle, csv_path: str | os.PathLike, header: str = "") -> Path:
    """Write the CSV and a manifest beside it (name, description, source, period if it wraps,
    meta), each atomically, as a pair: the manifest last, naming the CSV's SHA-256, so a write
    stopped between the two is found on load. `header` becomes leading `#` comment lines of the
    CSV. Returns the manifest's path.
    """
    csv_path = Path(csv_path)
    man_path = csv_path.with_suffix(".yaml")
    if csv_path.suffix.lower() != ".csv":
        raise KaplaneError(str(csv_path), None, "a .csv path for the cycle (its manifest is "
                           "written beside it as .yaml)", csv_path.suffix or "no extension")
    _check_neighbour(man_path, csv_path.name)
    cols = cycle_columns(cycle)
    out = io.StringIO()
    for line in header.splitlines():
        out.write(f"# {line}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(list(cols))
    matrix = np.column_stack(list(cols.values()))
    for row in matrix:
        writer.writerow([repr(float(v)) for v in row])
    text = out.getvalue()
    atomic_write(csv_path, text)
    manifest = {"name": cycle.name, "description": cycle.description, "source": cycle.source,
                "data": csv_path.name,
                "data_sha256": hashlib.sha256(text.encode("utf-8")).hexdigest()}
    span = float(cycle.t[-1] - cycle.t[0])
    if not math.isclose(cycle.period, span, rel_tol=1e-12):
        manifest["period"] = cycle.period
    manifest.update({k: v for k, v in cycle.meta.items() if k not in MANIFEST_FIELDS})
    atomic_write(man_path, yaml.safe_dump(_plain(manifest), sort_keys=False, allow_unicode=True))
    return man_path


def _check_neighbour(man_path: Path, data: str) -> None:
    """Refuse to replace a YAML file that is not the manifest of `data` (e.g. a catalogue named
    like the cycle)."""
    if not man_path.exists():
        return
    try:
        doc = load_yaml(man_path)
    except KaplaneError:
        doc = None
    if not (isinstance(doc, dict) and doc.get("data") == data):
        raise KaplaneError(str(man_path), None, f"no file, or the manifest of {data}, where the "
                           "cycle's manifest goes", "another YAML file (choose another -o name)")


def _plain(obj: Any) -> Any:
    """Numpy scalars and tuples turned into YAML-safe builtins."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    return obj


def with_axes(cycle: LoadCycle, axes: tuple[AxisCycle, ...]) -> LoadCycle:
    """The same cycle with other axis data (e.g. a corrected load)."""
    return replace(cycle, axes=axes)
