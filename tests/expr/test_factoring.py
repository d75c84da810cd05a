"""Common factors and the test of a polynomial that factors no further."""

from __future__ import annotations

import random

import pytest
import symengine as se
import sympy as sp

from dynsym.expr.factoring import _no_shorter_factored, polynomial_factored, visibly_irreducible

x, y, z, a, b = sp.symbols("x y z a b")


@pytest.mark.parametrize("expr, expected", [
    (a * x + y**2, True),
    (x * y + x * z, True),                          # x (y + z): a common monomial only
    (sp.sin(a) * x + sp.cos(a) * y, True),
    (x**2 + 2 * x * y + y**2, False),               # (x + y)^2
    (x * y + x + y + 1, False),                     # (x + 1)(y + 1)
    (x**2 - y**2, False),
    (x + 1, True),
    (3 * x, False),                                 # one term: left to factor
    (sp.Integer(5), False),
    ((a - x) * sp.sin(y) + (x - a) * sp.sin(y), False),   # zero expanded: no generators
])
def test_visibly_irreducible(expr, expected):
    assert visibly_irreducible(expr) is expected


def test_what_is_visibly_irreducible_factors_into_one_sum_at_most():
    """At random polynomials: where the test says irreducible, sympy's factor finds a
    number, powers of single names and at most one sum (to the power 1)."""
    rng = random.Random(4)
    names = (x, y, z, a, b)
    flagged = 0
    for _ in range(60):
        terms = [rng.choice((-3, -1, 1, 2)) * sp.Mul(*(rng.choice(names) ** rng.randint(0, 2)
                                                          for _ in range(3)))
                 for _ in range(rng.randint(2, 5))]
        expr = sp.expand(sp.Add(*terms) * rng.choice((1, x, a * b, x + y)))
        if not visibly_irreducible(expr):
            continue
        flagged += 1
        _, factors = sp.factor_list(expr)
        sums = [(f, k) for f, k in factors if len(sp.Add.make_args(f)) > 1]
        assert len(sums) <= 1 and all(k == 1 for _, k in sums), (expr, factors)
    assert flagged > 10


def test_a_sum_said_no_shorter_factored_is_not_shortened_by_factor():
    """At random sums of 3 to 6 monomials with signed fractions (a 3-D chain's inertia
    coefficients, ``-I1 + I3 - 17*l**2*m/4``): where the test says ``factor`` cannot
    shorten the sum, sympy's factor does not; and it says so for most irreducible ones,
    and lets ``factor`` shorten ``(3*x**2 + 3*y + 2*z)/6``."""
    rng = random.Random(8)
    names = se.symbols("x y z a b")
    said = 0
    for _ in range(300):
        terms = [se.Rational(rng.choice((-17, -3, -2, -1, 1, 2, 5)), rng.choice((1, 1, 2, 4, 3)))
                 * se.Mul(*(rng.choice(names) ** rng.randint(0, 2) for _ in range(3)))
                 for _ in range(rng.randint(3, 6))]
        total = se.expand(se.Add(*terms))
        if not (total.is_Add and 3 <= len(total.args)) or not _no_shorter_factored(total):
            continue
        said += 1
        found = se.sympify(sp.factor(sp.sympify(total)))
        assert len(str(found)) >= len(str(total)), (total, found)
    assert said > 50
    x, y, z = names[:3]
    assert not _no_shorter_factored(x**2 / 2 + y / 2 + z / 3)
    assert str(polynomial_factored(x**2 / 2 + y / 2 + z / 3)) == "(1/6)*(3*y + 2*z + 3*x**2)"
