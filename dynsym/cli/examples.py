"""``dynsym examples`` and ``completion``: what dynsym ships, its worked examples and its
shell completion scripts."""

from __future__ import annotations

import json
import sys

from ..streams import is_stdio
from .common import EXIT_OK, emit


def _examples(args) -> int:
    from .. import bundled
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


def add_examples(cmd) -> None:
    """The arguments of ``dynsym examples``."""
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
    from . import _parser           # the whole command line's, every command's arguments
    emit(shtab.complete(_parser(), args.shell).rstrip("\n"), args.output)
    return EXIT_OK


def add_completion(cmd) -> None:
    """The arguments of ``dynsym completion``."""
    cmd.description = ("Print the completion script of a shell, e.g. for bash: dynsym "
                       "completion bash > ~/.local/share/bash-completion/completions/dynsym; "
                       "for zsh: dynsym completion zsh > ~/.zfunc/_dynsym")
    cmd.add_argument("shell", choices=("bash", "zsh", "tcsh"))
    cmd.add_argument("-o", "--output", help="write the script to this file (- prints it)")
    cmd.set_defaults(run=_completion)
