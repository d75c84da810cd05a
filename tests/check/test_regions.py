"""Points inside each branch's region of a piecewise reference."""

from __future__ import annotations

import sympy as sp

from dynsym.check.equivalence import Tolerance
from dynsym.check.regions import regions

x = sp.Symbol("x", positive=True)
a, b = sp.symbols("a b", real=True)


def test_every_point_of_a_region_is_in_it_and_in_no_earlier_region():
    value = sp.Piecewise((1, a < -1), (2, a < 1), (3, True))
    found = regions(value, Tolerance())
    assert [len(r.points) for r in found] == [Tolerance().samples] * 3
    assert all(p[a] < -1 for p in found[0].points)
    assert all(-1 <= p[a] < 1 for p in found[1].points)
    assert all(p[a] >= 1 for p in found[2].points)


def test_a_region_of_measure_zero_is_reached_by_solving_its_equality():
    value = sp.Piecewise((1, x**2 < 4 * a * b), (2, sp.Eq(x**2, 4 * a * b)), (3, True))
    (_, line, _) = regions(value, Tolerance())
    assert len(line.points) == Tolerance().samples
    assert all(p[x]**2 - 4 * p[a] * p[b] == 0 for p in line.points)      # exactly on it


def test_declared_signs_are_respected():
    # solving x**2 == a for the positive x takes the positive root only
    (line, _) = regions(sp.Piecewise((1, sp.Eq(x**2, a + 2)), (2, True)), Tolerance())
    assert line.points and all(p[x] > 0 for p in line.points)
    (below, _) = regions(sp.Piecewise((1, x < b), (2, True)), Tolerance())
    assert below.points and all(0 < p[x] < p[b] for p in below.points)


def test_unsigned_symbols_take_both_signs_when_a_region_needs_it():
    (negative, _) = regions(sp.Piecewise((1, a < -2), (2, True)), Tolerance())
    assert len(negative.points) == Tolerance().samples


def test_an_empty_region_has_no_points():
    (_, empty, _) = regions(sp.Piecewise((1, a > 0), (2, a > 1), (3, True)), Tolerance())
    assert empty.points == ()


def test_the_points_are_seeded():
    value = sp.Piecewise((1, a < b), (2, True))
    assert regions(value, Tolerance()) == regions(value, Tolerance())
    assert regions(value, Tolerance(seed=1)) != regions(value, Tolerance())
