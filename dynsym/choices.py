"""Command-line choices read from a registry on first use.

The ``dynsym`` command offers the names of registries (formats, methods, back ends) as
``argparse`` choices. Importing those registries would import sympy on every start, even
for a ``dynsym simulate`` served from the cache; a :class:`RegistryNames` imports its
module only when argparse checks a value given for the option or prints the help (an
option given these choices needs a ``metavar``: argparse otherwise lists the choices as
the option is added; :func:`add_choice` sets one).

Examples
--------
>>> names = RegistryNames("dynsym.numeric.backends", "BACKENDS")
>>> "c" in names, sorted(names)
(True, ['c', 'lambdify'])
>>> import argparse
>>> parser = argparse.ArgumentParser(prog="demo")
>>> add_choice(parser, "--backend", names, "code back end")
>>> parser.parse_args(["--backend", "c"]).backend
'c'
>>> "one of c, lambdify" in parser.format_help()
True
"""

from __future__ import annotations

from importlib import import_module


class RegistryNames:
    """The keys of the mapping ``attribute`` of ``module``, looked up when first asked."""

    def __init__(self, module: str, attribute: str):
        self.module, self.attribute = module, attribute

    def _names(self) -> list:
        return sorted(getattr(import_module(self.module), self.attribute))

    def __contains__(self, name) -> bool:
        return name in self._names()

    def __iter__(self):
        return iter(self._names())

    def __repr__(self) -> str:
        return f"RegistryNames({self.module!r}, {self.attribute!r})"


def add_choice(parser, flag: str, names: RegistryNames, help: str = "", **options) -> None:
    """Add the option ``flag`` taking one of ``names`` (listed in its help)."""
    listed = "one of %(choices)s"
    parser.add_argument(flag, choices=names, metavar=flag.lstrip("-").upper(),
                        help=f"{help}; {listed}" if help else listed, **options)
