"""Simplify results the way a textbook prints them.

Functions of time are frozen into plain real symbols first (sympy's simplification works
far better on symbols than on ``theta(t)`` and ``Derivative(theta(t), t)``), simplified,
and thawed.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> tidy(sp.sin(th)**2 * derivative(th, 1) + sp.cos(th)**2 * derivative(th, 1))
Derivative(theta(t), t)
"""

from __future__ import annotations

import sympy as sp

from ..model.symbols import freeze

#: Above this many operations, full ``simplify`` is too slow and only the cheap forms are
#: tried; above ``EXPAND_OPS`` nothing is expanded.
FULL_SIMPLIFY_OPS = 400
EXPAND_OPS = 3000


def _candidates(expr):
    ops = sp.count_ops(expr)
    if ops <= EXPAND_OPS:
        expanded = sp.trigsimp(sp.expand(expr))
        yield expanded
        yield sp.factor_terms(expanded)
    else:
        yield sp.trigsimp(expr)
    if ops <= FULL_SIMPLIFY_OPS:
        simplified = sp.simplify(expr)
        yield simplified
        if simplified.is_number and simplified.has(sp.sqrt(2).func):
            yield sp.simplify(sp.sqrtdenest(simplified))


def tidy(expr) -> sp.Expr:
    """A simplified form of ``expr``: the shortest of a few standard forms (expanded and
    trig-simplified, with common factors pulled out, or ``simplify``'s)."""
    expr = sp.sympify(expr)
    if expr.is_Number:
        return expr
    frozen, back = freeze(expr)
    best = min(_candidates(frozen), key=sp.count_ops)
    return best.xreplace(back)
