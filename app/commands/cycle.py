"""`kaplane cycle`: make load cycles from mechanics (delta robot, single axes, URDF) or imports.

Every file written records in its header and manifest the command that regenerates it.
"""

from __future__ import annotations

import argparse
import shlex
from pathlib import Path

from app import PROJECT_ROOT
from app.mechanics.delta import DeltaParameters
from app.model.errors import KaplaneError


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("cycle", help="make a load cycle from a mechanism, a URDF "
                                   "robot or another program's export",
                                   description=__doc__.splitlines()[0])
    kinds = parser.add_subparsers(dest="kind", metavar="KIND", required=True)

    delta = kinds.add_parser("delta", help="the paper's linear delta robot on the Table 1 cycle")
    delta.add_argument("--payload", type=float, nargs="+", default=[4.0], metavar="KG",
                       help="payload mass(es) on the platform, kg (default 4)")
    delta.add_argument("--pulley-radius", type=float, default=None, metavar="M",
                       help="radius R_p of the actuated pulleys, m "
                       f"(default {DeltaParameters.pulley_radius:g})")
    delta.add_argument("--lift", type=float, default=None, metavar="M",
                       help="height of the crossing above the pick/place points, m (default 0.05)")
    delta.add_argument("--viscous", type=float, default=None, metavar="N*m*s/rad",
                       help="viscous friction F at each pulley (eq. 52; default 0)")
    delta.add_argument("--rate", type=float, default=1000.0, metavar="HZ",
                       help="sample rate, Hz (default 1000)")
    delta.add_argument("-o", "--output", default="cycles", metavar="PATH",
                       help="a .csv file (one payload) or a folder for delta-payload-<m>kg.csv")
    delta.set_defaults(run=run_delta)

    axis = kinds.add_parser("axis", help="a single-axis mechanism described in YAML")
    axis.add_argument("spec", help="the mechanism and motion spec (see cycles/specs/)")
    axis.add_argument("-o", "--output", required=True, metavar="CSV", help="the cycle file to write")
    axis.set_defaults(run=run_axis)

    urdf = kinds.add_parser("urdf", help="a URDF robot along a joint trajectory (Pinocchio RNEA)")
    urdf.add_argument("robot", help="the URDF file")
    path = urdf.add_mutually_exclusive_group(required=True)
    path.add_argument("--trajectory", metavar="CSV",
                      help="joint positions: t and a column per joint (rad or m), closed period "
                      "(docs/formats.md)")
    path.add_argument("--waypoints", metavar="YAML",
                      help="waypoints {q: [...], time: ...}, spline or rest-to-rest")
    urdf.add_argument("--payload", type=float, default=None, metavar="KG", help="payload mass")
    urdf.add_argument("--payload-frame", default=None, metavar="FRAME",
                      help="the frame carrying the payload (e.g. tool0)")
    urdf.add_argument("--payload-offset", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                      metavar=("X", "Y", "Z"), help="payload centre in the frame's axes, m")
    urdf.add_argument("--rate", type=float, default=1000.0, metavar="HZ", help="sample rate")
    urdf.add_argument("-o", "--output", required=True, metavar="CSV", help="the cycle file to write")
    urdf.set_defaults(run=run_urdf)

    imp = kinds.add_parser("import", help="another program's CSV export, columns mapped onto a cycle")
    imp.add_argument("source", help="the exported CSV (any column names and units)")
    how = imp.add_mutually_exclusive_group(required=True)
    how.add_argument("--map", metavar="YAML", help="the column mapping (format: docs/formats.md)")
    how.add_argument("--col", action="append", metavar="TARGET=SOURCE[@UNIT]",
                     help="one mapped column, e.g. t=Time@ms or axis1.omega=n1@rpm (repeat)")
    imp.add_argument("--resample", type=float, default=None, metavar="HZ",
                     help="interpolate onto a uniform grid at this rate, Hz (at most "
                          "2,000,000 samples)")
    imp.add_argument("--period", type=float, default=None, metavar="S",
                     help="the cycle period, s, when longer than the samples' span")
    imp.add_argument("-o", "--output", required=True, metavar="CSV", help="the cycle file to write")
    imp.set_defaults(run=run_import)


def _display(path: Path) -> str:
    """A path as written in provenance: relative to the project when inside it."""
    try:
        return str(path.resolve().relative_to(PROJECT_ROOT))
    except ValueError:
        return str(path)


def _targets(output: str, names: list[str]) -> list[Path]:
    out = Path(output)
    if out.suffix.lower() == ".csv":
        if len(names) != 1:
            raise KaplaneError("-o", output, "a folder when several payloads are asked for",
                               "a .csv file")
        return [out]
    return [out / f"{name}.csv" for name in names]


def _override(obj, name: str, value: float | None, flag: str, words: list[str]):
    """`obj` with field `name` set to an option's value when it was given (recorded in `words`)."""
    if value is None:
        return obj
    from dataclasses import replace

    words += [flag, f"{value:g}"]
    return replace(obj, **{name: value})


def run_delta(args: argparse.Namespace) -> int:
    from app.mechanics.delta import DeltaParameters
    from app.mechanics.delta_cycle import PathChoices, delta_cycle, delta_loads
    from app.studies.delta_table3 import with_table3_comparison

    options: list[str] = []
    params = _override(DeltaParameters(), "pulley_radius", args.pulley_radius, "--pulley-radius",
                       options)
    params = _override(params, "viscous", args.viscous, "--viscous", options)
    choices = _override(PathChoices(), "lift", args.lift, "--lift", options)
    names = [f"delta-payload-{m:g}kg" for m in args.payload]
    targets = _targets(args.output, names)
    base = delta_loads(params, choices, args.rate)
    for payload, target in zip(args.payload, targets):
        command = _command("delta", "--payload", f"{payload:g}", *options, "--rate",
                           f"{args.rate:g}", str(target))
        _write(with_table3_comparison(delta_cycle(payload, params, choices, args.rate,
                                                  command=command, base=base)), target)
    return 0


def run_axis(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from app.mechanics.axes import axis_cycle, load_axis_spec

    spec = replace(load_axis_spec(args.spec), source=_display(Path(args.spec)))
    return _write(axis_cycle(spec, command=_command("axis", spec.source, args.output)),
                  Path(args.output), (args.spec,))


def _command(kind: str, *words: str) -> str:
    """The command line that regenerates a file (its last word is the output path)."""
    return shlex.join(["kaplane", "cycle", kind, *words[:-1], "-o", _display(Path(words[-1]))])


def _write(cycle, target: Path, inputs: tuple = ()) -> int:
    """Write a cycle with its provenance as the CSV header, and say so; neither file of the
    pair may be one of the command's `inputs`."""
    from app.model.cycle import write_cycle
    from app.model.files import refuse_inputs

    refuse_inputs((target, target.with_suffix(".yaml")), inputs)
    write_cycle(cycle, target, header=f"{cycle.description}\nRegenerate: {cycle.source}")
    print(f"wrote {_display(target)} ({len(cycle.t)} samples, period {cycle.period:g} s)")
    return 0


def run_urdf(args: argparse.Namespace) -> int:
    from app.mechanics.urdf import (Payload, actuated_joints, load_joint_csv, load_robot,
                                    load_waypoints, urdf_cycle)

    model = load_robot(args.robot)
    joints = actuated_joints(model)
    source = args.trajectory or args.waypoints
    loader = load_joint_csv if args.trajectory else load_waypoints
    traj = loader(source, joints, args.rate)
    words = [_display(Path(args.robot)), "--trajectory" if args.trajectory else "--waypoints",
             _display(Path(source))]
    payload = None
    if (args.payload is None) != (args.payload_frame is None):
        raise KaplaneError("--payload", None, "both --payload and --payload-frame, or neither")
    if args.payload is not None:
        payload = Payload(args.payload, args.payload_frame, tuple(args.payload_offset))
        words += ["--payload", f"{args.payload:g}", "--payload-frame", args.payload_frame,
                  "--payload-offset", *(f"{x:g}" for x in args.payload_offset)]
    command = _command("urdf", *words, "--rate", f"{args.rate:g}", args.output)
    cycle = urdf_cycle(model, traj, payload, name=Path(args.output).stem,
                       description=f"{model.name} along {Path(source).name}", command=command,
                       origin=source)
    return _write(cycle, Path(args.output), (args.robot, source))


def run_import(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from app.commands.common import check_range
    from app.model.cycle_import import ImportMap, import_cycle, load_import_map, parse_column_option

    if args.map:
        mapping = load_import_map(args.map)
        words = ["--map", _display(Path(args.map))]
    else:
        cols = [parse_column_option(text) for text in args.col]
        times = [c for c in cols if c.target == "t"]
        if len(times) != 1:
            raise KaplaneError("--col", None, "exactly one time column, e.g. --col t=Time@ms",
                               f"{len(times)}")
        mapping = ImportMap(times[0], tuple(c for c in cols if c.target != "t"), origin="--col")
        words = [w for text in args.col for w in ("--col", text)]
    check_range(args.resample, "--resample", 1e-6, 1e9, "a rate in Hz")
    check_range(args.period, "--period", 1e-6, 1e9, "a period in s")
    if args.resample is not None:
        mapping = replace(mapping, resample_origin="--resample")
    mapping = _override(mapping, "resample", args.resample, "--resample", words)
    mapping = _override(mapping, "period", args.period, "--period", words)
    command = _command("import", _display(Path(args.source)), *words, args.output)
    return _write(import_cycle(args.source, mapping, Path(args.output).stem, command),
                  Path(args.output), (args.source, args.map))
