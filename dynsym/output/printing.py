"""Printers for results: plain text with primes, LaTeX with dots.

Coordinates print as their names (``theta`` rather than ``theta(t)``); time derivatives as
``theta'`` / ``theta''`` in text and as ``\\dot{\\theta}`` / ``\\ddot{\\theta}`` in LaTeX.
A piecewise value prints in the DSL's syntax, ``cases(a if x < 0, b otherwise)``, so that
text output reads back as an answer. The JSON output uses sympy's own ``str`` instead,
where coordinates stay functions of t.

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

from decimal import Decimal, localcontext

import sympy as sp
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter, greek_letters_set, other_symbols, \
    tex_greek_dictionary
from sympy.printing.precedence import precedence
from sympy.printing.str import StrPrinter

from ..model.symbols import is_time_function, order_of


def terminating_decimal(number: sp.Rational) -> str | None:
    """``0.0001454`` for 727/5000000: a fraction whose denominator has no prime factors
    but 2 and 5 is a decimal the user probably wrote, printed as one when that is shorter
    than the fraction (``32.2``, not ``161/5``; but ``1/2``, not ``0.5``); ``None`` for other
    numbers."""
    q = number.q
    if q == 1:
        return None
    for prime in (2, 5):
        while q % prime == 0:
            q //= prime
    if q != 1:
        return None
    with localcontext() as context:
        context.prec = 60
        value = (Decimal(number.p) / Decimal(number.q)).normalize()
    digits = len(value.as_tuple().digits)
    if digits > 15:
        return None
    if Decimal("1e-4") <= abs(value) < Decimal("1e12"):
        decimal = format(value, "f")
    else:
        decimal = format(value, "E").replace("E", "e").replace("e+", "e")
    fraction = f"{number.p}/{number.q}"
    return decimal if len(decimal) < len(fraction) else None


class TextPrinter(StrPrinter):
    """``str`` with coordinates as names, rates with primes and ``^`` for powers."""

    def _print_Rational(self, expr):
        return terminating_decimal(expr) or super()._print_Rational(expr)

    def _print_Mul(self, expr):
        coeff, rest = expr.as_coeff_Mul()
        decimal = terminating_decimal(coeff) if coeff.is_Rational else None
        if decimal is None or rest == 1:
            return super()._print_Mul(expr)
        return f"{decimal}*{self.parenthesize(rest, precedence(expr), strict=True)}"

    def _print_Function(self, expr):
        if is_time_function(expr):
            return str(expr.func)
        return super()._print_Function(expr)

    def _print_Derivative(self, expr):
        if is_time_function(expr.expr):
            return str(expr.expr.func) + "'" * order_of(expr)
        return super()._print_Derivative(expr)

    def _print_MatrixBase(self, expr):
        return "[" + ", ".join("[" + ", ".join(self._print(e) for e in row) + "]"
                               for row in expr.tolist()) + "]"

    _print_ImmutableDenseMatrix = _print_MutableDenseMatrix = _print_MatrixBase

    def _print_Heaviside(self, expr):
        return f"unit_step({self._print(expr.args[0])})"      # the DSL's names read back

    def _print_DiracDelta(self, expr):
        return f"unit_impulse({self._print(expr.args[0])})"

    def _print_Pow(self, expr, rational=False):
        return super()._print_Pow(expr, rational).replace("**", "^")

    def _print_Piecewise(self, expr):
        branches = [f"{self._print(value)} otherwise" if condition == sp.true
                    else f"{self._print(value)} if {self._print(condition)}"
                    for value, condition in expr.args]
        return f"cases({', '.join(branches)})"      # the DSL's piecewise syntax

    def _print_Relational(self, expr):
        return f"{self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)}"

    def _print_And(self, expr):
        return " and ".join(f"({self._print(a)})" if isinstance(a, sp.Or) else self._print(a)
                            for a in expr.args)

    def _print_Or(self, expr):
        return " or ".join(self._print(a) for a in expr.args)

    def _print_Not(self, expr):
        negated = sp.to_nnf(expr)
        return self._print(negated) if not isinstance(negated, sp.Not) else \
            super()._print_Not(expr)


def latex_word(word: str) -> str:
    """One part of a name in LaTeX: a Greek letter (or ``hbar``, ``ell``, ...) as its macro,
    a letter or a number as itself, a longer word upright, so that it reads as one name.

    Examples
    --------
    >>> [latex_word(w) for w in ("m", "12", "omega", "Omega", "mp", "max")]
    ['m', '12', '\\\\omega', '\\\\Omega', '\\\\mathrm{mp}', '\\\\mathrm{max}']
    """
    if len(word) <= 1 or word.isdigit():
        return word
    if word in tex_greek_dictionary:
        return tex_greek_dictionary[word]
    if word.lower() in greek_letters_set:
        return "\\" + word.lower()
    if word in other_symbols:
        return "\\" + word
    return rf"\mathrm{{{word}}}"


_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot", 4: r"\ddddot"}


class DotLatexPrinter(LatexPrinter):
    """LaTeX with dot notation for time derivatives of coordinates."""

    def _print_Rational(self, expr):
        decimal = terminating_decimal(expr)
        if decimal is None:
            return super()._print_Rational(expr)
        return decimal if not decimal.startswith("-") else "- " + decimal[1:]

    def _print_Mul(self, expr):
        coeff, rest = expr.as_coeff_Mul()
        decimal = terminating_decimal(coeff) if coeff.is_Rational else None
        if decimal is None or rest == 1:
            return super()._print_Mul(expr)
        sign = "- " if decimal.startswith("-") else ""
        return f"{sign}{decimal.lstrip('-')} {self.parenthesize(rest, precedence(expr), strict=True)}"

    def _print_Symbol(self, expr, style: str = "plain") -> str:
        """A name as ``base_{sub}^{sup}``, each part by :func:`latex_word` (sympy's own
        would set ``mp`` as the product ``m p`` and ``vdot`` as a rate); a name that is
        LaTeX already (a unit vector's) as it is."""
        if "{" in expr.name or "\\" in expr.name:
            return expr.name
        name, supers, subs = split_super_sub(expr.name)
        name = latex_word(name)
        if style == "bold":
            name = rf"\mathbf{{{name}}}"
        if supers:
            name += "^{%s}" % " ".join(map(latex_word, supers))
        if subs:
            name += "_{%s}" % " ".join(map(latex_word, subs))
        return name

    def _print_Function(self, expr, exp=None):
        if is_time_function(expr):
            name = self._print(sp.Symbol(str(expr.func)))
            return f"{name}^{{{exp}}}" if exp else name
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        """A coordinate's rates with dots, ``\\dot{\\theta}``; a coordinate named by a
        word (a robot's ``shoulder``) with primes, ``\\mathrm{shoulder}'``, since a dot
        over the middle of a word reads as an accent on one of its letters."""
        if is_time_function(expr.expr):
            name = self._print(sp.Symbol(str(expr.expr.func)))
            order = order_of(expr)
            if name.startswith(r"\mathrm{") and order <= 3:
                return name + "'" * order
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
