"""Measured drive traces from first principles, to judge the diagnosis on physics it did not make.

Independent of app/diagnose on purpose (issue 9): nothing here reads the identification's
regressors. Hidden effects act where they physically act. On the load side (friction of a guide
or bearing, a load-inertia, payload or static-load error, a transmission losing more than its
catalogue) they enter the load torque τ_l and reach the motor through the ratio and the power
flow of the *total* load torque (SPEC E2):

    τ_m = c(t) τ_l' / i + i (J_m + J_t) α_l,   c = 1/η while τ_l' ω_l ≥ 0, η_r otherwise

On the motor side (rotor bearings and seals, rotor inertia, cogging, a sensor offset) they add to
τ_m directly; the measurement scales it (torque constant) and delays it. Friction is smooth
through a reversal (pre-sliding: F tanh(ω/ε) or F (2/π) atan(ω/ε)). Two effects lie outside any
library on purpose (a friction bump at one position of the load, backlash). The recording is a
real one's: jittered and dropped time stamps, a start anywhere, not a whole number of periods, a
period 1e-4 off, white or AR(1) noise, quantisation, speed noise; the truth is evaluated from the
fine cycle while the diagnosis is given one sampled 4-8 times coarser. Every effect's size is
given in σ of the residual it causes (the RMS of its own contribution over the noise σ).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Mapping, Sequence

import numpy as np
from scipy.interpolate import CubicSpline

from app.mechanics.axes import GRAVITY, AxisSpec, Mechanism, axis_cycle
from app.mechanics.motion import Move, sample_moves
from app.model.catalog import Catalog, Pds, Transmission
from app.model.cycle import AxisCycle, LoadCycle, with_axes
from app.model.measurement import MeasuredAxis, MeasuredTrace

#: Where each kind of hidden effect can act; the first side is the usual one.
SIDES: dict[str, tuple[str, ...]] = {
    "coulomb": ("load", "motor"), "viscous": ("load", "motor"), "stribeck": ("load", "motor"),
    "inertia": ("load", "motor"), "payload": ("load",), "static": ("load",),
    "efficiency": ("load",), "offset": ("motor", "load"), "kt": ("motor",), "delay": ("motor",),
    "cogging": ("motor",), "bump": ("load",), "backlash": ("motor",),
}
#: The kinds no effect library is expected to hold: the diagnosis should call them unexplained.
OUT_OF_LIBRARY = ("bump", "backlash")
#: Physical bounds of amplitudes that are relative or absolute, whatever size was asked for.
LIMITS = {"kt": 0.3, "efficiency": 0.4, "delay": 0.01, "static": 0.5, "payload": 5.0}
#: The parameter each kind is scaled by to reach its size in σ.
AMPLITUDE = {"coulomb": "F", "viscous": "b", "stribeck": "F_s", "inertia": "dJ", "payload": "dm",
             "static": "scale", "efficiency": "loss", "offset": "tau_0", "kt": "k", "delay": "d",
             "cogging": "A", "bump": "F_b", "backlash": "gap"}
#: Parameters scaled with the amplitude: a Stribeck curve keeps the ratio of its breakaway
#: excess to its Coulomb level.
SCALED_WITH = {"stribeck": ("F",)}


# --- the machine: load-side motion and torque at any cycle time -------------------------------

@dataclass(frozen=True)
class LoadState:
    """One axis at the load shaft at cycle times s: angle, speed, acceleration, torque (total and
    static part) and the torque's sensitivity to the payload mass (None when it has none)."""

    theta: np.ndarray
    omega: np.ndarray
    alpha: np.ndarray
    tau: np.ndarray
    tau_static: np.ndarray
    dtau_dpayload: np.ndarray | None


class SplineAxis:
    """A cycle axis read between its rows by periodic cubic splines (smooth truth between the
    rows of a fine cycle; exactly the rows at the rows)."""

    def __init__(self, cycle: LoadCycle, axis: AxisCycle):
        t = cycle.t - cycle.t[0]
        wraps = cycle.period - t[-1] > 1e-12 * cycle.period
        if wraps:  # close it: the first row again one period later
            t = np.append(t, cycle.period)
        self.period = cycle.period
        zero = np.zeros_like(axis.tau)
        columns = {"omega": axis.omega, "alpha": axis.alpha, "tau": axis.tau,
                   "tau_static": zero if axis.tau_static is None else axis.tau_static}
        payload = axis.extras.get("dtau_dpayload")
        if payload is not None:
            columns["dtau_dpayload"] = payload
        opened = {k: np.asarray(v, float)[: t.size - 1] for k, v in columns.items()}
        self.splines = {k: CubicSpline(t, np.append(v, v[0]), bc_type="periodic")
                        for k, v in opened.items()}
        self.angle = self.splines["omega"].antiderivative()
        self.turn = float(self.angle(self.period) - self.angle(0.0))

    def state(self, s: np.ndarray) -> LoadState:
        k = np.floor(s / self.period)
        x = s - k * self.period
        sp = self.splines
        payload = sp["dtau_dpayload"](x) if "dtau_dpayload" in sp else None
        return LoadState(self.angle(x) - self.angle(0.0) + k * self.turn, sp["omega"](x),
                         sp["alpha"](x), sp["tau"](x), sp["tau_static"](x), payload)


class MechanismAxis:
    """A single-axis mechanism (app.mechanics.axes) evaluated exactly at any time from its motion
    law; the payload sensitivity r (ẍ + g) where the axis lifts (vertical), else none."""

    def __init__(self, spec: AxisSpec):
        self.spec = spec
        self.period = spec.period
        self.net = float(sum(m.distance for m in spec.moves))
        self.vertical = spec.mechanism.lifted_mass != 0.0

    def state(self, s: np.ndarray) -> LoadState:
        k = np.floor(s / self.period)
        x, v, a = sample_moves(self.spec.moves, s - k * self.period)
        m = self.spec.mechanism
        tau, tau_static = m.shaft_torque(v, a, np.zeros_like(s))
        payload = m.ratio * (a + GRAVITY) if self.vertical else None
        return LoadState((x + k * self.net) / m.ratio, v / m.ratio, a / m.ratio, tau, tau_static,
                         payload)


@dataclass(frozen=True)
class Machine:
    """A machine to record: its fine cycle (the truth is evaluated from it), a pair, and how
    the axes read at any time. `coarse(k)` is the cycle the diagnosis is given."""

    name: str
    cycle: LoadCycle
    pds: Pds
    transmission: Transmission
    axes: Mapping[str, SplineAxis | MechanismAxis]

    def coarse(self, factor: int) -> LoadCycle:
        """Every `factor`-th row of the fine cycle over the same period (4-8 in the benchmark)."""
        c = self.cycle
        rows = np.arange(0, c.t.size - 1, factor)
        closed = c.period - (c.t[-1] - c.t[0]) <= 1e-12 * c.period
        if closed and (c.t.size - 1) % factor == 0:
            rows = np.append(rows, c.t.size - 1)
        axes = tuple(AxisCycle(a.name, a.omega[rows], a.alpha[rows], a.tau[rows],
                               None if a.tau_static is None else a.tau_static[rows],
                               {q: v[rows] for q, v in a.extras.items()}) for a in c.axes)
        return replace(with_axes(c, axes), t=c.t[rows], name=f"{c.name} (1/{factor} rows)")


def spline_machine(cycle: LoadCycle, pds: Pds, transmission: Transmission) -> Machine:
    """A machine whose truth is its cycle file read by splines (the delta robot's cycles)."""
    return Machine(cycle.name, cycle, pds, transmission,
                   {a.name: SplineAxis(cycle, a) for a in cycle.axes})


def mechanism_machine(spec: AxisSpec, pds: Pds, transmission: Transmission) -> Machine:
    """A single-axis machine: the cycle of `axis_cycle` (with its payload column where the axis
    lifts) and its exact motion law between the rows."""
    axis = MechanismAxis(spec)
    cycle = axis_cycle(spec)
    if axis.vertical:
        a = cycle.axes[0]
        payload = axis.state(cycle.t - cycle.t[0]).dtau_dpayload
        cycle = with_axes(cycle, (replace(a, extras={**a.extras, "dtau_dpayload": payload}),))
    return Machine(spec.name, cycle, pds, transmission, {spec.axis: axis})


def single_axis(name: str, mechanism: Mechanism, moves: Sequence[Move], rate: float,
                axis: str = "axis1", description: str = "") -> AxisSpec:
    """An `AxisSpec` built in code (no process loads: real process forces are not steps)."""
    return AxisSpec(name, description or name, axis, mechanism, tuple(moves), (), rate)


def zero_torque_cycle(name: str, moves: Sequence[Move], rate: float, axis: str = "joint"
                      ) -> AxisSpec:
    """A joint whose rigid-body torque is compensated: the cycle's load torque is zero."""
    return single_axis(name, Mechanism("rotary-table", 1.0, 0.0, 0.0), moves, rate, axis,
                       f"{name}: rigid-body torque compensated, the model's load torque is zero")


# --- hidden effects -------------------------------------------------------------------------

@dataclass(frozen=True)
class Hidden:
    """A hidden effect on one axis: kind, side ("load" or "motor"), parameters (SI, at the
    shaft of its side). See `load_torque` and `motor_torque` for what each parameter means."""

    kind: str
    side: str
    params: Mapping[str, float]

    def scaled(self, factor: float) -> "Hidden":
        """The same effect with its amplitude parameter times `factor` (within `LIMITS`)."""
        key = AMPLITUDE[self.kind]
        limit = LIMITS.get(self.kind, math.inf)
        value = float(np.clip(self.params[key] * factor, -limit, limit))
        factor = value / self.params[key]
        others = {k: self.params[k] * factor for k in SCALED_WITH.get(self.kind, ())
                  if k in self.params}
        return replace(self, params={**self.params, **others, key: value})

    @property
    def amplitude(self) -> float:
        return float(self.params[AMPLITUDE[self.kind]])


def smooth_sign(omega: np.ndarray, eps: float, shape: str) -> np.ndarray:
    """sgn(ω) through a pre-sliding transition of speed ε: tanh(ω/ε) or (2/π) atan(ω/ε)."""
    if shape == "tanh":
        return np.tanh(omega / eps)
    if shape == "atan":
        return (2.0 / np.pi) * np.arctan(omega / eps)
    raise ValueError(f"unknown friction shape {shape!r}")


def friction(kind: str, p: Mapping[str, float], omega: np.ndarray) -> np.ndarray:
    """Friction torque opposing the motion at speed ω: Coulomb, viscous or a Stribeck curve."""
    shape = "atan" if p.get("atan", 0.0) else "tanh"
    if kind == "coulomb":
        return p["F"] * smooth_sign(omega, p["eps"], shape)
    if kind == "viscous":
        return p["b"] * omega
    if kind == "stribeck":  # the Stribeck curve: Coulomb level F plus the breakaway excess F_s
        level = p.get("F", 0.0) + p["F_s"] * np.exp(-(omega / p["omega_s"]) ** 2)
        return level * smooth_sign(omega, p["eps"], shape)
    raise ValueError(kind)


FRICTION = ("coulomb", "viscous", "stribeck")


def load_torque(load: LoadState, hidden: Sequence[Hidden]) -> np.ndarray:
    """τ_l' = τ_l plus the load-side effects, at the load shaft (N·m)."""
    tau = load.tau.copy()
    for h in hidden:
        if h.side != "load":
            continue
        p = h.params
        if h.kind in FRICTION:
            tau += friction(h.kind, p, load.omega)
        elif h.kind == "inertia":
            tau += p["dJ"] * load.alpha
        elif h.kind == "payload":
            tau += p["dm"] * load.dtau_dpayload
        elif h.kind == "static":
            tau += p["scale"] * load.tau_static
        elif h.kind == "offset":  # an unbalanced weight, a spring, a compensation error
            tau += p["tau_0"]
        elif h.kind == "bump":  # at one place of the travel, or once per `repeat` rad
            d = load.theta - p["theta_0"]
            if p.get("repeat", 0.0):
                d = np.mod(d + 0.5 * p["repeat"], p["repeat"]) - 0.5 * p["repeat"]
            where = np.exp(-(d / p["width"]) ** 2)
            tau += p["F_b"] * where * smooth_sign(load.omega, p["eps"], "tanh")
    return tau


def power_flow_factor(tau_l: np.ndarray, omega_l: np.ndarray, eta: float, eta_r: float,
                      mode: str) -> np.ndarray:
    """c(t): 1/η while the motor drives the load (τ_l ω_l ≥ 0), η_r while the load drives the
    motor back; 1/η throughout in the paper's mode."""
    if mode == "paper":
        return np.full(tau_l.shape, 1.0 / eta)
    return np.where(tau_l * omega_l >= 0.0, 1.0 / eta, eta_r)


def motor_torque(machine: Machine, axis: str, s: np.ndarray, hidden: Sequence[Hidden] = (),
                 mode: str = "power-flow") -> np.ndarray:
    """The true motor torque at cycle times s: load side through ratio and power flow, motor
    side added at the shaft, backlash, then the torque-constant scale (no delay, no noise)."""
    tr, pds = machine.transmission, machine.pds
    i = tr.ratio
    load = machine.axes[axis].state(s)
    tau_l = load_torque(load, hidden)
    eta, eta_r = tr.efficiency, tr.eta_r
    for h in hidden:
        if h.kind == "efficiency":  # the transmission loses a share `loss` more both ways
            eta, eta_r = eta * (1.0 - h.params["loss"]), eta_r * (1.0 - h.params["loss"])
    c = power_flow_factor(tau_l, load.omega, eta, eta_r, mode)
    omega_m, alpha_m, theta_m = i * load.omega, i * load.alpha, i * load.theta
    tau = c * tau_l / i + (pds.j_m + tr.j_t) * alpha_m
    scale = 1.0
    for h in hidden:
        p = h.params
        if h.side == "motor" and h.kind in FRICTION:
            tau = tau + friction(h.kind, p, omega_m)
        elif h.side == "motor" and h.kind == "inertia":
            tau = tau + p["dJ"] * alpha_m
        elif h.side == "motor" and h.kind == "offset":  # a sensor or current offset
            tau = tau + p["tau_0"]
        elif h.kind == "cogging":
            tau = tau + p["A"] * np.sin(p["order"] * theta_m + p["phase"])
        elif h.kind == "kt":
            scale *= 1.0 + p["k"]
    for h in hidden:
        if h.kind == "backlash":
            tau = backlash(tau, theta_m, omega_m, tau_l, (pds.j_m + tr.j_t) * alpha_m,
                           h.params["gap"])
    return scale * tau


def backlash(tau: np.ndarray, theta_m: np.ndarray, omega_m: np.ndarray, tau_l: np.ndarray,
             rotor: np.ndarray, gap: float) -> np.ndarray:
    """A play of `gap` rad at the motor: after each reversal of the motor's motion and each
    change of sign of the transmitted load torque (the teeth change flanks), the motor crosses
    the gap carrying only its own rotor and the gearbox input (torque `rotor`)."""
    starts = [reversals(omega_m, 1e-9) - 1, reversals(tau_l, 1e-12)]
    events = np.unique(np.concatenate(starts))
    if events.size == 0:
        return tau
    # the last event at or before each sample (none before the first: in contact)
    last = np.searchsorted(events, np.arange(tau.size), side="right") - 1
    inside = np.zeros(tau.size, dtype=bool)
    have = last >= 0
    start = events[last[have]]  # contact holds at the event's own sample, then the gap opens
    inside[have] = (np.flatnonzero(have) > start) & (np.abs(theta_m[have] - theta_m[start]) < gap)
    return np.where(inside, rotor, tau)


def reversals(x: np.ndarray, floor: float) -> np.ndarray:
    """The samples where x has changed sign since its last value beyond `floor` × its peak."""
    beyond = np.flatnonzero(np.abs(x) > floor * max(float(np.max(np.abs(x))), 1e-300))
    if beyond.size < 2:
        return np.zeros(0, dtype=int)
    return beyond[np.flatnonzero(np.diff(np.sign(x[beyond])) != 0) + 1]


# --- the recording --------------------------------------------------------------------------

@dataclass(frozen=True)
class Recording:
    """How the drive's scope records: rate (Hz), samples before drops, start (s into the cycle),
    period error (relative), time-stamp jitter (share of a step, < 0.45), share of samples
    dropped and one burst of dropped samples, noise σ (N·m) and its AR(1)
    lag-1 correlation, torque quantum (N·m), speed noise (share of the peak motor speed)."""

    rate: float = 4000.0
    samples: int = 40000
    start: float = 0.0
    period_error: float = 0.0
    jitter: float = 0.0
    dropped: float = 0.0
    burst: int = 0
    noise: float = 1e-3
    rho: float = 0.0
    quantum: float = 0.0
    speed_noise: float = 0.0
    seed: int = 0

    @property
    def sigma(self) -> float:
        """The σ of the measurement error: noise and quantisation (uniform, q²/12)."""
        return math.sqrt(self.noise ** 2 + self.quantum ** 2 / 12.0)


def time_stamps(rec: Recording, rng: np.random.Generator) -> np.ndarray:
    """Trace time stamps: a nominal grid with jitter, random dropped samples and one burst."""
    dt = 1.0 / rec.rate
    t = np.arange(rec.samples) * dt
    if rec.jitter > 0:
        t = t + np.clip(rng.normal(0.0, rec.jitter * dt, t.size), -0.45 * dt, 0.45 * dt)
    keep = np.ones(t.size, dtype=bool)
    if rec.dropped > 0:
        keep &= rng.random(t.size) >= rec.dropped
    if rec.burst > 0:
        b = int(rng.integers(1, max(t.size - rec.burst - 1, 2)))
        keep[b:b + rec.burst] = False
    keep[[0, -1]] = True
    return t[keep]


def cycle_times(t: np.ndarray, rec: Recording) -> np.ndarray:
    """The machine's cycle time at trace times: it starts `start` into the cycle and one of its
    periods lasts period (1 + period_error) trace seconds."""
    return rec.start + t / (1.0 + rec.period_error)


def ar1_noise(n: int, sigma: float, rho: float, rng: np.random.Generator) -> np.ndarray:
    """Stationary AR(1) noise of marginal σ and lag-1 correlation ρ (white when ρ = 0)."""
    e = rng.normal(0.0, sigma, n)
    if rho == 0.0:
        return e
    from scipy.signal import lfilter

    # x_0 = e_0 starts in the stationary law; x_k = ρ x_(k-1) + sqrt(1 - ρ²) e_k keeps it there
    innovations = np.concatenate((e[:1], math.sqrt(1.0 - rho * rho) * e[1:]))
    return lfilter([1.0], [1.0, -rho], innovations)


@dataclass(frozen=True)
class RecordedAxis:
    """The truth behind one axis of a trace: its hidden effects (scaled), each effect's own
    contribution RMS over σ, and the noise-free measured torque."""

    hidden: tuple[Hidden, ...]
    sizes: tuple[float, ...]
    clean: np.ndarray


@dataclass(frozen=True)
class Recorded:
    """A generated trace and its truth per axis."""

    trace: MeasuredTrace
    axes: Mapping[str, RecordedAxis]
    sigma: float
    s: np.ndarray


def contribution(machine: Machine, axis: str, s: np.ndarray, h: Hidden, mode: str,
                 nominal: np.ndarray | None = None) -> np.ndarray:
    """One effect's own torque on top of the nominal machine (`nominal`, when already known),
    at the trace's samples."""
    if nominal is None:
        nominal = motor_torque(machine, axis, s, (), mode)
    if h.kind == "delay":
        return motor_torque(machine, axis, s - h.params["d"], (), mode) - nominal
    return motor_torque(machine, axis, s, (h,), mode) - nominal


def rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def sized(machine: Machine, axis: str, s: np.ndarray, h: Hidden, size: float, sigma: float,
          mode: str, iterations: int = 30) -> tuple[Hidden, float]:
    """The effect with its amplitude set so that its contribution's RMS is `size` σ, and the size
    it reached (less when held at its physical limit). Secant steps in log-log: the power flow
    and backlash make the RMS a power of the amplitude only piecewise."""
    nominal = motor_torque(machine, axis, s, (), mode)
    target = size * sigma

    def reach(x: Hidden) -> float:
        got = rms(contribution(machine, axis, s, x, mode, nominal))
        if got == 0.0:
            raise ValueError(f"{x.kind}@{x.side} has no effect on {machine.name}/{axis}")
        return got

    got = reach(h)
    previous: tuple[float, float] | None = None
    for _ in range(iterations):
        if abs(got - target) <= 1e-4 * target:
            break
        power = 1.0
        if previous is not None and previous[0] != abs(h.amplitude):
            slope = math.log(got / previous[1]) / math.log(abs(h.amplitude) / previous[0])
            power = slope if 0.2 <= slope <= 5.0 else 1.0
        previous = (abs(h.amplitude), got)
        scaled = h.scaled((target / got) ** (1.0 / power))
        if scaled.amplitude == h.amplitude:  # held at its physical limit
            break
        h = scaled
        got = reach(h)
    if abs(got - target) > 1e-3 * target and h.kind not in LIMITS:
        h, got = bisected(h, reach, target)
    return h, got / sigma


def bisected(h: Hidden, reach, target: float, steps: int = 60) -> tuple[Hidden, float]:
    """The amplitude whose RMS `reach` comes closest to `target`, by bisection: for an effect
    whose RMS grows with its amplitude by steps (backlash takes whole samples into its gap)."""
    low, high = 0.0, abs(h.amplitude)
    unit = h.scaled(1.0 / h.amplitude)
    while reach(unit.scaled(high)) < target:
        low, high = high, 2.0 * high
    best = min(((unit.scaled(a), reach(unit.scaled(a))) for a in (low, high) if a > 0),
               key=lambda x: abs(x[1] - target))
    for _ in range(steps):
        mid = 0.5 * (low + high)
        got = reach(unit.scaled(mid))
        if abs(got - target) < abs(best[1] - target):
            best = (unit.scaled(mid), got)
        low, high = (mid, high) if got < target else (low, mid)
    return best


def other_side(h: Hidden, ratio: float) -> Hidden:
    """The same kind of effect with the same shape on the other side of the transmission."""
    p = dict(h.params)
    load_to_motor = h.side == "load"
    speed = ratio if load_to_motor else 1.0 / ratio  # speeds ×i from load to motor
    for key in ("eps", "omega_s"):
        if key in p:
            p[key] *= speed
    return Hidden(h.kind, "motor" if load_to_motor else "load", p)


def other_side_fit(machine: Machine, axis: str, s: np.ndarray, h: Hidden, mode: str
                   ) -> tuple[np.ndarray, np.ndarray, float]:
    """The effect's contribution, that of the same effect with unit amplitude on the other side
    of the transmission, and the scale of the latter that reproduces the former best."""
    nominal = motor_torque(machine, axis, s, (), mode)
    here = contribution(machine, axis, s, h, mode, nominal)
    unit = other_side(h, machine.transmission.ratio)
    there = contribution(machine, axis, s, unit.scaled(1.0 / unit.amplitude), mode, nominal)
    return here, there, float(here @ there) / max(float(there @ there), 1e-300)


def equivalent_amplitude(machine: Machine, axis: str, s: np.ndarray, h: Hidden,
                         mode: str = "power-flow") -> float:
    """The amplitude of the same effect on the other side of the transmission that reproduces
    this one best (least squares over the samples): what a fit placed there should find."""
    return other_side_fit(machine, axis, s, h, mode)[2]


def side_evidence(machine: Machine, axis: str, s: np.ndarray, h: Hidden, sigma: float,
                  mode: str = "power-flow") -> float:
    """χ² by which the trace tells the effect's side: the squared part of its contribution that
    the same effect on the other side (best scale) cannot reproduce, over σ². Zero when the cycle
    never brakes or η = η_r = 1; meaningless (0) for kinds with one side."""
    if len(SIDES[h.kind]) < 2:
        return 0.0
    here, there, scale = other_side_fit(machine, axis, s, h, mode)
    return float(np.sum((here - scale * there) ** 2)) / sigma ** 2


def record(machine: Machine, hidden: Mapping[str, Sequence[Hidden]], rec: Recording,
           sizes: Mapping[str, Sequence[float]] | None = None, mode: str = "power-flow",
           with_angle: bool = False) -> Recorded:
    """A measured trace of the machine with hidden effects per axis. With `sizes` (σ multiples,
    one per effect) each effect's amplitude is first scaled to it; the `delay` kind delays the
    recorded torque. Reproducible from `rec.seed`."""
    rng = np.random.default_rng(rec.seed)
    t = time_stamps(rec, rng)
    s = cycle_times(t, rec)
    out, truth = [], {}
    for name, ax in machine.axes.items():
        effects = list(hidden.get(name, ()))
        got: list[float] = []
        for k, h in enumerate(effects):
            if sizes is not None:
                effects[k], g = sized(machine, name, s, h, sizes[name][k], rec.sigma, mode)
            else:
                g = rms(contribution(machine, name, s, h, mode)) / rec.sigma
            got.append(g)
        lag = sum(h.params["d"] for h in effects if h.kind == "delay")
        tau = motor_torque(machine, name, s - lag, [h for h in effects if h.kind != "delay"], mode)
        measured = tau + ar1_noise(t.size, rec.noise, rec.rho, rng)
        if rec.quantum > 0:
            measured = np.round(measured / rec.quantum) * rec.quantum
        load = ax.state(s)
        i = machine.transmission.ratio
        omega_m = i * load.omega
        peak = float(np.max(np.abs(omega_m)))
        omega = omega_m + rng.normal(0.0, rec.speed_noise * peak, t.size)
        out.append(MeasuredAxis(name, omega, measured, i * load.theta if with_angle else None))
        truth[name] = RecordedAxis(tuple(effects), tuple(got), tau)
    trace = MeasuredTrace(f"realistic {machine.name}", t, tuple(out), "benchmarks/realistic_traces",
                          (f"seed {rec.seed}",))
    return Recorded(trace, truth, rec.sigma, s)


# --- the benchmark's machines ---------------------------------------------------------------

#: Transmissions the catalogues lack: a timing-belt stage with a lower reverse efficiency, the
#: paper's planetary with one, and a direct drive (ratio 1, η = 1: a joint-side torque sensor).
EXTRA_TRANSMISSIONS = (
    Transmission("BELT2", "timing belt 2:1", 2.0, 1.0e-5, 0.95, 0.85),
    Transmission("G9R", "planetary i=9, eta_r 0.8", 9.0, 0.07e-4, 0.9, 0.8),
    Transmission("DIRECT", "direct drive, joint torque sensor", 1.0, 0.0, 1.0),
)


#: Rows per second of the single axes' fine cycles (their truth is exact between rows anyway).
FINE_RATE = 4000.0


def bench_catalog(paper: Catalog, datasheets: Catalog) -> Catalog:
    """The paper's and the datasheets' entries with `EXTRA_TRANSMISSIONS`, as one catalogue."""
    return Catalog("realistic benchmark", paper.pds + datasheets.pds,
                   paper.transmissions + datasheets.transmissions + EXTRA_TRANSMISSIONS)


def there_and_back(distance: float, move: float, dwell: float, law: str, **params: float
                   ) -> tuple[Move, ...]:
    """A move, a dwell, the move back and a longer dwell."""
    return (Move(move, distance, law, params), Move(dwell),
            Move(0.8 * move, -distance, law, params), Move(1.5 * dwell))


def machines(catalog: Catalog, cycles_dir) -> dict[str, Machine]:
    """The delta robot (two payloads, η_r = η and η_r < η) and five single axes: a horizontal
    belt, a vertical ball screw, an indexing table, a counterweighted lift, a compensated joint."""
    from app.model.cycle import load_cycle

    pds, tr = catalog.pds_by_id, catalog.transmission_by_id
    delta2 = load_cycle(f"{cycles_dir}/delta-payload-2kg.yaml")
    delta4 = load_cycle(f"{cycles_dir}/delta-payload-4kg.yaml")
    belt = single_axis("belt", Mechanism("belt", 0.03, 2.0e-4, 8.0, viscous=5.0),
                       there_and_back(0.6, 0.5, 0.2, "s-curve", accel_fraction=0.3,
                                      jerk_fraction=0.3), FINE_RATE, "x")
    screw = single_axis("ball-screw", Mechanism("ball-screw", 0.02 / (2 * math.pi), 4.5e-5, 6.0,
                                                lifted_mass=6.0, viscous=40.0),
                        there_and_back(-0.15, 0.25, 0.1, "s-curve", accel_fraction=0.3,
                                       jerk_fraction=0.3), FINE_RATE, "z")
    table = single_axis("indexing-table", Mechanism("rotary-table", 1.0, 0.0, 1.8, viscous=0.4),
                        (Move(0.30, math.pi / 4, "cycloidal"), Move(0.45)), FINE_RATE, "table")
    lift = single_axis("lift", Mechanism("lift", 0.04, 0.012, 60.0, lifted_mass=10.0,
                                         viscous=20.0),
                       there_and_back(0.8, 1.2, 0.5, "s-curve", accel_fraction=0.25,
                                      jerk_fraction=0.25),
                       FINE_RATE, "lift")
    joint = zero_torque_cycle("joint", there_and_back(1.2, 0.8, 0.3, "polynomial-345"),
                              FINE_RATE)
    return {
        "delta-2kg": spline_machine(delta2, pds("PDS4"), tr("G9")),
        "delta-4kg-eta_r": spline_machine(delta4, pds("PDS4"), tr("G9R")),
        "belt": mechanism_machine(belt, pds("SGM7J-02A"), tr("TP004-MF-i5")),
        "ball-screw": mechanism_machine(screw, pds("SGM7J-02A"), tr("BELT2")),
        "indexing-table": mechanism_machine(table, pds("SGMSH-30AA"), tr("TP050-MF-i10")),
        "lift": mechanism_machine(lift, pds("SGM7J-04A"), tr("TP010-MF-i10")),
        "joint": mechanism_machine(joint, pds("HG-KN13(B)J"), tr("DIRECT")),
    }
