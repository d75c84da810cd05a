"""The model's inputs in the linearized equations: one column of ``B`` each.

An input is a constant (``inputs F``) or a prescribed function of time declared before it
(``functions F`` then ``inputs F``). A function input's column is the derivative of the
equations with respect to its value ``F(t)``, which the real symbol ``F`` stands for
(:attr:`~dynsym.model.Model.input_functions`); at the operating point it is 0 unless the
instant gives it (``instant up: theta = 0, F = 1``). Its rates have no column: a function
input whose derivatives enter the equations (a prescribed displacement, whose rate makes
a damper's force and whose second derivative an inertial force) is refused, since ``B``
in its value alone would be wrong. Simulation is unchanged: the function is given its
expression in time, as any prescribed function.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... functions F
... inputs F
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass 2
... force P: F*N.x
... ''')
>>> import sympy as sp
>>> F = m.input_symbols[0]
>>> with_input_values(m, sp.Matrix([2 * m.time_function("F")])) == sp.Matrix([2 * F])
True
>>> input_point(m, {m.time_function("F"): 1})
{F: 1}
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..model.symbols import base_of, order_of, time_functions


def with_input_values(model: Model, matrix) -> sp.Matrix:
    """``matrix`` (sympy) with each function input's value ``F(t)`` as its symbol.

    Raises
    ------
    ModelError
        When a derivative of a function input occurs (it has no column of ``B``).
    """
    functions = model.input_functions
    if not functions:
        return matrix
    rates = {f for f in time_functions(matrix) if order_of(f) and base_of(f) in functions}
    if rates:
        names = sorted(str(base_of(f).func) + "'" * order_of(f) for f in rates)
        raise ModelError(Diagnostic(
            f"an input enters the equations through its rate ({', '.join(names)}): B would "
            "be the derivative in its value alone",
            hint="an input that is a function of time may enter forces and torques only "
                 "(not a prescribed motion); make it a coordinate, or simulate it"))
    return matrix.xreplace(functions)


def input_point(model: Model, values: dict) -> dict:
    """The instant's ``values`` with each function input's value keyed by its symbol."""
    functions = model.input_functions
    return {functions.get(k, k): v for k, v in values.items()}
