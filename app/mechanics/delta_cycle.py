"""The reference work cycle of the linear delta (paper §3.2, Table 1) and its load cycles.

Four pick-and-place moves close a loop. Each move leaves its point vertically, crosses
horizontally at a safe height and comes down vertically onto the next point, along one cubic
B-spline (C², so the acceleration is continuous) whose first, middle and last spans are exactly
straight; a 3-4-5 polynomial time law runs along it (a jerk-limited S-curve by default), so the platform rests at each point.
Table 1 prints points as (lateral, along-rail, vertical); eq. (43) puts the rails along x, so
a printed (a, b, c) is the platform point (x, y, z) = (b, a, c).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.interpolate import BSpline

from app.mechanics.delta import DeltaLoads, DeltaModel, DeltaParameters
from app.mechanics.motion import Move, sample_times
from app.model.cycle import LoadCycle, build_cycle

#: Table 1: type, duration T_a (s), P_0 and P_f as printed (lateral; along-rail; vertical), m.
TABLE1 = (
    ("place", 0.97, (0.100, 1.200, -0.150), (-0.100, 0.500, -0.150)),
    ("pick", 0.98, (-0.100, 0.500, -0.150), (0.025, 0.750, -0.150)),
    ("place", 0.90, (0.025, 0.750, -0.150), (0.050, 0.500, -0.150)),
    ("pick", 1.08, (0.050, 0.500, -0.150), (0.100, 1.200, -0.150)),
)
AXES = ("axis1", "axis2", "axis3")


def table_point(printed: tuple[float, float, float]) -> np.ndarray:
    """A Table 1 point (lateral, along-rail, vertical) in the frame of eq. (43): (x, y, z)."""
    lateral, along, vertical = printed
    return np.array([along, lateral, vertical])


@dataclass(frozen=True)
class PathChoices:
    """The path details the paper leaves out: lift height and how the corners are rounded.

    `lift` is the height of the crossing above the pick/place points; `blend` is how far along
    the crossing the rounded corner reaches (control points at lift and lift + blend). The
    time law runs the path parameter from 0 to 1 in each move (a law of `motion.py`).
    """

    lift: float = 0.05
    blend: float = 0.05
    law: str = "s-curve"
    accel_fraction: float = 0.3
    jerk_fraction: float = 0.5

    def time_law(self, duration: float) -> Move:
        """The move of the path parameter over one Table 1 move."""
        return Move(duration, 1.0, self.law, {"accel_fraction": self.accel_fraction,
                                              "jerk_fraction": self.jerk_fraction})


def move_path(p0: np.ndarray, p1: np.ndarray, choices: PathChoices) -> BSpline:
    """Cubic B-spline p(u), u ∈ [0, 1], from p0 up, across and down to p1.

    Control points: four on the vertical above p0, four on the crossing, four on the vertical
    above p1 (sharing the corners), so spans 1, 4 and 7 are exactly straight. Knot spacing
    follows the control legs so the parameter runs about evenly along the path.
    """
    up = np.array([0.0, 0.0, choices.lift])
    across = p1 - p0
    d = across / np.linalg.norm(across)
    ctrl = np.array([p0, p0 + up / 3, p0 + 2 * up / 3, p0 + up, p0 + up + choices.blend * d,
                     p1 + up - choices.blend * d, p1 + up, p1 + 2 * up / 3, p1 + up / 3, p1])
    legs = np.linalg.norm(np.diff(ctrl, axis=0), axis=1)
    spans = legs[1:-1]                      # span k is shaped mostly by the leg between ctrl k+1, k+2
    inner = np.cumsum(spans)[:-1] / spans.sum()
    knots = np.concatenate(([0.0] * 4, inner, [1.0] * 4))
    return BSpline(knots, ctrl, 3)


@dataclass(frozen=True)
class WorkCycle:
    """The closed loop of moves: platform p(t), ṗ, p̈ at any time of the period."""

    paths: tuple[BSpline, ...]
    durations: tuple[float, ...]
    choices: PathChoices

    @property
    def period(self) -> float:
        return float(sum(self.durations))

    def platform(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """p, ṗ, p̈ (N, 3) at times t in [0, period] (chain rule through the 3-4-5 law)."""
        t = np.asarray(t, dtype=float)
        ends = np.cumsum(self.durations)
        which = np.minimum(np.searchsorted(ends, t, side="right"), len(self.paths) - 1)
        p, pd, pdd = (np.empty((len(t), 3)) for _ in range(3))
        start = 0.0
        for k, (path, T) in enumerate(zip(self.paths, self.durations)):
            sel = which == k
            tau = np.clip((t[sel] - start) / T, 0.0, 1.0)
            s, ds, dds = self.choices.time_law(T).normalised(tau)
            c1, c2 = path.derivative(1)(s), path.derivative(2)(s)
            p[sel] = path(s)
            pd[sel] = c1 * (ds / T)[:, None]
            pdd[sel] = c2 * ((ds / T) ** 2)[:, None] + c1 * (dds / T ** 2)[:, None]
            start += T
        return p, pd, pdd


def reference_cycle(choices: PathChoices = PathChoices()) -> WorkCycle:
    """The Table 1 loop with the given path choices."""
    paths = tuple(move_path(table_point(a), table_point(b), choices) for _, _, a, b in TABLE1)
    return WorkCycle(paths, tuple(T for _, T, _, _ in TABLE1), choices)


def delta_loads(params: DeltaParameters = DeltaParameters(), choices: PathChoices = PathChoices(),
                rate: float = 1000.0, payload: float = 0.0) -> DeltaLoads:
    """Pulley loads along the reference cycle for one payload (kg), sampled at `rate` Hz."""
    work = reference_cycle(choices)
    t = sample_times(work.period, rate)
    return DeltaModel(params, payload).loads(t, *work.platform(t), origin="Table 1 work cycle")


def delta_cycle(payload: float, params: DeltaParameters = DeltaParameters(),
                choices: PathChoices = PathChoices(), rate: float = 1000.0,
                command: str = "", base: DeltaLoads | None = None) -> LoadCycle:
    """The load cycle for a payload: τ = τ(0 kg) + m ∂τ/∂m (exact: τ is affine in the payload).

    `base` is the zero-payload result when already computed (to reuse it across payloads).
    """
    loads = base if base is not None else delta_loads(params, choices, rate, 0.0)
    columns: dict[str, np.ndarray] = {}
    for j, axis in enumerate(AXES):
        columns[f"{axis}.omega"] = loads.omega[:, j]
        columns[f"{axis}.alpha"] = loads.alpha[:, j]
        columns[f"{axis}.tau"] = loads.tau[:, j] + payload * loads.dtau_dpayload[:, j]
        columns[f"{axis}.tau_static"] = loads.tau_static[:, j] + payload * loads.dstatic_dpayload[:, j]
        columns[f"{axis}.dtau_dpayload"] = loads.dtau_dpayload[:, j]
    cycle = build_cycle(f"delta-payload-{payload:g}kg", loads.t, columns,
                        description=f"Linear delta robot of Righettini et al. (Machines 2022, §3), "
                                    f"Table 1 work cycle, payload {payload:g} kg",
                        cycle_source=command)
    return replace(cycle, meta=manifest_meta(cycle, loads, payload, params, choices, rate))


def manifest_meta(cycle: LoadCycle, loads: DeltaLoads, payload: float, params: DeltaParameters,
                  choices: PathChoices, rate: float) -> dict:
    """Every modelling choice of a delta cycle, for the manifest (how it sizes against the
    paper's Table 3 is a study of it: app/studies/delta_table3.py)."""
    return {
        "payload": f"{payload:g} kg",
        "sample_rate": f"{rate:g} Hz",
        "axes": {
            "axis1": "central rail, y = 0 (eq. 43)",
            "axis2": f"rail at y = -l_r = {-params.rail_spacing:g} m",
            "axis3": f"rail at y = +l_r = {params.rail_spacing:g} m",
            "central": "axis1",
            "columns": "omega, alpha at the actuated pulley (rad/s, rad/s^2); tau total pulley "
                       "torque (N m, eq. 52); tau_static its non-inertial part (gravity and viscous friction); "
                       "dtau_dpayload = d tau / d m_payload (N m/kg, exact: tau is affine in it)",
        },
        "robot": {
            "rail_spacing": f"{params.rail_spacing:g} m",
            "link_length": f"{params.link_length:g} m",
            "masses": {"truck": f"{params.truck_mass:g} kg", "link": f"{params.link_mass:g} kg",
                       "platform": f"{params.platform_mass:g} kg"},
            "link_inertia": f"{params.link_inertia:.6g} kg m^2 about the transverse axes, 0 about "
                            "the rod (eq. 53)",
            "gravity": f"{params.gravity:g} m/s^2, along -z",
            "pulley_radius": f"{params.pulley_radius:g} m (choice: brings M_v near Table 3)",
            "viscous_friction": f"{params.viscous:g} N m s/rad per pulley (F of eq. 52)",
            "joint_offsets": [list(o) for o in params.joint_offsets],
            "joint_offsets_why": "all links meet at the platform centre; offsets that keep the "
                                 "links parallel in y make the mechanism singular everywhere",
            "assembly_branch": list(params.branch),
            "assembly_branch_why": "truck j at x = c_jx + sigma_j sqrt(...): the central truck "
                                   "ahead of the platform, the outer two behind, the "
                                   "well-conditioned branch (all on one side gives nearly "
                                   "coplanar links)",
            "min_link_volume": round(float(loads.link_volume.min()), 4),
            "truck_range": [[round(float(v), 4) for v in loads.trucks.min(axis=0)],
                            [round(float(v), 4) for v in loads.trucks.max(axis=0)]],
            "model": "Pinocchio tree (trucks PX, universal joints RZ-RY, translating platform) "
                     "with loop closures by the tips' Jacobians; truck forces by virtual power",
        },
        "work_cycle": {
            "table1_mapping": "printed (lateral, along-rail, vertical) = (y, x, z)",
            "moves": [{"type": kind, "duration": f"{T:g} s", "from": list(a), "to": list(b)}
                      for kind, T, a, b in TABLE1],
            "period": f"{cycle.period:g} s",
            "lift": f"{choices.lift:g} m (crossing height above the pick/place points, a choice)",
            "corner_blend": f"{choices.blend:g} m",
            "path": "cubic B-spline per move, straight vertical departure and approach and a "
                    "straight horizontal crossing, C2 (continuous acceleration)",
            "time_law": f"{choices.law}, accel_fraction {choices.accel_fraction:g}, jerk_fraction "
                        f"{choices.jerk_fraction:g}; rest at each pick/place point",
        },
    }
