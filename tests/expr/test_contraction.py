"""The addition formulas read backwards (dynsym.expr.contraction): each contracted form is
equal to its terms at random signed angles, and it is shorter."""

import random

import pytest
import symengine as se

from dynsym.expr.contraction import contracted

X, Y, Z, C = se.symbols("x y z c")
S, K = se.sin, se.cos


def _sorted(*pairs):
    return tuple(sorted(pairs, key=str))


def _value(expr, point):
    return float(expr.subs(point))


def _sum(items):
    return se.Add(*[c * se.Mul(*[kind(arg) for kind, arg in trig]) for c, trig in items])


def _form(form):
    return se.Add(*[c * m for m, c in form.items()])


@pytest.mark.parametrize("first, second, sign", [
    ((K, K), (S, S), 1), ((K, K), (S, S), -1),       # cos(x - y), cos(x + y)
    ((S, K), (K, S), 1), ((S, K), (K, S), -1),       # sin(x + y), sin(x - y)
    ((K, S), (S, K), -1),
])
def test_two_terms_of_each_kind_and_sign_make_one(first, second, sign):
    rest = (K, Z)
    items = [(2 * C, _sorted((first[0], X), (first[1], Y), rest)),
             (2 * C * sign, _sorted((second[0], X), (second[1], Y), rest))]
    form = contracted(items)
    assert len(form) == 1
    (monomial, coefficient), = form.items()
    assert not monomial.has(S(X)) and not monomial.has(K(X))
    rng = random.Random(7)
    for _ in range(5):
        point = {s: rng.uniform(-3, 3) for s in (X, Y, Z, C)}
        assert _value(_form(form), point) == pytest.approx(_value(_sum(items), point))


def test_a_harmonic_made_pairs_again():
    """cos x cos y cos z - sin x sin y cos z - (sin x cos y + cos x sin y) sin z
    = cos(x + y + z): the second pass pairs cos(x + y) cos z with sin(x + y) sin z."""
    items = [(1, _sorted((K, X), (K, Y), (K, Z))), (-1, _sorted((S, X), (S, Y), (K, Z))),
             (-1, _sorted((S, X), (K, Y), (S, Z))), (-1, _sorted((K, X), (S, Y), (S, Z)))]
    form = contracted(items)
    assert _form(form) == K(X + Y + Z)


def test_unequal_coefficients_and_equal_angles_are_left():
    assert contracted([(1, _sorted((K, X), (K, Y))), (2, _sorted((S, X), (S, Y)))]) is None
    assert contracted([(1, ((K, X), (K, X))), (1, ((S, X), (S, X)))]) is None
