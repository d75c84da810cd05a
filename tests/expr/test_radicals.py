"""The forms of square roots in a group of expressions."""

from __future__ import annotations

import random

import sympy as sp

from dynsym.expr.radicals import imaginary_roots, nonnegative, root_forms, shared_roots

b, W, t, x, y, z, k, L0 = sp.symbols("b W t x y z k L0", real=True)
A, C, l, m = sp.symbols("A C l m", positive=True)
Omega = sp.Symbol("Omega", real=True)


def _signed_points(expr, count=5, seed=2):
    rng = random.Random(seed)
    for _ in range(count):
        yield {s: rng.uniform(0.1, 2) if s.is_positive else rng.uniform(-2, 2)
               for s in expr.free_symbols}


def test_one_radicand_in_two_forms_is_written_in_the_shorter():
    """A moving anchor's spring: its length compact in one factor and expanded (with
    sin^2 + cos^2 = 1) under the fraction bar, in one force (trial6); after, one form,
    the same values at signed points."""
    compact = (b * sp.sin(W * t) - y)**2 + (b * sp.cos(W * t) - x)**2 + z**2
    expanded = b**2 - 2*b*x*sp.cos(W*t) - 2*b*y*sp.sin(W*t) + x**2 + y**2 + z**2
    force = (k * (L0 - sp.sqrt(compact)) * (x - b * sp.cos(W * t)) / sp.sqrt(expanded),
             L0 * k * z / sp.sqrt(expanded) - k * z)
    shown = shared_roots(force)
    assert all(p.base == compact for e in shown for p in e.atoms(sp.Pow)
               if p.exp.q == 2)
    for before, after in zip(force, shown):
        for point in _signed_points(before):
            assert abs(complex((before - after).xreplace(point))) < 1e-12
    assert shared_roots((sp.sqrt(x**2 + 1), sp.sqrt(y**2 + 1))) == \
        (sp.sqrt(x**2 + 1), sp.sqrt(y**2 + 1))


def test_a_root_of_a_never_positive_radicand_is_i_times_a_real_root():
    """A spinning pendulum's eigenvalues printed -sqrt(-39.24*A*l*m - ... - 2*C*Omega*
    sqrt(...) ...): the radicand is -(sqrt(X + C^2 Omega^2) + C Omega)^2, never positive
    for any sign of Omega, so the pair is -+i*sqrt(...) of a positive radicand, equal at
    signed points; a radicand of unknown sign stays."""
    X = sp.Rational(981, 25) * l * m * (A + l**2 * m)
    root = sp.sqrt(sp.expand(X) + C**2 * Omega**2)
    radicand = sp.expand(-X - 2 * C**2 * Omega**2 - 2 * C * Omega * root)
    value = -sp.sqrt(radicand) / (2 * (A + l**2 * m))
    shown = imaginary_roots(value)
    assert shown.has(sp.I) and nonnegative(-radicand)
    assert all(not (p.base.could_extract_minus_sign()) for p in shown.atoms(sp.Pow)
               if p.exp == sp.S.Half)
    for point in _signed_points(value, 8):
        assert abs(complex((value - shown).xreplace(point))) < 1e-9
    unknown = sp.sqrt(C * Omega - A)
    assert imaginary_roots(unknown) == unknown and not nonnegative(C * Omega - A)
    assert root_forms([value, 2])[1] == 2


def test_a_root_of_a_square_under_roots_of_positive_symbols_comes_out():
    """A Jeffcott rotor's frequencies in the rotor's frame, sqrt(Omega^2 -+ 2 Omega
    sqrt(k/m) + k/m), and its eigenvalues +-sqrt(2 Omega sqrt(k) m - Omega^2 m^(3/2) -
    k sqrt(m))/m^(3/4): the radicands are squares once sqrt(k) and sqrt(m) are names, and
    the eigenvalues were printed as real roots of a never positive radicand (trial8)."""
    W, kk, mm = sp.symbols("Omega k m", positive=True)
    slow = sp.sqrt(W**2 - 2 * W * sp.sqrt(kk / mm) + kk / mm)
    fast = sp.sqrt(W**2 + 2 * W * sp.sqrt(kk / mm) + kk / mm)
    mode = -sp.sqrt(2 * W * sp.sqrt(kk) * mm - W**2 * mm**sp.Rational(3, 2)
                    - kk * sp.sqrt(mm)) / mm**sp.Rational(3, 4)
    shown = root_forms([slow, fast, mode])
    assert shown[0] == sp.Abs(W * sp.sqrt(mm) - sp.sqrt(kk)) / sp.sqrt(mm)
    assert shown[1] == (W * sp.sqrt(mm) + sp.sqrt(kk)) / sp.sqrt(mm)
    assert shown[2] == -sp.I * shown[0]
    for before, after in zip((slow, fast, mode), shown):
        for point in _signed_points(before):
            assert abs(complex((before - after).xreplace(point))) < 1e-12
    assert root_forms([sp.sqrt(W + kk)]) == (sp.sqrt(W + kk),)
