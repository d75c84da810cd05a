"""Random values for the symbols of an answer and its reference.

Every symbol is drawn with either sign and a magnitude from 0.1 to 10 -- a quarter of the
draws spread evenly in logarithm (small values too), the others evenly (angles and phases
``omega*t`` in every quadrant) -- so that sign and quadrant errors (``l*theta'`` for
``l*|theta'|``, ``sqrt(1 - cos(theta)^2)`` for ``sin(theta)``) and errors of magnitude
show; a symbol declared positive or nonnegative (``constants l > 0``, the time ``t``) keeps
its sign. The values are exact rationals, so that a condition such as ``Eq(c**2, 4*k*m)``
can hold exactly.

Examples
--------
>>> import random
>>> import sympy as sp
>>> x, l = sp.Symbol("x", real=True), sp.Symbol("l", positive=True)
>>> rng = random.Random(1)
>>> xs = [draw(x, rng) for _ in range(200)]
>>> min(xs) < 0 < max(xs), all(sp.Rational(1, 10) <= abs(v) <= 10 for v in xs)
(True, True)
>>> all(draw(l, rng) > 0 for _ in range(200))
True
"""

from __future__ import annotations

import random

import sympy as sp

from ..model.symbols import t

#: Magnitudes are drawn from 10**-DECADES to 10**DECADES.
DECADES = 1
#: The share of magnitudes drawn evenly in logarithm (the others are drawn evenly).
LOGARITHMIC = 0.25
#: Digits (after the point) of a drawn value.
PLACES = 3


def draw(symbol: sp.Symbol, rng: random.Random) -> sp.Rational:
    """A random exact value for ``symbol``: magnitude from 0.1 to 10 (even in logarithm
    with probability ``LOGARITHMIC``, else even), negative with probability 1/2 unless
    ``symbol`` is declared positive or nonnegative."""
    low, high = 10.0 ** -DECADES, 10.0 ** DECADES
    size = 10 ** rng.uniform(-DECADES, DECADES) if rng.random() < LOGARITHMIC else \
        rng.uniform(low, high)
    magnitude = sp.Rational(round(size * 10**PLACES), 10**PLACES)
    return -magnitude if signed(symbol) and rng.random() < 0.5 else magnitude


def signed(symbol: sp.Symbol) -> bool:
    """Whether ``symbol`` is drawn with both signs (it is not declared positive or
    nonnegative, and it is not the time)."""
    return not (symbol.is_positive or symbol.is_nonnegative or symbol == t)


__all__ = ["draw", "signed"]
