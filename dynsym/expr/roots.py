"""The roots of a polynomial whose closed form is too large to read: kept as the
polynomial and the root's number, exact and machine-readable, for the printers to show
the polynomial once (``det(s I - A) = 0``) instead of pages of radicals.

Examples
--------
>>> import sympy as sp
>>> s, k = sp.symbols("s k", positive=True)
>>> roots = polynomial_roots(s**2 + k, s)
>>> roots
[PolynomialRoot(k + s**2, s, 0), PolynomialRoot(k + s**2, s, 1)]
>>> shared_polynomial(roots)
(k + s**2, s)
>>> [round(complex(r.subs(k, 4).evalf()).imag, 9) for r in roots]
[-2.0, 2.0]
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from mpmath import libmp as mlib


class PolynomialRoot(sp.Function):
    """``PolynomialRoot(p, s, i)``: root ``i`` (0-based, in the order of numpy's
    ``roots`` sorted by real then imaginary part) of the polynomial ``p`` in ``s``.
    Never expanded into radicals; numeric where ``p``'s coefficients are (``evalf``)."""

    nargs = 3

    @property
    def free_symbols(self) -> set:
        """The polynomial's symbols but its variable, which the root binds."""
        polynomial, variable, _ = self.args
        return polynomial.free_symbols - {variable}

    def _eval_subs(self, old, new):
        if old == self.args[1]:
            return self                                 # the bound variable stays
        return None

    def _eval_evalf(self, prec):
        polynomial, variable, index = self.args
        try:
            coefficients = [complex(c) for c in sp.Poly(polynomial, variable).all_coeffs()]
        except TypeError:
            return None                                 # symbols left: stays as it is
        found = np.roots(coefficients)
        zero = 1e-10 * max(np.abs(found).max(initial=0.0), 1e-300)     # a rounding's part
        found = sorted((complex(z.real, z.imag if abs(z.imag) >= zero else 0.0) for z in found),
                       key=lambda z: (round(z.real, 12), z.imag))
        value, digits = found[int(index)], mlib.prec_to_dps(prec)
        real = sp.Float(value.real, digits)
        return real + sp.I * sp.Float(value.imag, digits) if value.imag else real


def polynomial_roots(polynomial, variable) -> list:
    """One :class:`PolynomialRoot` per root of ``polynomial`` in ``variable`` (its
    degree's number)."""
    degree = sp.Poly(polynomial, variable).degree()
    return [PolynomialRoot(polynomial, variable, i) for i in range(degree)]


def shared_polynomial(values) -> tuple | None:
    """``(p, s)`` where every one of ``values`` is a :class:`PolynomialRoot` of the same
    polynomial (an eigenvalues find without a readable closed form), else ``None``."""
    values = list(values)
    if not values or not all(isinstance(v, PolynomialRoot) for v in values):
        return None
    first = values[0].args[:2]
    return first if all(v.args[:2] == first for v in values) else None
