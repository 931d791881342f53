"""`kaplane diagnose`: a measured drive trace against the model, and what the model misses (E7)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from app.commands.common import (add_study_arguments, add_trace_arguments, load_inputs,
                                 study_files, trace_reading)
from app.model.errors import KaplaneError


def add_parser(sub) -> None:
    p = sub.add_parser("diagnose",
                       help="compare a measured trace with the model; find what is missing",
                       description="Align a measured motor-shaft trace (CSV: t, <axis>.omega_m "
                                   "or theta_m, <axis>.tau_m or current) to the cycle, compare it "
                                   "with the engine's τ_m(t) of the pair, and rank the physical "
                                   "effects that would explain the difference. See docs/cli.md.")
    add_pair_arguments(p)
    p.add_argument("--measured", required=True, type=Path, metavar="CSV", help="the measured trace")
    p.add_argument("--add", action="append", default=[], metavar="[AXIS:]EFFECT",
                   help="put this effect in the model (fitted on the trace); repeatable")
    add_trace_arguments(p)
    p.add_argument("--save-study", action="store_true",
                   help="save the added effects as <cycle>.study.yaml beside the cycle")
    p.add_argument("--write-corrected", type=Path, metavar="CSV",
                   help="write the cycle corrected by the added load-side effects")
    p.add_argument("--plot", type=Path, metavar="FILE",
                   help="overlay, residual and error ladder as a figure (.png, .svg, .pdf); "
                        "one file per axis, named FILE-<axis> when the trace has several")
    p.add_argument("--json", action="store_true", help="one JSON document on stdout (docs/cli.md)")
    p.set_defaults(run=run)


def plot_paths(path: Path, axes: tuple[str, ...]) -> dict[str, Path]:
    """The figure file of each axis: `path` itself for one axis, else `<stem>-<axis><suffix>`."""
    if len(axes) == 1:
        return {axes[0]: path}
    return {a: path.with_name(f"{path.stem}-{a}{path.suffix}") for a in axes}


def add_pair_arguments(p: argparse.ArgumentParser) -> None:
    """The study options and the pair: --pds and --transmission ids of the catalogue."""
    add_study_arguments(p)
    p.add_argument("--pds", required=True, metavar="ID", help="PDS id of the catalogue")
    p.add_argument("--transmission", required=True, metavar="ID",
                   help="transmission id of the catalogue")


def _added(items: list[str], axes: tuple[str, ...]) -> dict[str, list[str]]:
    out: dict[str, list[str]] = {a: [] for a in axes}
    for item in items:
        axis, _, eid = item.rpartition(":")
        if axis and axis not in axes:
            raise KaplaneError("--add", item, "an axis of the trace (" + ", ".join(axes) + ")",
                               f'"{axis}"')
        for a in (axis,) if axis else axes:
            if eid not in out[a]:
                out[a].append(eid)
    return out


def run(args: argparse.Namespace) -> int:
    from app.defaults import DEFAULT_CATALOG, DEFAULT_CYCLE

    if args.plot:
        from app.figures.render import output_format

        output_format(args.plot)  # a wrong extension fails before the work, not after
    if args.write_corrected and not args.add:
        raise KaplaneError("--write-corrected", None, "an effect added with --add to correct "
                           "the cycle by", "none")
    if args.write_corrected:
        from app.model.files import refuse_inputs

        out = args.write_corrected
        refuse_inputs((out, out.with_suffix(".yaml")), study_files(args), "--write-corrected")
    reading = trace_reading(args)
    # the trace is parsed (polars, without the GIL) while the diagnosis is imported and the
    # cycle and catalogue load; a fault in those is still reported first
    with ThreadPoolExecutor(1) as pool:
        loading = pool.submit(reading.load, args.measured)
        from app.diagnose.study import (diagnose, relative, resize_with_effects, save_study,
                                        study_document, study_path)
        from app.model.cycle import write_cycle

        cycle, catalog = load_inputs(args)
        trace = loading.result()
    added = _added(args.add, trace.axis_names)
    d = diagnose(cycle, catalog, args.pds, args.transmission, trace, added, args.efficiency_mode)
    resized = resize_with_effects(cycle, catalog, d, args.efficiency_mode)
    margins = None if resized is None else resized[1]
    if resized is not None and args.write_corrected:
        corrected = _as_written(resized[0], cycle, added, args)
        write_cycle(corrected, args.write_corrected, corrected.description)
        print(f"wrote {args.write_corrected}", file=sys.stderr)
    cycle_file = Path(args.cycle or DEFAULT_CYCLE)
    if args.save_study:
        folder = cycle_file.parent
        doc = study_document(d, cycle_file.name, relative(args.catalog or DEFAULT_CATALOG, folder),
                             relative(args.measured, folder))
        save_study(study_path(cycle_file), doc)
        print(f"wrote {study_path(cycle_file)}", file=sys.stderr)
    if args.plot:
        from app.figures.render import save
        from app.plots.diagnosis import diagnosis_figure

        for axis, path in plot_paths(args.plot, tuple(a.axis for a in d.axes)).items():
            save(diagnosis_figure(d, axis), path)
            print(f"wrote {path}", file=sys.stderr)
    if args.json:
        json.dump(_clean(diagnosis_document(d, str(args.measured), margins)), sys.stdout, indent=1,
                  allow_nan=False)
        sys.stdout.write("\n")
        return 0
    print_diagnosis(d, margins)
    return 0


def _as_written(resized, cycle, added: dict[str, list[str]], args: argparse.Namespace):
    """The corrected cycle as written by --write-corrected: its own name, a description of the
    correction and, as its source, the diagnose command that regenerates it (not the original
    cycle's, so the two never look alike)."""
    import shlex
    from dataclasses import replace

    from app.defaults import DEFAULT_CATALOG, DEFAULT_CYCLE

    words = ["kaplane", "diagnose", "--cycle", str(args.cycle or DEFAULT_CYCLE), "--catalog",
             str(args.catalog or DEFAULT_CATALOG), "--efficiency-mode", args.efficiency_mode,
             "--pds", args.pds, "--transmission", args.transmission, "--measured",
             str(args.measured)]
    for option, values in (("--add", args.add), ("--column", args.column), ("--unit", args.unit),
                           ("--kt", args.kt)):
        words += [w for v in values for w in (option, v)]
    effects = "; ".join(f"{a}: {', '.join(e)}" for a, e in added.items() if e)
    return replace(resized, name=f"{cycle.name} (corrected)", source=shlex.join(
        [*words, "--write-corrected", str(args.write_corrected)]),
        description=f"{cycle.name} corrected by kaplane diagnose with {effects}")


def _params(params) -> dict:
    return {k: {"value": v.value, "uncertainty": v.uncertainty, "unit": v.unit}
            for k, v in params.items()}


def _figures(f) -> dict:
    return {"rms": f.rms, "nrms": f.nrms, "peak": f.peak, "r2": f.r2}


def _placement(p) -> dict:
    return {"side": p.side, "fitted_side": p.fitted, "why": p.why}


def _structure(s) -> dict:
    return {"p_phase": s.p_phase, "repeatable": s.repeatable, "p_white": s.p_white,
            "mse_ratio": s.mse_ratio}


def _runner_up(u) -> dict | None:
    if u is None:
        return None
    c = u.comparison
    return {"effect": u.effect, "share": u.share, "delta": c.delta, "t": c.t, "folds": c.folds}


def diagnosis_document(d, measured: str, margins=None) -> dict:
    """The diagnosis as plain JSON data (keys documented in docs/cli.md)."""
    axes = {}
    for a in d.axes:
        r = a.result
        axes[a.axis] = {
            "figures": {"model": _figures(a.model_figures), "current": _figures(r.figures)},
            "phases": [{"phase": p.phase, "time_share": p.time_share, "rms": p.rms,
                        "error_share": p.error_share, "with_speed_sign": p.with_speed_sign}
                       for p in a.phases],
            "noise": r.noise,
            "structure": _structure(r.structure),
            "final_structure": _structure(r.final),
            "added": [{"effect": f.effect, "where": _placement(f.placement),
                       "params": _params(f.params)} for f in r.added],
            "candidates": [{"effect": c.effect, "where": _placement(c.placement),
                            "params": _params(c.params),
                            "evidence": dict(c.evidence, accepted=c.accepted, reason=c.reason),
                            "error_after": c.error_after, "heldout_after": c.heldout_after,
                            "runner_up": _runner_up(c.runner_up)}
                           for c in r.candidates],
            "selected": list(r.selected),
            "sides": r.sides,
            "ambiguous": [{"effects": list(g.effects), "evidence": g.evidence, "exact": g.exact,
                           "equivalent": g.equivalent, "kept": g.kept,
                           "separating_motion": g.separating_motion}
                          for g in r.ambiguous],
            "unexplained": r.unexplained,
            "where": r.where,
            "summary": r.summary,
            "nothing_missing": r.nothing_missing,
            "ladder": [{"label": s.label, "effects": list(s.effects), "rms": s.rms,
                        "heldout_rms": s.heldout_rms, "nrms": s.nrms} for s in r.ladder],
        }
        if margins is not None and a.axis in margins:
            axes[a.axis]["margins"] = {k: {"before": b, "after": v}
                                       for k, (b, v) in margins[a.axis].items()}
    return {"cycle": d.cycle, "pds": d.pds, "transmission": d.transmission,
            "efficiency_mode": d.mode, "measured": measured,
            "alignment": {"offset": d.alignment.offset, "period": d.alignment.period,
                          "speed_rms": dict(d.alignment.speed_rms)},
            "axes": axes}


def print_diagnosis(d, margins=None) -> None:
    """The diagnosis as plain text, one block per axis."""
    from app.plots.diagnosis import (PHASE_HEADER, candidate_mark, figures_text, gain_text,
                                     heading, ladder_text, margin_lines, param_text, phase_lines,
                                     side_text, verdict_lines)
    from app.wording import axis_label

    print(heading(d))
    for a in d.axes:
        r = a.result
        f = r.figures
        print(f"\n{axis_label(a.axis)}: model {figures_text(a.model_figures)}; "
              f"noise {r.noise:.3g} N*m")
        if r.added:
            print(f"  with {', '.join(x.effect for x in r.added)}: RMS {f.rms:.4g} N*m, "
                  f"R² {f.r2:.5f}")
            for x in r.added:
                print(f"    {x.effect}: " + param_text(x.params))
        if not r.nothing_missing:
            print(f"  {r.summary}")
        for line in [PHASE_HEADER, *phase_lines(a.phases)]:
            print("  " + line)
        print("  candidates (held-out gain in units of the noise variance):")
        for c in r.candidates[:6]:
            print(f"   {candidate_mark(c, r):>2} {c.effect:<11}{side_text(c):<12} gain "
                  f"{gain_text(c.evidence['heldout_gain']):>8}  RMS after {c.error_after:.4g}  "
                  f"{param_text(c.params)}" + ("" if c.accepted else f"  ({c.reason})"))
        for line in verdict_lines(r):
            print("  " + line)
        print("  error ladder: " + ladder_text(r))
        if margins and a.axis in margins:
            for line in margin_lines(a.axis, r, margins[a.axis]):
                print("  " + line)


def _clean(obj):
    """NaN and infinities become null; numpy scalars become floats."""
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return obj
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    value = float(obj)
    return value if math.isfinite(value) else None
