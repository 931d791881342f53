"""Payload sensitivity of the driven-equipment curves (paper Figs 14-16): one panel per cycle
(e.g. 0, 2, 4 kg), solid with the static load (mixed), dashed with the dynamic part alone."""

from __future__ import annotations

from typing import Sequence

import numpy as np

from app.engine.plane import driven_curves, optima
from app.engine.study import study_stats
from app.model.cycle import LoadCycle
from app.model.errors import KaplaneError
from app.plots.labels import K_LABEL, without_legend
from app.plots.ratios import A_LABEL, CURVES
from app.plots.spec import FigureSpec, Panel, Series

GRID_POINTS = 300


def payload_label(cycle: LoadCycle) -> str:
    """The payload a cycle was made for (its manifest's `payload`), else its name."""
    payload = cycle.meta.get("payload")
    if isinstance(payload, (int, float)) and not isinstance(payload, bool):
        return f"{payload:g} kg"
    return str(payload) if isinstance(payload, str) and payload else cycle.name


def payload_figure(cycles: Sequence[LoadCycle], axes: tuple[str, ...] | None = None) -> FigureSpec:
    """Rows: axes; columns: the cycles, in the order given; one K range and A range per row."""
    names = axes or cycles[0].axis_names
    for cycle in cycles:
        missing = [n for n in names if n not in cycle.axis_names]
        if missing:
            raise KaplaneError(cycle.name, "axes", "the axes " + ", ".join(names),
                               "no axis " + ", ".join(missing))
    panels = []
    static_missing = []
    per_cycle = [dict(zip(c.axis_names, study_stats(c))) for c in cycles]
    for row, name in enumerate(names):
        stats = [(s[name].mixed, s[name].dynamic) for s in per_cycle]
        ks = [o for s in stats for part in s if part is not None
              for o in (optima(part).k_opt_rms, optima(part).k_opt_peak)]
        ks = np.array([k for k in ks if np.isfinite(k) and k > 0])
        if not ks.size:
            raise KaplaneError(cycles[0].name, f"axis {name}", "a cycle with both torque and "
                               "acceleration, whose curves have a finite optimum K to centre on",
                               "none")
        k = np.geomspace(ks.min() / 8.0, ks.max() * 8.0, GRID_POINTS)
        row_series = []
        for cycle, (mixed, dynamic) in zip(cycles, stats):
            series = []
            for part, style, what in ((mixed, "solid", "mixed"), (dynamic, "dashed", "dynamic")):
                if part is None:
                    static_missing.append(f"{cycle.name}:{name}")
                    continue
                c = driven_curves(part, k)
                series += [Series(k, getattr(c, key), f"{label} {what}", colour, style,
                                  key=f"{name}.{key}.{what}") for key, label, colour in CURVES]
            row_series.append(series)
        minima = [float(np.min(s.y)) for series in row_series for s in series]
        ylim = (min(minima) / 1.5, max(minima) * 8.0)  # one A range per row, to compare payloads
        row_panels = [Panel(f"{name}, {payload_label(cycle)}", K_LABEL, A_LABEL, "log", "log",
                            (float(k[0]), float(k[-1])), ylim, series=tuple(series))
                      for cycle, series in zip(cycles, row_series)]
        panels += [p if row == 0 and col == 0 else without_legend(p)
                   for col, p in enumerate(row_panels)]
    notes = ["solid: mixed load (dynamic + static); dashed: the dynamic part alone (τ_l − τ_l,static)"]
    if static_missing:
        notes.append("no static torque given, so no dynamic-only curve: " + ", ".join(static_missing))
    return FigureSpec("Payload sensitivity of the driven-equipment curves", tuple(panels),
                      rows=len(names), cols=len(cycles), notes=tuple(notes))
