"""The forms a group of terms ``c * prod(sin/cos)`` can be written in: as it is, as a sum
of sines and cosines of sums and differences of the angles, and that sum expanded again
into products of sines and cosines of the single angles (with its cancellations), each as
``{monomial: coefficient}``; :mod:`dynsym.expr.collection` keeps the shortest.

Examples
--------
>>> import symengine as se
>>> from dynsym.expr.fourier import Fourier
>>> a, b, m = se.symbols("a b m")
>>> items = [(m, ((se.cos, a), (se.cos, b))), (m, ((se.sin, a), (se.sin, b)))]
>>> min(forms(items, Fourier()), key=Fourier().cost)
{cos(a - b): m}
"""

from __future__ import annotations

import math

import symengine as se

from . import budget
from .contraction import contracted
from .fourier import harmonic_of_term

_ZERO = se.Integer(0)


def _grouped(pairs) -> dict:
    """``{monomial: coefficient}`` of ``sum(coefficient * monomial)``, the coefficients of
    equal monomials summed (as lists, by :func:`merged`), zeros left out."""
    groups: dict = {}
    for coefficient, monomial in pairs:
        groups.setdefault(monomial, []).append(coefficient)
    return merged(groups)


def merged(groups: dict) -> dict:
    summed = {m: se.Add(*cs) for m, cs in groups.items()}
    return {m: c for m, c in summed.items() if c != _ZERO}


def forms(items, fourier) -> tuple:
    """Terms ``c * prod(sin/cos)`` (as ``{monomial: coefficient}``) as they are, as a sum
    of sines and cosines of sums and differences of the angles, and that sum expanded
    again into products of sines and cosines of the angles (with its cancellations); the
    last two from the terms of each product summed first (a pendulum's mass terms share
    their products of sines and cosines); and, where two terms make one by the addition
    formulas, the terms so contracted (:func:`~dynsym.expr.contraction.contracted`: a
    harmonic of two angles times the others' products)."""
    as_is = _grouped((c, fourier.trig_product(trig)) for c, trig in items)
    if sum(2 ** max(len(trig) - 1, 0) for _, trig in items) > budget.HARMONIC_TERMS:
        return (as_is, *_contracted(items))
    by_trig: dict = {}
    for c, trig in items:
        by_trig.setdefault(trig, []).append(c)
    exact = fourier.exact([(se.Add(*cs), trig) for trig, cs in by_trig.items()])
    if exact is not None:
        return (as_is, *_exact_forms(exact, fourier))
    harmonics = se.Add.make_args(se.expand(se.Add(*[c * fourier(trig) for c, trig in items])))
    as_sum = _grouped(_pair(h) for h in harmonics)
    products = se.expand(se.Add(*[c * fourier.products(kind, arg)
                                  for c, kind, arg in map(harmonic_of_term, harmonics)]))
    return (as_is, as_sum, _grouped(_pair_products(p, fourier) for p in se.Add.make_args(products)),
            *_contracted(items))


def _contracted(items) -> tuple[dict, ...]:
    """``(contracted(items),)``, or ``()`` where no two terms make one. Only terms of three
    angles or more are tried: of two, the sum form is already the harmonic they make."""
    wide = len(items) > 1 and any(len({arg for _, arg in trig}) > 2 for _, trig in items)
    pairs = contracted(items) if wide else None
    return () if pairs is None else (pairs,)


def _degree(monomial: tuple, angle: int) -> int:
    """The degree of ``monomial`` (``((angle, cos power, sin power), ...)``) in the sine and
    cosine of ``angle``."""
    return next((c + s for i, c, s in monomial if i == angle), 0)


def _homogenized(poly: dict) -> dict | None:
    """``poly`` (monomial -> ``{c: n}``) with, for every angle in which each monomial is of
    degree 0 or 2 (both occurring), the monomials of degree 0 multiplied by ``cos**2 +
    sin**2`` of it: a constant absorbed into the squares, so that the heavy top's
    ``(I1 + I3)/2 + (I3 - I1) cos(2 theta)/2`` reads ``I1 sin(theta)**2 + I3
    cos(theta)**2``; ``None`` when no angle is so."""
    angles = {i for monomial in poly for i, _, _ in monomial}
    changed = False
    for angle in sorted(angles):
        degrees = {_degree(m, angle) for m in poly}
        if degrees != {0, 2}:
            continue
        changed = True
        after: dict = {}
        for monomial, by_constant in poly.items():
            squares = ((angle, 2, 0), (angle, 0, 2)) if _degree(monomial, angle) == 0 else ()
            for square in squares or (None,):
                key = monomial if square is None else tuple(sorted(monomial + (square,)))
                into = after.setdefault(key, {})
                for c, n in by_constant.items():
                    into[c] = into.get(c, 0) + n
        poly = after
    return poly if changed else None


def _exact_forms(exact, fourier) -> tuple[dict, ...]:
    """The sum and product forms of :func:`forms` from ``(c, (reduced, scale))`` terms
    (:meth:`~dynsym.expr.fourier.Fourier.exact`), computed on their integers: the product
    form is the sum of the reduced products, in which ``sin**2 + cos**2`` and its like
    have cancelled, and the sum form is read from that sum's monomials
    (:func:`harmonics.harmonics_of`), so that its cost is that of the result and not that
    of the products' harmonics. The sum form is left out where those monomials would give
    more harmonics than :data:`~dynsym.expr.budget.SUM_FORM_RATIO` apiece (products of
    the sines and cosines of many angles). Last, where the addition formulas make two of
    the product form's terms one, that form contracted
    (:func:`~dynsym.expr.contraction.contracted`)."""
    top = max(scale for _, (_, scale) in exact)      # the scales are powers of two
    poly: dict = {}                                  # monomial -> {c: numerator over top}
    for c, (reduced, scale) in exact:
        times = top // scale
        for monomial, n in reduced.items():
            by_constant = poly.setdefault(monomial, {})
            by_constant[c] = by_constant.get(c, 0) + n * times
    products: dict = {}
    live: dict = {}                                  # the monomials that did not cancel
    for monomial, by_constant in poly.items():
        coefficient = fourier.combination(by_constant, 1, top)
        if coefficient != _ZERO:
            products[fourier.monomial(monomial)] = coefficient
            live[monomial] = by_constant
    wide = any(len(monomial) > 2 for monomial in live)      # (one entry per angle)
    terms = [(products[fourier.monomial(m)], fourier.trig_pairs(m)) for m in live] if wide else []
    return _sum_forms(live, products, top, fourier) + _contracted(terms)


def _sum_forms(live: dict, products: dict, top: int, fourier) -> tuple[dict, ...]:
    """:func:`_exact_forms` but the contracted form: of the product form ``products``
    whose monomials ``live`` are ``{c: n over top}``."""
    squares = _homogenized(live)
    absorbed = None if squares is None else {
        fourier.monomial(m): c for m, c in ((m, fourier.combination(by_constant, 1, top))
                                            for m, by_constant in squares.items())
        if c != _ZERO}
    if sum(map(_harmonics_bound, live)) > max(budget.SUM_FORM_SLACK,
                                              budget.SUM_FORM_RATIO * len(live)):
        return (products,) if absorbed is None else (products, absorbed)
    kept = [(fourier.harmonics_of(monomial), by_constant)    # (its harmonics, {c: n})
            for monomial, by_constant in live.items()]
    common = math.lcm(*(scale for (_, scale), _ in kept))
    sums: dict = {}                                  # harmonic -> {c: n over top * common}
    for (terms, scale), by_constant in kept:
        times = common // scale
        for harmonic, r in terms.items():
            into = sums.setdefault(harmonic, {})
            for c, n in by_constant.items():
                into[c] = into.get(c, 0) + r * n * times
    as_sum: dict = {}
    for harmonic, by_constant in sums.items():
        sign, value = fourier.harmonic(harmonic)
        coefficient = fourier.combination(by_constant, sign, top * common)
        if coefficient != _ZERO:
            as_sum[value] = coefficient
    return (as_sum, products) if absorbed is None else (as_sum, products, absorbed)


def _harmonics_bound(monomial: tuple) -> int:
    """At most how many harmonics the product ``((angle, cos power, sin power), ...)`` is:
    ``prod(degree + 1) / 2`` over its angles (``2**(k - 1)`` for k angles of degree 1)."""
    return max(1, math.prod(c + s + 1 for _, c, s in monomial) // 2)


def _pair_products(term, fourier):
    """``(coefficient, product of sines and cosines)`` of a term of an expanded product
    form."""
    constant, key, trig = fourier.split(term, fourier.angles)
    return constant * key, fourier.trig_product(trig)


def _pair(term):
    """``(coefficient, harmonic)`` of a term of a sum of sines and cosines."""
    c, kind, arg = harmonic_of_term(term)
    return (c, se.Integer(1)) if kind is None else (c, kind(arg))
