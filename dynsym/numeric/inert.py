"""The constants that appear in a system's equations but that the equations do not depend
on: a contact's unknown reaction, declared as a constant and applied at a rolling body's
contact point, is projected out by the no-slip constraint, but only once ``sin^2 + cos^2``
is seen to be 1. Such a constant needs no value to integrate the equations.

Examples
--------
>>> import sympy as sp
>>> x, y, N, m = sp.symbols("x y N m")
>>> inert([N*sp.sin(x)**2 + N*sp.cos(x)**2 - N + m*y], [N, m])
(N,)
"""

from __future__ import annotations

import cmath
import random

import sympy as sp

from ..budget import OverBudget, cpu_budget

#: CPU seconds to prove that an equation does not depend on a constant whose change moved
#: it nowhere at a random point; past them the constant counts as read.
PROOF_SECONDS = 2.0


def _number(expr, point) -> complex:
    return complex(expr.xreplace(point).evalf())


def _moves(expr, symbol, point) -> bool:
    """That changing ``symbol`` at ``point`` changes ``expr``'s value (or that a value is
    not finite there, which decides nothing)."""
    before = _number(expr, point)
    after = _number(expr, {**point, symbol: point[symbol] + sp.Float(1.25)})
    return not (cmath.isfinite(before) and cmath.isfinite(after)) \
        or abs(after - before) > 1e-9 * (1 + abs(before))


def _proven(exprs, symbol) -> bool:
    try:
        with cpu_budget(PROOF_SECONDS):
            return all(sp.simplify(e.diff(symbol)) == 0 for e in exprs)
    except OverBudget:
        return False


def inert(exprs, candidates, seed: int = 0) -> tuple:
    """The ``candidates`` (symbols) that no expression of ``exprs`` depends on, though
    some hold them.

    A candidate is changed at a random point of every symbol (both signs, magnitudes 0.5
    to 2); one that moves no expression there is kept when the derivative of each
    expression by it simplifies to 0 within :data:`PROOF_SECONDS` CPU seconds.

    Parameters
    ----------
    exprs : sequence of sympy expressions
    candidates : sequence of sympy symbols
    seed : int
        Seeds the random point.

    Returns
    -------
    tuple
        The inert candidates, in their order.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, F = sp.symbols("a b F")
    >>> inert([F*(a - b) - F*a + F*b + a, a*b], [F, a, b])
    (F,)
    """
    exprs = [sp.sympify(e) for e in exprs]
    held = [e.free_symbols for e in exprs]      # once: sympy does not keep them
    symbols = set().union(*held)
    rng = random.Random(seed)
    point = {s: sp.Float(rng.choice((-1, 1)) * rng.uniform(0.5, 2))
             for s in sorted(symbols, key=str)}
    found = []
    for symbol in candidates:
        holding = [e for e, free in zip(exprs, held) if symbol in free]
        if holding and not any(_moves(e, symbol, point) for e in holding) \
                and _proven(holding, symbol):
            found.append(symbol)
    return tuple(found)
