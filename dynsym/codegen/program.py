"""What a standalone simulator needs: the system, the numbers, and the run's settings.

A :class:`Program` is language-neutral; the writers in :mod:`dynsym.codegen` turn it into
source text. Parameter values are the model's given values with the overrides applied, the
initial state is the model's ``initial`` line with its overrides, all as floats, so the
generated code has no free symbol left.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse('''
... constants m = 2, k = 8
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... spring P, O: k
... initial x = 1, x' = 0
... ''')
>>> program = Program.of(model)
>>> program.system.state_names, program.parameters, program.initial
(('x', "x'"), (2.0, 8.0), (1.0, 0.0))
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import sympy as sp

from ..eom import derive_eom
from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..numeric.initial import initial_problems, initial_state
from ..numeric.motion import csv_header
from ..numeric.rhs import parameter_problems
from ..numeric.simulation import resolve_parameters
from ..numeric.system import OdeSystem
from ..queries.dimensions import parameter_units, state_units


#: The characters a file name keeps in a generated file's comments: none of them starts,
#: ends or continues a comment or string in C, Python, Rust, Fortran, Julia or MATLAB
#: (no quote, backslash, ``*``, ``#``, ``%``, ``!``, ``?`` (C trigraphs), line break).
INERT = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                  " _-.,:;/+=@()[]{}<>^~&$'")

#: Words a program's function cannot be named: MATLAB's and GNU Octave's keywords.
KEYWORDS = frozenset("""break case catch classdef continue else elseif end for function
    global if otherwise parfor persistent return spmd switch try while do until
    unwind_protect unwind_protect_cleanup end_try_catch end_unwind_protect endfor endif
    endfunction endwhile endswitch endparfor endspmd endclassdef enumeration events
    methods properties""".split())


def inert(text: str) -> str:
    r"""``text`` (a file name or path) spelled with :data:`INERT` characters only, every
    other character as ``\xNN``, ``\uNNNN`` or ``\UNNNNNNNN``: it reads the same in
    every generated language's comments and cannot end them.

    Examples
    --------
    >>> print(inert('pend*/ "x".dyn'))
    pend\x2a/ \x22x\x22.dyn
    >>> print(inert("a\nb\u2028"))
    a\x0ab\u2028
    """
    return "".join(c if c in INERT else (f"\\x{ord(c):02x}" if ord(c) < 0x100 else
                                         f"\\u{ord(c):04x}" if ord(c) < 0x10000 else
                                         f"\\U{ord(c):08x}") for c in text)


def program_name(stem: str, default: str = "simulate") -> str:
    """``stem`` (an output file's name without suffix) when every generated language takes
    it as a function name (an ASCII letter, then letters, digits and ``_``; not a keyword),
    else ``default``.

    Examples
    --------
    >>> [program_name(stem) for stem in ("pendulum", "end", "x\u00e9", "_a")]
    ['pendulum', 'simulate', 'simulate', 'simulate']
    """
    if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,62}", stem) and stem not in KEYWORDS:
        return stem
    return default


def _with_units(names, units) -> list[str]:
    """``x [m]`` for each name with its unit (the names alone without units). A unit's
    text is names, digits and ``*/^()`` between them: it never ends a comment."""
    return [f"{name} [{unit}]" for name, unit in zip(names, units)] if units else list(names)


@dataclass(frozen=True)
class Program:
    """A simulator's content: ``system`` (state and parameter order), parameter values
    and initial state (floats, in that order), end time, output samples, tolerances, and
    its ``name`` (an identifier: MATLAB calls a function file by its name)."""

    system: OdeSystem
    parameters: tuple
    initial: tuple
    t_end: float = 10.0
    samples: int = 1001
    rtol: float = 1e-8
    atol: float = 1e-8
    source_name: str = "<model>"
    name: str = "simulate"
    units: tuple = ()              # each state's unit, in a model with units
    parameter_units: tuple = ()    # each parameter's

    def __post_init__(self):
        if program_name(self.name, "") != self.name:
            raise ModelError(Diagnostic(
                f"{self.name!r} cannot name a generated program",
                hint="use an ASCII letter, then letters, digits and _ (not a keyword)"))

    @staticmethod
    def of(model: Model, params: dict | None = None, initial: dict | None = None,
           functions: dict | None = None, **settings) -> "Program":
        """The program of ``model`` (equations by its ``eom`` method, else Kane's).

        Raises
        ------
        ModelError
            Listing parameters, initial values or prescribed functions without a value.
        """
        system = OdeSystem.of(model, derive_eom(model), functions)
        values = {**system.defaults, **resolve_parameters(params or {}, system.defaults)}
        problems = parameter_problems(model, system.parameter_names, values) \
            + initial_problems(system, initial)
        if problems:                      # every missing value at once, each at its line
            raise ModelError(problems)
        p = tuple(float(values[name]) for name in system.parameter_names)
        y0 = initial_state(system, initial, dict(zip(system.parameter_names, p)))
        return Program(system, p, tuple(float(v) for v in y0),
                       source_name=model.source_name,
                       units=state_units(model, system.state_names),
                       parameter_units=parameter_units(model, system.parameter_names),
                       **settings)

    def reduced(self) -> tuple[list, list, list, list]:
        """``(replacements, rates, mass matrix entries (row-major), forcing)``: the
        right-hand side's expressions with common subexpressions ``x0, x1, ...`` taken
        out once, for the writers that do their own CSE."""
        s = self.system
        n, size = s.n_coordinates, s.mass_matrix.rows
        exprs = list(s.rates) + list(s.mass_matrix) + list(s.forcing)
        replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
        return (replacements, reduced[:n], reduced[n:n + size * size],
                reduced[n + size * size:])

    @property
    def csv_header(self) -> str:
        """The CSV's header line, as ``dynsym simulate`` writes it (``t [s],x [m],...``
        in a model with units)."""
        return csv_header(self.system.state_names, self.units)

    @property
    def header(self) -> list[str]:
        """The documentation every generated file starts with (comment text, no markers): the
    problem file's name in :func:`inert` characters, so that no name ends the comment."""
        s = self.system
        return [f"Standalone simulator of {inert(self.source_name)}, generated by dynsym.",
                "State y = [" + ", ".join(_with_units(s.state_names, self.units))
                + "] (coordinates, then their rates or the declared speeds).",
                "Parameters p = [" + ", ".join(_with_units(s.parameter_names,
                                                           self.parameter_units)) + "] = ["
                + ", ".join(repr(v) for v in self.parameters) + "].",
                f"Output: CSV '{self.csv_header}' at {self.samples} times from 0 "
                f"to t_end = {self.t_end!r} (first argument), rtol {self.rtol!r}, "
                f"atol {self.atol!r}."]
