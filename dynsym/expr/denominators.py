"""Exact division of polynomials in sines and cosines, for removable singularities.

A polynomial is ``{monomial: coefficient}`` with a monomial ``((i, cos power, sin
power), ...)`` by angle, as :func:`dynsym.expr.harmonics.reduced` writes them; the
coefficients are anything that adds and multiplies by integers (numbers, symengine
expressions). The polynomials live in the ring where ``sin(x_i)**2 + cos(x_i)**2 = 1``:
:func:`normal` writes one in the form where the *other* function of an angle appears at
most to the first power (``sin(x)**2 -> 1 - cos(x)**2`` to divide by ``cos(x)``), in
which that form is unique, so that ``cos(x)**k`` divides the polynomial exactly when it
divides every monomial (:func:`divided`). ``sin(x)**2/cos(x) - 1/cos(x)`` is thus
``-cos(x)``: a removable singularity removed.

Examples
--------
>>> p = {((0, 0, 2),): 1, (): -1}          # sin(x)**2 - 1
>>> divided(p, 0, "cos", 1)                # = -cos(x)**2, over cos(x)
({((0, 1, 0),): -1}, 1)
"""

from __future__ import annotations

import math

#: Where the power of each function sits in an angle's ``(i, cos power, sin power)``.
_SLOT = {"cos": 1, "sin": 2}


def _factor(monomial: tuple, i: int) -> tuple[tuple, tuple]:
    """``monomial`` as ``(its angle i part (cos power, sin power), the rest)``."""
    mine = [(c, s) for j, c, s in monomial if j == i]
    return (mine[0] if mine else (0, 0)), tuple(f for f in monomial if f[0] != i)


def _with(rest: tuple, i: int, c: int, s: int) -> tuple:
    return tuple(sorted(rest + ((i, c, s),))) if c or s else rest


def normal(poly: dict, i: int, kind: str) -> dict:
    """``poly`` with the function other than ``kind`` of angle ``i`` at most to the first
    power (``other**(2n + r) = other**r (1 - kind**2)**n``), zeros left out.

    Examples
    --------
    >>> normal({((0, 1, 3),): 2}, 0, "cos")    # 2 cos sin**3 = 2 cos sin - 2 cos**3 sin
    {((0, 1, 1),): 2, ((0, 3, 1),): -2}
    """
    slot = _SLOT[kind]
    result: dict = {}
    for monomial, coefficient in poly.items():
        (c, s), rest = _factor(monomial, i)
        mine, other = (c, s) if slot == 1 else (s, c)
        n, r = divmod(other, 2)
        for k in range(n + 1):                       # (1 - kind**2)**n
            power = mine + 2 * k
            pair = (power, r) if slot == 1 else (r, power)
            key = _with(rest, i, *pair)
            result[key] = result.get(key, 0) + (-1) ** k * math.comb(n, k) * coefficient
    return {m: c for m, c in result.items() if c != 0}


def divided(poly: dict, i: int, kind: str, power: int) -> tuple[dict, int]:
    """``(poly / kind(x_i)**k, k)`` with ``k <= power`` the highest power of ``kind(x_i)``
    that divides ``poly`` exactly in the ring of sines and cosines (``k = 0``: ``poly``
    unchanged).

    Examples
    --------
    >>> divided({((0, 2, 0),): 1, (): -1}, 0, "sin", 2)       # cos**2 - 1 = -sin**2
    ({(): -1}, 2)
    >>> divided({(): 1}, 0, "sin", 1)
    ({(): 1}, 0)
    """
    reduced = normal(poly, i, kind)
    slot = _SLOT[kind]
    k = min([power] + [_factor(m, i)[0][slot - 1] for m in reduced])
    if not reduced or k == 0:
        return poly, 0
    result = {}
    for monomial, coefficient in reduced.items():
        (c, s), rest = _factor(monomial, i)
        pair = (c - k, s) if slot == 1 else (c, s - k)
        result[_with(rest, i, *pair)] = coefficient
    return result, k
