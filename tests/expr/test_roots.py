"""The roots of a polynomial kept as the polynomial and the root's number."""

from __future__ import annotations

import numpy as np
import sympy as sp

from dynsym.expr.roots import PolynomialRoot, polynomial_roots, shared_polynomial

s, a, b = sp.symbols("s a b")


def test_the_roots_are_numbers_where_the_coefficients_are_and_bind_their_variable():
    p = s**3 + a * s**2 + b
    roots = polynomial_roots(p, s)
    assert len(roots) == 3 and shared_polynomial(roots) == (p, s)
    assert all(r.free_symbols == {a, b} for r in roots)
    assert roots[0].subs(s, 7) == roots[0]                  # bound: a sampler leaves it
    sample = {a: -1.5, b: 0.25}
    found = sorted((complex(r.xreplace(sample).evalf()) for r in roots),
                   key=lambda z: (z.real, z.imag))
    expected = sorted(np.roots([1, -1.5, 0, 0.25]), key=lambda z: (z.real, z.imag))
    assert np.allclose(found, expected, rtol=1e-12)
    assert roots[1].evalf().has(PolynomialRoot)               # symbols left: as it is


def test_only_roots_of_one_polynomial_share_it():
    assert shared_polynomial([]) is None and shared_polynomial([a, b]) is None
    assert shared_polynomial([*polynomial_roots(s**2 + a, s), PolynomialRoot(s**2 + b, s, 0)]) \
        is None
