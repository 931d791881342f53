"""How counts and figures read in the command line's output: "1 axis", "2 axes", "10,300"."""

from __future__ import annotations

import math


def plural(n: int, one: str, many: str | None = None) -> str:
    """"1 axis", "3 axes", "10,000 PDS": the count with its noun (`many` where "s" will not do)."""
    return f"{n:,} {one}" if n == 1 else f"{n:,} {many or one + 's'}"


def figure(value: float, digits: int = 3) -> str:
    """`value` to `digits` significant figures as format "g" gives them, except that numbers
    of more digits than that read in plain digits with thousands separators ("10,300", never
    "1.03e+04" for a speed)."""
    text = f"{value:.{digits}g}"
    rounded = float(text)
    return text if not math.isfinite(rounded) or abs(rounded) < 10 ** digits else f"{rounded:,.0f}"


def axis_label(name: str) -> str:
    """"axis x" for an axis named x, but "axis1" for one named axis1 (never "axis axis1")."""
    return name if name.lower().startswith("axis") else f"axis {name}"
