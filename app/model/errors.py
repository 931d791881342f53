"""The one error type the loaders raise: it names the file, the place and what was expected."""

from __future__ import annotations

import reprlib
import unicodedata


class KaplaneError(Exception):
    """Bad input the user can act on: `file: where: expected ..., found ...`."""

    def __init__(self, source: str, where: str | None, expected: str, found: str | None = None):
        self.source = str(source)
        self.where = where
        self.expected = expected
        self.found = found
        super().__init__(str(self))

    def __str__(self) -> str:
        parts = [self.source]
        if self.where:
            parts.append(self.where)
        text = f"expected {self.expected}"
        if self.found is not None:
            text += f", found {self.found}"
        parts.append(text)
        return printable(": ".join(parts))


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxstring, _REPR.maxother = 3, 4, 4, 60, 60


def shorten(value: object, limit: int = 60) -> str:
    """A value as the user wrote it, cut to fit in one error line.

    Containers are shown through `reprlib`, so a huge or self-referencing YAML value (an alias
    bomb) costs a few elements, not its whole expansion.
    """
    if isinstance(value, str):
        text = f'"{value[:limit]}"'
    elif isinstance(value, int) and value.bit_length() > 200:
        text = f"an integer of {int(value.bit_length() * 0.30103) + 1} digits"
    else:
        text = _REPR.repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


#: Unicode categories that can drive a terminal or reorder a line: controls (ESC, newline),
#: format characters (bidi overrides) and line or paragraph separators.
CONTROL_CATEGORIES = ("Cc", "Cf", "Zl", "Zp")


def is_control(char: str) -> bool:
    """Whether `char` is a control, format or separator character (see `CONTROL_CATEGORIES`)."""
    return unicodedata.category(char) in CONTROL_CATEGORIES


def plain_text(source: str, where: str, text: str, lines: bool = False) -> str:
    """`text` when it holds no control character (line breaks and tabs allowed with `lines`)."""
    if any(is_control(c) and not (lines and c in "\n\t") for c in text):
        raise KaplaneError(source, where, "a text without control characters (terminal escape "
                           "sequences)" + (", line breaks aside" if lines else ""), shorten(text))
    return text


def printable(text: str) -> str:
    """`text` with control characters (terminal escape sequences, newlines) shown as escapes, so
    that user data printed to a terminal cannot drive it."""
    if text.isprintable():
        return text
    return "".join(c.encode("unicode_escape").decode("ascii") if is_control(c) else c
                   for c in text)


def article(word: str) -> str:
    """ "a" or "an" before `word`, for messages like "expected an inertia"."""
    return "an" if word[:1].lower() in "aeiou" else "a"
