"""Printers for results: plain text with primes, LaTeX with dots.

Coordinates print as their names (``theta`` rather than ``theta(t)``); time derivatives as
``theta'`` / ``theta''`` in text and as ``\\dot{\\theta}`` / ``\\ddot{\\theta}`` in LaTeX.
The JSON output uses sympy's own ``str`` instead, where coordinates stay functions of t.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> text(sp.cos(th) * derivative(th, 1)**2)
"cos(theta)*theta'^2"
>>> latex(sp.cos(th) * derivative(th, 2))
'\\\\cos{\\\\left(\\\\theta \\\\right)} \\\\ddot{\\\\theta}'
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.str import StrPrinter

from ..model.symbols import is_time_function, order_of


class TextPrinter(StrPrinter):
    """``str`` with coordinates as names, rates with primes and ``^`` for powers."""

    def _print_Function(self, expr):
        if is_time_function(expr):
            return str(expr.func)
        return super()._print_Function(expr)

    def _print_Derivative(self, expr):
        if is_time_function(expr.expr):
            return str(expr.expr.func) + "'" * order_of(expr)
        return super()._print_Derivative(expr)

    def _print_Pow(self, expr, rational=False):
        return super()._print_Pow(expr, rational).replace("**", "^")


_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot", 4: r"\ddddot"}


class DotLatexPrinter(LatexPrinter):
    """LaTeX with dot notation for time derivatives of coordinates."""

    def _print_Function(self, expr, exp=None):
        if is_time_function(expr):
            name = self._print(sp.Symbol(str(expr.func)))
            return f"{name}^{{{exp}}}" if exp else name
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        if is_time_function(expr.expr):
            name = self._print(sp.Symbol(str(expr.expr.func)))
            order = order_of(expr)
            if order in _DOTS:
                return f"{_DOTS[order]}{{{name}}}"
            return f"{name}^{{({order})}}"
        return super()._print_Derivative(expr)

    def _print_Pow(self, expr):
        if isinstance(expr.base, sp.Derivative) and is_time_function(expr.base.expr) \
                and expr.exp.is_Integer and expr.exp > 0:
            return f"{self._print(expr.base)}^{{{self._print(expr.exp)}}}"
        return super()._print_Pow(expr)


def text(expr) -> str:
    """Plain-text form with primes."""
    return TextPrinter().doprint(sp.sympify(expr))


def latex(expr) -> str:
    """LaTeX with dot notation."""
    return DotLatexPrinter().doprint(sp.sympify(expr))
