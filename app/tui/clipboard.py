"""What `C` copies: a plain-text summary of a pair on the current axis, made of the pairs
sheet's own cells (so it says what the sheet says, in the same digits)."""

from __future__ import annotations

from app.tui.sheets import FEASIBILITY_COLUMNS, feasibility_rows


def pair_summary(session, p: int, t: int) -> str:
    """"PDS4 + G9 on axis1 (real transmissions, power-flow)" then one "label  text" line per
    column of the pairs sheet."""
    s = session
    row = feasibility_rows(s.table(), s.catalog, p)[t]
    head = (f"{row.cells['pds'].text} + {row.cells['tr'].text} on {s.axis_name} "
            f"({'ideal' if s.ideal else 'real'} transmissions, efficiency {s.mode}, "
            f"cycle {s.variant.label})")
    width = max(len(c.label) for c in FEASIBILITY_COLUMNS)
    return "\n".join([head] + [f"{c.label:<{width}}  {row.cells[c.key].text}"
                               for c in FEASIBILITY_COLUMNS if c.key not in ("pds", "tr")])
