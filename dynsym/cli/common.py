"""What the ``dynsym`` commands share: their exit statuses, the arguments of a command
reading one problem file, writing a report, and the notes they print on standard error."""

from __future__ import annotations

import sys
from pathlib import Path

from ..choices import RegistryNames, add_choice
from ..progress import add_progress
from ..streams import is_stdio, name_of, write_text

# (the registries behind the choices are imported when a command needs them: a cached
# ``dynsym simulate`` starts without sympy)
EOM_METHODS = RegistryNames("dynsym.eom", "METHODS")

EXIT_OK, EXIT_WRONG, EXIT_INPUT = 0, 1, 2
#: The status after Ctrl-C (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130


def note_closed_form(name: str, model) -> None:
    """Tell the user, on standard error, before a robot's slow closed form starts."""
    if not name.lower().endswith(".urdf"):
        return          # a .dyn file: the URDF reader (and the robot model) not imported
    from ..build.urdf import closed_form_note
    note = closed_form_note(name, len(model.coordinates))
    if note:
        print(note, file=sys.stderr)


def nothing_asked(file, what: str) -> None:
    """Tell the user, on standard error, that ``file`` asks nothing the command answers."""
    print(f"{name_of(file)}: nothing to {what}: the file asks no find, solve, impact or eom "
          "(add one, e.g. eom kane; or run dynsym simulate, linearize or eigenvalues on it)",
          file=sys.stderr)


def is_urdf(name) -> bool:
    """True for a ``.urdf`` file, or ``-`` (standard input) where a URDF is expected."""
    return is_stdio(name) or Path(name).suffix.lower() == ".urdf"


def problem_arguments(command, formats, default: str, format_help: str) -> None:
    """The arguments of a subcommand reading one problem file: ``FILE --format -o
    --method``."""
    command.add_argument("file", help="a .dyn problem file (- reads standard input)")
    add_choice(command, "--format", formats, format_help, default=default)
    command.add_argument("-o", "--output",
                         help="write to this file instead of printing (- prints)")
    add_choice(command, "--method", EOM_METHODS,
               "derive the equations of motion by this method")
    add_progress(command)


def emit(report: str, output: str | None) -> None:
    """Write ``report`` to the file ``output`` (``None`` or ``-``: standard output)."""
    write_text(report, output or "-")
