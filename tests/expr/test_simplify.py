"""The equations-of-motion simplifier: exact harmonics give the same forms as symengine."""

import random

import pytest
import symengine as se

from dynsym.expr import simplify


def _entry(rng, angles, rates, constants, terms=12):
    total = se.Integer(0)
    for _ in range(terms):
        factor = rng.choice(constants) * rng.choice(rates) ** rng.randint(0, 2)
        for _ in range(rng.randint(0, 4)):
            a, b = rng.sample(angles, 2)
            arg = rng.choice((a, a - b, a + 2 * b, -a))
            factor *= rng.choice((se.sin, se.cos))(arg)
        total += rng.choice((1, -2, se.Rational(1, 2))) * factor
    return total


@pytest.mark.parametrize("seed", range(6))
def test_exact_harmonics_give_the_forms_symengine_gives(seed, monkeypatch):
    rng = random.Random(seed)
    angles = list(se.symbols("q1 q2 q3"))
    rates = list(se.symbols("u1 u2"))
    constants = list(se.symbols("m l k"))
    varying = frozenset(angles + rates)
    entries = [_entry(rng, angles, rates, constants) for _ in range(3)]
    fast, _ = simplify.collected_entries(entries, varying)
    monkeypatch.setattr(simplify.Fourier, "exact", lambda self, items: None)
    slow, _ = simplify.collected_entries(entries, varying)
    assert [str(e) for e in fast] == [str(e) for e in slow]
    for entry, result in zip(entries, fast):
        point = {s: rng.uniform(-3, 3) for s in varying | set(constants)}
        assert float(entry.subs(point)) == pytest.approx(float(result.subs(point)), abs=1e-9)


def test_an_argument_that_is_no_integer_combination_takes_symengines_path():
    q, u, c = se.symbols("q u c")
    fourier = simplify.Fourier()
    assert fourier.exact([(u, ((se.sin, q / 2),))]) is None
    assert fourier.exact([(u, ((se.sin, q + c * q),))]) is None
    assert simplify.collected(u * se.sin(q + 1) ** 2 + u * se.cos(q + 1) ** 2, {q, u}) == u


def test_a_group_over_the_harmonic_budget_is_left_as_it_is(monkeypatch):
    """Panda's closed form spent minutes writing products of 9 to 13 sines and cosines as
    sums of harmonics (2**(k-1) each): over HARMONIC_TERMS a group keeps its products."""
    q1, q2, u = se.symbols("q1 q2 u")
    e = u ** 2 * (se.sin(q1) * se.sin(q2) + se.cos(q1) * se.cos(q2))
    assert simplify.collected(e, {q1, q2, u}) == u ** 2 * se.cos(q1 - q2)
    monkeypatch.setattr(simplify, "HARMONIC_TERMS", 3)
    kept = simplify.collected(e, {q1, q2, u})
    assert se.expand(kept - e) == 0 and not kept.has(se.cos(q1 - q2))
