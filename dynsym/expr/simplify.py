"""Simplify results the way a textbook prints them.

:func:`tidy` gives the shortest of a few forms, for the results of ``find`` queries: a
polynomial in sines and cosines (most of them) by the rules made for the equations of
motion (:mod:`dynsym.expr.collection`), anything else by sympy's general ``trigsimp``,
``factor_terms`` and ``simplify``. Functions of time are frozen into plain real symbols
first (sympy's simplification works far better on symbols than on ``theta(t)`` and
``Derivative(theta(t), t)``), simplified, and thawed.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> tidy(sp.sin(th)**2 * derivative(th, 1) + sp.cos(th)**2 * derivative(th, 1))
Derivative(theta(t), t)
"""

from __future__ import annotations

import cmath
import functools
import math
import random

import symengine as se
import sympy as sp

from ..model.symbols import freeze
from .algebraic import reduced
from .collection import collected_frozen
from .decimals import terminating_decimal
from .factoring import visibly_irreducible
from .square_roots import collected_by_roots, roots_of_squares, squares_out

#: Above this many operations, full ``simplify`` is too slow and only the cheap forms are
#: tried; above ``EXPAND_OPS`` nothing is expanded.
FULL_SIMPLIFY_OPS = 400
EXPAND_OPS = 3000
#: A polynomial is put through sympy's ``factor`` (for a perfect square) only up to this
#: many terms expanded: its time grows steeply with the terms and symbols (the 8-link
#: pendulum's kinetic energy, 204 terms, took 3 to 90 CPU s), where the squares a textbook
#: writes have a few (in the bundled problems and trials it wins with 3).
FACTOR_TERMS = 24
#: A polynomial whose expansion has more terms is not taken expanded (nor collected from
#: its expansion, which the collection does itself): the 20-link pendulum's angular
#: momentum, 3500 operations as found, expands to 51000, and expanding it and taking its
#: common factors out took 9 of a find's 16 CPU s.
EXPANDED_FORM_TERMS = 400
#: A polynomial form with more nodes (:func:`_nodes`) is not put through ``factor_terms``
#: (common factors out at every level), which takes long and saves little on it: the
#: 20-link pendulum's angular momentum about its pivot (15000 nodes, 7540 operations) took
#: 0.9 CPU s a form to lose 8 operations. The largest polynomial form the bundled problems
#: and trials tidy has 267 nodes.
FACTOR_TERMS_NODES = 6000
#: A polynomial in roots and absolute values of polynomials (a speed, a magnitude; a
#: tangential acceleration, over a speed; a curvature) whose polynomials expand to more
#: terms is tidied polynomial by polynomial and as a polynomial in them, by the
#: polynomial's rules, not by sympy's ``simplify`` and ``trigsimp``: the 20-link
#: pendulum's speed, 400 terms under the root, took over 90 s.
ROOT_BASE_TERMS = 24


def _candidates(expr, state):
    """The forms :func:`tidy` chooses from, the first of equally short ones taken.

    A polynomial in sines, cosines and symbols (:func:`_polynomial`), whatever its size, is
    taken expanded (up to :data:`EXPANDED_FORM_TERMS` terms) and as written, each with its common factors out, and in the
    collection's forms (:func:`~dynsym.expr.collection.collected_frozen`: by rates and
    constants, products of sines and cosines of the same angles as harmonics where shorter,
    ``sin^2 + cos^2`` gone) of itself and of its expansion, the last also factored (a
    perfect square) where it has at most :data:`FACTOR_TERMS` terms and may factor
    (:func:`~dynsym.expr.factoring.visibly_irreducible`).
    An expression holding absolute values, or roots of polynomials with square factors,
    competes with its form with those factors out
    (:func:`~dynsym.expr.square_roots.squares_out`) and its sums collected by the roots
    and absolute values they hold, coefficients factored. A polynomial in roots (powers to a fraction) and absolute values of polynomials that
    expand to more than :data:`ROOT_BASE_TERMS` terms (:func:`_large_roots`) is its best
    form as a polynomial in them, each made of its polynomial's best form. Anything else (roots, other functions, symbols in denominators) is expanded
    and trig-simplified, with its common factors out, and put through sympy's ``simplify``
    where it is small enough: that takes most of a find's time."""
    if _polynomial(expr):
        forms = (sp.expand(expr), expr) if _expanded_terms(expr) <= EXPANDED_FORM_TERMS \
            else (expr,)
        for form in forms:
            yield form
            if _nodes(form) <= FACTOR_TERMS_NODES:
                yield sp.factor_terms(form)
        for form in reversed(forms):
            collected = collected_frozen(form, state)
            yield collected
            if _nodes(collected) <= FACTOR_TERMS_NODES:
                yield sp.factor_terms(collected)
        if _expanded_terms(collected) <= FACTOR_TERMS and not visibly_irreducible(collected):
            yield sp.factor(collected)
        return
    squared = squares_out(expr)
    if expr.has(sp.Abs) or squared != expr:             # roots of perfect squares
        collected = collected_by_roots(squared)
        if collected != expr:
            yield from _candidates(collected, state)
    roots = _large_roots(expr)
    names = {node: sp.Dummy() for node in roots}
    rest = expr.xreplace(names)
    if roots and _polynomial(rest):
        yield min(_candidates(rest, state), key=_cost).xreplace(
            {names[node]: rebuild(min(_candidates(base, state), key=_cost))
             for node, (base, rebuild) in roots.items()})
        return
    ops = sp.count_ops(expr)
    if ops > FULL_SIMPLIFY_OPS and _over_sines_cosines(expr):
        collected = collected_frozen(expr, state)
        yield collected
        yield sp.factor_terms(collected)
        return
    if ops <= EXPAND_OPS:
        expanded = sp.trigsimp(sp.expand(expr))
        yield expanded
        yield sp.factor_terms(expanded)
        if sp.count_ops(expanded) <= FULL_SIMPLIFY_OPS and _unlike_denominators(expanded):
            together = sp.trigsimp(sp.together(expanded))
            yield together
            yield sp.factor_terms(together)
    else:
        yield sp.trigsimp(expr)
    if ops <= FULL_SIMPLIFY_OPS:
        simplified = sp.simplify(expr)
        yield simplified
        yield sp.factor(simplified)      # (simplify keeps x**2 - 2*x*y + y**2 expanded)
        if simplified.is_number and simplified.has(sp.sqrt(2).func):
            yield sp.simplify(sp.sqrtdenest(simplified))


def _over_sines_cosines(expr) -> bool:
    """True when ``expr`` is a polynomial in sines, cosines, tangents and symbols but for
    denominators that are powers of sines, cosines and symbols: what the collection writes
    over a common denominator (:func:`~dynsym.expr.collection.collected_frozen`), as it
    does the equations of motion, in a fraction of ``trigsimp``'s time (an engine's crank
    torque for a constant speed, 566 operations over powers of ``cos(beta)``: 10 CPU s of
    ``trigsimp`` and 550 operations; 0.1 s and 330 collected).

    Examples
    --------
    >>> x, y, m = sp.symbols("x y m")
    >>> _over_sines_cosines(m*sp.sin(x)/sp.cos(y)**3 + sp.tan(y)), _over_sines_cosines(1/(x + y))
    (True, False)
    """
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Pow):
            if not node.exp.is_Integer or node.exp < 0 and not isinstance(
                    node.base, (sp.Symbol, sp.sin, sp.cos)):
                return False
        elif not isinstance(node, (sp.Add, sp.Mul, sp.Symbol, sp.Number, sp.sin, sp.cos,
                                   sp.tan)):
            return False
    return True


def _large_roots(expr) -> dict:
    """``{node: (polynomial, rebuild)}`` of each root (a power to a fraction) and absolute
    value in ``expr`` of a polynomial that expands to more than :data:`ROOT_BASE_TERMS`
    terms, ``rebuild`` making the node again from a form of the polynomial.

    Examples
    --------
    >>> x = sp.symbols("x1:27")
    >>> big = sum(x)
    >>> found = _large_roots(sp.sqrt(big) + sp.Abs(big) + sp.sqrt(x[0] + 1))
    >>> sorted(type(node).__name__ for node in found), found[sp.sqrt(big)][1](4)
    (['Abs', 'Pow'], 2)
    """
    found = {}
    for node in expr.atoms(sp.Pow, sp.Abs):
        if isinstance(node, sp.Abs):
            base, rebuild = node.args[0], sp.Abs
        elif node.exp.is_Rational and not node.exp.is_Integer:
            base, rebuild = node.base, (lambda b, e=node.exp: b ** e)
        else:
            continue
        if _polynomial(base) and _expanded_terms(base) > ROOT_BASE_TERMS:
            found[node] = (base, rebuild)
    return found


def _expanded_terms(expr) -> int:
    """The terms of ``expr`` expanded, counted in symengine (sympy's expansion of a large
    product of sums takes seconds)."""
    expanded = se.expand(se.sympify(expr))
    return len(expanded.args) if isinstance(expanded, se.Add) else 1


def _polynomial(expr) -> bool:
    """True when ``expr`` is a polynomial in sines, cosines and symbols with number
    coefficients: what the collection's rules and sympy's ``factor`` simplify as well as
    ``simplify`` does, in a fraction of its time. A symbol in a denominator is left to
    ``simplify``, which cancels it (``(g m + m a)/m``).

    Examples
    --------
    >>> x, m = sp.symbols("x m")
    >>> _polynomial(m*sp.sin(x)**2/2 + sp.cos(x)), _polynomial(sp.sqrt(x)), _polynomial(x/m)
    (True, False, False)
    """
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Pow):
            if not node.exp.is_Integer or node.exp < 0:
                return False
        elif not isinstance(node, (sp.Add, sp.Mul, sp.Symbol, sp.Number, sp.sin, sp.cos)):
            return False
    return True


def _nodes(expr) -> int:
    """The nodes of ``expr``'s tree: its size, cheaper to count than its operations.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> _nodes(x*y + 2)
    5
    """
    return sum(1 for _ in sp.preorder_traversal(expr))


def _unlike_denominators(expr) -> bool:
    """True when a sum in ``expr`` has terms over different denominators, one of them a
    sine's or cosine's: a sum that a common denominator may shorten (``tan(x)/2 - 1/(4
    cos(x)^3)``), which trigsimp of the expanded sum does not write over one (a sum over
    other denominators, ``k/m - c^2/(4 m^2)``, is left: trigsimp over one costs more).

    Examples
    --------
    >>> x, m = sp.symbols("x m")
    >>> _unlike_denominators(sp.tan(x) - 1/sp.cos(x)**3), _unlike_denominators(x/2 + 1/m)
    (True, False)
    """
    return any(isinstance(node, sp.Add)
               and len({sp.denom(term) for term in node.args}) > 1
               and any(sp.denom(term).has(sp.sin, sp.cos) for term in node.args)
               for node in sp.preorder_traversal(expr))


def tidy(expr) -> sp.Expr:
    """A simplified form of ``expr``: the shortest of a few standard forms (expanded and
    trig-simplified, with common factors pulled out, or ``simplify``'s), its sums' signs
    and numbers in textbook form where that is no longer (:func:`_signs_and_numbers`).

    Examples
    --------
    >>> M, m, c, e, v = sp.symbols("M m c e v")
    >>> tidy(4*c/(-4*M - m)), tidy(M*m*v*(-e - 1)/(M + 4*m))
    (-4*c/(4*M + m), -M*m*v*(e + 1)/(M + 4*m))
    >>> tidy(sp.Rational(2943, 100)*m/(4*M + m))
    2943*m/(100*(4*M + m))
    """
    expr = sp.sympify(expr)
    if expr.is_Number:
        return expr
    return _tidied(expr)


@functools.lru_cache(maxsize=4096)
def _tidied(expr) -> sp.Expr:
    """:func:`tidy` of a sympy expression, once per process for equal expressions (a
    matrix's equal entries, a find that ``derive`` and ``latex`` both print)."""
    frozen, back = freeze(expr)
    shorter = reduced(frozen)
    if shorter is not None and _cost(shorter) < _cost(frozen):
        frozen = shorter          # sin^2 + cos^2 = 1 and sqrt(B)^2 = B spent first: fast
    best = min(_candidates(frozen, back), key=_cost)
    return min(_signs_and_numbers(best), key=_final_cost).xreplace(back)


def single_angle_forms(exprs) -> tuple:
    """One convention for the angles of a group of results read together (the values one
    solve gives): where one holds a sine or cosine of an angle at the angle itself, each
    other that holds that angle only at its multiples (``sin(2*alpha)``) is written at the
    angle too, in its shortest such form (a block on a wedge: its acceleration printed in
    ``sin(2*alpha)`` and ``cos(2*alpha)`` between two values in ``sin(alpha)`` and
    ``cos(alpha)``).

    Examples
    --------
    >>> a, m, g = sp.symbols("alpha m g", positive=True)
    >>> single_angle_forms([g*sp.cos(a), m*sp.sin(2*a)/(m + 1)])
    (g*cos(alpha), 2*m*sin(alpha)*cos(alpha)/(m + 1))
    """
    exprs = tuple(sp.sympify(e) for e in exprs)
    single = {f.args[0] for e in exprs for f in e.atoms(sp.sin, sp.cos)
              if f.args[0].as_coeff_Mul()[0] == 1}
    return tuple(_at_single_angles(e, single) for e in exprs)


def _angle_multiples(expr, angles) -> dict:
    """``{sin(n*a): its expansion}`` (and cosines) for the angles ``a`` of ``angles`` that
    ``expr`` holds at an integer multiple ``n > 1``."""
    rule = {}
    for function in expr.atoms(sp.sin, sp.cos):
        multiple, angle = function.args[0].as_coeff_Mul()
        if multiple.is_Integer and multiple > 1 and angle in angles:
            rule[function] = sp.expand_trig(function)
    return rule


def _at_single_angles(expr, angles):
    """``expr`` written at the angles ``angles`` themselves where it holds their
    multiples: the shortest of :func:`tidy`'s forms of it so written, and of it
    factored, that holds none."""
    rule = _angle_multiples(expr, angles)
    if not rule:
        return expr
    frozen, back = freeze(expr.xreplace(rule))
    # factored too: simplify's forms go back to the multiples (the rule's inverse)
    forms = [f.xreplace(back) for f in (*_candidates(frozen, back), frozen,
                                        sp.factor(sp.expand(frozen)))]
    forms = [form for best in forms for form in (*_signs_and_numbers(best), best)
             if not _angle_multiples(form, angles)]
    return min(forms, key=_final_cost) if forms else expr


def _cost(expr) -> int:
    """How long ``expr`` reads: its operations (``count_ops``) and one more for each
    fraction inside a denominator, so that ``3 g (M + m)/(l (4 M + m))`` is shorter than
    ``g/(l (4/3 - m/(M + m)))``, which has one operation less.

    Examples
    --------
    >>> g, l, m, M = sp.symbols("g l m M")
    >>> _cost(g/(l*(sp.Rational(4, 3) - m/(M + m)))), _cost(3*g*(M + m)/(l*(4*M + m)))
    (8, 7)
    """
    nested = sum(1 for power in expr.atoms(sp.Pow)
                 if power.exp.is_Integer and power.exp < 0
                 for inner in sp.preorder_traversal(power.base)
                 if isinstance(inner, sp.Pow) and inner.exp.is_Integer and inner.exp < 0
                 or isinstance(inner, sp.Rational) and not inner.is_Integer)
    return sp.count_ops(expr) + nested


def _signs_and_numbers(expr):
    """``expr`` (first with each angle at one multiple, :func:`_single_angles`) with each
    sum that a product holds to a power other than 1 in textbook form, each pair of sums
    ``(x - a)(x + a)`` joined (:func:`_squares_joined`) and each decimal multiplying a
    square root taken under it (:func:`_decimal_into_root`), then ``expr`` itself (the
    first of equally short forms is taken)."""
    for form in (*_single_angles(expr), _definite(_one_function(expr)), expr):
        yield form.replace(lambda e: isinstance(e, sp.Mul), _squares_joined) \
            .replace(lambda e: isinstance(e, sp.Mul), _normal_factors) \
            .replace(lambda e: isinstance(e, sp.Mul), _decimal_into_root) \
            .replace(_is_root_of_product, roots_of_squares)
    yield expr


def _multiples(expr) -> dict:
    """``{sin(n*x): its expansion in sin(x) and cos(x)}`` (and cosines) for each angle
    ``x`` whose sine or cosine ``expr`` holds at the multiple 1 and at others."""
    functions = expr.atoms(sp.sin, sp.cos)
    angles: dict = {}
    for function in functions:
        multiple, angle = function.args[0].as_coeff_Mul()
        if multiple.is_Integer and multiple > 0:
            angles.setdefault(angle, set()).add(int(multiple))
    mixed = {angle for angle, multiples in angles.items() if 1 in multiples
             and len(multiples) > 1}
    return {f: sp.expand_trig(f) for f in functions
            if f.args[0].as_coeff_Mul()[1] in mixed and f.args[0].as_coeff_Mul()[0] != 1}


def _single_angles(expr) -> tuple:
    """``expr`` written with each angle at the multiple 1, expanded and as it is, where it
    holds an angle at several (:func:`_multiples`), its common factors out, each square of
    one function written in the other where the expression holds that one
    (:func:`_one_function`); else ``()``. A ladder's wall force printed ``m*(3*sin(2*theta) - 4*sin(theta)*cos(th0))``:
    ``2*m*(3*cos(theta) - 2*cos(th0))*sin(theta)``.

    Examples
    --------
    >>> x, c = sp.symbols("x c")
    >>> _single_angles(3*sp.sin(2*x) - 4*c*sp.sin(x))[0], _single_angles(sp.sin(2*x))
    (2*(-2*c + 3*cos(x))*sin(x), ())
    """
    rule = _multiples(expr)
    if not rule:
        return ()
    written = expr.xreplace(rule)
    return tuple(_definite(_one_function(sp.factor_terms(e)))
                 for e in (sp.expand(written), written))


def _squared_other(expr) -> dict:
    """``{sin(x)**2: 1 - cos(x)**2}`` for each angle ``x`` of ``expr`` whose sine is
    held to even powers only and whose cosine to an odd power somewhere (and the other way
    round): what writes the angle's function one way."""
    powers: dict = {}

    def visit(node):
        if isinstance(node, (sp.sin, sp.cos)):
            powers.setdefault(node, set()).add(1)
        elif node.is_Pow and isinstance(node.base, (sp.sin, sp.cos)) and node.exp.is_Integer:
            powers.setdefault(node.base, set()).add(int(node.exp) % 2)
        else:
            for arg in node.args:
                visit(arg)
    visit(expr)
    rule = {}
    for function, parities in powers.items():
        other = (sp.cos if isinstance(function, sp.sin) else sp.sin)(function.args[0])
        if parities == {0} and 1 in powers.get(other, ()):
            rule[function**2] = 1 - other**2
    return rule


def _one_function(expr):
    """``expr`` with each sum holding ``sin(x)^2`` where ``cos(x)`` is also in ``expr``
    written in cosines (and the other way round), each sum expanded: ``3 v (e + 1)
    cos(a)/(l (3 sin(a)^2 - 4))`` is ``-3 v (e + 1) cos(a)/(l (3 cos(a)^2 + 1))``.

    Examples
    --------
    >>> a, v = sp.symbols("a v")
    >>> _one_function(v*sp.cos(a)/(3*sp.sin(a)**2 - 4))
    v*cos(a)/(-3*cos(a)**2 - 1)
    """
    rule = _squared_other(expr)
    if not rule:
        return expr
    return expr.replace(lambda e: isinstance(e, sp.Add) and e.has(*rule),
                        lambda e: sp.expand(e.subs(rule)))


def number_and_term(total) -> tuple | None:
    """``(number, coefficient, rest)`` of ``total``, a sum of two terms, a rational
    ``number`` and ``coefficient*rest`` of the opposite sign (``1 - e^2`` is ``(1, -1,
    e^2)``); else ``None``: the sums that a square of one function written in the other
    (:func:`_turned`) or a sign taken out (:mod:`dynsym.output.signs`) may read better.

    Examples
    --------
    >>> e = sp.Symbol("e")
    >>> number_and_term(1 - e**2), number_and_term(e**2 + 1), number_and_term(e - e**2)
    ((1, -1, e**2), None, None)
    """
    if not isinstance(total, sp.Add) or len(total.args) != 2:
        return None
    number, term = sorted(total.args, key=lambda a: not a.is_Rational)
    coeff, rest = term.as_coeff_Mul()
    if not number.is_Rational or (coeff > 0) == (number > 0):
        return None
    return number, coeff, rest


def _turned(total) -> sp.Expr | None:
    """A number and a number times ``sin(x)^2`` (or ``cos(x)^2``) of opposite signs,
    ``total``, written in the other function where that makes the terms' signs the same
    (:func:`_definite`); else ``None``.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> _turned(3*sp.sin(x)**2 - 4), _turned(1 - 2*sp.sin(x)**2), _turned(sp.sin(x)**2 + 1)
    (-3*cos(x)**2 - 1, None, None)
    """
    parts = number_and_term(total)
    if parts is None:
        return None
    number, coeff, power = parts
    if not (power.is_Pow and power.exp == 2 and isinstance(power.base, (sp.sin, sp.cos))
            and (coeff + number > 0) == (coeff < 0) and coeff + number != 0):
        return None
    other = (sp.cos if isinstance(power.base, sp.sin) else sp.sin)(power.base.args[0])
    return -coeff * other**2 + coeff + number


def _definite(expr):
    """``expr`` with each sum :func:`_turned` writes with terms of one sign so written: a
    rod's ``3 sin(a)^2 - 4`` is ``-3 cos(a)^2 - 1``, ``-(1 + 3 cos(a)^2)`` as the sign is
    taken out, the rod's other results' denominator.

    Examples
    --------
    >>> a, m = sp.symbols("a m")
    >>> _definite(m/(3*sp.sin(a)**2 - 4))
    m/(-3*cos(a)**2 - 1)
    """
    return expr.replace(lambda e: _turned(e) is not None, _turned)


def _final_cost(expr) -> tuple[int, int]:
    """How many functions of an angle's multiple ``expr`` holds next to the angle's
    (:func:`_multiples`: a form with none comes first however long, one convention in the
    expression, ``sin(theta)*cos(theta)`` never next to ``sin(2*theta)``), then
    :func:`_cost`, and one more for each angle written both ways
    (:func:`_squared_other`) and for each sum whose signs one function's square in the
    other would make the same (:func:`_turned`): ``3 sin(a)^2 - 4`` next to ``cos(a)``
    reads longer than ``-(3 cos(a)^2 + 1)``, and so it does alone."""
    return len(_multiples(expr)), _cost(expr) + len(_squared_other(expr)) + sum(
        1 for e in sp.preorder_traversal(expr) if _turned(e) is not None)


def _is_root_of_product(expr) -> bool:
    return expr.is_Pow and isinstance(expr.base, sp.Mul) and expr.exp.is_Rational \
        and not expr.exp.is_Integer


def _decimal_into_root(product: sp.Mul) -> sp.Expr:
    """``product`` with its number, where it prints as a decimal (a decimal constant's
    trace, ``0.1``), taken under the square root of a sum it multiplies, where every
    number there then prints as a decimal or an integer: ``0.1 sqrt(100 W^2 - 1962 a)`` is
    ``sqrt(W^2 - 19.62 a)``. A fraction stays outside (``sqrt(4 k m - c^2)/(2 m)``, not
    ``sqrt(k m - 0.25 c^2)/m``)."""
    number, rest = product.as_coeff_Mul()
    if not number.is_Rational or terminating_decimal(abs(number)) is None:
        return product
    for factor in sp.Mul.make_args(rest):
        base, exp = factor.as_base_exp()
        if isinstance(base, sp.Add) and exp in (sp.S.Half, -sp.S.Half):
            inside = sp.expand(base * abs(number) ** (1 / exp))
            numbers = [t.as_coeff_Mul()[0] for t in sp.Add.make_args(inside)]
            if all(n.is_Integer or n.is_Rational and terminating_decimal(abs(n))
                   for n in numbers):
                return sp.sign(number) * rest.xreplace({factor: inside ** exp})
            break
    return product


def _squares_joined(product: sp.Mul) -> sp.Expr:
    """``product`` with each pair of its factors ``x - a`` and ``x + a`` (sums of two
    terms, to the power 1) as one, ``x^2 - a^2``: a collision's energy ``(e - 1)(e + 1)`` is
    ``e^2 - 1``, the form a textbook's ``1 - e^2`` is signed from
    (:mod:`dynsym.output.signs`).

    Examples
    --------
    >>> e, m, u = sp.symbols("e m u")
    >>> _squares_joined(m*(e - 1)*(e + 1)*(u - 1)), _squares_joined(m*(e - 1)*(u + 1))
    (m*(e**2 - 1)*(u - 1), m*(e - 1)*(u + 1))
    """
    pairs = [f for f in product.args if isinstance(f, sp.Add) and len(f.args) == 2]
    for first in pairs:
        for second in pairs:
            if first is not second and not isinstance(first + second, sp.Add) \
                    and not isinstance(first - second, sp.Add):
                rest = list(product.args)
                rest.remove(first)
                rest.remove(second)
                return _squares_joined(sp.Mul(*rest, sp.expand(first * second)))
    return product


def _normal_factors(product: sp.Mul) -> sp.Expr:
    """``product`` with the common number and the sign of each sum it holds to an integer
    power other than 1 (a denominator, a square) taken out: ``4 c/(-4 M - m)`` is
    ``-4 c/(4 M + m)``, ``1/(400 M + 100 m)`` is ``1/(100 (4 M + m))``. A sum to the power
    1 gives out only a fraction common to its terms, over the product's denominator
    (``(-3 c/2 - sqrt(R)/2)/(l^2 m)`` is ``(-3 c - sqrt(R))/(2 l^2 m)``: sympy distributes
    a number over a sum it multiplies alone; a factor ``(-e - 1)`` comes out of
    ``tidy``'s factored candidate instead)."""
    factors = []
    for factor in product.args:
        base, exp = factor.as_base_exp()
        if isinstance(base, sp.Add) and exp.is_Integer and exp != 1:
            content, primitive = base.as_content_primitive()
            if primitive.could_extract_minus_sign():
                content, primitive = -content, -primitive
            factor = content ** exp * primitive ** exp
        elif isinstance(base, sp.Add) and exp == 1:
            numbers = [term.as_coeff_Mul() for term in base.args]
            if all(n.is_Rational for n, _ in numbers) and \
                    any(not n.is_Integer for n, _ in numbers):
                content = sp.Rational(functools.reduce(math.gcd, (n.p for n, _ in numbers)),
                                      math.lcm(*(n.q for n, _ in numbers)))
                factor = sp.Mul(content, sp.Add(*(n / content * rest for n, rest in numbers)),
                                evaluate=False)
        factors.append(factor)
    return sp.Mul(*factors)


def positive_sample(expr) -> dict:
    """A positive number for each symbol of ``expr`` (1, 1.1, 1.2, ... by name): the
    point at which symbolic roots and moments are put in order.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> positive_sample(b - a)
    {a: 1.0, b: 1.1}
    """
    return {s: 1 + 0.1 * i for i, s in enumerate(sorted(expr.free_symbols, key=str))}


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
        if not _vanishes_at(frozen, point):
            return False
    return True


def _vanishes_at(expr, point: dict) -> bool:
    """True when ``expr`` is 0 (to 1e-9) at ``point`` (symbols to Floats).

    Evaluated in double precision first, term by term: a value under 1e-12 of the sum of
    its terms' sizes is 0, one over 1e-6 of it is not (roundings are ~1e-16 of it). Only
    what lies between, or what does not evaluate to a number that way, goes to ``evalf``,
    which raises its working precision to resolve an exact zero: 0.7 s for a solve's
    255-operation residual that the first test settles in 3 ms."""
    try:
        terms = [complex(term.xreplace(point)) for term in sp.Add.make_args(expr)]
    except (TypeError, ValueError):
        terms = None
    if terms is not None and all(map(cmath.isfinite, terms)):
        value, scale = abs(sum(terms)), max(1.0, sum(map(abs, terms)))
        if value < 1e-12 * scale or value > 1e-6 * scale:
            return value < 1e-12 * scale
    return abs(complex(expr.evalf(subs=point))) < 1e-9
