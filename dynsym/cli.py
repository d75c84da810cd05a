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
import gc
import json
import os
import sys
from pathlib import Path

from .version import __version__
from .choices import RegistryNames, add_choice
from .errors import DynsymError, ModelError, printable
from .progress import Phases, add_progress, progress_bar
from .streams import is_stdio, name_of, read_bytes, write_text

# (the registries behind the choices are imported when a command needs them: a cached
# ``dynsym simulate`` starts without sympy)
EOM_METHODS = RegistryNames("dynsym.eom", "METHODS")
FORMATS = RegistryNames("dynsym.output.formats", "FORMATS")
WRITERS = RegistryNames("dynsym.output.document", "WRITERS")

EXIT_OK, EXIT_WRONG, EXIT_INPUT = 0, 1, 2
#: The status after Ctrl-C (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130


def _note_closed_form(name: str, model) -> None:
    """Tell the user, on standard error, before a robot's slow closed form starts."""
    if not name.lower().endswith(".urdf"):
        return          # a .dyn file: the URDF reader (and the robot model) not imported
    from .build.urdf import closed_form_note
    note = closed_form_note(name, len(model.coordinates))
    if note:
        print(note, file=sys.stderr)


def _derive(args) -> int:
    from . import derive, load
    from .output.formats import FORMATS as formats
    phase = args.phases.phase
    with phase(f"reading {name_of(args.file)}"):
        model = load(name_of(args.file), data=read_bytes(args.file))
    _note_closed_form(name_of(args.file), model)
    with phase("deriving"):
        results = derive(model, simplify=not args.raw, method=args.method, explain=args.explain)
    with phase("writing the report"):
        report = formats[args.format](results)
    if results.asked_nothing:
        _nothing_asked(args.file, "derive")
    _emit(report, args.output)
    return EXIT_OK


def _nothing_asked(file, what: str) -> None:
    print(f"{name_of(file)}: nothing to {what}: the file asks no find, solve, impact or eom "
          "(add one, e.g. eom kane; or run dynsym simulate, linearize or eigenvalues on it)",
          file=sys.stderr)


def _latex(args) -> int:
    output, pdf = args.output, args.pdf
    if output and not is_stdio(output) and Path(output).suffix.lower() == ".pdf":
        # -o FILE.pdf: the document typeset there, its LaTeX beside it as FILE.tex
        output, pdf = str(Path(output).with_suffix(".tex")), True
    if pdf and (args.format != "latex" or not output or is_stdio(output)):
        raise DynsymError("--pdf needs the LaTeX format and an output file (-o FILE.tex "
                          "or -o FILE.pdf)")
    if args.recursive and not _urdf(args.file):
        raise DynsymError(f"{name_of(args.file)}: --recursive writes a robot's (.urdf) "
                          "recursive dynamics")
    from .output.pdf import compile_pdf
    report = (_robot_document if args.recursive else _document)(args)
    _emit(report, output)
    if pdf:
        with args.phases.phase("typesetting the PDF"):
            compile_pdf(report, Path(output).with_suffix(".pdf"))
    return EXIT_OK


def _document(args) -> str:
    """The worked solution of ``args.file``: its closed-form derivation."""
    from . import derive, load, source_text
    from .output.document import document
    phase = args.phases.phase
    with phase(f"reading {name_of(args.file)}"):
        data = read_bytes(args.file)
        model = load(name_of(args.file), data=data)
    _note_closed_form(name_of(args.file), model)
    with phase("deriving"):
        results = derive(model, method=args.method, explain=True)
    if results.asked_nothing:
        _nothing_asked(args.file, "derive (the document shows the model alone)")
    with phase("writing the document"):
        return document(model, results, source_text(name_of(args.file), data), args.format)


def _robot_document(args) -> str:
    """The recursive dynamics of the robot ``args.file`` (a URDF)."""
    from .build.robot_text import robot_dsl
    from .build.urdf import read_urdf
    from .eom import recursive
    from .output.robot import robot_document
    robot = read_urdf(read_bytes(args.file), name_of(args.file))
    with args.phases.phase("writing the document"):
        programs = recursive.inverse_dynamics(robot), recursive.mass_matrix(robot)
        return robot_document(robot, robot_dsl(robot, Path(name_of(args.file)).name),
                              programs, args.format)


def _convert(args) -> int:
    from .build.robot_text import joint_torques, robot_dsl
    from .build.urdf import read_urdf
    if not _urdf(args.file):
        raise DynsymError(f"{args.file}: dynsym convert reads a robot's .urdf file")
    from .numeric.robot_motion import torque_expressions
    robot = read_urdf(read_bytes(args.file), name_of(args.file), args.weld)
    torque_expressions(robot, args.torque)    # an unknown name refused, as --recursive does
    _emit(robot_dsl(robot, Path(name_of(args.file)).name, joint_torques(robot, args.torque)),
          args.output)
    return EXIT_OK


def _urdf(name) -> bool:
    """True for a ``.urdf`` file, or ``-`` (standard input) where a URDF is expected."""
    return is_stdio(name) or Path(name).suffix.lower() == ".urdf"


def _convert_parser(cmd) -> None:
    cmd.add_argument("file", help="a robot's .urdf file (- reads standard input)")
    cmd.add_argument("-o", "--output", help="write the DSL to this file (.dyn)")
    cmd.add_argument("--torque", action="append", default=[], metavar="JOINT=EXPR",
                     help="a joint's torque (force, prismatic) as an expression of the "
                          "coordinates, rates, constants and t, e.g. j1=-5*(j1 - 1) - j1'")
    cmd.add_argument("--weld", action="append", default=[], metavar="JOINT",
                     help="read this joint as fixed (a gripper's fingers, a mimic joint)")
    cmd.set_defaults(run=_convert)


def _robot_code(args) -> int:
    """``dynsym code ROBOT.urdf --lang c``: the robot's dynamics functions in C."""
    from .build.urdf import read_urdf
    from .numeric.robot import robot_source
    robot = read_urdf(Path(args.file).read_bytes(), args.file)
    _emit(robot_source(robot), args.output)
    return EXIT_OK


def _code(args) -> int:
    if args.lang == "c" and Path(name_of(args.file)).suffix.lower() == ".urdf":
        return _robot_code(args)
    from . import load
    from .codegen import LANGUAGES, Program
    from .codegen.program import program_name
    from .numeric.options import simulation_options
    model = load(name_of(args.file), data=read_bytes(args.file))
    options = simulation_options(model, args.set, args.init)
    stem = Path(args.output).stem if args.output and not is_stdio(args.output) else ""
    program = Program.of(model, options.params, options.initial, options.functions,
                         t_end=args.t_end, samples=args.samples, rtol=args.rtol,
                         atol=args.atol, name=program_name(stem))
    _emit(LANGUAGES[args.lang][0](program), args.output)
    return EXIT_OK


def _code_parser(cmd) -> None:
    cmd.add_argument("file", help="a .dyn problem file with masses (and an initial line), or "
                                  "a robot's .urdf (with --lang c: its dynamics functions); "
                                  "- reads a .dyn file from standard input")
    add_choice(cmd, "--lang", RegistryNames("dynsym.codegen", "LANGUAGES"),
               "the simulator's language", required=True)
    cmd.add_argument("-o", "--output", help="write the source to this file (- prints it)")
    cmd.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                     help="a constant's value, or a prescribed function's expression in t "
                          "(a constant the equations use left without a value is an "
                          "argument of the simulator)")
    cmd.add_argument("--init", action="append", default=[], metavar="Q=VALUE",
                     help="an initial value: q=..., q'=... (over the file's initial line)")
    cmd.add_argument("--t-end", type=float, default=10.0, help="default end time (10)")
    cmd.add_argument("--samples", type=int, default=1001, help="output times (1001)")
    cmd.add_argument("--rtol", type=float, default=1e-8)
    cmd.add_argument("--atol", type=float, default=1e-8)
    cmd.set_defaults(run=_code)


def _problem_arguments(command, formats, default: str, format_help: str) -> None:
    """The arguments of a subcommand reading one problem file: ``FILE --format -o
    --method``."""
    command.add_argument("file", help="a .dyn problem file (- reads standard input)")
    add_choice(command, "--format", formats, format_help, default=default)
    command.add_argument("-o", "--output",
                         help="write to this file instead of printing (- prints)")
    add_choice(command, "--method", EOM_METHODS,
               "derive the equations of motion by this method")
    add_progress(command)


def _derive_parser(cmd) -> None:
    _problem_arguments(cmd, FORMATS, "text", "output format (default: text)")
    cmd.add_argument("--raw", action="store_true",
                     help="skip simplification (faster, longer expressions)")
    cmd.add_argument("--explain", action="store_true",
                     help="with the text format, also the steps of each result and of the "
                          "equations of motion")
    cmd.set_defaults(run=_derive)


def _latex_parser(cmd) -> None:
    _problem_arguments(cmd, WRITERS, "latex",
                       "a LaTeX document (default) or Markdown with $$ math")
    cmd.add_argument("--pdf", action="store_true",
                     help="also typeset it: FILE.tex -> FILE.pdf (needs pdflatex; -o FILE.pdf "
                          "does the same)")
    cmd.add_argument("--recursive", action="store_true",
                     help="for a robot's .urdf: its recursive Newton-Euler and "
                          "composite-rigid-body algorithms instead of the closed form")
    cmd.set_defaults(run=_latex)


def _emit(report: str, output: str | None) -> None:
    write_text(report, output or "-")


def _eigenvalues(args) -> int:
    from .linear.command import study
    figure_out = args.plot is not None and is_stdio(args.plot)
    if figure_out and args.output is not None and is_stdio(args.output):
        raise DynsymError("--plot - and -o - both write to standard output: give one a file")
    report = study(name_of(args.file), args.instant, args.sweep, args.format, args.plot,
                   args.set, data=read_bytes(args.file))
    if figure_out and args.output is None:
        print(report, file=sys.stderr)          # the report gives way to the figure
    else:
        _emit(report, args.output)
    return EXIT_OK


def _linearize(args) -> int:
    from .linear.command import linearization
    _emit(linearization(name_of(args.file), args.instant, args.format, args.set,
                        data=read_bytes(args.file)), args.output)
    return EXIT_OK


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
    from .check.answers import load_answers, parse_answers
    from .check.checker import check, prepare
    from .check.verdict import REPORT_FORMATS
    from .sourcetext import decode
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
    _emit(REPORT_FORMATS[args.format](report), args.output)
    return EXIT_OK if report.all_correct else EXIT_WRONG


def _check_parser(cmd) -> None:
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
    from .check.grading import grade, write
    from .check.lms import write_format
    _refuse_stdio({"the folder of submissions": args.submissions,
                   "the output folder (-o)": args.output},
                  "grade reads one answers file per student and writes gradebook.csv and "
                  "grades.json: one student's answers are checked with dynsym check FILE "
                  "--answers -")
    _one_stdin(args.file, args.settings)
    data = read_bytes(args.file) if is_stdio(args.file) else None
    show = args.progress or (args.progress is None and sys.stderr.isatty())
    book = grade(name_of(args.file), args.submissions, args.settings, args.jobs,
                 scheduler=args.scheduler, progress=progress_bar() if show else None,
                 data=data)
    if args.format not in ("text", "json"):
        written = write_format(book, args.format, args.output,
                               "problem" if data is not None else Path(args.file).stem)
        print(f"graded {len(book.rows)} entries: {written}")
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
        print(f"graded {summary['students']} submissions (mean score {summary['mean']:g}, "
              f"{summary['unusable']} unusable): {table}, {report}")
    return EXIT_OK


def _grade_parser(cmd) -> None:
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
    from .check.autograder import write_bundle
    _refuse_stdio({"the bundle's folder (-o)": args.output}, "the bundle is a folder of files")
    folder = write_bundle(args.file, args.output)
    print(f"wrote the Gradescope autograder bundle {folder} (upload its contents zipped: "
          f"cd {folder} && zip -r ../autograder.zip .)")
    return EXIT_OK


def _autograder_parser(cmd) -> None:
    cmd.add_argument("file", help="the .dyn problem file (- reads standard input)")
    cmd.add_argument("-o", "--output", required=True, help="the bundle's folder (not -)")
    cmd.set_defaults(run=_autograder)


def _sweep(args) -> int:
    from .numeric.stepper import Settings
    from .numeric.sweep import Spec, run_study, write_table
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


def _sweep_parser(cmd) -> None:
    cmd.add_argument("file", help="a .dyn problem file with masses (or a robot's .urdf); - "
                                  "reads a .dyn file from standard input")
    cmd.add_argument("--set", action="append", default=[],
                     type=_parsed(".numeric.sweep", "Range"), metavar="NAME=START:STOP:COUNT",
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


def _operating_arguments(command) -> None:
    """``--set``, ``--format`` and ``-o`` of the commands about an instant."""
    command.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                         help="a constant's value (over the model's, under the instant's)")
    command.add_argument("--format", choices=("text", "json"), default="text")
    command.add_argument("-o", "--output", help="write the report to this file (- prints)")


def _examples(args) -> int:
    from . import bundled
    chosen = [bundled.find(args.name)] if args.name else list(bundled.examples())
    if args.output:
        if args.name and is_stdio(args.output):
            sys.stdout.write(chosen[0].path.read_text(encoding="utf-8"))
            return EXIT_OK
        written = bundled.copy(chosen, args.output)
        listing = [{"name": e.name, "path": str(w)} for e, w in zip(chosen, written)]
        lines = [f"copied {len(written)} example(s) to {args.output}"]
    else:
        if args.name and args.format == "text":
            sys.stdout.write(chosen[0].path.read_text(encoding="utf-8"))
            return EXIT_OK
        listing = [{"name": e.name, "title": e.title} for e in chosen]
        width = max(len(e.name) for e in chosen)
        lines = [f"{e.name:<{width}}  {e.title}" for e in chosen]
    print(json.dumps(listing, indent=2) if args.format == "json" else "\n".join(lines))
    return EXIT_OK


def _examples_parser(cmd) -> None:
    cmd.add_argument("name", nargs="?",
                     help="an example's name (as listed, or its file name): print it")
    cmd.add_argument("-o", "--output", metavar="DIR",
                     help="copy the example (default: all of them) into this folder "
                          "(- prints the named example)")
    cmd.add_argument("--format", choices=("text", "json"), default="text",
                     help="the list (or what was copied) as text (default) or JSON")
    cmd.set_defaults(run=_examples)


def _completion(args) -> int:
    import shtab
    _emit(shtab.complete(_parser(), args.shell).rstrip("\n"), args.output)
    return EXIT_OK


def _completion_parser(cmd) -> None:
    cmd.description = ("Print the completion script of a shell, e.g. for bash: dynsym "
                       "completion bash > ~/.local/share/bash-completion/completions/dynsym; "
                       "for zsh: dynsym completion zsh > ~/.zfunc/_dynsym")
    cmd.add_argument("shell", choices=("bash", "zsh", "tcsh"))
    cmd.add_argument("-o", "--output", help="write the script to this file (- prints it)")
    cmd.set_defaults(run=_completion)


def _eigenvalues_parser(cmd) -> None:
    cmd.add_argument("file", help="a .dyn problem file (- reads standard input)")
    cmd.add_argument("instant", help="the instant to linearize about")
    cmd.add_argument("--sweep", type=_parsed(".linear.command", "Grid"),
                     metavar="NAME=START:STOP:COUNT", help="vary a constant, e.g. v=0:10:101")
    cmd.add_argument("--plot", metavar="PNG", help="with --sweep: write the figure")
    _operating_arguments(cmd)
    cmd.set_defaults(run=_eigenvalues)


def _linearize_parser(cmd) -> None:
    cmd.add_argument("file", help="a .dyn problem file (- reads standard input)")
    cmd.add_argument("instant", help="the instant to linearize about")
    _operating_arguments(cmd)
    cmd.set_defaults(run=_linearize)


def _simulate_parser(cmd) -> None:
    from .numeric.command import add_simulate
    add_simulate(cmd)


def _serve_parser(cmd) -> None:
    from .serve.command import add_serve
    add_serve(cmd)


#: The subcommands as ``dynsym --help`` lists them: each one's name, summary and what adds
#: its arguments. Only the command run gets its arguments (the modules of the others are
#: not imported: ``simulate``'s and ``serve``'s would cost a start 39 kB of source).
COMMANDS = (
    ("derive", "answer the finds of a problem file", _derive_parser),
    ("latex", "write the worked solution as a document", _latex_parser),
    ("eigenvalues", "linearize about an instant (with constraints) and give the eigenvalues, "
                    "optionally over a range of one constant", _eigenvalues_parser),
    ("linearize", "the matrices A and B of z' = A z + B r about an instant, r the model's "
                  "inputs", _linearize_parser),
    ("simulate", "integrate the equations of motion", _simulate_parser),
    ("check", "check a student's answers to a problem", _check_parser),
    ("grade", "grade a folder of answers files, one per student", _grade_parser),
    ("autograder", "write a Gradescope autograder bundle", _autograder_parser),
    ("code", "write a standalone simulator in another language", _code_parser),
    ("convert", "write a URDF robot as a DSL file", _convert_parser),
    ("sweep", "simulate over ranges of constants (a parameter study), locally or on a Dask "
              "cluster", _sweep_parser),
    ("examples", "list the worked examples shipped with dynsym, print or copy them",
     _examples_parser),
    ("completion", "print a shell completion script", _completion_parser),
    ("serve", "the web checker: problem pages, live preview, feedback and a gradebook",
     _serve_parser),
)


def _parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line's parser: every subcommand's arguments, or only ``command``'s (the
    others listed by name and summary, as ``dynsym --help`` shows them)."""
    parser = argparse.ArgumentParser(
        prog="dynsym",
        description="Derive kinematics and equations of motion symbolically, and simulate.")
    parser.add_argument("--version", action="version", version=f"dynsym {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    for name, summary, add_arguments in COMMANDS:
        cmd = commands.add_parser(name, help=summary)
        if command is None or command == name:
            add_arguments(cmd)
    return parser


def _command_of(argv) -> str | None:
    """The subcommand ``argv`` names (its first word not an option: the top level's options
    take no value), or ``None``."""
    return next((word for word in argv if not word.startswith("-")), None)


def main(argv=None) -> int:
    """Run the command line; return the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    args = _parser(_command_of(argv)).parse_args(argv)
    progress = getattr(args, "progress", None)          # --progress / --no-progress
    args.phases = Phases() if progress is None else Phases(show=progress)
    try:
        return args.run(args)
    except KeyboardInterrupt:
        print(f"dynsym: interrupted while {args.phases.where()} (after "
              f"{args.phases.elapsed():.1f} s)", file=sys.stderr)
        return EXIT_INTERRUPTED
    except DynsymError as exc:
        # a problem of the whole model (no line of its own) is the file's
        file = getattr(args, "file", None) if isinstance(exc, ModelError) else None
        print(exc.render(file and name_of(file)), file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:
        # the reader stopped early (``dynsym derive ... | head``): not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except OSError as exc:
        print(printable(f"error: {exc.filename or args.file}: {exc.strerror}"),
              file=sys.stderr)
        return EXIT_INPUT


def run() -> None:
    """Console-script entry point.

    A command allocates many short-lived objects (sympy's and symengine's trees) and
    makes few reference cycles: the collector's youngest generation is collected every
    100 000 allocations instead of every 700 (mypy's entry point does the same), which
    takes 5-8 % off a derivation's CPU time and changes no result."""
    gc.set_threshold(100_000, 20, 100)
    sys.exit(main())
