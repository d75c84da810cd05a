"""``dynsym check``, ``grade`` and ``autograder``: a student's answers checked, a folder
of them graded, a Gradescope autograder bundle written."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..choices import RegistryNames, add_choice
from ..errors import DynsymError
from ..progress import add_progress, progress_bar
from ..streams import is_stdio, name_of, read_bytes
from .common import EXIT_INTERRUPTED, EXIT_OK, EXIT_WRONG, emit


def _one_stdin(*names) -> None:
    """Refuse more than one of ``names`` read from standard input (``-``)."""
    if sum(name is not None and is_stdio(name) for name in names) > 1:
        raise DynsymError("only one of the problem, the answers and the settings can come "
                          "from standard input (-)")


def _refuse_stdio(arguments: dict, why: str) -> None:
    """Refuse ``-`` for the ``arguments`` (what each is, to its value) that name folders."""
    for what, name in arguments.items():
        if name is not None and is_stdio(name):
            raise DynsymError(f"- (standard input or output) cannot be {what}: {why}")


def _check(args) -> int:
    from ..check.answers import load_answers, parse_answers
    from ..check.checker import check, prepare
    from ..check.verdict import REPORT_FORMATS
    from ..sourcetext import decode
    _one_stdin(args.file, args.answers, args.settings)
    phase = args.phases.phase
    with phase(f"deriving the reference answers of {name_of(args.file)}"):
        data = read_bytes(args.file) if is_stdio(args.file) else None
        reference, settings = prepare(name_of(args.file), args.settings, data)
    with phase(f"checking {name_of(args.answers)}"):
        if is_stdio(args.answers):
            text = decode(sys.stdin.buffer.read(settings.limits.max_source_chars + 1), "<stdin>")
            answers = parse_answers(text, "<stdin>", settings.limits)
        else:
            answers = load_answers(args.answers, settings.limits)
        report = check(reference, answers, settings, strict=False)
    for error in report.errors:          # an unreadable answer: wrong, the others checked
        print(error, file=sys.stderr)
    emit(REPORT_FORMATS[args.format](report), args.output)
    return EXIT_OK if report.all_correct else EXIT_WRONG


def add_check(cmd) -> None:
    """The arguments of ``dynsym check``."""
    cmd.add_argument("file", help="the .dyn problem file (- reads standard input)")
    cmd.add_argument("--answers", required=True,
                     help="the answers file (TOML; - reads standard input)")
    cmd.add_argument("--settings", help="the instructor's check file (default: "
                                        "PROBLEM.check.toml next to the problem, if any; - "
                                        "reads standard input)")
    add_choice(cmd, "--format", RegistryNames("dynsym.check.verdict", "REPORT_FORMATS"),
               default="text")
    cmd.add_argument("-o", "--output", help="write the report to this file (- prints it)")
    add_progress(cmd)
    cmd.set_defaults(run=_check)


def _grade(args) -> int:
    from ..check.grading import SubmissionError, grade, write
    from ..check.lms import RESULTS, write_format, write_unusable
    _refuse_stdio({"the folder of submissions": args.submissions,
                   "the output folder (-o)": args.output},
                  "grade reads one answers file per student and writes gradebook.csv and "
                  "grades.json: one student's answers are checked with dynsym check FILE "
                  "--answers -")
    _one_stdin(args.file, args.settings)
    data = read_bytes(args.file) if is_stdio(args.file) else None
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    try:
        book = grade(name_of(args.file), args.submissions, args.settings, args.jobs,
                     scheduler=args.scheduler, progress=progress_bar() if show else None,
                     data=data)
        if args.format not in ("text", "json"):
            written = write_format(book, args.format, args.output,
                                   "problem" if data is not None else Path(args.file).stem)
    except SubmissionError as exc:      # the student sees why, in the autograder's results
        if args.format in RESULTS:
            write_unusable(args.format, args.output, exc)
        raise
    if args.format not in ("text", "json"):
        graded = sum(row.graded for row in book.rows)
        print(f"graded {graded} submission{'' if graded == 1 else 's'}: {written}")
        return EXIT_OK if book.status == "complete" else EXIT_INTERRUPTED
    table, report = write(book, args.output)
    summary = book.to_dict()["summary"]
    if args.format == "json":
        print(json.dumps({"status": book.status, **summary, "gradebook": str(table),
                          "grades": str(report)}, indent=2))
    if book.status != "complete":
        print(f"grading {book.status}: the gradebook says so, and which rows were not "
              f"graded: {table}, {report}", file=sys.stderr)
        return EXIT_INTERRUPTED
    if args.format == "text":
        passed = summary["not_graded"]
        skipped = f"; {passed} {'entry' if passed == 1 else 'entries'} not graded" \
            if passed else ""
        print(f"graded {summary['students']} submission{'' if summary['students'] == 1 else 's'}"
              f" (mean score {summary['mean']:g}, {summary['unusable']} unusable{skipped}): "
              f"{table}, {report}")
    return EXIT_OK


def add_grade(cmd) -> None:
    """The arguments of ``dynsym grade``."""
    cmd.add_argument("file", help="the .dyn problem file (- reads standard input)")
    cmd.add_argument("submissions", help="a folder of answers files (*.toml; not -: a folder)")
    cmd.add_argument("--settings", help="the instructor's check file (- reads standard "
                                        "input)")
    cmd.add_argument("--jobs", type=int,
                     help="students graded at the same time (default: all CPUs)")
    cmd.add_argument("--scheduler", help="grade on the Dask cluster of this scheduler "
                                         "(tcp://host:8786; needs the dask extra)")
    cmd.add_argument("-o", "--output", default=".",
                     help="folder for gradebook.csv and grades.json (default: .)")
    add_choice(cmd, "--format", RegistryNames("dynsym.check.lms", "GRADE_FORMATS"),
               "text (default) or json: gradebook.csv and grades.json, and the summary so; "
               "gradescope, prairielearn: the results.json of the one submission; canvas, "
               "moodle: a gradebook to import", default="text")
    add_progress(cmd)
    cmd.set_defaults(run=_grade)


def _autograder(args) -> int:
    from ..check.autograder import write_bundle
    _refuse_stdio({"the bundle's folder (-o)": args.output}, "the bundle is a folder of files")
    folder = write_bundle(args.file, args.output)
    print(f"wrote the Gradescope autograder bundle {folder} (upload its contents zipped: "
          f"cd {folder} && zip -r ../autograder.zip .)")
    return EXIT_OK


def add_autograder(cmd) -> None:
    """The arguments of ``dynsym autograder``."""
    cmd.add_argument("file", help="the .dyn problem file (- reads standard input)")
    cmd.add_argument("-o", "--output", required=True, help="the bundle's folder (not -)")
    cmd.set_defaults(run=_autograder)
