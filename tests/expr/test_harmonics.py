"""Products of sines and cosines of integer combinations of angles, exactly."""

import math
import random
from fractions import Fraction

import pytest

from dynsym.expr import harmonics

KINDS = {"sin": math.sin, "cos": math.cos}


def _angle(vector, x):
    return sum(n * x[i] for i, n in vector)


def _random_factors(rng, count, angles=4):
    factors = []
    for _ in range(count):
        chosen = sorted(rng.sample(range(angles), rng.randint(1, 3)))
        factors.append((rng.choice(("sin", "cos")),
                        tuple((i, rng.choice((-2, -1, 1, 2, 3))) for i in chosen)))
    return factors


def _product_value(factors, x):
    return math.prod(KINDS[k](_angle(v, x)) for k, v in factors)


def _harmonic_value(terms, x):
    return sum(float(c) * KINDS[k](_angle(v, x)) for (k, v), c in terms.items())


def _polynomial_value(terms, x):
    return sum(float(c) * math.prod(math.cos(x[i]) ** p * math.sin(x[i]) ** s
                                    for i, p, s in mono) for mono, c in terms.items())


@pytest.mark.parametrize("seed", range(8))
def test_product_and_reduced_equal_the_product_at_signed_angles(seed):
    rng = random.Random(seed)
    factors = _random_factors(rng, rng.randint(1, 6))
    terms, reduced = harmonics.product(factors), harmonics.reduced(factors)
    for _ in range(5):
        x = [rng.uniform(-4, 4) for _ in range(4)]
        expected = _product_value(factors, x)
        assert _harmonic_value(terms, x) == pytest.approx(expected, abs=1e-9)
        assert _polynomial_value(reduced, x) == pytest.approx(expected, abs=1e-9)


def test_harmonics_are_normal():
    rng = random.Random(3)
    for harmonic in harmonics.product(_random_factors(rng, 5)):
        kind, vector = harmonic
        assert harmonic == harmonics.ONE or vector[0][1] > 0
        assert [i for i, _ in vector] == sorted({i for i, _ in vector})


def test_the_pythagorean_identity_cancels():
    x = ((0, 1),)
    square = harmonics.reduced([("sin", x), ("sin", x)])
    other = harmonics.reduced([("cos", x), ("cos", x)])
    total = {m: square.get(m, 0) + other.get(m, 0) for m in {**square, **other}}
    assert {m: c for m, c in total.items() if c} == {(): 1}


def test_a_factor_without_angle():
    assert harmonics.product([("sin", ())]) == {}
    assert harmonics.product([("cos", ()), ("sin", ((1, 2),))]) == {("sin", ((1, 2),)): 1}


def test_factors_on_separate_angles_multiply():
    a, b = ("sin", ((0, 1),)), ("cos", ((1, 2),))
    together = harmonics.reduced([a, b])
    apart = {tuple(sorted(m1 + m2)): c1 * c2 for m1, c1 in harmonics.reduced([a]).items()
             for m2, c2 in harmonics.reduced([b]).items()}
    assert together == apart


@pytest.mark.parametrize("seed", range(6))
def test_a_reduced_products_harmonics_are_read_from_its_monomials(seed):
    """Summing :func:`harmonics.harmonics_of` over a reduced product's monomials gives the
    product's harmonics exactly (the non-leading monomials adding nothing), also for a
    sum of products in which monomials cancel."""
    rng = random.Random(seed)
    products = [_random_factors(rng, rng.randint(0, 5)) for _ in range(3)]
    polynomial: dict = {}
    expected: dict = {}
    for sign, factors in zip((1, -1, 1), products + products[:1]):
        for monomial, c in harmonics.reduced(factors).items():
            polynomial[monomial] = polynomial.get(monomial, 0) + sign * c
        for harmonic, c in harmonics.product(factors).items():
            expected[harmonic] = expected.get(harmonic, 0) + sign * c
    found: dict = {}
    for monomial, c in polynomial.items():
        terms, scale = harmonics.harmonics_of(monomial)
        for harmonic, n in terms.items():
            found[harmonic] = found.get(harmonic, 0) + c * Fraction(n, scale)
    assert {h: c for h, c in found.items() if c} == {h: c for h, c in expected.items() if c}


def test_a_sine_squared_is_no_leading_monomial():
    assert harmonics.harmonics_of(((0, 1, 2),)) == ({}, 1)
