"""The forms of square roots in a group of expressions (a find's components or entries):
one form for one root, where simplification leaves a radicand expanded in one place and
compact in another (a spring's length ``sqrt((b*cos(W*t) - x)^2 + ... + z^2)`` over
``sqrt(b^2 - 2*b*x*cos(W*t) + ...)`` in one force, trial6/moving_anchor_spring.dyn; a
reader takes them for two quantities), and the root of a radicand that is never positive
as ``i`` times the root of its negation (a spinning pendulum's eigenvalues
``-sqrt(-39.24*A*l*m - ...)``, trial6/spinning_bob.dyn: the pair ``-+i*sqrt(...)``).

Examples
--------
>>> import sympy as sp
>>> x, y = sp.symbols("x y")
>>> compact, expanded = (x - y)**2 + 1, x**2 - 2*x*y + y**2 + 1
>>> shared_roots([x / sp.sqrt(expanded), sp.sqrt(compact)])
(x/sqrt((x - y)**2 + 1), sqrt((x - y)**2 + 1))
"""

from __future__ import annotations

import sympy as sp

from .simplify import is_zero
from .square_roots import factored, squares_out


def _radicands(expr) -> set:
    """The symbolic bases of the roots (half-integer powers) in ``expr``."""
    return {p.base for p in expr.atoms(sp.Pow)
            if p.exp.is_Rational and p.exp.q == 2 and not p.base.is_number}


def shared_roots(exprs) -> tuple:
    """``exprs`` with the radicands that are equal (numerically, at random points: the
    forms differ by expansion and ``sin^2 + cos^2``) written in one form, the shortest
    (by operation count, then text), each of its powers kept.

    Examples
    --------
    >>> a = sp.Symbol("a")
    >>> shared_roots([sp.sqrt(a**2 + 2*a + 1 + sp.sin(a)**2 + sp.cos(a)**2), 1/sp.sqrt((a + 1)**2 + 1)])
    (sqrt((a + 1)**2 + 1), 1/sqrt((a + 1)**2 + 1))
    """
    exprs = tuple(exprs)
    bases = sorted(set().union(*(_radicands(e) for e in exprs if isinstance(e, sp.Basic))),
                   key=lambda b: (sp.count_ops(b), len(str(b)), str(b)))
    if len(bases) < 2:
        return exprs
    chosen: dict = {}
    for base in bases:
        chosen[base] = next((c for c in set(chosen.values())
                             if c.free_symbols == base.free_symbols and is_zero(base - c)),
                            base)
    renamed = {base: form for base, form in chosen.items() if form != base}
    if not renamed:
        return exprs

    def rewritten(expr):
        powers = {p: sp.Pow(renamed[p.base], p.exp) for p in expr.atoms(sp.Pow)
                  if p.base in renamed and p.exp.is_Rational and p.exp.q == 2}
        return expr.xreplace(powers) if powers else expr
    return tuple(rewritten(e) if isinstance(e, sp.Basic) else e for e in exprs)


def _known_nonnegative(expr) -> bool:
    """``expr >= 0`` by sympy's assumptions, of it or of its factored form (a square)."""
    if expr.is_nonnegative:
        return True
    return bool(factored(expr)[0].is_nonnegative)


def nonnegative(expr) -> bool:
    """True when ``expr >= 0`` is proved: by sympy's assumptions, or for ``P + Q*sqrt(R)``
    (one root) by ``P >= 0`` and ``P^2 - Q^2 R >= 0`` with ``R >= 0`` (then ``P >= |Q|
    sqrt(R)``); False when it is not proved.

    Examples
    --------
    >>> x, c = sp.symbols("x c", positive=True)
    >>> w = sp.Symbol("w", real=True)
    >>> nonnegative(x + 2*c**2*w**2 + 2*c*w*sp.sqrt(x + c**2*w**2)), nonnegative(x - c)
    (True, False)
    """
    if _known_nonnegative(expr):
        return True
    expanded = sp.expand(expr)
    roots = {p for p in expanded.atoms(sp.Pow) if p.exp == sp.S.Half and not p.base.is_number}
    if len(roots) != 1:
        return False
    (root,) = roots
    q = expanded.coeff(root)
    p = sp.expand(expanded - q * root)
    if p.has(root) or q.has(root):
        return False
    return _known_nonnegative(root.base) and _known_nonnegative(p) \
        and _known_nonnegative(sp.expand(p**2 - q**2 * root.base))


def imaginary_roots(expr):
    """``expr`` with each square root of a radicand proved never positive written as
    ``i`` times the root of its negation (the same value: ``sqrt(-r) = i sqrt(r)`` for
    ``r >= 0``). A radicand is only tried where it is negative at a sample point.

    Examples
    --------
    >>> x, c = sp.symbols("x c", positive=True)
    >>> imaginary_roots(-sp.sqrt(-x - c**2)/2), imaginary_roots(sp.sqrt(x - c))
    (-I*sqrt(c**2 + x)/2, sqrt(-c + x))
    """
    if not isinstance(expr, sp.Basic):
        return expr
    found = {}
    for power in expr.atoms(sp.Pow):
        if power.exp == sp.S.Half and power.base.is_Add and _negative_somewhere(power.base) \
                and nonnegative(-power.base):
            found[power] = sp.I * sp.sqrt(sp.expand(-power.base))
    return expr.xreplace(found) if found else expr


def _negative_somewhere(expr) -> bool:
    """``expr`` is negative at a sample point of its symbols (positive where declared)."""
    point = {s: sp.Rational(7 + 3 * i, 10) * (1 if s.is_positive else (-1) ** i)
             for i, s in enumerate(sorted(expr.free_symbols, key=str))}
    try:
        value = complex(expr.xreplace(point))
    except (TypeError, ValueError):
        return False
    return value.real < 0 and abs(value.imag) < 1e-12 * (1 + abs(value.real))


def root_forms(exprs) -> tuple:
    """:func:`shared_roots` of ``exprs``, each then with :func:`imaginary_roots` and the
    square factors of its roots out where that reads no longer
    (:func:`~dynsym.expr.square_roots.squares_out`)."""
    return tuple(squares_out(imaginary_roots(e), shorter=True) for e in shared_roots(exprs))
