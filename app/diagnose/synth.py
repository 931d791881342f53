"""Synthetic measured traces: the engine's τ_m(t) plus hidden effects, noise and quantisation (E7).

For the tests, the tutorial, and users who want to see what each effect looks like. The trace
starts `offset` seconds into the cycle (the scope's trigger is not the cycle's start), holds
several periods at a given sample rate, and is reproducible from its seed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
from scipy.signal import lfilter

from app.diagnose.effects import CycleSignals, effect
from app.engine.timedomain import EfficiencyMode
from app.model.catalog import Pds, Transmission
from app.model.cycle import LoadCycle
from app.model.measurement import MeasuredAxis, MeasuredTrace, PeriodicGrid

#: Backlash is outside the effect library on purpose: the diagnosis must call it unexplained.
OUTSIDE_LIBRARY = ("backlash",)
#: Where in its sampling interval each sample is taken (share of a step: off rows and midpoints).
SAMPLE_PHASE = 0.37
#: Effects the synthesiser applies itself, not through their regressor.
SPECIAL = ("backlash", "kt", "delay")


@dataclass(frozen=True)
class Hidden:
    """An effect to hide in the trace, with its user parameters; on all axes unless `axes`."""

    effect: str
    params: Mapping[str, float] = field(default_factory=dict)
    axes: tuple[str, ...] | None = None

    def applies(self, axis: str) -> bool:
        return self.axes is None or axis in self.axes


@dataclass(frozen=True)
class SynthSettings:
    """How the trace is recorded: periods, rate (Hz), noise σ as a share of the PDS's rated
    torque, torque quantum (N·m), speed noise as a share of the peak speed, start offset (s);
    and the realism of a real recording: time stamps jittered by a share of the step and a share
    of samples dropped, AR(1) noise of that lag-1 correlation (same σ), and the machine's period
    longer than the cycle's by a relative error."""

    periods: int = 10
    rate: float = 4000.0
    noise: float = 0.005
    quantum: float = 0.0
    speed_noise: float = 0.001
    offset: float = 0.003
    seed: int = 0
    with_angle: bool = False
    jitter: float = 0.0
    dropped: float = 0.0
    rho: float = 0.0
    period_error: float = 0.0


def synthesize(cycle: LoadCycle, pds: Pds, transmission: Transmission,
               hidden: Sequence[Hidden] = (), settings: SynthSettings = SynthSettings(),
               axes: Sequence[str] | None = None,
               mode: EfficiencyMode = "power-flow") -> MeasuredTrace:
    """A measured trace of the pair on the cycle with the hidden effects (see module)."""
    rng = np.random.default_rng(settings.seed)
    grid = PeriodicGrid.of(cycle.t, cycle.period)
    t = time_stamps(settings, cycle.period * (1.0 + settings.period_error), rng)
    n = t.size
    # each sample a fraction of a step into its interval, so that none falls exactly on a cycle
    # row or midway between two, where the speed crosses zero and the power flow (E2) would be
    # decided by rounding
    u = (t + SAMPLE_PHASE / settings.rate) / (1.0 + settings.period_error) + settings.offset
    out = []
    for axis in cycle.axes:
        if axes is not None and axis.name not in axes:
            continue
        source = CycleSignals(axis, grid, pds, transmission, mode)
        mine = [h for h in hidden if h.applies(axis.name)]
        lag = sum(float(h.params["d"]) for h in mine if h.effect == "delay")
        motion = source.at(u, t)
        placed = [(h, effect(h.effect)) for h in mine if h.effect not in SPECIAL]
        values = {id(h): {**e.defaults(source), **h.params} for h, e in placed}
        for h, e in placed:  # a Stribeck excess rides on the Coulomb term's reversal
            values[id(h)] = e.inherit(values[id(h)], [(f, values[id(g)]) for g, f in placed],
                                      source)
        # load-side torques are load torque: the power flow follows τ_l + Δτ_l (E2)
        rows = source.at(grid.x, grid.x)
        load = sum((transmission.ratio * e.contribution(rows, values[id(h)]) / rows.factor
                    for h, e in placed if e.side == "load" and e.torque), np.zeros(grid.x.size))
        if np.any(load):
            source = source.with_load(source.closed(load))
        sig = source.at(u - lag, t)
        tau = sig.tau_model + sum((e.contribution(sig, values[id(h)]) for h, e in placed),
                                  np.zeros(n))
        scale = 1.0
        for h in mine:
            if h.effect == "backlash":
                tau = backlash(tau, sig, pds.j_m, float(h.params["gap"]))
            elif h.effect == "kt":
                scale *= 1.0 + float(h.params["kt_error"])
        tau = scale * tau + coloured_noise(rng, settings.noise * pds.tau_rated, settings.rho, n)
        if settings.quantum > 0:
            tau = np.round(tau / settings.quantum) * settings.quantum
        omega = motion.omega_m + rng.normal(0.0, settings.speed_noise * source.omega_ref, n)
        out.append(MeasuredAxis(axis.name, omega, tau,
                                motion.theta_m if settings.with_angle else None))
    note = ", ".join(f"{h.effect}({', '.join(f'{k}={v:g}' for k, v in h.params.items())})"
                     for h in hidden) or "no hidden effect"
    return MeasuredTrace(f"synthetic {cycle.name}", t, tuple(out), "kaplane synth",
                         (f"hidden: {note}; seed {settings.seed}",))


def time_stamps(settings: SynthSettings, period: float, rng: np.random.Generator) -> np.ndarray:
    """Sample instants over the periods: a uniform clock, each stamp moved by up to ±jitter/2 of
    a step (so they stay in order), and a share of them dropped at random."""
    n = int(round(settings.periods * period * settings.rate))
    t = (np.arange(n) + settings.jitter * rng.uniform(-0.5, 0.5, n)) / settings.rate
    if settings.dropped > 0:
        t = t[rng.uniform(size=n) >= settings.dropped]
    return t - t[0]


def coloured_noise(rng: np.random.Generator, sigma: float, rho: float, n: int) -> np.ndarray:
    """AR(1) noise e_k = ρ e_(k−1) + √(1 − ρ²) w_k of marginal σ, started in its steady state."""
    w = rng.normal(0.0, sigma, n)
    if rho == 0:
        return w
    b = np.sqrt(1 - rho ** 2)
    return lfilter([b], [1, -rho], w, zi=[(1 - b) * w[0]])[0]  # e_0 = w_0


def backlash(tau: np.ndarray, sig, j_m: float, gap: float) -> np.ndarray:
    """A gap of `gap` rad at the motor: after each reversal, until the motor has crossed it, the
    motor only accelerates its own rotor (τ = J_m α_m) and the load torque is missing."""
    sign = np.sign(sig.omega_m)
    idx = np.flatnonzero(sign != 0)
    if idx.size == 0:
        return tau
    filled = sign[idx][np.maximum(np.searchsorted(idx, np.arange(sign.size), side="right") - 1, 0)]
    starts = np.concatenate(([0], np.flatnonzero(np.diff(filled) != 0) + 1))
    segment = np.repeat(np.arange(starts.size), np.diff(np.append(starts, sign.size)))
    travelled = np.abs(sig.theta_m - sig.theta_m[starts][segment])
    inside = (travelled < gap) & (segment > 0)
    return np.where(inside, j_m * sig.alpha_m, tau)
