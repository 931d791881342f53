"""Fits of sets of effects on one axis of a measured trace (E7): bounded linear least squares
with held-out folds and a block-robust covariance, 1-D scans of the nonlinear parameters scored by
projection, and Gauss-Newton refinement on every sample.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from app.diagnose.effects import EFFECTS, Delay, Effect
from app.diagnose.residuals import noise_level
from app.diagnose.linalg import (apply, cross, inner, orthonormal, project, projection_gain,
                                 solve_bounded, solve_bounded_many)
from app.diagnose.signals import CycleSignals, Signals

#: Reported uncertainties are this many standard uncertainties.
COVERAGE = 3.0
#: Scans project on a random subset of this many samples when the trace is longer.
SCAN_SAMPLES = 20000
#: Passes of `polish` at most, and the error drop (share of σ² per sample) worth another.
POLISH_PASSES = 3
MIN_POLISH_GAIN = 0.01
#: A scan stops refining what explains less than this share of the noise variance.
SCAN_FLOOR = 0.005
MIN_BLOCK_FOLDS = 5
#: A torque lag shorter than this many sample steps is the alignment's, not the drive's.
MIN_LAG_STEPS = 0.5
#: The noise level is at least this share of the measured torque's RMS (its float resolution).
NOISE_FLOOR = 1e-9

Term = tuple[Effect, dict[str, float]]


@dataclass(frozen=True)
class ParamValue:
    """A fitted parameter: value, uncertainty (`COVERAGE` standard uncertainties), SI unit."""

    value: float
    uncertainty: float
    unit: str


def columns(e: Effect, sig: Signals, nl: Mapping[str, float]) -> np.ndarray:
    """The effect's regressor on these signals, built once (scans call `e.columns` directly)."""
    key = (e.key, tuple(sorted(nl.items())))
    if key not in sig.cache:
        sig.cache[key] = e.columns(sig, nl)
    return sig.cache[key]


def kept_columns(e: Effect, sig: Signals, nl: Mapping[str, float]
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The regressor's columns that are not zero on these signals, and which they are."""
    key = ("kept", e.key, tuple(sorted(nl.items())))
    if key not in sig.cache:
        x = columns(e, sig, nl)
        keep = np.any(x != 0.0, axis=0)
        sig.cache[key] = (x if keep.all() else x[:, keep], keep)
    return sig.cache[key]


@dataclass
class Fit:
    terms: list[Term]
    q: np.ndarray
    cov: np.ndarray
    slices: list[slice]
    kept: list[np.ndarray]
    lo: np.ndarray
    hi: np.ndarray
    residual: np.ndarray
    sse: float
    heldout: np.ndarray
    nl_sd: list[dict[str, float]]
    sig: Signals
    delay: float
    corr_length: int


class AxisProblem:
    """One axis: measured torque `y` at cycle times `u`, folds, and fits of sets of effects."""

    def __init__(self, source: CycleSignals, u: np.ndarray, t: np.ndarray, y: np.ndarray,
                 theta: np.ndarray | None = None, time_scale: float = 1.0):
        self.source, self.u, self.t, self.y, self.theta = source, u, t, y, theta
        self.time_scale = time_scale
        self.n = y.size
        self.folds = folds_of(u, source.grid.period)
        self._signals: dict[float, Signals] = {}
        # a noise-free trace (a constant, a simulation) is judged against its own resolution
        self.noise = max(noise_level(y, u, source.grid.period),
                         NOISE_FLOOR * float(np.sqrt(np.mean(y ** 2))), 1e-150)
        self._subset: np.ndarray | None = None
        self._slope: tuple | None = None

    def with_source(self, source: CycleSignals) -> "AxisProblem":
        """The same measurement against other model signals (noise level and folds kept)."""
        other = copy.copy(self)
        other.source, other._signals = source, {}
        return other

    def flowing(self, terms: Sequence[Term], rounds: int = 2) -> tuple["AxisProblem", Fit]:
        """The fit of `terms` with the power flow of the load torque they find (E2): where the
        model's own load is small, a load-side torque turns the flow, and with it the efficiency
        every load torque passes through; refitted on signals whose flow follows τ_l + Δτ_l."""
        problem, fit = self, self.fit(terms)
        for _ in range(rounds):
            extra = problem.load_torque(fit)
            if extra is None:
                break
            problem = self.with_source(self.source.with_load(self.source.closed(extra)))
            fit = problem.fit(terms)
        return problem, fit

    def load_torque(self, fit: Fit) -> np.ndarray | None:
        """The fit's load-side torques at the load shaft, on the cycle's open grid (None: none)."""
        grid = self.source.grid.x
        sig = self.source.at(grid, grid)
        total = None
        for ti, (e, nl) in enumerate(fit.terms):
            if e.shift or e.side != "load" or not e.torque:
                continue
            x = e.columns(sig, nl)[:, fit.kept[ti]]
            torque = self.source.ratio * apply(x, fit.q[fit.slices[ti]]) / sig.factor
            total = torque if total is None else total + torque
        return total

    def slope(self, values: np.ndarray) -> np.ndarray:
        """d(values)/dt at the samples, as `np.gradient(values, t)` computes it (second order
        inside, first order at the ends), its coefficients taken once: a lag's column is the
        prediction's slope, taken at every step of its scan."""
        if self._slope is None:
            dx = np.diff(self.t)
            if (np.diff(dx) == 0).all():
                self._slope = (dx[0],)
            else:
                dx1, dx2 = dx[:-1], dx[1:]
                self._slope = (-dx2 / (dx1 * (dx1 + dx2)), (dx2 - dx1) / (dx1 * dx2),
                               dx1 / (dx2 * (dx1 + dx2)), dx[0], dx[-1])
        out = np.empty_like(values)
        if len(self._slope) == 1:
            h = self._slope[0]
            out[1:-1] = (values[2:] - values[:-2]) / (2.0 * h)
            first = last = h
        else:
            a, b, c, first, last = self._slope
            out[1:-1] = a * values[:-2] + b * values[1:-1] + c * values[2:]
        out[0] = (values[1] - values[0]) / first
        out[-1] = (values[-1] - values[-2]) / last
        return out

    def signals(self, d: float = 0.0) -> Signals:
        """The model's signals with the torque lagging the motion by d trace seconds."""
        key = round(d, 12)
        if key not in self._signals:
            if len(self._signals) > 8:
                self._signals.clear()
            self._signals[key] = self.source.at(self.u - d * self.time_scale, self.t, self.theta)
        return self._signals[key]

    def fit(self, terms: Sequence[Term], detail: bool = True) -> Fit:
        """Bounded least squares of the residual on the terms' regressors; with `detail`, also
        the held-out error per fold and a covariance robust to correlated residuals (nonlinear
        parameters included; values a term takes from another, `Effect.inherit`, follow it)."""
        terms = self.tied(terms)
        d = next((nl["d"] for e, nl in terms if e.shift), 0.0)
        sig = self.signals(d)
        if "misfit" not in sig.cache:
            sig.cache["misfit"] = self.y - sig.tau_model
        z = sig.cache["misfit"]
        cols, slices, kept, los, his = [], [], [], [], []
        start = 0
        for e, nl in terms:
            if e.shift:
                slices.append(slice(start, start))
                kept.append(np.zeros(0, dtype=bool))
                continue
            x, keep = kept_columns(e, sig, nl)
            lo, hi = e.bounds(sig)
            cols.append(x)
            los.append(lo[keep])
            his.append(hi[keep])
            slices.append(slice(start, start + int(keep.sum())))
            kept.append(keep)
            start += int(keep.sum())
        x = (cols[0] if len(cols) == 1 else np.column_stack(cols)) if cols else \
            np.zeros((self.n, 0))
        lo = np.concatenate(los) if los else np.zeros(0)
        hi = np.concatenate(his) if his else np.zeros(0)
        q, heldout, gram = solve_with_folds(x, z, lo, hi,
                                            self.folds if detail else [slice(0, self.n)])
        residual = z - apply(x, q)
        if not detail:
            return Fit(terms, q, np.zeros((q.size, q.size)), slices, kept, lo, hi, residual,
                        inner(residual, residual), heldout, [{} for _ in terms], sig, d, 1)
        jac, nl_index = [x], []
        for ti, (e, nl) in enumerate(terms):
            for name in nl:
                if name in e.discrete:
                    continue
                jac.append(self._derivative(terms, q, slices, kept, ti, name, sig, x)[:, None])
                nl_index.append((ti, name))
        corr = correlation_length(residual)
        cov_full = robust_covariance(jac, residual, corr, gram)
        p = x.shape[1]
        nl_sd: list[dict[str, float]] = [{} for _ in terms]
        for k, (ti, name) in enumerate(nl_index):
            nl_sd[ti][name] = float(np.sqrt(max(cov_full[p + k, p + k], 0.0)))
        return Fit(terms, q, cov_full[:p, :p], slices, kept, lo, hi, residual,
                    inner(residual, residual), heldout, nl_sd, sig, d, corr)

    def tied(self, terms: Sequence[Term]) -> list[Term]:
        """The terms with the values each takes from the others (a Stribeck excess: the Coulomb
        term's reversal)."""
        return [(e, e.inherit(nl, terms, self.source)) for e, nl in terms]

    def _derivative(self, terms, q, slices, kept, ti, name, sig, x) -> np.ndarray:
        """∂(prediction)/∂(nonlinear parameter), by central differences (the terms that take
        the parameter from this one change with it)."""
        e, nl = terms[ti]
        value = nl[name]
        if e.shift:
            prediction = sig.tau_model + apply(x, q)
            return -self.slope(prediction)
        h = 1e-3 * abs(value) if value else 1e-6
        out = []
        for v in (value + h, value - h):
            trial = self.tied(terms[:ti] + [(e, dict(nl, **{name: v}))] + terms[ti + 1:])
            out.append(sum(apply(columns(f, sig, fnl)[:, kept[j]], q[slices[j]])
                           for j, (f, fnl) in enumerate(trial)
                           if j == ti or (not f.shift and fnl != terms[j][1])))
        return (out[0] - out[1]) / (2 * h)

    def refine(self, terms: list[Term], steps: int = 2, index: int = -1) -> list[Term]:
        """Gauss-Newton on one term's continuous nonlinear parameters (the last by default), on
        every sample (the scans may have used a subset): the residual regressed on the design and
        the derivatives of the prediction with respect to them; a step is kept only when it
        lowers the error."""
        ti = index % len(terms)
        e, nl = terms[ti]
        names = [n for n in nl if n not in e.discrete]
        if e.shift or not names:
            return terms
        span = e.nl_bounds(self.signals(0.0))
        fit = self.fit(terms, detail=False)
        for _ in range(steps):
            x = design(fit)
            d = [self._derivative(terms, fit.q, fit.slices, fit.kept, ti, n, fit.sig, x)
                 for n in names]
            jac = np.column_stack([x, *d])
            scale = np.sqrt(np.einsum("ij,ij->j", jac, jac) / self.n)
            scale = np.where(scale > 0, scale, 1.0)
            js = jac / scale
            step = np.linalg.lstsq(cross(js, js), project(js, fit.residual), rcond=1e-12)[0] / scale
            new = dict(nl)
            for k, n in enumerate(names):
                lo, hi = span.get(n, (-np.inf, np.inf))
                lo, hi = max(0.5 * nl[n], lo), min(2.0 * nl[n], hi)
                new[n] = float(np.clip(nl[n] + step[x.shape[1] + k], lo, max(lo, hi)))
            trial = terms[:ti] + [(e, new)] + terms[ti + 1:]
            trial_fit = self.fit(trial, detail=False)
            if trial_fit.sse >= fit.sse:
                break
            terms, nl, fit = trial, new, trial_fit
        return terms

    def polish(self, terms: list[Term]) -> list[Term]:
        """Every term's nonlinear parameters refitted with all the others in (`repolish`); a
        second pass when the first lowered the error by more than the noise (a lag and a
        smoothing speed move each other)."""
        sse = self.fit(terms, detail=False).sse
        for _ in range(POLISH_PASSES):
            for ti in range(len(terms)):
                terms = self.repolish(terms, ti)
            new = self.fit(terms, detail=False).sse
            if sse - new < MIN_POLISH_GAIN * self.noise ** 2 * self.n:
                break
            sse = new
        return terms

    def repolish(self, terms: list[Term], ti: int) -> list[Term]:
        """Term `ti`'s nonlinear parameters chosen again with the others in: a smoothing speed or
        shape chosen before a later effect came in, from its current values (each discrete
        choice) and from a fresh scan on top of the others (a refinement alone moves a
        smoothing speed by at most a factor of 4)."""
        e, nl = terms[ti]
        starts = e.alternatives(nl)
        if e.nonlinear or e.shift:
            others = terms[:ti] + terms[ti + 1:]
            fresh = self.scan(others, e, self.fit(others))
            if fresh is not None:
                starts.append(fresh)
        options = [self.refine(terms[:ti] + [(e, alt)] + terms[ti + 1:], index=ti)
                   for alt in starts]
        return min(options, key=lambda t: self.fit(t, detail=False).sse)

    def contribution(self, fit: Fit, ti: int) -> np.ndarray:
        """The torque the fit's term `ti` adds (for `delay`: the change of the whole prediction)."""
        e, nl = fit.terms[ti]
        if e.shift:
            others = [t for t in fit.terms if not t[0].shift]
            return self.prediction(fit) - self.prediction(self.fit(others))
        x = columns(e, fit.sig, nl)[:, fit.kept[ti]]
        return apply(x, fit.q[fit.slices[ti]])

    def prediction(self, fit: Fit) -> np.ndarray:
        return self.y - fit.residual

    def params(self, fit: Fit, ti: int) -> dict[str, ParamValue]:
        """The user's parameters of term `ti`, corrected for a fitted torque-constant error."""
        e, nl = fit.terms[ti]
        units = {p.name: p.unit for p in e.params}
        if e.shift:
            return {"d": ParamValue(nl["d"], COVERAGE * fit.nl_sd[ti].get("d", 0.0), "s")}
        keep = fit.kept[ti]
        q = np.zeros(keep.size)
        q[keep] = fit.q[fit.slices[ti]]
        cov = np.zeros((keep.size, keep.size))
        cov[np.ix_(keep, keep)] = fit.cov[fit.slices[ti], fit.slices[ti]]
        scale = 1.0
        if e.id != "kt":
            for tj, (other, _) in enumerate(fit.terms):
                if other.id == "kt":
                    scale = 1.0 + float(fit.q[fit.slices[tj]][0])
        out = e.report(fit.sig, q / scale, cov / scale ** 2, nl, fit.nl_sd[ti])
        for i, spec in enumerate(e.params[: keep.size]):
            if spec.name not in e.nonlinear and not keep[i]:
                out.pop(spec.name, None)
        return {n: ParamValue(v, COVERAGE * sd, units.get(n, "")) for n, (v, sd) in out.items()}

    def scan(self, terms: list[Term], e: Effect, base: Fit) -> dict[str, float] | None:
        """The nonlinear values of `e` that best explain `base`'s residual (None: none to try)."""
        if e.shift:
            return self._scan_delay(terms, base)
        grid = [e.inherit(g, terms, self.source) for g in e.nl_grid(base.sig, base.residual)]
        if not grid:
            return None
        if len(grid) == 1:
            return grid[0]
        sig, residual, basis, weight = self._scan_view(base)

        def gain(nl: Mapping[str, float]) -> float:
            return projection_gain(e.columns(sig, nl), basis, residual)

        gains = [gain(nl) for nl in grid]
        if weight * max(gains) < SCAN_FLOOR * self.noise ** 2 * self.n:
            return grid[int(np.argmax(gains))]  # nothing there to refine
        # the best of each discrete choice (a friction shape), refined, then the best of those
        groups: dict[tuple, int] = {}
        for i, nl in enumerate(grid):
            key = tuple(nl[n] for n in e.discrete if n in nl)
            if key not in groups or gains[i] > gains[groups[key]]:
                groups[key] = i
        refined = [self._refine_scan(e, grid, grid[i], gains[i], gain) for i in groups.values()]
        return max(refined, key=gain)

    def _refine_scan(self, e: Effect, grid: list[dict[str, float]], best: dict[str, float],
                     best_gain: float, gain) -> dict[str, float]:
        """A grid point's continuous values refined by golden section between its neighbours
        (and a resonance's damping tried at its scanned values first)."""
        if e.id == "compliance":
            for zeta in e.zetas:
                nl = dict(best, zeta=zeta)
                g = gain(nl)
                if g > best_gain:
                    best, best_gain = nl, g
        for name in best:
            if name in e.discrete:
                continue
            values = sorted({g[name] for g in grid} | ({best[name]} if name == "zeta" else set()))
            if name == "zeta":
                values = sorted(set(values) | set(e.zetas))
            i = values.index(best[name])
            lo, hi = values[max(i - 1, 0)], values[min(i + 1, len(values) - 1)]
            best = golden(lambda v: gain(dict(best, **{name: v})), best, name, lo, hi)
        return best

    def _scan_view(self, base: Fit) -> tuple[Signals, np.ndarray, np.ndarray, float]:
        """What scans project on: the signals, residual and model basis at a random subset of
        `SCAN_SAMPLES` samples when the trace is longer (random, so that no frequency aliases),
        and the weight that scales a subset's gain to the whole trace."""
        if self.n <= SCAN_SAMPLES:
            return base.sig, base.residual, orthonormal(design(base)), 1.0
        if self._subset is None:
            rng = np.random.default_rng(0)
            self._subset = np.sort(rng.choice(self.n, SCAN_SAMPLES, replace=False))
        idx = self._subset
        key = ("subset", round(base.delay, 12))
        if key not in base.sig.cache:
            theta = None if self.theta is None else self.theta[idx]
            base.sig.cache[key] = self.source.at(self.u[idx] - base.delay * self.time_scale,
                                                 self.t[idx], theta)
        return (base.sig.cache[key], base.residual[idx], orthonormal(design(base)[idx]),
                self.n / SCAN_SAMPLES)


    def _scan_delay(self, terms: list[Term], base: Fit) -> dict[str, float]:
        """Gauss-Newton on the lag d: the prediction's time derivative as regressor, refitted at
        the shifted signals; a step that does not lower the error is halved (up to 12 steps, or
        until a step is below a microsecond)."""
        lo, hi = Delay.limits
        others = [t for t in terms if not t[0].shift]
        d, fit = base.delay, base
        for i in range(12):
            slope = -self.slope(self.prediction(fit))
            step = inner(slope, fit.residual) / max(inner(slope, slope), 1e-300)
            if i == 0 and step ** 2 * inner(slope, slope) < SCAN_FLOOR * self.noise ** 2 * self.n:
                return {"d": float(np.clip(d + step, lo, hi))}  # a lag that explains nothing
            for _ in range(5):
                trial_d = float(np.clip(d + step, lo, hi))
                trial = self.fit(others + [(EFFECTS["delay"], {"d": trial_d})], detail=False)
                if trial.sse < fit.sse or fit is base and i == 0 and base.delay == trial_d:
                    break
                step /= 2
            else:
                break
            d, fit = trial_d, trial
            if abs(step) < 1e-6:
                break
        return {"d": d}


def golden(gain, nl: dict[str, float], name: str, lo: float, hi: float,
           steps: int = 8) -> dict[str, float]:
    """Golden-section search of one nonlinear parameter on [lo, hi] for the largest gain(v)."""
    r = (np.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - r * (b - a), a + r * (b - a)
    gc, gd = gain(c), gain(d)
    for _ in range(steps):
        if gc > gd:
            b, d, gd = d, c, gc
            c = b - r * (b - a)
            gc = gain(c)
        else:
            a, c, gc = c, d, gd
            d = a + r * (b - a)
            gd = gain(d)
    v = c if gc > gd else d
    return dict(nl, **{name: v}) if max(gc, gd) >= gain(nl[name]) else nl


def folds_of(u: np.ndarray, period: float) -> list[slice]:
    """Held-out folds: one per period of the trace (a partial period at either end joins its
    neighbour when shorter than half a period), or blocked segments with fewer than three."""
    k = np.floor(u / period).astype(int)
    edges = list(np.flatnonzero(np.diff(k)) + 1)
    half = 0.5 * u.size * period / max(u[-1] - u[0], period)
    if edges and edges[0] < half:
        edges.pop(0)
    if edges and u.size - edges[-1] < half:
        edges.pop()
    bounds = np.array([0, *edges, u.size])
    if bounds.size - 1 < 3:
        bounds = np.linspace(0, u.size, MIN_BLOCK_FOLDS + 1).astype(int)
    return [slice(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:]) if b > a]


def solve_with_folds(x: np.ndarray, z: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                     folds: list[slice]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The bounded fit on all data, the held-out squared error of each fold (fit without it), and
    the Gram matrix xᵀx. Columns are scaled to unit RMS inside, from that Gram matrix."""
    p = x.shape[1]
    grams = [(cross(x[f], x[f]), project(x[f], z[f]), inner(z[f], z[f])) for f in folds]
    if p == 0:
        return np.zeros(0), np.array([c for _, _, c in grams]), np.zeros((0, 0))
    gram = sum(a for a, _, _ in grams)
    scale = np.sqrt(np.diag(gram) / x.shape[0])
    scale = np.where(scale > 0, scale, 1.0)
    outer = np.outer(scale, scale)
    g, b = gram / outer, sum(c for _, c, _ in grams) / scale
    lo_s, hi_s = lo * scale, hi * scale
    q = solve_bounded(g, b, lo_s, hi_s)
    gf = np.array([a for a, _, _ in grams]) / outer
    bf = np.array([c for _, c, _ in grams]) / scale
    cf = np.array([c for _, _, c in grams])
    qf = solve_bounded_many(g - gf, b - bf, lo_s, hi_s)
    heldout = cf - 2 * np.einsum("kj,kj->k", qf, bf) + np.einsum("kj,kjl,kl->k", qf, gf, qf)
    return q / scale, heldout, gram


def correlation_length(r: np.ndarray) -> int:
    """Lags (tried in powers of two) until the residual's autocorrelation falls below 0.05."""
    x = r - r.mean()
    c0 = inner(x, x)
    if c0 <= 0:
        return 1
    lag = 1
    while lag < x.size // 4:
        if inner(x[lag:], x[:-lag]) / c0 < 0.05:
            return lag
        lag *= 2
    return lag


def robust_covariance(blocks: Sequence[np.ndarray], residual: np.ndarray, corr_length: int,
                      gram: np.ndarray | None = None) -> np.ndarray:
    """Sandwich covariance A⁻¹ (Σ_b g_b g_bᵀ) A⁻¹ over contiguous blocks a few correlation lengths
    long (batch means), so correlated residuals widen the uncertainty as they should; the
    Jacobian comes as blocks of columns side by side (never copied into one), `gram` is the
    first block's Gram matrix when the caller has it."""
    n = residual.size
    widths = [b.shape[1] for b in blocks]
    p = sum(widths)
    if p == 0:
        return np.zeros((0, 0))
    length = max(4 * corr_length, 16)
    nb = max(n // length, 2)
    edges = np.linspace(0, n, nb + 1).astype(int)[:-1]
    g = np.column_stack([np.add.reduceat(b * residual[:, None], edges, axis=0) for b in blocks])
    a = np.empty((p, p))
    starts = np.cumsum([0, *widths])
    for i, bi in enumerate(blocks):
        for j in range(i, len(blocks)):
            block = gram if i == j == 0 and gram is not None else cross(bi, blocks[j])
            a[starts[i]:starts[i + 1], starts[j]:starts[j + 1]] = block
            a[starts[j]:starts[j + 1], starts[i]:starts[i + 1]] = block.T
    scale = np.sqrt(np.diag(a) / n)
    scale = np.where(scale > 0, scale, 1.0)
    outer = np.outer(scale, scale)
    a_inv = np.linalg.pinv(a / outer) / outer
    return a_inv @ (g.T @ g) @ a_inv * nb / (nb - 1)


def design(fit: Fit) -> np.ndarray:
    cols = [columns(e, fit.sig, nl)[:, k] for (e, nl), k in zip(fit.terms, fit.kept) if not e.shift]
    return np.column_stack(cols) if cols else np.zeros((fit.residual.size, 0))


def delay_column(problem: AxisProblem, fit: Fit) -> np.ndarray:
    return -problem.slope(problem.prediction(fit))[:, None]
