"""What a standalone simulator needs: the system, the numbers, and the run's settings.

A :class:`Program` is language-neutral; the writers in :mod:`dynsym.codegen` turn it into
source text. Parameter values are the model's given values with the overrides applied, the
initial state is the model's ``initial`` line with its overrides, all as floats, so the
generated code has no free symbol left. A constant the equations use but nothing gives a
value is an *argument* of the simulator: the command line gives it (before ``t_end``),
MATLAB's function takes it, and a run without it stops with :meth:`Program.missing`'s
message.

Examples
--------
>>> import dynsym
>>> text = '''
... constants m = 2, k = 8
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... spring P, O: k
... initial x = 1, x' = 0
... '''
>>> program = Program.of(dynsym.parse(text))
>>> program.system.state_names, program.parameters, program.initial
(('x', "x'"), (2.0, 8.0), (1.0, 0.0))
>>> free = Program.of(dynsym.parse(text.replace("k = 8", "k")))    # k: an argument
>>> free.parameters, free.argument_names, free.usage
((2.0, nan), ('k',), 'k [t_end]')
>>> free.missing(0)
'the constant k has no value: give it as argument 1 (arguments: k [t_end])'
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


def _symbols(exprs) -> set:
    """The symbols ``exprs`` use."""
    return {v for e in exprs for v in sp.sympify(e).free_symbols}


def _initial_arguments(model: Model, system: OdeSystem, arguments: list) -> list[Diagnostic]:
    """The arguments (constants without a value) that the constraints use: the initial
    state is solved from them when the program is written, so they need a value then."""
    if not system.constraint_names:
        return []
    needed = _symbols(system.constraint_errors)
    return [Diagnostic(f"the constant {name} has no value, and the constraints use it: the "
                       "initial state is solved from them when the simulator is written",
                       model.constant(name).span, hint=f"give it, e.g. --set {name}=1")
            for name, symbol in zip(system.parameter_names, system.parameters)
            if name in arguments and symbol in needed]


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
    arguments: tuple = ()          # indices of the parameters the run is given (NaN here)

    def __post_init__(self):
        if not (0 < self.t_end < float("inf")) or self.samples < 2:
            raise ModelError(Diagnostic(
                f"a simulator runs to a positive end time at 2 or more samples, not "
                f"t_end = {self.t_end}, samples = {self.samples}",
                hint="give e.g. --t-end 10 --samples 1001"))
        if program_name(self.name, "") != self.name:
            raise ModelError(Diagnostic(
                f"{self.name!r} cannot name a generated program",
                hint="use an ASCII letter, then letters, digits and _ (not a keyword)"))

    @staticmethod
    def of(model: Model, params: dict | None = None, initial: dict | None = None,
           functions: dict | None = None, **settings) -> "Program":
        """The program of ``model`` (equations by its ``eom`` method, else Kane's).

        The constants the equations use without a value become the program's
        :attr:`arguments`; one they do not use (a reaction solved for at an instant, a
        rate an instant gives) needs no value, as in ``dynsym simulate``, and is stored
        as 0.

        Raises
        ------
        ModelError
            Listing initial values or prescribed functions without a value, and
            arguments the initial state needs (it is computed here).
        """
        system = OdeSystem.of(model, derive_eom(model), functions)
        values = {**system.defaults, **resolve_parameters(params or {}, system.defaults)}
        names = system.parameter_names
        used = _symbols(list(system.rates) + list(system.mass_matrix) + list(system.forcing))
        arguments = tuple(i for i, (name, symbol) in enumerate(zip(names, system.parameters))
                          if name not in values and symbol in used)
        unused = {n: 0.0 for n, symbol in zip(names, system.parameters) if symbol not in used}
        problems = parameter_problems(model, [n for i, n in enumerate(names)
                                              if i not in arguments], {**unused, **values}) \
            + initial_problems(system, initial) \
            + _initial_arguments(model, system, [names[i] for i in arguments])
        if problems:                      # every missing value at once, each at its line
            raise ModelError(problems)
        p = tuple(float(values.get(name, unused.get(name, "nan"))) for name in names)
        y0 = initial_state(system, initial, {n: v for n, v in zip(names, p) if n in values})
        return Program(system, p, tuple(float(v) for v in y0),
                       source_name=model.source_name,
                       units=state_units(model, system.state_names),
                       parameter_units=parameter_units(model, names),
                       arguments=arguments, **settings)

    @property
    def argument_names(self) -> tuple[str, ...]:
        """The names of the constants the run is given, in the order of the arguments."""
        return tuple(self.system.parameter_names[i] for i in self.arguments)

    @property
    def stored_parameters(self) -> tuple[float, ...]:
        """The parameter values as the generated file stores them: 0.0 in place of each
        argument (the run writes its value there before integrating)."""
        return tuple(0.0 if i in self.arguments else v for i, v in enumerate(self.parameters))

    @property
    def usage(self) -> str:
        """The command line's arguments: ``k m [t_end]``."""
        return " ".join([*self.argument_names, "[t_end]"])

    def missing(self, k: int) -> str:
        """The message of a run lacking its argument ``k`` (from 0)."""
        return (f"the constant {self.argument_names[k]} has no value: give it as argument "
                f"{k + 1} (arguments: {self.usage})")

    def not_a_number(self, k: int) -> str:
        """The message of a run whose argument ``k`` (from 0) is not a finite number."""
        return (f"the constant {self.argument_names[k]} (argument {k + 1}) is not a finite "
                "number")

    @property
    def bad_t_end(self) -> str:
        """The message of a run whose end time is not a positive finite number (``dynsym
        simulate`` refuses it too: a negative one printed times running backwards beside
        the initial state, NaN a header alone)."""
        return f"t_end (argument {self.t_end_argument}) is not a positive number"

    @property
    def too_many(self) -> str:
        """The message of a run given more arguments than it reads."""
        return f"too many arguments (arguments: {self.usage})"

    @property
    def t_end_argument(self) -> int:
        """The position of ``t_end`` on the command line (from 1), after the arguments."""
        return len(self.arguments) + 1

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
                + ", ".join(f"argument {self.arguments.index(i) + 1}" if i in self.arguments
                            else repr(v) for i, v in enumerate(self.parameters)) + "].",
                *self._arguments_line,
                f"Output: CSV, header line {self.csv_header}, at {self.samples} times from 0 "
                f"to t_end = {self.t_end!r} (argument {self.t_end_argument}, optional), "
                f"rtol {self.rtol!r}, atol {self.atol!r}."]

    @property
    def _arguments_line(self) -> list[str]:
        """The header's line naming the arguments, if any."""
        if not self.arguments:
            return []
        units = [self.parameter_units[i] for i in self.arguments] if self.parameter_units \
            else ()
        which = "constants" if len(self.arguments) > 1 else "a constant"
        return [f"Arguments: {self.usage}: "
                + ", ".join(_with_units(self.argument_names, units))
                + f" ({which} without a value in the model, required), then t_end."]
