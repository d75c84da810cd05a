"""Products of sines and cosines of integer combinations of angles, exactly."""

import math
import random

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
