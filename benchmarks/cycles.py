"""Cycle generation speed: the delta robot (1 kHz, all three payloads; 10 kHz) and a URDF robot.

The delta route computes the zero-payload loads once with Pinocchio and gets every payload from
the exact affine term; the brute force runs the full Pinocchio model once per payload. Both are
timed, compared sample by sample, and their ratio printed; so is the per-sample cost of the
dynamics. Target: the 1 kHz delta cycle, all three payloads, in under 2 s.
Run: python benchmarks/cycles.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from app.mechanics.delta import DeltaModel, DeltaParameters  # noqa: E402
from app.mechanics.delta_cycle import delta_cycle, delta_loads, reference_cycle  # noqa: E402
from app.studies.delta_table3 import with_table3_comparison  # noqa: E402
from app.mechanics.motion import sample_times  # noqa: E402
from app.mechanics.urdf import (Payload, actuated_joints, example_robot_path,  # noqa: E402
                                load_robot, spline_trajectory, urdf_cycle)

PAYLOADS = (0.0, 2.0, 4.0)


def timed(fn, *args, **kwargs):
    start = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - start


def delta_all_payloads(rate: float):
    """The command's route: one Pinocchio pass, then each payload's cycle with its manifest."""
    base = delta_loads(rate=rate)
    return [with_table3_comparison(delta_cycle(m, rate=rate, base=base)) for m in PAYLOADS]


def delta_brute_force(rate: float):
    """One full Pinocchio pass per payload (the platform mass changed in the model)."""
    work = reference_cycle()
    t = sample_times(work.period, rate)
    motion = work.platform(t)
    return [DeltaModel(DeltaParameters(), m).loads(t, *motion) for m in PAYLOADS]


def main() -> None:
    delta_cycle(4.0, rate=100.0)                        # warm up: imports, pint registry
    cycles, fast = timed(delta_all_payloads, 1000.0)
    brute, slow = timed(delta_brute_force, 1000.0)
    worst = max(float(np.max(np.abs(c.axis(f"axis{j + 1}").tau - b.tau[:, j])))
                for c, b in zip(cycles, brute) for j in range(3))
    n = len(cycles[0].t)
    print(f"delta 1 kHz, payloads 0/2/4 kg ({n} samples each), with manifests: {fast:.3f} s "
          f"(target < 2 s: {'met' if fast < 2 else 'MISSED'})")
    print(f"  brute force (a Pinocchio pass per payload): {slow:.3f} s, ratio {slow / fast:.1f}x, "
          f"largest torque difference {worst:.2e} N m")
    loads, one = timed(delta_loads, rate=1000.0)
    print(f"  dynamics per sample (kinematics, closures, RNEA, gravity): {1e6 * one / n:.1f} us")
    big, ten = timed(delta_cycle, 4.0, rate=10000.0)
    print(f"delta 10 kHz, 4 kg ({len(big.t)} samples): {ten:.3f} s, {1e6 * ten / len(big.t):.1f} us"
          f"/sample")

    path = example_robot_path("ur_description/urdf/ur5_robot.urdf")
    frame = "tool0"
    if path is None:
        path, frame = Path(__file__).resolve().parent.parent / "tests/data/two_link_arm.urdf", "tool"
    model = load_robot(path)
    points = np.linspace(-0.8, 0.8, 4 * model.nv).reshape(4, model.nv)
    times = np.array([0.0, 0.8, 1.7, 2.7, 3.5])
    traj = spline_trajectory(times, np.vstack([points, points[:1]]), actuated_joints(model), 1000.0)
    cycle, urdf_time = timed(urdf_cycle, model, traj, Payload(3.0, frame))
    print(f"URDF {model.name} ({model.nv} joints), 1 kHz spline, 3 kg payload ({len(cycle.t)} "
          f"samples): {urdf_time:.3f} s, {1e6 * urdf_time / len(cycle.t):.1f} us/sample "
          f"(two RNEA + gravity passes)")


if __name__ == "__main__":
    main()
