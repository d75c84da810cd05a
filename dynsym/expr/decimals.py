"""Decimals a user probably wrote: the rationals that print as terminating decimals, and
the functions of them that are numbers.

Examples
--------
>>> import sympy as sp
>>> terminating_decimal(sp.Rational(161, 5)), terminating_decimal(sp.Rational(1, 2))
('32.2', None)
>>> numeric_functions(sp.Rational(981, 100) * sp.Symbol("m") * sp.cos(sp.Rational(1, 10)))
9.76099*m
"""

from __future__ import annotations

from decimal import Decimal, localcontext

import sympy as sp

#: Significant digits of a function of decimals with fewer digits (sin(0.1) = 0.0998334).
FUNCTION_DIGITS = 6


def terminating_decimal(number: sp.Rational) -> str | None:
    """``0.0001454`` for 727/5000000: a fraction whose denominator has no prime factors
    but 2 and 5, and 5 among them, is a decimal the user probably wrote (tenths,
    hundredths, fifths), printed as one when that is shorter than the fraction (``32.2``,
    not ``161/5``; but ``2/5``, not ``0.4``); ``None`` for other numbers, and for halves,
    quarters, eighths, which geometry and inertia make (``13/2`` next to ``9/2`` in one
    equation, not ``6.5`` next to ``9/2``) and which a user writes as fractions as often.

    Examples
    --------
    >>> [terminating_decimal(sp.Rational(p, q)) for p, q in ((3, 10), (13, 2), (2, 5))]
    ['0.3', None, None]
    """
    q, fives = number.q, 0
    if q == 1:
        return None
    while q % 2 == 0:
        q //= 2
    while q % 5 == 0:
        q, fives = q // 5, fives + 1
    if q != 1 or fives == 0:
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


def _digits(number) -> int | None:
    """Significant digits of a decimal (a Float, or a rational printed as a decimal)."""
    if number.is_Float:
        return sp.prec_to_dps(number._prec)
    decimal = terminating_decimal(number) if number.is_Rational else None
    return None if decimal is None else len(Decimal(decimal).as_tuple().digits)


def numeric_functions(expr) -> sp.Expr:
    """``expr`` with each function of a pure number holding a decimal (``cos(0.5139)``, a
    decimal coordinate's value at an instant) replaced by its value, to the significant
    digits of the longest decimal there (at least :data:`FUNCTION_DIGITS`): a measured
    value's function is a number to the digits it was given with; a function of exact
    numbers (``sin(1/2)``, ``cos(pi/7)``) stays.

    Examples
    --------
    >>> numeric_functions(sp.cos(sp.Rational(128487235411, 250000000000)) * sp.sin(1))
    0.870809924355*sin(1)
    """
    found, places = {}, FUNCTION_DIGITS
    for function in expr.atoms(sp.Function):
        if not (function.args and all(a.is_number for a in function.args)):
            continue
        digits = [_digits(n) for a in function.args for n in a.atoms(sp.Number)]
        digits = [d for d in digits if d is not None]
        if digits and not function.has(sp.I):
            digits = max(max(digits), FUNCTION_DIGITS)
            value = function.evalf(digits)
            if value.is_Float:
                found[function], places = sp.Float(value, digits), max(places, digits)
    if not found:
        return expr
    expr = expr.xreplace(found)
    return sp.Float(expr, places) if expr.is_Float else expr      # (a product of them)
