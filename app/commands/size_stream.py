"""`kaplane size --format jsonl|csv`: every pair of every axis, one a line, written in chunks so
that memory stays flat however large the catalogue (polars formats each chunk: shortest
round-trip floats, as fast as the engine makes the pairs)."""

from __future__ import annotations

import io
import os
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from typing import BinaryIO, Callable, Iterable

import numpy as np

from app.engine.evaluate import MARGIN_KEYS, PairTable
from app.engine.export import STREAM_KEYS, Labels, pair_columns, pair_order
from app.engine.study import AxisSizing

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

    `WORKERS` threads each gather a chunk's columns and format them (numpy and polars mostly
    without the GIL); the chunks are written in order, with at most `WORKERS` in flight."""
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
    still to be written."""
    def formatted(p: np.ndarray, t: np.ndarray, header: bool) -> io.BytesIO:
        cols = pair_columns(table, p, t)
        frame = pl.DataFrame({k: _column(cols[k], texts) for k in STREAM_KEYS}).with_columns(
            pl.when(floats.is_finite()).then(floats).name.keep())  # NaN and ±inf: null
        buffer = io.BytesIO()
        if fmt == "csv":
            frame.write_csv(buffer, include_header=header)
        else:
            frame.write_ndjson(buffer)
        return buffer

    floats = pl.col(pl.Float64)
    # each label list as a polars Series, made once, which the workers gather from
    texts = {labels: pl.Series(labels, dtype=pl.String)
             for labels in (table.pds_ids, table.transmission_ids, (table.axis,), MARGIN_KEYS)}
    ps, ts = pair_order(table, feasible_only, sort)
    ahead: deque = deque()
    for start in range(0, len(ps), CHUNK):
        if len(ahead) == WORKERS:
            out.write(ahead.popleft().result().getbuffer())
        ahead.append(workers.submit(formatted, ps[start:start + CHUNK], ts[start:start + CHUNK],
                                    header))
        header = False
    while ahead:
        out.write(ahead.popleft().result().getbuffer())
    return header


def _column(values: np.ndarray | Labels, texts: dict):
    """One column for the frame: texts gathered by polars from their labels (`texts` holds the
    Series of each label list), anything else as it is."""
    return texts[values.texts].gather(values.codes) if isinstance(values, Labels) else values
