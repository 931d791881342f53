"""`kaplane synth`: a synthetic measured trace of a pair on a cycle, with hidden effects (E7)."""

from __future__ import annotations

import argparse
from pathlib import Path

from app.commands.common import check_range, load_inputs, study_files
from app.commands.diagnose import add_pair_arguments
from app.model.errors import KaplaneError
from app.model.files import refuse_inputs

#: Most samples a synthetic trace may have (10 periods of a 4 s cycle at 4 kHz are 160,000).
MAX_SAMPLES = 5_000_000
#: Parameters without a neutral default, beyond each effect's nonlinear ones.
REQUIRED = {"cogging": ("amplitude",), "delay": ("d",)}
#: Nonlinear parameters with a default (Coulomb's smoothing speed, 1 % of the peak speed, and
#: its shape, tanh).
DEFAULTED = ("omega_e", "shape")


def add_parser(sub) -> None:
    p = sub.add_parser("synth", help="write a synthetic drive trace with hidden effects",
                       description="Predict τ_m(t) of a PDS and transmission on the cycle with the "
                                   "engine, add hidden effects, noise and quantisation, and write "
                                   "a measured-trace CSV (for tests, tutorials, or to see what an "
                                   "effect looks like). See docs/cli.md.")
    add_pair_arguments(p)
    p.add_argument("--effect", action="append", default=[],
                   metavar="[AXIS:]EFFECT[@SIDE][,NAME=VALUE...]",
                   help="an effect to hide, e.g. coulomb,F_c=0.03 (at the motor shaft), "
                        "coulomb@load,F_c=0.3,omega_e=0.05 (at the load shaft, through the "
                        "gearbox) or axis1:cogging,amplitude=0.01,order=6 (SI values; "
                        "repeatable; `backlash,gap=RAD` is outside the library)")
    p.add_argument("--periods", type=int, default=10, help="periods recorded (default 10)")
    p.add_argument("--rate", type=float, default=4000.0, help="sample rate in Hz (default 4000)")
    p.add_argument("--noise", type=float, default=0.005,
                   help="torque noise σ as a share of the PDS's rated torque (default 0.005)")
    p.add_argument("--quantum", type=float, default=0.0, help="torque quantum in N*m (default 0)")
    p.add_argument("--speed-noise", type=float, default=0.001,
                   help="speed noise as a share of the peak motor speed (default 0.001)")
    p.add_argument("--offset", type=float, default=0.003,
                   help="cycle time at which the recording starts, s (default 0.003)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--angle", action="store_true", help="also write <axis>.theta_m")
    p.add_argument("--jitter", type=float, default=0.0,
                   help="time stamps moved by up to ± half this share of a step (0 … 1)")
    p.add_argument("--dropped", type=float, default=0.0,
                   help="share of samples dropped at random (0 … 0.5)")
    p.add_argument("--noise-rho", type=float, default=0.0,
                   help="lag-1 correlation of the torque noise, AR(1) of the same σ (0 … 0.99)")
    p.add_argument("--period-error", type=float, default=0.0,
                   help="the machine's period longer than the cycle's by this share (±0.01)")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="PATH", help="CSV to write")
    p.set_defaults(run=run)


def parse_effect(spec: str):
    """`[AXIS:]NAME[,PARAM=VALUE...]` as a `Hidden` effect; NAME is `kind` or `kind@side`."""
    from app.diagnose.effects import EFFECT_NAMES, effect
    from app.diagnose.synth import OUTSIDE_LIBRARY, Hidden

    axis, _, rest = spec.rpartition(":")
    name, *pairs = rest.split(",")
    try:
        e = effect(name) if name not in OUTSIDE_LIBRARY else None
    except KeyError:
        raise KaplaneError("--effect", spec, "an effect: " + ", ".join((*EFFECT_NAMES,
                                                                       *OUTSIDE_LIBRARY)),
                           f'"{name}"') from None
    params = {}
    names = ({q.name for q in e.params if not q.derived}
             | ({"eta"} if e.id == "efficiency" else set()) if e else {"gap"})
    for pair in pairs:
        param, eq, value = pair.partition("=")
        if not eq or param not in names:
            raise KaplaneError("--effect", spec,
                               f"NAME=VALUE with NAME one of {', '.join(sorted(names))}",
                               f'"{pair}"')
        try:
            params[param] = float(value)
        except ValueError:
            raise KaplaneError("--effect", spec, "a number (SI) after " + param + "=",
                               f'"{value}"') from None
    return Hidden(name, params, (axis,) if axis else None)


def check_options(args: argparse.Namespace, period: float) -> None:
    """The numeric options in their ranges, and a trace of at most `MAX_SAMPLES` samples."""
    check_range(args.periods, "--periods", 1, 10_000, "a number of periods")
    check_range(args.rate, "--rate", 1.0, 1e6, "a sample rate in Hz")
    for option, value in (("--noise", args.noise), ("--speed-noise", args.speed_noise)):
        check_range(value, option, 0.0, 1.0, "a share")
    check_range(args.quantum, "--quantum", 0.0, 1e9, "a torque quantum in N*m")
    check_range(args.offset, "--offset", -1e9, 1e9, "a time in s")
    check_range(args.jitter, "--jitter", 0.0, 1.0, "a share of the sample step")
    check_range(args.dropped, "--dropped", 0.0, 0.5, "a share of the samples")
    check_range(args.noise_rho, "--noise-rho", 0.0, 0.99, "a lag-1 correlation")
    check_range(args.period_error, "--period-error", -0.01, 0.01, "a relative period error")
    samples = args.periods * period * args.rate
    if samples > MAX_SAMPLES:
        raise KaplaneError("--periods/--rate", None, f"at most {MAX_SAMPLES:,} samples",
                           f"{samples:.3g} ({args.periods} periods of {period:g} s at "
                           f"{args.rate:g} Hz)")


def run(args: argparse.Namespace) -> int:
    from app.diagnose.effects import effect
    from app.diagnose.study import pair_of
    from app.diagnose.synth import OUTSIDE_LIBRARY, SynthSettings, synthesize
    from app.model.measurement import write_trace

    refuse_inputs((args.output,), study_files(args))
    cycle, catalog = load_inputs(args)
    pds, tr = pair_of(catalog, args.pds, args.transmission)
    hidden = [parse_effect(s) for s in args.effect]
    for h in hidden:
        e = None if h.effect in OUTSIDE_LIBRARY else effect(h.effect)
        needed = ((*(n for n in e.nonlinear if n not in DEFAULTED), *REQUIRED.get(e.id, ()))
                  if e else ("gap",))
        required = [n for n in needed if n not in h.params]
        if required:
            raise KaplaneError("--effect", h.effect, "values for " + ", ".join(required), "none")
        for name in h.axes or ():
            if name not in cycle.axis_names:
                raise KaplaneError("--effect", h.effect, "an axis of the cycle (" +
                                   ", ".join(cycle.axis_names) + ")", f'"{name}"')
    check_options(args, cycle.period)
    settings = SynthSettings(args.periods, args.rate, args.noise, args.quantum, args.speed_noise,
                             args.offset, args.seed, args.angle, args.jitter, args.dropped,
                             args.noise_rho, args.period_error)
    trace = synthesize(cycle, pds, tr, hidden, settings, mode=args.efficiency_mode)
    header = (f"kaplane synth: cycle {cycle.name}, {pds.id} + {tr.id}, {args.periods} periods at "
              f"{args.rate:g} Hz, noise {args.noise:g} of rated torque, quantum {args.quantum:g} "
              f"N*m, seed {args.seed}\n" + "\n".join(trace.notes))
    write_trace(trace, args.output, header)
    print(f"wrote {args.output} ({trace.t.size} samples, {len(trace.axes)} axes; {trace.notes[0]})")
    return 0
