"""`kaplane tui`: the terminal application (also what bare `kaplane` opens, on the default study)."""

from __future__ import annotations

import argparse

from app.commands.common import add_trace_arguments, trace_reading
from app.model.errors import KaplaneError, shorten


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
                   help="open the model-vs-measurement screen on this drive trace, for the pair "
                        "it was recorded on (a `kaplane synth` header), else the first axis's "
                        "best pair (docs/cli-diagnose.md)")
    p.add_argument("--pds", metavar="ID", help="with --measured: diagnose the trace for this PDS "
                   "(overrides the trace's header)")
    p.add_argument("--transmission", metavar="ID", help="with --measured: ... and this "
                   "transmission")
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


def measured_pair(args: argparse.Namespace, catalog_path) -> tuple[str, str] | None:
    """The pair the trace is diagnosed for: --pds/--transmission, else what its header records
    (None: neither, the screen takes the axis's best); ids checked against the catalogue."""
    from app.model.catalog import load_catalog
    from app.model.measurement import recorded_pair

    given = (args.pds, args.transmission)
    if not args.measured:
        if any(given):
            raise KaplaneError("--pds/--transmission", None, "--measured too (they choose the "
                               "pair a trace is diagnosed for)", "no --measured")
        return None
    recorded = recorded_pair(args.measured)
    if recorded is None and not all(given):
        if any(given):
            raise KaplaneError("--pds/--transmission", None, "both (the trace's header records "
                               "no pair)", "only " + ("--pds" if args.pds else "--transmission"))
        return None
    pair = (args.pds or recorded[0], args.transmission or recorded[1])
    catalog = load_catalog(catalog_path)
    for option, entries, wanted, chosen in (("--pds", catalog.pds, pair[0], args.pds),
                                            ("--transmission", catalog.transmissions, pair[1],
                                             args.transmission)):
        known = ", ".join(e.id for e in entries)
        if wanted not in {e.id for e in entries}:
            if chosen:
                raise KaplaneError(str(catalog_path), option, f"one of {known}", shorten(wanted))
            raise KaplaneError(str(args.measured), f"header ({option[2:]} recorded)",
                               f"one of {catalog_path}'s ({known}), or {option}", shorten(wanted))
    return pair


def run(args: argparse.Namespace) -> int:
    from app.defaults import DEFAULT_CATALOG, default_cycles

    cycles, start = (args.cycle, 0) if args.cycle else default_cycles()
    reading = trace_reading(args)  # bad options fail here, before the screen opens
    check_named_files(args, reading)
    catalog = args.catalog or DEFAULT_CATALOG
    pair = measured_pair(args, catalog)
    from app.tui.app import KaplaneApp

    KaplaneApp(cycles, catalog, args.efficiency_mode, start, args.measured, reading,
               pair).run()
    return 0
