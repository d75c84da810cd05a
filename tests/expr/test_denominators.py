"""Exact division in the ring of sines and cosines: a polynomial times cos(x)**k or
sin(x)**k, written out and divided again, gives back k and the same values."""

import math
import random

import pytest

from dynsym.expr import denominators, harmonics


def _value(poly: dict, angles: list) -> float:
    return sum(c * math.prod(math.cos(angles[i]) ** a * math.sin(angles[i]) ** b
                             for i, a, b in monomial)
               for monomial, c in poly.items())


def _random_poly(rng) -> dict:
    poly: dict = {}
    for _ in range(rng.randint(1, 5)):
        factors = [(rng.choice(("sin", "cos")), ((rng.randint(0, 1), rng.choice((1, 2, -1))),))
                   for _ in range(rng.randint(0, 4))]
        for monomial, n in harmonics.reduced(factors).items():
            poly[monomial] = poly.get(monomial, 0) + rng.randint(-3, 3) * n
    return {m: c for m, c in poly.items() if c}


def _times_power(poly: dict, kind: str, k: int) -> dict:
    """``poly * kind(x_0)**k``."""
    result = {}
    for monomial, c in poly.items():
        a, b = next(((a, b) for i, a, b in monomial if i == 0), (0, 0))
        a, b = (a + k, b) if kind == "cos" else (a, b + k)
        result[tuple(sorted([f for f in monomial if f[0] != 0] + [(0, a, b)]))] = c
    return result


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("kind", ["sin", "cos"])
def test_a_multiple_of_a_power_divides_back(seed, kind):
    rng = random.Random(seed)
    poly = _random_poly(rng)
    k = rng.randint(1, 3)
    times = _times_power(poly, kind, k)
    quotient, found = denominators.divided(times, 0, kind, k + 1)
    assert found >= k
    angles = [rng.uniform(-3, 3), rng.uniform(-3, 3)]
    f = (math.cos if kind == "cos" else math.sin)(angles[0])
    assert _value(quotient, angles) * f ** found == pytest.approx(_value(poly, angles) * f ** k)


def test_no_power_divides_a_polynomial_that_does_not_vanish_with_it():
    one_plus_sin = {(): 1, ((0, 0, 1),): 1}
    assert denominators.divided(one_plus_sin, 0, "cos", 2) == (one_plus_sin, 0)
    assert denominators.divided(one_plus_sin, 0, "sin", 1) == (one_plus_sin, 0)


def test_normal_form_is_equal():
    rng = random.Random(3)
    for _ in range(5):
        poly = _random_poly(rng)
        angles = [rng.uniform(-3, 3), rng.uniform(-3, 3)]
        for kind in ("sin", "cos"):
            assert _value(denominators.normal(poly, 0, kind), angles) == pytest.approx(
                _value(poly, angles), abs=1e-9)
