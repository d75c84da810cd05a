"""Roots of perfect squares out, sums collected by their roots: equal at random signed
points (absolute values where the sums change sign), and shorter."""

import random

import sympy as sp

from dynsym.expr.simplify import tidy
from dynsym.expr.square_roots import collected_by_roots, squares_out


def _equal(a, b, symbols, positive=(), samples=12) -> bool:
    rng = random.Random(7)
    for _ in range(samples):
        point = {s: rng.uniform(0.1, 3) if s in positive else rng.uniform(-3, 3)
                 for s in symbols}
        x, y = complex(a.xreplace(point).evalf()), complex(b.xreplace(point).evalf())
        if abs(x - y) > 1e-9 * max(1, abs(y)):
            return False
    return True


def test_a_square_factor_leaves_the_root_as_an_absolute_value():
    """sqrt(4 R^2 - 4 R l + l^2) is |2 R - l|, negative inside for l > 2 R; a factor
    under a root that is no square stays under it; a 3/2 power of a square is a cube."""
    R, l = sp.symbols("R l", positive=True)
    x, y = sp.symbols("x y", real=True)
    cases = [(sp.sqrt(4*R**2 - 4*R*l + l**2), sp.Abs(2*R - l)),
             (sp.sqrt(4*R**2 + 4*R*l + l**2), 2*R + l),
             (sp.sqrt(x**2*y + 2*x*y + y), sp.sqrt(y)*sp.Abs(x + 1)),
             ((x**2 - 2*x*y + y**2)**sp.Rational(-3, 2), sp.Abs(x - y)/(x - y)**4)]
    for before, after in cases:
        assert squares_out(before) == after
        assert _equal(before, after, before.free_symbols, positive={R, l})
    assert squares_out(sp.sqrt(x**2 + y**2)) == sp.sqrt(x**2 + y**2)
    assert squares_out(sp.sqrt(x**2 + 2*x + 1 + y)) == sp.sqrt(x**2 + 2*x + 1 + y)


def test_a_root_of_a_square_of_an_unknown_sign_keeps_its_absolute_value():
    """(x - y)^2 under a root with x, y of no declared sign is |x - y|, not x - y: at
    x < y the two differ."""
    x, y = sp.symbols("x y", real=True)
    out = squares_out(sp.sqrt(x**2 - 2*x*y + y**2) * y)
    assert out.has(sp.Abs)
    assert _equal(out, sp.sqrt(x**2 - 2*x*y + y**2) * y, {x, y})


def test_sums_collected_by_their_absolute_values_and_factored():
    R, l = sp.symbols("R l", positive=True)
    a = sp.Abs(2*R - l)
    mixed = 4*R**2*(2*R + l) - 4*R**2*a + 4*R*l*a + l**2*(2*R + l) - l**2*a + 4*R*l*(2*R + l)
    collected = collected_by_roots(mixed)
    assert collected == (2*R + l)**3 - (2*R - l)**2*a
    assert _equal(collected, mixed, {R, l}, positive={R, l})


def test_the_dumbbell_satellites_frequency_reads_short_and_equal():
    """trial9b's radial libration frequency printed 580 characters of expanded radicands:
    the stiffness term's roots of perfect squares, sqrt(4 R^2 -+ 4 R l + l^2)^3, out."""
    R, l, mu = sp.symbols("R l mu", positive=True)
    stiffness = 8*R*mu*(32*R**3*l - 16*R**4 + 8*R**3*sp.Abs(2*R - l) - 24*R**2*l**2
                        + 12*R**2*l*sp.Abs(2*R - l) + 8*R*l**3 + 6*R*l**2*sp.Abs(2*R - l)
                        - l**4 + l**3*sp.Abs(2*R - l)) / (
        l*(128*R**7 - 64*R**6*l - 96*R**5*l**2 + 48*R**4*l**3 + 24*R**3*l**4
           - 12*R**2*l**5 - 2*R*l**6 + l**7))
    frequency = sp.sqrt(stiffness)
    short = tidy(frequency)
    assert len(str(short)) < len(str(frequency)) / 2
    assert _equal(short, frequency, {R, l, mu}, positive={R, l, mu})
