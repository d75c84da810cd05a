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
import os
import sys
from importlib import import_module

from ..version import __version__
from ..errors import DynsymError, ModelError, printable
from ..progress import Phases
from ..streams import name_of
from .common import EXIT_INPUT, EXIT_INTERRUPTED, EXIT_OK, EXIT_WRONG

__all__ = ["EXIT_INPUT", "EXIT_INTERRUPTED", "EXIT_OK", "EXIT_WRONG", "main", "run"]


#: The subcommands as ``dynsym --help`` lists them: each one's name, summary, and the module
#: and function that add its arguments. Only the command run gets its arguments, and only
#: its module is imported (the others', ``simulate``'s and ``serve``'s included, would
#: cost every start the compiling of their source).
COMMANDS = (
    ("derive", "answer the finds of a problem file", ".derive", "add_derive"),
    ("latex", "write the worked solution as a document", ".documents", "add_latex"),
    ("eigenvalues", "linearize about an instant (with constraints) and give the eigenvalues, "
                    "optionally over a range of one constant", ".studies", "add_eigenvalues"),
    ("linearize", "the matrices A and B of z' = A z + B r about an instant, r the model's "
                  "inputs", ".studies", "add_linearize"),
    ("simulate", "integrate the equations of motion", "..numeric.command", "add_simulate"),
    ("check", "check a student's answers to a problem", ".grading", "add_check"),
    ("grade", "grade a folder of answers files, one per student", ".grading", "add_grade"),
    ("autograder", "write a Gradescope autograder bundle", ".grading", "add_autograder"),
    ("code", "write a standalone simulator in another language", ".documents", "add_code"),
    ("convert", "write a URDF robot as a DSL file", ".documents", "add_convert"),
    ("sweep", "simulate over ranges of constants (a parameter study), locally or on a Dask "
              "cluster", ".studies", "add_sweep"),
    ("examples", "list the worked examples shipped with dynsym, print or copy them",
     ".examples", "add_examples"),
    ("completion", "print a shell completion script", ".examples", "add_completion"),
    ("serve", "the web checker: problem pages, live preview, feedback and a gradebook",
     "..serve.command", "add_serve"),
)


def _parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line's parser: every subcommand's arguments, or only ``command``'s (the
    others listed by name and summary, as ``dynsym --help`` shows them)."""
    parser = argparse.ArgumentParser(
        prog="dynsym",
        description="Derive kinematics and equations of motion symbolically, and simulate.")
    parser.add_argument("--version", action="version", version=f"dynsym {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    for name, summary, module, function in COMMANDS:
        cmd = commands.add_parser(name, help=summary)
        if command is None or command == name:
            getattr(import_module(module, __name__), function)(cmd)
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
