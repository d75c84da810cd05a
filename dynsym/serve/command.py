"""``dynsym serve PROBLEMS_DIR``: the arguments, and the web checker started by uvicorn.

The web libraries are imported when the command runs, not when ``dynsym`` starts.

Examples
--------
>>> import argparse
>>> parser = argparse.ArgumentParser(prog="dynsym")
>>> add_serve(parser.add_subparsers(dest="command").add_parser("serve"))
>>> args = parser.parse_args(["serve", "problems/ch1", "--open", "--port", "8001",
...                           "--check-burst", "20", "--checks-per-second", "0.5"])
>>> args.port, args.open, database_url(args)
(8001, True, 'sqlite:///problems/ch1/submissions.sqlite')
>>> limits = request_limits(args)
>>> limits.check_burst, limits.checks_per_second, limits.preview_burst
(20, 0.5, 30)
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import fields
from pathlib import Path

from ..errors import DynsymError
from .guard import LIMIT_OPTIONS, RequestLimits

#: The database file made in the problems folder when no ``--db`` is given.
DEFAULT_DATABASE = "submissions.sqlite"


#: Addresses only this machine reaches.
LOOPBACK = ("127.0.0.1", "::1", "localhost")


def database_url(args) -> str:
    return args.db or f"sqlite:///{Path(args.problems) / DEFAULT_DATABASE}"


def request_limits(args) -> RequestLimits:
    """The limits the options give, the others as :class:`RequestLimits` has them."""
    return RequestLimits(**{name: getattr(args, name) for name in LIMIT_OPTIONS
                            if getattr(args, name) is not None})


def _positive(kind: type):
    """An argparse type: a positive number of ``kind`` (``int``: a whole number)."""
    def convert(text: str):
        try:
            value = kind(text)
        except ValueError:
            value = None
        if value is None or not 0 < value < math.inf:
            raise argparse.ArgumentTypeError(
                f"expected a positive {'whole number' if kind is int else 'number'}, got "
                f"{text!r}")
        return value
    return convert


def _add_limits(cmd) -> None:
    """An option per request limit (``--check-burst N``), its default the server's."""
    group = cmd.add_argument_group("request limits (429 with Retry-After past a rate)")
    for limit in fields(RequestLimits):
        kind = int if limit.type in (int, "int") else float
        group.add_argument(LIMIT_OPTIONS[limit.name], dest=limit.name, type=_positive(kind),
                           metavar="N" if kind is int else "RATE",
                           help=f"{limit.metadata['help']} ({limit.default})")


def run_serve(args) -> int:
    from .store import Store
    if not Path(args.problems).is_dir():
        raise NotADirectoryError(2, "not a folder of problems", args.problems)
    store = Store(database_url(args))
    if args.issue_tokens:
        from .tokens import issue_tokens
        issued = issue_tokens(store, args.issue_tokens, args.output)
        if issued.path is None:               # -o -: the tokens on standard output
            print(issued.listing, end="")
            print(f"instructor token: {issued.instructor}", file=sys.stderr)
            return 0
        print(f"issued {issued.students} student tokens: {issued.path} (keep it private)")
        print(f"instructor token: {issued.instructor}")
        return 0
    if args.output:
        raise DynsymError("-o/--output is where --issue-tokens writes the tokens; without "
                          "--issue-tokens there is nothing to write")
    import uvicorn
    from .app import create_app
    app = create_app(args.problems, store, open_access=args.open, jobs=args.jobs,
                     limits=request_limits(args))
    mode = "open: no tokens" if args.open else "students log in with their tokens"
    if args.open and args.host not in LOOPBACK:
        print(f"dynsym serve: warning: --open on {args.host}: anyone who reaches it may "
              f"submit and read the gradebook", file=sys.stderr)
    print(f"dynsym serve: http://{args.host}:{args.port}/ ({mode}); database "
          f"{database_url(args)}", flush=True)
    uvicorn.run(app, host=args.host, port=args.port, log_level=args.log_level,
                timeout_graceful_shutdown=5)
    return 0


def add_serve(cmd) -> None:
    """Give the ``serve`` subcommand's parser ``cmd`` its arguments."""
    cmd.add_argument("problems", help="a folder of .dyn problem files")
    cmd.add_argument("--host", default="127.0.0.1", help="address to listen on (127.0.0.1)")
    cmd.add_argument("--port", type=int, default=8000, help="port (8000)")
    cmd.add_argument("--db", metavar="URL",
                     help="sqlite:///PATH or postgresql://USER@HOST/DB (default: "
                          f"{DEFAULT_DATABASE} in the problems folder)")
    cmd.add_argument("--open", action="store_true",
                     help="no tokens: anyone who reaches the server may check and see the "
                          "gradebook (a student's own machine, a demo)")
    cmd.add_argument("--issue-tokens", metavar="ROSTER.csv",
                     help="issue a token per student of the roster (and the instructor's), "
                          "write ROSTER.tokens.csv, and exit")
    cmd.add_argument("-o", "--output", metavar="FILE",
                     help="with --issue-tokens: write the roster with its tokens here "
                          "(default ROSTER.tokens.csv; - prints it)")
    cmd.add_argument("--jobs", type=int, help="checks run at once (default: all CPUs)")
    cmd.add_argument("--log-level", default="info",
                     choices=("critical", "error", "warning", "info", "debug"))
    _add_limits(cmd)
    cmd.set_defaults(run=run_serve, file=None)
