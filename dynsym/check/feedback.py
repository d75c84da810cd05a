"""What is wrong with an answer, found generically by comparing it with the reference.

Each diagnosis is a small function of (answer, expected) returning a message or ``None``;
:data:`DIAGNOSES` lists them in the order they are tried: the small-angle (linearised) form
of the exact result, a sign error, a constant factor, then missing, extra or wrong additive
terms. Vectors say which components are wrong, and name a labelled term of a moving-frame
decomposition (Coriolis, ...) when that term is the difference; equations are first
scaled so that their highest derivative has the reference's coefficient.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> l, g = sp.symbols("l g", positive=True)
>>> exact = l*derivative(th, 2) + g*sp.sin(th)
>>> scalar_feedback(l*derivative(th, 2) + g*th, exact)
'the small-angle (linearised) form was given; the exact result was asked'
>>> scalar_feedback(-exact, exact)
'sign error: this is the negative of the expected result'
>>> scalar_feedback(l*derivative(th, 2), exact)
'a term is missing: g*sin(theta)'
"""

from __future__ import annotations

from functools import partial
from itertools import islice

import sympy as sp

from ..model.symbols import freeze, order_of
from ..output.printing import text
from .equivalence import Tolerance, constant_ratio, points, same, value_at

#: Above this many operations the terms of an expansion are not compared.
MAX_TERM_OPS = 2000
#: More differing terms than this are not listed one by one.
MAX_LISTED_TERMS = 4

_EPS = sp.Dummy("epsilon")


def _first_order(expr, symbols):
    """``expr`` to first order in ``symbols`` (all scaled by one small parameter)."""
    scaled = expr.xreplace({s: _EPS * s for s in symbols})
    return (scaled.subs(_EPS, 0) + sp.diff(scaled, _EPS).subs(_EPS, 0))


def small_angle(answer, expected, tolerance: Tolerance = Tolerance()) -> str | None:
    """The answer is the reference with the small-angle approximations (``sin q = tan q =
    q``, ``cos q = 1`` for the coordinates ``q``), or linearised in the whole state."""
    bundle, back = freeze(sp.Tuple(sp.sympify(answer), sp.sympify(expected)))
    a, b = bundle
    coordinates = {d for d, f in back.items() if order_of(f) == 0}
    angles = [f for f in b.atoms(sp.sin, sp.cos, sp.tan) if f.free_symbols & coordinates]
    if not angles:
        return None
    approximated = b.xreplace({f: 1 if isinstance(f, sp.cos) else f.args[0] for f in angles})
    for variant in (approximated, _first_order(b, set(back) & b.free_symbols)):
        if sp.expand(variant) == 0:
            continue             # nothing is left of it: a missing term, not a small angle
        if same(a, variant, tolerance).equal and not same(variant, b, tolerance).equal:
            return "the small-angle (linearised) form was given; the exact result was asked"
    return None


def sign_error(answer, expected, tolerance: Tolerance = Tolerance()) -> str | None:
    """The answer is the negative of the result."""
    if same(-sp.sympify(answer), expected, tolerance).equal:
        return "sign error: this is the negative of the expected result"
    return None


def _monomial(expr) -> bool:
    """A number times powers of symbols (``2*m``, ``g/l``): a factor worth naming."""
    return all(f.is_Number or f.is_NumberSymbol or f.is_Symbol
               or (f.is_Pow and (f.base.is_Symbol or f.base.is_Number))
               for f in sp.Mul.make_args(expr))


def factor(answer, expected, tolerance: Tolerance = Tolerance()) -> str | None:
    """The answer is the result times a number, or times a product of constants."""
    ratio = constant_ratio(answer, expected, tolerance)
    if ratio is None or ratio == 0 or not _monomial(ratio) or ratio.is_number and \
            abs(complex(ratio) - 1) < tolerance.rtol:
        return None
    shown = f"{float(ratio):.6g}" if isinstance(ratio, sp.Float) else text(ratio)
    return f"off by a constant factor: this is {shown} times the expected result"


def _listed(terms, back) -> str:
    """The terms as text, in the order of their names (leading signs aside): the same
    order whichever way up the equation was written."""
    return ", ".join(sorted((text(term.xreplace(back)) for term in terms),
                            key=lambda shown: shown.lstrip("-")))


def _unsigned(term):
    """A term without its leading minus sign: named so when its sign is what is wrong (an
    equation's right-hand side is on the other side in the expected form)."""
    return -term if term.could_extract_minus_sign() else term


def _negated(missing: list, extra: list, quick: Tolerance) -> bool:
    """Each extra term is the negative of a different missing one, and none is left."""
    free = list(missing)
    for term in extra:
        match = next((m for m in free if same(-term, m, quick).equal), None)
        if match is None:
            return False
        free.remove(match)
    return not free


def _without_sine_squares(expr):
    """``expr`` with every ``sin(x)^2`` written ``1 - cos(x)^2``: one form for terms that
    the identity relates (``C - C sin^2`` is ``C cos^2``)."""
    return expr.replace(lambda e: e.is_Pow and isinstance(e.base, sp.sin) and e.exp.is_Integer
                        and e.exp > 1 and e.exp % 2 == 0,
                        lambda e: (1 - sp.cos(e.base.args[0]) ** 2) ** (e.exp // 2))


def _alike(a, b, values: dict, quick: Tolerance) -> bool:
    """Two terms are equal: at the shared points where both are defined (``values``: each
    term's values there), else by :func:`~.equivalence.same`."""
    pairs = [(x, y) for x, y in zip(values[a], values[b]) if None not in (x, y)]
    if not pairs:
        return same(a, b, quick).equal
    return all(quick.close(x, y) for x, y in pairs)


def _differing(answer, expected, quick: Tolerance) -> tuple:
    """The terms of ``answer`` and of ``expected`` (expanded) that no term of the other
    equals, and the terms of ``answer`` that one does; terms are compared by their values
    at ``quick.samples`` points drawn once for all of them."""
    given, wanted = ([t for t in sp.Add.make_args(sp.expand(e)) if t != 0]
                     for e in (answer, expected))
    symbols = set().union(*(t.free_symbols for t in given + wanted))
    shared = list(islice(points(symbols, quick), quick.samples))
    values = {t: [value_at(t, p) for p in shared] for t in {*given, *wanted}}
    extra, agreeing = [], []
    for term in given:
        match = next((w for w in wanted if w == term or _alike(term, w, values, quick)), None)
        if match is None:
            extra.append(term)
        else:
            wanted.remove(match)
            agreeing.append(term)
    return wanted, extra, agreeing


def _signs(flipped: list, agreeing: list, back, relative: bool) -> str:
    """The terms whose sign is wrong, named without their sign; in an equation (whose sign
    is free) relative to the terms that agree."""
    named = [_unsigned(term) for term in flipped]
    said = (f"the sign of the term {_listed(named, back)} is" if len(named) == 1 else
            f"the signs of the terms {_listed(named, back)} are") + " wrong"
    if not relative:
        return said
    if len(agreeing) > 2:
        return said + " relative to the other terms"
    rest = [_unsigned(term) for term in agreeing]
    return said + f" relative to {'that' if len(rest) == 1 else 'those'} of " + \
        _listed(rest, back)


def _term_lists(bundle, quick: Tolerance) -> tuple:
    """:func:`_differing` of the frozen pair, or of both with every ``sin^2`` written
    ``1 - cos^2`` where the first leaves more than two differing terms and that fewer."""
    missing, extra, agreeing = _differing(*bundle, quick)
    if len(missing) + len(extra) > 2:
        rewritten = _differing(*(_without_sine_squares(e) for e in bundle), quick)
        if len(rewritten[0]) + len(rewritten[1]) < len(missing) + len(extra):
            return rewritten
    return missing, extra, agreeing


def terms(answer, expected, tolerance: Tolerance = Tolerance(), relative: bool = False
          ) -> str | None:
    """Compare the additive terms of both (expanded): terms with the wrong sign (in an
    equation, ``relative`` to those that agree), missing, extra or changed terms, when at
    least one term agrees; where that leaves more than two, also with every ``sin^2``
    written ``1 - cos^2`` in both, which is kept when it leaves fewer."""
    bundle, back = freeze(sp.Tuple(sp.sympify(answer), sp.sympify(expected)))
    if any(sp.count_ops(e) > MAX_TERM_OPS for e in bundle):
        return None
    quick = Tolerance(tolerance.rtol, 3, tolerance.seed)
    missing, extra, agreeing = _term_lists(bundle, quick)
    if (not agreeing and bundle[0] != 0) or not (missing or extra):
        return None
    if len(missing) == len(extra) <= MAX_LISTED_TERMS and _negated(missing, extra, quick):
        return _signs(missing, agreeing, back, relative)
    if len(missing) + len(extra) > MAX_LISTED_TERMS:
        return None
    if len(missing) == 1 and len(extra) == 1:
        (m,), (e,) = missing, extra
        ratio = constant_ratio(e.xreplace(back), m.xreplace(back), quick)
        if ratio is not None and ratio != 0 and _monomial(ratio):  # not any state-free ratio
            return (f"the term {_listed([m], back)} is off by a constant factor: "
                    f"{_listed([e], back)} was given")
        return f"the term {_listed([m], back)} is wrong: {_listed([e], back)} was given"
    parts = []
    if missing:
        parts.append(("a term is" if len(missing) == 1 else "terms are")
                     + f" missing: {_listed(missing, back)}")
    if extra:
        parts.append(("a term is" if len(extra) == 1 else "terms are")
                     + f" extra: {_listed(extra, back)}")
    return "; ".join(parts)


#: What is said when no diagnosis explains a wrong scalar.
NOT_EQUAL = "not equal to the expected result"

#: Diagnoses of a wrong scalar, in the order they are tried.
DIAGNOSES = (small_angle, sign_error, factor, terms)


#: Diagnoses of a wrong equation (scaled like the reference), in the order they are tried.
EQUATION_DIAGNOSES = (small_angle, sign_error, factor, partial(terms, relative=True))


def scalar_feedback(answer, expected, tolerance: Tolerance = Tolerance(),
                    diagnoses=DIAGNOSES) -> str:
    """The first of ``diagnoses`` that explains the difference, or a plain "not equal"."""
    for diagnose in diagnoses:
        message = diagnose(answer, expected, tolerance)
        if message:
            return message
    return NOT_EQUAL


def vector_feedback(answer: tuple, expected: tuple, target, tolerance: Tolerance,
                    wrong: list[int]) -> str:
    """Which components are wrong and why; a missing or extra labelled term by name."""
    difference = [e - a for a, e in zip(answer, expected)]
    for term in target.terms:
        what = _term_error(difference, term.components, tolerance)
        if what and any(c != 0 for c in term.components):
            return f"the {term.name} term {term.formula} {what}"
    said = {i: scalar_feedback(answer[i], expected[i], tolerance) for i in wrong}
    nonzero = [i for i, e in enumerate(expected) if e != 0]
    if set(nonzero) <= set(wrong) and len(set(said.values())) == 1 and len(wrong) > 1:
        return f"every component is wrong the same way: {said[wrong[0]]}"
    return "; ".join(f"component {target.frame}.{'xyz'[i]} is wrong: {said[i]}"
                     for i in wrong)


#: A labelled term's share of a wrong answer's difference from the expected one, and
#: what that says about the term.
TERM_ERRORS = ((1, "is missing"), (-1, "is extra (counted twice)"),
               (sp.Rational(1, 2), "has the wrong sign"))


def _term_error(difference, components, tolerance: Tolerance) -> str | None:
    """What is wrong with the term ``components`` when the expected result minus the
    answer is ``difference`` (component by component), or ``None``."""
    for scale, what in TERM_ERRORS:
        if all(same(d * scale, c, tolerance).equal for d, c in zip(difference, components)):
            return what
    return None


def _origin(answer, expected, terms, scale, tolerance: Tolerance) -> str | None:
    """A term of the equation, by physical origin, that the answer misses, has twice or
    with the wrong sign; ``expected`` is the reference at the answer's scale, the terms'
    components at the reference's (divided by ``scale`` as they are named)."""
    if sum(not same(term.components[0], 0, tolerance).equal for term in terms) < 2:
        return None
    difference = [sp.sympify(expected) - sp.sympify(answer)]
    for term in terms:
        components = [c / scale for c in term.components]
        what = _term_error(difference, components, tolerance)
        if what:
            return f"the term of the {term.name}, {text(components[0])}, {what}"
    return None


def _scalings(a, b, back, tolerance: Tolerance) -> list:
    """The factors free of the state that give one rate of ``a`` the coefficient it has in
    ``b`` (distinct, highest derivatives first), or the rate of ``b`` that ``a`` lacks: the
    first rate of ``b`` by order, then name, is the one whose absence is reported. (A
    factor that depends on the state cannot scale an equation into another; with one,
    ranking the answer's scalings expanded sums of large fractions for minutes.)"""
    rates = sorted((d for d in b.free_symbols if d in back and order_of(back[d]) > 0),
                   key=lambda d: (-order_of(back[d]), d.name))
    factors = []
    for rate in rates:
        wanted, got = sp.diff(b, rate), sp.diff(a, rate)
        if wanted == 0:
            continue
        if got == 0 or same(got, 0, tolerance).equal:
            if not factors:
                return rate
            continue
        ratio = constant_ratio(wanted.xreplace(back), got.xreplace(back), tolerance)
        if ratio is None:
            continue
        if ratio not in factors:
            factors.append(ratio)
    return factors


def _differences(scaled, expected, tolerance: Tolerance) -> int:
    """How many terms of ``scaled`` and ``expected`` (expanded) no term of the other
    equals (``MAX_TERM_OPS`` past the limit)."""
    bundle, _ = freeze(sp.Tuple(sp.sympify(scaled), sp.sympify(expected)))
    if any(sp.count_ops(e) > MAX_TERM_OPS for e in bundle):
        return MAX_TERM_OPS
    missing, extra, _ = _term_lists(bundle, Tolerance(tolerance.rtol, 3, tolerance.seed))
    return len(missing) + len(extra)


def zero_factor_feedback(factor) -> str:
    """What is said of an equation answered times a factor that may be zero (``factor``,
    its part that may).

    Examples
    --------
    >>> k, c = sp.symbols("k c", positive=True)
    >>> zero_factor_feedback(k - c)  # doctest: +NORMALIZE_WHITESPACE
    'this is the expected equation multiplied by a factor that can be zero, k - c (for some
    values of the constants), and where it is zero your equation says only 0 = 0: divide
    it out'
    """
    return (f"this is the expected equation multiplied by a factor that can be zero, "
            f"{text(factor)} (for some values of the constants), and where it is zero your "
            "equation says only 0 = 0: divide it out")


def equation_feedback(answer, expected, tolerance: Tolerance, terms=()) -> str:
    """Find the factor that gives one rate of the answer the reference's coefficient, or
    1 or -1 (the factor that leaves the fewest differing terms; on a tie one without a
    minus sign: ``x'' - theta'' = 0`` for ``x'' + theta'' = 0`` has the sign of
    ``theta''`` wrong, not that of ``x''``), then name a term by its physical origin
    (``terms``, e.g. the loads at a point or a mass's inertia) or compare as scalars,
    with the reference divided by that factor: the terms are named as the student wrote
    them (``c*x'/m`` is missing from an equation divided by ``m``, not ``c*x'``).

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> x, th = coordinate("x"), coordinate("theta")
    >>> row = derivative(x, 2) + sp.cos(th)*derivative(th, 2) - sp.sin(th)*derivative(th, 1)**2
    >>> flipped = derivative(x, 2) - sp.cos(th)*derivative(th, 2) + sp.sin(th)*derivative(th, 1)**2
    >>> equation_feedback(flipped, row, Tolerance())
    "the sign of the term x'' is wrong relative to those of cos(theta)*theta'', sin(theta)*theta'^2"
    """
    bundle, back = freeze(sp.Tuple(sp.sympify(answer), sp.sympify(expected)))
    a, b = bundle
    factors = _scalings(a, b, back, tolerance)
    if isinstance(factors, sp.Symbol):
        return f"the equation has no {text(back[factors])} term"
    factors += [f for f in (sp.S.One, sp.S.NegativeOne) if f not in factors]
    ranked = sorted(factors, key=lambda f: (_differences((a * f).xreplace(back), expected,
                                                         tolerance),
                                            f.could_extract_minus_sign()))
    theirs = sp.sympify(expected) / ranked[0]
    answer = a.xreplace(back)
    return _origin(answer, theirs, terms, ranked[0], tolerance) or scalar_feedback(
        answer, theirs, tolerance, EQUATION_DIAGNOSES)


__all__ = ["DIAGNOSES", "NOT_EQUAL", "equation_feedback", "factor", "scalar_feedback", "sign_error",
           "small_angle", "terms", "vector_feedback", "zero_factor_feedback"]
