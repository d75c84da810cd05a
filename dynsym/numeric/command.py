"""``dynsym simulate FILE``: the arguments and the adapter to :func:`simulate`.

Examples
--------
>>> import argparse
>>> parser = argparse.ArgumentParser(prog="dynsym")
>>> add_simulate(parser.add_subparsers(dest="command"))
>>> args = parser.parse_args(["simulate", "x.dyn", "--t-end", "5", "--set", "k=2"])
>>> args.t_end, args.set
(5.0, ['k=2'])
"""

from __future__ import annotations

import sys
import time

from .backends import BACKENDS
from .integrate import METHODS
from .options import simulation_options
from .simulate import simulate

BAR_WIDTH = 40
#: What the command evaluates along the motion (and the points' positions to animate).
CLI_OUTPUTS = ("energy", "constraints")


def progress_bar(stream=None):
    """A callback drawing ``[####....]  45%`` on ``stream`` (default: standard error)."""
    def show(fraction: float) -> None:
        out = stream or sys.stderr
        filled = int(round(BAR_WIDTH * fraction))
        out.write(f"\r[{'#' * filled}{'.' * (BAR_WIDTH - filled)}] {100 * fraction:3.0f}%")
        if fraction >= 1:
            out.write("\n")
        out.flush()
    return show


def summary(trajectory, seconds: float) -> str:
    """What the run did, in a few lines."""
    lines = [f"t = 0 .. {trajectory.t[-1]:g}: {trajectory.message}; {trajectory.steps} steps, "
             f"{trajectory.nfev} right-hand side evaluations, {seconds:.3f} s"]
    if trajectory.conservative and trajectory.energy_drift is not None:
        lines.append(f"energy drift (relative): {trajectory.energy_drift:.3g}")
    if trajectory.constraint_error is not None:
        lines.append(f"constraint error (max): {trajectory.constraint_error:.3g}")
    lines += [f"event {label}: t = {when:.10g}" for label, when, _ in trajectory.events]
    return "\n".join(lines)


def run_simulate(args) -> int:
    """Load ``args.file``, simulate, write what was asked for; return the exit status."""
    from .. import load

    start = time.perf_counter()
    model = load(args.file)
    options = simulation_options(model, args.set, args.init, args.stop_when, args.record_when)
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    trajectory = simulate(model, args.t_end, options.params, options.initial, options.functions,
                          method=args.method, backend=args.backend, rtol=args.rtol,
                          atol=args.atol, samples=args.samples, events=options.events,
                          progress=progress_bar() if show else None,
                          outputs=CLI_OUTPUTS + (("positions",) if args.animate else ()))
    for path, write in ((args.out, trajectory.to_csv), (args.plot, trajectory.plot),
                        (args.animate, trajectory.animate)):
        if path:
            write(path)
    print(summary(trajectory, time.perf_counter() - start))
    return 0 if trajectory.success else 1


def add_simulate(commands) -> None:
    """Register the ``simulate`` subcommand."""
    cmd = commands.add_parser("simulate", help="integrate the equations of motion")
    cmd.add_argument("file", help="a .dyn problem file with masses (and an initial line)")
    cmd.add_argument("--t-end", type=float, default=10.0, help="end time (default 10)")
    cmd.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                     help="a constant's value, or a prescribed function's expression in t")
    cmd.add_argument("--init", action="append", default=[], metavar="Q=VALUE",
                     help="an initial value: q=..., q'=... (over the file's initial line)")
    cmd.add_argument("--rtol", type=float, default=1e-8)
    cmd.add_argument("--atol", type=float, default=1e-8)
    cmd.add_argument("--method", choices=sorted(METHODS),
                     help="integrator (default: dopri5, compiled, with the c back end)")
    cmd.add_argument("--backend", choices=sorted(BACKENDS),
                     help="code back end (default: c when a compiler is present)")
    cmd.add_argument("--samples", type=int, default=1001, help="output times (default 1001)")
    cmd.add_argument("--stop-when", action="append", default=[], metavar="EXPR",
                     help="stop when EXPR crosses zero")
    cmd.add_argument("--record-when", action="append", default=[], metavar="EXPR",
                     help="record the times EXPR crosses zero")
    cmd.add_argument("--out", metavar="CSV", help="write t, q..., q'... as CSV")
    cmd.add_argument("--plot", metavar="PNG", help="plot coordinates (and energy drift)")
    cmd.add_argument("--animate", metavar="GIF", help="animate the points")
    cmd.add_argument("--progress", action="store_true", default=None,
                     help="show a progress bar (default: when stderr is a terminal)")
    cmd.set_defaults(run=run_simulate)
