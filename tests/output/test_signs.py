"""Signs of the sums in products (dynsym.output.signs): as a textbook writes them, the
value unchanged."""

from __future__ import annotations

import random

import pytest
import sympy as sp

import dynsym
from dynsym.output.printing import text
from dynsym.output.signs import textbook_signs

R, r, m, g, M, a, l, u, q, X, Y, Z, b, e = sp.symbols("R r m g M a l u q X Y Z b e")


@pytest.mark.parametrize("expr, expected", [
    (m * (r - R)**2, "m*(R - r)^2"),                              # an even power: always
    (g * m * (r - R) * sp.sin(q), "-g*m*(R - r)*sin(q)"),           # a difference
    (m * r * (r - R) / 2, "-m*r*(R - r)/2"),
    (-(l * u**2 - a) * sp.cos(q), "(a - l*u^2)*cos(q)"),           # the minus goes
    ((a - l * u**2) * sp.sin(q), "(a - l*u^2)*sin(q)"),            # led by a plus: stays
    (M * (-34 * X**2 - 41 * Y**2 + 75 * Z**2) / 2500,              # would add a minus:
     "M*(75*Z^2 - 34*X^2 - 41*Y^2)/2500"),                         # its plus printed first
    (m * (-r * u + 2 * R * q + 3 * sp.sin(q)) / 2, "m*(2*R*q - r*u + 3*sin(q))/2"),
    ((u - a) * (l - a) * q, "q*(a - l)*(a - u)"),                  # two minuses cancel
    (sp.sqrt(2) * (18 * sp.sqrt(15) - 67), "sqrt(2)*(18*sqrt(15) - 67)"),  # a number
    (sp.sqrt(r - R) * m, "m*sqrt(r - R)"),      # under a root: not negated, reordered
    (2 * (r - R), "2*r - 2*R"),                                    # sympy distributes
    ((-b - 32) * sp.cos(q), "-(b + 32)*cos(q)"),                   # all negative: always
    (-(b + 32) / (-u - 2), "(b + 32)/(u + 2)"),
    (1 / (-u - 2), "-1/(u + 2)"),
    ((-u - sp.sqrt(a)) / m, "(-sqrt(a) - u)/m"),                   # the quadratic formula
    (m * (e**2 - 1), "m*(e^2 - 1)"),                   # turned round in finds only
])
def test_sums_are_signed_as_a_textbook_writes_them(expr, expected):
    assert text(textbook_signs(expr)) == expected


@pytest.mark.parametrize("expr, expected", [
    (-(26 - 16 * b) * sp.sin(q), "(16*b - 26)*sin(q)"),    # the coriolis disc's
    (-m * (R - r) * sp.sin(q), "-m*(R - r)*sin(q)"),        # turned round, led by a minus
    (m * u**2 * (e**2 - 1) / (m + M), "-m*u^2*(1 - e^2)/(M + m)"),    # a collision's
    (-m * u**2 * (1 - e**2) / (m + M), "-m*u^2*(1 - e^2)/(M + m)"),   # energy lost
    (m * (e**2 - 1) / (1 - 3 * u**2), "-m*(1 - e^2)/(1 - 3*u^2)"),
    (-u / (q**2 * l - 1), "u/(1 - l*q^2)"),                 # into a denominator
    (-u * (26 - 16 * b) / (q**2 * l - 1), "u*(16*b - 26)/(l*q^2 - 1)"),   # a numerator's
    (-u * (a - b) / (q**2 * l - 1), "u*(a - b)/(1 - l*q^2)"),    # first, unless led by -
])
def test_the_results_of_finds_take_a_minus_into_a_difference(expr, expected):
    """``differences`` false: a negative product's minus goes into a difference turned
    round, never into a number less a square (``1 - e^2``), which a square less a number
    becomes."""
    assert text(textbook_signs(expr, differences=False)) == expected


def _random_products(count: int, seed: int = 7):
    rng = random.Random(seed)
    atoms = [R, r, m, g, a, l, u, e**2, sp.sin(q), sp.cos(q), sp.Integer(3), sp.Rational(1, 2)]
    for _ in range(count):
        sums = [sp.Add(*(rng.choice((-1, 1, 2)) * rng.choice(atoms)
                         for _ in range(rng.randint(2, 4)))) for _ in range(rng.randint(1, 3))]
        powers = [s ** rng.choice((1, 1, 2, 3, -1, -2)) for s in sums]
        expr = rng.choice((1, -1, -3)) * rng.choice(atoms) * sp.Mul(*powers) \
            + rng.choice((0, u, -l * sp.Mul(*powers[:1])))
        if not expr.has(sp.zoo, sp.nan):               # (a sum that cancelled)
            yield expr


def test_the_value_is_unchanged():
    """At random points, coordinates and constants of either sign."""
    rng = random.Random(3)
    for expr in _random_products(80):
        for signed in (textbook_signs(expr), textbook_signs(expr, differences=False)):
            for _ in range(2):
                point = {s: rng.choice((-1, 1)) * rng.uniform(0.3, 2)
                         for s in expr.free_symbols}
                assert complex(signed.subs(point)) == pytest.approx(complex(expr.subs(point)))


def test_a_disc_rolling_inside_a_cylinder_prints_as_a_textbook(tmp_path):
    """The trial's disc printed m*(-R + r)^2 and g*m*(-R + r); its derivation's inertia
    term m*(-R + r)*(R - r) and (-R^2 + 2*R*r - r^2): now (R - r)^2 throughout."""
    from dynsym.output.formats import FORMATS
    path = "tests/acceptance/trial/disc_in_cylinder.dyn"
    results = dynsym.derive(dynsym.load(path), explain=True)
    printed = FORMATS["text"](results)
    assert "eom_1 (theta): (m*(R - r)^2)*theta'' - (m*r*(R - r)/2)*phi'' = " \
           "-g*m*(R - r)*sin(theta)" in printed
    assert "inertia of body disc  -m*(R - r)^2*theta''" in printed
    assert "R^2" not in printed and "-R + r" not in printed


def test_entries_signed_with_one_memo_are_signed_as_alone():
    """The entries of a matrix signed with one memo of the subtrees (``done``) and one
    order are the entries each signed alone, tree for tree: random signed products of
    shared sums, repeated (a symmetric matrix)."""
    rng = random.Random(7)
    a, b, c, q = sp.symbols("a b c q")
    sums = [a - b, b - a, c - a * b, -a - c, sp.cos(q) - a]
    entries = [rng.choice((-2, -1, 1, 3)) * rng.choice(sums) * rng.choice(sums)
               * rng.choice((1, q, sp.sin(q))) for _ in range(40)]
    entries += entries[:10]
    done: dict = {}
    shared = [textbook_signs(e, done=done) for e in entries]
    assert [sp.srepr(e) for e in shared] == [sp.srepr(textbook_signs(e)) for e in entries]
    assert len(done) > len(set(entries))


def test_the_values_of_one_solve_share_their_denominators_way_round():
    """A block on a wedge: its acceleration printed over the normal force's denominator
    negated; the second value is turned to the first's, its sign in front, equal."""
    from dynsym.output.signs import shared_denominators
    D = M - m * sp.cos(q)**2 + m
    normal, accel = shared_denominators([g * M * m * sp.cos(q) / D,
                                         g * (M + m) * (u * sp.cos(q) - sp.sin(q)) / (-D)])
    assert text(normal) == "M*g*m*cos(q)/(M - m*cos(q)^2 + m)"
    assert text(accel) == "-g*(M + m)*(u*cos(q) - sin(q))/(M - m*cos(q)^2 + m)"
    assert sp.simplify(accel - g * (M + m) * (u * sp.cos(q) - sp.sin(q)) / (-D)) == 0
    # unlike denominators, and numbers over numbers, stay
    assert shared_denominators([g / (a + b), u / (a - b), sp.Rational(1, 3)]) == (
        g / (a + b), u / (a - b), sp.Rational(1, 3))
