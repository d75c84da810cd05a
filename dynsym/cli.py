"""The ``dynsym`` command: a thin adapter from arguments to library calls.

Library errors become messages on standard error and exit status 2 here, and only here.

Examples
--------
>>> import tempfile, pathlib
>>> path = pathlib.Path(tempfile.mkdtemp()) / "spin.dyn"
>>> _ = path.write_text("frame N\\nframe A = rotate(N, z, 3*t)\\nfind angvel(A, N) in N\\n")
>>> main(["derive", str(path), "--format", "json"])
{
  "finds": [
    {
      "query": "angvel(A, N)",
      "frame": "N",
      "components": [
        "0",
        "0",
        "3"
      ]
    }
  ]
}
0
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import __version__, derive, load
from .errors import DynsymError
from .eom import METHODS as EOM_METHODS
from .output.formats import FORMATS

EXIT_OK, EXIT_WRONG, EXIT_INPUT = 0, 1, 2


def _derive(args) -> int:
    model = load(args.file)
    report = FORMATS[args.format](derive(model, simplify=not args.raw, method=args.method))
    if args.output:
        Path(args.output).write_text(report + "\n", encoding="utf-8")
    else:
        print(report)
    return EXIT_OK


def _check(args) -> int:
    from .check.answers import load_answers
    from .check.checker import check, prepare
    from .check.verdict import REPORT_FORMATS
    reference, settings = prepare(args.file, args.settings)
    report = check(reference, load_answers(args.answers, settings.limits), settings)
    print(REPORT_FORMATS[args.format](report))
    return EXIT_OK if report.all_correct else EXIT_WRONG


def _check_parser(commands) -> None:
    from .check.verdict import REPORT_FORMATS
    cmd = commands.add_parser("check", help="check a student's answers to a problem")
    cmd.add_argument("file", help="the .dyn problem file")
    cmd.add_argument("--answers", required=True, help="the answers file (TOML)")
    cmd.add_argument("--settings", help="the instructor's check file (default: "
                                        "PROBLEM.check.toml next to the problem, if any)")
    cmd.add_argument("--format", choices=sorted(REPORT_FORMATS), default="text")
    cmd.set_defaults(run=_check)


def _grade(args) -> int:
    from .check.grading import grade, write
    book = grade(args.file, args.submissions, args.settings, args.jobs,
                 scheduler=args.scheduler)
    table, report = write(book, args.output)
    summary = book.to_dict()["summary"]
    print(f"graded {summary['students']} submissions (mean score {summary['mean']:g}, "
          f"{summary['unusable']} unusable): {table}, {report}")
    return EXIT_OK


def _grade_parser(commands) -> None:
    cmd = commands.add_parser("grade", help="grade a folder of answers files, one per student")
    cmd.add_argument("file", help="the .dyn problem file")
    cmd.add_argument("submissions", help="a folder of answers files (*.toml)")
    cmd.add_argument("--settings", help="the instructor's check file")
    cmd.add_argument("--jobs", type=int, help="worker processes (default: all CPUs)")
    cmd.add_argument("--scheduler", help="grade on the Dask cluster of this scheduler "
                                         "(tcp://host:8786; needs the dask extra)")
    cmd.add_argument("-o", "--output", default=".",
                     help="folder for gradebook.csv and grades.json (default: .)")
    cmd.set_defaults(run=_grade)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dynsym", description="Derive kinematics and equations of motion symbolically.")
    parser.add_argument("--version", action="version", version=f"dynsym {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    derive_cmd = commands.add_parser("derive", help="answer the finds of a problem file")
    derive_cmd.add_argument("file", help="a .dyn problem file")
    derive_cmd.add_argument("--format", choices=sorted(FORMATS), default="text",
                            help="output format (default: text)")
    derive_cmd.add_argument("-o", "--output", help="write the report to this file")
    derive_cmd.add_argument("--raw", action="store_true",
                            help="skip simplification (faster, longer expressions)")
    derive_cmd.add_argument("--method", choices=sorted(EOM_METHODS),
                            help="derive the equations of motion by this method")
    derive_cmd.set_defaults(run=_derive)
    _check_parser(commands)
    _grade_parser(commands)
    return parser


def main(argv=None) -> int:
    """Run the command line; return the exit status."""
    args = _parser().parse_args(argv)
    try:
        return args.run(args)
    except DynsymError as exc:
        print(exc.render(), file=sys.stderr)
        return EXIT_INPUT
    except OSError as exc:
        print(f"error: {exc.filename or args.file}: {exc.strerror}", file=sys.stderr)
        return EXIT_INPUT


def run() -> None:
    """Console-script entry point."""
    sys.exit(main())
