"""``python -m dynsym``: the same as the ``dynsym`` command."""

from .cli import run

run()
