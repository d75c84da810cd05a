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

#: Above this many operations, full ``simplify`` is too slow; ``trigsimp`` is used.
FULL_SIMPLIFY_OPS = 400


def tidy(expr) -> sp.Expr:
    """A simplified form of ``expr``."""
    expr = sp.sympify(expr)
    if expr.is_Number:
        return expr
    frozen, back = freeze(expr)
    if sp.count_ops(frozen) > FULL_SIMPLIFY_OPS:
        result = sp.trigsimp(sp.cancel(frozen))
    else:
        result = sp.simplify(frozen)
    return result.xreplace(back)
