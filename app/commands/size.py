"""`kaplane size`: per axis the PDS and the best pairs as tables (rich), one JSON document, or
every pair streamed as JSON Lines or CSV."""

from __future__ import annotations

import argparse
import json
import math
import sys

from app.commands.common import add_study_arguments, load_inputs
from app.engine.export import SORTS
from app.engine.study import axis_makers
from app.model.errors import KaplaneError

SORT_HELP = ("order of the pairs within the feasible and the infeasible ones: margin = worst "
             "margin, largest first (default); size = smallest PDS first (rated torque), then "
             "smallest ratio; pds = catalogue order, then ratio; ratio = smallest ratio first, "
             "then catalogue order; rms, peak, speed = that margin, largest first")
FORMATS = ("text", "json", "jsonl", "csv")


def add_parser(sub) -> None:
    p = sub.add_parser("size", help="size every axis against a catalogue (tables, JSON, JSON "
                                    "Lines or CSV)",
                       description="Evaluate every PDS × transmission pair of every axis with the "
                                   "K-A plane method and print the feasible pairs first.")
    add_study_arguments(p)
    p.add_argument("--axis", action="append", metavar="NAME", help="only this axis (repeatable)")
    p.add_argument("--ideal", action="store_true",
                   help="ideal transmissions (η = 1, J_t = 0) instead of the catalogue's")
    p.add_argument("--feasible-only", action="store_true", help="list feasible pairs only")
    p.add_argument("--sort", choices=SORTS, default="margin", help=SORT_HELP)
    p.add_argument("--limit", type=_limit, default=20, metavar="N",
                   help="at most N pairs and N PDS per axis in the tables and in --json "
                        "(default 20; 0: all); --format jsonl and csv stream every pair")
    p.add_argument("--format", choices=FORMATS, default=None,
                   help="text tables (default), one JSON document (= --json), or every pair of "
                        "every axis as JSON Lines or CSV, one pair a line (docs/cli.md)")
    p.add_argument("--json", action="store_true", help="one JSON document on stdout (docs/cli.md)")
    p.set_defaults(run=run)


def _limit(text: str) -> int:
    """--limit: a count, 0 or more."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of pairs, found {text!r}")
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 (all) or more, found {value}")
    return value


def run(args: argparse.Namespace) -> int:
    if args.json and args.format not in (None, "json"):
        raise KaplaneError("--json", None, "--json alone or --format json",
                           f"--format {args.format} as well")
    output = "json" if args.json else args.format or "text"
    cycle, catalog = load_inputs(args)
    names = cycle.axis_names
    for name in args.axis or ():
        if name not in names:
            raise KaplaneError("--axis", None, "one of " + ", ".join(names), f'"{name}"')
    # each axis sized when its output is written and let go before the next: one axis's pair
    # tables in memory at a time
    axes = [make for name, make in zip(names, axis_makers(cycle, catalog, args.efficiency_mode,
                                                           only=args.ideal))
            if not args.axis or name in args.axis]
    if output == "json":
        from app.engine.export import sizing_document

        doc = sizing_document(cycle, catalog, args.efficiency_mode, axes, args.ideal,
                              args.feasible_only, args.sort, args.limit)
        json.dump(_clean(doc), sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
        return 0
    if output in ("jsonl", "csv"):
        from app.commands.size_stream import write_pairs

        sys.stdout.flush()
        write_pairs(sys.stdout.buffer, axes, args.ideal, args.feasible_only, args.sort, output)
        return 0
    from app.commands.size_tables import print_tables

    print_tables(cycle, catalog, args.efficiency_mode, axes, args.ideal, args.feasible_only,
                 args.sort, args.limit)
    return 0


def _clean(obj):
    """NaN and infinities become null: JSON has no such numbers."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj
