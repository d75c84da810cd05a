"""``dynsym latex``, ``convert`` and ``code``: a problem's worked solution as a document,
a URDF robot as a DSL file, a standalone simulator in another language."""

from __future__ import annotations

from pathlib import Path

from ..choices import RegistryNames, add_choice
from ..errors import DynsymError
from ..streams import is_stdio, name_of, read_bytes
from .common import EXIT_OK, emit, is_urdf, note_closed_form, nothing_asked, problem_arguments

WRITERS = RegistryNames("dynsym.output.document", "WRITERS")


def _latex(args) -> int:
    output, pdf = args.output, args.pdf
    if output and not is_stdio(output) and Path(output).suffix.lower() == ".pdf":
        # -o FILE.pdf: the document typeset there, its LaTeX beside it as FILE.tex
        output, pdf = str(Path(output).with_suffix(".tex")), True
    if pdf and (args.format != "latex" or not output or is_stdio(output)):
        raise DynsymError("--pdf needs the LaTeX format and an output file (-o FILE.tex "
                          "or -o FILE.pdf)")
    if args.recursive and not is_urdf(args.file):
        raise DynsymError(f"{name_of(args.file)}: --recursive writes a robot's (.urdf) "
                          "recursive dynamics")
    from ..output.pdf import compile_pdf
    report = (_robot_document if args.recursive else _document)(args)
    emit(report, output)
    if pdf:
        with args.phases.phase("typesetting the PDF"):
            compile_pdf(report, Path(output).with_suffix(".pdf"))
    return EXIT_OK


def _document(args) -> str:
    """The worked solution of ``args.file``: its closed-form derivation."""
    from .. import derive, load, source_text
    from ..output.document import document
    phase = args.phases.phase
    with phase(f"reading {name_of(args.file)}"):
        data = read_bytes(args.file)
        model = load(name_of(args.file), data=data)
    note_closed_form(name_of(args.file), model)
    with phase("deriving"):
        results = derive(model, method=args.method, explain=True)
    if results.asked_nothing:
        nothing_asked(args.file, "derive (the document shows the model alone)")
    with phase("writing the document"):
        return document(model, results, source_text(name_of(args.file), data), args.format)


def _robot_document(args) -> str:
    """The recursive dynamics of the robot ``args.file`` (a URDF)."""
    from ..build.robot_text import robot_dsl
    from ..build.urdf import read_urdf
    from ..eom import recursive
    from ..output.robot import robot_document
    robot = read_urdf(read_bytes(args.file), name_of(args.file))
    with args.phases.phase("writing the document"):
        programs = recursive.inverse_dynamics(robot), recursive.mass_matrix(robot)
        return robot_document(robot, robot_dsl(robot, Path(name_of(args.file)).name),
                              programs, args.format)


def add_latex(cmd) -> None:
    """The arguments of ``dynsym latex``."""
    problem_arguments(cmd, WRITERS, "latex",
                       "a LaTeX document (default) or Markdown with $$ math")
    cmd.add_argument("--pdf", action="store_true",
                     help="also typeset it: FILE.tex -> FILE.pdf (needs pdflatex; -o FILE.pdf "
                          "does the same)")
    cmd.add_argument("--recursive", action="store_true",
                     help="for a robot's .urdf: its recursive Newton-Euler and "
                          "composite-rigid-body algorithms instead of the closed form")
    cmd.set_defaults(run=_latex)


def _convert(args) -> int:
    from ..build.robot_text import joint_torques, robot_dsl
    from ..build.urdf import read_urdf
    if not is_urdf(args.file):
        raise DynsymError(f"{args.file}: dynsym convert reads a robot's .urdf file")
    from ..numeric.robot_motion import torque_expressions
    robot = read_urdf(read_bytes(args.file), name_of(args.file), args.weld)
    torque_expressions(robot, args.torque)    # an unknown name refused, as --recursive does
    emit(robot_dsl(robot, Path(name_of(args.file)).name, joint_torques(robot, args.torque)),
          args.output)
    return EXIT_OK


def add_convert(cmd) -> None:
    """The arguments of ``dynsym convert``."""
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
    from ..build.urdf import read_urdf
    from ..numeric.robot import robot_source
    robot = read_urdf(Path(args.file).read_bytes(), args.file)
    emit(robot_source(robot), args.output)
    return EXIT_OK


def _code(args) -> int:
    if args.lang == "c" and Path(name_of(args.file)).suffix.lower() == ".urdf":
        return _robot_code(args)
    from .. import load
    from ..codegen import LANGUAGES, Program
    from ..codegen.program import program_name
    from ..numeric.options import simulation_options
    model = load(name_of(args.file), data=read_bytes(args.file))
    options = simulation_options(model, args.set, args.init)
    stem = Path(args.output).stem if args.output and not is_stdio(args.output) else ""
    program = Program.of(model, options.params, options.initial, options.functions,
                         t_end=args.t_end, samples=args.samples, rtol=args.rtol,
                         atol=args.atol, name=program_name(stem))
    emit(LANGUAGES[args.lang][0](program), args.output)
    return EXIT_OK


def add_code(cmd) -> None:
    """The arguments of ``dynsym code``."""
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
