"""What a residual is made of (E7): the noise level of a trace, whether a residual is noise or
structure, its error figures, and where in the cycle the error sits.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.special import chdtrc

from app.diagnose.linalg import correlation, inner
from app.diagnose.signals import CycleSignals, Signals, hann
from app.wording import axis_label

#: A residual is structured when its repeatable part is significant (p below this) …
STRUCTURE_P = 1e-3
#: … and its mean square is at least this share of the noise variance: a model is never perfect,
#: and smaller systematic errors (a coarse cycle interpolated, a period estimate 1e-4 off, the
#: cycle's own smoothing) are not an effect worth naming.
NOISE_MARGIN = 0.05
LJUNG_BOX_LAGS = 20
#: Periods needed to judge repeatability against the spread between periods (else against σ).
MIN_PERIODS = 3

PHASES = ("accelerating", "decelerating", "constant speed", "dwell", "reversal")
#: Shares of the peak speed / acceleration below which an axis rests / moves at constant speed,
#: and the speed band around a sign change that counts as a reversal.
STILL, STEADY, REVERSAL_BAND = 0.02, 0.02, 0.1


@dataclass(frozen=True)
class ErrorFigures:
    """RMS, normalised RMS (RMS / RMS of the measured torque), peak |error| and R²."""

    rms: float
    nrms: float
    peak: float
    r2: float


@dataclass(frozen=True)
class PhaseRow:
    """The error in one phase of the cycle: its share of time and of the squared error, its RMS,
    and the correlation of the residual with sign(ω) there (≈ ±1: it changes sign with speed)."""

    phase: str
    time_share: float
    rms: float
    error_share: float
    with_speed_sign: float


@dataclass(frozen=True)
class StructureTest:
    """Whether a residual is noise: the p-value of its repeatable part (phase bins over the
    periods), the mean square of that part in units of σ², the Ljung-Box p-value of its whiteness
    (for information: coloured noise is noise) and its mean square over σ²."""

    p_phase: float
    repeatable: float
    p_white: float
    mse_ratio: float

    @property
    def structured(self) -> bool:
        return self.p_phase < STRUCTURE_P and self.repeatable > NOISE_MARGIN


def noise_level(y: np.ndarray, u: np.ndarray, period: float) -> float:
    """σ of the measurement noise from what does not repeat: each sample against the next period
    interpolated at the same phase, var(d) = σ² (1 + (1−a)² + a² + 2a(1−a)ρ₁) with ρ₁ the lag-1
    correlation of the noise (coloured noise); second differences when the trace holds a single
    period."""
    k = np.floor(u / period).astype(int)
    s = u - k * period
    dt = float(np.median(np.diff(u)))
    diffs, weights, mixes = [], [], []
    # a trace's times increase: each period is a run of samples
    starts = np.concatenate(([0], np.flatnonzero(np.diff(k)) + 1))
    kinds, ends = k[starts], np.append(starts[1:], k.size)
    for p in range(kinds.size - 1):
        if kinds[p + 1] != kinds[p] + 1:
            continue
        here, there = slice(starts[p], ends[p]), slice(starts[p + 1], ends[p + 1])
        sn, yn = s[there], y[there]
        if sn.size < 2:
            continue
        sh = s[here]
        j = np.searchsorted(sn, sh) - 1
        ok = (j >= 0) & (j + 1 < sn.size)
        j = j[ok]
        gap = sn[j + 1] - sn[j]
        near = gap < 3.0 * dt
        j, gap = j[near], gap[near]
        a = (sh[ok][near] - sn[j]) / gap
        diffs.append(y[here][ok][near] - (yn[j] * (1 - a) + yn[j + 1] * a))
        weights.append(1 + (1 - a) ** 2 + a ** 2)
        mixes.append(2 * a * (1 - a))
    d = np.concatenate(diffs) if diffs else np.zeros(0)
    if d.size < 10:
        d2 = y[2:] - 2 * y[1:-1] + y[:-2]
        return float(np.sqrt(np.mean(d2 ** 2) / 6))
    # robust to the few samples where something sharp moves by a sample between periods (a
    # backlash edge, a turn of the power flow): the median absolute deviation, as a Gaussian σ
    spread = 1.4826 * float(np.median(np.abs(d - np.median(d))))
    inliers = np.abs(d) <= 5.0 * max(spread, 1e-300)
    d = d[inliers]
    rho = float(np.clip(correlation(d[1:], d[:-1]), 0.0, 0.999)) if d.size > 2 else 0.0
    scale = np.concatenate(weights)[inliers] + rho * np.concatenate(mixes)[inliers]
    # a Gaussian cut at 5σ keeps 1 − 5.7e-7 of its variance: no correction needed
    return float(np.sqrt(inner(d, d) / float(np.sum(scale))))


def structure_test(r: np.ndarray, u: np.ndarray, period: float, sigma: float) -> StructureTest:
    """Is `r` noise of level σ? Its repeatable part: the mean per phase bin over the periods,
    judged against the spread of the per-period bin means (which holds whatever colour the noise
    has; bins are widened until neighbours' spreads are nearly independent), or against σ²/n with
    fewer than `MIN_PERIODS` periods; Ljung-Box for its whiteness."""
    var = max(sigma * sigma, 1e-300)  # a noise-free trace: σ = 0
    n = r.size
    per_period = n / max(u[-1] - u[0], period) * period
    m = int(np.clip(per_period // 8, 4, 200))
    phase = np.mod(u, period) / period
    k = np.floor(u / period).astype(int)
    k -= k.min()
    while True:
        bins = np.minimum((phase * m).astype(int), m - 1)
        counts = np.bincount(bins, minlength=m)
        have = counts > 0
        mean = np.where(have, np.bincount(bins, weights=r, minlength=m) / np.maximum(counts, 1),
                        0.0)
        spread = _period_spread(r, k, bins, m) if k.max() + 1 >= MIN_PERIODS else None
        if spread is None:
            var_mean = np.where(have, var / np.maximum(counts, 1), np.inf)
            break
        var_mean, neighbours = spread
        if neighbours < 0.3 or m <= 4:
            break
        m //= 2
    stat = float(np.sum(mean[have] ** 2 / var_mean[have]))
    p_phase = float(chdtrc(int(have.sum()), stat))
    repeatable = max(float(np.sum(counts[have] * (mean[have] ** 2 - var_mean[have])) / n), 0.0) \
        / var
    x = r - r.mean()
    c0 = inner(x, x)
    lags = np.arange(1, min(LJUNG_BOX_LAGS, n // 4) + 1)
    rho = np.array([inner(x[lag:], x[:-lag]) / c0 for lag in lags]) if c0 > 0 else np.zeros(
        lags.size)
    q = n * (n + 2) * float(np.sum(rho ** 2 / (n - lags)))
    return StructureTest(p_phase, repeatable, float(chdtrc(lags.size, q)),
                         float(np.mean(r ** 2)) / var)


def _period_spread(r: np.ndarray, k: np.ndarray, bins: np.ndarray,
                   m: int) -> tuple[np.ndarray, float] | None:
    """The variance of each bin's mean over the periods, from the spread of the per-period bin
    means around it (pooled over bins), and the correlation of neighbouring bins' deviations;
    None when a bin is seen in fewer than two periods."""
    cells = k * m + bins
    c_counts = np.bincount(cells, minlength=(k.max() + 1) * m)
    full = c_counts >= 2
    periods = np.bincount(np.flatnonzero(full) % m, minlength=m)
    have = np.bincount(bins, minlength=m) > 0
    if not np.all(periods[have] >= 2):
        return None
    c_means = np.bincount(cells, weights=r, minlength=c_counts.size) / np.maximum(c_counts, 1)
    per_bin = np.bincount(np.flatnonzero(full) % m, weights=c_means[full],
                          minlength=m) / np.maximum(periods, 1)
    dev = np.where(full, c_means - np.tile(per_bin, k.max() + 1), 0.0)
    # robust to a few cells where something sharp moves by a sample between periods: the median
    # absolute deviation as a Gaussian σ, corrected for the mean taken out of each bin (K − 1)/K
    kept = periods[np.flatnonzero(full) % m]
    scaled = dev[full] * np.sqrt(kept / np.maximum(kept - 1, 1))
    v = (1.4826 * float(np.median(np.abs(scaled)))) ** 2
    pair = full[:-1] & full[1:] & (np.arange(dev.size - 1) % m != m - 1)
    neighbours = correlation(dev[:-1][pair], dev[1:][pair]) if pair.sum() > 2 else 0.0
    return np.where(have, v / np.maximum(periods, 1), np.inf), neighbours


def figures(measured: np.ndarray, residual: np.ndarray) -> ErrorFigures:
    """RMS, NRMS, peak and R² of a residual."""
    rms = float(np.sqrt(np.mean(residual ** 2)))
    ref = float(np.sqrt(np.mean(measured ** 2)))
    sst = float(np.sum((measured - measured.mean()) ** 2))
    return ErrorFigures(rms, rms / ref if ref > 0 else float("inf"),
                        float(np.max(np.abs(residual))),
                        1.0 - inner(residual, residual) / sst if sst > 0 else float("nan"))


def phase_labels(source: CycleSignals, sig: Signals) -> np.ndarray:
    """The phase (index into PHASES) of each sample, decided on the cycle grid: reversal where the
    speed crosses a band around zero with opposite signs on its two sides, else dwell, else by α."""
    w, a = source.omega_m, source.alpha_m
    still = np.abs(w) < STILL * source.omega_ref
    steady = np.abs(a) < STEADY * source.alpha_ref
    label = np.where(w * a > 0, 0, 1)
    label = np.where(steady, 2, label)
    label = np.where(still & steady, 3, label)
    band = np.abs(w) < REVERSAL_BAND * source.omega_ref
    n = w.size
    if band.any() and not band.all():
        start = int(np.flatnonzero(~band)[0])
        order = (np.arange(n) + start) % n
        b = band[order]
        i = 0
        while i < n:
            if b[i]:
                j = i
                while j < n and b[j]:
                    j += 1
                before, after = w[order[i - 1]], w[order[j % n]]
                if before * after < 0:
                    run = order[i:j]
                    label[run[label[run] != 3]] = 4
                i = j
            else:
                i += 1
    jj, j1, ww = source.grid.weights(sig.u)
    return np.where(ww < 0.5, label[jj], label[j1])


def phase_table(residual: np.ndarray, labels: np.ndarray,
                omega: np.ndarray) -> tuple[PhaseRow, ...]:
    """The error by phase of the cycle."""
    total = max(inner(residual, residual), 1e-300)
    rows = []
    for i, name in enumerate(PHASES):
        m = labels == i
        if not m.any():
            continue
        r = residual[m]
        sgn = np.sign(omega[m])
        corr = correlation(r, sgn)
        rows.append(PhaseRow(name, float(m.mean()), float(np.sqrt(np.mean(r ** 2))),
                             inner(r, r) / total, corr))
    return tuple(rows)


def describe(axis: str, rows: Sequence[PhaseRow], residual: np.ndarray, sig: Signals) -> str:
    """Where a residual sits, in one sentence: the phase holding most more of the squared error
    than of the time, and what the residual follows."""
    if not rows:
        return f"{axis_label(axis)}: no samples"
    top = max(rows, key=lambda r: r.error_share - r.time_share)
    text = (f"{axis_label(axis)}: {100 * top.error_share:.0f} % of the squared error is in the "
            f"{top.phase}")
    text += " phases" if top.phase != "reversal" else "s of speed"
    text += f" ({100 * top.time_share:.0f} % of the time)"
    moving = np.abs(sig.omega_m) > STILL * sig.source.omega_ref
    traits = []
    if moving.sum() > 2:
        r = residual[moving]
        corr, label = max((abs(correlation(r, x)), label) for label, x in (
            ("changes sign with speed", np.sign(sig.omega_m[moving])),
            ("follows the acceleration", sig.alpha_m[moving]),
            ("follows the speed", sig.omega_m[moving])))
        if corr > 0.5:
            traits.append(label)
    spec = np.abs(np.fft.rfft((residual - residual.mean()) * hann(residual.size)))
    freq = np.fft.rfftfreq(residual.size, sig.step)
    keep = freq > 4.0 / sig.source.grid.period
    if keep.any():
        peak = int(np.argmax(np.where(keep, spec, 0.0)))
        if spec[peak] > 5 * np.median(spec[keep]):
            traits.append(f"strongest at {freq[peak]:.3g} Hz")
    return text + (", residual " + ", ".join(traits) if traits else "")


