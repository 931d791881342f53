"""Large numeric CSVs (a recorded hour at 1 kHz is 3.6 M rows) read by polars' parser.

It serves plain tables only: ASCII, a header row after optional `#` comments and blank lines,
then one record a line with a number in every cell. Anything else (a comment or blank line
among the records, a short row, a cell that is not a number, non-ASCII bytes) returns None,
and the caller's per-line reader, which names the line of the fault, reads the file instead.
Measured on a 3.6 M-row, 4-column, 237 MB cycle (2 shared cores): polars 2.9-3.5 s and 366 MB,
pandas' C parser 1.6-3.5 s but 554 MB and a 0.9-1.2 s import, pyarrow.csv 4.7-5.3 s single
threaded (339 MB), numpy.loadtxt 25 s, the per-line reader over 30 s. All four agree with
Python's float() on every value. Polars is handed the records in pieces of `SCAN_CHUNK` bytes
that end at a line end, each parsed into the preallocated columns: given the whole file it held
a copy of it and of its parse, 422 MB for that hour (279 MB in pieces, as fast).
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Callable

import numpy as np

#: Files from this size on are tried with polars; smaller ones are quicker to read line by line
#: than to import it.
FAST_READ_BYTES = 4 << 20
#: Bytes scanned at a time for what the fast reader does not serve.
SCAN_CHUNK = 16 << 20


def read_plain_table(path: Path, check_header: Callable[[int, list[str]], None]
                     ) -> tuple[dict[str, np.ndarray], np.ndarray] | None:
    """The columns and the file line of every record of a plain numeric CSV, or None when the
    file is small or not plain (see the module). `check_header(line, names)` raises on a bad
    header, as the per-line reader would."""
    try:
        if path.stat().st_size < FAST_READ_BYTES:
            return None
        found = _scan(path)
    except OSError:
        return None
    if found is None:
        return None
    head_line, header_text, data_lines, pieces = found
    header = [h.strip() for h in next(csv.reader([header_text]))]
    check_header(head_line, header)
    import polars as pl

    schema = {h: pl.Float64 for h in header}
    columns = {h: np.empty(data_lines) for h in header}
    row = 0
    try:
        with path.open("rb") as f:
            for begin, end, newlines in pieces:
                f.seek(begin)
                chunk = f.read(end - begin) if end >= 0 else f.read()
                if end < 0 and not chunk.strip():  # blank lines after the last line end
                    break
                rows = min(newlines + (not chunk.endswith(b"\n")), data_lines - row)
                frame = pl.read_csv(chunk, has_header=False, schema=schema, n_rows=rows)
                if frame.height != rows or frame.null_count().sum_horizontal().item():
                    return None
                for h in header:
                    columns[h][row:row + rows] = frame.get_column(h).to_numpy()
                row += rows
    except Exception:  # noqa: BLE001 - any fault: the per-line reader names it
        return None
    if row != data_lines:
        return None
    return columns, np.arange(head_line + 1, head_line + 1 + data_lines)


def _scan(path: Path) -> tuple[int, str, int, list[tuple[int, int, int]]] | None:
    """(header line number, header text, number of records, pieces) of a plain table, or None:
    the whole file is read once in chunks for NUL, non-ASCII, `#` or lone CR after the header,
    and its line ends counted. The pieces (first byte, end byte or -1 for the file's end, line
    ends inside) split the records at the last line end of each chunk: polars parses one at a
    time, so that memory holds one piece and the columns, not the whole file and its parse."""
    head_line, header, records, tail, offset = 0, None, 0, b"", 0
    pieces: list[tuple[int, int, int]] = []
    begin = newlines = 0
    with path.open("rb") as f:
        while chunk := f.read(SCAN_CHUNK):
            size = len(chunk)
            if b"\x00" in chunk or not chunk.isascii():
                return None
            if header is None:
                head_line, header, chunk = _header(chunk)
                if header is None:
                    return None
                begin = size - len(chunk)
            if b"#" in chunk or _lone_cr(tail, chunk):
                return None
            count = _line_ends(chunk)
            records += count
            newlines += count
            if count:
                end = offset + size - (len(chunk) - chunk.rfind(b"\n") - 1)
                pieces.append((begin, end, newlines))
                begin, newlines = end, 0
            tail = chunk[-256:] if len(chunk) >= 256 else (tail + chunk)[-256:]
            offset += size
    if tail.endswith(b"\r"):
        return None
    if begin < offset:
        pieces.append((begin, -1, 0))  # the last line, without a line end
    end = tail.rstrip()
    records += 1 if end and not tail[len(end):].count(b"\n") else 0  # last line without \n
    records -= max(tail[len(end):].count(b"\n") - 1, 0)              # blank lines at the end
    return head_line, header, records, pieces


def _line_ends(chunk: bytes) -> int:
    """How many LF bytes `chunk` holds (numpy counts them 3x quicker than `bytes.count`)."""
    return int(np.count_nonzero(np.frombuffer(chunk, dtype=np.uint8) == ord("\n")))


def _lone_cr(before: bytes, chunk: bytes) -> bool:
    """Whether `chunk` (after `before`) has a CR that does not end a CRLF line end; a CR at its
    very end is judged with the next chunk."""
    if before.endswith(b"\r") and not chunk.startswith(b"\n"):
        return True
    return b"\r" in chunk and (chunk.count(b"\r") - chunk.count(b"\r\n")
                               - chunk.endswith(b"\r")) > 0


def _header(chunk: bytes) -> tuple[int, str | None, bytes]:
    """The header's line number and text, and the chunk after it; None when the first chunk
    has none (a file of comments), which the per-line reader reports."""
    start, number = 0, 0
    while (end := chunk.find(b"\n", start)) >= 0:
        number += 1
        line = chunk[start:end].rstrip(b"\r").decode("ascii")
        start = end + 1
        if line.strip() and not line.lstrip().startswith("#"):
            return number, line, chunk[start:]
    return number, None, b""
