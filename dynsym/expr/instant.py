"""Evaluate a result at an instant without losing rates.

A naive ``subs(theta, 0)`` on an expression in ``theta(t)`` also turns ``theta'(t)`` into
zero. Here every function of time and every derivative is first frozen into its own
symbol, the instant's values are substituted simultaneously, and what was not given is
thawed back. The order of the assignments therefore never matters.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> expr = sp.sin(th) * derivative(th, 1) + derivative(th, 2)
>>> at_instant(expr, {th: 0})
Derivative(theta(t), (t, 2))
>>> at_instant(expr, {th: sp.pi/2, derivative(th, 1): 3})
Derivative(theta(t), (t, 2)) + 3
"""

from __future__ import annotations

import sympy as sp

from ..limits import power_too_large
from ..model.symbols import freeze


def at_instant(expr, values: dict, given: dict | None = None) -> sp.Expr:
    """``expr`` with ``values`` substituted (targets are constants, ``f(t)``, derivatives
    or ``t``), then the model's given constant values ``given``."""
    expr = sp.sympify(expr)
    _guard_powers(expr, {**values, **(given or {})})
    if values:
        bundle = sp.Tuple(expr, *values.keys(), *values.values())
        frozen, back = freeze(bundle)
        n = len(values)
        frozen_expr = frozen[0]
        targets, replacements = frozen[1:1 + n], frozen[1 + n:]
        expr = frozen_expr.xreplace(dict(zip(targets, replacements))).xreplace(back)
    if given:
        expr = expr.xreplace(given)
    return expr


def split_decimals(given: dict) -> tuple[dict, dict]:
    """The given values ``(others, decimals)``: a decimal (``g = 9.81``, the rational
    ``981/100``) is put in after simplification, so that it does not scale every
    coefficient of a result (``.../600``); the others before, as they may simplify it.

    Examples
    --------
    >>> g, n = sp.symbols("g n")
    >>> split_decimals({g: sp.Rational(981, 100), n: 2})
    ({n: 2}, {g: 981/100})
    """
    decimals = {k: v for k, v in given.items()
                if sp.sympify(v).is_Rational and not sp.sympify(v).is_Integer}
    return {k: v for k, v in given.items() if k not in decimals}, decimals


class PowerTooLarge(ValueError):
    """Substituting the values would build an astronomically large number."""


def _guard_powers(expr, values: dict) -> None:
    """Refuse a substitution that turns a power into a huge number (``c^(10^6)`` with
    ``c = 2``) before sympy starts computing it."""
    if not values:
        return
    frozen, back = freeze(sp.Tuple(expr, *values.keys()))
    forward = {v: k for k, v in back.items()}
    mapping = {forward.get(k, k): v for k, v in values.items()}
    for power in frozen[0].atoms(sp.Pow):
        problem = power_too_large(power.base.xreplace(mapping), power.exp.xreplace(mapping))
        if problem:
            raise PowerTooLarge(problem)
