"""The K–A plane (paper Figs 2 and 17): driven-equipment curves, PDS points, the grey
non-acceptability region, blue feasibility arcs, red ideal-ratio points, cyan non-ideal points,
and purple dashed curves of the dynamic part alone when the cycle gives the static torque.

Every number comes from the engine: the curves from `plane.driven_curves` (16)-(18), (21), E1;
the PDS points and intervals from `PdsAnalysis` (8)-(10), (30)-(34); the pair points from the
ideal and real `PairTable`s (12), (14)-(15).
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from app.engine.plane import driven_curves
from app.engine.study import AxisSizing, Sizing
from app.plots.choice import Pick, pds_index, pick_axes, pick_pair
from app.plots.labels import A_PEAK_LABEL, A_RMS_LABEL, K_LABEL, axis_color, without_legend
from app.plots.spec import FigureSpec, Markers, Panel, Polygon, RefLine, Series

GRID_POINTS = 400
ARC_POINTS = 120
#: Catalogues with more PDS than this name only the chosen one on the plane.
LABELLED_PDS = 10


def k_grid(a: AxisSizing, extra: np.ndarray = np.empty(0)) -> np.ndarray:
    """Kinetic factors spanning the optima, every PDS's K_pds,max and `extra` points, with the
    optima themselves on the grid so the curves' minima are drawn exactly."""
    o = a.optima
    opt = np.array([o.k_opt_rms, o.k_opt_peak, o.k_opt_ube])
    marks = np.concatenate((opt, a.pds.k_pds_max, extra))
    marks = marks[np.isfinite(marks) & (marks > 0)]
    grid = np.geomspace(marks.min() / 4.0, marks.max() * 2.0, GRID_POINTS)
    return np.union1d(grid, opt[np.isfinite(opt) & (opt > 0)])


def a_limits(values: np.ndarray) -> tuple[float, float]:
    """A log-axis range around the finite positive values, a little wider on each side."""
    v = values[np.isfinite(values) & (values > 0)]
    return float(v.min() / 1.8), float(v.max() * 1.8)


def region(k: np.ndarray, a: np.ndarray, floor: float) -> Polygon:
    """Non-acceptability region: points (K, A) whose lower-left quadrant holds no point of the
    curve, i.e. below the running minimum of A(K') over K' ≤ K (paper Fig. 2, grey)."""
    bound = np.minimum.accumulate(a)
    return Polygon(np.concatenate((k, [k[-1], k[0]])), np.concatenate((bound, [floor, floor])),
                   "non-acceptable", "grey", 0.35)


def arc(a: AxisSizing, lo: float, hi: float, which: str, label: str) -> tuple[Series, ...]:
    """The feasibility arc: the curve `which` over [lo, hi] (empty when the interval is)."""
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        return ()
    lo = max(lo, hi * 1e-6)  # a load without torque is feasible down to K = 0: not on a log axis
    curves = driven_curves(a.stats, np.geomspace(lo, hi, ARC_POINTS))
    return (Series(curves.k, getattr(curves, which), label, "blue", width=3.5, key=f"arc.{which}"),)


def dynamic_series(a: AxisSizing, k: np.ndarray, which: str, label: str) -> tuple[Series, ...]:
    """The curve `which` of the dynamic part of the load alone (τ_l − τ_l,static), dashed as in
    the paper's Figs 14-16 (purple: apart from the grey region); none without a static torque."""
    if a.dynamic is None:
        return ()
    curve = getattr(driven_curves(a.dynamic, k), which)
    return (Series(k, curve, label, "purple", "dashed", 1.0, key=f"{a.name}.{which}.dynamic"),)


def pds_points(sizing: Sizing, a: AxisSizing, which: str, chosen: int | None) -> tuple[Markers, ...]:
    """P_pds,rated or P_pds,max of every PDS in black, the chosen one ringed; a large catalogue
    names only the chosen PDS, so the names stay readable."""
    ids = tuple(p.id for p in sizing.catalog.pds)
    y = a.pds.a_pds_rated if which == "rated" else a.pds.a_pds_max
    texts = ids if len(ids) <= LABELLED_PDS else tuple(
        name if i == chosen else "" for i, name in enumerate(ids))
    out = [Markers(a.pds.k_pds_max, y, f"P_pds,{which}", "black", "s", 5.0, texts, ids)]
    if chosen is not None:
        out.append(Markers(a.pds.k_pds_max[[chosen]], y[[chosen]], "", "black", "s", 5.0,
                           keys=(ids[chosen],), highlight=True))
    return tuple(out)


def ratio_points(sizing: Sizing, a: AxisSizing, pick: Pick, which: str) -> tuple[Markers, ...]:
    """Red ideal points of the chosen PDS at every matchable catalogue ratio, labelled with the
    ratio; the cyan non-ideal point of the chosen transmission."""
    ideal, real, p, t = a.ideal, a.real, pick.p, pick.t
    ok = np.nonzero(ideal.matchable[p])[0]
    trs = sizing.catalog.transmissions
    ratios = [f"{trs[j].ratio:g}" for j in ok]
    texts = tuple(r if r not in ratios[:n] else "" for n, r in enumerate(ratios))  # each once
    red = Markers(ideal.k_m[p, ok], getattr(ideal, which)[p, ok], "ideal ratios", "red", "o", 5.0,
                  texts, tuple(trs[j].id for j in ok))
    cyan = Markers(real.k_m[[p], [t]], getattr(real, which)[[p], [t]],
                   "non-ideal (chosen gearbox)", "cyan", "D", 6.0, keys=(trs[t].id,))
    return red, cyan


def quadrant(a: AxisSizing, p: int, which: str) -> tuple[RefLine, ...]:
    """The chosen PDS's admissibility quadrant: K ≤ K_pds,max, A ≤ A_pds (dotted)."""
    y = a.pds.a_pds_rated[p] if which == "rated" else a.pds.a_pds_max[p]
    return (RefLine("x", float(a.pds.k_pds_max[p]), "", "black", "dotted"),
            RefLine("y", float(y), "chosen PDS limits", "black", "dotted"))


def axis_panels(sizing: Sizing, a: AxisSizing, pick: Pick, legend: bool = True) -> tuple[Panel, Panel]:
    """The RMS and peak panels of one axis with the chosen pair (paper Fig. 2); without
    `legend` the artists carry no labels (the figure's first row explains them)."""
    p = pick.p
    k = k_grid(a, a.ideal.k_m[p])
    c = driven_curves(a.stats, k)
    pds = a.pds
    rms_arc = arc(a, pds.k_min_rms[p], min(pds.k_max_rms[p], pds.k_pds_max[p]), "a_m_rms",
                  "feasible arc (chosen PDS)")
    peak_arc = arc(a, pds.k_min_peak[p], min(pds.k_max_peak[p], pds.k_pds_max[p]), "a_m_peak",
                   "feasible arc (chosen PDS)")
    ids = (pick.p, pick.t)
    rms_points = ratio_points(sizing, a, pick, "a_m_rms")
    peak_points = ratio_points(sizing, a, pick, "a_m_peak")
    rms_dynamic = dynamic_series(a, k, "a_m_rms", "A_m,rms dynamic only")
    peak_dynamic = dynamic_series(a, k, "a_m_peak", "A_m,peak dynamic only")
    # the A range holds the PDS points, the curve's minimum, the chosen pair and the minimum
    # of the dynamic-only curve
    ylo_r, yhi_r = a_limits(np.concatenate((pds.a_pds_rated, [a.optima.a_rms_min],
                                            [a.real.a_m_rms[ids]],
                                            [np.min(s.y) for s in rms_dynamic])))
    ylo_p, yhi_p = a_limits(np.concatenate((pds.a_pds_max, [a.optima.a_peak_min],
                                            [a.real.a_m_ube[ids]],
                                            [np.min(s.y) for s in peak_dynamic])))
    xlim = (float(k[0]), float(k[-1]))
    rms = Panel(f"{a.name}: RMS", K_LABEL, A_RMS_LABEL, "log", "log", xlim, (ylo_r, yhi_r),
                series=(Series(k, c.a_m_rms, "A_m,rms", "black", key=f"{a.name}.a_m_rms"),
                        *rms_dynamic, *rms_arc),
                markers=(*pds_points(sizing, a, "rated", p), *rms_points),
                polygons=(region(k, c.a_m_rms, ylo_r),), lines=quadrant(a, p, "rated"),
                legend_at="lower left")
    peak = Panel(f"{a.name}: peak", K_LABEL, A_PEAK_LABEL, "log", "log", xlim, (ylo_p, yhi_p),
                 series=(Series(k, c.a_m_peak, "A_m,peak (exact)", "black",
                                key=f"{a.name}.a_m_peak"),
                         Series(k, c.a_m_ube, "A_m,ube (21)", "black", "dashed", 1.0,
                                key=f"{a.name}.a_m_ube"),
                         *peak_dynamic, *peak_arc),
                 markers=(*pds_points(sizing, a, "max", p), *peak_points),
                 polygons=(region(k, c.a_m_peak, ylo_p),), lines=quadrant(a, p, "max"),
                 legend_at="lower left")
    if not legend:
        rms, peak = without_legend(rms), without_legend(peak)
    return rms, peak


def pick_note(sizing: Sizing, a: AxisSizing, pick: Pick) -> str:
    """One caption line: the pair shown, whether the engine chose it, its feasible ratio range."""
    pds = sizing.catalog.pds[pick.p]
    tr = sizing.catalog.transmissions[pick.t]
    lo, hi = a.pds.ratio_min_exact[pick.p], a.pds.ratio_max_exact[pick.p]
    span = f"ideal ratios {lo:.3g}–{hi:.3g} feasible (E1)" if np.isfinite(lo) else \
        "no feasible ideal ratio"
    how = "best worst-case margin, chosen by kaplane" if pick.automatic else "as selected"
    state = "feasible" if pick.feasible else "NOT feasible"
    return f"{a.name}: {pds.id} with {tr.id} (i = {tr.ratio:g}, {how}; {state}); {pds.id}: {span}"


def ka_figure(sizing: Sizing, axes: tuple[str, ...] | None = None, pds_id: str | None = None,
              transmission_id: str | None = None,
              picks: Mapping[str, tuple[str, str]] | None = None) -> FigureSpec:
    """One row (RMS, peak) per axis for the chosen or best pair (paper Fig. 2); `picks` names
    the pair (PDS id, transmission id) of some axes individually."""
    chosen = pick_axes(sizing, axes)
    panels: list[Panel] = []
    notes = []
    for i, a in enumerate(chosen):
        pick = pick_pair(sizing, a, *(picks or {}).get(a.name, (pds_id, transmission_id)))
        panels.extend(axis_panels(sizing, a, pick, legend=i == 0))
        notes.append(pick_note(sizing, a, pick))
    notes.append("grey: no PDS point there can meet the curve (non-acceptable); blue: feasibility "
                 "arc of the chosen PDS; red: ideal ratios; cyan: the non-ideal transmission")
    if any(a.dynamic is not None for a in chosen):
        notes.append("dynamic only (purple, dashed): the curves of the dynamic part of the load "
                     "alone (τ_l − τ_l,static)")
    return FigureSpec(f"K–A plane, {sizing.cycle.name} ({sizing.mode})", tuple(panels),
                      rows=len(chosen), cols=2, notes=tuple(notes), legend_below=True)


def ka_overview(sizing: Sizing, pds_id: str | None = None) -> FigureSpec:
    """Every axis's curves and every PDS point in one RMS and one peak panel (paper Fig. 17)."""
    grids = [k_grid(a) for a in sizing.axes]
    k = np.geomspace(min(g[0] for g in grids), max(g[-1] for g in grids), GRID_POINTS)
    rms_series, peak_series = [], []
    rms_values, peak_values = [], []
    for i, a in enumerate(sizing.axes):
        c = driven_curves(a.stats, k)
        colour = axis_color(i)
        rms_series.append(Series(k, c.a_m_rms, a.name, colour, key=f"{a.name}.a_m_rms"))
        peak_series.append(Series(k, c.a_m_peak, a.name, colour, key=f"{a.name}.a_m_peak"))
        peak_series.append(Series(k, c.a_m_ube, "", colour, "dashed", 1.0, key=f"{a.name}.a_m_ube"))
        rms_values += [a.pds.a_pds_rated, [a.optima.a_rms_min]]
        peak_values += [a.pds.a_pds_max, [a.optima.a_peak_min]]
    first = sizing.axes[0]
    chosen = None if pds_id is None else pds_index(sizing, pds_id)
    xlim = (float(k[0]), float(k[-1]))
    rms = Panel("A_m,rms and P_pds,rated", K_LABEL, A_RMS_LABEL, "log", "log", xlim,
                a_limits(np.concatenate(rms_values)), series=tuple(rms_series),
                markers=pds_points(sizing, first, "rated", chosen), legend_at="lower left")
    peak = Panel("A_m,peak and P_pds,max", K_LABEL, A_PEAK_LABEL,
                 "log", "log", xlim, a_limits(np.concatenate(peak_values)),
                 series=tuple(peak_series), markers=pds_points(sizing, first, "max", chosen),
                 legend_at="lower left")
    return FigureSpec(f"K–A plane, all axes, {sizing.cycle.name} ({sizing.mode})", (rms, peak),
                      rows=1, cols=2,
                      notes=("one colour per axis; right: A_m,peak exact (E1) solid, its upper "
                             "bound A_m,ube (21) dashed; black squares: the PDS points (8)-(10)",))
