"""The caches one simplification run shares (dynsym.expr.fourier.Fourier)."""

import random

import symengine as se

from dynsym.expr.fourier import Fourier


def test_a_combination_is_the_sum_of_its_terms_and_built_once_a_run():
    """``combination`` is ``sum(sign * n / scale * c)`` expanded, on random integers and
    constants (sums among them, zeros left out); asked again for equal integers, a run
    gives the sum it built (no second expansion), a new run builds its own."""
    m, l, k = se.symbols("m l k")
    constants = [m, l, m * l, l * (m + k), k**2]
    rng = random.Random(11)
    fourier = Fourier()
    for _ in range(200):
        by_constant = {c: rng.randint(-3, 3) for c in rng.sample(constants, rng.randint(1, 3))}
        sign, scale = rng.choice((-1, 1)), rng.choice((1, 2, 8))
        total = fourier.combination(by_constant, sign, scale)
        assert total == se.expand(sum((sign * se.Rational(n, scale) * c
                                       for c, n in by_constant.items()), se.Integer(0)))
        assert fourier.combination(dict(by_constant), sign, scale) is total
    assert Fourier().combination({m: 1, l: 2}, 1, 2) is not fourier.combination({m: 1, l: 2}, 1, 2)


def test_a_products_arguments_are_its_angles_texts_sorted_and_read_once_a_run():
    """``arguments`` is the sorted texts of a product's arguments (powers repeated), the
    tuple read once a run for each product."""
    a, b = se.symbols("a b")
    fourier = Fourier()
    trig = ((se.cos, a + b), (se.cos, b), (se.sin, a), (se.sin, a))
    assert fourier.arguments(trig) == ("a", "a", "a + b", "b")
    assert fourier.arguments(tuple(list(trig))) is fourier.arguments(trig)
