"""The model's signals of one axis and pair, read at the samples of a measured trace (E7).

Regressors are built from these, never from the noisy measurement: the engine's τ_m(t), the motor
speed, acceleration and angle, and the load-side shares the effects need (the efficiency factor
c(t) of the pair's power flow, E2, through which every load-side torque reaches the motor).
"""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property, lru_cache

import numpy as np

from app.engine.timedomain import Coupling, EfficiencyMode, efficiency_factor, pair_trace
from app.model.catalog import Pds, Transmission
from app.model.cycle import AxisCycle
from app.model.measurement import PeriodicGrid


class Signals:
    """The model's signals at the samples of a trace (unwrapped cycle times `u`), motor side;
    `factor` is c(t), the efficiency factor a load-side torque passes through (1/η or η_r).
    What a fit does not ask for is never read: a lag's trial needs τ_model alone, not the speed,
    acceleration, angle or load shares (each a pass over every sample)."""

    def __init__(self, u: np.ndarray, t: np.ndarray, source: "CycleSignals", read,
                 load: np.ndarray, motoring: np.ndarray, theta_measured: np.ndarray | None):
        self.u, self.t, self.source = u, t, source
        self._read, self._load, self._motoring = read, load, motoring
        self._theta = theta_measured
        self.factor = np.where(motoring, 1.0 / source.eta, source.eta_r)
        #: Regressors already built on these signals, by (effect id, side, nonlinear values).
        self.cache: dict = {}

    @cached_property
    def omega_m(self) -> np.ndarray:
        return self._read(self.source.omega_m)

    @cached_property
    def alpha_m(self) -> np.ndarray:
        return self._read(self.source.alpha_m)

    @cached_property
    def theta_m(self) -> np.ndarray:
        """The measured motor angle when the trace has one, else the model's."""
        return self.source.angle(self.u) if self._theta is None else self._theta

    @cached_property
    def tau_model(self) -> np.ndarray:
        return self.factor * self._load + self._read(self.source.rest)

    @cached_property
    def load_motoring(self) -> np.ndarray:
        return np.where(self._motoring, self._load, 0.0)

    @cached_property
    def load_braking(self) -> np.ndarray:
        return np.where(self._motoring, 0.0, self._load)

    @cached_property
    def payload(self) -> np.ndarray | None:
        payload = self._read(self.source.payload)
        return None if payload is None else self.factor * payload

    @cached_property
    def static(self) -> np.ndarray | None:
        static = self._read(self.source.static)
        return None if static is None else self.factor * static

    @property
    def step(self) -> float:
        """The median sample step of the trace (s), taken once."""
        if "step" not in self.cache:
            self.cache["step"] = float(np.median(np.diff(self.t))) if self.t.size > 1 else 1.0
        return self.cache["step"]

    @property
    def sample_rate(self) -> float:
        return 1.0 / self.step

    def at_load(self, torque: np.ndarray) -> np.ndarray:
        """What a torque acting at the load shaft adds at the motor: c(t) τ / i (eq. 20, E2)."""
        factor = self.factor if torque.ndim == 1 else self.factor[:, None]
        return factor * torque / self.source.ratio


class CycleSignals:
    """The engine's τ_m(t) of one axis and pair, with the load-side shares the effects need,
    kept on the cycle's grid and read at any cycle times (one period repeats)."""

    def __init__(self, axis: AxisCycle, grid: PeriodicGrid, pds: Pds, transmission: Transmission,
                 mode: EfficiencyMode = "power-flow", extra_load: np.ndarray | None = None):
        """`extra_load` (N·m at the load shaft, on the cycle's rows) is a load-side torque the
        model has found: the power flow follows τ_l + extra_load, and τ_model is the engine's τ_m
        of that load less the extra's own share c Δτ_l / i, which the effects' columns add back."""
        self.args = (axis, grid, pds, transmission, mode)
        loaded = axis if extra_load is None else replace(axis, tau=axis.tau + extra_load)
        trace = pair_trace(loaded, pds, transmission, mode=mode)
        i = transmission.ratio
        factor = efficiency_factor(loaded, Coupling.of(transmission), mode)
        self.grid = grid
        self.mode = mode
        self.ratio = i
        self.eta = transmission.efficiency
        self.eta_r = transmission.eta_r  # (in the paper mode nothing brakes: its column is 0)
        o = grid.open
        self.omega_m, self.alpha_m = o(trace.omega_m), o(trace.alpha_m)
        # τ_m = c τ_l / i + the rest (inertia), with c decided at each sample by the sign of the
        # power τ_l ω_l there (E2), as the engine decides it at each row: the flow turns between
        # rows, where the interpolated power crosses zero, not at the nearer row
        self.load = o(axis.tau) / i
        # (without a found load, the flow follows the model's own load: its sign is read once)
        self.flow_torque = None if extra_load is None else o(loaded.tau)
        self.omega_l = o(axis.omega)
        self.rest = o(trace.tau_m - factor * loaded.tau / i)
        self.factor = o(factor)
        self.tau_m = self.factor * self.load + self.rest
        payload = axis.extras.get("dtau_dpayload")
        self.payload = None if payload is None else o(payload) / i
        static = axis.tau_static
        self.static = None if static is None or np.ptp(static) == 0 else o(static) / i
        x = grid.x
        steps = 0.5 * (self.omega_m[1:] + self.omega_m[:-1]) * np.diff(x)
        self.theta = np.concatenate(([0.0], np.cumsum(steps)))
        self.theta_period = float(self.theta[-1] + 0.5 * (self.omega_m[-1] + self.omega_m[0])
                                  * (grid.period - x[-1]))
        self.omega_ref = max(float(np.max(np.abs(self.omega_m))), 1e-12)
        self.alpha_ref = max(float(np.max(np.abs(self.alpha_m))), 1e-12)
        self.tau_ref = pds.tau_max
        a_l, tau_l = o(axis.alpha), o(axis.tau)
        j_load = max(float(np.einsum("i,i->", tau_l, a_l))
                     / max(float(np.einsum("i,i->", a_l, a_l)), 1e-30), 0.0) / i ** 2
        # at least the inertia the PDS could accelerate at the cycle's peak acceleration: a
        # compensated joint (model torque zero) has no load inertia to scale an error by
        self.j_ref = max(pds.j_m + transmission.j_t + j_load, self.tau_ref / self.alpha_ref)
        self._filtered: dict[tuple[float, float], np.ndarray] = {}
        self._spectra: dict[int, np.ndarray] = {}

    def with_load(self, extra_load: np.ndarray) -> "CycleSignals":
        """The same pair with a found load-side torque in the power flow (see __init__)."""
        return CycleSignals(*self.args, extra_load=extra_load)

    def closed(self, values: np.ndarray) -> np.ndarray:
        """Values on the open grid, on the cycle's rows (the closing row repeats the first)."""
        rows = self.args[0].tau.size
        return np.concatenate((values, values[: rows - values.size]))

    @property
    def sides_differ(self) -> bool:
        """Whether a load-side torque reaches the motor other than by a constant factor: only
        then can a trace tell where an effect acts (the load must drive the motor back, η_r ≠ 1/η)."""
        return bool(np.ptp(self.factor) > 1e-9 * float(np.max(self.factor)))

    def at(self, u: np.ndarray, t: np.ndarray | None = None,
           theta_measured: np.ndarray | None = None) -> Signals:
        """The signals at cycle times `u`; the motor angle is the measured one when given."""
        u = np.asarray(u, dtype=float)
        read = self.grid.reader(u)
        load = read(self.load)
        motoring = np.ones(u.shape, dtype=bool)
        if self.mode == "power-flow":
            flow = load if self.flow_torque is None else read(self.flow_torque)
            motoring = flow * read(self.omega_l) >= 0
        return Signals(u, u if t is None else t, self, read, load, motoring, theta_measured)

    def angle(self, u: np.ndarray) -> np.ndarray:
        """The model's motor angle at cycle times `u`, unwrapped over the periods."""
        period = self.grid.period
        k = np.floor(u / period)
        xe = np.append(self.grid.x, period)
        theta = np.interp(u - k * period, xe, np.append(self.theta, self.theta_period))
        return theta + k * self.theta_period

    def resonance(self, f: float, zeta: float) -> np.ndarray:
        """(G − 1) α_m on a uniform grid of one period, G(s) = ω_r²/(s² + 2ζω_r s + ω_r²): the
        periodic steady state of a load on a spring driven by the motor's acceleration."""
        key = (round(f, 9), round(zeta, 9))
        if key not in self._filtered:
            period = self.grid.period
            m = int(2 ** np.ceil(np.log2(max(4096, 20 * f * period))))
            if m not in self._spectra:
                uniform = np.arange(m) * period / m
                self._spectra[m] = np.fft.rfft(self.grid.interp(self.alpha_m, uniform))
            spectrum = self._spectra[m]
            w = 2 * np.pi * np.arange(spectrum.size) / period
            wr = 2 * np.pi * f
            g = wr ** 2 / (wr ** 2 - w ** 2 + 2j * zeta * wr * w)
            self._filtered[key] = np.fft.irfft(spectrum * (g - 1.0), n=m)
        return self._filtered[key]


@lru_cache(maxsize=2)
def hann(n: int) -> np.ndarray:
    """`np.hanning(n)`, kept (read only): a long trace's residual spectra are taken often."""
    window = np.hanning(n)
    window.flags.writeable = False
    return window


def read_uniform(values: np.ndarray, sig: Signals) -> np.ndarray:
    """Values on a uniform grid of one period, linearly interpolated at the signals' times."""
    m = values.size
    key = ("uniform", m)
    if key not in sig.cache:
        x = np.mod(sig.u, sig.source.grid.period) * (m / sig.source.grid.period)
        j = np.minimum(x.astype(int), m - 1)
        sig.cache[key] = (j, (j + 1) % m, x - j)
    j, j1, w = sig.cache[key]
    return values[j] * (1.0 - w) + values[j1] * w
