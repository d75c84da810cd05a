"""Signs of the sums a product holds, as a textbook writes them: ``m*(R - r)^2`` and
``-g*m*(R - r)*sin(theta)``, not sympy's ``m*(-R + r)^2`` and ``g*m*(-R + r)*sin(theta)``
(sympy orders ``R`` before ``r`` and keeps each term's sign).

The measure is the printed form's: a sum is *led by a minus* when its first term in printed
order (sympy's, :class:`~dynsym.output.printing.TermOrder`) is negative. A sum led by a
minus is negated (its sign taken into the product) where that reads better and the value
stays the same:

- a sum held to an even power, always (``(-R + r)^2`` is ``(R - r)^2``);
- a difference of constants held to an odd power, always: ``g*m*(-R + r)`` is
  ``-g*m*(R - r)``;
- another sum held to an odd power with at least as many negative terms as positive
  ones, where negating it does not add a minus sign to the whole product (the product is
  negative already, or another of its sums is negated too): ``M*(-34*X^2 - 41*Y^2 +
  75*Z^2)/2500`` stays, ``-(-a + l*alpha'^2)*cos(alpha)`` is ``(a - l*alpha'^2)*cos(alpha)``.

A sum whose terms are all negative is negated always: ``(-b - 32)*cos(beta)`` is
``-(b + 32)*cos(beta)``; unless it holds a root, the quadratic formula's ``(-3*c -
sqrt(D))/(2*m)``, which reads next to its ``(-3*c + sqrt(D))/(2*m)``.

In the results of finds (``differences`` false), a negative product's minus also goes into
a difference of two terms that it multiplies, where the difference turned round is not led
by a minus either (``-(26 - 16*b)*sin(beta)`` is ``(16*b - 26)*sin(beta)``; ``-(R -
r)`` stays), or else into a denominator that is not led by a minus, with at least as many
negative terms as positive ones (no minus sign more, one less; the printers put a
denominator's positive term first): ``-cos(beta)/(sin(beta)^2*cos(q)^2 - 1)`` is
``cos(beta)/(1 - sin(beta)^2*cos(q)^2)``. A number less a square reads as the positive
quantity it mostly is, the minus outside (a collision's ``-(1 - e^2)``, never ``(e^2 -
1)``): it is not turned round, and a square less a number is, whatever the product's sign.

A sum of numbers alone (``-67 + 18*sqrt(15)``, a positive number) and a sum under a root
are left as they are (the printers put a root's first positive term first), and so is a
number times a single sum, which sympy would distribute.

Examples
--------
>>> import sympy as sp
>>> m, g, R, r, x = sp.symbols("m g R r x")
>>> textbook_signs(m*(r - R)**2), textbook_signs(g*m*(r - R)*sp.sin(x))
(m*(R - r)**2, -g*m*(R - r)*sin(x))
"""

from __future__ import annotations

import sympy as sp
from sympy.functions.elementary.trigonometric import TrigonometricFunction
from sympy.printing.str import StrPrinter

from ..expr.simplify import number_and_term
from .printing import TermOrder


class SignOrder(TermOrder, StrPrinter):
    """The printers' order of a sum's terms (one for many expressions: it remembers
    nothing)."""


def _led_by_minus(total: sp.Add, order: SignOrder) -> bool:
    return order._as_ordered_terms(total)[0].could_extract_minus_sign()


def _negatives(total: sp.Add) -> tuple[int, int]:
    """How many terms of ``total`` are negative, and how many are not."""
    negative = sum(1 for term in total.args if term.could_extract_minus_sign())
    return negative, len(total.args) - negative


def _candidate(factor, order: SignOrder) -> str | None:
    """What may become of a factor ``sum^n`` (``n`` an integer): ``"even"``,
    ``"difference"``, ``"more"``, ``"negative"`` (all its terms are) or ``"square"`` (a
    square less a number) for a sum led by a minus that may be negated; ``"swap"`` for a
    difference of two terms not led by a minus that may be turned round, ``"trailing"``
    for a denominator not led by a minus; ``None`` for other factors (the cheap tests
    first: a large equation holds many sums of masses)."""
    base, exponent = factor.as_base_exp()
    if not (isinstance(base, sp.Add) and exponent.is_Integer):
        return None
    negative, positive = _negatives(base)
    even = exponent % 2 == 0
    if negative == 0 or base.is_number:
        return None
    if positive == 0 and not even and not any(
            p.exp.is_Rational and not p.exp.is_Integer for p in base.atoms(sp.Pow)):
        return "negative"
    if not even and negative < positive:
        return None
    reading = _reading(base)
    if not even and reading == "square":
        return "square"
    if not _led_by_minus(base, order):
        if even or reading == "number":
            return None
        if exponent > 0 and negative == positive == 1 and not _led_by_minus(-base, order):
            return "swap"
        return "trailing" if exponent < 0 and positive > 0 else None
    if even:
        return "even"
    return "difference" if negative == positive == 1 and _of_constants(base) else "more"


def _reading(total: sp.Add) -> str | None:
    """``"number"`` for a positive number less a square (``1 - e^2``, ``4 - 3*k^2*u^2``),
    ``"square"`` for a square less a positive number (``e^2 - 1``), else ``None``."""
    parts = number_and_term(total)
    if parts is None:
        return None
    number, _, rest = parts
    if rest.is_number or not all(p.as_base_exp()[1].is_Integer and p.as_base_exp()[1] % 2 == 0
                                 for p in sp.Mul.make_args(rest)):
        return None
    return "number" if number > 0 else "square"


def _of_constants(total: sp.Add) -> bool:
    """No rate and no sine or cosine in ``total``: a difference of constants, ``-R + r``
    (or of a prescribed function's square, ``-k + m*omega^2``), which sympy led by a minus
    for the names' order alone; ``-g*cos(q) + l*sin(q)*q'^2`` is a sum of two forces."""
    return not total.has(sp.Derivative, TrigonometricFunction)


def _negated(factor):
    base, exponent = factor.as_base_exp()
    return (-base) ** exponent


def _product(product: sp.Mul, order: SignOrder, differences: bool):
    """``product`` with the sums :func:`_candidate` names negated as the rules say (a
    difference as a longer sum, a square less a number and a difference turned round not
    at all, unless ``differences`` is false)."""
    kinds = [_candidate(f, order) for f in product.args]
    if differences:
        kinds = [None if k in ("square", "swap") else k for k in kinds]
    else:
        kinds = ["more" if k == "difference" else k for k in kinds]
    if not any(k and k not in ("trailing", "swap") for k in kinds) and \
            (differences or not product.could_extract_minus_sign()):
        return product
    negated = [i for i, k in enumerate(kinds) if k in ("even", "difference", "negative",
                                                       "square")]
    more = [i for i, k in enumerate(kinds) if k == "more"]
    flips = sum(1 for i in negated if kinds[i] != "even")
    if product.could_extract_minus_sign() != (flips % 2 == 1):
        negated += more                      # the product is negative: a minus goes
    else:
        negated += more[:len(more) // 2 * 2]    # in pairs, adding none
    flips = sum(1 for i in negated if kinds[i] != "even")
    absorbing = [i for k in ("swap", "trailing") for i, kind in enumerate(kinds) if kind == k]
    if not differences and absorbing and \
            product.could_extract_minus_sign() != (flips % 2 == 1):
        negated.append(absorbing[0])         # still negative: the minus goes into a sum
        flips += 1
    if not negated:
        return product
    factors = [_negated(f) if i in negated else f for i, f in enumerate(product.args)]
    result = sp.Mul((-1) ** flips, *factors)
    return result if isinstance(result, sp.Mul) else product     # (2*(-a + b): distributed)


def textbook_signs(expr, order: SignOrder | None = None, differences: bool = True,
                   done: dict | None = None):
    """``expr`` with each product's sums signed as the module says, inside out; with
    ``differences`` false, a difference too is negated only where that adds no minus to
    its product (the results of finds: ``u*(-e*m2 + m1)/(m1 + m2)`` stays, where
    ``-u*(e*m2 - m1)/(m1 + m2)`` reads worse). ``done`` holds the subtrees signed so far
    (shared by the entries of a matrix, with one ``order`` and ``differences``: a
    symmetric mass matrix signs each entry once).

    Examples
    --------
    >>> a, l, u, q = sp.symbols("a l u q")
    >>> textbook_signs(-(l*u**2 - a)*sp.cos(q) + u)
    u + (a - l*u**2)*cos(q)
    >>> textbook_signs((u - a)*(l - a)*q)
    q*(a - l)*(a - u)
    >>> textbook_signs(q*(u - a), differences=False), textbook_signs(-q*(u - a), differences=False)
    (q*(-a + u), q*(a - u))
    >>> textbook_signs(-u/(q**2*l - 1), differences=False)
    u/(-l*q**2 + 1)
    >>> from dynsym.output.printing import text
    >>> text(_)
    'u/(1 - l*q^2)'
    """
    order = order or SignOrder()
    done = {} if done is None else done      # each subtree once (a derived entry shares many)

    def visit(e):
        if e.is_Atom or not e.args:
            return e
        if e in done:
            return done[e]
        args = tuple(visit(a) for a in e.args)
        signed = e.func(*args) if args != e.args else e
        kind = _candidate(signed, order) if isinstance(signed, sp.Pow) else None
        if kind in ("even", "negative"):
            signed = _negated(signed) if kind == "even" else -_negated(signed)
        elif isinstance(signed, sp.Mul):
            signed = _product(signed, order, differences)
        done[e] = signed
        return signed

    return visit(sp.sympify(expr))


def shared_denominators(exprs) -> tuple:
    """Results read together (the values one solve gives), each signed by
    :func:`textbook_signs` (``differences`` false), with a denominator that is another's
    negated turned round as the first of them has it, its sign in front: a block on a
    wedge's acceleration over ``m*cos(a)^2 - M - m`` read next to its normal force over
    ``M - m*cos(a)^2 + m`` (the one rule for a single value would turn it back, taking the
    product's minus into the denominator).

    Examples
    --------
    >>> M, m, a, g = sp.symbols("M m alpha g", positive=True)
    >>> D = M - m*sp.cos(a)**2 + m
    >>> shared_denominators([g*M/D, g*(1 - sp.sin(a))/(-D)])
    (M*g/(M - m*cos(alpha)**2 + m), -g*(1 - sin(alpha))/(M - m*cos(alpha)**2 + m))
    """
    first, shared = [], []                  # the first denominators, expanded
    for expr in exprs:
        numerator, denominator = sp.fraction(expr)
        if denominator.is_Add and sp.expand(-denominator) in first:
            expr = -numerator / sp.expand(-denominator)
        elif denominator.is_Add:
            first.append(sp.expand(denominator))
        shared.append(expr)
    return tuple(shared)
