"""What one axis of a measured trace shows (E7): the added effects fitted, the others chosen by
forward selection scored on held-out periods, each placed where the data say it acts, and one
verdict — selected effects with their evidence and runner-up, groups the data cannot tell apart,
an error ladder of exactly the added and selected effects, and whether structure is left.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping, Sequence

import numpy as np

from app.diagnose import fitting
from app.diagnose.effects import KINDS, Effect, effect, side_of
from app.diagnose.fitting import AxisProblem, Fit, ParamValue, Term, design
from app.diagnose.linalg import orthonormal, projection_gain
from app.diagnose.residuals import (ErrorFigures, StructureTest, describe, figures, phase_labels,
                                    phase_table, structure_test)
from app.diagnose.selection import (MIN_GAIN, Beyond, Comparison, Placement, Trial, accept,
                                    equivalent_both_ways, equivalents, evaluate, look_ahead, place,
                                    rivals, trial_column)

#: Candidates fitted in full in each round after the first (the rest ranked by projection only).
LATER_ROUND_FITS = 4

SEPARATING = {
    frozenset(("coulomb", "efficiency")): "a move with another load (payload or no payload) at the "
    "same speeds: Coulomb friction stays, an efficiency loss scales with the load torque",
    frozenset(("coulomb", "offset")): "a move in both directions: Coulomb friction flips with the "
    "speed, an offset does not",
    frozenset(("offset", "efficiency")): "a move in both directions and a rest under load: an "
    "offset stays at rest, an efficiency loss needs power flowing",
    frozenset(("kt", "inertia")): "a move with a static load or at constant speed against friction:"
    " a torque-constant error scales every torque, an inertia error only the accelerating ones",
    frozenset(("kt", "efficiency")): "a move where the rotor's own inertia torque dominates (fast "
    "accelerations, little load): kt scales it, the transmission's efficiency does not",
    frozenset(("inertia", "efficiency")): "a move with a static or friction load as well as "
    "accelerations: an inertia error follows the acceleration only",
    frozenset(("coulomb", "viscous")): "moves at two clearly different constant speeds",
    frozenset(("coulomb", "stribeck")): "moves at two clearly different constant speeds, both well "
    "above the Stribeck speed",
    frozenset(("inertia", "payload")): "a move with a different payload: only the payload error "
    "changes with it",
    frozenset(("payload", "efficiency")): "the same move without payload (or with another): an "
    "efficiency loss scales the whole load torque, a payload error only the payload's share",
    frozenset(("payload", "kt")): "the same move without payload: a torque-constant error stays, "
    "a payload error goes",
    frozenset(("payload", "offset")): "a rest in another pose or with another payload: a payload "
    "error follows the payload's sensitivity, an offset does not",
    frozenset(("payload", "static")): "a move at other accelerations with the same payload: a "
    "payload error has an inertial part, a static-load error does not",
    frozenset(("static", "offset")): "a rest in another pose: a static-load error follows the "
    "pose, an offset does not",
}


@dataclass(frozen=True)
class RunnerUp:
    """The nearest rival of a selected effect: what share of the winner's gain it explains, and
    how much worse its fit is (paired held-out errors)."""

    effect: str
    share: float
    comparison: Comparison


@dataclass(frozen=True)
class Candidate:
    """One effect fitted on top of the model, with the evidence for and against it; for a
    selected effect, the evidence of the round that selected it."""

    effect: str
    params: Mapping[str, ParamValue]
    evidence: Mapping[str, float | bool | str]
    error_after: float
    heldout_after: float
    accepted: bool
    reason: str
    placement: Placement
    runner_up: RunnerUp | None = None


@dataclass(frozen=True)
class Ambiguity:
    """Effects this trace cannot tell apart, on what evidence, and a motion that would; `kept` is
    the one held in the working model (so that the rest is judged on what is left), never
    credited in the ladder."""

    effects: tuple[str, ...]
    separating_motion: str
    evidence: str
    exact: bool
    kept: str
    #: No member explains `MIN_GAIN` σ² beyond the kept one, nor it beyond them (exactly or by
    #: the acceptance standard): this trace cannot prefer one, only another motion can.
    equivalent: bool = False


@dataclass(frozen=True)
class LadderStep:
    """The error once the effects up to this step are in the model."""

    label: str
    effects: tuple[str, ...]
    rms: float
    heldout_rms: float
    nrms: float


@dataclass(frozen=True)
class FittedEffect:
    """An effect in the model: where it acts, its fitted parameters, its torque Δτ_m(t) on the
    trace."""

    effect: str
    placement: Placement
    params: Mapping[str, ParamValue]
    contribution: np.ndarray

    @property
    def side(self) -> str:
        return self.placement.fitted


@dataclass(frozen=True)
class AxisResult:
    """The identification of one axis; `prediction` and `residual` include the added effects,
    `final` is the residual's figures with the selected (and kept ambiguous) ones too."""

    prediction: np.ndarray
    residual: np.ndarray
    figures: ErrorFigures
    noise: float
    structure: StructureTest
    added: tuple[FittedEffect, ...]
    candidates: tuple[Candidate, ...]
    selected: tuple[str, ...]
    ambiguous: tuple[Ambiguity, ...]
    unexplained: bool
    where: str
    nothing_missing: bool
    ladder: tuple[LadderStep, ...]
    summary: str
    final: StructureTest

    @property
    def sides(self) -> dict[str, str]:
        """Where each added and selected effect acts: load, motor, or either."""
        out = {f.effect: f.placement.side for f in self.added}
        out.update({c.effect: c.placement.side for c in self.candidates
                    if c.effect in self.selected})
        return out


def separating_motion(a: Effect, b: Effect) -> str:
    """The motion that would tell two effects apart."""
    hint = SEPARATING.get(frozenset((a.id, b.id)))
    if hint:
        return hint
    return f"a motion in which {a.follows} and {b.follows} vary independently"


def placements(problem: AxisProblem, kind: str) -> list[Effect]:
    """The sides an effect kind is fitted on for this trace: both only where they can differ."""
    cls = KINDS[kind]
    if len(cls.sides) > 1 and problem.source.sides_differ:
        return [cls(s) for s in cls.sides]
    return [cls()]


def trial(problem: AxisProblem, terms: list[Term], e: Effect, base: Fit,
          refine: bool) -> Trial | None:
    """One effect fitted on top of `terms` (nonlinear parameters scanned; refined on every sample
    when `refine`); None when it has nothing to try on this trace."""
    nl = problem.scan(terms, e, base) if (e.nonlinear or e.shift) else {}
    if nl is None:
        return None
    options = [terms + [(e, nl)]]
    for j, (other, onl) in enumerate(terms):
        # what it rides on is chosen again with it, each discrete choice scanned anew (a
        # Stribeck excess may only show once the Coulomb term's reversal has the right shape)
        if other.id not in e.requires:
            continue
        for alt in other.alternatives(onl):
            changed = terms[:j] + [(other, alt)] + terms[j + 1:]
            again = problem.scan(changed, e, problem.fit(changed))
            if again is not None:
                options.append(problem.repolish(changed + [(e, again)], j))
    if len(options) > 1:
        options = [min(options, key=lambda t: problem.fit(t, detail=False).sse)]
    fit = problem.fit(options[0])
    ev = evaluate(problem, base, fit, problem.noise)
    if refine and accept(ev)[0] and problem.n > fitting.SCAN_SAMPLES:
        fit = problem.fit(problem.refine(list(fit.terms)))
        ev = evaluate(problem, base, fit, problem.noise)
    return Trial(e, fit.terms[-1][1], fit, ev)


def placed_trial(problem: AxisProblem, terms: list[Term], kind: str, base: Fit, refine: bool,
                 side: str | None = None) -> Trial | None:
    """An effect kind fitted on each side it may act on (or the one asked for), the better kept
    with where it acts."""
    options = [effect(f"{kind}@{side}")] if side else placements(problem, kind)
    trials = [x for x in (trial(problem, terms, e, base, refine) for e in options) if x]
    if not trials:
        return None
    chosen = place(problem, trials, problem.noise)
    if side:
        chosen.placement = Placement(side, side, "as asked")
    return chosen


def settle(problem: AxisProblem, terms: list[Term],
           movable: set[str]) -> tuple[list[Term], dict[str, Placement]]:
    """The model once every effect is in: nonlinear parameters refined together, and the side of
    each movable effect decided again with all the others in (a side judged before a later
    effect came in may have been soaking up part of it)."""
    terms = problem.polish(terms)
    placed: dict[str, Placement] = {}
    for i in range(len(terms)):
        e = terms[i][0]
        if e.id not in movable or len(e.sides) < 2 or not problem.source.sides_differ:
            continue
        others = terms[:i] + terms[i + 1:]
        x = placed_trial(problem, others, e.id, problem.fit(others), True)
        if x is not None:
            terms = terms[:i] + [(x.effect, x.nl)] + terms[i + 1:]
            placed[e.id] = x.placement
    return terms, placed


def confirmed(problem: AxisProblem, terms: list[Term], selected: list[Term],
              sigma: float) -> tuple[list[Term], list[Term]]:
    """The complete model less the selected effects it no longer needs: each is tested as the
    last one in, on top of all the others refitted (what it rides on chosen again without it),
    and the weakest that fails a rule is taken out and the rest polished again, until every one
    passes (one that passed when it came in may be explained now by the others, their smoothing
    or shape chosen again)."""
    while selected:
        flow, _ = problem.flowing(terms)
        failing = []
        for e, nl in selected:
            rest = [t for t in terms if t[0].id != e.id]
            for j, (other, _) in enumerate(rest):
                # what it rode on, chosen again without it (a Stribeck excess that only made
                # up for the wrong Coulomb reversal shape is not needed with the right one)
                if other.id in e.requires:
                    rest = flow.repolish(rest, j)
            ev = evaluate(flow, flow.fit(rest), flow.fit(rest + [(e, nl)]), sigma)
            # the evidence is what is tested again: a parameter the others have pushed to the
            # edge of its range (an efficiency at η = 1) does not take out what it explains
            if not accept(dict(ev, at_bound=False))[0]:
                failing.append((ev["heldout_gain"], e.id))
        if not failing:
            break
        weakest = min(failing)[1]
        # the others' nonlinear values chosen again without it
        terms = flow.polish([t for t in terms if t[0].id != weakest])
        by_kind = {e.id: (e, nl) for e, nl in terms}
        selected = [by_kind[e.id] for e, _ in selected if e.id != weakest]
    return terms, selected


def promising(problem: AxisProblem, terms: list[Term], base: Fit,
              kinds: Sequence[str]) -> list[str]:
    """The `LATER_ROUND_FITS` kinds whose column (nonlinear parameters scanned; for a lag, the
    prediction's slope, its first-order column) explains most of `base`'s residual once its
    design is projected out."""
    basis = orthonormal(design(base))
    quick = []
    for k in kinds:
        e = placements(problem, k)[0]
        nl = problem.scan(terms, e, base) if e.nonlinear else {}
        quick.append(-np.inf if nl is None else projection_gain(
            trial_column(problem, e, nl, base), basis, base.residual))
    return [kinds[i] for i in np.argsort(quick)[::-1][:LATER_ROUND_FITS]]


def candidate(problem: AxisProblem, x: Trial, runner_up: RunnerUp | None = None) -> Candidate:
    ok, reason = accept(x.evidence)
    return Candidate(x.kind, problem.params(x.fit, len(x.fit.terms) - 1), x.evidence,
                     rms(x.fit, problem), rms(x.fit, problem, heldout=True), ok, reason,
                     x.placement, runner_up)


def rms(fit: Fit, problem: AxisProblem, heldout: bool = False) -> float:
    """The RMS error of a fit (on held-out folds when `heldout`)."""
    return float(np.sqrt((fit.heldout.sum() if heldout else fit.sse) / problem.n))


def step(label: str, fit: Fit, problem: AxisProblem) -> LadderStep:
    ref = float(np.sqrt(np.mean(problem.y ** 2)))
    return LadderStep(label, tuple(e.id for e, _ in fit.terms), rms(fit, problem),
                      rms(fit, problem, heldout=True),
                      rms(fit, problem) / ref if ref > 0 else float("inf"))


def identify_axis(problem: AxisProblem, axis: str, added: Sequence[str] = (),
                  exclude: Sequence[str] = ()) -> AxisResult:
    """Fit the added effects (each `kind` or `kind@side`), then choose among the other kinds
    (less `exclude`) by forward selection (see module)."""
    sigma = problem.noise
    terms: list[Term] = []
    fit = problem.fit([])
    ladder = [step("model", fit, problem)]
    placements_of: dict[str, Placement] = {}
    for name in added:
        x = placed_trial(problem, terms, name.partition("@")[0], fit, True, side_of(name))
        if x is None:
            continue
        terms.append((x.effect, x.nl))
        placements_of[x.kind] = x.placement
        fit = problem.fit(terms)
        ladder.append(step(f"+ {x.kind}", fit, problem))
    if len(terms) > 1:
        asked = {name.partition("@")[0] for name in added if side_of(name)}
        terms, placed = settle(problem, terms, {e.id for e, _ in terms} - asked)
        placements_of.update(placed)
        fit = problem.fit(terms)
        ladder[-1] = step(ladder[-1].label, fit, problem)
    flow, current = problem.flowing(terms)
    added_fits = tuple(FittedEffect(e.id, placements_of[e.id], flow.params(current, i),
                                    flow.contribution(current, i))
                       for i, (e, _) in enumerate(terms))
    if terms:
        ladder[-1] = step(ladder[-1].label, current, problem)
    done = {e.id for e, _ in terms} | {name.partition("@")[0] for name in exclude}
    pool = [k for k in KINDS if k not in done and KINDS[k]().available(current.sig)]
    first: dict[str, Candidate] = {}
    chosen: dict[str, Candidate] = {}
    selected_terms: list[Term] = []
    ambiguous: list[Ambiguity] = []
    # trials are fitted on signals whose power flow follows the load torque found so far
    work_terms, active, work = list(terms), flow, current
    first_round = True
    while pool:
        present = {e.id for e, _ in work_terms}
        ready = [k for k in pool if set(KINDS[k].requires) <= present]
        if not first_round and len(ready) > LATER_ROUND_FITS:
            # after the first round only the most promising candidates are fitted in full (the
            # others stay in the pool for the next round)
            ready = promising(active, work_terms, work, ready)
        trials = [x for x in (placed_trial(active, work_terms, k, work, True) for k in ready)
                  if x]
        if not trials:
            break
        trials.sort(key=lambda x: -x.evidence["heldout_gain"])
        if first_round:
            first = {x.kind: candidate(active, x) for x in trials}
            first_round = False
        if not any(x.accepted for x in trials):
            break
        basis = orthonormal(design(work))
        beyond = Beyond.of([trial_column(active, x.effect, x.nl, work) for x in trials], basis,
                           work.residual)
        best = look_ahead(trials, beyond, active.n)
        b = trials.index(best)
        same = equivalents(trials, b, beyond)
        if len(same) > 1 and not best.effect.measurement:
            # a physical effect that two others together imitate (one of them a scale error of
            # the measurement, e.g. inertia ≡ kt + efficiency) is the simpler explanation; a
            # measurement error imitated by physical effects (kt ≡ efficiency + rotor inertia)
            # is not decided without a motion that separates them
            same = []
        close = [(i, c) for i, c in rivals(active, trials, b, beyond, sigma) if not c.decisive]
        if same or close:
            group = [b, *same, *(i for i, _ in close if i not in same)]
            ids = tuple(trials[i].kind for i in group)
            both_ways = equivalent_both_ways(active, b, [i for i, _ in close], beyond, sigma)
            if same:
                evidence = (f"{' + '.join(trials[i].kind for i in same)} is the same model as "
                            f"{best.kind} on this trace")
            elif both_ways:
                evidence = (f"{', '.join(ids)} are the same model on this trace by the "
                            f"acceptance standard: none explains {MIN_GAIN:g}σ² beyond another ("
                            + "; ".join(f"{trials[i].kind}: {c.text()}" for i, c in close) + ")")
            else:
                evidence = "; ".join(f"{trials[i].kind} is not worse by the acceptance standard "
                                     f"({c.text()})" for i, c in close)
            motions = "; or ".join(separating_motion(best.effect, trials[i].effect)
                                   for i in group[1:])
            ambiguous.append(Ambiguity(ids, motions, evidence, bool(same), best.kind,
                                       both_ways))
            pool = [k for k in pool if k not in ids]
            # one of them explains it, whichever: keep the best in the working model (not among
            # the selected, never in the ladder) so that the others are judged on what is left
            work_terms = list(best.fit.terms)
            active, work = problem.flowing(work_terms)
            continue
        runner = None
        others = [(i, c) for i, c in rivals(active, trials, b, beyond, sigma)]
        if others:
            i, c = max(others, key=lambda ic: trials[ic[0]].evidence["heldout_gain"])
            share = trials[i].evidence["heldout_gain"] / max(best.evidence["heldout_gain"], 1e-300)
            runner = RunnerUp(trials[i].kind, share, c)
        chosen[best.kind] = candidate(active, best, runner)
        selected_terms.append((best.effect, best.nl))
        work_terms = list(best.fit.terms)
        active, work = problem.flowing(work_terms)
        chosen[best.kind] = replace(chosen[best.kind], error_after=rms(work, problem),
                                    heldout_after=rms(work, problem, heldout=True))
        pool = [k for k in pool if k != best.kind]
    selected = tuple(e.id for e, _ in selected_terms)
    placed = {}
    if len(work_terms) > 1:
        work_terms, placed = settle(problem, work_terms, set(selected))
        by_kind = {e.id: (e, nl) for e, nl in work_terms}
        selected_terms = [by_kind[k] for k in selected]
    work_terms, selected_terms = confirmed(problem, work_terms, selected_terms, sigma)
    selected = tuple(e.id for e, _ in selected_terms)
    chosen = {k: c for k, c in chosen.items() if k in selected}
    if work_terms:
        flow, work = problem.flowing(work_terms)
        index = {e.id: i for i, (e, _) in enumerate(work_terms)}
        chosen = {k: replace(c, params=flow.params(work, index[k]),
                             placement=placed.get(k, c.placement)) for k, c in chosen.items()}
    for k in range(len(selected_terms)):
        _, fit = problem.flowing(terms + selected_terms[: k + 1])
        ladder.append(step(f"+ {selected[k]}", fit, problem))
    candidates = [chosen[k] for k in selected] + [c for k, c in first.items() if k not in chosen]
    final = structure_test(work.residual, problem.u, problem.source.grid.period, sigma)
    unexplained = final.structured
    where = describe(axis, phase_table(work.residual, phase_labels(problem.source, work.sig),
                                       work.sig.omega_m), work.residual, work.sig) \
        if unexplained else ""
    now = final if np.array_equal(work.residual, current.residual) else \
        structure_test(current.residual, problem.u, problem.source.grid.period, sigma)
    summary = describe(axis, phase_table(current.residual,
                                         phase_labels(problem.source, current.sig),
                                         current.sig.omega_m), current.residual, current.sig)
    return AxisResult(problem.prediction(current), current.residual,
                      figures(problem.y, current.residual), sigma, now, added_fits,
                      tuple(candidates), selected, tuple(ambiguous), unexplained, where,
                      not (now.structured or selected or ambiguous), tuple(ladder), summary, final)
