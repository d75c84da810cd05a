"""``dynsym simulate FILE``: the arguments and the adapter to :func:`simulate`.

Examples
--------
>>> import argparse
>>> parser = argparse.ArgumentParser(prog="dynsym")
>>> add_simulate(parser.add_subparsers(dest="command").add_parser("simulate"))
>>> args = parser.parse_args(["simulate", "x.dyn", "--t-end", "5", "--set", "k=2"])
>>> args.t_end, args.set
(5.0, ['k=2'])
"""

from __future__ import annotations

import json
import sys
import time
import warnings
from pathlib import Path

from ..choices import RegistryNames, add_choice
from ..progress import add_progress, progress_bar
from ..streams import binary_target, is_stdio, name_of, read_bytes
from .motion import BALANCES, balance_report

# (the cache, the compiled stepper and the derivation are imported when the command runs:
# dynsym's other commands register this one without loading them)

#: How make_rhs's warning ends when it falls back from C (said in one line here instead).
FALLBACK = "; using the lambdify back end"
#: What the command evaluates along the motion (and the points' positions to animate).
CLI_OUTPUTS = ("energy", "constraints")


def summary(trajectory, setup: float, output: float) -> str:
    """What the run did, in a few lines; the times spent preparing (parsing, deriving,
    compiling or loading from the cache, evaluating the energy and constraints along the
    motion), integrating and writing the files (CSV, plot, animation) apart."""
    steps = "" if trajectory.steps is None else f"{trajectory.steps} steps, "
    lines = [f"t = 0 .. {_end(trajectory):.6g}: {trajectory.message}; {steps}"
             f"{trajectory.nfev} right-hand side evaluations"]
    if _end(trajectory) > trajectory.t[-1]:
        lines.append(f"  the output samples end at t = {trajectory.t[-1]:g}, before it")
    lines += _stalled(trajectory)
    began = len(trajectory.t) > 1          # (a run that never left its start: no balances)
    title, reason = BALANCES.get(trajectory.balance, (None, None)) if began else (None, None)
    error, quadrature = balance_report(trajectory.balance, trajectory.t, trajectory.outputs)
    if title and error is not None:
        lines.append(f"{title}: {error:.3g} ({reason})")
        if quadrature is not None and quadrature >= QUADRATURE_SHARE * error:
            lines.append(f"  most of it is the power's integral over the {len(trajectory.t)} "
                         f"output samples (its error about {quadrature:.2g}), not the motion: "
                         "more --samples make it smaller")
        elif quadrature is None and trajectory.balance.startswith("power"):
            lines.append(f"  the power's integral over only {len(trajectory.t)} output "
                         "samples is too coarse to say how much of it is the motion's: "
                         "more --samples (5 or more) tell")
    elif reason:
        lines.append(reason)
    if trajectory.constraint_error is not None and began:
        lines.append(f"constraint error (max): {trajectory.constraint_error:.3g}")
    lines += [f"event {label}: t = {when:.10g}" for label, when, _ in trajectory.events]
    lines.append(f"time: {setup:.3f} s to prepare, {trajectory.seconds:.3f} s to integrate, "
                 f"{output:.3f} s to write the outputs")
    return "\n".join(lines)


#: Where the stepper stalls, a rate this small relative to its largest along the motion
#: counts as zero.
AT_REST = 1e-6


def _end(trajectory) -> float:
    """The time the run reached: the integrator's where it failed past the last output
    time, else the last output time."""
    reached = trajectory.reached
    return trajectory.t[-1] if trajectory.success or reached is None else max(reached,
                                                                               trajectory.t[-1])


def _stalled(trajectory) -> list:
    """Where the stepper stalled (too many steps, a step too small), the line that says
    why and what to do: with a rate at zero that a switching function holds, a force
    switching with its sign (Coulomb friction) chatters where the motion should stick;
    past the step limit otherwise, the motion is too fast or too stiff for the end time."""
    from .stepper import DOPRI_STATUS

    if trajectory.success or trajectory.message not in (DOPRI_STATUS[-1], DOPRI_STATUS[-2]):
        return []
    names = list(trajectory.names)
    half = len(names) // 2
    rows = [list(row) for row in trajectory.y]
    resting = [(name, rows[-1][half + i]) for i, name in enumerate(names[half:])
               if name in trajectory.switching
               and abs(rows[-1][half + i]) <= AT_REST * max(abs(r[half + i]) for r in rows)]
    if resting:
        name, value = resting[0]
        return [f"  {name} is {value:.2g} there: a force that switches with the sign of a "
                f"rate (Coulomb friction, sign({name})) chatters where the motion should "
                f"stick; smooth it (tanh({name}/0.001) for sign({name})) or stop there "
                f"(--stop-when \"{name}\")"]
    if trajectory.message != DOPRI_STATUS[-2] or not trajectory.steps:
        return []
    return [f"  about {_end(trajectory) / trajectory.steps:.2g} s a step: the motion is too "
            "fast or too stiff for this end time; a shorter --t-end, looser --rtol and "
            "--atol, or for a stiff model an implicit --method (Radau, BDF)"]


#: A power balance's residual is said to be its quadrature's when that error is at least
#: this share of it.
QUADRATURE_SHARE = 0.5


def summary_dict(trajectory, setup: float, output: float) -> dict:
    """:func:`summary` as data (``--format json``): the same facts, numbers unrounded."""
    title, reason = BALANCES.get(trajectory.balance, (None, None))
    error, quadrature = balance_report(trajectory.balance, trajectory.t, trajectory.outputs)
    return {"t_end": float(trajectory.t[-1]), "t_reached": float(_end(trajectory)),
            "success": bool(trajectory.success),
            "message": trajectory.message, "steps": trajectory.steps,
            "nfev": trajectory.nfev, "balance": trajectory.balance or None,
            "balance_title": title, "balance_reason": reason,
            "balance_error": error, "balance_quadrature_error": quadrature,
            "constraint_error": trajectory.constraint_error,
            "events": [{"label": label, "t": float(when)}
                       for label, when, _ in trajectory.events],
            "seconds": {"prepare": setup, "integrate": trajectory.seconds, "write": output}}


def _outputs(args) -> tuple:
    return CLI_OUTPUTS + (("positions",) if args.animate else ())


def _equation_options(args) -> dict:
    """The options of ``args`` that change the generated code (the cache key's part)."""
    return {"outputs": list(_outputs(args)), "stop_when": list(args.stop_when),
            "record_when": list(args.record_when), "backend": args.backend or "c",
            "method": args.method or "dopri5"}


def _cacheable(args) -> bool:
    """True when a cached run can serve ``args``: the compiled stepper on the C back end."""
    return args.backend in (None, "c") and args.method in (None, "dopri5")


def _cached(args, key: str, progress):
    """The run from the cache entry ``key``, or ``None`` when there is none for these
    options, a value is not a plain number, a speed is left out or the initial state
    breaks a constraint, or the run ends where the state is no longer finite (the full
    path evaluates, solves for the dependent speeds, or says what is wrong)."""
    from . import prepared
    from .stepper import DOPRI_STATUS, Settings

    entry = prepared.lookup(key) if _cacheable(args) and args.t_end > 0 else None
    values = entry and entry[0].values(args.set, args.init)
    if not values or not prepared.satisfied(*entry, *values):
        return None
    run = prepared.run(*entry, *values, args.t_end, args.samples,
                       Settings(rtol=args.rtol, atol=args.atol), progress)
    return None if run.message == DOPRI_STATUS[-3] else run


def _derived(args, source: bytes, key: str, progress):
    """Parse, derive, compile (or load the compiled module), run; store the entry ``key``
    for the next run when the result can be cached."""
    from ..build.source import load
    from . import prepared
    from .options import simulation_options
    from .rhs import make_rhs
    from .simulation import check_values, simulate

    model = load(name_of(args.file), data=source)
    options = simulation_options(model, args.set, args.init, args.stop_when, args.record_when)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        rhs = make_rhs(model, backend=args.backend, functions=options.functions,
                       events=[e.expr for e in options.events], outputs=_outputs(args),
                       before_compile=check_values(options.params, options.initial),
                       given=tuple(options.params))
    fell_back = [w for w in caught if str(w.message).endswith(FALLBACK)]
    for other in (w for w in caught if w not in fell_back):
        warnings.warn_explicit(other.message, other.category, other.filename, other.lineno)
    if args.backend is None and rhs.backend != "c":
        said = str(fell_back[-1].message).removesuffix(FALLBACK) if fell_back else ""
        reason = (said.splitlines() or ["no C compiler found"])[0].rstrip(": ")
        print(f"dynsym: {reason}: simulating with the lambdify back end and scipy's "
              f"{args.method or 'RK45'} (slower; install gcc or clang for compiled code)",
              file=sys.stderr)
    if _cacheable(args) and rhs.functions.module is not None and not model.functions:
        prepared.store(key, prepared.Prepared.of(rhs, model, options.events))
    return simulate(model, args.t_end, options.params, options.initial, options.functions,
                    method=args.method, rtol=args.rtol, atol=args.atol, samples=args.samples,
                    events=options.events, progress=progress, rhs=rhs)


def _recursive(args, source: bytes, progress):
    """The motion of the robot ``args.file`` (a URDF) from its recursive dynamics."""
    from ..build.urdf import read_urdf
    from ..errors import DynsymError
    from .robot_motion import simulate_robot, torque_expressions
    from .stepper import Settings

    name = name_of(args.file)
    if Path(name).suffix.lower() != ".urdf" or args.set or args.method or args.backend:
        raise DynsymError("--recursive simulates a robot's .urdf (with --torque, --init, "
                          "no --set, --method or --backend)")
    robot = read_urdf(source, name)
    initial = {}
    for text in args.init:
        name, _, value = (part.strip() for part in text.partition("="))
        try:
            initial[name] = float(value)
        except ValueError:
            raise DynsymError(f"--init {text!r}: a joint or rate and a number") from None
    return simulate_robot(robot, torque_expressions(robot, args.torque), initial, args.t_end,
                          args.samples, Settings(rtol=args.rtol, atol=args.atol), progress)


def run_simulate(args) -> int:
    """Simulate ``args.file`` (from the cache when it was prepared before with the same
    equation options), write what was asked for; return the exit status."""
    from . import prepared

    start = time.perf_counter()
    source = read_bytes(args.file)
    key = prepared.cache_key(source, _equation_options(args))
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    progress = progress_bar() if show else None
    trajectory = _recursive(args, source, progress) if args.recursive else (
        _cached(args, key, progress) or _derived(args, source, key, progress))
    written = time.perf_counter()
    if args.output:
        trajectory.to_csv(sys.stdout if is_stdio(args.output) else args.output)
    if args.plot:
        trajectory.plot(binary_target(args.plot))
    if args.animate:
        trajectory.animate(binary_target(args.animate))
    setup, spent = written - start - trajectory.seconds, time.perf_counter() - written
    report = (json.dumps(summary_dict(trajectory, setup, spent), indent=2)
              if args.format == "json" else summary(trajectory, setup, spent))
    # the summary gives way to a CSV or figure written to standard output
    taken = any(is_stdio(name) for name in (args.output, args.plot, args.animate) if name)
    print(report, file=sys.stderr if taken else sys.stdout)
    return 0 if trajectory.success else 1


def add_simulate(cmd) -> None:
    """Give the ``simulate`` subcommand's parser ``cmd`` its arguments."""
    cmd.add_argument("file", help="a .dyn problem file with masses (and an initial line); "
                                  "- reads standard input")
    cmd.add_argument("--t-end", type=float, default=10.0, help="end time (default 10)")
    cmd.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                     help="a constant's value, or a prescribed function's expression in t")
    cmd.add_argument("--init", action="append", default=[], metavar="Q=VALUE",
                     help="an initial value: q=..., q'=... (over the file's initial line)")
    cmd.add_argument("--rtol", type=float, default=1e-8)
    cmd.add_argument("--atol", type=float, default=1e-8)
    add_choice(cmd, "--method", RegistryNames("dynsym.numeric.integration", "METHODS"),
               "integrator (default: dopri5, compiled, with the c back end)")
    add_choice(cmd, "--backend", RegistryNames("dynsym.numeric.backends", "BACKENDS"),
               "code back end (default: c when a compiler is present)")
    cmd.add_argument("--samples", type=int, default=1001, help="output times (default 1001)")
    cmd.add_argument("--stop-when", action="append", default=[], metavar="EXPR",
                     help="stop when EXPR crosses zero")
    cmd.add_argument("--record-when", action="append", default=[], metavar="EXPR",
                     help="record the times EXPR crosses zero")
    cmd.add_argument("-o", "--output", "--out", metavar="CSV", dest="output",
                     help="write t, q..., q'... as CSV (- prints it; --out is the old "
                          "spelling)")
    cmd.add_argument("--plot", metavar="PNG", help="plot coordinates (and energy drift)")
    cmd.add_argument("--animate", metavar="GIF", help="animate the points")
    cmd.add_argument("--format", choices=("text", "json"), default="text",
                     help="the summary as text (default) or JSON")
    add_progress(cmd)
    cmd.add_argument("--recursive", action="store_true",
                     help="a robot's .urdf: integrate its recursive dynamics (no closed form)")
    cmd.add_argument("--torque", action="append", default=[], metavar="JOINT=EXPR",
                     help="with --recursive: a joint's torque, an expression of the joints' "
                          "coordinates, rates and t")
    cmd.set_defaults(run=run_simulate)
