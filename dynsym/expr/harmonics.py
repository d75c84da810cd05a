"""Sines and cosines of integer combinations of angles, with exact rational coefficients.

A harmonic is ``(kind, vector)``: ``kind`` is ``"cos"`` or ``"sin"`` and ``vector`` the
angle ``sum(n_i x_i)`` as sorted ``(i, n_i)`` pairs (``x_i`` the angle numbered ``i``,
``n_i`` a nonzero integer). It is kept normal: the first multiple positive, since
``cos(-v) = cos(v)`` and ``sin(-v) = -sin(v)``; ``cos`` of no angle is the constant 1.

:func:`product` writes a product of harmonics as a sum of harmonics (the product-to-sum
formulas, ``cos a cos b = (cos(a - b) + cos(a + b))/2`` ...); :func:`expanded` writes a
harmonic as a polynomial in the sines and cosines of the single angles (the addition
formulas): the real or imaginary part of ``prod((cos x_i + i sin x_i)**n_i)``. Both are
plain Python on integers and fractions, so the cost of a product of many factors is the
number of harmonics it gives, not that of a computer algebra system's expansion.
:func:`reduced` does both to a product; :func:`harmonics_of` goes back, from the monomials
of a sum of reduced products (after their cancellations) to its harmonics.

Examples
--------
>>> product([("sin", ((0, 1),)), ("sin", ((1, 1),))])
{('cos', ((0, 1), (1, -1))): Fraction(1, 2), ('cos', ((0, 1), (1, 1))): Fraction(-1, 2)}
>>> expanded("cos", ((0, 1), (1, -1)))
{((0, 1, 0), (1, 1, 0)): 1, ((0, 0, 1), (1, 0, 1)): 1}
"""

from __future__ import annotations

import math
from fractions import Fraction
from operator import itemgetter

#: The constant 1 as a harmonic.
ONE = ("cos", ())
_NONZERO = itemgetter(1)


def _combined(a: tuple, b: tuple, sign: int) -> tuple:
    """The vector ``a + sign * b``."""
    total = dict(a)
    for i, n in b:
        total[i] = total.get(i, 0) + sign * n
    return tuple(sorted(filter(_NONZERO, total.items())))


def normal(kind: str, vector: tuple) -> tuple[int, tuple] | None:
    """``(sign, harmonic)`` with ``kind(vector) = sign * harmonic`` and the harmonic
    normal, or ``None`` for ``sin`` of no angle (zero).

    Examples
    --------
    >>> normal("sin", ((0, -2), (3, 1)))
    (-1, ('sin', ((0, 2), (3, -1))))
    >>> normal("sin", ()) is None
    True
    """
    if not vector:
        return None if kind == "sin" else (1, ONE)
    if vector[0][1] > 0:
        return 1, (kind, vector)
    flipped = tuple((i, -n) for i, n in vector)
    return (-1 if kind == "sin" else 1), (kind, flipped)


#: ``kind_a(a) * kind_b(b)`` as ``(twice the coefficient, kind, sign of b)`` terms:
#: ``kind(a + s b)``.
_PRODUCTS = {
    ("cos", "cos"): ((1, "cos", -1), (1, "cos", 1)),
    ("sin", "sin"): ((1, "cos", -1), (-1, "cos", 1)),
    ("sin", "cos"): ((1, "sin", 1), (1, "sin", -1)),
    ("cos", "sin"): ((1, "sin", 1), (-1, "sin", -1)),
}


def _times(first: tuple, second: tuple) -> list[tuple[int, tuple]]:
    """The product of two normal harmonics as ``(twice the coefficient, normal
    harmonic)`` terms."""
    if first == ONE:
        return [(2, second)]
    if second == ONE:
        return [(2, first)]
    (kind_a, a), (kind_b, b) = first, second
    terms = []
    for coefficient, kind, sign in _PRODUCTS[kind_a, kind_b]:
        found = normal(kind, _combined(a, b, sign))
        if found is not None:
            terms.append((found[0] * coefficient, found[1]))
    return terms


def _doubled_product(factors) -> dict[tuple, int]:
    """:func:`product` times ``2**len(factors)``: integers."""
    total = {ONE: 1}
    for kind, vector in factors:
        found = normal(kind, vector)
        if found is None:
            return {}
        sign, factor = found
        after: dict = {}
        for harmonic, coefficient in total.items():
            for c, h in _times(harmonic, factor):
                after[h] = after.get(h, 0) + sign * coefficient * c
        total = {h: c for h, c in after.items() if c}
    return total


def product(factors) -> dict[tuple, Fraction]:
    """``prod(kind(vector))`` over ``factors`` (``(kind, vector)`` pairs, any sign) as
    ``{normal harmonic: coefficient}``, zero coefficients left out."""
    factors = list(factors)
    scale = 2 ** len(factors)
    return {h: Fraction(c, scale) for h, c in _doubled_product(factors).items()}


def _components(factors) -> list[list]:
    """``factors`` (``(kind, vector)``) in groups that share no angle with each other."""
    groups: list[tuple[set, list]] = []
    for factor in factors:
        angles = {i for i, _ in factor[1]}
        joined = [g for g in groups if g[0] & angles]
        for g in joined:
            groups.remove(g)
            angles |= g[0]
        groups.append((angles, [f for g in joined for f in g[1]] + [factor]))
    return [members for _, members in groups]


def reduced(factors) -> dict[tuple, Fraction]:
    """``prod(kind(vector))`` over ``factors`` written as a sum of harmonics
    (:func:`product`) and each harmonic by the addition formulas (:func:`expanded`), as
    ``{monomial: coefficient}``: a polynomial in the angles' sines and cosines in which
    ``sin(x)**2 + cos(x)**2`` and its like have cancelled. Factors sharing no angle are
    done apart and multiplied (the two steps respect such products).

    Examples
    --------
    >>> reduced([("sin", ((0, 1),)), ("sin", ((0, 1),))])  # sin(x)**2
    {(): Fraction(1, 2), ((0, 2, 0),): Fraction(-1, 2), ((0, 0, 2),): Fraction(1, 2)}
    """
    terms, scale = scaled_reduced(factors)
    return {m: Fraction(c, scale) for m, c in terms.items()}


def scaled_reduced(factors, component=None) -> tuple[dict[tuple, int], int]:
    """``(terms, scale)``: :func:`reduced` as integers over one common denominator;
    ``component`` gives each group of factors sharing angles as :func:`reduced_component`
    does (a cache of it, say)."""
    total, scale = {(): 1}, 1
    for members in _components(list(factors)):
        part, part_scale = (component or reduced_component)(tuple(members))
        scale *= part_scale
        total = {tuple(sorted(a + b)): c * d for a, c in total.items() for b, d in part.items()}
    return {m: c for m, c in total.items() if c}, scale


def reduced_component(factors: tuple) -> tuple[dict[tuple, int], int]:
    """:func:`scaled_reduced` of factors that :func:`_components` keeps together.

    Examples
    --------
    >>> reduced_component((("cos", ((0, 1),)), ("sin", ((0, 1),))))   # 4/4 cos(x) sin(x)
    ({((0, 1, 1),): 4}, 4)
    """
    part: dict = {}
    for harmonic, coefficient in _doubled_product(factors).items():
        for monomial, n in expanded(*harmonic).items():
            part[monomial] = part.get(monomial, 0) + coefficient * n
    return {m: n for m, n in part.items() if n}, 2 ** len(factors)


def _power(i: int, n: int) -> dict:
    """``(cos x_i + i sign(n) sin x_i)**|n|`` as ``{((i, cos power, sin power),): (re, im)}``."""
    sign, n = (1 if n > 0 else -1), abs(n)
    terms = {}
    for k in range(n + 1):
        value = math.comb(n, k) * sign ** k
        re, im = ((value, 0), (0, value), (-value, 0), (0, -value))[k % 4]   # i**k
        terms[((i, n - k, k),)] = (re, im)
    return terms


def _multiply(p: dict, q: dict) -> dict:
    """The product of two polynomials with Gaussian-integer coefficients."""
    result: dict = {}
    for mono_a, (ra, ia) in p.items():
        for mono_b, (rb, ib) in q.items():
            mono = mono_a + mono_b
            re, im = result.get(mono, (0, 0))
            result[mono] = (re + ra * rb - ia * ib, im + ra * ib + ia * rb)
    return result


def expanded(kind: str, vector: tuple) -> dict[tuple, int]:
    """``kind(vector)`` by the addition formulas as ``{monomial: integer}``, a monomial
    ``((i, cos power, sin power), ...)`` by angle, the powers' sum that angle's multiple."""
    total = {(): (1, 0)}
    for i, n in vector:
        total = _multiply(total, _power(i, n))
    part = 0 if kind == "cos" else 1
    return {mono: value[part] for mono, value in total.items() if value[part]}


def harmonics_of(monomial: tuple) -> tuple[dict[tuple, int], int]:
    """The harmonics a monomial of a reduced polynomial (:func:`reduced`) stands for, as
    ``(terms, scale)``: integers over one denominator.

    In such a polynomial, the monomials whose angles have the powers ``d_i`` together are
    a combination of the products of ``cos(d_i x_i)`` and ``sin(d_i x_i)`` (the real and
    imaginary parts of ``(cos x_i + i sin x_i)**d_i``); each of those products holds one
    monomial the others lack, ``cos(x_i)**d_i`` for the cosine and ``cos(x_i)**(d_i - 1)
    sin(x_i)`` (``d_i`` times) for the sine, its *leading* one. So the polynomial is the sum,
    over its leading monomials, of the coefficient times the product of sines and cosines
    named by this function, as harmonics (:func:`product`); any other monomial (a sine
    squared or higher) gives no terms. Summing a polynomial's monomials' harmonics
    therefore gives its sum of harmonics, at the cost of its leading monomials and not of
    the products it was reduced from.

    Examples
    --------
    >>> harmonics_of(((0, 1, 0), (1, 1, 0)))           # cos(x0) cos(x1)
    ({('cos', ((0, 1), (1, -1))): 2, ('cos', ((0, 1), (1, 1))): 2}, 4)
    >>> harmonics_of(((0, 1, 1),))                     # cos(x0) sin(x0) is sin(2 x0) / 2
    ({('sin', ((0, 2),)): 2}, 4)
    >>> harmonics_of(((0, 0, 2),))
    ({}, 1)
    """
    factors, divisor = [], 1
    for i, cos_power, sin_power in monomial:
        if sin_power > 1:
            return {}, 1
        degree = cos_power + sin_power
        factors.append(("sin" if sin_power else "cos", ((i, degree),)))
        divisor *= degree if sin_power else 1
    return _doubled_product(factors), 2 ** len(factors) * divisor
