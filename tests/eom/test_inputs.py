"""Inputs that are prescribed functions of time (``functions F`` then ``inputs F``): the
cart-pole pushed by a function input has the (A, B) of the constant input, both equal to
central finite differences of its equations at the operating point; the function's
rates are refused; python-control's export and ``dynsym linearize`` take it; it still
simulates with the function's expression."""

from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.cli import main
from dynsym.eom import derive_eom
from dynsym.eom.linearize import input_matrix, state_matrix
from dynsym.eom.reduction import linear_model
from dynsym.errors import ModelError
from dynsym.model.symbols import freeze

from .linear_models import cart_pole

VALUES = "M = 1.3, m = 0.4, l = 0.6, g = 9.81"
CONSTANT = cart_pole(VALUES)
FUNCTION = CONSTANT.replace("inputs F\n", "functions F\ninputs F\n")


def _derivative_of_the_state(model, z: np.ndarray, force: float) -> np.ndarray:
    """``z' = (q', u')`` of the cart-pole at ``z = (x, theta, x', theta')`` pushed by
    ``force``: Kane's ``M u' = f`` solved, F(t) (or the constant F) given by name."""
    eom = derive_eom(model, "kane")
    frozen, _ = freeze(sp.Matrix.hstack(sp.Matrix(eom.mass_matrix),
                                        sp.Matrix(eom.forcing)).xreplace(model.given_values))
    named = dict(zip(("x", "theta", "x'", "theta'"), z), F=force)
    system = np.array(frozen.xreplace({s: named[s.name] for s in frozen.free_symbols}),
                      dtype=float)
    return np.concatenate([z[2:], np.linalg.solve(system[:, :-1], system[:, -1])])


def _finite_differences(model, h: float = 1e-6):
    """(A, B) by central differences at the upright rest (z = 0, F = 0)."""
    def f(z, force):
        return _derivative_of_the_state(model, z, force)
    zero = np.zeros(4)
    A = np.column_stack([(f(zero + h * e, 0) - f(zero - h * e, 0)) / (2 * h)
                         for e in np.eye(4)])
    B = ((f(zero, h) - f(zero, -h)) / (2 * h))[:, None]
    return A, B


@pytest.fixture(scope="module")
def models():
    return dynsym.parse(CONSTANT), dynsym.parse(FUNCTION)


def test_a_function_input_is_an_input_whose_symbol_stands_for_its_value(models):
    _, function = models
    F = function.time_function("F")
    assert function.inputs == ("F",) and function.input_functions == {F: sp.Symbol("F", real=True)}
    assert function.input_symbols == (sp.Symbol("F", real=True),)
    assert not function.constants[-1].name == "F"          # F is no constant


def test_function_and_constant_inputs_give_the_finite_differences_A_and_B(models):
    expected_A, expected_B = _finite_differences(models[0])
    np.testing.assert_allclose(_finite_differences(models[1])[0], expected_A, atol=1e-6)
    for model in models:
        upright = dict(model.instant("upright").values)
        linear = linear_model(model, upright)
        assert linear.states == ("x", "theta", "x'", "theta'") and linear.inputs == ("F",)
        np.testing.assert_allclose(linear.matrix, expected_A, atol=1e-6)
        np.testing.assert_allclose(linear.B, expected_B, atol=1e-6)
        np.testing.assert_allclose(np.array(state_matrix(model, upright), dtype=float),
                                   expected_A, atol=1e-6)
        np.testing.assert_allclose(np.array(input_matrix(model, upright), dtype=float),
                                   expected_B, atol=1e-6)


def test_the_function_inputs_value_at_the_instant_is_its_operating_value():
    """The pole tilted by theta: B does not depend on F, but the operating point's
    steady residual does (F pushes the cart)."""
    model = dynsym.parse(FUNCTION + "instant pushed: x = 0, theta = 0, F = 2\n")
    pushed = linear_model(model, dict(model.instant("pushed").values))
    rest = linear_model(model, dict(model.instant("upright").values))
    np.testing.assert_allclose(pushed.B, rest.B, atol=1e-12)
    assert pushed.point.steady_residual > 1 and rest.point.steady_residual < 1e-12


def test_the_statespace_of_a_function_input(models):
    pytest.importorskip("control", reason="python-control (the test extra) is not installed: "
                                          "the StateSpace is not built")
    from dynsym.linear.statespace import to_statespace
    constant, function = (to_statespace(linear_model(m, dict(m.instant("upright").values)))
                          for m in models)
    assert function.input_labels == ["F"]
    np.testing.assert_allclose(function.B, constant.B)


def test_the_command_linearizes_a_function_input(tmp_path, capsys):
    path = tmp_path / "cart.dyn"
    path.write_text(FUNCTION)
    assert main(["linearize", str(path), "upright", "--format", "json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["inputs"] == ["F"]
    np.testing.assert_allclose(report["B"], _finite_differences(dynsym.parse(FUNCTION))[1],
                               atol=1e-6)


#: A cart whose track is moved by the input: F's second derivative is an inertial force.
MOVED = """constants m = 2, k = 8
functions F
inputs F
coordinates x
frame N
point O
point P = O + (x + F)*N.x
particle P, mass m
spring O, P: k
instant rest: x = 0
"""


def test_a_function_input_whose_rates_enter_the_equations_is_refused(tmp_path, capsys):
    model = dynsym.parse(MOVED)
    with pytest.raises(ModelError, match=r"an input enters the equations through its rate "
                                         r"\(F''\)"):
        linear_model(model, dict(model.instant("rest").values))
    with pytest.raises(ModelError, match=r"through its rate \(F''\)"):
        input_matrix(model, dict(model.instant("rest").values))
    path = tmp_path / "moved.dyn"
    path.write_text(MOVED)
    assert main(["linearize", str(path), "rest"]) == 2
    err = capsys.readouterr().err
    assert "through its rate (F'')" in err and "Traceback" not in err


def test_a_function_input_takes_no_value_sign_or_unit():
    with pytest.raises(ModelError) as error:
        dynsym.parse(FUNCTION.replace("inputs F\n", "inputs F = 1\n"))
    assert ":3:8: error: F is a prescribed function: an input names it alone" in str(error.value)


def test_a_model_with_a_function_input_simulates_with_its_expression(models):
    """F given as the expression 1/2 moves the cart-pole as the constant input F = 1/2."""
    constant, function = models
    start = {"x": 0, "theta": 0.1, "x'": 0, "theta'": 0}
    pushed = function.simulate(0.5, functions={"F": sp.Rational(1, 2)},
                               initial=start, samples=11)
    held = constant.simulate(0.5, params={"F": 0.5}, initial=start, samples=11)
    for name in ("x", "theta"):
        np.testing.assert_allclose(pushed[name], held[name], rtol=1e-7, atol=1e-9)
    assert abs(pushed["x"][-1]) > 1e-3


def test_a_function_inputs_operating_value_enters_the_state_matrix():
    """A torque F*theta: the stiffness is F0 at the instant, in A as in B's column."""
    text = ("functions F\ninputs F\ncoordinates theta\nframe N\nframe A = rotate(N, z, theta)\n"
            "point O\npoint P = O + A.x\nparticle P, mass 1\ntorque A: -F*theta*N.z\n"
            "instant held: theta = 0, F = 4\n")
    model = dynsym.parse(text)
    held = dict(model.instant("held").values)
    assert state_matrix(model, held) == sp.Matrix([[0, 1], [-4, 0]])
    np.testing.assert_allclose(linear_model(model, held).matrix, [[0, 1], [-4, 0]])
    assert input_matrix(model, held) == sp.Matrix([0, 0])      # theta = 0: F does nothing
