"""Measured drive traces at the motor shaft (a drive's scope CSV), and their alignment to a cycle
(E7).

A trace file is a CSV with a header row: `t` (s), then per axis `<axis>.omega_m` (rad/s) or
`<axis>.theta_m` (rad), and `<axis>.tau_m` (N·m) or `<axis>.current` (A, turned into torque with a
torque constant). It may hold several periods of the cycle at any sample rate; other column names
are mapped onto these, and other units converted, as for cycle imports.
"""

from __future__ import annotations

import itertools
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from app.model.cycle import SamplePlaces, check_values, read_csv_table
from app.model.errors import KaplaneError, shorten
from app.model.units import unit_factor

SPEEDS = ("omega_m", "theta_m")
TORQUES = ("tau_m", "current")
#: The kind of each trace quantity (app/model/units.py), for unit mappings.
QUANTITY_KINDS = {"t": "time", "omega_m": "speed", "theta_m": "angle", "tau_m": "torque",
                  "current": "current"}
MIN_SAMPLES = 16
#: How far a trace's period may land from the cycle's when aligned: a drive clock is off by
#: parts per million; more than this is a trace of another cycle, or noise.
PERIOD_TOLERANCE = 0.05
#: Largest RMS speed mismatch left after alignment, as a share of the model speed's RMS: a trace
#: of this cycle is far below (noise and tracking error), one of another motion is not.
SPEED_MISMATCH = 0.5
#: The alignment's Gauss-Newton settles on about this many samples, then takes one step on all
#: of them (from that close, a step lands on the optimum to its square).
ALIGN_SAMPLES = 100_000
#: The header line `kaplane synth` writes: `# kaplane synth: cycle NAME, PDS + TRANSMISSION, …`.
SYNTH_HEADER = re.compile(r"#\s*kaplane synth: cycle .*, (?P<pds>[^,]+?) \+ (?P<tr>[^,]+?), "
                          r"\d+ periods at ")
#: How many leading lines of a trace file are searched for that header.
HEADER_LINES = 20


@dataclass(frozen=True)
class MeasuredAxis:
    """One axis of a trace: measured motor speed and torque (and the angle when it was recorded)."""

    name: str
    omega_m: np.ndarray
    tau_m: np.ndarray
    theta_m: np.ndarray | None = None


@dataclass(frozen=True)
class MeasuredTrace:
    """A measured trace: shared time stamps (s) and one `MeasuredAxis` per axis."""

    name: str
    t: np.ndarray
    axes: tuple[MeasuredAxis, ...]
    source: str = ""
    notes: tuple[str, ...] = ()

    @property
    def axis_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.axes)

    def axis(self, name: str) -> MeasuredAxis:
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(name)

    @property
    def sample_rate(self) -> float:
        """The median sample rate (Hz)."""
        return float(1.0 / np.median(np.diff(self.t)))


def build_trace(t: np.ndarray, columns: Mapping[str, np.ndarray], *,
                kt: float | Mapping[str, float] | None = None, name: str = "trace",
                origin: str = "<trace>", lines: np.ndarray | None = None) -> MeasuredTrace:
    """Validate named columns (`<axis>.<quantity>`, SI) into a `MeasuredTrace`; `lines` holds the
    file line of every sample, for messages (without it they name the sample).

    `kt` (N·m/A, one value or one per axis) turns `<axis>.current` into torque; a speed derived
    from `theta_m` by central differences is noted.
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < MIN_SAMPLES:
        raise KaplaneError(origin, "column t", f"at least {MIN_SAMPLES} samples", str(t.size))
    place = SamplePlaces(lines)
    check_values(origin, "t", t, place)
    bad = np.nonzero(np.diff(t) <= 0)[0]
    if bad.size:
        i = int(bad[0])
        raise KaplaneError(origin, f"{place(i + 1)}, column t",
                           f"time strictly increasing (after t={t[i]:g} s)", f"t={t[i + 1]:g} s")
    by_axis: dict[str, dict[str, np.ndarray]] = {}
    for key, values in columns.items():
        if key == "t":
            continue
        axis, dot, quantity = key.partition(".")
        if not dot or not axis or quantity not in SPEEDS + TORQUES:
            raise KaplaneError(origin, f"column {key!r}", "a column <axis>.omega_m, "
                               "<axis>.theta_m, <axis>.tau_m or <axis>.current (or a mapping onto "
                               "one)")
        arr = np.asarray(values, dtype=float)
        if arr.shape != t.shape:
            raise KaplaneError(origin, f"column {key}", f"{t.size} values", str(arr.size))
        check_values(origin, key, arr, place)
        by_axis.setdefault(axis, {})[quantity] = arr
    if not by_axis:
        raise KaplaneError(origin, "header", "a speed and a torque column for at least one axis",
                           "only t")
    notes: list[str] = []
    axes = []
    for axis, cols in by_axis.items():
        theta = cols.get("theta_m")
        if "omega_m" in cols:
            omega = cols["omega_m"]
        elif theta is not None:
            omega = np.gradient(theta, t)
            notes.append(f"{axis}: speed derived from theta_m by central differences")
        else:
            raise KaplaneError(origin, f"axis {axis!r}",
                               f"a column {axis}.omega_m or {axis}.theta_m", "neither")
        if "tau_m" in cols:
            tau = cols["tau_m"]
        elif "current" in cols:
            k = kt.get(axis) if isinstance(kt, Mapping) else kt
            if k is None:
                raise KaplaneError(origin, f"column {axis}.current",
                                   "a torque constant for it (--kt, N*m/A)", "none given")
            if not np.isfinite(k) or k <= 0:
                raise KaplaneError(origin, f"torque constant of {axis}",
                                   "a positive value in N*m/A", shorten(k))
            tau = cols["current"] * float(k)
        else:
            raise KaplaneError(origin, f"axis {axis!r}", f"a column {axis}.tau_m or {axis}.current",
                               "neither")
        axes.append(MeasuredAxis(axis, omega, tau, theta))
    return MeasuredTrace(name, t, tuple(axes), origin, tuple(notes))


@dataclass(frozen=True)
class TraceReading:
    """How to read a user's trace files: column renames, units of non-SI columns, torque
    constant(s) for current columns (see `load_trace`)."""

    columns: Mapping[str, str] | None = None
    units: Mapping[str, str] | None = None
    kt: float | Mapping[str, float] | None = None

    def load(self, path: str | os.PathLike) -> MeasuredTrace:
        return load_trace(path, columns=self.columns, units=self.units, kt=self.kt)


def load_trace(path: str | os.PathLike, *, columns: Mapping[str, str] | None = None,
               units: Mapping[str, str] | None = None,
               kt: float | Mapping[str, float] | None = None) -> MeasuredTrace:
    """A trace from CSV: `columns` renames file columns (file name → `<axis>.<quantity>`),
    `units` gives the unit of a (renamed) column when it is not SI, e.g. {"x.omega_m": "rpm"}."""
    path = Path(path)
    origin = str(path)
    raw, lines = read_csv_table(path)
    cols: dict[str, np.ndarray] = {}
    mapping = dict(columns or {})
    for src in mapping:
        if src not in raw:
            raise KaplaneError(origin, f"column mapping {src!r}", "a column of the file",
                               "no such column (the file has " + ", ".join(raw) + ")")
    for key, values in raw.items():
        cols[mapping.get(key, key)] = values
    for key, unit in (units or {}).items():
        if key not in cols:
            raise KaplaneError(origin, f"unit of {key!r}", "a column of the file (after mapping)",
                               "no such column")
        quantity = key if key == "t" else key.partition(".")[2]
        if quantity not in QUANTITY_KINDS:
            raise KaplaneError(origin, f"unit of {key!r}", "a unit for t, omega_m, theta_m, tau_m "
                               "or current", shorten(quantity))
        factor = unit_factor(unit, QUANTITY_KINDS[quantity], origin, f"unit of {key}")
        with np.errstate(over="ignore"):  # an overflowing value is refused by its line below
            cols[key] = cols[key] * factor
    return build_trace(cols["t"], cols, kt=kt, name=path.stem, origin=origin, lines=lines)


def recorded_pair(path: str | os.PathLike) -> tuple[str, str] | None:
    """The (PDS id, transmission id) a trace was recorded on, when its header says (a trace
    written by `kaplane synth`); None for any other trace. Only the leading comment lines are
    read, so this is cheap on a long recording; an unreadable file is `load_trace`'s to report."""
    try:
        with open(path, encoding="utf-8-sig", errors="replace") as f:
            head = list(itertools.islice(f, HEADER_LINES))
    except OSError:
        return None
    for line in head:
        if not line.lstrip().startswith("#"):
            break
        found = SYNTH_HEADER.match(line.strip())
        if found:
            return found["pds"], found["tr"]
    return None


@dataclass(frozen=True)
class PeriodicGrid:
    """A cycle's time grid opened into one period [0, T) (closing row dropped), to interpolate."""

    x: np.ndarray
    period: float

    @classmethod
    def of(cls, t: np.ndarray, period: float) -> "PeriodicGrid":
        x = np.asarray(t, dtype=float) - float(t[0])
        if period - x[-1] <= 1e-12 * max(period, 1.0):
            x = x[:-1]
        return cls(x, float(period))

    def open(self, values: np.ndarray) -> np.ndarray:
        """Values given on the cycle's rows, restricted to the open grid."""
        return np.asarray(values, dtype=float)[: self.x.size]

    @property
    def uniform(self) -> bool:
        """Whether the open grid is evenly spaced, closing interval included (the usual case)."""
        step = self.period / self.x.size
        return bool(np.all(np.abs(self.x - step * np.arange(self.x.size)) <= 1e-9 * step))

    def weights(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Indices and weight for linear interpolation at cycle times `u` (any real, wrapped)."""
        n = self.x.size
        if self.uniform:
            w = np.fmod(u, self.period)  # np.mod's values, in half its time
            w[w < 0] += self.period
            w *= n / self.period  # in place, here and below: no fresh pages for temporaries
            j = w.astype(np.int64)
            np.minimum(j, n - 1, out=j)
            w -= j
        else:
            s = np.mod(u, self.period)
            xe = np.append(self.x, self.period)
            j = np.clip(np.searchsorted(xe, s, side="right") - 1, 0, n - 1)
            w = (s - xe[j]) / (xe[j + 1] - xe[j])
        j1 = j + 1
        j1[j1 == n] = 0
        return j, j1, w

    def interp(self, values: np.ndarray, u: np.ndarray) -> np.ndarray:
        return _linear(self.open(values), *self.weights(u))

    def reader(self, u: np.ndarray):
        """A function giving values on the open grid at cycle times `u`: a cubic through four rows
        (Catmull-Rom, exact for quadratics, no wider than the rows around) on an even grid, so
        that samples denser than the rows follow their curvature, and the rows' value between
        two equal rows (a rest: no ringing, no speed of −1e-9); linear on an uneven grid."""
        j, j1, w = self.weights(u)
        n = self.x.size
        if not self.uniform or n < 4:
            return lambda v: None if v is None else _linear(v, j, j1, w)

        def read(v: np.ndarray | None) -> np.ndarray | None:
            if v is None:
                return None
            # the cubic of each interval in powers of w, read by Horner's rule: four gathers
            # (np.take: a third of fancy indexing's time) into one array updated in place
            vm, v1, v2 = np.roll(v, 1), np.roll(v, -1), np.roll(v, -2)
            rest = v == v1
            c1 = np.where(rest, 0.0, 0.5 * (v1 - vm))
            c2 = np.where(rest, 0.0, vm - 2.5 * v + 2.0 * v1 - 0.5 * v2)
            c3 = np.where(rest, 0.0, 1.5 * (v - v1) + 0.5 * (v2 - vm))
            out = np.take(c3, j)
            for c in (c2, c1, v):
                out *= w
                out += np.take(c, j)
            return out

        return read


def _linear(v: np.ndarray, j: np.ndarray, j1: np.ndarray, w: np.ndarray) -> np.ndarray:
    """v[j] (1 − w) + v[j1] w, in that order of operations, with two gathers and in place."""
    out = np.take(v, j)
    out *= 1.0 - w
    upper = np.take(v, j1)
    upper *= w
    out += upper
    return out


@dataclass(frozen=True)
class Alignment:
    """Where the trace sits on the cycle: trace time `offset` is cycle time 0, one period lasts
    `period` trace seconds; `speed_rms` is the speed mismatch left per axis (rad/s)."""

    offset: float
    period: float
    cycle_period: float
    speed_rms: Mapping[str, float]

    def cycle_time(self, t: np.ndarray) -> np.ndarray:
        """The unwrapped cycle time u = k T_c + s of each trace instant (period k, phase s)."""
        return (np.asarray(t, dtype=float) - self.offset) * (self.cycle_period / self.period)


def align_trace(t: np.ndarray, measured: Mapping[str, np.ndarray], grid: PeriodicGrid,
                omega_model: Mapping[str, np.ndarray], alpha_model: Mapping[str, np.ndarray],
                iterations: int = 8, origin: str = "measured trace") -> Alignment:
    """Find offset and period by matching measured motor speeds to the model's (per axis, on the
    cycle rows): a circular cross-correlation of period-folded speeds, then Gauss-Newton.

    A trace shorter than one cycle period, or an alignment that lands more than
    `PERIOD_TOLERANCE` off the cycle's period or a period away from where the correlation put it,
    or whose speeds then miss the model's by more than `SPEED_MISMATCH`, is refused (`origin`
    names the trace): nothing could be credibly compared."""
    t = np.asarray(t, dtype=float)
    period = grid.period
    if t[-1] - t[0] < period * (1 - 1e-9):
        raise KaplaneError(origin, "column t", f"a recording of at least one cycle period "
                           f"({period:g} s)", f"{t[-1] - t[0]:g} s")
    names = list(measured)
    scale = {n: max(float(np.max(np.abs(omega_model[n]))), 1e-12) for n in names}
    per_period = t.size / max((t[-1] - t[0]) / period, 1.0)
    m = int(2 ** np.clip(np.floor(np.log2(max(per_period / 2, 64))), 6, 12))
    phase = np.mod(t - t[0], period)
    bins = np.minimum((phase / period * m).astype(int), m - 1)
    counts = np.bincount(bins, minlength=m)
    centres = (np.arange(m) + 0.5) * period / m
    corr = np.zeros(m)
    for n in names:
        sums = np.bincount(bins, weights=measured[n], minlength=m)
        have = counts > 0
        folded = np.interp(centres, centres[have], sums[have] / counts[have], period=period)
        model = grid.interp(omega_model[n], centres)
        cross = np.fft.ifft(np.conj(np.fft.fft(model)) * np.fft.fft(folded))
        corr += np.real(cross) / scale[n] ** 2
    j = int(np.argmax(corr))
    c0, c1, c2 = corr[j - 1], corr[j], corr[(j + 1) % m]
    den = c0 - 2 * c1 + c2
    frac = 0.5 * (c0 - c2) / den if den < 0 else 0.0
    offset = start = float(t[0] + (j + frac) * period / m)
    t_period = period
    # Gauss-Newton on every `stride`-th sample until it settles, then on every sample
    stride = t.size // ALIGN_SAMPLES
    passes = [(slice(None), iterations)] if stride < 2 else \
        [(slice(None, None, stride), iterations), (slice(None), 1)]
    for rows, most in passes:
        ts, ms = t[rows], {n: measured[n][rows] for n in names}
        for _ in range(most):
            step = _alignment_step(ts, ms, grid, omega_model, alpha_model, scale, offset,
                                   t_period)
            if step is None:  # a speed that never changes pins neither offset nor period
                break
            offset += float(step[0])
            t_period += float(step[1])
            if not (abs(offset - start) <= period
                    and abs(t_period / period - 1) <= PERIOD_TOLERANCE):
                raise KaplaneError(origin, "alignment", "a recording of the cycle: its period "
                                   f"within {PERIOD_TOLERANCE:.0%} of {period:g} s and its start "
                                   "within one period of the speeds' best match",
                                   f"period {t_period:.4g} s, start {offset:.4g} s")
            if abs(step[0]) < 1e-9 * period and abs(step[1]) < 1e-12 * period:
                break
    u = (t - offset) * (period / t_period)
    model = {n: grid.interp(omega_model[n], u) for n in names}
    rms = {n: float(np.sqrt(np.mean((measured[n] - model[n]) ** 2))) for n in names}
    for n in names:
        model_rms = float(np.sqrt(np.mean(model[n] ** 2)))
        if not rms[n] <= SPEED_MISMATCH * model_rms:
            raise KaplaneError(origin, f"column {n}.omega_m", "a speed that follows the cycle's "
                               f"once aligned (RMS mismatch at most {SPEED_MISMATCH:.0%} of the "
                               f"model's {model_rms:.4g} rad/s)", f"{rms[n]:.4g} rad/s")
    return Alignment(offset, t_period, period, rms)


def _alignment_step(t: np.ndarray, measured: Mapping[str, np.ndarray], grid: PeriodicGrid,
                    omega_model: Mapping[str, np.ndarray], alpha_model: Mapping[str, np.ndarray],
                    scale: Mapping[str, float], offset: float,
                    t_period: float) -> np.ndarray | None:
    """One Gauss-Newton step (offset, period) matching the measured speeds to the model's at
    these samples; None when the normal equations are singular."""
    period = grid.period
    rows, rhs = [], []
    read = grid.reader((t - offset) * (period / t_period))
    for n in measured:
        r = (measured[n] - read(grid.open(omega_model[n]))) / scale[n]
        a = read(grid.open(alpha_model[n])) / scale[n]
        rows.append(np.column_stack((a * period / t_period,
                                     a * (t - offset) * period / t_period ** 2)))
        rhs.append(r)
    jac, res = np.vstack(rows), np.concatenate(rhs)
    try:
        return np.linalg.solve(np.einsum("ij,ik->jk", jac, jac), -np.einsum("ij,i->j", jac, res))
    except np.linalg.LinAlgError:
        return None


def trace_columns(trace: MeasuredTrace) -> dict[str, np.ndarray]:
    """The trace as named CSV columns: t, then per axis omega_m, tau_m (and theta_m if recorded)."""
    cols: dict[str, np.ndarray] = {"t": trace.t}
    for a in trace.axes:
        cols[f"{a.name}.omega_m"] = a.omega_m
        if a.theta_m is not None:
            cols[f"{a.name}.theta_m"] = a.theta_m
        cols[f"{a.name}.tau_m"] = a.tau_m
    return cols


def write_trace(trace: MeasuredTrace, path: str | os.PathLike, header: str = "") -> None:
    """Write the trace as CSV (atomically); `header` becomes leading `#` comment lines."""
    from app.model.files import atomic_write

    cols = trace_columns(trace)
    lines = [f"# {line}" for line in header.splitlines()]
    lines.append(",".join(cols))
    matrix = np.column_stack(list(cols.values()))
    lines.extend(",".join(repr(float(v)) for v in row) for row in matrix)
    atomic_write(path, "\n".join(lines) + "\n")
