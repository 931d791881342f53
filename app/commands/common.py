"""Options the commands share: the cycle, the catalogue and the efficiency mode; how to read a
measured trace."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.defaults import DEFAULT_CATALOG, DEFAULT_CYCLE
from app.model.errors import KaplaneError


def add_study_arguments(parser: argparse.ArgumentParser) -> None:
    """--cycle, --catalog, --efficiency-mode, with the built-in default study."""
    parser.add_argument("--cycle", type=Path, default=None, metavar="PATH",
                        help="load cycle: CSV or YAML manifest (default: the paper's delta robot, "
                             "4 kg payload)")
    parser.add_argument("--catalog", type=Path, default=None, metavar="PATH",
                        help="catalogue YAML (default: catalogs/paper.yaml)")
    parser.add_argument("--efficiency-mode", choices=("power-flow", "paper"),
                        default="power-flow",
                        help="power-flow: 1/η while motoring, η_r while the load drives the motor "
                             "(E2, default); paper: 1/η throughout (eq. 19*)")


def load_inputs(args: argparse.Namespace):
    """The cycle and catalogue the arguments name (or the defaults), validated."""
    from app.model.catalog import load_catalog
    from app.model.cycle import load_cycle

    return (load_cycle(args.cycle or DEFAULT_CYCLE), load_catalog(args.catalog or DEFAULT_CATALOG))


def study_files(args: argparse.Namespace) -> tuple[Path, ...]:
    """The input files of a study run (the cycle and its manifest or CSV, the catalogue, a
    measured trace), which no output of the run may overwrite."""
    from app.model.cycle import cycle_files

    measured = getattr(args, "measured", None)
    return (*cycle_files(args.cycle or DEFAULT_CYCLE), Path(args.catalog or DEFAULT_CATALOG),
            *((measured,) if measured else ()))


def load_sizing(args: argparse.Namespace):
    """The engine's study of the inputs the arguments name."""
    from app.engine.study import size_study

    cycle, catalog = load_inputs(args)
    return size_study(cycle, catalog, args.efficiency_mode)


def check_range(value: float | None, option: str, low: float, high: float, what: str
                ) -> float | None:
    """An option's number when it lies in [low, high] (None stays None): argparse's `float`
    takes "nan", "inf" and 1e300, which no option means."""
    if value is not None and not low <= value <= high:
        raise KaplaneError(option, None, f"{what} from {low:g} to {high:g}", f"{value:g}")
    return value


def add_trace_arguments(parser: argparse.ArgumentParser) -> None:
    """--kt, --column, --unit: how to read a measured trace whose columns are not kaplane's."""
    parser.add_argument("--kt", action="append", default=[], metavar="[AXIS=]N*m/A",
                        help="torque constant for <axis>.current columns")
    parser.add_argument("--column", action="append", default=[], metavar="FILE=NAME",
                        help="read the file's column FILE as NAME (e.g. speed1=axis1.omega_m)")
    parser.add_argument("--unit", action="append", default=[], metavar="NAME=UNIT",
                        help="unit of a column when not SI (e.g. axis1.omega_m=rpm)")


def trace_reading(args: argparse.Namespace):
    """The `TraceReading` the trace options describe, checked."""
    from app.model.measurement import TraceReading

    return TraceReading(_pairs(args.column, "--column", "speed=x.omega_m"),
                        _pairs(args.unit, "--unit", "x.omega_m=rpm"), _torque_constants(args.kt))


def _pairs(items: list[str], option: str, example: str) -> dict[str, str]:
    out = {}
    for item in items:
        key, eq, value = item.partition("=")
        if not eq or not key or not value:
            raise KaplaneError(option, None, f"KEY=VALUE like {example}", f'"{item}"')
        out[key.strip()] = value.strip()
    return out


def _torque_constants(items: list[str]) -> float | dict[str, float] | None:
    if not items:
        return None
    single = [i for i in items if "=" not in i]
    try:
        if single:
            if len(items) > 1:
                raise KaplaneError("--kt", None, "one value, or one AXIS=VALUE per axis",
                                   str(items))
            return float(single[0])
        return {k: float(v) for k, v in _pairs(items, "--kt", "axis1=0.12").items()}
    except ValueError:
        raise KaplaneError("--kt", None, "a torque constant in N*m/A like 0.12",
                           str(items)) from None
