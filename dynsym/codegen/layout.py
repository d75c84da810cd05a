"""What the generated simulators share: the Dormand-Prince 5(4) tableau of the stepper
that the Rust, Fortran, Julia and MATLAB ones run, and, for the array languages counting
from 1 (Fortran, Julia, MATLAB), the named constants and the right-hand side as statements
of one of sympy's code printers.

Those simulators have the layout of the Rust one: the constants, a function
``rhs(t, y, p)`` (unpack the state and parameters it uses, the common subexpressions, the
mass matrix ``m`` and forcing ``f``, solve ``m x = f``, then ``dy``), a function ``step``
taking one Dormand-Prince step and returning the scaled error norm, and a driver that
adapts the step size and lands on each output time.

Examples
--------
>>> import dynsym
>>> from sympy.printing.octave import OctaveCodePrinter
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> printer = OctaveCodePrinter({"human": False})
>>> parts = rhs_statements(Program.of(model), printer, "{}({})", "MATLAB")
>>> parts.unpack, parts.forcing, parts.rates
(('y0_ = y(1);', 'y1_ = y(2);', 'p0_ = p(1);'), ('f(1) = -p0_.*y0_;',), ('dy(1) = y1_;',))
"""

from __future__ import annotations

from dataclasses import dataclass
import sympy as sp
from sympy.printing.codeprinter import CodePrinter

from ..errors import Diagnostic, ModelError
from .program import Program

def _floats(text: str) -> tuple[float, ...]:
    return tuple(float(sp.Rational(v)) for v in text.split())


#: The nodes c of Dormand-Prince 5(4) (Hairer, Norsett & Wanner, Solving ODE I, II.5).
NODES = _floats("0 1/5 3/10 4/5 8/9 1 1")
#: Row s: stage s's coefficients of the earlier stages' slopes (the last row is the fifth
#: order weights, so the seventh stage's state is the step's result).
STAGES = tuple(_floats(row) for row in (
    "0 0 0 0 0 0",
    "1/5 0 0 0 0 0",
    "3/40 9/40 0 0 0 0",
    "44/45 -56/15 32/9 0 0 0",
    "19372/6561 -25360/2187 64448/6561 -212/729 0 0",
    "9017/3168 -355/33 46732/5247 49/176 -5103/18656 0",
    "35/384 0 500/1113 125/192 -2187/6784 11/84"))
#: The error estimate's weights (fifth minus fourth order).
ERROR_WEIGHTS = _floats("-71/57600 0 71/16695 -71/1920 17253/339200 -22/525 1/40")


def stage_columns() -> tuple[float, ...]:
    """The 6 x 7 matrix whose column s is :data:`STAGES` row s, flattened column by column
    (Fortran's ``reshape`` and Julia's and MATLAB's order).

    Examples
    --------
    >>> stage_columns()[6:8]          # column 2: stage 2 takes 1/5 of the first slope
    (0.2, 0.0)
    """
    return tuple(v for row in STAGES for v in row)


def indented(statements, indent: str = "    ") -> list[str]:
    """The lines of ``statements`` (each one or more lines), indented.

    Examples
    --------
    >>> indented(["a = 1", "b = 2 + &\\n  3"], "  ")
    ['  a = 1', '  b = 2 + &', '    3']
    """
    return [indent + line for code in statements for line in code.splitlines()]


def constants(program: Program) -> list[tuple[str, object]]:
    """The simulator's named constants in order: sizes (int), parameter values (0.0 in
    place of each argument, which the run writes there) and initial state (tuples of
    floats), settings, the CSV header line and the messages of a bad end time and of
    too many arguments (str).

    Examples
    --------
    >>> import dynsym
    >>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
    ...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
    ...                      "initial x = 1, x' = 0")
    >>> dict(constants(Program.of(model)))["HEADER"]
    "t,x,x'"
    """
    s = program.system
    n = s.n_coordinates
    return [("NQ", n), ("N", 2 * n), ("NM", s.mass_matrix.rows), ("NP", len(s.parameters)),
            ("P", tuple(program.stored_parameters)), ("Y0", tuple(program.initial)),
            ("T_END", float(program.t_end)), ("SAMPLES", int(program.samples)),
            ("RTOL", float(program.rtol)), ("ATOL", float(program.atol)),
            ("HEADER", program.csv_header), ("BAD_T_END", program.bad_t_end),
            ("TOO_MANY", program.too_many)]


@dataclass(frozen=True)
class RhsStatements:
    """The right-hand side's statements: ``names`` every local assigned (to declare),
    ``numbers`` the printer's named numbers to declare (Fortran's ``pi``), then the
    statements in order: ``unpack`` (state and parameters into locals), ``common``
    (common subexpressions), the nonzero ``mass`` and ``forcing`` entries and ``rates``
    (``dy`` of the coordinates)."""

    names: tuple
    numbers: tuple
    unpack: tuple
    common: tuple
    mass: tuple
    forcing: tuple
    rates: tuple


def rhs_statements(program: Program, printer: CodePrinter, element: str,
                   language: str) -> RhsStatements:
    """The right-hand side of ``program`` printed by ``printer`` (one of sympy's code
    printers, made with the setting ``human=False``), arrays indexed from 1 by the
    ``element`` pattern (``"{}({})"`` or ``"{}[{}]"``).

    Raises
    ------
    ModelError
        When the printer cannot write a function of the equations in ``language``.
    """
    s = program.system
    size = s.mass_matrix.rows
    replacements, rates, mass, forcing = program.reduced()
    numbers, unsupported = set(), set()

    def statement(target: str, value) -> str:
        named, missing, code = printer.doprint(value, assign_to=target)
        numbers.update(named)
        unsupported.update(missing)
        return code

    used = set().union(*(sp.sympify(e).free_symbols
                         for e in [v for _, v in replacements] + rates + mass + forcing))
    inputs = [(v, element.format(array, i + 1))
              for array, symbols in (("y", s.state), ("p", s.parameters))
              for i, v in enumerate(symbols) if v in used]
    unpack = tuple(statement(str(v), sp.Symbol(source)) for v, source in inputs)
    common = tuple(statement(str(x), value) for x, value in replacements)
    mass_entries = tuple(statement(element.format("m", f"{i // size + 1}, {i % size + 1}"), e)
                         for i, e in enumerate(mass) if e != 0)
    forcing_entries = tuple(statement(element.format("f", i + 1), e)
                            for i, e in enumerate(forcing) if e != 0)
    coordinate_rates = tuple(statement(element.format("dy", i + 1), e)
                             for i, e in enumerate(rates))
    if unsupported:
        raise ModelError(Diagnostic(
            f"{program.source_name}: {language} has no "
            + ", ".join(sorted(str(f.func) for f in unsupported))
            + " (in the equations of motion)", hint="generate C or Python instead"))
    names = tuple(str(v) for v, _ in inputs) + tuple(str(x) for x, _ in replacements)
    return RhsStatements(names, tuple(sorted(numbers, key=str)), unpack, common,
                         mass_entries, forcing_entries, coordinate_rates)
