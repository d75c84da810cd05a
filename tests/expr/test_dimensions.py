"""Dimensions of expression nodes: each rule, and every mismatch at its place."""

from __future__ import annotations

import pytest

from dynsym.dsl.parser import parse_expression
from dynsym.expr.dimensions import Dimensions
from dynsym.units.registry import FORCE, LENGTH, MASS, MOMENT, NUMBER, TIME

TABLE = {"m": MASS, "l": LENGTH, "x": LENGTH, "k": FORCE / LENGTH, "F": FORCE,
         "w": NUMBER / TIME, "theta": NUMBER, "P": LENGTH}


def _of(text, expected=None):
    dims = Dimensions(TABLE.get)
    return dims.of(parse_expression(text), expected), dims.errors


@pytest.mark.parametrize("text, dimension", [
    ("m*x''", FORCE), ("k*x - F", FORCE), ("sqrt(k/m)", NUMBER / TIME),
    ("l*sin(theta)^2*N.x", LENGTH), ("l*theta'", LENGTH / TIME), ("x^2/l", LENGTH),
    ("x^(1/2)*l^(3/2)", LENGTH ** 2), ("atan2(x, l)", NUMBER), ("exp(-w*t)", NUMBER),
    ("vel(P, N)", LENGTH / TIME), ("dot(acc(P, N), N.x)*m", FORCE),
    ("cross(pos(P), F*N.x)", MOMENT), ("dt(x, 2)", LENGTH / TIME ** 2),
    ("eom(x)", FORCE), ("eom(theta)", MOMENT), ("diff(k*x^2/2, x)", FORCE),
    ("integrate(F, x, 0, l)", MOMENT), ("[x, l, 0]", LENGTH), ("2 [ft/s]*t", LENGTH),
    ("cases(x if x > l, l otherwise)", LENGTH), ("kinetic_energy()", MOMENT),
    ("abs(x) + mag(l*N.y)", LENGTH), ("unknown_name*x", None), ("x + oo", LENGTH),
    ("frequency(S)", NUMBER / TIME),        # had none: printed without its [1/s] (trial6)
    ("elliptic_k(sin(theta)^2)", NUMBER),
])
def test_rules(text, dimension):
    assert _of(text) == (dimension, [])


@pytest.mark.parametrize("text, column, message", [
    ("k*x + m*x*w", 7, "the term m*x*w has the dimension of a momentum (kg*m/s), the others "
                       "of a force (N)"),
    ("sin(x)", 5, "x has the dimension of a length (m)"),
    ("theta^l", 7, "the exponent l has the dimension of a length"),
    ("x^theta", 3, "x has the dimension of a length (m): its power needs a number exponent"),
    ("[x, w, 0]", 5, "the component w has the dimension of an angular velocity"),
    ("cases(x if x > w, l otherwise)", 12, "the two sides have different dimensions"),
    ("atan2(x, w)", 10, "the two sides have different dimensions"),
])
def test_each_mismatch_is_located(text, column, message):
    _, errors = _of(text)
    assert [e.span.column for e in errors] == [column]
    assert errors[0].message.startswith(message)


def test_the_asked_dimension_picks_the_odd_terms():
    dimension, errors = _of("F + m*x*w + m*x*w", FORCE)
    assert dimension == FORCE and [e.span.column for e in errors] == [5, 13]


def test_all_mismatches_are_kept():
    _, errors = _of("sin(x) + cos(l) + m")
    assert [e.span.column for e in errors] == [5, 14, 19]


@pytest.mark.parametrize("text, hint", [
    ("l + theta*N.x", "theta has no unit (it is a number): give it one where it is declared, "
                      "theta [m]"),
    ("F + k*theta", "theta has no unit (it is a number): give it one where it is declared, "
                    "theta [m]"),
    ("F + m*theta", "theta has no unit (it is a number): give it one where it is declared, "
                    "theta [m/s^2]"),
    ("l + theta^2", None),                # no one unit of theta mends it: none suggested
    ("l + sin(theta)", None),
    ("l + m", None),                      # no name without a unit
])
def test_a_name_without_a_unit_gets_the_unit_that_mends_the_sum(text, hint):
    _, errors = _of(text)
    assert len(errors) == 1 and errors[0].hint == hint
