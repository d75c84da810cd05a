"""Simplify results the way a textbook prints them.

Functions of time are frozen into plain real symbols first (sympy's simplification works
far better on symbols than on ``theta(t)`` and ``Derivative(theta(t), t)``), simplified,
and thawed.

Two simplifiers, for two sizes of expression:

:func:`tidy`
    The shortest of a few general forms (sympy's ``trigsimp``, ``factor_terms``,
    ``simplify``); thorough, for the small results of ``find`` queries.
:func:`collected`
    Rules made for equations of motion, whose cost grows with the size of the expanded
    entry and no faster: the entry is expanded, its terms are grouped by the rates (and
    any other factor that is not a sine or cosine, such as ``1/cos(phi)``), each group's
    sines and cosines are written either as they are or as a sum of sines and cosines of
    sums and differences of the angles (``sin(a) sin(b) + cos(a) cos(b) = cos(a - b)``,
    ``sin(a)**2 + cos(a)**2 = 1``), whichever is shorter, and common factors (masses,
    lengths) are pulled out. An entry whose terms divide by sines and cosines of the
    angles (``tan``, ``1/cos``) is also written over their common denominator, cancelling
    each sine or cosine that divides the numerator exactly (``sin(q) tan(q) - 1/cos(q) =
    -cos(q)``: a removable singularity removed). It runs in symengine.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> tidy(sp.sin(th)**2 * derivative(th, 1) + sp.cos(th)**2 * derivative(th, 1))
Derivative(theta(t), t)
"""

from __future__ import annotations

import math
import random

import symengine as se
import sympy as sp

from . import denominators, harmonics
from ..model.symbols import freeze

#: Above this many operations, full ``simplify`` is too slow and only the cheap forms are
#: tried; above ``EXPAND_OPS`` nothing is expanded.
FULL_SIMPLIFY_OPS = 400
EXPAND_OPS = 3000

_ZERO, _ONE = se.Integer(0), se.Integer(1)      # (comparing with them converts nothing)

#: :func:`collected` leaves an entry as it is when its expansion would hold more terms.
EXPANDED_TERMS = 20000
#: ... and a group of its terms as it is when writing their products of sines and cosines
#: as sums (a product of k of them is 2**(k - 1) harmonics) would give more.
HARMONIC_TERMS = 2 ** 20


def _candidates(expr):
    ops = sp.count_ops(expr)
    if ops <= EXPAND_OPS:
        expanded = sp.trigsimp(sp.expand(expr))
        yield expanded
        yield sp.factor_terms(expanded)
    else:
        yield sp.trigsimp(expr)
    if ops <= FULL_SIMPLIFY_OPS:
        simplified = sp.simplify(expr)
        yield simplified
        yield sp.factor(simplified)      # (simplify keeps x**2 - 2*x*y + y**2 expanded)
        if simplified.is_number and simplified.has(sp.sqrt(2).func):
            yield sp.simplify(sp.sqrtdenest(simplified))


def tidy(expr) -> sp.Expr:
    """A simplified form of ``expr``: the shortest of a few standard forms (expanded and
    trig-simplified, with common factors pulled out, or ``simplify``'s)."""
    expr = sp.sympify(expr)
    if expr.is_Number:
        return expr
    frozen, back = freeze(expr)
    best = min(_candidates(frozen), key=sp.count_ops)
    return best.xreplace(back)


# ---- equations of motion -------------------------------------------------------------------
def _product(kind_a, a, kind_b, b):
    """``kind_a(a) * kind_b(b)`` as a sum of sines and cosines (``kind`` is se.sin/se.cos);
    symengine normalizes the signs of the arguments."""
    plus, minus = a + b, a - b
    if kind_a is kind_b is se.cos:
        return (se.cos(minus) + se.cos(plus)) / 2
    if kind_a is kind_b:
        return (se.cos(minus) - se.cos(plus)) / 2
    if kind_a is se.sin:
        return (se.sin(plus) + se.sin(minus)) / 2
    return (se.sin(plus) - se.sin(minus)) / 2


def _harmonic(term):
    """``(coefficient, kind, argument)`` of a term ``c * sin(x)``, ``c * cos(x)`` or ``c``."""
    trig = [f for f in (term.args if term.is_Mul else (term,)) if isinstance(f, (se.sin, se.cos))]
    if not trig:
        return term, None, None
    return term / trig[0], type(trig[0]), trig[0].args[0]


class Fourier:
    """Products of sines and cosines as sums of sines and cosines (cached by product), and
    the other caches one simplification run shares: the size of each subtree and how
    each factor splits (:meth:`split`)."""

    def __init__(self):
        self._cache = {}
        self._products = {}
        self.angles = frozenset()
        self._sizes: dict = {}
        self._factors: dict = {}        # varying -> {factor: how it splits}
        self._angles: dict = {}        # symbol -> its number in harmonics' vectors
        self._vectors: dict = {}
        self._exact: dict = {}
        self._leading: dict = {}
        self._components: dict = {}
        self._trig: dict = {}
        self._monomials: dict = {}
        self._symbols: dict = {}
        self._powers: dict = {}

    def products(self, kind, arg):
        """``kind(arg)`` by the addition formulas as a polynomial in sines and cosines of
        the angles (the terms of ``arg``, integer multiples taken apart); 1 for no kind."""
        if kind is None:
            return se.Integer(1)
        if (kind, arg) not in self._products:
            terms = se.Add.make_args(arg)
            first = terms[0]
            if len(terms) > 1:
                a, b = first, arg - first
            else:
                n = first.args[0] if first.is_Mul and first.args[0].is_Number else se.Integer(1)
                angle = first / n
                if not (n.is_integer and abs(n) > 1):
                    self.angles = self.angles | arg.free_symbols
                    return kind(arg)
                a = angle if n > 0 else -angle
                b = first - a
            sa, ca = self.products(se.sin, a), self.products(se.cos, a)
            sb, cb = self.products(se.sin, b), self.products(se.cos, b)
            value = sa * cb + ca * sb if kind is se.sin else ca * cb - sa * sb
            self._products[(kind, arg)] = se.expand(value)
        return self._products[(kind, arg)]

    def __call__(self, factors: tuple):
        """The product of ``factors`` (``(kind, argument)`` pairs, sorted) as a sum; built
        on the product of all but the last factor, so that shared prefixes are done once."""
        if not factors:
            return se.Integer(1)
        if factors not in self._cache:
            kind, arg = factors[-1]
            parts = []
            for term in se.Add.make_args(self(factors[:-1])):
                c, k, a = _harmonic(term)
                parts.append(c * (kind(arg) if k is None else _product(k, a, kind, arg)))
            self._cache[factors] = se.expand(se.Add(*parts))
        return self._cache[factors]


    # ---- harmonics of integer combinations of angles, exactly (dynsym.expr.harmonics) --
    def _vector(self, arg):
        """``arg`` as a harmonics vector when it is an integer combination of symbols,
        else ``None``."""
        if arg not in self._vectors:
            vector = {}
            for term in se.Add.make_args(arg):
                n, symbol = (term.args if term.is_Mul and len(term.args) == 2
                             else (se.Integer(1), term))
                if not (n.is_Integer and isinstance(symbol, se.Symbol)):
                    vector = None
                    break
                index = self._angles.setdefault(symbol, len(self._angles))
                vector[index] = vector.get(index, 0) + int(n)
            self._vectors[arg] = vector and tuple(sorted((i, n) for i, n in vector.items() if n))
        return self._vectors[arg]

    def exact(self, items) -> list | None:
        """``items`` (``(c, trig)``) as ``(c, (reduced, scale))``: the product of sines
        and cosines as a sum of harmonics expanded by the addition formulas
        (:func:`harmonics.scaled_reduced`), integers over their denominator; ``None``
        unless every argument is an integer combination of symbols."""
        found = []
        for c, trig in items:
            if trig not in self._exact:
                vectors = [self._vector(arg) for _, arg in trig]
                if any(v is None for v in vectors):
                    return None
                self._exact[trig] = harmonics.scaled_reduced(
                    [("sin" if kind is se.sin else "cos", v)
                     for (kind, _), v in zip(trig, vectors)],
                    self._component)
                self.angles = self.angles | {a for _, arg in trig for a in arg.free_symbols}
            found.append((c, self._exact[trig]))
        return found

    def _component(self, factors: tuple) -> tuple[dict, int]:
        """:func:`harmonics.reduced_component`, cached (products share their angles'
        factors)."""
        if factors not in self._components:
            self._components[factors] = harmonics.reduced_component(factors)
        return self._components[factors]

    def trig_product(self, trig: tuple):
        """The product of ``trig``'s ``(kind, argument)`` pairs in symengine, cached."""
        found = self._trig.get(trig)
        if found is None:
            found = self._trig[trig] = se.Mul(*[kind(arg) for kind, arg in trig])
        return found

    def harmonics_of(self, monomial: tuple) -> tuple[dict, int]:
        """:func:`harmonics.harmonics_of`, cached."""
        if monomial not in self._leading:
            self._leading[monomial] = harmonics.harmonics_of(monomial)
        return self._leading[monomial]

    def harmonic(self, harmonic: tuple):
        """``(sign, kind(argument))`` in symengine of a normal harmonic (symengine may
        write it with the opposite sign of the argument)."""
        if harmonic not in self._monomials:
            kind, vector = harmonic
            angle = self._symbol
            value = (se.sin if kind == "sin" else se.cos)(
                se.Add(*[n * angle(i) for i, n in vector]))
            sign = -1 if value.is_Mul else 1
            self._monomials[harmonic] = (sign, sign * value)
        return self._monomials[harmonic]

    def monomial(self, monomial: tuple):
        """A product ``((i, cos power, sin power), ...)`` of the angles' sines and
        cosines in symengine."""
        if monomial not in self._monomials:
            self._monomials[monomial] = se.Mul(*[
                se.cos(self._symbol(i)) ** c * se.sin(self._symbol(i)) ** s
                for i, c, s in monomial])
        return self._monomials[monomial]

    def sines_cosines(self, factor, varying: frozenset) -> tuple:
        """:func:`_as_sines_cosines` of ``factor``, cached."""
        memo = (factor, varying)
        if memo not in self._powers:
            self._powers[memo] = _as_sines_cosines(factor, varying)
        return self._powers[memo]

    def angle_index(self, angle) -> int | None:
        """The number of ``angle`` in the monomials of :meth:`exact`, ``None`` when no
        product it was given holds ``angle``."""
        return self._angles.get(angle)

    def _symbol(self, index: int):
        if len(self._symbols) != len(self._angles):
            self._symbols = {i: a for a, i in self._angles.items()}
        return self._symbols[index]

    def size(self, expr) -> int:
        """Nodes in a symengine expression tree (the measure of "shorter")."""
        count = self._sizes.get(expr)
        if count is None:
            count = self._sizes[expr] = 1 + sum(self.size(a) for a in expr.args)
        return count

    def cost(self, form: dict) -> int:
        """The size of a form ``{monomial: coefficient}``."""
        return sum(self.size(m) + self.size(c) for m, c in form.items())

    def split(self, term, varying: frozenset):
        """A term of an expanded entry as ``(constant, key, trig)``: the factor free of
        ``varying``, the rest that is not a positive power of a sine or cosine, and those
        powers as ``(kind, argument)`` repeated (sorted by their text)."""
        memo = self._factors.get(varying)
        if memo is None:
            memo = self._factors[varying] = {}
        constant, key, trig = [], [], []
        for factor in (term.args if term.is_Mul else (term,)):
            found = memo.get(factor)
            if found is None:
                found = memo[factor] = _factor(factor, varying)
            part, value = found
            (constant if part == 0 else key if part == 1 else trig).extend(value)
        trig.sort(key=lambda item: item[0])
        return _product_of(constant), _product_of(key), tuple(pair for _, pair in trig)


def _product_of(factors: list):
    """``se.Mul(*factors)``, without building a product of one factor or of none."""
    if len(factors) == 1:
        return factors[0]
    return se.Mul(*factors) if factors else _ONE


def _factor(factor, varying: frozenset) -> tuple[int, list]:
    """How a factor of a term splits (:meth:`Fourier.split`): ``(0, [factor])`` constant,
    ``(1, [factor])`` key, or ``(2, [(text, (kind, argument)), ...])`` a positive power of
    a sine or cosine."""
    base, exp = factor.as_base_exp() if factor.is_Pow else (factor, se.Integer(1))
    if not (factor.free_symbols & varying):
        return 0, [factor]
    if isinstance(base, (se.sin, se.cos)) and exp.is_integer and exp > 0:
        pair = (type(base), base.args[0])
        return 2, [(str(pair), pair)] * int(exp)
    return 1, [factor]


def _grouped(pairs) -> dict:
    """``{monomial: coefficient}`` of ``sum(coefficient * monomial)``, the coefficients of
    equal monomials summed (as lists, by :func:`_merged`), zeros left out."""
    groups: dict = {}
    for coefficient, monomial in pairs:
        groups.setdefault(monomial, []).append(coefficient)
    return _merged(groups)


def _merged(groups: dict) -> dict:
    summed = {m: se.Add(*cs) for m, cs in groups.items()}
    return {m: c for m, c in summed.items() if c != _ZERO}


def _expression(form: dict):
    """A form as an expression, common factors pulled out of the coefficients and of the
    whole."""
    return _factored([_factored(list(se.Add.make_args(c))) * m for m, c in form.items()])


def _factored(terms: list):
    """``sum(terms)`` as ``common * sum(terms / common)``: the common factor is the
    greatest common divisor of the numbers' numerators over that of their denominators
    (negative when every term is), times the powers every term holds."""
    terms = [t for t in terms if t != _ZERO]
    if len(terms) < 2:
        return se.Add(*terms)
    numbers, powers = [], None
    for term in terms:
        p, q, mine = 1, 1, {}
        for factor in (term.args if term.is_Mul else (term,)):
            if factor.is_Number:
                if not factor.is_Rational:      # a float: no common number
                    return se.Add(*terms)
                if factor.is_Integer:
                    p *= int(factor)
                else:
                    num, den = factor.get_num_den()
                    p, q = p * int(num), q * int(den)
            elif not factor.is_Pow:
                mine[factor] = 1
            elif factor.exp.is_Integer and int(factor.exp) > 0:
                mine[factor.base] = int(factor.exp)
        g = math.gcd(p, q) * (-1 if q < 0 else 1)
        numbers.append((p // g, q // g))
        powers = mine if powers is None else {b: min(e, mine[b]) for b, e in powers.items()
                                              if b in mine}
    numerator = math.gcd(*(p for p, _ in numbers))
    denominator = math.gcd(*(q for _, q in numbers))
    sign = -1 if all(p < 0 for p, _ in numbers) else 1
    common = se.Rational(sign * numerator, denominator) * se.Mul(*[b ** e for b, e in powers.items()])
    if common == _ONE:
        return se.Add(*terms)
    inverse = _ONE / common        # (dividing each term by common would invert it each time)
    return common * se.Add(*[t * inverse for t in terms])


def expanded_terms(expr, _seen=None) -> int:
    """How many terms expanding ``expr`` (symengine) gives at most (none cancelling),
    counted without expanding.

    Examples
    --------
    >>> x, y = se.symbols("x y")
    >>> expanded_terms((x + y + 1)**2 * (x - y) + se.sin(x + y))
    13
    """
    seen = {} if _seen is None else _seen
    if expr not in seen:
        if expr.is_Add:
            count = sum(expanded_terms(a, seen) for a in expr.args)
        elif expr.is_Mul:
            count = math.prod(expanded_terms(a, seen) for a in expr.args)
        elif expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
            k, n = expanded_terms(expr.base, seen), int(expr.exp)
            count = math.comb(k + n - 1, n)
        else:
            count = 1
        seen[expr] = count
    return seen[expr]


def within_budget(expr) -> bool:
    """True when :func:`collected` simplifies ``expr`` (symengine): its expansion holds at
    most :data:`EXPANDED_TERMS` terms."""
    return expanded_terms(expr) <= EXPANDED_TERMS


def collected(expr, varying, fourier: Fourier | None = None):
    """An equation-of-motion entry (symengine) in textbook form, or ``expr`` itself when
    its expansion exceeds :data:`EXPANDED_TERMS` terms.

    ``varying`` is the set of the state's symbols (coordinates, rates); everything else is
    a constant. The result is equal to ``expr`` for every state.

    Examples
    --------
    >>> q1, q2, u, m, l = se.symbols("q1 q2 u m l")
    >>> e = m*l*(se.sin(q1)*se.sin(q2) + se.cos(q1)*se.cos(q2))*u**2 + m*l*u**2*se.sin(q1)**2
    >>> collected(e, {q1, q2, u})
    l*m*u**2*(sin(q1)**2 + cos(q1 - q2))
    """
    return (_collected(expr, frozenset(varying), fourier or Fourier()) if within_budget(expr)
            else expr)


def collected_entries(exprs, varying) -> tuple[list, tuple]:
    """Each of ``exprs`` (symengine) through :func:`collected`, sharing one :class:`Fourier`
    cache, and the indices of those left as derived because they exceed the budget (each
    entry's budget counted once).

    Examples
    --------
    >>> q, u = se.symbols("q u")
    >>> collected_entries([u*(se.sin(q)**2 + se.cos(q)**2), u], {q, u})
    ([u, u], ())
    """
    fourier, entries, kept = Fourier(), [], []
    varying = frozenset(varying)
    done: dict = {}                  # each entry once (a mass matrix is symmetric)
    for index, expr in enumerate(exprs):
        if expr not in done:
            done[expr] = _collected(expr, varying, fourier) if within_budget(expr) else None
        if done[expr] is None:
            entries.append(expr)
            kept.append(index)
        else:
            entries.append(done[expr])
    return entries, tuple(kept)


def _collected(expr, varying, fourier: Fourier):
    """:func:`collected` of an entry within the budget: of the entry as it is and, when
    its terms divide by sines and cosines of angles, of the entry over their common
    denominator (:func:`_over_common_denominator`), the shorter."""
    terms = se.Add.make_args(se.expand(expr))
    groups = _groups(terms, varying, fourier)
    found = _by_groups(groups, fourier)
    if not any(fourier.sines_cosines(f, varying) for key in groups for f in se.Mul.make_args(key)):
        return found                 # no key divides by a sine or cosine, or holds a tangent
    combined = _over_common_denominator(terms, varying, fourier)
    if combined is None:
        return found
    other = _by_groups(_groups(se.Add.make_args(se.expand(combined)), varying, fourier), fourier)
    return min((found, other), key=fourier.size)


#: The reciprocal functions as ``{function: ((kind, power), ...)}`` of sines and cosines.
_RECIPROCALS = {se.tan: ((se.sin, 1), (se.cos, -1)), se.cot: ((se.cos, 1), (se.sin, -1)),
                se.sec: ((se.cos, -1),), se.csc: ((se.sin, -1),)}


def _as_sines_cosines(factor, varying) -> tuple:
    """``factor`` as ``((kind, angle, power), ...)`` when it is a power of a sine, cosine,
    tangent, cotangent, secant or cosecant of one state symbol, else ``()``."""
    base, exp = factor.as_base_exp() if factor.is_Pow else (factor, se.Integer(1))
    if not (exp.is_Integer and len(base.args) == 1 and base.args[0] in varying):
        return ()
    angle = base.args[0]
    if isinstance(base, (se.sin, se.cos)):
        return ((type(base), angle, int(exp)),)
    pairs = _RECIPROCALS.get(type(base), ())
    return tuple((kind, angle, n * int(exp)) for kind, n in pairs)


def _over_common_denominator(terms, varying, fourier: Fourier):
    """The sum of ``terms`` as ``numerator / denominator`` when some term divides by a
    power of the sine or cosine of a state symbol (or holds a tangent, cotangent, secant
    or cosecant of one): the denominator the lowest common one of the terms, made lower
    by every power of a sine or cosine that divides the numerator exactly in the ring
    where ``sin**2 + cos**2 = 1`` (:func:`dynsym.expr.denominators.divided`), so that a
    removable singularity (``tan(q) sin(q) - 1/cos(q) = -cos(q)``) is removed. ``None``
    when no term divides so, the numerator's angles are no integer combinations, its
    products of sines and cosines would give more than :data:`HARMONIC_TERMS` harmonics,
    or its normal forms grow past :data:`EXPANDED_TERMS` terms."""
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
    if sum(2 ** max(len(trig) - 1, 0) for _, trig in items) > HARMONIC_TERMS:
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
        if len(poly) > EXPANDED_TERMS:
            return None
        remaining.append(kind(angle) ** (k - power))
    return se.Add(*[c * fourier.monomial(m) for m, c in poly.items()]) * se.Mul(*remaining)


def _groups(terms, varying, fourier: Fourier) -> dict:
    """An expanded entry's ``terms`` as ``{key: [(constant, trig), ...]}`` by
    :meth:`Fourier.split`."""
    groups: dict = {}
    for term in terms:
        constant, key, trig = fourier.split(term, varying)
        groups.setdefault(key, []).append((constant, trig))
    return groups


def _by_groups(groups: dict, fourier: Fourier):
    """:func:`collected` of the sum of an expanded entry's terms in ``groups``
    (:func:`_groups`), as they are."""
    total = []
    for key, items in groups.items():
        classes: dict = {}
        for c, trig in items:
            classes.setdefault(tuple(sorted(str(arg) for _, arg in trig)), []).append((c, trig))
        candidates = _forms(items, fourier)
        if len(classes) > 1:
            by_class: dict = {}
            for members in classes.values():
                for m, c in min(_forms(members, fourier), key=fourier.cost).items():
                    by_class.setdefault(m, []).append(c)
            candidates += (_merged(by_class),)
        total.append(key * _expression(min(candidates, key=fourier.cost)))
    return _factored(total)


def _forms(items, fourier) -> tuple:
    """Terms ``c * prod(sin/cos)`` (as ``{monomial: coefficient}``) as they are, as a sum
    of sines and cosines of sums and differences of the angles, and that sum expanded
    again into products of sines and cosines of the angles (with its cancellations); the
    last two from the terms of each product summed first (a pendulum's mass terms share
    their products of sines and cosines)."""
    as_is = _grouped((c, fourier.trig_product(trig)) for c, trig in items)
    if sum(2 ** max(len(trig) - 1, 0) for _, trig in items) > HARMONIC_TERMS:
        return (as_is,)
    by_trig: dict = {}
    for c, trig in items:
        by_trig.setdefault(trig, []).append(c)
    exact = fourier.exact([(se.Add(*cs), trig) for trig, cs in by_trig.items()])
    if exact is not None:
        return (as_is, *_exact_forms(exact, fourier))
    harmonics = se.Add.make_args(se.expand(se.Add(*[c * fourier(trig) for c, trig in items])))
    as_sum = _grouped(_pair(h) for h in harmonics)
    products = se.expand(se.Add(*[c * fourier.products(kind, arg)
                                  for c, kind, arg in map(_harmonic, harmonics)]))
    return as_is, as_sum, _grouped(_pair_products(p, fourier) for p in se.Add.make_args(products))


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
    """The sum and product forms of :func:`_forms` from ``(c, (reduced, scale))`` terms
    (:meth:`Fourier.exact`), computed on their integers: the product form is the sum of
    the reduced products, in which ``sin**2 + cos**2`` and its like have cancelled, and
    the sum form is read from that sum's monomials (:func:`harmonics.harmonics_of`), so
    that its cost is that of the result and not that of the products' harmonics."""
    top = max(scale for _, (_, scale) in exact)      # the scales are powers of two
    poly: dict = {}                                  # monomial -> {c: numerator over top}
    for c, (reduced, scale) in exact:
        times = top // scale
        for monomial, n in reduced.items():
            by_constant = poly.setdefault(monomial, {})
            by_constant[c] = by_constant.get(c, 0) + n * times
    products: dict = {}
    live: dict = {}                                  # the monomials that did not cancel
    kept = []                                        # (monomial's harmonics, {c: n})
    for monomial, by_constant in poly.items():
        coefficient = _combination(by_constant, 1, top)
        if coefficient != _ZERO:
            products[fourier.monomial(monomial)] = coefficient
            live[monomial] = by_constant
            kept.append((fourier.harmonics_of(monomial), by_constant))
    squares = _homogenized(live)
    absorbed = None if squares is None else {
        fourier.monomial(m): c for m, c in ((m, _combination(by_constant, 1, top))
                                            for m, by_constant in squares.items())
        if c != _ZERO}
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
        coefficient = _combination(by_constant, sign, top * common)
        if coefficient != _ZERO:
            as_sum[value] = coefficient
    return (as_sum, products) if absorbed is None else (as_sum, products, absorbed)


def _combination(by_constant: dict, sign: int, scale: int):
    """``sum(sign * n / scale * c)`` over ``{c: n}``, ``n`` integers, expanded."""
    return se.expand(se.Add(*[se.Rational(sign * n, scale) * c
                              for c, n in by_constant.items() if n]))


def _pair_products(term, fourier):
    """``(coefficient, product of sines and cosines)`` of a term of an expanded product
    form."""
    constant, key, trig = fourier.split(term, fourier.angles)
    return constant * key, fourier.trig_product(trig)


def _pair(term):
    """``(coefficient, harmonic)`` of a term of a sum of sines and cosines."""
    c, kind, arg = _harmonic(term)
    return (c, se.Integer(1)) if kind is None else (c, kind(arg))


def fits(expr) -> bool:
    """True when :func:`textbook` simplifies the model expression ``expr`` (sympy): it is
    within :func:`within_budget`."""
    return within_budget(se.sympify(freeze(sp.sympify(expr))[0]))


def textbook(expr) -> sp.Expr:
    """A model expression (sympy, functions of time) through :func:`collected`.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> a, b = coordinate("a"), coordinate("b")
    >>> m, l = sp.symbols("m l")
    >>> textbook(m*l*(sp.sin(a)*sp.cos(b) - sp.cos(a)*sp.sin(b))*derivative(b, 1)**2 + m*l)
    l*m*(sin(a(t) - b(t))*Derivative(b(t), t)**2 + 1)
    """
    frozen, back = freeze(sp.sympify(expr))
    # plain names both ways: symengine keeps no assumptions and no dummies
    plain = {d: sp.Symbol(f"_s{i}") for i, d in enumerate(sorted(frozen.free_symbols, key=str))}
    state = {se.Symbol(plain[d].name) for d in back if d in plain}
    result = sp.sympify(collected(se.sympify(frozen.xreplace(plain)), state))
    return result.xreplace({s: d for d, s in plain.items()}).xreplace(back)


def is_zero(expr, samples: int = 3) -> bool:
    """True when ``expr`` simplifies to zero, or vanishes at seeded random points (an
    identity that sympy's simplification does not prove).

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> is_zero(sp.sin(x)**2 + sp.cos(x)**2 - 1), is_zero(x)
    (True, False)
    """
    frozen, _ = freeze(sp.sympify(expr))
    if frozen == 0 or sp.expand(frozen) == 0:
        return True
    symbols = sorted(frozen.free_symbols, key=str)
    rng = random.Random(1)
    for _ in range(samples):
        point = {s: sp.Float(rng.uniform(0.2, 1.3)) for s in symbols}
        value = complex(frozen.evalf(subs=point))
        if not abs(value) < 1e-9:
            return False
    return True
