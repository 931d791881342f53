"""The diagnosis on realistic traces made by an independent generator (issue 9, item 8).

Each case draws a machine (the delta robot's 3 axes, or one of five single axes), a recording
(rate, length, start, jitter, dropped samples, white or AR(1) noise, quantisation, speed noise,
a period error; the truth made from a fine cycle, the diagnosis given it or every 2nd row, or in
the dense controls a cycle 4-8 times sparser than the trace) and per axis 0-3 hidden
effects (kind, load or motor side, size 0.5-20 σ of the residual it causes, smoothing speeds) by
benchmarks/realistic_traces.py, runs `app.diagnose.study.diagnose` and scores every axis against
the truth: effect set exactly right / superset / subset / wrong / ambiguous, where a torque-
constant error, exactly equivalent to efficiency + rotor inertia, is right when called ambiguous;
the side of each two-sided effect (right / "either" / wrong, "either" being right when the trace
cannot tell); parameter errors; the final residual in σ; false alarms on the controls, with what
no effect explains on them (the model floor); the time per case. A family of compensated robot
joints (ratio 1, η = 1, model torque zero) carries Coulomb + viscous friction + an offset, and
the least-squares residual of their true shapes, which the diagnosis should reach.

Targets (issue 9): ≥ 95 % exactly right on axes whose effects are all ≥ 3 σ, ≤ 1 % false alarms
on control axes, final residual ≤ 1.2 σ on right answers (with effects the library holds),
< 2 s per 3-axis 150,000-sample case.

Run: python benchmarks/diagnose_realistic.py [--cases N] [--seed S] [--quick | --smoke]
     [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from app.diagnose.effects import EFFECTS  # noqa: E402  (the effect ids only)
from app.diagnose.study import diagnose  # noqa: E402
from app.engine.timedomain import pair_trace  # noqa: E402
from app.model.cycle import AxisCycle  # noqa: E402
from app.model.measurement import PeriodicGrid  # noqa: E402
from app.model.catalog import Catalog, load_catalog  # noqa: E402
from benchmarks.realistic_traces import (OUT_OF_LIBRARY, SIDES, Hidden, Machine,  # noqa: E402
                                         Recording, bench_catalog, contribution,
                                         equivalent_amplitude, machines, motor_torque, record,
                                         side_evidence)

#: The kinds drawn as hidden effects (the out-of-library ones only in their own cases).
KINDS = ("coulomb", "viscous", "stribeck", "inertia", "payload", "static", "efficiency", "offset",
         "kt", "delay", "cogging")
#: Effects at least this many σ count for the "exactly right" target.
STRONG = 3.0
#: An effect held below this size by a physical limit (LIMITS) is not there to be found.
NEGLIGIBLE = 0.25
#: χ² of the side evidence above which the trace can tell the side (5 σ).
SIDE_TELLS = 25.0
LONG_SAMPLES = 150_000
TARGETS = {"exact": 0.95, "false_alarms": 0.01, "residual": 1.2, "seconds": 2.0}


# --- what the diagnosis should say: the one place that knows the result interface ----------

def expected(kind: str, side: str, ids: Sequence[str]) -> list[tuple[str | None, str]]:
    """The effect ids the diagnosis should report for a true kind and side, each with the side
    it should give; None for an out-of-library effect (it should say "unexplained"). A
    Stribeck curve is Coulomb friction and its breakaway excess; a constant offset and a
    static-load error are `offset` and `static` where the library has them, both `gravity`
    before."""
    if kind in OUT_OF_LIBRARY:
        return [(None, side)]
    if kind == "stribeck":
        return [("coulomb", side), ("stribeck", side)]
    if kind in ("offset", "static") and kind not in ids:
        return [("gravity", side)]
    return [(kind, side)]


@dataclass(frozen=True)
class Verdict:
    """What the diagnosis said on one axis, read from its `AxisResult`."""

    selected: frozenset[str]
    ambiguous: tuple[frozenset[str], ...]
    unexplained: bool
    sides: Mapping[str, str]
    residual: float
    ladder_rms: tuple[float, ...] = ()
    #: Whether each ambiguous group is an equivalence on this trace: exact (no data can decide)
    #: or by the acceptance standard (no member explains MIN_GAIN σ² beyond another).
    exact: tuple[bool, ...] = ()


def verdict(result: Any) -> Verdict:
    """The verdict of an `AxisResult` (sides only when the interface gives them). The final
    residual is that of everything the diagnosis kept (`final`, kept ambiguous effects too)
    where the result has it, else the ladder's last step."""
    ladder = tuple(step.rms for step in result.ladder)
    final = ladder[-1] if ladder else result.figures.rms
    if hasattr(result, "final"):
        final = math.sqrt(result.final.mse_ratio) * result.noise
    groups = tuple(frozenset(a.effects) for a in result.ambiguous)
    return Verdict(frozenset(result.selected), groups,
                   bool(result.unexplained), dict(getattr(result, "sides", {}) or {}), final,
                   ladder, tuple(bool(getattr(a, "equivalent", getattr(a, "exact", False)))
                                 for a in result.ambiguous))


#: The parameter compared with the truth, per reported effect id.
MAIN = {"coulomb": "F_c", "viscous": "b", "stribeck": "F_s", "inertia": "dJ", "payload": "dm",
        "offset": "tau_0", "gravity": "tau_0", "static": "static_scale", "kt": "kt_error",
        "delay": "d", "cogging": "amplitude", "efficiency": "eta_f"}


def reported_parameter(result: Any, eid: str) -> tuple[float, str] | None:
    """The main parameter the diagnosis gives for a selected effect, and the shaft it is given
    at ("motor" where the result does not say)."""
    for c in result.candidates:
        if c.effect == eid and MAIN.get(eid) in c.params:
            placement = getattr(c, "placement", None)
            return float(c.params[MAIN[eid]].value), getattr(placement, "fitted", "motor")
    return None


def true_parameter(machine: Machine, axis: str, s: np.ndarray, h: Hidden, eid: str, at: str,
                   mode: str) -> float | None:
    """The truth in the terms of the reported parameter of `eid`: a two-sided effect's amplitude
    at the shaft it is reported at (the best equivalent when that is the other one; none for
    the two parts of a Stribeck curve there), a scale, a mass."""
    if h.kind == "stribeck":
        return h.params["F" if eid == "coulomb" else "F_s"] if at == h.side else None
    if len(SIDES[h.kind]) > 1:
        return h.amplitude if at == h.side else equivalent_amplitude(machine, axis, s, h, mode)
    if h.kind == "efficiency":
        return machine.transmission.efficiency * (1.0 - h.amplitude)
    if h.kind == "cogging":
        return abs(h.amplitude)
    return h.amplitude


# --- cases ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Case:
    """One benchmark case: machine, recording, hidden effects with their asked sizes, the
    coarseness of the cycle given to the diagnosis, the efficiency mode and its family."""

    index: int
    family: str
    machine: str
    recording: Recording
    hidden: Mapping[str, tuple[Hidden, ...]]
    sizes: Mapping[str, tuple[float, ...]]
    coarse: int
    mode: str = "power-flow"


def kinds_for(machine: Machine, axis: str) -> list[str]:
    """The kinds that make physical sense on that axis of that machine."""
    state = machine.axes[axis].state(machine.cycle.t[:1])
    has_load = bool(np.any(machine.cycle.axis(axis).tau != 0))
    vertical = state.dtau_dpayload is not None
    out = []
    for k in KINDS:
        if k == "payload" and not vertical:
            continue
        if k == "static" and not (vertical and has_load):
            continue
        if k in ("efficiency", "kt", "delay") and not has_load:  # nothing for them to act on
            continue
        out.append(k)
    return out


def draw_hidden(rng: np.random.Generator, machine: Machine, axis: str, kind: str, rate: float
                ) -> Hidden:
    """One hidden effect of that kind with a random side and shape (unit-free amplitude 1)."""
    side = str(rng.choice(SIDES[kind]))
    i = machine.transmission.ratio
    omega_l = float(np.max(np.abs(machine.cycle.axis(axis).omega)))
    peak = omega_l * (i if side == "motor" else 1.0)
    sign = float(rng.choice([-1.0, 1.0]))
    if kind in ("coulomb", "stribeck"):
        p = {"F": 1.0} if kind == "coulomb" else {
            "F_s": 1.0, "F": float(rng.uniform(0.7, 3.0)),
            "omega_s": float(rng.uniform(0.08, 0.4)) * peak}
        p["eps"] = float(np.exp(rng.uniform(np.log(0.003), np.log(0.05)))) * peak
        p["atan"] = float(rng.random() < 0.3)
    elif kind == "viscous":
        p = {"b": 1.0}
    elif kind == "inertia":
        p = {"dJ": sign}
    elif kind == "payload":
        p = {"dm": sign}
    elif kind == "static":
        p = {"scale": 0.1 * sign}
    elif kind == "efficiency":
        p = {"loss": 0.05}
    elif kind == "offset":
        p = {"tau_0": sign}
    elif kind == "kt":
        p = {"k": 0.05 * sign}
    elif kind == "delay":
        p = {"d": 1e-3}
    elif kind == "cogging":
        nyquist = 0.8 * np.pi * rate / (omega_l * i)
        orders = [n for n in (2, 3, 4, 6, 8, 12, 24) if n <= 0.5 * nyquist] or [1]
        p = {"A": 1.0, "order": float(rng.choice(orders)),
             "phase": float(rng.uniform(-np.pi, np.pi))}
    elif kind == "bump":
        theta = machine.axes[axis].state(machine.cycle.t).theta
        lo, hi = float(np.min(theta)), float(np.max(theta))
        turn = float(theta[-1] - theta[0])  # an indexing table: a bump at every station
        turn = turn if abs(turn) > 1e-6 * (hi - lo) else 0.0
        p = {"F_b": 1.0, "theta_0": float(rng.uniform(lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo))),
             "width": 0.04 * (hi - lo), "eps": 0.01 * omega_l, "repeat": abs(turn)}
    elif kind == "backlash":
        p = {"gap": 0.02}
    else:
        raise ValueError(kind)
    return Hidden(kind, side, p)


def draw_recording(rng: np.random.Generator, machine: Machine, seed: int, long: bool,
                   dense: bool) -> tuple[Recording, int]:
    """A recording (rate, length, start, timing defects, noise colour, quantum, speed noise) and
    the factor by which the diagnosis' cycle is coarser than the fine one: for a `dense` case the
    trace is 4-8 times denser than that cycle, else the cycle is the fine one or every 2nd row."""
    period = machine.cycle.period
    fine = (machine.cycle.t.size - 1) / period
    if dense:
        rate = float(rng.choice([4000.0, 8000.0]))
        coarse = max(1, int(round(fine * float(rng.integers(4, 9)) / rate)))
    else:
        rate = float(rng.choice([1000.0, 2000.0, 4000.0, 8000.0]))
        coarse = int(rng.choice([1, 1, 2]))
    samples = LONG_SAMPLES if long else int(min(rng.uniform(2.5, 12.5) * period * rate, 60_000))
    samples = max(samples, int(2.2 * period * rate))
    noise = float(np.exp(rng.uniform(np.log(0.002), np.log(0.01)))) * machine.pds.tau_rated
    rec = Recording(
        rate=rate, samples=samples, start=float(rng.uniform(0.0, period)),
        period_error=float(rng.normal(0.0, 1e-4)), jitter=float(rng.choice([0.0, 0.02, 0.1, 0.3])),
        dropped=float(rng.choice([0.0, 0.002, 0.02])), burst=int(rng.choice([0, 0, 20, 200])),
        noise=noise, rho=0.0 if rng.random() < 0.5 else float(rng.uniform(0.2, 0.9)),
        quantum=float(rng.choice([0.0, 0.0, 0.5, 2.0])) * noise,
        speed_noise=float(rng.choice([0.0, 1e-3, 3e-3])), seed=seed)
    return rec, coarse


def draw_case(index: int, family: str, rng: np.random.Generator, machines_: Mapping[str, Machine]
              ) -> Case:
    """A case of a family: control (no effect), long/dense control, effects, out-of-library."""
    names = sorted(machines_)
    if family == "long-control":
        name = str(rng.choice([n for n in names if n.startswith("delta")]))
    elif family == "compensated-joint":
        name = "joint"
    else:
        name = str(rng.choice(names))
    m = machines_[name]
    rec, coarse = draw_recording(rng, m, int(rng.integers(1 << 31)), family == "long-control",
                                 family == "dense-control")
    hidden, sizes = {}, {}
    for axis in m.axes:
        if family == "effects":
            kinds = kinds_for(m, axis)
            n = int(rng.integers(1, 4))
            chosen = [str(k) for k in rng.choice(kinds, size=min(n, len(kinds)), replace=False)]
        elif family == "out-of-library":  # backlash needs a load torque to drop
            loaded = bool(np.any(m.cycle.axis(axis).tau != 0))
            chosen = [str(rng.choice(OUT_OF_LIBRARY if loaded else ("bump",)))]
        elif family == "compensated-joint":  # issue 9 item 6: the trace is what the model misses
            chosen = ["coulomb", "viscous", "offset"]
        else:
            chosen = []
        hidden[axis] = tuple(draw_hidden(rng, m, axis, k, rec.rate) for k in chosen)
        low = STRONG if family == "compensated-joint" else 0.5
        sizes[axis] = tuple(float(np.exp(rng.uniform(np.log(low), np.log(20.0))))
                            for _ in chosen)
    mode = "paper" if rng.random() < 0.1 else "power-flow"
    return Case(index, family, name, rec, hidden, sizes, coarse, mode)


def plan(cases: int, seed: int, machines_: Mapping[str, Machine]) -> list[Case]:
    """`cases` cases: at least 100 controls when there are 200 cases or more (a fifth of them
    150,000-sample delta traces, a fifth 4-8 times denser than the cycle), a tenth out of
    library, one in twenty a compensated joint with Coulomb, viscous friction and an offset
    (ratio 1, η = 1, model torque zero), the rest with 1-3 effects per axis."""
    rng = np.random.default_rng(seed)
    controls = max(100, int(0.45 * cases)) if cases >= 200 else int(round(0.45 * cases))
    out_of_library = int(round(0.1 * cases))
    joints = max(1, int(round(0.05 * cases)))
    families = (["long-control"] * (controls // 5) + ["dense-control"] * (controls // 5)
                + ["control"] * (controls - 2 * (controls // 5))
                + ["out-of-library"] * out_of_library + ["compensated-joint"] * joints
                + ["effects"] * max(cases - controls - out_of_library - joints, 0))
    families = [families[k] for k in rng.permutation(len(families))]
    return [draw_case(k, f, rng, machines_) for k, f in enumerate(families)]


# --- scoring ----------------------------------------------------------------------------------

@dataclass
class AxisScore:
    """One axis scored against its truth."""

    case: int
    family: str
    machine: str
    axis: str
    truth: list[str]
    sizes: list[float]
    reported: list[str]
    ambiguous: list[list[str]]
    unexplained: bool
    category: str
    residual_sigma: float
    sides: list[str] = field(default_factory=list)
    seconds: float = 0.0
    #: On a control, the error no effect explains, over σ (`model_floors`): with the engine's
    #: τ_m interpolated, and with E2 applied at the samples
    floor_sigma: float = 0.0
    floor_e2_sigma: float = 0.0
    #: On a compensated joint, the RMS over σ a least-squares fit of the true effects' own
    #: shapes reaches (issue 9 item 6: the diagnosis' error should fall to it)
    least_squares_sigma: float = 0.0
    #: (truth kind, true value, reported value) of the effects found, on right answers
    parameters: list[tuple[str, float, float]] = field(default_factory=list)


def categorise(truth: Sequence[tuple[str | None, str]], v: Verdict) -> str:
    """exact / ambiguous-ok / superset / subset / wrong / ambiguous, or clean / false-alarm on a
    control. A kt truth (≡ efficiency + rotor inertia) is `ambiguous-ok` when kt is in an
    ambiguous group and the rest is exactly right; so is any truth the diagnosis puts in a group
    it reports as equivalent on this trace, exactly or by the acceptance standard (an inertia
    error on a cycle whose whole load is inertial is a kt error too, up to less than MIN_GAIN
    σ²), when the rest is exactly right."""
    if not truth:
        return "false-alarm" if (v.selected or v.ambiguous or v.unexplained) else "clean"
    want = {eid for eid, _ in truth if eid is not None}
    want_unexplained = any(eid is None for eid, _ in truth)
    if "kt" in want and v.unexplained == want_unexplained and len(v.ambiguous) == 1 \
            and "kt" in v.ambiguous[0] and v.selected == frozenset(want - {"kt"}):
        return "ambiguous-ok"
    exact = [g for g, e in zip(v.ambiguous, v.exact) if e]
    if v.ambiguous and len(exact) == len(v.ambiguous) and v.unexplained == want_unexplained:
        covered = {eid for g in exact for eid in want if eid in g}
        if covered and len(covered) == len(exact) and v.selected == frozenset(want - covered):
            return "ambiguous-ok"
    if v.ambiguous:
        return "ambiguous"
    got = set(v.selected) | ({"unexplained"} if v.unexplained else set())
    want |= {"unexplained"} if want_unexplained else set()
    if got == want:
        return "exact"
    if got > want:
        return "superset"
    if got < want:
        return "subset"
    return "wrong"


def side_scores(truth: Sequence[tuple[str | None, str]], tells: Sequence[bool], v: Verdict
                ) -> list[str]:
    """For each two-sided truth effect the diagnosis found: right, either-ok (the trace cannot
    tell), either (it could), wrong, or n/a (the result gives no sides)."""
    out = []
    for (eid, side), can_tell in zip(truth, tells):
        if eid is None or eid not in v.selected or eid not in SIDES or len(SIDES[eid]) < 2:
            continue
        said = v.sides.get(eid)
        if said is None:
            out.append("n/a")
        elif said == "either":
            out.append("either" if can_tell else "either-ok")
        else:
            out.append("right" if said == side else "wrong")
    return out


def run_case(case: Case, machines_: Mapping[str, Machine], catalog: Catalog
             ) -> tuple[list[AxisScore], Any]:
    """Generate the case's trace, diagnose it against the coarse cycle, score every axis."""
    m = machines_[case.machine]
    made = record(m, case.hidden, case.recording, case.sizes, case.mode)
    cycle = m.coarse(case.coarse) if case.coarse > 1 else m.cycle
    start = time.perf_counter()
    d = diagnose(cycle, catalog, m.pds.id, m.transmission.id, made.trace, mode=case.mode)
    seconds = time.perf_counter() - start
    ids = tuple(EFFECTS)
    scores = []
    for name, truth in made.axes.items():
        present = [(h, g) for h, g in zip(truth.hidden, truth.sizes) if g >= NEGLIGIBLE]
        pairs = [(h, e) for h, _ in present for e in expected(h.kind, h.side, ids)]
        want = [e for _, e in pairs]
        tells = [side_evidence(m, name, made.s, h, made.sigma, case.mode) >= SIDE_TELLS
                 for h, _ in pairs]
        result = d.axis(name).result
        v = verdict(result)
        category = categorise(want, v)
        parameters = []
        for h, (eid, _) in pairs:
            got = reported_parameter(result, eid) if eid in v.selected else None
            true = None if got is None else true_parameter(m, name, made.s, h, eid, got[1],
                                                            case.mode)
            if true is not None and category in ("exact", "ambiguous-ok"):
                parameters.append((eid if h.kind == "stribeck" else h.kind, true, got[0]))
        floors = model_floors(m, cycle, name, made.s, truth.clean, truth.hidden, case.mode)
        reach = 0.0
        if case.family == "compensated-joint":
            measured = made.trace.axis(name).tau_m
            reach = least_squares_reach(m, name, made.s, measured, truth.hidden, case.mode)
        scores.append(AxisScore(case.index, case.family, case.machine, name,
                                [f"{h.kind}@{h.side}" for h, _ in present],
                                [round(g, 3) for _, g in present], sorted(v.selected),
                                [sorted(a) for a in v.ambiguous], v.unexplained, category,
                                v.residual / made.sigma, side_scores(want, tells, v), seconds,
                                floor_sigma=floors[0] / made.sigma,
                                floor_e2_sigma=floors[1] / made.sigma,
                                least_squares_sigma=reach / made.sigma, parameters=parameters))
    return scores, d


def model_floors(machine: Machine, cycle: Any, axis: str, s: np.ndarray, clean: np.ndarray,
                 hidden: Sequence[Hidden], mode: str) -> tuple[float, float]:
    """What a diagnosis still misses on a control (no hidden effect; 0, 0 otherwise): the RMS of
    the true torque less the engine's model read at the true cycle times, (1) with the engine's
    τ_m interpolated linearly between the cycle's rows, (2) with the cycle's ω, α, τ
    interpolated and the engine's E2 applied at each sample (the power-flow switch placed where
    the speed crosses zero rather than spread over a row interval)."""
    if hidden:
        return 0.0, 0.0
    a = cycle.axis(axis)
    grid = PeriodicGrid.of(cycle.t, cycle.period)
    engine = pair_trace(a, machine.pds, machine.transmission, mode=mode).tau_m
    interpolated = grid.interp(engine, s)
    read = AxisCycle(axis, grid.interp(a.omega, s), grid.interp(a.alpha, s), grid.interp(a.tau, s))
    at_samples = pair_trace(read, machine.pds, machine.transmission, mode=mode).tau_m
    return (float(np.sqrt(np.mean((clean - interpolated) ** 2))),
            float(np.sqrt(np.mean((clean - at_samples) ** 2))))


def least_squares_reach(machine: Machine, axis: str, s: np.ndarray, measured: np.ndarray,
                        hidden: Sequence[Hidden], mode: str) -> float:
    """The RMS left by a least-squares fit of the hidden effects' true shapes (each effect's own
    contribution per unit amplitude, at the true cycle times) to measured less nominal torque."""
    nominal = motor_torque(machine, axis, s, (), mode)
    shapes = np.column_stack([contribution(machine, axis, s, h.scaled(1.0 / h.amplitude), mode,
                                           nominal) for h in hidden])
    z = measured - nominal
    q, *_ = np.linalg.lstsq(shapes, z, rcond=None)
    return float(np.sqrt(np.mean((z - shapes @ q) ** 2)))


def smoke(seed: int = 7) -> list[tuple[Case, list[AxisScore], Any]]:
    """Three small cases (a control, a load-side case, an out-of-library case) in a few seconds,
    for a test: the case, its scores and the `Diagnosis`."""
    catalog, ms = setting()
    out = []
    for family, name in (("control", "belt"), ("effects", "indexing-table"),
                         ("out-of-library", "ball-screw")):
        rng = np.random.default_rng(seed)
        case = draw_case(len(out), family, rng, {name: ms[name]})
        case = Case(case.index, family, name, Recording(**{**asdict(case.recording),
                                                           "samples": 12_000, "rate": 2000.0}),
                    case.hidden, case.sizes, case.coarse, "power-flow")
        scores, d = run_case(case, ms, catalog)
        out.append((case, scores, d))
    return out


def setting() -> tuple[Catalog, dict[str, Machine]]:
    """The benchmark's catalogue and machines."""
    catalog = bench_catalog(load_catalog(ROOT / "catalogs" / "paper.yaml"),
                            load_catalog(ROOT / "catalogs" / "datasheets.yaml"))
    return catalog, machines(catalog, ROOT / "cycles")


# --- the report -------------------------------------------------------------------------------

EFFECT_COLUMNS = ("exact", "ambiguous-ok", "superset", "subset", "wrong", "ambiguous")


def group_of(s: AxisScore) -> str:
    if not s.truth:
        return "controls"
    if s.family == "out-of-library":
        return "out of library"
    if s.family == "compensated-joint":
        return "compensated joint"
    return f"effects >= {STRONG:g} sigma" if min(s.sizes) >= STRONG else f"some < {STRONG:g} sigma"


def summary(scores: Sequence[AxisScore]) -> dict[str, Any]:
    """Confusion counts per group, side scores, residuals, times and the targets."""
    groups: dict[str, dict[str, int]] = {}
    for s in scores:
        g = groups.setdefault(group_of(s), {})
        g[s.category] = g.get(s.category, 0) + 1
    strong = [s for s in scores if s.truth and s.family in ("effects", "compensated-joint")
              and min(s.sizes) >= STRONG]
    # an out-of-library effect left unexplained is right, and leaves its residual on purpose
    right = [s for s in scores if s.category in ("exact", "ambiguous-ok") and s.truth
             and s.family != "out-of-library"]
    controls = [s for s in scores if not s.truth]
    alarms = [s for s in controls if s.category == "false-alarm"]
    long_times = {s.case: s.seconds for s in scores if s.family == "long-control"}
    sides: dict[str, int] = {}
    for s in scores:
        for x in s.sides:
            sides[x] = sides.get(x, 0) + 1
    errors: dict[str, list[float]] = {}
    for s in scores:
        for kind, true, got in s.parameters:
            errors.setdefault(kind, []).append(abs(got - true) / max(abs(true), 1e-300))
    exact_share = (sum(s.category in ("exact", "ambiguous-ok") for s in strong) / len(strong)
                   if strong else math.nan)
    residuals = [s.residual_sigma for s in right]
    worst = max(residuals) if residuals else math.nan
    alarm_share = len(alarms) / len(controls) if controls else math.nan
    slowest = max(long_times.values()) if long_times else math.nan
    case_times = sorted({s.case: s.seconds for s in scores}.values())
    return {
        "groups": groups, "sides": sides,
        "parameter_errors": {k: {"n": len(v), "median": float(np.median(v)),
                                 "p90": float(np.percentile(v, 90))} for k, v in errors.items()},
        "exact_share_strong": exact_share, "strong_axes": len(strong),
        "false_alarm_share": alarm_share, "control_axes": len(controls),
        "control_floor_median": float(np.median([c.floor_sigma for c in controls]))
        if controls else math.nan,
        "control_floor_max": max((c.floor_sigma for c in controls), default=math.nan),
        "control_floor_e2_median": float(np.median([c.floor_e2_sigma for c in controls]))
        if controls else math.nan,
        "control_floor_e2_max": max((c.floor_e2_sigma for c in controls), default=math.nan),
        "false_alarms": [(s.case, s.machine, s.axis, s.reported, s.ambiguous, s.unexplained)
                         for s in alarms],
        "false_alarms_by_family": {f: f"{sum(s.family == f for s in alarms)} of "
                                      f"{sum(s.family == f for s in controls)}"
                                   for f in sorted({s.family for s in controls})},
        "residual_right_max": worst,
        "joint_excess": [(s.case, round(s.residual_sigma, 3), round(s.least_squares_sigma, 3))
                         for s in scores if s.family == "compensated-joint"],
        "residual_right_median": float(np.median(residuals)) if residuals else math.nan,
        "seconds_long_max": slowest, "long_cases": len(long_times),
        "seconds_median": float(np.median(case_times)) if case_times else math.nan,
        "targets": {"exact": exact_share >= TARGETS["exact"],
                    "false_alarms": alarm_share <= TARGETS["false_alarms"],
                    "residual": worst <= TARGETS["residual"],
                    "seconds": slowest < TARGETS["seconds"]},
    }


def print_report(scores: Sequence[AxisScore], result: Mapping[str, Any], cases: int,
                 wall: float) -> None:
    print(f"{cases} cases, {len(scores)} axes, {wall:.0f} s")
    head = f"{'axes':<22}{'n':>5}" + "".join(f"{c:>14}" for c in EFFECT_COLUMNS)
    print(head)
    for name in (f"effects >= {STRONG:g} sigma", f"some < {STRONG:g} sigma", "out of library",
                 "compensated joint"):
        g = result["groups"].get(name, {})
        n = sum(g.values())
        print(f"{name:<22}{n:>5}" + "".join(f"{g.get(c, 0):>14}" for c in EFFECT_COLUMNS))
    g = result["groups"].get("controls", {})
    print(f"{'controls':<22}{sum(g.values()):>5}{g.get('clean', 0):>14} clean"
          f"{g.get('false-alarm', 0):>9} false alarms")
    print("on controls, what no effect explains (model_floors), median / max in sigma: engine "
          f"tau_m interpolated {result['control_floor_median']:.2f} / "
          f"{result['control_floor_max']:.2f}, E2 at the samples "
          f"{result['control_floor_e2_median']:.2f} / {result['control_floor_e2_max']:.2f}")
    wrong = {}
    for s in scores:
        if s.truth and s.category not in ("exact", "ambiguous-ok"):
            for t in s.truth:
                wrong[t] = wrong.get(t, 0) + 1
    if wrong:
        print("truth effects on axes not right: " + ", ".join(
            f"{k} {v}" for k, v in sorted(wrong.items(), key=lambda x: -x[1])))
    sides = result["sides"]
    if sides:
        print("side of two-sided effects found: " + ", ".join(f"{k} {v}" for k, v in
                                                            sorted(sides.items())))
    if result["parameter_errors"]:
        print("relative parameter error on right answers (median / 90th percentile): " + ", ".join(
            f"{k} {100 * e['median']:.1f} / {100 * e['p90']:.1f} % (n={e['n']})"
            for k, e in sorted(result["parameter_errors"].items())))
    if result["joint_excess"]:
        print("compensated joint (Coulomb + viscous + offset), final residual vs least squares of "
              "the true shapes, sigma: " + ", ".join(f"{a:.3f}/{b:.3f}"
                                                    for _, a, b in result["joint_excess"]))
    r = result
    t = r["targets"]
    yes = {True: "met", False: "NOT met"}
    print(f"exactly right on effects >= {STRONG:g} sigma: {100 * r['exact_share_strong']:.1f} % of "
          f"{r['strong_axes']} axes (target >= {100 * TARGETS['exact']:.0f} %): {yes[t['exact']]}")
    print(f"false alarms on controls: {100 * r['false_alarm_share']:.1f} % of {r['control_axes']} "
          f"axes (target <= {100 * TARGETS['false_alarms']:.0f} %): {yes[t['false_alarms']]} ("
          + ", ".join(f"{f} {n}" for f, n in r["false_alarms_by_family"].items()) + ")")
    print(f"final residual on right answers: median {r['residual_right_median']:.3f} sigma, max "
          f"{r['residual_right_max']:.3f} sigma (target <= {TARGETS['residual']:g}): "
          f"{yes[t['residual']]}")
    print(f"time: median {r['seconds_median']:.2f} s per case; 3-axis {LONG_SAMPLES}-sample cases "
          f"({r['long_cases']}): max {r['seconds_long_max']:.2f} s (target < "
          f"{TARGETS['seconds']:g} s): {yes[t['seconds']]}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=240)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--quick", action="store_true", help="40 cases (a few minutes)")
    parser.add_argument("--smoke", action="store_true", help="the 3 cases of smoke() (seconds)")
    parser.add_argument("--json", metavar="OUT", help="write every axis score and the summary")
    args = parser.parse_args(argv)
    cases = 40 if args.quick else args.cases
    catalog, ms = setting()
    wall = time.perf_counter()
    scores: list[AxisScore] = []
    if args.smoke:
        runs = [(case, got) for case, got, _ in smoke(args.seed)]
        cases = len(runs)
    else:
        runs = ((case, run_case(case, ms, catalog)[0]) for case in plan(cases, args.seed, ms))
    for case, got in runs:
        scores.extend(got)
        bad = [f"{s.axis}:{s.category}" for s in got if s.category not in ("exact", "clean",
                                                                           "ambiguous-ok")]
        print(f"case {case.index:>3} {case.family:<15} {case.machine:<16} "
              f"{got[0].seconds:5.2f} s " + " ".join(bad), file=sys.stderr)
    wall = time.perf_counter() - wall
    result = summary(scores)
    print_report(scores, result, cases, wall)
    if args.json:
        Path(args.json).write_text(json.dumps({"summary": result,
                                               "axes": [asdict(s) for s in scores]}, indent=1,
                                              default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
