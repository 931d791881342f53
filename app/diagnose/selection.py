"""The evidence for an effect and the rules that accept it (E7): held-out gain over the folds,
significance, bounds and an information criterion; where it acts, decided by the data; and
whether two candidates can be told apart, decided by the paired held-out errors of their fits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from app.diagnose.effects import Delay, Effect
from app.diagnose.fitting import MIN_LAG_STEPS, AxisProblem, Fit, columns, delay_column
from app.diagnose.linalg import cross, inner, project

#: An effect must lower the held-out mean-square error by this share of the noise variance …
MIN_GAIN = 0.05
#: … consistently over the folds (t statistic of the per-fold gains) …
MIN_FOLD_T = 3.0
#: … with its parameters this many standard uncertainties from zero (Wald, block-robust).
MIN_Z = 4.0
#: A candidate whose columns another set spans to this share is the same model (exactly
#: ambiguous, whatever the data).
EXACT_SHARE = 1.0 - 1e-6
#: A side is decided when the other side's held-out error is larger by this share of σ² at least,
#: consistently over the folds (`MIN_FOLD_T`).
MIN_SIDE_GAIN = 0.01


@dataclass(frozen=True)
class Comparison:
    """Two fits' held-out errors, paired by fold: how much larger the second's is (mean square, in
    units of σ²), the t statistic of the per-fold differences, and the number of folds."""

    delta: float
    t: float
    folds: int

    @property
    def decisive(self) -> bool:
        """By the standard that accepts an effect: a gain worth naming, consistent over folds."""
        return self.delta >= MIN_GAIN and self.t >= MIN_FOLD_T

    def text(self) -> str:
        return f"Δ = {self.delta:.3g}σ², t = {self.t:.3g} over {self.folds} folds"


@dataclass(frozen=True)
class Placement:
    """Where an effect acts: `side` is "load", "motor", or "either" when this trace cannot tell;
    `fitted` is the side its parameters are given at; `why` says on what evidence."""

    side: str
    fitted: str
    why: str
    comparison: Comparison | None = None


@dataclass
class Trial:
    """One effect fitted on top of a model: its placed effect, nonlinear values, fit, evidence,
    and where it acts."""

    effect: Effect
    nl: dict[str, float]
    fit: Fit
    evidence: dict
    placement: Placement | None = None

    @property
    def kind(self) -> str:
        return self.effect.id

    @property
    def accepted(self) -> bool:
        return accept(self.evidence)[0]


def compare(problem: AxisProblem, better: Fit, worse: Fit, sigma: float) -> Comparison:
    """How much larger `worse`'s held-out error is than `better`'s, paired by fold."""
    sizes = np.array([f.stop - f.start for f in problem.folds], dtype=float)
    per_fold = (worse.heldout - better.heldout) / sizes / max(sigma ** 2, 1e-300)
    delta = float((worse.heldout.sum() - better.heldout.sum()) / problem.n) / max(sigma ** 2,
                                                                                  1e-300)
    return Comparison(delta, fold_t(per_fold), int(per_fold.size))


def fold_t(per_fold: np.ndarray) -> float:
    """The t statistic of per-fold gains (∞ when they are all equal and positive)."""
    mean = float(np.mean(per_fold))
    spread = float(np.std(per_fold, ddof=1)) if per_fold.size > 1 else 0.0
    if spread > 1e-12 * max(abs(mean), 1e-300):
        return mean / (spread / np.sqrt(per_fold.size))
    return float("inf") if mean > 0 else 0.0


def evaluate(problem: AxisProblem, before: Fit, after: Fit, sigma: float) -> dict:
    """The evidence for the last term of `after` over `before`: held-out gain (share of σ²) and
    its t statistic over folds, Wald z of its parameters, bounds, and the BIC change."""
    gain = compare(problem, after, before, sigma)
    ti = len(after.terms) - 1
    e, nl = after.terms[ti]
    s = after.slices[ti]
    q = after.q[s]
    if e.shift:
        sd = after.nl_sd[ti].get("d", 0.0)
        z = abs(nl["d"]) / sd if sd > 0 else float("inf")
        lo, hi = Delay.limits
        at_bound = bool(np.isclose(nl["d"], lo) or np.isclose(nl["d"], hi))
        # a lag under half a sample step is not told apart from the alignment's own offset
        short = bool(abs(nl["d"]) < MIN_LAG_STEPS * float(np.median(np.diff(problem.t))))
        k = 1
    else:
        cov = after.cov[s, s]
        try:
            w = float(q @ np.linalg.solve(cov, q)) if q.size else 0.0
        except np.linalg.LinAlgError:
            w = 0.0
        z = float(np.sqrt(max(w, 0.0)))
        span = after.hi[s] - after.lo[s]
        at_bound = bool(np.any((q - after.lo[s] <= 1e-6 * span) | (after.hi[s] - q <= 1e-6 * span)))
        short = False
        k = q.size + sum(1 for n in nl if n not in e.discrete)
    n_eff = problem.n / max(after.corr_length, 1)
    ratio = max(after.sse, 1e-300) / max(before.sse, 1e-300)
    bic = float(n_eff * np.log(ratio) + k * np.log(n_eff))
    return {"heldout_gain": gain.delta, "fold_t": gain.t, "z": z, "at_bound": at_bound,
            "short_lag": short, "bic_delta": bic}


def accept(ev: Mapping) -> tuple[bool, str]:
    """The acceptance rules, and the first one that fails."""
    if ev["heldout_gain"] < MIN_GAIN:
        return False, "held-out error not lowered meaningfully"
    if ev["fold_t"] < MIN_FOLD_T:
        return False, "held-out gain not consistent over periods"
    if ev["at_bound"]:
        return False, "parameter at the edge of its admissible range"
    if ev.get("short_lag"):
        return False, "lag under half a sample step (the alignment's own precision)"
    if ev["z"] < MIN_Z:
        return False, "parameter not significant against its uncertainty"
    if ev["bic_delta"] >= 0:
        return False, "information criterion disagrees"
    return True, "accepted"


def place(problem: AxisProblem, trials: Sequence[Trial], sigma: float) -> Trial:
    """The better placement of one effect (fitted on each side it may act on), with where it acts:
    a side only when its held-out error is consistently lower (the η·η_r asymmetry between
    motoring and braking is what separates them), else "either"."""
    best = min(trials, key=lambda x: x.fit.heldout.sum())
    e = best.effect
    if len(e.sides) < 2:
        best.placement = Placement(e.side, e.side, "")
        return best
    source = problem.source
    if len(trials) < 2:
        why = ("cannot tell: the paper's efficiency mode refers every load torque by 1/η"
               if source.mode == "paper" else
               "cannot tell: a load-side torque reaches the motor by a constant factor on this "
               "trace (the load never drives the motor back, or η = η_r = 1)")
        best.placement = Placement("either", e.side, why)
        return best
    other = next(x for x in trials if x is not best)
    c = compare(problem, best.fit, other.fit, sigma)
    if c.delta >= MIN_SIDE_GAIN and c.t >= MIN_FOLD_T:
        why = f"{e.side} side: the other side's held-out error is larger by {c.text()}"
        best.placement = Placement(e.side, e.side, why, c)
    else:
        why = f"the data do not prefer a side ({c.text()})"
        best.placement = Placement("either", e.side, why, c)
    return best


def trial_column(problem: AxisProblem, e: Effect, nl: Mapping[str, float],
                 base: Fit) -> np.ndarray:
    """The regressor an effect adds on top of `base` (for a delay: the prediction's slope)."""
    if e.shift:
        return delay_column(problem, base)
    return columns(e, base.sig, nl)


@dataclass(frozen=True)
class Beyond:
    """The candidates' columns once a basis is projected out: their Gram matrix and inner
    products with the residual, so that any subset's gain or span is a small-matrix computation."""

    gram: np.ndarray
    v: np.ndarray
    edges: np.ndarray
    unit: float

    @classmethod
    def of(cls, blocks: Sequence[np.ndarray], basis: np.ndarray, residual: np.ndarray) -> "Beyond":
        edges = np.cumsum([0] + [b.shape[1] for b in blocks])
        m = np.column_stack(blocks)
        bm = cross(basis, m)
        gram = cross(m, m) - bm.T @ bm
        v = project(m, residual) - bm.T @ project(basis, residual)
        return cls(gram, v, edges, max(inner(residual, residual) / residual.size, 1e-300))

    def index(self, members: Sequence[int]) -> np.ndarray:
        return np.concatenate([np.arange(self.edges[i], self.edges[i + 1]) for i in members])

    def gain(self, members: Sequence[int]) -> float:
        """The SSE drop of the members' columns together."""
        idx = self.index(members)
        g = self.gram[np.ix_(idx, idx)]
        return float(self.v[idx] @ np.linalg.pinv(g, rcond=1e-10, hermitian=True) @ self.v[idx])

    def gain_after(self, first: int, then: int) -> float:
        """What `then` still explains once `first` is in."""
        return self.gain([first, then]) - self.gain([first])

    def spanned(self, target: int, members: Sequence[int]) -> float:
        """The smallest share of `target`'s column space that the members' columns span."""
        a, b = self.index([target]), self.index(members)
        gaa = self.gram[np.ix_(a, a)]
        gab = self.gram[np.ix_(a, b)]
        gbb = self.gram[np.ix_(b, b)]
        lam, vec = np.linalg.eigh(gaa)
        if lam[-1] <= 0:
            return 1.0
        keep = lam > 1e-12 * lam[-1]
        w = vec[:, keep] / np.sqrt(lam[keep])
        m = w.T @ gab @ np.linalg.pinv(gbb, rcond=1e-12, hermitian=True) @ gab.T @ w
        return float(np.min(np.linalg.eigvalsh(m)))


def look_ahead(trials: Sequence[Trial], beyond: Beyond, n: int) -> Trial:
    """The next effect to add: the accepted candidate of the pair that together explains most
    (SSE drop less a BIC-like ln n per parameter, in units of the residual's variance), so that
    a broad effect that half-explains two others is not taken first."""
    passing = [i for i, x in enumerate(trials) if x.accepted]
    if len(trials) < 2:
        return trials[passing[0]]
    best_pair, best_score = None, -np.inf
    for i in range(len(trials)):
        for j in range(i + 1, len(trials)):
            if i not in passing and j not in passing:
                continue
            size = beyond.index([i, j]).size
            score = beyond.gain([i, j]) / beyond.unit - size * np.log(n)
            if score > best_score:
                best_pair, best_score = (i, j), score
    members = [k for k in best_pair if k in passing]
    return trials[max(members, key=lambda k: trials[k].evidence["heldout_gain"])]


def equivalents(trials: Sequence[Trial], chosen: int, beyond: Beyond) -> list[int]:
    """Candidates that are exactly the chosen one's model on this trace: one, or a pair together,
    whose columns span the chosen one's (kt ≡ efficiency + rotor inertia)."""
    others = [i for i in range(len(trials)) if i != chosen]
    for i in others:
        if beyond.spanned(chosen, [i]) >= EXACT_SHARE:
            return [i]
    for a in range(len(others)):
        for b in range(a + 1, len(others)):
            pair = [others[a], others[b]]
            if beyond.spanned(chosen, pair) >= EXACT_SHARE:
                return pair
    return []


def naming_floor(problem: AxisProblem, sigma: float) -> float:
    """The SSE drop worth naming: `MIN_GAIN` σ² per sample."""
    return MIN_GAIN * sigma ** 2 * problem.n


def rivals(problem: AxisProblem, trials: Sequence[Trial], chosen: int, beyond: Beyond,
           sigma: float) -> list[tuple[int, Comparison]]:
    """The accepted candidates that explain what the chosen one does (once it is in, they no
    longer lower the error by `MIN_GAIN`), each with how much worse its own fit is."""
    floor = naming_floor(problem, sigma)
    best = trials[chosen]
    out = []
    for i, x in enumerate(trials):
        if i == chosen or not x.accepted:
            continue
        if beyond.gain_after(chosen, i) < floor:
            out.append((i, compare(problem, best.fit, x.fit, sigma)))
    return out


def equivalent_both_ways(problem: AxisProblem, chosen: int, others: Sequence[int], beyond: Beyond,
               sigma: float) -> bool:
    """Whether the chosen candidate explains less than `MIN_GAIN` beyond each of its rivals
    either: they imitate each other both ways, and this trace cannot prefer one."""
    return all(beyond.gain_after(i, chosen) < naming_floor(problem, sigma) for i in others)
