"""What one chosen pair does over the cycle, from its motor-shaft trace: the torque-speed checks
E3 (the peak curve at every sample, the S1 curve at the cycle's operating point), E8, the energy
figures of E5 and the holding torque of E9."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.engine.evaluate import RPM
from app.engine.timedomain import Coupling, EfficiencyMode, MotorTrace, motor_trace
from app.model.catalog import Pds, Transmission
from app.model.cycle import AxisCycle
from app.wording import figure

#: Relative rounding of a computed mean speed: one at a curve's end point is on the curve.
ROUNDING = 1e-12
#: A cycle longer than this fraction of the motor's thermal time constant gets a warning (E8).
THERMAL_FRACTION = 0.1


@dataclass(frozen=True)
class PairDetails:
    """E3, E5, E8 and E9 figures of one pair; NaN where the catalogue lacks the data."""

    trace: MotorTrace
    m_envelope: float        # the smaller of m_peak_curve and m_s1 (E3)
    m_peak_curve: float      # min_t τ_max(|ω_m|) / |τ_m| (E3, the peak curve)
    m_s1: float              # τ_S1(ω̄_m) / τ_m,rms (E3, the S1 curve at the operating point)
    operating_point: tuple[float, float]  # (ω̄_m, τ_m,rms): mean |ω_m| in rad/s, RMS τ_m in N·m
    m_i2t: float             # drive overload budget / its largest use over any interval (E8)
    m_thermal: float         # τ_rated / the largest RMS over a thermal time constant (E8)
    regen_energy: float      # J per cycle returned by the motor shaft, ∫ max(0, −τ_m ω_m) dt (E5)
    mean_power: float        # W, (1/T) ∫ τ_m ω_m dt (E5)
    peak_power: float        # W, max |τ_m ω_m| (E5)
    holding_torque: float    # N·m at the motor a brake must hold, static torque / i_t (E9)
    warnings: tuple[str, ...]


def envelope_margin(trace: MotorTrace, torque_speed: tuple[tuple[float, float], ...]) -> float:
    """min over samples of τ_max(|ω_m|)/|τ_m| with the catalogue's envelope (E3)."""
    speed, torque = np.array(torque_speed).T
    available = np.interp(np.abs(trace.omega_m), speed, torque)
    need = np.abs(trace.tau_m)
    with np.errstate(divide="ignore"):
        return float(np.min(np.where(need > 0, available / need, np.inf)))


def operating_point(trace: MotorTrace, weights: np.ndarray) -> tuple[float, float]:
    """(mean |ω_m|, RMS τ_m) over the cycle: the point a datasheet's S1 curve is read at."""
    period = float(weights.sum())
    return (float(weights @ np.abs(trace.omega_m)) / period,
            float(np.sqrt(weights @ trace.tau_m ** 2 / period)))


def s1_torque(speed: float, continuous: tuple[tuple[float, float], ...]) -> float:
    """The S1 curve at `speed`, linear between its points; NaN outside its first and last
    points, where the datasheet rates no continuous torque (nothing is extrapolated)."""
    speeds, torques = np.array(continuous).T
    if not speeds[0] * (1 - ROUNDING) <= speed <= speeds[-1] * (1 + ROUNDING):
        return float("nan")
    return float(np.interp(speed, speeds, torques))


def s1_margin(point: tuple[float, float],
              continuous: tuple[tuple[float, float], ...]) -> float:
    """τ_S1(ω̄_m) / τ_m,rms at the operating point (E3); NaN where the curve does not reach."""
    mean_speed, rms = point
    available = s1_torque(mean_speed, continuous)
    if np.isnan(available):
        return available
    return available / rms if rms > 0 else float("inf")


def i2t_margin(tau_m: np.ndarray, weights: np.ndarray, tau_rated: float, tau_max: float,
               limit: float) -> float:
    """Overload budget (τ_max² − τ_rated²)·t_limit over the largest ∫(τ_m² − τ_rated²) dt of any
    stretch of the repeated cycle (E8: the drive's I²t protection, torque ∝ current)."""
    g = weights * (tau_m ** 2 - tau_rated ** 2)
    total = float(g.sum())
    if total > 0:  # the RMS exceeds rated: the integrator grows without bound
        return 0.0
    used = max(_max_subarray(g), total + _max_subarray(-g))  # the best stretch, wrapped or not
    budget = (tau_max ** 2 - tau_rated ** 2) * limit
    return float("inf") if used <= 0 else budget / used


def _max_subarray(g: np.ndarray) -> float:
    """Largest sum of consecutive elements (Kadane, via prefix sums)."""
    prefix = np.concatenate(([0.0], np.cumsum(g)))
    return float(np.max(prefix - np.minimum.accumulate(prefix)))


def thermal_margin(t: np.ndarray, period: float, tau_m: np.ndarray, tau_rated: float,
                   window: float) -> float:
    """τ_rated over the largest RMS of τ_m over any window of length `window` (E8)."""
    gap = period - (t[-1] - t[0])
    tt, f = (t, tau_m ** 2) if gap <= 1e-12 * period else (
        np.append(t, t[0] + period), np.append(tau_m ** 2, tau_m[0] ** 2))
    cumulative = np.concatenate(([0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(tt))))
    per_period = cumulative[-1]

    def integral_to(x: np.ndarray) -> np.ndarray:
        k, rest = np.divmod(x - tt[0], period)
        return k * per_period + np.interp(tt[0] + rest, tt, cumulative)

    starts = tt[:-1]
    energy = integral_to(starts + window) - integral_to(starts)
    rms = np.sqrt(np.max(energy) / window)
    return float("inf") if rms == 0 else tau_rated / rms


def pair_details(axis: AxisCycle, t: np.ndarray, weights: np.ndarray, period: float, pds: Pds,
                 transmission: Transmission, holding_torque_l: float, ideal: bool = False,
                 mode: EfficiencyMode = "power-flow") -> PairDetails:
    """Trace a pair over the cycle and check it sample by sample."""
    trace = motor_trace(axis, pds.j_m, Coupling.of(transmission, ideal), mode)
    power = trace.tau_m * trace.omega_m
    warnings = []
    m_peak_curve = m_s1 = m_i2t = m_thermal = float("nan")
    point = operating_point(trace, weights)
    if pds.torque_speed is not None:
        m_peak_curve = envelope_margin(trace, pds.torque_speed)
    if pds.torque_speed_continuous is not None:
        m_s1 = s1_margin(point, pds.torque_speed_continuous)
        if np.isnan(m_s1):
            warnings.append(_outside_s1(pds, point[0]))
    if pds.peak_time_limit is not None:
        m_i2t = i2t_margin(trace.tau_m, weights, pds.tau_rated, pds.tau_max, pds.peak_time_limit)
    if pds.thermal_time_constant is not None:
        m_thermal = thermal_margin(t, period, trace.tau_m, pds.tau_rated,
                                   pds.thermal_time_constant)
        if period > THERMAL_FRACTION * pds.thermal_time_constant:
            warnings.append(f"the cycle ({period:.3g} s) is not short compared with the thermal "
                            f"time constant of {pds.id} ({pds.thermal_time_constant:.3g} s): the "
                            f"RMS criterion (3) alone may underestimate heating")
    return PairDetails(
        trace=trace, m_envelope=float(np.fmin(m_peak_curve, m_s1)), m_peak_curve=m_peak_curve,
        m_s1=m_s1, operating_point=point, m_i2t=m_i2t, m_thermal=m_thermal,
        regen_energy=float(np.sum(weights * np.maximum(0.0, -power))),
        mean_power=float(np.sum(weights * power) / period),
        peak_power=float(np.max(np.abs(power))),
        holding_torque=holding_torque_l / transmission.ratio,
        warnings=tuple(warnings),
    )


def _outside_s1(pds: Pds, mean_speed: float) -> str:
    """The warning for a cycle whose mean motor speed the S1 curve does not reach."""
    first, last = pds.torque_speed_continuous[0][0], pds.torque_speed_continuous[-1][0]
    return (f"the cycle's mean motor speed ({figure(mean_speed * RPM)} rpm) is outside the S1 "
            f"curve of {pds.id} ({figure(first * RPM)} to {figure(last * RPM)} rpm): the S1 check "
            f"is not made, only the RMS check (3) against the rated torque")


def needs_sample_checks(pds: Pds) -> bool:
    """Whether the catalogue gives this PDS any data for E3 or E8."""
    return (pds.torque_speed is not None or pds.torque_speed_continuous is not None
            or pds.peak_time_limit is not None or pds.thermal_time_constant is not None)
