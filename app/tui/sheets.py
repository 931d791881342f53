"""The rows of the TUI's sheets, built from engine results: the triage sheet (one row per PDS)
and the feasibility sheet (one row per PDS × transmission of an axis).

Cells carry the engine's number (for sorting and filtering) and its text; margins carry a
glyph as well as a class (fail / tight / comfortable), so no meaning rests on colour alone.
Pure Python, no Textual: tests read these rows directly.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from app.tui.memo import SizingMemo

if TYPE_CHECKING:
    from app.tui.filter_expr import Expression

#: Margin classes: below 1 fails; from 1 up to TIGHT is tight; TIGHT and above is comfortable.
TIGHT = 1.2
MARGIN_GLYPHS = {"fail": "✗", "tight": "!", "comfortable": "✓", "none": "·"}
MARGIN_LEGEND = f"M: ✗ fail <1≤ ! tight <{TIGHT:g}≤ ✓ ok, — n/a"


class Cell(NamedTuple):
    """One cell: the value to sort by, the text to show, and a style class for colour.
    (Immutable; a tuple rather than a frozen dataclass: a sheet builds tens of thousands.)"""

    value: float | str
    text: str
    kind: str = ""                       # "fail" | "tight" | "comfortable" | "" (plain)


@dataclass(frozen=True)
class Column:
    """A sheet column; `field` names the catalogue field it shows (editable) if any; `frozen`
    columns (the row's keys, first in the sheet) stay in view when the sheet scrolls right."""

    key: str
    label: str
    field: str | None = None
    section: str | None = None           # "pds" | "transmissions" for editable columns
    numeric: bool = True
    frozen: bool = False
    #: Widest the column is shown, its texts elided in the middle (sorting and search read them
    #: whole); it gives way, down to a few cells, so that an axis's columns fit beside it.
    max_width: int | None = None


@dataclass(frozen=True)
class Row:
    key: str                             # "PDS4" or "PDS4/G9"
    cells: dict[str, Cell]
    pds: int
    transmission: int | None = None
    feasible: bool = False


def margin_kind(m: float) -> str:
    if not math.isfinite(m):
        return "none"
    return "fail" if m < 1 else "tight" if m < TIGHT else "comfortable"


def margin_cell(m: float) -> Cell:
    """A margin with its glyph; "—" (a check that does not apply) sorts last either way."""
    kind = margin_kind(m)
    if kind == "none":
        return Cell(math.nan, "—", "")
    return Cell(float(m), f"{MARGIN_GLYPHS[kind]} {m:.2f}", kind)


def failing_cell(m: float) -> Cell:
    """The worst margin of an infeasible PDS's best pair: always ✗, sorted by its value."""
    if not math.isfinite(m):
        return Cell(math.nan, "—", "")
    return Cell(float(m), f"{MARGIN_GLYPHS['fail']} {m:.2f}", "fail")


def plural(n: int | str, one: str, many: str | None = None) -> str:
    """"1 pair", "2 pairs", "first 500 of 2000 pairs" (`many` where "s" will not do)."""
    return f"{n} {one}" if str(n) == "1" else f"{n} {many or one + 's'}"


def number_cell(v: float, fmt: str = ".4g") -> Cell:
    v = float(v)
    return Cell(v, format(v, fmt) if math.isfinite(v) else "—")


def raw_cell(entry_raw: dict, field: str, si: float | None) -> Cell:
    """A catalogue value as the user wrote it, sorted by its SI value."""
    written = entry_raw.get(field)
    value = float(si) if si is not None else math.nan
    return Cell(value, "—" if written is None else str(written))


# --- the triage sheet ---------------------------------------------------------------------

def triage_columns(axis_names: tuple[str, ...]) -> list[Column]:
    cols = [Column("pds", "PDS", numeric=False, frozen=True),
            Column("name", "name", "name", "pds", numeric=False, frozen=True,
                   max_width=NAME_WIDTH)]
    for a in axis_names:
        cols += [Column(f"{a}.range", f"{a} i range", numeric=False),
                 Column(f"{a}.ratios", f"{a} ratios in", numeric=False),
                 Column(f"{a}.worst", f"{a} worst M")]
    cols += [Column("every", "all axes", numeric=False),
             Column("variants", "all cycles", numeric=False),
             Column("tau_rated", "τ_rated", "tau_rated", "pds"),
             Column("tau_max", "τ_max", "tau_max", "pds"),
             Column("J_m", "J_m", "J_m", "pds"),
             Column("omega_max", "ω_max", "omega_max", "pds"),
             Column("why", "first rejection", numeric=False)]
    return cols


def ratio_range_text(lo: float, hi: float) -> str:
    return "—" if not (math.isfinite(lo) and math.isfinite(hi)) else f"{lo:.3g}–{hi:.3g}"


#: The triage rows of the last build of each (columns, mode, ideal or real), the latest last, per
#: PDS as (what the row shows, its catalogue entry, the row): the rows of entries whose numbers
#: did not change (all but the edited one) are reused, so an edit of a 2,000-entry catalogue
#: builds one row, not 2,000, and leaves the garbage collector little to scan, even when the
#: warm-up built the other mode's rows since. A row is a function of its PDS's place, entry and
#: numbers, so reusing it cannot change what the sheet shows.
_LAST_TRIAGE: dict[tuple, list[tuple[tuple, object, Row]]] = {}
TRIAGE_MEMO_SIZE = 4
#: The rows of the last few (sizing, ideal or real, cycle variants) asked for, while the session
#: keeps the sizing: rows are a function of the three, and m, i, the axis keys and the pairs
#: filter come back to the same few (no 2,000 rows built again at each m).
_TRIAGE_MEMO = SizingMemo(TRIAGE_MEMO_SIZE)
#: Held while rows are built or looked up: the app's warm-up thread builds some ahead of `m`/`i`.
_TRIAGE_LOCK = threading.Lock()
#: Widest a PDS name is shown: the frozen id and name leave most of an 80-column terminal to the
#: columns that scroll.
NAME_WIDTH = 18
#: The catalogue values the triage sheet shows, as (column key, Pds attribute).
TRIAGE_FIELDS = (("tau_rated", "tau_rated"), ("tau_max", "tau_max"), ("J_m", "j_m"),
                 ("omega_max", "omega_max"))


def triage_rows(sizing, ideal: bool, every_variant: np.ndarray | None = None) -> list[Row]:
    """`build_triage_rows`, built once for the last few sizings asked for."""
    key = (bool(ideal), None if every_variant is None else tuple(every_variant.tolist()))
    with _TRIAGE_LOCK:
        return list(_TRIAGE_MEMO.get(sizing, key, lambda: build_triage_rows(sizing, ideal,
                                                                             every_variant)))


def build_triage_rows(sizing, ideal: bool, every_variant: np.ndarray | None = None) -> list[Row]:
    """One row per PDS: per axis the feasible ratio range (30)-(34), the catalogue ratios inside
    it, the worst margin of the axis's best pair (of its best failing pair, with ✗, when none
    is feasible: it says how far the PDS is); whether it serves every axis (and every
    cycle variant), and the first rejection reason. Arrays become lists first: a 2,000-entry
    catalogue is a Python loop over plain floats."""
    from app.engine.study import best_margins, first_rejection, ratio_spans, serves_every_axis

    cat = sizing.catalog
    every = serves_every_axis(sizing, ideal).tolist()
    # the catalogue's distinct ratios (the same on every axis); those inside a PDS's interval
    # on an axis are ratios[start:end]
    spans = [ratio_spans(a) for a in sizing.axes]
    names = [f"{r:g}" for r in spans[0][0]] if spans else []
    per_axis, numbers = [], []
    for a, (_, start, end) in zip(sizing.axes, spans):
        table = a.table(ideal)
        best = best_margins(table)
        served = ~np.isnan(best)
        failing = np.max(np.where(np.isnan(table.worst), -np.inf, table.worst), axis=1,
                         initial=-np.inf)
        lo, hi, worst = a.pds.ratio_min, a.pds.ratio_max, np.where(served, best, failing)
        numbers += [lo, hi, start, end, worst, served]
        per_axis.append((a.name, lo.tolist(), hi.tolist(), start.tolist(), end.tolist(),
                         worst.tolist(), served.tolist()))
    # per PDS, what its row shows of every axis; NaN (never equal to itself) as -1: ratios and
    # margins are not negative
    matrix = (np.column_stack([np.where(np.isnan(v), -1.0, v) for v in numbers]) if numbers
              else np.empty((len(cat.pds), 0)))
    shown = map(tuple, matrix.tolist())
    variants = None if every_variant is None else every_variant.tolist()
    context = (tuple(names), tuple(a.name for a in sizing.axes), variants is None,
               sizing.mode, bool(ideal))
    # a row of the latest build (whose cells the new rows share) or of the last one alike
    latest, alike = next(reversed(_LAST_TRIAGE.values()), []), _LAST_TRIAGE.get(context, [])
    built: list[tuple[tuple, object, Row]] = []
    inside = _ratios_inside_text(names)
    rows = []
    for p, pds, axes in zip(range(len(cat.pds)), cat.pds, shown):
        why = ""
        if not every[p]:
            for name, *_ in per_axis:
                reason = first_rejection(sizing, name, p)
                if reason:
                    why = f"{name}: {reason}"
                    break
        variant = None if variants is None else variants[p]
        # what the row shows besides its catalogue entry (frozen), which is compared by
        # identity: an edit leaves the other entries the same objects
        key = (every[p], variant, why, axes)
        old = latest[p] if p < len(latest) else None
        kept = next((k for k in (old, alike[p] if p < len(alike) else None)
                     if k is not None and k[1] is pds and k[0] == key), None)
        if kept is None:
            kept = (key, pds, _triage_row(p, pds, per_axis, inside, every[p], variant, why,
                                          None if old is None else old[2].cells))
        built.append(kept)
        rows.append(kept[2])
    _LAST_TRIAGE.pop(context, None)
    while len(_LAST_TRIAGE) >= TRIAGE_MEMO_SIZE:
        _LAST_TRIAGE.pop(next(iter(_LAST_TRIAGE)))
    _LAST_TRIAGE[context] = built
    return rows


def _triage_row(p: int, pds, per_axis, inside, every: bool, variant: bool | None,
                why: str, before: dict[str, Cell] | None = None) -> Row:
    """The triage row of PDS `p` from the per-axis lists of `triage_rows`, with the cells equal
    to those of its row `before` taken from it: a change of mode builds the cells it changes,
    not 35,000 new ones that the cycle collector walks again and again (100 ms a key)."""
    cells: dict[str, Cell] = {"pds": Cell(pds.id, pds.id),
                              "name": Cell(pds.name, pds.name or "—")}
    for name, lo, hi, start, end, worst, served in per_axis:
        cells[f"{name}.range"] = Cell(lo[p] if lo[p] == lo[p] else math.inf,
                                      ratio_range_text(lo[p], hi[p]))
        cells[f"{name}.ratios"] = Cell(end[p] - start[p], inside(start[p], end[p]))
        cells[f"{name}.worst"] = (margin_cell if served[p] else failing_cell)(worst[p])
    cells["every"] = _yes_no(every)
    cells["variants"] = Cell(math.nan, "—") if variant is None else _yes_no(variant)
    for field, attr in TRIAGE_FIELDS:
        cells[field] = raw_cell(pds.raw, field, getattr(pds, attr))
    cells["why"] = Cell(why, why or "—")
    if before:
        cells = {k: old if (old := before.get(k)) == c else c for k, c in cells.items()}
    return Row(pds.id, cells, p, None, bool(every))


def _ratios_inside_text(names: list[str]):
    """The text of the distinct catalogue ratios names[start:end], computed once per range
    (many PDS share a range)."""
    @cache
    def text(start: int, end: int) -> str:
        return " ".join(names[start:end]) or "—"
    return text


def _yes_no(flag: bool) -> Cell:
    return Cell(float(flag), "✓ yes" if flag else "✗ no", "comfortable" if flag else "fail")


# --- the feasibility sheet ----------------------------------------------------------------

FEASIBILITY_COLUMNS = [
    Column("pds", "PDS", numeric=False, frozen=True),
    Column("tr", "gearbox", numeric=False, frozen=True),
    Column("ratio", "i_t", "ratio", "transmissions", frozen=True),
    Column("J_t", "J_t", "J_t", "transmissions"),
    Column("efficiency", "η", "efficiency", "transmissions"),
    Column("k_m", "K_m"),
    Column("a_m_rms", "A_m,rms"),
    Column("a_m_peak", "A_m,peak"),
    Column("a_m_ube", "A_m,ube"),
    Column("m_v", "M_v"),
    Column("m_tau_rated", "M_τ,rated"),
    Column("m_tau_peak", "M_τ,peak"),
    Column("m_tau_ube", "M_τ,ube"),
    Column("m_t2max", "M T2max"),
    Column("m_t2n", "M T2N"),
    Column("m_n1max", "M n1max"),
    Column("m_n1n", "M n1N"),
    Column("verdict", "verdict", numeric=False),
]
#: The gearbox checks (E4): peak and mean output torque, peak and mean input speed.
E4_KEYS = ("m_t2max", "m_t2n", "m_n1max", "m_n1n")
#: How the verdict names the margin that limits a pair (the engine's margin keys).
MARGIN_NAMES = {"m_v": "M_v", "m_tau_rated": "M_τ,rated", "m_tau_peak": "M_τ,peak",
                "m_tau_ube": "M_τ,ube", "m_t2max": "T2max", "m_t2n": "T2N", "m_n1max": "n1max",
                "m_n1n": "n1N", "m_envelope": "envelope", "m_i2t": "I²t", "m_thermal": "thermal"}


def pair_key(pds_id: str, tr_id: str) -> str:
    return f"{pds_id}/{tr_id}"


def feasibility_rows(table, catalog, pds: int | None = None) -> list[Row]:
    """One row per pair of the axis (of one PDS when `pds` is given), engine numbers only."""
    rows = []
    p_range = range(len(table.pds_ids)) if pds is None else (pds,)
    for p in p_range:
        for t, tr in enumerate(catalog.transmissions):
            feasible = bool(table.feasible[p, t])
            if feasible:
                verdict = Cell(1.0, "✓ feasible", "comfortable")
            elif not table.matchable[p, t]:
                verdict = Cell(0.0, "✗ no fit", "fail")
            else:
                limit = table.limiting(p, t)
                verdict = Cell(0.0, f"✗ {MARGIN_NAMES.get(limit, limit)}", "fail")
            cells = {
                "pds": Cell(table.pds_ids[p], table.pds_ids[p]),
                "tr": Cell(tr.id, tr.id),
                "ratio": raw_cell(tr.raw, "ratio", tr.ratio),
                "J_t": raw_cell(tr.raw, "J_t", tr.j_t),
                "efficiency": raw_cell(tr.raw, "efficiency", tr.efficiency),
                "k_m": number_cell(table.k_m[p, t]),
                "a_m_rms": number_cell(table.a_m_rms[p, t]),
                "a_m_peak": number_cell(table.a_m_peak[p, t]),
                "a_m_ube": number_cell(table.a_m_ube[p, t]),
                "m_v": margin_cell(table.m_v[p, t]),
                "m_tau_rated": margin_cell(table.m_tau_rated[p, t]),
                "m_tau_peak": margin_cell(table.m_tau_peak[p, t]),
                "m_tau_ube": margin_cell(table.m_tau_ube[p, t]),
                **{k: margin_cell(getattr(table, k)[p, t]) for k in E4_KEYS},
                "verdict": verdict,
            }
            rows.append(Row(pair_key(table.pds_ids[p], tr.id), cells, p, t, feasible))
    return rows


@dataclass(frozen=True)
class RowFilter:
    """What a sheet shows: feasible rows only, one PDS, a ratio range, a filter expression."""

    feasible_only: bool = False
    pds: str | None = None
    ratio_min: float | None = None
    ratio_max: float | None = None
    expression: Expression | None = None

    def cleared(self) -> "RowFilter":
        """No filter but the PDS a pairs sheet was opened on (what Esc leaves)."""
        return RowFilter(pds=self.pds)

    def keep(self, row: Row) -> bool:
        if self.feasible_only and not row.feasible:
            return False
        if self.pds is not None and row.cells["pds"].value != self.pds:
            return False
        ratio = row.cells["ratio"].value if "ratio" in row.cells else None
        if ratio is not None and self.ratio_min is not None and ratio < self.ratio_min:
            return False
        if ratio is not None and self.ratio_max is not None and ratio > self.ratio_max:
            return False
        return self.expression is None or self.expression.keep(row)

    def describe(self) -> str:
        parts = []
        if self.feasible_only:
            parts.append("feasible only")
        if self.pds:
            parts.append(f"PDS {self.pds}")
        if self.ratio_min is not None or self.ratio_max is not None:
            lo = "" if self.ratio_min is None else f"{self.ratio_min:g}"
            hi = "" if self.ratio_max is None else f"{self.ratio_max:g}"
            parts.append(f"i_t {lo}…{hi}")
        if self.expression is not None:
            parts.append(f"where {self.expression.text}")
        return ", ".join(parts)


def sort_rows(rows: list[Row], key: str, reverse: bool = False) -> list[Row]:
    """Rows ordered by one column's values (numbers numerically, NaN last, text alphabetically);
    stable, so sorting by one column then another orders ties by the first."""
    def order(row: Row):
        v = row.cells[key].value
        if isinstance(v, str):
            return (0, v.lower(), 0.0)
        return (1 if math.isnan(v) else 0, "", v)
    out = sorted(rows, key=order, reverse=reverse)
    if reverse:  # keep NaN last either way
        out = [r for r in out if not _is_nan(r.cells[key].value)] + \
              [r for r in out if _is_nan(r.cells[key].value)]
    return out


def _is_nan(v) -> bool:
    return isinstance(v, float) and math.isnan(v)


def parse_ratio_range(text: str) -> tuple[float | None, float | None]:
    """`5-12`, `5..12`, `>7`, `<12` or empty into (min, max); a `ValueError` if unreadable."""
    text = text.strip().replace("…", "..")
    if not text:
        return None, None
    if text.startswith(">"):
        return float(text[1:]), None
    if text.startswith("<"):
        return None, float(text[1:])
    for sep in ("..", "-", " "):
        if sep in text:
            lo, hi = (s.strip() for s in text.split(sep, 1))
            return (float(lo) if lo else None), (float(hi) if hi else None)
    v = float(text)
    return v, v
