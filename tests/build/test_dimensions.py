"""The dimension check as a file is built: values converted to the file's system, units
kept on the names, files without units left as they were."""

from __future__ import annotations

import pytest
import sympy as sp

from dynsym.build.builder import build
from dynsym.build.unit_statements import has_units
from dynsym.dsl.parser import parse
from dynsym.errors import DslSyntaxError, ModelError
from dynsym.model.symbols import coordinate, derivative

MODEL = """constants m [kg], l [ft] = 3, g = 32.2 [ft/s^2], a [deg] = 30, e = 0.5
coordinates x [ft], theta
frame N
frame B = rotate(N, z, theta)
point O
point P = O + x*N.x + l*B.y
particle P, mass m
gravity -g*N.y
initial x = 1, x' = 2 [m/s], theta = 90 [deg], theta' = 0
"""


def test_values_are_converted_to_si():
    model = build(parse(MODEL))
    values = {c.name: c.value for c in model.constants if c.value is not None}
    assert values == {"l": sp.Rational(9144, 10000), "g": sp.Rational("9.81456"),
                      "a": sp.pi / 6, "e": sp.Rational(1, 2)}
    x, theta = coordinate("x"), coordinate("theta")
    assert dict(model.initial.values) == {x: sp.Rational(3048, 10000),
                                          derivative(x, 1): 2, theta: sp.pi / 2,
                                          derivative(theta, 1): 0}


def test_units_are_kept_on_the_names():
    model = build(parse(MODEL))
    assert [(c.name, c.unit) for c in model.constants] == [
        ("m", "kg"), ("l", "ft"), ("g", "m/s^2"), ("a", "deg"), ("e", None)]
    assert [c.unit for c in model.coordinates] == ["ft", None]
    assert model.uses_units


def test_a_constant_takes_the_unit_of_its_value():
    model = build(parse("constants g = 32.2 [ft/s^2], w = 2*g, r = 1 [m]*sqrt(2)"))
    assert [c.unit for c in model.constants] == ["m/s^2", "m/s^2", "m"]
    assert model.constants[1].value == 2 * sp.Rational("9.81456")


def test_a_file_without_units_is_not_checked():
    text = "constants m, k\ncoordinates x\nframe N\npoint O\npoint P = O + 2*N.x + x*N.y\n" \
           "particle P, mass m\nspring O, P: k*m\n"
    statements = parse(text)
    assert not has_units(statements)
    model = build(statements)
    assert not model.uses_units and model.constants[0].unit is None


def test_an_unknown_unit_is_a_syntax_error_at_its_name():
    with pytest.raises(DslSyntaxError) as caught:
        parse("constants m [kg], k [N/mm2]")
    (diagnostic,) = caught.value.diagnostics
    assert (diagnostic.span.line, diagnostic.span.column) == (1, 24)
    assert diagnostic.message == "unknown unit 'mm2'"


def test_a_number_inside_a_unit_is_refused():
    with pytest.raises(DslSyntaxError, match="a unit has no number 2"):
        parse("constants k [2*N/m]")


def test_functions_take_units():
    model = build(parse("functions Omega [rpm]\nconstants w = 10 [rpm]"))
    assert model.functions[0].unit == "rpm"
    assert model.constants[0].value == sp.pi / 3


def test_the_system_of_units_is_checked():
    with pytest.raises(ModelError) as caught:
        build(parse("units SIX\nconstants a = 1 [m]"))
    (diagnostic,) = caught.value.diagnostics
    assert diagnostic.message == "unknown system of units 'SIX'" and diagnostic.span.column == 7
    with pytest.raises(ModelError, match=r"the system of units is already given \(line 1\)"):
        build(parse("units US\nunits US"))


def test_a_us_file_keeps_its_numbers():
    model = build(parse("units US\nconstants W = 2000 [lbf], g = 32.2 [ft/s^2], m = W/g, "
                        "d = 6 [in]"))
    assert [c.value for c in model.constants] == [2000, sp.Rational("32.2"),
                                                  2000 / sp.Rational("32.2"), sp.Rational(1, 2)]
    assert [c.unit for c in model.constants] == ["lbf", "ft/s^2", "slug", "ft"]
