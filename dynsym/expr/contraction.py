"""The addition formulas read backwards, term by term: two terms of a sum that differ only
in ``cos x cos y`` against ``sin x sin y`` (or ``sin x cos y`` against ``cos x sin y``),
with equal or opposite coefficients, are one term in ``cos(x -+ y)`` (``sin(x +- y)``).

This is the form of a 3-D chain's entries, ``cos(b1) cos(b2) cos(a1 - a2)``: neither the
products of the single angles' sines and cosines nor the sum of harmonics of all four
angles (:mod:`dynsym.expr.forms`), but the harmonic of two angles times the products of
the others. The rule is local (its cost is that of pairing the terms' factors), and
:mod:`dynsym.expr.collection` keeps it only where it is shorter.

Examples
--------
>>> import symengine as se
>>> a, b, c, m = se.symbols("a b c m")
>>> s, co = se.sin, se.cos
>>> contracted([(m, ((co, a), (co, b), (co, c))), (m, ((co, c), (s, a), (s, b)))])
{cos(c)*cos(a - b): m}
"""

from __future__ import annotations

import symengine as se

#: The partner of each pair of kinds, and the kind of the harmonic the two make:
#: ``cos x cos y + sin x sin y = cos(x - y)``, ``sin x cos y + cos x sin y = sin(x + y)``.
_PARTNERS = {
    (se.cos, se.cos): ((se.sin, se.sin), se.cos),
    (se.sin, se.sin): ((se.cos, se.cos), se.cos),
    (se.sin, se.cos): ((se.cos, se.sin), se.sin),
    (se.cos, se.sin): ((se.sin, se.cos), se.sin),
}
#: How many times the pairing runs over the sum (a harmonic it made may pair again:
#: ``cos(a - b) cos(c) - sin(a - b) sin(c) = cos(a - b + c)``).
PASSES = 3


def contracted(items) -> dict | None:
    """``sum(c * prod(kind(arg)))`` over ``items`` (``(c, trig)``, ``trig`` sorted
    ``(kind, argument)`` pairs as :meth:`~dynsym.expr.fourier.Fourier.split` gives them,
    powers repeated) as a form ``{monomial: coefficient}`` with every pair of terms the
    addition formulas make one made one, or ``None`` when no pair does.

    Examples
    --------
    >>> import symengine as se
    >>> x, y = se.symbols("x y")
    >>> contracted([(2, ((se.cos, x), (se.sin, y))), (-2, ((se.cos, y), (se.sin, x)))])
    {sin(x - y): -2}
    >>> contracted([(1, ((se.cos, x),))]) is None
    True
    """
    terms: dict = {}
    for c, trig in items:
        terms[trig] = terms.get(trig, 0) + c
    changed = False
    for _ in range(PASSES):
        after = _paired({t: c for t, c in terms.items() if c != 0})
        if after is None:
            break
        terms, changed = after, True
    if not changed:
        return None
    form: dict = {}
    for trig, c in terms.items():
        monomial = se.Mul(*[kind(arg) for kind, arg in trig])
        form[monomial] = form.get(monomial, 0) + c
    return {m: c for m, c in form.items() if c != 0}


def _paired(terms: dict) -> dict | None:
    """One pass of :func:`contracted` over ``{trig: coefficient}``: each term paired with
    the first unpaired partner found; ``None`` when none is."""
    by_rest: dict = {}               # (rest, x, y, kinds) -> the terms that have them
    for trig in terms:
        for key in _pairs(trig):
            by_rest.setdefault(key, []).append(trig)
    used: set = set()
    result: dict = {}
    for trig, c in terms.items():
        if trig in used:
            continue
        for rest, x, y, kinds in _pairs(trig):
            partner_kinds, kind = _PARTNERS[kinds]
            partner = next((t for t in by_rest.get((rest, x, y, partner_kinds), ())
                            if t not in used and t != trig and _equal_or_opposite(c, terms[t])),
                           None)
            if partner is None:
                continue
            used.update((trig, partner))
            # first: the coefficient of cos x cos y (of sin x cos y); second: its partner's
            first, second = (c, terms[partner]) if kinds[0] is kind else (terms[partner], c)
            same = se.expand(first - second) == 0
            if kind is se.sin:       # sin x cos y + cos x sin y, x's sine in ``first``
                angle = x + y if same else x - y
            else:                    # cos x cos y + sin x sin y
                angle = x - y if same else x + y
            merged = tuple(sorted(rest + ((kind, angle),), key=lambda pair: str(pair)))
            result[merged] = result.get(merged, 0) + first
            break
        else:
            result[trig] = result.get(trig, 0) + c
    return result if used else None


def _pairs(trig: tuple):
    """``(rest, x, y, (kind of x, kind of y))`` for each two factors of ``trig`` of two
    different arguments (``x`` before ``y`` by :func:`_before`), ``rest`` the other
    factors."""
    seen = set()
    for i, (kind_i, x) in enumerate(trig):
        for j in range(i + 1, len(trig)):
            kind_j, y = trig[j]
            if x == y:
                continue
            rest = trig[:i] + trig[i + 1:j] + trig[j + 1:]
            key = ((rest, x, y, (kind_i, kind_j)) if _before(x, y)
                   else (rest, y, x, (kind_j, kind_i)))
            if key not in seen:
                seen.add(key)
                yield key


def _before(x, y) -> bool:
    """An order of the arguments that every term shares (by hash, by text where equal)."""
    hx, hy = hash(x), hash(y)
    return hx < hy if hx != hy else str(x) < str(y)


def _equal_or_opposite(a, b) -> bool:
    return se.expand(a - b) == 0 or se.expand(a + b) == 0
