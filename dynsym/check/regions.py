"""Points inside each branch's region of a piecewise value.

A branch of ``Piecewise((a, c1), (b, c2), (d, True))`` applies where its condition holds
and no earlier one does. Its points are drawn at random (seeded) and kept when they fall in
the region (:mod:`.sampling`: either sign, magnitudes 0.1 to 10, the symbols' declared
signs respected: a positive constant stays positive). A region of measure zero such as
``c**2 == 4*k*m`` is reached by solving the equality for one symbol. The points are exact rationals (and the roots of those
equalities), so that a condition like ``Eq(...)`` holds exactly at them.

Examples
--------
>>> import sympy as sp
>>> x = sp.Symbol("x", positive=True)
>>> a = sp.Symbol("a")
>>> found = regions(sp.Piecewise((1, x**2 < a), (2, sp.Eq(x, a)), (3, True)), Tolerance())
>>> [(str(r.condition), len(r.points)) for r in found]
[('a > x**2', 12), ('Eq(a, x)', 12), ('True', 12)]
>>> all(p[x] == p[a] for p in found[1].points)
True
"""

from __future__ import annotations

import random
from dataclasses import dataclass

import sympy as sp

from .equivalence import Tolerance
from .sampling import draw

#: Random draws tried for one region before giving up on it.
MAX_DRAWS = 400
#: Above this many operations an equality is not solved for a symbol.
MAX_SOLVE_OPS = 60


@dataclass(frozen=True)
class Region:
    """One branch of a piecewise value: its value, its condition as written, the
    condition with the earlier branches excluded, and points where it applies."""

    value: sp.Expr
    condition: sp.Basic
    where: sp.Basic
    points: tuple[dict, ...]

    @property
    def is_otherwise(self) -> bool:
        return self.condition == sp.true


def _admissible(symbol: sp.Symbol, value) -> bool:
    """``value`` is real and has the sign declared for ``symbol``."""
    if value.is_real is not True:
        return False
    if symbol.is_positive:
        return bool(value > 0)
    return not symbol.is_nonnegative or bool(value >= 0)


def _holds(condition, point: dict) -> bool:
    try:
        return condition.xreplace(point) == sp.true
    except TypeError:                        # a comparison of non-real numbers
        return False


def _solved(condition, symbols) -> tuple[sp.Symbol, list] | tuple[None, list]:
    """A symbol of the first equality in ``condition`` and the equality's roots for it."""
    equalities = sorted(condition.atoms(sp.Eq), key=sp.default_sort_key)
    for equality in equalities:
        difference = equality.lhs - equality.rhs
        if sp.count_ops(difference) > MAX_SOLVE_OPS:
            continue
        for symbol in sorted(difference.free_symbols & symbols, key=lambda s: s.name):
            try:
                roots = sp.solve(difference, symbol)
            except (NotImplementedError, ValueError):
                continue
            if roots:
                return symbol, roots
    return None, []


def _points(where, symbols, tolerance: Tolerance, seed: int) -> tuple[dict, ...]:
    """Up to ``tolerance.samples`` points where ``where`` holds."""
    rng = random.Random(seed)
    ordered = sorted(symbols, key=lambda s: s.name)
    solved, roots = _solved(where, set(ordered))
    found = []
    for _ in range(MAX_DRAWS):
        if len(found) == tolerance.samples:
            break
        point = {s: draw(s, rng) for s in ordered if s != solved}
        if solved is not None:
            values = [r.xreplace(point) for r in roots]
            values = [v for v in values if _admissible(solved, v)]
            if not values:
                continue
            point[solved] = values[rng.randrange(len(values))]
        if _holds(where, point):
            found.append(point)
    return tuple(found)


def regions(expected: sp.Piecewise, tolerance: Tolerance, symbols=None
            ) -> tuple[Region, ...]:
    """The regions of the branches of ``expected``, each with its points (over
    ``symbols``, by default those of ``expected``)."""
    symbols = expected.free_symbols if symbols is None else set(symbols)
    earlier, found = [], []
    for index, (value, condition) in enumerate(expected.args):
        where = sp.And(condition, *(sp.Not(c) for c in earlier))
        points = _points(where, symbols, tolerance, tolerance.seed + index)
        found.append(Region(value, condition, where, points))
        earlier.append(condition)
    return tuple(found)


__all__ = ["Region", "regions"]
