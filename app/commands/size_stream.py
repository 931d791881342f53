"""`kaplane size --format jsonl|csv`: every pair of every axis, one a line, written in chunks so
that memory stays flat however large the catalogue (polars formats each chunk: shortest
round-trip floats, as fast as the engine makes the pairs)."""

from __future__ import annotations

import os
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from typing import BinaryIO, Callable, Iterable

import numpy as np

from app.engine.evaluate import MARGIN_KEYS, PairTable
from app.engine.export import PAIR_VALUES, STREAM_KEYS, flat_index, limiting_codes, pair_order
from app.engine.study import AxisSizing

#: The columns of a pair read from the table's (P, T) arrays; the others come from its texts and
#: its transmissions' ratios.
FLAT_KEYS = (*PAIR_VALUES, *MARGIN_KEYS, "matchable", "feasible", "feasible_exact", "worst")
#: Pairs formatted at a time: large enough for polars to run at full speed, small enough that
#: the chunks in flight stay a few tens of MB.
CHUNK = 10_000
#: Threads gathering and formatting chunks at once: the machine's cores (polars formats a
#: chunk on one).
WORKERS = max(2, min(4, os.cpu_count() or 2))


def write_pairs(out: BinaryIO, axes: Iterable[Callable[[], AxisSizing]], ideal: bool,
                feasible_only: bool, sort: str, fmt: str) -> None:
    """Every pair of the axes, axis by axis in `sort` order, as JSON Lines (`fmt` "jsonl") or
    CSV with one header row ("csv"); a value that does not apply is null (JSON) or empty (CSV).
    Each of `axes` sizes one axis (`axis_makers`), called once the one before is written.

    `WORKERS` threads each gather a chunk's columns and format them (polars, mostly without the
    GIL); the chunks are written in order, with at most `WORKERS` in flight."""
    import polars as pl

    header = fmt == "csv"
    with ThreadPoolExecutor(max_workers=WORKERS) as workers:
        for make in axes:
            header = _write_axis(pl, out, workers, make().table(ideal), feasible_only, sort, fmt,
                                 header)
    if header:  # nothing to write but the header: still a valid, empty CSV
        out.write((",".join(STREAM_KEYS) + "\n").encode())
    out.flush()


def _write_axis(pl, out: BinaryIO, workers: ThreadPoolExecutor, table: PairTable,
                feasible_only: bool, sort: str, fmt: str, header: bool) -> bool:
    """The pairs of one table, `CHUNK` at a time, each chunk gathered and formatted by a worker;
    all of them written before it returns, so that the table can go. Whether a CSV header is
    still to be written.

    The table's (P, T) arrays are the columns of one polars frame, read flat without a copy: a
    chunk is one polars gather of its rows, then its texts and limiting keys, so that a worker
    spends its time in polars (without the GIL), not in one numpy call per column."""
    flat = pl.DataFrame({k: getattr(table, k).reshape(-1) for k in FLAT_KEYS})
    pds, trs, keys = (pl.Series(labels, dtype=pl.String)
                      for labels in (table.pds_ids, table.transmission_ids, MARGIN_KEYS))
    floats = pl.col(pl.Float64)

    def formatted(p: np.ndarray, t: np.ndarray, header: bool) -> _Pieces:
        rows = flat.select(pl.all().gather(flat_index(table, p, t)))
        limiting = limiting_codes([rows.get_column(k).to_numpy() for k in MARGIN_KEYS])
        frame = rows.with_columns(
            axis=pl.lit(table.axis, dtype=pl.String), pds=pds.gather(p),
            transmission=trs.gather(t), ratio=table.ratio[t], ideal=pl.lit(table.ideal),
            limiting=keys.gather(limiting),
        ).select(STREAM_KEYS).with_columns(
            pl.when(floats.is_finite()).then(floats).name.keep())  # NaN and ±inf: null
        buffer = _Pieces()
        if fmt == "csv":
            frame.write_csv(buffer, include_header=header)
        else:
            frame.write_ndjson(buffer)
        return buffer

    ps, ts = pair_order(table, feasible_only, sort)
    ahead: deque = deque()
    for start in range(0, len(ps), CHUNK):
        if len(ahead) == WORKERS:
            ahead.popleft().result().write_to(out)
        ahead.append(workers.submit(formatted, ps[start:start + CHUNK], ts[start:start + CHUNK],
                                    header))
        header = False
    while ahead:
        ahead.popleft().result().write_to(out)
    return header


class _Pieces:
    """What polars writes, kept as the bytes it hands over (no copy into a growing buffer)."""

    def __init__(self) -> None:
        self.pieces: list[bytes] = []

    def write(self, data: bytes) -> int:
        self.pieces.append(bytes(data))  # the very object when polars gives bytes
        return len(data)

    def flush(self) -> None:
        pass

    def write_to(self, out: BinaryIO) -> None:
        for piece in self.pieces:
            out.write(piece)
