"""Filter expressions for the sheets (`F`): `axis2.worst >= 1.2 and ratio <= 12`,
`pds == PDS4 or not feasible`, `verdict ~ T2max`. A small parser of our own (never `eval`):
comparisons of a column with a number or a word, joined by `and`, `or`, `not` and parentheses.
Columns are named by key or by label (case ignored); a bad expression is a `FilterError` that
says where and what was expected.

Pure Python, no Textual: the sheets' rows are filtered with `Expression.keep`.
"""

from __future__ import annotations

import math
import operator
import re
from dataclasses import dataclass
from typing import Callable, Sequence

from app.tui.sheets import Column, Row

#: Comparison operators; `~` is "the cell's text contains".
OPERATORS: dict[str, Callable] = {"<=": operator.le, ">=": operator.ge, "!=": operator.ne,
                                  "==": operator.eq, "=": operator.eq, "<": operator.lt,
                                  ">": operator.gt, "~": None}
KEYWORDS = ("and", "or", "not")
#: The row flag a bare `feasible` names (a feasible pair; a PDS serving every axis).
FLAG = "feasible"
_TOKEN = re.compile(r"\s*(?:(?P<op><=|>=|!=|==|=|<|>|~)|(?P<paren>[()])|"
                    r"(?P<quoted>\"[^\"]*\"|'[^']*')|(?P<word>[^\s()<>=!~\"']+))")


class FilterError(ValueError):
    """A filter expression that cannot be read: the message names the place and the fault."""


@dataclass(frozen=True)
class _Token:
    kind: str          # "op" | "paren" | "quoted" | "word"
    text: str
    at: int            # character offset, for the message


@dataclass(frozen=True)
class Comparison:
    column: Column
    op: str
    value: float | str

    def keep(self, row: Row) -> bool:
        cell = row.cells.get(self.column.key)
        if cell is None:
            return False
        if self.op == "~":
            return str(self.value).lower() in cell.text.lower()
        if isinstance(self.value, str):
            return OPERATORS[self.op](str(cell.value).lower(), self.value.lower())
        v = cell.value
        return not isinstance(v, str) and not math.isnan(v) and OPERATORS[self.op](v, self.value)


@dataclass(frozen=True)
class Flag:
    def keep(self, row: Row) -> bool:
        return row.feasible


@dataclass(frozen=True)
class Not:
    inner: object

    def keep(self, row: Row) -> bool:
        return not self.inner.keep(row)


@dataclass(frozen=True)
class Join:
    op: str            # "and" | "or"
    parts: tuple

    def keep(self, row: Row) -> bool:
        test = all if self.op == "and" else any
        return test(p.keep(row) for p in self.parts)


@dataclass(frozen=True)
class Expression:
    """A parsed filter: its text (for the status line) and the tree that tests a row."""

    text: str
    tree: object

    def keep(self, row: Row) -> bool:
        return self.tree.keep(row)


def _tokens(text: str) -> list[_Token]:
    out, at = [], 0
    while at < len(text):
        if text[at:].strip() == "":
            break
        m = _TOKEN.match(text, at)
        if m is None or m.end() == at:
            raise FilterError(f"unexpected {text[at:].strip()[0]!r} at character {at + 1}")
        kind = m.lastgroup
        out.append(_Token(kind, m.group(kind), m.start(kind)))
        at = m.end()
    return out


def column_names(columns: Sequence[Column]) -> dict[str, Column]:
    """Every name a column answers to: its key and its label without spaces, lower case."""
    names: dict[str, Column] = {}
    for c in columns:
        names.setdefault(c.key.lower(), c)
        if " " not in c.label:
            names.setdefault(c.label.lower(), c)
    return names


class _Parser:
    def __init__(self, text: str, columns: Sequence[Column]) -> None:
        self.text, self.tokens, self.i = text, _tokens(text), 0
        self.names = column_names(columns)

    def peek(self) -> _Token | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> _Token:
        token = self.peek()
        if token is None:
            raise FilterError("the expression ends too soon: a comparison is missing at the end")
        self.i += 1
        return token

    def is_word(self, word: str) -> bool:
        token = self.peek()
        return token is not None and token.kind == "word" and token.text.lower() == word

    def join(self, op: str, lower: Callable) -> object:
        parts = [lower()]
        while self.is_word(op):
            self.i += 1
            parts.append(lower())
        return parts[0] if len(parts) == 1 else Join(op, tuple(parts))

    def either(self) -> object:
        return self.join("or", self.both)

    def both(self) -> object:
        return self.join("and", self.factor)

    def factor(self) -> object:
        if self.is_word("not"):
            self.i += 1
            return Not(self.factor())
        token = self.take()
        if token.text == "(":
            inner = self.either()
            close = self.peek()
            if close is None or close.text != ")":
                raise FilterError(f"a ')' is missing for the '(' at character {token.at + 1}")
            self.i += 1
            return inner
        if token.kind != "word" or token.text.lower() in KEYWORDS:
            raise FilterError(f"expected a column name at character {token.at + 1}, "
                              f"found {token.text!r}")
        if token.text.lower() == FLAG and (self.peek() is None or self.peek().kind != "op"):
            return Flag()
        column = self.names.get(token.text.lower())
        if column is None:
            known = ", ".join(sorted(self.names)[:12])
            raise FilterError(f"unknown column {token.text!r} at character {token.at + 1} "
                              f"(columns: {known} …)")
        op = self.take()
        if op.kind != "op":
            raise FilterError(f"expected a comparison (< <= > >= == != ~) after {token.text!r}, "
                              f"found {op.text!r}")
        value = self.take()
        if value.kind not in ("word", "quoted"):
            raise FilterError(f"expected a value after {op.text!r}, found {value.text!r}")
        return Comparison(column, op.text, self.value(column, op.text, value))

    @staticmethod
    def value(column: Column, op: str, token: _Token) -> float | str:
        text = token.text[1:-1] if token.kind == "quoted" else token.text
        if op == "~" or not column.numeric:
            return text
        try:
            return float(text)
        except ValueError:
            raise FilterError(f"{column.key} holds numbers: expected a number after {op!r}, "
                              f"found {text!r}") from None


def parse_filter(text: str, columns: Sequence[Column]) -> Expression | None:
    """The expression in `text` over these columns (None for an empty text)."""
    if not text.strip():
        return None
    parser = _Parser(text, columns)
    tree = parser.either()
    rest = parser.peek()
    if rest is not None:
        raise FilterError(f"expected 'and' or 'or' at character {rest.at + 1}, found {rest.text!r}")
    return Expression(text.strip(), tree)
