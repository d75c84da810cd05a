"""An entry whose terms divide by sines and cosines of the angles (``tan``, ``1/cos``)
over their lowest common denominator, each sine or cosine that divides the numerator
exactly cancelled (:func:`dynsym.expr.denominators.divided`): a removable singularity
removed, ``sin(q) tan(q) - 1/cos(q) = -cos(q)``.

Examples
--------
>>> import symengine as se
>>> from dynsym.expr.fourier import Fourier
>>> q, u = se.symbols("q u")
>>> over_common_denominator([u*se.sin(q)*se.tan(q), -u/se.cos(q)], frozenset({q, u}), Fourier())
-u*cos(q)
"""

from __future__ import annotations

import symengine as se

from . import budget, denominators


def over_common_denominator(terms, varying, fourier):
    """The sum of ``terms`` as ``numerator / denominator`` when some term divides by a
    power of the sine or cosine of a state symbol (or holds a tangent, cotangent, secant
    or cosecant of one): the denominator the lowest common one of the terms, made lower
    by every power of a sine or cosine that divides the numerator exactly in the ring
    where ``sin**2 + cos**2 = 1`` (:func:`dynsym.expr.denominators.divided`), so that a
    removable singularity (``tan(q) sin(q) - 1/cos(q) = -cos(q)``) is removed. ``None``
    when no term divides so, the numerator's angles are no integer combinations, its
    products of sines and cosines would give more than
    :data:`~dynsym.expr.budget.HARMONIC_TERMS` harmonics, or its normal forms grow past
    :data:`~dynsym.expr.budget.EXPANDED_TERMS` terms."""
    split = []
    denominator: dict = {}
    for term in terms:
        plain, powers = [], []
        for factor in (term.args if term.is_Mul else (term,)):
            found = fourier.sines_cosines(factor, varying)
            if found:
                powers.extend(found)
            else:
                plain.append(factor)
        for kind, angle, n in powers:
            if n < 0:
                denominator[kind, angle] = max(denominator.get((kind, angle), 0), -n)
        split.append((plain, powers))
    if not denominator:
        return None
    items = []
    for plain, powers in split:
        exponents = dict(denominator)
        for kind, angle, n in powers:
            exponents[kind, angle] = exponents.get((kind, angle), 0) + n
        numerator = se.Mul(*plain, *[kind(angle) ** n for (kind, angle), n in exponents.items()])
        constant, key, trig = fourier.split(numerator, varying)
        items.append((constant * key, trig))
    if sum(2 ** max(len(trig) - 1, 0) for _, trig in items) > budget.HARMONIC_TERMS:
        return None
    exact = fourier.exact(items)
    if exact is None:
        return None
    poly: dict = {}
    for c, (reduced, scale) in exact:
        for monomial, n in reduced.items():
            poly.setdefault(monomial, []).append(se.Rational(n, scale) * c)
    poly = {m: c for m, c in ((m, se.expand(se.Add(*cs))) for m, cs in poly.items()) if c != 0}
    remaining = []
    for (kind, angle), power in denominator.items():
        index = fourier.angle_index(angle)
        k = 0
        if index is not None:
            poly, k = denominators.divided(poly, index, kind.__name__, power)
        if len(poly) > budget.EXPANDED_TERMS:
            return None
        remaining.append(kind(angle) ** (k - power))
    return se.Add(*[c * fourier.monomial(m) for m, c in poly.items()]) * se.Mul(*remaining)
