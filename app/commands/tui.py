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


def run(args: argparse.Namespace) -> int:
    from app.defaults import DEFAULT_CATALOG, default_cycles
    from app.tui.app import KaplaneApp

    cycles, start = (args.cycle, 0) if args.cycle else default_cycles()
    reading = trace_reading(args)  # bad options fail here, before the screen opens
    KaplaneApp(cycles, args.catalog or DEFAULT_CATALOG, args.efficiency_mode, start,
               args.measured, reading).run()
    return 0
