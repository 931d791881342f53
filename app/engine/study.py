"""A whole sizing study: every axis of a cycle against a catalogue, and the choices it suggests."""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import partial
from typing import Callable

import numpy as np

from app.engine.details import needs_sample_checks, pair_details
from app.engine.evaluate import PairTable, TransmissionArrays, evaluate_pairs
from app.engine.plane import Optima, PdsAnalysis, PdsArrays, analyse_pds, optima
from app.engine.stats import CycleStats, cycle_stats, dynamic_only
from app.engine.timedomain import EfficiencyMode
from app.model.catalog import Catalog
from app.model.cycle import AxisCycle, LoadCycle


@dataclass(frozen=True)
class AxisSizing:
    """One axis: its statistics, the K–A analysis of every PDS, and every pair ideal and real
    (one of the two is None when the study was asked for the other alone, `size_study`'s
    `only`); `dynamic` are the statistics of the dynamic part alone when the cycle gives
    τ_l,static."""

    name: str
    axis: AxisCycle
    stats: CycleStats
    dynamic: CycleStats | None
    optima: Optima
    pds: PdsAnalysis
    ideal: PairTable | None
    real: PairTable | None

    def table(self, ideal: bool) -> PairTable:
        table = self.ideal if ideal else self.real
        if table is None:
            raise ValueError(f"axis {self.name} was sized without its "
                             f"{'ideal' if ideal else 'real'} pairs")
        return table


@dataclass(frozen=True)
class Sizing:
    """The result of `size_study`: one `AxisSizing` per axis of the cycle."""

    cycle: LoadCycle
    catalog: Catalog
    mode: EfficiencyMode
    axes: tuple[AxisSizing, ...]

    def axis(self, name: str) -> AxisSizing:
        for a in self.axes:
            if a.name == name:
                return a
        raise KeyError(name)


@dataclass(frozen=True)
class AxisStats:
    """What a study needs of one axis of the cycle alone: its statistics (§2) and, when the
    cycle gives the static torque, those of the dynamic part alone (paper Figs 14-16)."""

    mixed: CycleStats
    dynamic: CycleStats | None


def size_axis(cycle: LoadCycle, axis: AxisCycle, axis_stats: AxisStats, catalog: Catalog,
              pds: PdsArrays, trs: TransmissionArrays, mode: EfficiencyMode,
              sample_checks: bool, only: bool | None = None) -> AxisSizing:
    """The PDS analysis and both pair tables of one axis (or the ideal or the real one alone,
    `only` True or False), from its statistics."""
    weights = cycle.weights
    stats = axis_stats.mixed
    opt = optima(stats)

    def checks(ideal: bool):
        def run(p: int, t: int) -> tuple[float, float, float]:
            d = pair_details(axis, cycle.t, weights, cycle.period, catalog.pds[p],
                             catalog.transmissions[t], stats.holding_torque, ideal, mode)
            return d.m_envelope, d.m_i2t, d.m_thermal
        return run if sample_checks else None

    return AxisSizing(
        name=axis.name, axis=axis, stats=stats, dynamic=axis_stats.dynamic, optima=opt,
        pds=analyse_pds(stats, pds, opt),
        ideal=None if only is False else evaluate_pairs(axis, weights, stats, pds, trs, True, mode,
                                                        checks(True)),
        real=None if only is True else evaluate_pairs(axis, weights, stats, pds, trs, False, mode,
                                                      checks(False)),
    )


def study_stats(cycle: LoadCycle) -> tuple[AxisStats, ...]:
    """The statistics of every axis of `cycle`, in axis order: all `size_study` needs of the
    cycle alone, so re-sizing one cycle against edited catalogues can reuse them."""
    w, period = cycle.weights, cycle.period
    return tuple(AxisStats(cycle_stats(a, w, period),
                           None if (d := dynamic_only(a)) is None else cycle_stats(d, w, period))
                 for a in cycle.axes)


def size_study(cycle: LoadCycle, catalog: Catalog, mode: EfficiencyMode = "power-flow",
               stats: tuple[AxisStats, ...] | None = None, only: bool | None = None) -> Sizing:
    """Size every axis of `cycle` against `catalog` (paper §2-§7, E1-E5, E8, E9); `stats` are
    `study_stats(cycle)` when the caller has them already. `only` True or False evaluates the
    ideal or the catalogue's transmissions alone: half the work, for a view that shows one."""
    return Sizing(cycle, catalog, mode,
                  tuple(make() for make in axis_makers(cycle, catalog, mode, stats, only)))


def axis_makers(cycle: LoadCycle, catalog: Catalog, mode: EfficiencyMode = "power-flow",
                stats: tuple[AxisStats, ...] | None = None, only: bool | None = None
                ) -> tuple[Callable[[], AxisSizing], ...]:
    """Per axis of `cycle`, in order, a function that sizes it as `size_study` does: a caller
    done with one axis before it sizes the next holds one axis's pair tables, not all of them
    (~200 MB an axis for 100 PDS × 9,900 transmissions)."""
    stats = study_stats(cycle) if stats is None else stats
    names = [s.mixed.axis for s in stats]
    if tuple(names) != cycle.axis_names:
        raise ValueError(f"statistics of axes {names} for a cycle with axes "
                         f"{list(cycle.axis_names)}")
    pds = PdsArrays.of(catalog.pds)
    trs = TransmissionArrays.of(catalog.transmissions)
    checks = any(needs_sample_checks(p) for p in catalog.pds)
    return tuple(partial(size_axis, cycle, a, s, catalog, pds, trs, mode, checks, only)
                 for a, s in zip(cycle.axes, stats))


def update_study(previous: Sizing, catalog: Catalog) -> Sizing:
    """`size_study(previous.cycle, catalog, previous.mode)`, evaluating only the PDS that are
    not the very objects of `previous.catalog` when its transmissions are and the PDS count is
    the same (a PDS edit): a PDS's rows of the analysis and the pair tables depend on that PDS
    alone, and are spliced into the previous arrays as they are read (`Spliceable`: `previous`
    stays as it was). Any other change, or most PDS changed, sizes afresh."""
    old, stats = previous.catalog, tuple(AxisStats(a.stats, a.dynamic) for a in previous.axes)
    changed = [p for p, (a, b) in enumerate(zip(old.pds, catalog.pds)) if a is not b]
    checks = any(needs_sample_checks(p) for p in catalog.pds)
    if (len(old.pds) != len(catalog.pds) or len(changed) * 2 > len(catalog.pds)
            or len(old.transmissions) != len(catalog.transmissions)
            or any(a is not b for a, b in zip(old.transmissions, catalog.transmissions))
            or checks != any(needs_sample_checks(p) for p in old.pds)):
        return size_study(previous.cycle, catalog, previous.mode, stats)
    sub = Catalog(catalog.name, tuple(catalog.pds[p] for p in changed), catalog.transmissions)
    pds = PdsArrays.of(sub.pds)
    trs = TransmissionArrays.of(sub.transmissions)
    axes = []
    for a, axis_stats in zip(previous.axes, stats):
        fresh = size_axis(previous.cycle, a.axis, axis_stats, sub, pds, trs, previous.mode, checks)
        axes.append(replace(a, pds=a.pds.spliced(fresh.pds, changed),
                            ideal=a.ideal.spliced(fresh.ideal, changed),
                            real=a.real.spliced(fresh.real, changed)))
    return Sizing(previous.cycle, catalog, previous.mode, tuple(axes))


@dataclass(frozen=True)
class Choice:
    """The best transmission of one PDS on one axis (best worst-case margin), if any is feasible."""

    pds: int
    transmission: int | None
    worst: float


def _feasible_worst(table: PairTable) -> np.ndarray:
    """(P, T) the worst-case margin of feasible pairs, −∞ on the others."""
    return np.where(table.feasible, table.worst, -np.inf)


def best_margins(table: PairTable) -> np.ndarray:
    """(P,) the worst-case margin of each PDS's best feasible pair (NaN where none is)."""
    return np.where(table.feasible.any(axis=1), _feasible_worst(table).max(axis=1), np.nan)


def best_per_pds(table: PairTable) -> tuple[Choice, ...]:
    """For each PDS, its feasible pair with the largest worst-case margin (None if none is)."""
    best = np.argmax(_feasible_worst(table), axis=1)
    rows = np.arange(len(best))
    ok = table.feasible[rows, best]
    margin = np.where(ok, table.worst[rows, best], np.nan)
    # lists, not numpy scalars, in the loop: 10,000 PDS 21 -> 12 ms (the plot's pick, each edit)
    return tuple(Choice(p, t if f else None, m)
                 for p, (t, f, m) in enumerate(zip(best.tolist(), ok.tolist(), margin.tolist())))


def best_pair(table: PairTable) -> Choice | None:
    """The feasible pair of the axis with the largest worst-case margin, or None."""
    choices = [c for c in best_per_pds(table) if c.transmission is not None]
    return max(choices, key=lambda c: c.worst) if choices else None


def best_pairs(sizing: Sizing, ideal: bool = False) -> dict[str, Choice | None]:
    """Per axis, the feasible pair with the best worst-case margin (the report's default pick)."""
    return {a.name: best_pair(a.table(ideal)) for a in sizing.axes}


def serves_every_axis(sizing: Sizing, ideal: bool = False) -> np.ndarray:
    """(P,) whether a PDS has a feasible pair on every axis (one motor type for the machine)."""
    return np.all([a.table(ideal).feasible.any(axis=1) for a in sizing.axes], axis=0)


def first_rejection(sizing: Sizing, axis: str, p: int, ideal: bool = False) -> str | None:
    """Why a PDS is out on an axis, in the order the method rejects it; None if it has a pair
    (among the ideal transmissions with `ideal`, else the catalogue's). A PDS whose interval holds
    no feasible catalogue ratio is explained by its nearest miss: the pair with the largest
    worst-case margin."""
    a = sizing.axis(axis)
    if a.pds.reject_rms[p]:
        return f"A_pds,rated {a.pds.a_pds_rated[p]:.1f} below the RMS minimum {a.optima.a_rms_min:.1f} (29)"
    if a.pds.reject_ube[p]:
        return f"A_pds,max {a.pds.a_pds_max[p]:.1f} below the upper-bound minimum {a.optima.a_ube_min:.1f} (26)"
    if not a.pds.feasible[p]:
        return "empty feasibility interval (34)"
    table = a.table(ideal)
    if not table.row("feasible", p).any():
        order = np.argsort(-np.nan_to_num(table.row("worst", p), nan=-np.inf), kind="stable")
        misses = ((int(t), table.reasons(p, int(t))) for t in order)
        t, why = next(((t, r) for t, r in misses if r), (None, ()))
        return "no catalogue ratio is feasible" + (
            f"; nearest miss {table.transmission_ids[t]}: {'; '.join(why)}" if why else "")
    return None


def ratio_spans(axis: AxisSizing, exact: bool = False,
                pds: int | slice = slice(None)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The catalogue's distinct ratios, ascending, and per PDS (all, or those `pds` picks) the
    slice [start, end) of them inside its ideal-ratio interval (§6); empty for an empty one."""
    lo = (axis.pds.ratio_min_exact if exact else axis.pds.ratio_min)[pds]
    hi = (axis.pds.ratio_max_exact if exact else axis.pds.ratio_max)[pds]
    ratios = np.sort((axis.ideal if axis.real is None else axis.real).ratio)
    ratios = ratios[np.concatenate(([True], ratios[1:] != ratios[:-1]))]  # np.unique, without
    # the import of numpy.ma it makes (30 ms of `kaplane size`)
    start = np.searchsorted(ratios, np.where(np.isnan(lo), np.inf, lo), "left")
    end = np.searchsorted(ratios, np.where(np.isnan(hi), -np.inf, hi), "right")
    return ratios, start, np.maximum(end, start)


def ratios_inside(axis: AxisSizing, p: int, exact: bool = False) -> tuple[float, ...]:
    """The catalogue's distinct ratios inside a PDS's ideal-ratio interval (§6), ascending."""
    ratios, start, end = ratio_spans(axis, exact, p)
    return tuple(float(r) for r in ratios[start:end])
