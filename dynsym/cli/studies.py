"""``dynsym eigenvalues``, ``linearize`` and ``sweep``: a model about an instant, and a
parameter study of its motion."""

from __future__ import annotations

import argparse
import json
import sys

from ..errors import DynsymError
from ..progress import add_progress, progress_bar
from ..streams import is_stdio, name_of, read_bytes
from .common import EXIT_OK, emit


def _parsed(module: str, name: str):
    """An argparse type: ``name.parse`` of ``module`` (imported when an argument comes),
    its ValueError a usage error."""
    def convert(text: str):
        from importlib import import_module
        try:
            return getattr(import_module(module, __package__), name).parse(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return convert


def _operating_arguments(command) -> None:
    """``--set``, ``--format`` and ``-o`` of the commands about an instant."""
    command.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                         help="a constant's value (over the model's, under the instant's)")
    command.add_argument("--format", choices=("text", "json"), default="text")
    command.add_argument("-o", "--output", help="write the report to this file (- prints)")


def _eigenvalues(args) -> int:
    from ..linear.command import study
    figure_out = args.plot is not None and is_stdio(args.plot)
    if figure_out and args.output is not None and is_stdio(args.output):
        raise DynsymError("--plot - and -o - both write to standard output: give one a file")
    report = study(name_of(args.file), args.instant, args.sweep, args.format, args.plot,
                   args.set, data=read_bytes(args.file))
    if figure_out and args.output is None:
        print(report, file=sys.stderr)          # the report gives way to the figure
    else:
        emit(report, args.output)
    return EXIT_OK


def add_eigenvalues(cmd) -> None:
    """The arguments of ``dynsym eigenvalues``."""
    cmd.add_argument("file", help="a .dyn problem file (- reads standard input)")
    cmd.add_argument("instant", help="the instant to linearize about")
    cmd.add_argument("--sweep", type=_parsed("..linear.command", "Grid"),
                     metavar="NAME=START:STOP:COUNT", help="vary a constant, e.g. v=0:10:101")
    cmd.add_argument("--plot", metavar="PNG", help="with --sweep: write the figure")
    _operating_arguments(cmd)
    cmd.set_defaults(run=_eigenvalues)


def _linearize(args) -> int:
    from ..linear.command import linearization
    emit(linearization(name_of(args.file), args.instant, args.format, args.set,
                        data=read_bytes(args.file)), args.output)
    return EXIT_OK


def add_linearize(cmd) -> None:
    """The arguments of ``dynsym linearize``."""
    cmd.add_argument("file", help="a .dyn problem file (- reads standard input)")
    cmd.add_argument("instant", help="the instant to linearize about")
    _operating_arguments(cmd)
    cmd.set_defaults(run=_linearize)


def _sweep(args) -> int:
    from ..numeric.stepper import Settings
    from ..numeric.sweep import Spec, run_study, write_table
    spec = Spec(tuple(args.set), args.random, args.seed, tuple(args.init), tuple(args.record),
                tuple(args.record_when), args.t_end, args.samples,
                Settings(rtol=args.rtol, atol=args.atol))
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    table = run_study(read_bytes(args.file), name_of(args.file), spec, args.jobs,
                      args.scheduler, progress_bar() if show else None)
    write_table(table, args.output)
    failed = sum(status != "ok" for status in table["status"])
    where = "standard output" if is_stdio(args.output) else args.output
    summary = (json.dumps({"simulations": len(table["status"]), "failed": failed,
                           "output": where}, indent=2) if args.format == "json"
               else f"{len(table['status'])} simulations, {failed} failed: {where}")
    print(summary, file=sys.stderr if is_stdio(args.output) else sys.stdout)
    return EXIT_OK


def add_sweep(cmd) -> None:
    """The arguments of ``dynsym sweep``."""
    cmd.add_argument("file", help="a .dyn problem file with masses (or a robot's .urdf); - "
                                  "reads a .dyn file from standard input")
    cmd.add_argument("--set", action="append", default=[],
                     type=_parsed("..numeric.sweep", "Range"), metavar="NAME=START:STOP:COUNT",
                     help="a constant's range (or NAME=VALUE); the grid of every combination")
    cmd.add_argument("--random", type=int, default=0, metavar="N",
                     help="N rows drawn uniformly in the ranges instead of the grid")
    cmd.add_argument("--seed", type=int, default=0, help="the random rows' seed (0)")
    cmd.add_argument("--init", action="append", default=[], metavar="Q=VALUE",
                     help="an initial value: q=..., q'=... (over the file's initial line)")
    cmd.add_argument("--record", action="append", default=[], metavar="EXPR",
                     help="record EXPR's final value, minimum and maximum")
    cmd.add_argument("--record-when", action="append", default=[], metavar="EXPR",
                     help="record the first time EXPR crosses zero, and how often it does")
    cmd.add_argument("--t-end", type=float, default=10.0, help="end time (default 10)")
    cmd.add_argument("--samples", type=int, default=201,
                     help="output times the records are taken at (default 201)")
    cmd.add_argument("--rtol", type=float, default=1e-6)
    cmd.add_argument("--atol", type=float, default=1e-8)
    cmd.add_argument("-o", "--output", required=True,
                     help="the table: .parquet (needs pyarrow) or .csv (- prints the CSV)")
    cmd.add_argument("--format", choices=("text", "json"), default="text",
                     help="the summary as a line of text or as JSON (on standard error "
                          "when the table goes to standard output)")
    cmd.add_argument("--jobs", type=int, default=None,
                     help="processes running simulations (default: all CPUs)")
    cmd.add_argument("--scheduler", help="run on the Dask cluster of this scheduler "
                                         "(tcp://host:8786; needs the dask extra)")
    add_progress(cmd)
    cmd.set_defaults(run=_sweep)
