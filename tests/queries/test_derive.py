"""Every answer keeps its steps: closed-form results nested in arithmetic and in other
calls keep their own steps, in evaluation order and once each, and a last step puts their
values into the find's expression."""

from __future__ import annotations

import json

import pytest
import sympy as sp

import dynsym
from dynsym.model.symbols import t
from dynsym.output.formats import FORMATS

BALL = """
constants m > 0, g > 0, h > 0, k > 0
coordinates y
frame N
point O
point P = O + y*N.y
particle P, mass m
gravity -g*N.y
initial y = h, y' = 0
instant S1: y = h, y' = 0
instant S2: y = 0
instant T: t = 2
"""

m, g, h, k = sp.symbols("m g h k", positive=True)


@pytest.fixture(scope="module")
def found():
    return dynsym.derive(dynsym.parse(BALL + """
find W = work(S1, S2)
find v = sqrt(2*work(S1, S2)/m)
find x = at(motion(y), T) + 1
find d = dot(motion(y)*N.y, N.y) - work(S1, S2)/(m*g)
find twice = work(S1, S2) + work(S1, S2)
find p = -rayleigh(m*y'^2/2, k*y^2/2, y)/(2*pi)
find r = motion(y)*N.x + work(S1, S2)*N.y
"""))


def _principles(result) -> list[str]:
    return [step.principle for step in result.steps]


def _same(a, b) -> bool:
    return sp.simplify(a - b) == 0


def test_a_single_call_keeps_its_steps_and_no_substitution(found):
    assert _principles(found["W"]) == [
        "work of the loads: the conservative ones by their potential energy",
        "work-energy principle (3.4): T2 = T1 + V1 + W_nc - V2"]


def test_arithmetic_keeps_the_steps_and_ends_with_the_substitution(found):
    v = found["v"]
    assert _principles(v)[:2] == _principles(found["W"])
    last = v.steps[-1]
    assert last.principle == "the closed-form results in sqrt(2*work(S1, S2)/m)"
    assert [(term.formula, term.value) for term in last.terms] == [("work(S1, S2)",
                                                                    (g * h * m,))]
    assert _same(last.result[0], sp.sqrt(2 * g * h)) and last.result == (v.value,)
    assert r"\operatorname{work}" in last.relation and last.quantity == "v"


def test_a_call_inside_another_call_keeps_its_steps(found):
    x = found["x"]
    assert _principles(x) == ["Newton's second law solved for the acceleration of y",
                              "integrated from the initial state",
                              "the closed-form results in at(motion(y), T) + 1"]
    assert _same(x.steps[-1].terms[0].value[0], h - g * t**2 / 2)
    assert _same(x.value, h - 2 * g + 1) and x.steps[-1].result == (x.value,)


def test_steps_come_in_evaluation_order_each_once(found):
    d = found["d"]
    assert _principles(d) == _principles(found["x"])[:2] + _principles(found["W"]) + [
        "the closed-form results in dot(motion(y)*N.y, N.y) - work(S1, S2)/(m*g)"]
    assert [term.formula for term in d.steps[-1].terms] == ["motion(y)", "work(S1, S2)"]
    twice = found["twice"]
    assert len(twice.steps) == 3 and len(twice.steps[-1].terms) == 1
    assert _same(twice.value, 2 * g * h * m)


def test_a_negated_and_divided_frequency_keeps_the_energy_method(found):
    p = found["p"]
    assert p.steps[0].principle.startswith("energy method")
    assert _same(p.steps[0].result[0], sp.sqrt(k / m))
    assert _same(p.value, -sp.sqrt(k / m) / (2 * sp.pi))


def test_a_vector_built_from_closed_form_results_lists_its_components(found):
    r = found["r"]
    last = r.steps[-1]
    assert last.setting == "components in N" and last.result == r.components
    assert len(r.steps) == 5


def test_every_format_shows_the_substitution(found):
    text = FORMATS["text"](found)
    assert "    the closed-form results in sqrt(2*work(S1, S2)/m)\n" \
           "      found above (work(S1, S2))  g*h*m\n      = sqrt(2*g*h)" in text
    latex = FORMATS["latex"](found)
    assert r"\text{the closed-form results in sqrt(2*work(S1, S2)/m)}" in latex
    data = json.loads(FORMATS["json"](found))["finds"][1]
    last = data["steps"][-1]
    assert last["terms"][0]["formula"] == "work(S1, S2)"
    positive = {name: sp.Symbol(name, positive=True) for name in "gh"}
    assert _same(sp.sympify(last["result"], locals=positive), sp.sqrt(2 * g * h))


def test_a_decimal_given_value_does_not_scale_every_coefficient():
    """A rod about its end with g = 9.81: simplified before g's value is put in, the find
    prints L*m*(L*theta''/3 + 4.905*cos(theta)) (it printed ...(200*L*theta'' +
    2943*cos(theta))/600); the value is the same."""
    from dynsym.output.printing import text
    model = dynsym.parse("constants m > 0, L > 0, g = 9.81\ncoordinates theta\nframe N\n"
                         "frame R = rotate(N, z, theta)\npoint O\npoint G = O + L/2*R.x\n"
                         "body rod: frame R, center G, mass m, inertia rod(L, x)\n"
                         "gravity -g*N.y\nfind E = eom(theta)")
    value = dynsym.derive(model)["E"].value
    assert text(value) == "L*m*(L*theta''/3 + 4.905*cos(theta))"
    m, L = (model.constant(name).symbol for name in ("m", "L"))
    theta = model.time_function("theta")
    assert sp.expand(value - (m * L**2 / 3 * theta.diff(t, 2)
                              + m * sp.Rational(981, 100) * L / 2 * sp.cos(theta))) == 0


def test_a_finds_sums_are_signed_as_a_textbook_writes_them():
    """A square's sum led by a plus, a minus taken into a difference where the product
    had one; a difference in a positive product stays (-u*(e*m2 - m1) would read worse)."""
    from dynsym.output.printing import text
    found = dynsym.derive(dynsym.parse(
        "constants k, L0, a, l, e, m1, m2\ncoordinates r\n"
        "find V = k*(r - L0)^2/2\nfind N = -(l*r'^2 - a)*cos(r) + l*r''\n"
        "find v = r'*(m1 - e*m2)/(m1 + m2)\n"))
    assert text(found["V"].value) == "k*(L0 - r)^2/2"
    assert text(found["N"].value) == "l*r'' + (a - l*r'^2)*cos(r)"
    assert text(found["v"].value) == "(m1 - e*m2)*r'/(m1 + m2)"      # its plus first


def test_a_find_of_one_equation_is_the_printed_equations_row():
    """``eom(theta)`` of a damped heavy top (Lagrange, zxz angles) is the row of the
    equations ``dynsym derive`` prints, in their collected form: the damper's torque along
    the line of nodes is ``c*theta'``. From the row as derived, general simplification left
    ``c*sin(phi)^2*theta' + c*cos(phi)^2*theta'`` (the spin angle in the nutation's
    equation)."""
    from dynsym.output.printing import text
    model = dynsym.parse(
        "constants m > 0, h > 0, A > 0, C > 0, g, c\ncoordinates psi, theta, phi\nframe N\n"
        "frame L = rotate(N, z, psi)\nframe Q = rotate(L, x, theta)\n"
        "frame B = rotate(Q, z, phi)\npoint O\npoint G = O + h*B.z\n"
        "body top: frame B, center G, mass m, inertia A, A, C\ngravity -g*N.z\n"
        "torque B: -c*theta'*L.x\neom lagrange\nfind E = eom(theta)")
    value = dynsym.derive(model)["E"].value
    phi = model.time_function("phi")
    assert not value.has(sp.sin(phi)) and not value.has(sp.cos(phi))
    assert "c*theta'" in text(value)


@pytest.mark.parametrize("call, message", [
    ("frequency(S, 0)", "the index k of frequency(S, k) must be a whole number from 1 to 10"),
    ("frequency(S, 2)", "frequency(S, 2): the model has 1 finite natural frequency"),
    ("dt(x, 0)", "the order of a derivative must be a whole number from 1 to 10"),
])
def test_a_bad_count_is_named_for_what_it_counts(call, message):
    """frequency(S, 0) was refused as "the order of a derivative"."""
    from dynsym.errors import DynsymError
    text = ("constants m = 1, k = 4\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
            f"particle P, mass m\nspring P, O: k\ninstant S: x = 0\nfind f = {call}\n")
    with pytest.raises(DynsymError) as info:
        dynsym.derive(dynsym.parse(text))
    assert info.value.diagnostics[0].message == message


def test_a_find_at_an_instant_takes_the_dependent_rates_from_the_constraints():
    """A disc rolling inside a cylinder, theta' given: its spin is -(R - r) theta'/r there
    (it printed phi', which the instant leaves out and the rolling fixes); without an
    instant the find keeps phi'."""
    from tests.models import ROLLING_IN_CYLINDER
    model = dynsym.parse(ROLLING_IN_CYLINDER + "instant I: theta = 0, theta' = 2\n"
                         "find w = dot(angvel(D, N), N.z) at I\n"
                         "find w_any = dot(angvel(D, N), N.z)\n")
    results = dynsym.derive(model)
    r, R = (model.constant(name).symbol for name in ("r", "R"))
    assert sp.simplify(results["w"].value + 2 * (R - r) / r) == 0
    assert results["w_any"].value == model.time_function("phi").diff(t)
