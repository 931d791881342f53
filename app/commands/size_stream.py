"""`kaplane size --format jsonl|csv`: every pair of every axis, one a line, written in chunks so
that memory stays flat however large the catalogue (polars formats each chunk: shortest
round-trip floats, as fast as the engine makes the pairs)."""

from __future__ import annotations

import io
import os
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from typing import BinaryIO, Callable, Iterable, Iterator

import numpy as np

from app.engine.evaluate import PairTable
from app.engine.export import STREAM_KEYS, Labels, pair_columns, pair_order
from app.engine.study import AxisSizing

#: Pairs formatted at a time: large enough for polars to run at full speed, small enough that
#: a chunk's columns stay a few tens of MB.
CHUNK = 20_000
#: Threads formatting chunks at once: the machine's cores (polars formats a chunk on one).
WORKERS = max(2, min(4, os.cpu_count() or 2))


def write_pairs(out: BinaryIO, axes: Iterable[Callable[[], AxisSizing]], ideal: bool,
                feasible_only: bool, sort: str, fmt: str) -> None:
    """Every pair of the axes, axis by axis in `sort` order, as JSON Lines (`fmt` "jsonl") or
    CSV with one header row ("csv"); a value that does not apply is null (JSON) or empty (CSV).
    Each of `axes` sizes one axis (`axis_makers`), called once the one before is written.

    `WORKERS` threads format chunks while the next ones' columns are gathered (polars formats
    one chunk on one core, without holding the GIL); the chunks are written in order, with at
    most `WORKERS` of them formatted ahead."""
    import polars as pl

    def formatted(frame, header: bool) -> io.BytesIO:
        buffer = io.BytesIO()
        if fmt == "csv":
            frame.write_csv(buffer, include_header=header)
        else:
            frame.write_ndjson(buffer)
        return buffer

    header = fmt == "csv"
    texts: dict[tuple[str, ...], object] = {}  # each label list as a polars Series, made once
    with ThreadPoolExecutor(max_workers=WORKERS) as workers:
        ahead: deque = deque()
        for frame in _frames(pl, axes, ideal, feasible_only, sort, texts):
            if len(ahead) == WORKERS:
                out.write(ahead.popleft().result().getbuffer())
            ahead.append(workers.submit(formatted, frame, header))
            header = False
        while ahead:
            out.write(ahead.popleft().result().getbuffer())
    if header:  # nothing to write but the header: still a valid, empty CSV
        out.write((",".join(STREAM_KEYS) + "\n").encode())
    out.flush()


def _frames(pl, axes: Iterable[Callable[[], AxisSizing]], ideal: bool, feasible_only: bool,
            sort: str, texts: dict) -> Iterator:
    """The chunks of every axis in turn as polars frames; an axis is sized when its first chunk
    is asked for and let go after its last."""
    for make in axes:
        yield from _axis_frames(pl, make().table(ideal), feasible_only, sort, texts)


def _axis_frames(pl, table: PairTable, feasible_only: bool, sort: str, texts: dict) -> Iterator:
    """The pairs of one table in `sort` order, `CHUNK` at a time, as polars frames."""
    ps, ts = pair_order(table, feasible_only, sort)
    for start in range(0, len(ps), CHUNK):
        cols = pair_columns(table, ps[start:start + CHUNK], ts[start:start + CHUNK])
        yield pl.DataFrame({k: _column(pl, cols[k], texts) for k in STREAM_KEYS},
                           nan_to_null=True)


def _column(pl, values: np.ndarray | Labels, texts: dict):
    """One column for the frame: texts gathered by polars from their labels (`texts` keeps the
    Series of each label list), floats with ±inf as NaN (which the frame turns into null),
    anything else as it is."""
    if isinstance(values, Labels):
        if values.texts not in texts:
            texts[values.texts] = pl.Series(values.texts, dtype=pl.String)
        return texts[values.texts].gather(values.codes)
    if values.dtype.kind != "f" or not np.isinf(values).any():
        return values
    return np.where(np.isfinite(values), values, np.nan)
