"""``-`` as a file name: standard input for what a command reads, standard output for what
it writes (the convention of ``cat``, ``tar`` and ``json.tool``).

Examples
--------
>>> name_of("-"), name_of("pend.dyn")
('<stdin>', 'pend.dyn')
>>> write_text("x = 1", "-")
x = 1
"""

from __future__ import annotations

import sys
from pathlib import Path

#: The file name that stands for standard input or output.
STDIO = "-"


def is_stdio(name) -> bool:
    """True when ``name`` is ``-``."""
    return str(name) == STDIO


def name_of(name) -> str:
    """How messages name the input ``name``: ``<stdin>`` for ``-``."""
    return "<stdin>" if is_stdio(name) else str(name)


def read_bytes(name) -> bytes:
    """The bytes of the file ``name``, or of standard input for ``-``."""
    return sys.stdin.buffer.read() if is_stdio(name) else Path(name).read_bytes()


def write_text(text: str, name) -> None:
    """Write ``text`` and a line break to the file ``name``, or print it for ``-``."""
    if is_stdio(name):
        print(text)
    else:
        Path(name).write_text(text + "\n", encoding="utf-8")


def binary_target(name):
    """Where to write binary output ``name``: standard output's buffer for ``-``, else the
    path (what matplotlib's ``savefig`` and Pillow's ``save`` accept)."""
    return sys.stdout.buffer if is_stdio(name) else name
