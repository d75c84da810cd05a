"""Common factors pulled out of sums: the greatest common divisor of the numbers and the
powers every term holds (masses and lengths out of an entry of a mass matrix).

Examples
--------
>>> import symengine as se
>>> m, l, a, b = se.symbols("m l a b")
>>> factored([2*m*l**2*a, 4*m*l*b]) == 2*l*m*(a*l + 2*b)
True
"""

from __future__ import annotations

import math

import symengine as se
import sympy as sp

_ZERO, _ONE = se.Integer(0), se.Integer(1)      # (comparing with them converts nothing)


def expression(form: dict):
    """A form as an expression, common factors pulled out of the coefficients (and a
    coefficient that is a small polynomial in the constants factored where that is
    shorter, :func:`polynomial_factored`) and of the whole."""
    return factored([polynomial_factored(factored(list(se.Add.make_args(c)))) * m
                     for m, c in form.items()])


#: A coefficient is factored as a polynomial (sympy's ``factor``) up to this many terms.
POLYNOMIAL_TERMS = 6


def polynomial_factored(coefficient):
    """``coefficient`` (symengine), a sum of 3 to :data:`POLYNOMIAL_TERMS` products of
    numbers and integer powers of names held by a product or alone, factored by sympy
    where that is shorter: ``m*(R**2 - 2*R*r + r**2)`` is ``m*(R - r)**2``; any other
    coefficient as it is.

    Examples
    --------
    >>> R, r, m, a = se.symbols("R r m a")
    >>> polynomial_factored(m*(-R**2 + 2*R*r - r**2))
    -(-R + r)**2*m
    >>> polynomial_factored(m*(R**2 + a))
    m*(a + R**2)
    """
    total = next((f for f in se.Mul.make_args(coefficient) if f.is_Add), None)
    if total is None or not 3 <= len(total.args) <= POLYNOMIAL_TERMS \
            or not all(_monomial(t) for t in total.args) \
            or max(_degree(t) for t in total.args) < 2 \
            or _no_shorter_factored(total):                 # (a sum of masses: linear)
        return coefficient
    found = se.sympify(sp.factor(sp.sympify(total)))
    if len(str(found)) >= len(str(total)):
        return coefficient
    return coefficient.subs({total: found})


def _no_shorter_factored(total) -> bool:
    """True when sympy's ``factor`` of ``total`` (symengine), a sum of rational multiples
    of products of names to positive powers, is visibly no shorter, without calling it
    (4 ms a sum, 20 of them in a 3-D chain's equations): no name is in every term and one
    is of power 1 in one term and in no other, so that ``total`` is irreducible but for a
    number (:func:`visibly_irreducible`) and ``factor`` gives ``c*(total/c)``, ``c`` the
    divisor of its numerators over the multiple of its denominators, of either sign;
    neither is shorter by two characters or more (the order the terms print in may move
    a sign).

    Examples
    --------
    >>> I1, I3, l, m, x = se.symbols("I1 I3 l m x")
    >>> _no_shorter_factored(-I1 + I3 - l**2*m/4), _no_shorter_factored(x/2 + I1/2 + l**2/3)
    (True, False)
    >>> _no_shorter_factored(x**2 + 2*x*l + l**2)        # (reducible: factor decides)
    False
    """
    numbers, monomials = [], []
    for term in total.args:
        number, powers = se.Integer(1), {}
        for f in se.Mul.make_args(term):
            if f.is_Number:
                number = number * f
            else:
                base, exp = (f.base, int(f.exp)) if f.is_Pow else (f, 1)
                if exp < 1:
                    return False
                powers[base] = exp
        if not number.is_Rational:
            return False
        numbers.append(number.get_num_den())
        monomials.append(powers)
    names = sorted(set().union(*monomials), key=str)
    vectors = [tuple(m.get(name, 0) for name in names) for m in monomials]
    if any(all(v[i] for v in vectors) for i in range(len(names))) or not _lone_name(vectors):
        return False
    divisor = math.gcd(*(int(p) for p, _ in numbers))
    multiple = math.lcm(*(int(q) for _, q in numbers))
    width = len(str(total))
    for sign in (1, -1):
        c = se.Rational(sign * divisor, multiple)
        candidate = c * se.expand(total / c)
        if candidate != total and len(str(candidate)) < width + 2:
            return False
    return True


def _lone_name(monomials: list) -> bool:
    """True when one of the names (the places of the exponent tuples ``monomials``) is
    of power 1 in one monomial and in no other."""
    for name in range(len(monomials[0])):
        holding = [m[name] for m in monomials if m[name]]
        if holding == [1]:
            return True
    return False


def _degree(monomial) -> int:
    return sum(int(f.exp) if f.is_Pow else 1 for f in se.Mul.make_args(monomial)
               if not f.is_Number)


def _monomial(term) -> bool:
    """A product of numbers and names to integer powers."""
    return all(f.is_Number or f.is_Symbol or f.is_Pow and f.base.is_Symbol
               and f.exp.is_Integer for f in se.Mul.make_args(term))


def visibly_irreducible(expr) -> bool:
    """True when the polynomial ``expr`` (sympy; in symbols, sines and cosines taken as
    names) has a name to the power 1 in one of its terms and in no other: then it is, up to
    the numbers and powers common to its terms, irreducible, and sympy's ``factor`` gives
    nothing ``factor_terms`` does not. (Were ``expr = f g``, with the name ``x`` in ``f``,
    ``g`` would divide ``x``'s coefficient, one term: ``g`` a common monomial.) A test in
    the terms' exponents, where ``factor`` of an 8-link pendulum's acceleration, 16 terms in
    32 names, took 4 CPU s.

    Examples
    --------
    >>> x, y, a = sp.symbols("x y a")
    >>> visibly_irreducible(a*x + y**2), visibly_irreducible(x**2 + 2*x*y + y**2)
    (True, False)
    >>> visibly_irreducible(a*x + a*y)       # (a common factor only: factor gives that)
    True
    >>> visibly_irreducible(sp.sin(2) + 1)       # (numbers only: left to factor)
    False
    >>> visibly_irreducible((a - x)*y + (x - a)*y)   # (zero once expanded)
    False
    """
    if not expr.free_symbols:
        return False
    try:
        monomials = [m for m, _ in sp.Poly(expr).terms()]
    except sp.polys.polyerrors.GeneratorsNeeded:      # it expands to a number
        return False
    return len(monomials) >= 2 and _lone_name(monomials)


def factored(terms: list):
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


def over_shared_roots(terms: list) -> list:
    """``terms`` with those that hold the same roots of sums (powers of a sum that are not
    whole) joined over them, the rest as they are: a spring's force,
    ``L0*x/sqrt(R) - L0*b*cos(W*t)/sqrt(R)``, is ``L0*(x - b*cos(W*t))/sqrt(R)``.

    Examples
    --------
    >>> x, b, c, L = se.symbols("x b c L")
    >>> root = 1/se.sqrt(x**2 + b**2)
    >>> over_shared_roots([L*x*root, -L*b*c*root, x])
    [L*(x - b*c)/sqrt(b**2 + x**2), x]
    """
    by_roots: dict = {}
    for term in terms:
        roots = tuple(sorted((f for f in se.Mul.make_args(term)
                              if f.is_Pow and not f.exp.is_Integer and f.base.is_Add), key=str))
        by_roots.setdefault(roots, []).append(term)
    joined = []
    for roots, members in by_roots.items():
        if roots and len(members) > 1:
            shared = se.Mul(*roots)
            inverse = _ONE / shared
            joined.append(shared * factored([m * inverse for m in members]))
        else:
            joined += members
    return joined


def factored_sums(expr, done: dict | None = None):
    """``expr`` (symengine) with every sum in it through :func:`factored`, inside out
    (each distinct subtree once: ``done``): the common factors of a product form as
    derived come out, ``Omega*Re*cos(lat) + Omega*l*cos(lat)`` is
    ``Omega*(Re + l)*cos(lat)``.

    Examples
    --------
    >>> W, R, l, x, m = se.symbols("Omega Re l x m")
    >>> factored_sums(m*(W*R*se.cos(x) + W*l*se.cos(x))*(2*x + 4)) == \\
    ...     2*W*m*(R + l)*(x + 2)*se.cos(x)
    True
    """
    done = {} if done is None else done
    if not expr.args:
        return expr
    found = done.get(expr)
    if found is None:
        args = [factored_sums(a, done) for a in expr.args]
        found = done[expr] = factored(args) if expr.is_Add else expr.func(*args)
    return found
