"""``dynsym derive FILE``: the answers to a problem file's finds, solves and eom."""

from __future__ import annotations

from ..choices import RegistryNames
from ..streams import name_of, read_bytes
from .common import EXIT_OK, emit, note_closed_form, nothing_asked, problem_arguments

FORMATS = RegistryNames("dynsym.output.formats", "FORMATS")


def _derive(args) -> int:
    from .. import derive, load
    from ..output.formats import FORMATS as formats
    phase = args.phases.phase
    with phase(f"reading {name_of(args.file)}"):
        model = load(name_of(args.file), data=read_bytes(args.file))
    note_closed_form(name_of(args.file), model)
    with phase("deriving"):
        results = derive(model, simplify=not args.raw, method=args.method, explain=args.explain)
    with phase("writing the report"):
        report = formats[args.format](results)
    if results.asked_nothing:
        nothing_asked(args.file, "derive")
    emit(report, args.output)
    return EXIT_OK


def add_derive(cmd) -> None:
    """The arguments of ``dynsym derive``."""
    problem_arguments(cmd, FORMATS, "text", "output format (default: text)")
    cmd.add_argument("--raw", action="store_true",
                     help="skip simplification (faster, longer expressions)")
    cmd.add_argument("--explain", action="store_true",
                     help="with the text format, also the steps of each result and of the "
                          "equations of motion")
    cmd.set_defaults(run=_derive)
