"""The library of named physical effects a load model may miss, where they act, and their
regressors (E7).

Every effect adds a torque Δτ_m(t) at the motor shaft. An effect acting on the load side (a guide's
friction, the load's inertia, the payload) is a load torque: it passes through the ratio and the
pair's efficiency, forward or reverse by the power flow (Δτ_m = c(t) Δτ_l / i, E2); one on the
motor side (rotor bearings, seals, rotor inertia) adds to τ_m as it is. Friction and inertia can
act on either side and are fitted on both: the asymmetry η·η_r between motoring and braking is
what tells them apart. Most effects are linear in their parameters, Δτ_m = Φ(θ) q, with a few
nonlinear ones θ (a smoothing speed, an order, a frequency) found by 1-D scans; `delay` shifts
every signal in time instead, and `kt` scales the whole measured torque.

An effect is named `kind` or `kind@side` (`coulomb@load`). To add one: subclass `Effect`, fill its
texts, sides and parameters, register it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Mapping, Sequence

import numpy as np

from app.diagnose.signals import CycleSignals, Signals, hann, read_uniform

#: The sign of the speed is smoothed over this share of the peak speed where the effect itself
#: has no smoothing speed (Stribeck friction), and by default in the synthesiser.
SIGN_SMOOTHING = 0.01
#: Coulomb friction's smoothing speed ω_ε is fitted within these shares of the peak speed.
SMOOTHING_SPAN = (1e-4, 0.05)
#: The highest cogging order searched.
ORDER_MAX = 120
#: Cogging is searched only at orders whose period the motor angle crosses this many times.
MIN_COGGING_PERIODS = 2.0
#: Samples the cogging orders are screened on, and the powers of e^{iθ} formed at a time.
COGGING_SAMPLES = 8192
POWER_BLOCK = 32
#: A resonance is searched only at spectral lines this many times the median residual spectrum.
LINE_RATIO = 8.0

SIDES = ("motor", "load")


@dataclass(frozen=True)
class ParamSpec:
    """One parameter of an effect: name, SI unit, what it is, and its admissible range in words."""

    name: str
    unit: str
    meaning: str
    admissible: str
    #: Computed from the others for the report, never given (e.g. to the synthesiser).
    derived: bool = False


class Effect:
    """A named effect: texts for the user, where it acts, parameters, and its regressor columns."""

    id: ClassVar[str]
    title: ClassVar[str]
    meaning: ClassVar[str]
    signature: ClassVar[str]
    #: What its regressor follows, used to name the motion that separates two effects.
    follows: ClassVar[str]
    #: Where it can act, the first being its default: "load" (through the ratio and efficiency)
    #: and/or "motor" (at the motor shaft, or in the measurement itself).
    sides: ClassVar[tuple[str, ...]] = ("motor",)
    #: True for effects of the measurement (kt, delay, a sensor offset): they do not change the
    #: torque the motor must give, so the corrected cycle leaves them out.
    measurement: ClassVar[bool] = False
    #: True for `delay`, which shifts all signals instead of adding columns.
    shift: ClassVar[bool] = False
    #: False for an effect of the transmission itself (efficiency), which is no load torque.
    torque: ClassVar[bool] = True
    #: Names of the nonlinear parameters, found by scans.
    nonlinear: ClassVar[tuple[str, ...]] = ()
    #: Those of them that take discrete values (tried, never refined or differentiated).
    discrete: ClassVar[tuple[str, ...]] = ()
    #: Effects it is a refinement of, which must be in the model first (Stribeck friction is
    #: extra friction at low speed on top of Coulomb's).
    requires: ClassVar[tuple[str, ...]] = ()

    def __init__(self, side: str | None = None):
        self.side = side or self.sides[0]
        if self.side not in self.sides:
            raise KeyError(f"{self.id} acts on the {' or '.join(self.sides)} side, not {side!r}")

    @property
    def key(self) -> str:
        """`kind@side` for effects that may act on either side, else the kind's id."""
        return f"{self.id}@{self.side}" if len(self.sides) > 1 else self.id

    @property
    def params(self) -> tuple[ParamSpec, ...]:
        raise NotImplementedError

    def alternatives(self, nl: Mapping[str, float]) -> list[dict[str, float]]:
        """The same nonlinear values with each other discrete choice (refitting a complete model
        may prefer another shape than the one chosen alone)."""
        return [dict(nl)]

    def defaults(self, source: CycleSignals) -> dict[str, float]:
        """Values of nonlinear parameters a user may leave out (the synthesiser's)."""
        return {}

    def inherit(self, nl: Mapping[str, float], terms: Sequence[tuple["Effect", Mapping]],
                source: CycleSignals) -> dict[str, float]:
        """Its nonlinear values with those it takes from another term of the model (none by
        default)."""
        return dict(nl)

    def placed(self, side: str) -> "Effect":
        """The same effect acting on `side`."""
        return self if side == self.side else type(self)(side)

    def available(self, sig: Signals) -> bool:
        return True

    def nl_grid(self, sig: Signals, residual: np.ndarray) -> list[dict[str, float]]:
        """Values of the nonlinear parameters to try (one empty dict when there are none)."""
        return [{}]

    def nl_bounds(self, sig: Signals) -> dict[str, tuple[float, float]]:
        """Admissible ranges of the continuous nonlinear parameters (refinement stays inside)."""
        return {}

    def columns(self, sig: Signals, nl: Mapping[str, float]) -> np.ndarray:
        """The regressor Φ (n × k): Δτ_m = Φ q."""
        raise NotImplementedError

    def bounds(self, sig: Signals) -> tuple[np.ndarray, np.ndarray]:
        """Admissible ranges of the linear coefficients q."""
        raise NotImplementedError

    def report(self, sig: Signals, q: np.ndarray, cov: np.ndarray, nl: Mapping[str, float],
               nl_sd: Mapping[str, float]) -> dict[str, tuple[float, float]]:
        """The user's parameters (value, standard uncertainty) from the coefficients q."""
        names = [p.name for p in self.params if p.name not in self.nonlinear and not p.derived]
        out = {n: (float(v), float(np.sqrt(max(cov[i, i], 0.0))))
               for i, (n, v) in enumerate(zip(names, q))}
        out.update({n: (float(v), float(nl_sd.get(n, 0.0))) for n, v in nl.items()})
        return out

    def coefficients(self, sig: Signals, values: Mapping[str, float]) -> tuple[dict[str, float],
                                                                               np.ndarray]:
        """The inverse of `report`: nonlinear values and coefficients q from user parameters."""
        linear = [p.name for p in self.params if p.name not in self.nonlinear and not p.derived]
        nl = {n: float(values[n]) for n in self.nonlinear if n in values}
        return nl, np.array([float(values.get(n, 0.0)) for n in linear])

    def contribution(self, sig: Signals, values: Mapping[str, float]) -> np.ndarray:
        """Δτ_m(t) for user parameters (used by the synthesiser and the corrected cycle)."""
        nl, q = self.coefficients(sig, values)
        return np.einsum("ij,j->i", self.columns(sig, nl), q)


class Sided(Effect):
    """An effect that acts on the load side or the motor side: its shape is written at the shaft
    where it acts (speed ω, acceleration α of that shaft) and referred to the motor from there."""

    sides = SIDES
    #: The power of the ratio that refers its coefficient from the load shaft to the motor's
    #: (a torque 1, a viscous coefficient 2, an inertia 2), for the both-sides report.
    ratio_power: ClassVar[int] = 1
    #: The primary linear parameter (reported at the motor shaft too).
    main: ClassVar[str]

    def shaft(self) -> str:
        return "load shaft" if self.side == "load" else "motor shaft"

    def speed(self, sig: Signals) -> np.ndarray:
        return sig.omega_m / sig.source.ratio if self.side == "load" else sig.omega_m

    def acceleration(self, sig: Signals) -> np.ndarray:
        return sig.alpha_m / sig.source.ratio if self.side == "load" else sig.alpha_m

    def speed_ref(self, source: CycleSignals) -> float:
        return source.omega_ref / source.ratio if self.side == "load" else source.omega_ref

    def refer(self, sig: Signals, x: np.ndarray) -> np.ndarray:
        """Columns written at the acting shaft, as torque at the motor."""
        return sig.at_load(x) if self.side == "load" else x

    def shape(self, sig: Signals, nl: Mapping[str, float]) -> np.ndarray:
        """The regressor at the acting shaft (n × k)."""
        raise NotImplementedError

    def columns(self, sig, nl):
        return self.refer(sig, self.shape(sig, nl))

    def scale(self, source: CycleSignals) -> float:
        """How a coefficient at the motor maps to the acting shaft: i^p / c_min on the load side."""
        if self.side == "motor":
            return 1.0
        return source.ratio ** self.ratio_power / max(float(np.min(source.factor)), 1e-12)

    def other_shaft(self, source: CycleSignals) -> tuple[str, float]:
        """The parameter's name and factor at the other shaft, as the motor sees it while it
        drives the load: x / (i^p η) from the load side, x i^p η from the motor side."""
        k = source.ratio ** self.ratio_power * source.eta
        if self.side == "load":
            return f"{self.main}_at_motor", 1.0 / k
        return f"{self.main}_at_load", k

    def derived_spec(self, unit: str) -> ParamSpec:
        """The main parameter at the other shaft (reported, never given)."""
        where = "motor" if self.side == "load" else "load"
        return ParamSpec(f"{self.main}_at_{where}", unit,
                         f"the same at the {where} shaft, as the motor sees it while driving",
                         "derived", derived=True)

    def report(self, sig, q, cov, nl, nl_sd):
        out = super().report(sig, q, cov, nl, nl_sd)
        name, k = self.other_shaft(sig.source)
        value, sd = out[self.main]
        out[name] = (value * k, sd * abs(k))
        return out


class Coulomb(Sided):
    id = "coulomb"
    title = "Coulomb friction"
    meaning = "Dry friction: a torque of constant magnitude opposing the motion, smooth through a " \
              "reversal (pre-sliding)."
    signature = "A step of ±F_c that flips with the sign of the speed, largest at constant speed."
    follows = "the sign of the speed"
    nonlinear = ("omega_e", "shape")
    discrete = ("shape",)
    main = "F_c"
    #: The pre-sliding shapes tried: tanh(x), and (2/π) atan(x), which nears ±1 more slowly.
    SHAPES = (np.tanh, lambda x: (2.0 / np.pi) * np.arctan(x))

    @property
    def params(self):
        return (ParamSpec("F_c", "N*m", f"friction torque at the {self.shaft()}",
                          "0 … τ_max of the PDS (referred to that shaft)"),
                ParamSpec("omega_e", "rad/s", "smoothing speed of the reversal, "
                          "F_c s(ω/ω_ε)", "0.01 … 5 % of the peak speed"),
                ParamSpec("shape", "1", "the reversal's shape s: 0 tanh, 1 (2/π) atan",
                          "0 or 1"),
                self.derived_spec("N*m"))

    def nl_bounds(self, sig):
        ref = self.speed_ref(sig.source)
        return {"omega_e": (SMOOTHING_SPAN[0] * ref, SMOOTHING_SPAN[1] * ref)}

    def defaults(self, source):
        return {"omega_e": SIGN_SMOOTHING * self.speed_ref(source), "shape": 0.0}

    def alternatives(self, nl):
        return [dict(nl, shape=float(k)) for k in range(len(self.SHAPES))]

    def nl_grid(self, sig, residual):
        lo, hi = self.nl_bounds(sig)["omega_e"]
        return [{"omega_e": float(w), "shape": float(k)} for k in range(len(self.SHAPES))
                for w in np.geomspace(lo, hi, 12)]

    def shape(self, sig, nl):
        s = self.SHAPES[int(nl.get("shape", 0))]
        return s(self.speed(sig) / nl["omega_e"])[:, None]

    def bounds(self, sig):
        return np.array([0.0]), np.array([sig.source.tau_ref * self.scale(sig.source)])

class Viscous(Sided):
    id = "viscous"
    title = "viscous friction"
    meaning = "Friction proportional to speed (lubricant shear, seals, eddy currents)."
    signature = "A residual proportional to the speed, growing with speed, zero at rest."
    follows = "the speed"
    ratio_power = 2
    main = "b"

    @property
    def params(self):
        return (ParamSpec("b", "N*m*s/rad", f"viscous coefficient at the {self.shaft()}",
                          "0 … τ_max / ω_peak"), self.derived_spec("N*m*s/rad"))

    def shape(self, sig, nl):
        return self.speed(sig)[:, None]

    def bounds(self, sig):
        s = sig.source
        return np.array([0.0]), np.array([s.tau_ref / s.omega_ref * self.scale(s)])


class Stribeck(Sided):
    id = "stribeck"
    title = "Stribeck friction"
    meaning = "Extra breakaway friction at low speed that fades as a lubricant film builds up."
    signature = "A bump opposing motion just after starts and before stops, gone above ω_s."
    follows = "the sign of the speed at low speed only"
    nonlinear = ("omega_s",)
    requires = ("coulomb",)
    main = "F_s"
    #: Taken from the Coulomb term (`inherit`): one friction curve through one reversal.
    inherited = ("omega_e", "shape")
    discrete = inherited

    #: Stribeck speeds searched, as fractions of the peak speed: strictly inside the speeds the
    #: trace visits, so that it cannot stand in for Coulomb friction.
    span = (0.02, 0.6)

    @property
    def params(self):
        return (ParamSpec("F_s", "N*m", f"extra friction at zero speed, at the {self.shaft()}",
                          "0 … τ_max of the PDS"),
                ParamSpec("omega_s", "rad/s", f"Stribeck speed at the {self.shaft()}",
                          "2 … 60 % of the peak speed"), self.derived_spec("N*m"),
                ParamSpec("omega_e", "rad/s", "the Coulomb term's smoothing speed, at this shaft",
                          "the Coulomb term's", derived=True),
                ParamSpec("shape", "1", "the Coulomb term's reversal shape", "the Coulomb term's",
                          derived=True))

    def nl_grid(self, sig, residual):
        lo, hi = self.nl_bounds(sig)["omega_s"]
        return [{"omega_s": float(w)} for w in np.geomspace(lo, hi, 12)]

    def nl_bounds(self, sig):
        ref = self.speed_ref(sig.source)
        return {"omega_s": (self.span[0] * ref, self.span[1] * ref)}

    def inherit(self, nl, terms, source):
        """The Coulomb term's reversal (its smoothing speed referred to this shaft, and its
        shape): the breakaway excess rides on the same pre-sliding transition as the level."""
        for other, onl in terms:
            if other.id == "coulomb":
                factor = self.speed_ref(source) / other.speed_ref(source)
                return dict(nl, omega_e=float(onl["omega_e"]) * factor,
                            shape=float(onl.get("shape", 0.0)))
        return dict(nl)

    def shape(self, sig, nl):
        w = self.speed(sig)
        eps = nl.get("omega_e", SIGN_SMOOTHING * self.speed_ref(sig.source))
        reversal = Coulomb.SHAPES[int(nl.get("shape", 0.0))]
        return (reversal(w / eps) * np.exp(-(w / nl["omega_s"]) ** 2))[:, None]

    def coefficients(self, sig, values):
        nl, q = super().coefficients(sig, values)
        return {**nl, **{n: float(values[n]) for n in self.inherited if n in values}}, q

    def bounds(self, sig):
        return np.array([0.0]), np.array([sig.source.tau_ref * self.scale(sig.source)])


class Inertia(Sided):
    id = "inertia"
    title = "inertia error"
    meaning = "The load (or rotor, or gearbox) inertia differs from the model's."
    signature = "A residual proportional to the acceleration: spikes in the accelerating and " \
                "decelerating phases, nothing at constant speed."
    follows = "the acceleration"
    ratio_power = 2
    main = "dJ"

    @property
    def params(self):
        return (ParamSpec("dJ", "kg*m**2", f"inertia error at the {self.shaft()}",
                          "±J_ref … 10 J_ref, J_ref = max(J_model, τ_max / α_peak)"),
                self.derived_spec("kg*m**2"))

    def shape(self, sig, nl):
        return self.acceleration(sig)[:, None]

    def bounds(self, sig):
        k = self.scale(sig.source)
        return np.array([-sig.source.j_ref * k]), np.array([10 * sig.source.j_ref * k])


class Offset(Sided):
    id = "offset"
    title = "torque offset"
    meaning = "A constant torque: on the load side an unbalanced weight, a spring or a " \
              "gravity-compensation error; on the motor side a sensor or current offset."
    signature = "A residual that stays when the axis rests and does not change sign with the speed."
    follows = "a constant"
    main = "tau_0"

    @property
    def measurement(self):  # a constant in the measured torque is the sensor's, not the load's
        return self.side == "motor"

    @property
    def params(self):
        return (ParamSpec("tau_0", "N*m", f"constant torque at the {self.shaft()}",
                          "±τ_max of the PDS"), self.derived_spec("N*m"))

    def shape(self, sig, nl):
        return np.ones_like(sig.u)[:, None]

    def bounds(self, sig):
        t = sig.source.tau_ref * self.scale(sig.source)
        return np.array([-t]), np.array([t])


class Payload(Effect):
    id = "payload"
    title = "payload mass error"
    meaning = "The payload differs from the model's (through the cycle's d(tau)/d(payload) column)."
    signature = ("A residual shaped like the axis' payload sensitivity: inertial and gravity "
                 "parts of the payload together.")
    follows = "the payload sensitivity d(tau)/d(payload)"
    sides = ("load",)
    params = (ParamSpec("dm", "kg", "payload mass error", "−100 … 100 kg"),)

    def available(self, sig):
        return sig.payload is not None and bool(np.any(sig.payload))

    def columns(self, sig, nl):
        return sig.payload[:, None]

    def bounds(self, sig):
        return np.array([-100.0]), np.array([100.0])


class Static(Effect):
    id = "static"
    title = "static load error"
    meaning = "The cycle's static load torque (weight, process force) is off by a share of itself."
    signature = "A residual shaped like the cycle's static torque, at rest as in motion."
    follows = "the static torque"
    sides = ("load",)
    params = (ParamSpec("static_scale", "1", "relative error of the static torque", "−1 … 1"),)

    def available(self, sig):
        return sig.static is not None

    def columns(self, sig, nl):
        return sig.static[:, None]

    def bounds(self, sig):
        return np.array([-1.0]), np.array([1.0])


class Efficiency(Effect):
    id = "efficiency"
    title = "transmission efficiency"
    meaning = "The transmission loses more (or less) than its catalogue efficiency, possibly " \
              "differently when the load drives the motor back."
    signature = "A residual proportional to the load torque, in motoring phases (η_f) and in " \
                "braking phases (η_r) separately."
    follows = "the load torque"
    sides = ("load",)
    torque = False
    params = (ParamSpec("eta_f", "1", "forward efficiency (motor drives the load)", "0.3 … 1"),
              ParamSpec("eta_r", "1", "reverse efficiency (load drives the motor)", "0.3 … 1"),
              ParamSpec("asymmetry", "1", "η_f − η_r, zero within its uncertainty for a single η "
                        "error", "−0.7 … 0.7", derived=True))

    def available(self, sig):
        return bool(np.any(sig.load_motoring) or np.any(sig.load_braking))

    def columns(self, sig, nl):
        return np.column_stack((sig.load_motoring, sig.load_braking))

    def bounds(self, sig):
        eta, eta_r = sig.source.eta, sig.source.eta_r
        return (np.array([1.0 - 1.0 / eta, 0.3 - eta_r]),
                np.array([1.0 / 0.3 - 1.0 / eta, 1.0 - eta_r]))

    def report(self, sig, q, cov, nl, nl_sd):
        eta_f = 1.0 / (q[0] + 1.0 / sig.source.eta)
        if q[1] == 0.0 and cov[1, 1] == 0.0:  # no braking phase on this trace
            return {"eta_f": (eta_f, float(np.sqrt(max(cov[0, 0], 0.0))) * eta_f ** 2)}
        eta_r = float(q[1] + sig.source.eta_r)
        # η_f − η_r by the delta method: d η_f / d q0 = −η_f², d η_r / d q1 = 1
        g = np.array([-eta_f ** 2, -1.0])
        return {"eta_f": (eta_f, float(np.sqrt(max(cov[0, 0], 0.0))) * eta_f ** 2),
                "eta_r": (eta_r, float(np.sqrt(max(cov[1, 1], 0.0)))),
                "asymmetry": (eta_f - eta_r, float(np.sqrt(max(g @ cov @ g, 0.0))))}

    def coefficients(self, sig, values):
        eta_f = float(values.get("eta_f", values.get("eta", sig.source.eta)))
        eta_r = float(values.get("eta_r", values.get("eta", sig.source.eta_r)))
        return {}, np.array([1.0 / eta_f - 1.0 / sig.source.eta, eta_r - sig.source.eta_r])


def sinusoid_gains(theta: np.ndarray, r: np.ndarray, orders: np.ndarray) -> np.ndarray:
    """For each integer order n, the drop in Σr² that a·sin(nθ) + b·cos(nθ) fitted by least
    squares gives; the sums come from the powers of e^{iθ} (one product per order, no sines)."""
    z = np.exp(1j * theta)
    top = int(np.max(orders))
    with_r = np.zeros(2 * top + 1, dtype=complex)  # Σ e^{inθ} r
    alone = np.zeros(2 * top + 1, dtype=complex)  # Σ e^{inθ}
    rc = r.astype(complex)
    block = np.empty((POWER_BLOCK, z.size), dtype=complex)
    w = np.ones_like(z)
    for first in range(1, 2 * top + 1, POWER_BLOCK):
        rows = min(POWER_BLOCK, 2 * top + 1 - first)
        for k in range(rows):
            w = block[k] = w * z
        with_r[first:first + rows] = block[:rows] @ rc
        alone[first:first + rows] = block[:rows].sum(axis=1)
    n = orders.astype(int)
    c2, vr = alone[2 * n], with_r[n]  # Σ e^{2inθ}; Σ cos nθ r + i Σ sin nθ r
    ss, cc, sc = 0.5 * (theta.size - c2.real), 0.5 * (theta.size + c2.real), 0.5 * c2.imag
    det = ss * cc - sc ** 2
    quad = cc * vr.imag ** 2 - 2 * sc * vr.imag * vr.real + ss * vr.real ** 2
    # a sinusoid the samples cannot tell from zero (det ≈ 0) explains nothing
    return np.where(det > 1e-12 * theta.size ** 2, quad / np.where(det > 0, det, 1.0), 0.0)


class Cogging(Effect):
    id = "cogging"
    title = "cogging torque"
    meaning = "Torque ripple of the motor, periodic in its angle (magnets vs slots)."
    signature = "A sinusoid in the motor angle: its frequency is proportional to the speed."
    follows = "the motor angle"
    params = (ParamSpec("amplitude", "N*m", "ripple amplitude", "0 … τ_max of the PDS"),
              ParamSpec("order", "1", "periods per motor revolution", "1 … 120, an integer whose "
                        "period the motor crosses at least twice"),
              ParamSpec("phase", "rad", "phase at angle 0", "−π … π"))
    nonlinear = ("order",)
    discrete = ("order",)

    def nl_grid(self, sig, residual):
        """The three orders with most residual power: for each order, the share of the residual
        a sinusoid of the motor angle explains (least squares, on an even spread of at most
        `COGGING_SAMPLES` samples; a binned Fourier transform smears orders when the angle
        covers part of a revolution), up to the order the sampling resolves and from the order
        whose period the angle travelled crosses `MIN_COGGING_PERIODS` times (a slow function of
        the angle, e.g. a gravity error, is not cogging)."""
        nyquist = int(0.8 * np.pi * sig.sample_rate / sig.source.omega_ref)
        n_max = max(1, min(ORDER_MAX, nyquist))
        travel = float(np.max(sig.theta_m) - np.min(sig.theta_m))
        n_min = int(np.ceil(2 * np.pi * MIN_COGGING_PERIODS / max(travel, 1e-300)))
        if n_min > n_max:
            return []
        pick = np.unique(np.linspace(0, residual.size - 1, COGGING_SAMPLES).astype(np.int64))
        orders = np.arange(n_min, n_max + 1, dtype=float)
        power = sinusoid_gains(sig.theta_m[pick], residual[pick], orders)
        return [{"order": float(orders[k])} for k in np.argsort(power)[::-1][:3]]

    def columns(self, sig, nl):
        a = nl["order"] * sig.theta_m
        return np.column_stack((np.sin(a), np.cos(a)))

    def bounds(self, sig):
        t = sig.source.tau_ref
        return np.array([-t, -t]), np.array([t, t])

    def report(self, sig, q, cov, nl, nl_sd):
        amp = float(np.hypot(q[0], q[1]))
        g = np.array([q[0], q[1]]) / max(amp, 1e-30)
        return {"amplitude": (amp, float(np.sqrt(max(g @ cov @ g, 0.0)))),
                "order": (float(nl["order"]), 0.0),
                "phase": (float(np.arctan2(q[1], q[0])),
                          float(np.sqrt(max(cov[0, 0] + cov[1, 1], 0.0) / 2) / max(amp, 1e-30)))}

    def coefficients(self, sig, values):
        amp, phase = float(values["amplitude"]), float(values.get("phase", 0.0))
        return {"order": float(values["order"])}, np.array([amp * np.cos(phase),
                                                           amp * np.sin(phase)])


class Delay(Effect):
    id = "delay"
    title = "torque delay"
    meaning = "The torque is recorded late with respect to the motion (current-loop lag, filters)."
    signature = ("A residual like −d · dτ/dt: largest where the torque changes fast, at the "
                 "starts and ends of accelerations.")
    follows = "the rate of change of the torque"
    params = (ParamSpec("d", "s", "lag of the torque behind the motion", "−20 ms … 50 ms"),)
    measurement = True
    shift = True
    limits = (-0.02, 0.05)

    def coefficients(self, sig, values):
        return {"d": float(values["d"])}, np.zeros(0)


class Kt(Effect):
    id = "kt"
    title = "torque-constant error"
    meaning = "The drive's torque constant (current scale) differs: every measured torque is off " \
              "by the same factor."
    signature = "A residual proportional to the model torque itself, in every phase."
    follows = "the whole model torque"
    params = (ParamSpec("kt_error", "1", "relative scale error of the measured torque",
                        "−0.5 … 0.5"),)
    measurement = True

    def available(self, sig):
        return bool(np.any(sig.tau_model))

    def columns(self, sig, nl):
        return sig.tau_model[:, None]

    def bounds(self, sig):
        return np.array([-0.5]), np.array([0.5])


class Compliance(Effect):
    id = "compliance"
    title = "compliance (resonance)"
    meaning = "The load sits on a spring (belt, shaft, gearbox stiffness): it rings after each " \
              "change of acceleration."
    signature = "A decaying oscillation after accelerations, at one frequency in the residual's " \
                "spectrum."
    follows = "the acceleration filtered by a resonance"
    params = (ParamSpec("J_r", "kg*m**2", "resonating inertia at the motor shaft",
                        "0 … 10 J_model"),
              ParamSpec("f_r", "Hz", "resonance frequency", "a few / T_c … sample rate / 4"),
              ParamSpec("zeta", "1", "damping ratio", "0.01 … 0.2 (scanned)"))
    nonlinear = ("f_r", "zeta")
    zetas = (0.01, 0.02, 0.05, 0.1, 0.2)

    def nl_bounds(self, sig):
        return {"f_r": (4.0 / sig.source.grid.period, sig.sample_rate / 4),
                "zeta": (self.zetas[0], self.zetas[-1])}

    def nl_grid(self, sig, residual):
        spectrum = np.abs(np.fft.rfft(residual * hann(residual.size)))
        freq = np.fft.rfftfreq(residual.size, sig.step)
        f_lo, f_hi = self.nl_bounds(sig)["f_r"]
        keep = (freq > f_lo) & (freq < f_hi)
        if not np.any(keep):
            return []
        idx = np.nonzero(keep)[0]
        floor = float(np.median(spectrum[idx]))
        peaks = idx[np.argsort(spectrum[idx])[::-1]]
        chosen: list[float] = []
        for p in peaks:
            if spectrum[p] < LINE_RATIO * floor:
                break
            if all(abs(freq[p] - c) > 0.1 * c for c in chosen):
                chosen.append(float(freq[p]))
            if len(chosen) == 2:
                break
        return [{"f_r": c * s, "zeta": 0.05} for c in chosen for s in np.linspace(0.85, 1.15, 7)]

    def columns(self, sig, nl):
        wave = sig.source.resonance(nl["f_r"], nl["zeta"])
        return read_uniform(wave, sig)[:, None]

    def bounds(self, sig):
        return np.array([0.0]), np.array([10 * sig.source.j_ref])


KINDS: dict[str, type[Effect]] = {e.id: e for e in (
    Coulomb, Viscous, Stribeck, Inertia, Offset, Payload, Static, Efficiency, Cogging, Delay, Kt,
    Compliance)}
#: Every effect at its default side, by kind.
EFFECTS: dict[str, Effect] = {k: cls() for k, cls in KINDS.items()}
#: Every name an effect can be given: the kinds, and `kind@side` for those with two sides.
EFFECT_NAMES: tuple[str, ...] = (*KINDS, *(f"{k}@{s}" for k, cls in KINDS.items()
                                           if len(cls.sides) > 1 for s in cls.sides))


def effect(name: str) -> Effect:
    """The effect of that name, `kind` (at its default side) or `kind@side` (KeyError lists the
    known names)."""
    kind, _, side = name.partition("@")
    if kind not in KINDS or (side and side not in KINDS[kind].sides):
        raise KeyError(f"unknown effect {name!r}; known: {', '.join(EFFECT_NAMES)}")
    return KINDS[kind](side or None)


def side_of(name: str) -> str | None:
    """The side a name fixes (`coulomb@load` → load), None when the data are to decide."""
    return name.partition("@")[2] or None
