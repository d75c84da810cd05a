"""Dimensions of sympy expressions (a derived equation of motion, a reference answer).

Each symbol and function of time takes its dimension from a table; a product multiplies,
a power needs a number exponent, a derivative in time divides by time, the terms of a sum
must agree, ``sin``, ``exp`` and the like take numbers. A bare number has no dimension of
its own here (numbers in derived expressions come from anywhere), and so does anything the
table leaves out: they agree with every term.

Examples
--------
>>> import sympy as sp
>>> from dynsym.units.registry import FORCE, LENGTH, MASS, TIME
>>> m, k = sp.symbols("m k")
>>> x = sp.Function("x")(sp.Symbol("t"))
>>> table = {m: MASS, k: FORCE / LENGTH, x: LENGTH}
>>> found = Dimension(table, time=sp.Symbol("t"))
>>> found.of(m * x.diff(sp.Symbol("t"), 2) + k * x) == FORCE
True
>>> found.of(m * x + k * x) == FORCE and found.mismatches[0][0]
m*x(t)
"""

from __future__ import annotations

from collections import Counter

import sympy as sp

from .registry import NUMBER, TIME

_OF_NUMBERS = (sp.sin, sp.cos, sp.tan, sp.sec, sp.csc, sp.cot, sp.sinh, sp.cosh, sp.tanh,
               sp.exp, sp.log, sp.asin, sp.acos, sp.atan, sp.elliptic_k)


class Dimension:
    """The dimensions of expressions under ``table`` ({symbol or function: dimension});
    :attr:`mismatches` collects ``(term, its dimension, the others')`` of sums that
    disagree."""

    def __init__(self, table: dict, time: sp.Symbol):
        self.table = table
        self.time = time
        self.mismatches: list[tuple] = []

    def of(self, expr):
        """The dimension of ``expr``, ``None`` when unknown."""
        expr = sp.sympify(expr)
        if expr in self.table:
            return self.table[expr]
        if expr == self.time:
            return TIME
        if expr.is_Number or expr.is_NumberSymbol:
            return None
        if isinstance(expr, sp.Derivative):
            base = self.of(expr.expr)
            order = sum(count for var, count in expr.variable_count if var == self.time)
            return None if base is None else base / TIME ** order
        if expr.is_Mul:
            return self._product(expr.args)
        if expr.is_Add:
            return self._sum(expr.args)
        if expr.is_Pow:
            return self._power(expr)
        if isinstance(expr, _OF_NUMBERS):
            for arg in expr.args:
                self._need_number(arg)
            return NUMBER
        if isinstance(expr, sp.Abs):
            return self.of(expr.args[0])
        return None

    def _need_number(self, arg) -> None:
        found = self.of(arg)
        if found is not None and found != NUMBER:
            self.mismatches.append((arg, found, NUMBER))

    def _product(self, factors):
        result = NUMBER
        for factor in factors:
            found = self.of(factor)
            if found is None:
                if not (factor.is_Number or factor.is_NumberSymbol):
                    result = None
            elif result is not None:
                result = result * found
        return result

    def _sum(self, terms):
        found = [(term, self.of(term)) for term in terms]
        known = Counter(d for _, d in found if d is not None)
        if not known:
            return None
        reference = max(known, key=known.get)
        self.mismatches += [(term, d, reference) for term, d in found
                            if d is not None and d != reference]
        return reference

    def _power(self, expr):
        base = self.of(expr.base)
        self._need_number(expr.exp)
        if base is None or base == NUMBER:
            return base
        if not expr.exp.is_Rational:
            self.mismatches.append((expr, base, NUMBER))
            return None
        power = expr.exp
        return base ** (int(power) if power.is_Integer else float(power))
