"""Evaluating at an instant: rates survive, assignments are simultaneous."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import dynsym
from dynsym.errors import DynsymError
from dynsym.model.symbols import constant, coordinate, derivative, t
from dynsym.expr.instant import at_instant

th, x = coordinate("theta"), coordinate("x")
D = lambda f, n=1: derivative(f, n)  # noqa: E731
EXPR = sp.sin(th) * D(th) + sp.cos(th) * D(th, 2) + D(x) * th + x * sp.sin(t)


def test_a_coordinate_value_does_not_kill_its_rate():
    # the seed's pitfall: subs(theta, 0) also turns theta' into d(0)/dt = 0
    assert at_instant(sp.sin(th) + D(th), {th: 0}) == D(th)
    assert at_instant(EXPR, {th: 0}) == D(th, 2) + x * sp.sin(t)
    naive = (sp.sin(th) + D(th)).subs(th, 0).doit()
    assert naive == 0                             # what at_instant avoids


def test_rates_and_coordinates_together():
    got = at_instant(EXPR, {th: sp.pi / 2, D(th): 3, D(x): 2, x: 1, t: 0})
    assert got == 3 + 2 * sp.pi / 2


def test_assignments_are_simultaneous():
    assert at_instant(th + 2 * x, {th: x, x: th}) == 2 * th + x
    assert at_instant(D(th), {D(th): 2 * x, x: 5}) == 2 * x


def test_time_can_be_given_without_touching_coordinates():
    assert at_instant(sp.sin(t) * th, {t: 1}) == sp.sin(1) * th


def test_given_constant_values_come_last():
    c = constant("c")
    assert at_instant(c * th, {th: 2}, {c: 7}) == 14
    assert at_instant(c * th, {}, {c: 7}) == 7 * th
    # an instant value may use a constant that has a given value
    assert at_instant(D(th), {D(th): c}, {c: 7}) == 7


def test_no_values_returns_the_expression():
    assert at_instant(EXPR, {}) == EXPR
    assert at_instant(3, {th: 1}) == 3


@settings(max_examples=30, deadline=None)
@given(order=st.permutations([(th, 0), (D(th), 3), (D(th, 2), -1), (x, 2), (t, 1)]))
def test_the_order_of_the_assignments_never_matters(order):
    reference = at_instant(EXPR, {th: 0, D(th): 3, D(th, 2): -1, x: 2, t: 1})
    assert at_instant(EXPR, dict(order)) == reference
    assert reference == 2 * sp.sin(1) - 1


# ---- through derive ------------------------------------------------------------------------------

SWING = """
constants l > 0
coordinates theta
frame N
point O
point P = O + l*sin(theta)*N.x - l*cos(theta)*N.y
instant bottom: theta = 0
"""


def test_find_at_theta_zero_keeps_the_rate():
    results = dynsym.derive(dynsym.parse(SWING + "find vel(P, N) in N at bottom"))
    l = constant("l", "positive")
    assert results.finds[0].components == (l * D(th), 0, 0)


def test_inline_values_override_the_named_instant():
    results = dynsym.derive(dynsym.parse(
        SWING + "find vel(P, N) in N at bottom, theta' = 2\n"
                "find vel(P, N) in N at bottom, theta = pi/2, theta' = 2"))
    l = constant("l", "positive")
    assert results.finds[0].components == (2 * l, 0, 0)
    assert results.finds[1].components == (0, 2 * l, 0)
    assert dict(results.finds[1].at) == {th: sp.pi / 2, D(th): 2}


def test_a_solve_extends_the_instant_only_for_later_statements():
    results = dynsym.derive(dynsym.parse(
        SWING + "find before = theta' at bottom\n"
                "solve theta' at bottom: dot(vel(P, N), N.x) = 6 where theta' > 0\n"
                "find after = theta' at bottom"))
    assert results["before"].value == D(th)
    l = constant("l", "positive")
    assert results.solutions[0].values == ((D(th), 6 / l),)
    assert results["after"].value == 6 / l


def test_a_result_undefined_at_the_instant_is_an_error():
    with pytest.raises(DynsymError, match="undefined at this instant"):
        dynsym.derive(dynsym.parse("coordinates q\nframe N\nfind 1/q at q = 0"))


def test_a_removable_singularity_is_cancelled_before_substitution():
    results = dynsym.derive(dynsym.parse("coordinates q\nframe N\nfind sin(q)^2/(1 - cos(q)^2) at q = 0"))
    assert results.finds[0].value == 1


def test_given_constant_values_are_used_in_finds():
    results = dynsym.derive(dynsym.parse("constants c = 3\ncoordinates q\nframe N\n"
                                         "find c*q' at q' = c"))
    assert results.finds[0].value == 9


def test_constants_defined_from_other_constants_are_fully_substituted():
    results = dynsym.derive(dynsym.parse("constants a = 2, b = 3*a\nframe N\nfind b\nfind a*b"))
    assert [f.value for f in results.finds] == [6, 12]


def test_the_power_limit_also_holds_after_given_values_are_substituted():
    with pytest.raises(DynsymError, match="limit"):
        dynsym.derive(dynsym.parse("frame N\nfind 2^(10^6/7)"))
    with pytest.raises(DynsymError, match="limit"):
        dynsym.derive(dynsym.parse("constants c = 2\nframe N\nfind c^(10^6/7)"))
