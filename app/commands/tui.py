"""`kaplane tui`: the terminal application (also what bare `kaplane` opens, on the default study)."""

from __future__ import annotations

import argparse

from app.commands.common import add_trace_arguments, trace_reading


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("tui", help="the terminal application (the default command)",
                              description="Open the keyboard-driven terminal application on a "
                                          "study: one or more load cycles and a catalogue.")
    p.add_argument("--cycle", action="append", metavar="PATH",
                   help="a load cycle (CSV or YAML manifest); repeat for variants, e.g. payloads "
                        "(default: the delta robot, 0/2/4 kg, starting on 4 kg)")
    p.add_argument("--catalog", metavar="PATH", help="the catalogue (default: catalogs/paper.yaml)")
    p.add_argument("--efficiency-mode", choices=("power-flow", "paper"), default="power-flow",
                   help="power-flow: η forward, η_r when the load drives the motor (E2); paper: "
                        "1/η throughout (eq. 19*)")
    p.add_argument("--measured", metavar="CSV",
                   help="open the model-vs-measurement screen on this drive trace (the best pair "
                        "of the first axis; docs/cli-diagnose.md)")
    add_trace_arguments(p)
    p.set_defaults(run=run)


def check_named_files(args: argparse.Namespace, reading) -> None:
    """Load every file named on the command line once, so that a bad one is the one-line error
    of the other commands (exit 2) before the screen opens, not a dialog on a half-built app."""
    from app.model.catalog import load_catalog
    from app.model.cycle import load_cycle

    for path in args.cycle or ():
        load_cycle(path)
    if args.catalog:
        load_catalog(args.catalog)
    if args.measured:
        reading.load(args.measured)


def run(args: argparse.Namespace) -> int:
    from app.defaults import DEFAULT_CATALOG, default_cycles

    cycles, start = (args.cycle, 0) if args.cycle else default_cycles()
    reading = trace_reading(args)  # bad options fail here, before the screen opens
    check_named_files(args, reading)
    from app.tui.app import KaplaneApp

    KaplaneApp(cycles, args.catalog or DEFAULT_CATALOG, args.efficiency_mode, start,
               args.measured, reading).run()
    return 0
