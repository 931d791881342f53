"""The report's word wrap measures a few candidate lines, not each: the same lines as the plain
greedy loop that measures every one."""

import random

import pytest

from app.figures import report

WORDS = ["a", "word", "longerword", "x" * 30, "", "mid-size", "Ω", "η_r", "1.234", "N·m", "—"]


def greedy(text: str, size: float, width: float, weight: str) -> list[str]:
    """Word wrap as the report did it: each word added while the line still fits."""
    lines = []
    for raw in text.split("\n"):
        line = ""
        for word in raw.split(" "):
            candidate = f"{line} {word}" if line else word
            if line and report.text_width(candidate, size, weight) > width:
                lines.append(line)
                line = word
            else:
                line = candidate
        lines.append(line)
    return lines


def texts(count: int, seed: int) -> list[str]:
    """Random texts of the words above: runs of spaces, leading spaces, line breaks, a word
    wider than a line, the empty text."""
    rng = random.Random(seed)
    out = ["", " ", "\n", "word", "  a  b  ", "x" * 120]
    for n in range(count):
        text = " ".join(rng.choice(WORDS) for _ in range(rng.randint(1, 70)))
        out.append(("  " if n % 5 == 0 else "") + text + ("\n" + text if n % 7 == 0 else ""))
    return out


@pytest.mark.parametrize("size, width, weight", [(9.5, report.WIDTH, "normal"),
                                                 (13.0, 120.0, "bold"), (7.5, 40.0, "normal")])
def test_wrap_is_the_greedy_wrap(size, width, weight):
    for text in texts(40, int(width)):
        assert report.wrap(text, size, width, weight) == greedy(text, size, width, weight), text
