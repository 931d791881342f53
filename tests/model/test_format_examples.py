"""The example files of docs/formats.md, read by the real loaders (and the commands where cheap),
against figures worked out by hand from what the files say."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from app import PROJECT_ROOT
from app.cli import main
from app.model.catalog import PDS_FIELDS, TRANSMISSION_FIELDS, load_catalog
from app.model.cycle import load_cycle
from app.model.cycle_import import import_cycle, load_import_map
from app.model.measurement import load_trace

CYCLES = PROJECT_ROOT / "cycles" / "examples"
CATALOG = PROJECT_ROOT / "catalogs" / "examples" / "catalog.yaml"
DOCS = PROJECT_ROOT / "docs" / "formats.md"
RPM = 2 * math.pi / 60
#: The example SCARA's figures as docs/formats.md and the URDF's comment state them.
L1, M1, C1, IZZ1 = 0.325, 3.5, 0.2, 0.035      # upper arm: length, mass, centre, I_zz at centre
M2, C2, IZZ2 = 1.8, 0.1, 0.012                 # forearm
DAMPING, FRICTION = (0.5, 0.2), (1.5, 0.8)     # per joint, N*m*s/rad and N*m


def test_every_example_file_is_named_in_the_formats_doc():
    text = DOCS.read_text(encoding="utf-8")
    shipped = {p.relative_to(PROJECT_ROOT).as_posix()
               for folder in (CYCLES, CATALOG.parent) for p in folder.iterdir()}
    assert shipped == set(re.findall(r"(?:cycles|catalogs)/examples/[\w.-]+", text)) & shipped
    assert len(shipped) == 12


def test_example_catalogue_uses_every_field_with_its_units():
    cat = load_catalog(CATALOG)
    used_pds = set().union(*(p.raw for p in cat.pds))
    used_tr = set().union(*(t.raw for t in cat.transmissions))
    assert used_pds == PDS_FIELDS and used_tr == TRANSMISSION_FIELDS
    m400, m750, m200 = cat.pds
    assert m400.j_m == pytest.approx(0.49e-4) and m400.omega_max == pytest.approx(6000 * RPM)
    assert np.array(m400.torque_speed) == pytest.approx(
        np.array([[0, 4.46], [3500 * RPM, 4.46], [6000 * RPM, 2.0]]))
    assert m400.thermal_time_constant == pytest.approx(18 * 60) and m400.peak_time_limit == 3
    assert m750.omega_max == pytest.approx(100 * 2 * math.pi) and m750.tau_rated == 2.39
    assert (m200.j_m, m200.omega_max, m200.name) == (pytest.approx(0.26e-4), 628.3, "M200")
    p10, p20, _, b3 = cat.transmissions
    assert (p10.efficiency, p10.eta_r, p10.fits) == (pytest.approx(0.95), pytest.approx(0.92),
                                                     ("60", "80"))
    assert p20.fits == ("60",) and not p20.fits_frame("80") and b3.eta_r == 0.9
    assert p10.n1n == pytest.approx(3000 * RPM) and p10.t2n == 30


def test_example_cycle_reads_through_its_manifest():
    cycle = load_cycle(CYCLES / "indexing.csv")
    assert cycle.name == "indexing table" and cycle.meta == {"operator": "docs example"}
    assert cycle.period == 0.5 and cycle.t[-1] == 0.4 and cycle.warnings == ()
    table = cycle.axis("table")
    alpha = 2 * math.pi / 0.1                       # 60 rpm reached in 0.1 s
    assert table.omega.max() == pytest.approx(2 * math.pi)
    assert table.extras["dtau_dpayload"][0] == pytest.approx(0.06 * round(alpha, 3), rel=1e-4)
    # the wrapped period: the trapezoid over [0, 0.5] of tau² by hand, the table J = 0.45 kg*m**2
    # and 2 N*m friction while it turns (after t = 0, before t = 0.2)
    accel, brake = 0.45 * round(alpha, 3), -0.45 * round(alpha, 3)
    tau = np.array([accel] + [accel + 2] * 3 + [brake + 2] * 4 + [0.0] * 9)
    assert table.tau == pytest.approx(tau, abs=1e-3)
    steps = np.diff(np.append(cycle.t, 0.5))
    squares = np.append(table.tau, table.tau[0]) ** 2
    assert (cycle.weights * table.tau ** 2).sum() == pytest.approx(
        (0.5 * (squares[1:] + squares[:-1]) * steps).sum(), rel=1e-6)


def test_example_import_map_turns_the_export_into_the_cycle(tmp_path):
    mapping = load_import_map(CYCLES / "export-map.yaml")
    assert (mapping.period, mapping.resample) == (0.5, pytest.approx(200))
    cycle = import_cycle(CYCLES / "export.csv", mapping)
    table = cycle.axis("table")
    assert len(cycle.t) == 100 and cycle.t[0] == 0 and cycle.t[1] == pytest.approx(0.005)
    # 10 ms is 0.4 of the way from the export's rows at 1000 and 1025 ms (0 and 15 rpm)
    assert cycle.t[2] == pytest.approx(0.01) and table.omega[2] == pytest.approx(6 * RPM)
    # the export is the example cycle in other units and signs: on the new grid the torque is
    # the cycle's interpolated linearly, across the wrap from 0.4 s back to 0.5 s = 0 s too
    direct = load_cycle(CYCLES / "indexing.yaml")
    assert table.tau == pytest.approx(np.interp(cycle.t, direct.t, direct.axis("table").tau,
                                                period=0.5), abs=1e-9)
    assert main(["cycle", "import", str(CYCLES / "export.csv"), "--map",
                 str(CYCLES / "export-map.yaml"), "-o", str(tmp_path / "imported.csv")]) == 0
    assert load_cycle(tmp_path / "imported.csv").axis("table").tau == pytest.approx(table.tau)


def scara_torques(q, v, a):
    """τ of the horizontal two-link arm by the textbook closed form (no gravity about z axes)."""
    c, s = np.cos(q[:, 1]), np.sin(q[:, 1])
    m11 = IZZ1 + M1 * C1 ** 2 + IZZ2 + M2 * (L1 ** 2 + C2 ** 2 + 2 * L1 * C2 * c)
    m12 = IZZ2 + M2 * (C2 ** 2 + L1 * C2 * c)
    m22 = IZZ2 + M2 * C2 ** 2
    h = M2 * L1 * C2 * s
    tau1 = m11 * a[:, 0] + m12 * a[:, 1] - h * (2 * v[:, 0] * v[:, 1] + v[:, 1] ** 2)
    tau2 = m12 * a[:, 0] + m22 * a[:, 1] + h * v[:, 0] ** 2
    return np.column_stack((tau1, tau2))


def test_example_scara_and_trajectory_give_the_closed_form_torques(tmp_path, capsys):
    from app.mechanics.urdf import actuated_joints, load_joint_csv, load_robot, urdf_cycle

    robot = load_robot(CYCLES / "scara.urdf")
    joints = actuated_joints(robot)
    assert joints == ("shoulder", "elbow")
    traj = load_joint_csv(CYCLES / "scara-trajectory.csv", joints, 250.0)
    cycle = urdf_cycle(robot, traj)
    loss = np.array(DAMPING) * traj.v + np.array(FRICTION) * np.sign(traj.v)
    expected = scara_torques(traj.q, traj.v, traj.a) + loss
    for j, name in enumerate(joints):
        assert cycle.axis(name).tau == pytest.approx(expected[:, j], abs=1e-9)
        assert cycle.axis(name).tau_static == pytest.approx(loss[:, j], abs=1e-12)
    # the shipped cycle is what the README's command writes
    out = tmp_path / "scara.csv"
    assert main(["cycle", "urdf", str(CYCLES / "scara.urdf"), "--trajectory",
                 str(CYCLES / "scara-trajectory.csv"), "--rate", "250", "-o", str(out)]) == 0
    printed = capsys.readouterr().out.replace(str(out), "cycles/examples/scara.csv").strip()
    assert printed in (PROJECT_ROOT / "README.md").read_text(encoding="utf-8")
    shipped = load_cycle(CYCLES / "scara.yaml")
    assert shipped.period == 0.8 and len(shipped.t) == 201
    for name in joints:
        assert load_cycle(out).axis(name).tau == pytest.approx(shipped.axis(name).tau, abs=1e-12)


def test_example_trace_is_what_the_documented_synth_command_writes(tmp_path):
    # the command in docs/formats.md, run again: the same samples (its torques are quantised to
    # 0.001 N*m, so a last-digit difference of another machine may move one by a quantum)
    doc = (PROJECT_ROOT / "docs" / "formats.md").read_text(encoding="utf-8")
    command = re.search(r"kaplane (synth [^\n]*scara-trace\.csv)", doc).group(1).split()
    out = tmp_path / "trace.csv"
    words = [str(PROJECT_ROOT / w) if w.startswith(("cycles/", "catalogs/")) else w
             for w in command[:-1]]
    assert main([*words, str(out)]) == 0
    made, shipped = load_trace(out), load_trace(CYCLES / "scara-trace.csv")
    assert made.t == pytest.approx(shipped.t, abs=1e-12)
    for name in shipped.axis_names:
        assert made.axis(name).omega_m == pytest.approx(shipped.axis(name).omega_m, abs=1e-9)
        step = np.abs(made.axis(name).tau_m - shipped.axis(name).tau_m)
        assert np.max(step) <= 0.001 + 1e-12 and np.mean(step > 1e-12) < 0.01


def test_example_waypoints_stop_at_each_waypoint_in_degrees():
    from app.mechanics.urdf import actuated_joints, load_robot, load_waypoints

    joints = actuated_joints(load_robot(CYCLES / "scara.urdf"))
    traj = load_waypoints(CYCLES / "scara-waypoints.yaml", joints, 1000.0)
    assert traj.t[-1] == pytest.approx(0.9)
    for time, q in ((0.0, (-40, 70)), (0.35, (40, -70)), (0.65, (0, 90))):
        k = int(round(time * 1000))
        assert traj.q[k] == pytest.approx(np.radians(q)) and traj.v[k] == pytest.approx(0)


def test_example_trace_and_study_diagnose_the_hidden_friction():
    from app.diagnose.study import added_ids, diagnose, load_study

    trace = load_trace(CYCLES / "scara-trace.csv")
    assert trace.axis_names == ("shoulder", "elbow") and len(trace.t) == 1200
    assert trace.sample_rate == pytest.approx(500)
    study = load_study(CYCLES / "scara.study.yaml")
    catalog = load_catalog(CYCLES / study["catalog"])
    assert load_catalog(CATALOG).pds == catalog.pds
    cycle = load_cycle(CYCLES / study["cycle"])
    assert (CYCLES / study["measured"]).resolve() == (CYCLES / "scara-trace.csv").resolve()
    added = added_ids(study)
    # synth hides it at the motor shaft (its default side), where the saved fit placed it
    assert added == {"shoulder": ("coulomb@motor",), "elbow": ("coulomb@motor",)}
    result = diagnose(cycle, catalog, study["pds"], study["transmission"], trace, added)
    for axis in result.axes:
        (fitted,) = axis.result.added
        saved = study["added"][axis.axis][0]["params"]["F_c"]
        # the trace hides F_c = 0.05 N*m (its header): the saved fit and a new one find it
        assert abs(saved["value"] - 0.05) < saved["uncertainty"]
        assert abs(fitted.params["F_c"].value - 0.05) < fitted.params["F_c"].uncertainty
