"""`kaplane plot KIND -o file.png`: one of the paper's figures of a study, as PNG, SVG or PDF."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.commands.common import add_study_arguments, check_range

KINDS = {
    "ka": "the K-A plane, RMS and peak panels (paper Figs 2, 17)",
    "ratios": "the catalogue ratios of one PDS on every axis (Fig. 18)",
    "ideal": "ideal vs real transmission of one pair on every axis (Fig. 19)",
    "payload": "driven-equipment curves per payload, dynamic-only dashed (Figs 14-16)",
    "inertia": "motor and gearbox inertia torques next to the load torque (Figs 20-22)",
    "time": "time-domain validation |τ_m(t)|, ω_m(t) of the chosen pair (Fig. 23)",
    "cycle": "the load cycle: ω_l, α_l, τ_l per axis (Figs 10-13)",
}
#: The resolutions a PNG may ask for: from a thumbnail to print quality (a 1e6 dpi A4 figure
#: would be terabytes).
DPI_RANGE = (10.0, 600.0)
#: The payload cycles of the paper's Figs 14-16, compared when no --cycles are given.
PAYLOAD_CYCLES = ("delta-payload-0kg.yaml", "delta-payload-2kg.yaml", "delta-payload-4kg.yaml")


def add_parser(sub) -> None:
    p = sub.add_parser("plot", help="draw one of the paper's figures to PNG, SVG or PDF",
                       description="Draw a figure of the study. KIND is one of:\n" +
                       "\n".join(f"  {k:<8} {v}" for k, v in KINDS.items()),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("kind", choices=tuple(KINDS), metavar="KIND",
                   help="one of " + ", ".join(KINDS))
    add_study_arguments(p)
    p.add_argument("--cycles", type=Path, nargs="+", metavar="PATH",
                   help="payload: the cycles to compare, one column each (default: the delta "
                        "robot at 0, 2 and 4 kg; with --cycle alone, that cycle)")
    p.add_argument("--axis", action="append", metavar="NAME",
                   help="only this axis (repeatable; ka: one figure row per axis, without "
                        "--axis and --pds all axes share one RMS and one peak panel)")
    p.add_argument("--pds", metavar="ID", help="the PDS to show (default: the best pair's)")
    p.add_argument("--transmission", metavar="ID",
                   help="the transmission to show (default: the best for the PDS)")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="FILE",
                   help="output file; .png, .svg or .pdf")
    p.add_argument("--dpi", type=float, default=None, metavar="N",
                   help="resolution of a PNG, 10 to 600 (default 150)")
    p.set_defaults(run=run)


def build_figure(args: argparse.Namespace):
    """The plot spec the arguments ask for."""
    from app.commands.common import load_sizing
    from app.plots.choice import check_axes

    axes = tuple(args.axis) if args.axis else None
    if args.kind == "cycle":
        from app.defaults import DEFAULT_CYCLE
        from app.model.cycle import load_cycle
        from app.plots.cycle import cycle_figure

        cycle = load_cycle(args.cycle or DEFAULT_CYCLE)
        check_axes(cycle.name, cycle.axis_names, axes)
        return cycle_figure(cycle, axes)
    if args.kind == "payload":
        from app.defaults import CYCLES_DIR
        from app.model.cycle import load_cycle
        from app.plots.payload import payload_figure

        paths = args.cycles or ([args.cycle] if args.cycle else
                                [CYCLES_DIR / name for name in PAYLOAD_CYCLES])
        cycles = [load_cycle(path) for path in paths]
        check_axes(cycles[0].name, cycles[0].axis_names, axes)
        return payload_figure(cycles, axes)
    sizing = load_sizing(args)
    if args.kind == "ka":
        from app.plots.ka import ka_figure, ka_overview

        if axes is None and args.pds is None and args.transmission is None:
            return ka_overview(sizing)
        return ka_figure(sizing, axes, args.pds, args.transmission)
    if args.kind == "ratios":
        from app.plots.ratios import ratios_figure

        return ratios_figure(sizing, args.pds, axes)
    if args.kind == "ideal":
        from app.plots.ratios import ideal_figure

        return ideal_figure(sizing, args.pds, args.transmission, axes)
    if args.kind == "inertia":
        from app.plots.inertia import inertia_figure

        return inertia_figure(sizing, axes, args.pds, args.transmission)
    from app.plots.time import time_figure

    return time_figure(sizing, axes, args.pds, args.transmission)


def run(args: argparse.Namespace) -> int:
    from app.figures import style
    from app.figures.render import output_format, save

    dpi = style.DEFAULT_DPI if args.dpi is None else check_range(args.dpi, "--dpi", *DPI_RANGE,
                                                                    "a resolution in dots per inch")
    output_format(args.output, dpi)  # a wrong extension fails before the study is sized
    spec = build_figure(args)
    path = save(spec, args.output, dpi=dpi)
    print(f"wrote {path} ({args.kind}: {spec.title})")
    return 0
