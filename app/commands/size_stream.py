"""`kaplane size --format jsonl|csv`: every pair of every axis, one a line, written in chunks so
that memory stays flat however large the catalogue (polars formats each chunk: shortest
round-trip floats, as fast as the engine makes the pairs)."""

from __future__ import annotations

import io
from concurrent.futures import ThreadPoolExecutor
from typing import BinaryIO

import numpy as np

from app.engine.export import STREAM_KEYS, Labels, pair_columns, pair_order
from app.engine.study import AxisSizing

#: Pairs formatted at a time: large enough for polars to run at full speed, small enough that
#: a chunk's columns stay a few tens of MB.
CHUNK = 20_000


def write_pairs(out: BinaryIO, axes: list[AxisSizing], ideal: bool, feasible_only: bool,
                sort: str, fmt: str) -> None:
    """Every pair of `axes`, axis by axis in `sort` order, as JSON Lines (`fmt` "jsonl") or CSV
    with one header row ("csv"); a value that does not apply is null (JSON) or empty (CSV).

    A worker thread formats and writes each chunk while the next one's columns are gathered
    (polars formats without holding the GIL); chunks are written in order, one at a time."""
    import polars as pl

    def write(frame, header: bool) -> None:
        buffer = io.BytesIO()
        if fmt == "csv":
            frame.write_csv(buffer, include_header=header)
        else:
            frame.write_ndjson(buffer)
        out.write(buffer.getbuffer())

    header = fmt == "csv"
    with ThreadPoolExecutor(max_workers=1) as worker:
        pending = None
        for a in axes:
            table = a.table(ideal)
            ps, ts = pair_order(table, feasible_only, sort)
            for start in range(0, len(ps), CHUNK):
                cols = pair_columns(table, ps[start:start + CHUNK], ts[start:start + CHUNK])
                frame = pl.DataFrame({k: _column(pl, cols[k]) for k in STREAM_KEYS},
                                     nan_to_null=True)
                if pending is not None:
                    pending.result()  # the previous chunk is out (or its error is raised here)
                pending = worker.submit(write, frame, header)
                header = False
        if pending is not None:
            pending.result()
    if header:  # nothing to write but the header: still a valid, empty CSV
        out.write((",".join(STREAM_KEYS) + "\n").encode())
    out.flush()


def _column(pl, values: np.ndarray | Labels):
    """One column for the frame: texts gathered by polars from their few labels, floats with
    ±inf as NaN (which the frame turns into null), anything else as it is."""
    if isinstance(values, Labels):
        return pl.Series(values.texts, dtype=pl.String).gather(values.codes)
    if values.dtype.kind != "f":
        return values
    return np.where(np.isfinite(values), values, np.nan)
