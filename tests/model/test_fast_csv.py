"""The fast reader of large cycle CSVs gives what the per-line reader gives, or steps aside."""

from pathlib import Path

import numpy as np
import pytest

from app.model import fast_csv
from app.model.cycle import read_csv_table
from app.model.errors import KaplaneError

HEAD = "t,x.omega,x.tau\n"
ROWS = "".join(f"{k * 0.001!r},{float(np.sin(k) * 30)!r},{float(np.cos(k) / 3)!r}\n" for k in range(200))
PLAIN = {
    "plain": HEAD + ROWS,
    "comments and blank lines first": "# made by hand\n\n  # again\n" + HEAD + ROWS,
    "crlf": (HEAD + ROWS).replace("\n", "\r\n"),
    "no final newline": HEAD + ROWS.rstrip("\n"),
    "blank lines at the end": HEAD + ROWS + "\n\n",
    "quoted numbers": HEAD + ROWS.replace("0.001,", '"0.001",'),
    "exponents and signs": HEAD + "0,1e-3,-2.5E+2\n1,+3.,.5\n" + ROWS[ROWS.index("\n", 30) + 1:],
}
ODD = {
    "a comment among the records": HEAD + ROWS + "# late\n" + ROWS,
    "a blank line among the records": HEAD + ROWS + "\n" + ROWS,
    "a line of spaces among the records": HEAD + ROWS + "   \n" + ROWS,
    "a short row": HEAD + ROWS + "1,2\n",
    "a long row": HEAD + ROWS + "1,2,3,4\n",
    "an empty cell": HEAD + ROWS + "1,,3\n",
    "a word": HEAD + ROWS + "1,NA,3\n",
    "nan": HEAD + ROWS + "1,nan,3\n",
    "inf": HEAD + ROWS + "1,inf,3\n",
    "spaces around a number": HEAD + ROWS + "1, 2 ,3\n",
    "an underscore": HEAD + ROWS + "1,2_0,3\n",
    "a lone CR": HEAD + ROWS + "1,2,3\r4,5,6\n",
    "a BOM": "\ufeff" + HEAD + ROWS,
    "non-ASCII in a comment": "# π\n" + HEAD + ROWS,
    "no t column": "x,y\n" + ROWS,
    "a column twice": "t,a,a\n" + ROWS,
    "an empty column name": "t,,b\n" + ROWS,
    "only a header": HEAD,
    "only comments": "# nothing\n",
}


@pytest.fixture(autouse=True, params=[fast_csv.SCAN_CHUNK, 97], ids=["one piece", "97-byte pieces"])
def every_file_is_large(monkeypatch, request):
    """Every file is read by polars, whole or in pieces that end mid-line (records span them)."""
    monkeypatch.setattr(fast_csv, "FAST_READ_BYTES", 0)
    monkeypatch.setattr(fast_csv, "SCAN_CHUNK", request.param)


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "cycle.csv"
    path.write_bytes(text.encode("utf-8"))
    return path


def per_line(path: Path):
    """The per-line reader's answer: (columns, lines), or the error's text."""
    try:
        return read_csv_table(path, path.read_bytes().decode("utf-8-sig"))
    except KaplaneError as exc:
        return str(exc)


def fast(path: Path):
    try:
        return read_csv_table(path)
    except KaplaneError as exc:
        return str(exc)


def same(a, b) -> bool:
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    (ca, la), (cb, lb) = a, b
    return (list(ca) == list(cb) and all(np.array_equal(ca[k], cb[k], equal_nan=True) for k in ca)
            and np.array_equal(la, lb))


@pytest.mark.parametrize("name", PLAIN)
def test_plain_tables_are_read_fast_and_the_same(tmp_path, name):
    path = write(tmp_path, PLAIN[name])
    assert fast_csv.read_plain_table(path, lambda line, names: None) is not None
    assert same(fast(path), per_line(path))


@pytest.mark.parametrize("name", ODD)
def test_anything_else_gets_the_per_line_answer(tmp_path, name):
    path = write(tmp_path, ODD[name])
    assert same(fast(path), per_line(path))


def test_every_value_reads_as_pythons_float(tmp_path):
    rng = np.random.default_rng(3)
    cells = [f"{m}e{e}" for m, e in zip(rng.integers(1, 10 ** 17, 3000), rng.integers(-30, 30, 3000))]
    cells += [repr(float(v)) for v in rng.normal(size=3000) * 10.0 ** rng.integers(-9, 9, 3000)]
    path = write(tmp_path, "t,x\n" + "".join(f"{k},{c}\n" for k, c in enumerate(cells)))
    cols, lines = read_csv_table(path)
    assert cols["x"].tolist() == [float(c) for c in cells]
    assert lines.tolist() == list(range(2, len(cells) + 2))


def test_small_files_take_the_per_line_reader(tmp_path, monkeypatch):
    monkeypatch.setattr(fast_csv, "FAST_READ_BYTES", 1 << 20)
    assert fast_csv.read_plain_table(write(tmp_path, PLAIN["plain"]), lambda *a: None) is None


@pytest.mark.parametrize("name", ["plain", "no final newline", "blank lines at the end"])
def test_records_longer_than_a_piece(tmp_path, monkeypatch, name):
    """Pieces of 20 bytes: the header fits in the first, most later ones hold no line end, so a
    record spans several and a piece ends only where a chunk holds one."""
    monkeypatch.setattr(fast_csv, "SCAN_CHUNK", 20)
    path = write(tmp_path, PLAIN[name])
    assert fast_csv.read_plain_table(path, lambda line, names: None) is not None
    assert same(fast(path), per_line(path))
