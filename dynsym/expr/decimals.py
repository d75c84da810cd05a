"""Decimals a user probably wrote: the rationals that print as terminating decimals.

Examples
--------
>>> import sympy as sp
>>> terminating_decimal(sp.Rational(161, 5)), terminating_decimal(sp.Rational(1, 2))
('32.2', None)
"""

from __future__ import annotations

from decimal import Decimal, localcontext

import sympy as sp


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
