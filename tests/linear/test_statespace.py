"""The input matrix B of ``inputs F, T`` and the export to python-control: a cart-pole's
(A, B) against a linearization derived by hand, and an LQR that stabilizes it."""

from __future__ import annotations

import sys

import numpy as np
import pytest
import sympy as sp

from dynsym.errors import ModelError, ToolError
from dynsym.eom.reduction import linear_model
from dynsym.linear.statespace import to_statespace

from tests.eom.linear_models import CARTESIAN_PENDULUM, cart_pole, hand_cart_pole, parse


@pytest.fixture
def control():
    return pytest.importorskip("control", reason="python-control (the test extra) is not "
                                                  "installed: the StateSpace is not built")


def _upright(values: str):
    model = parse(cart_pole(values))
    return linear_model(model, dict(model.instant("upright").values))


@pytest.mark.parametrize("M, m, l, g", [(1, 0.1, 0.5, 9.81), (2.5, 0.7, 0.3, 1.62)])
def test_cart_pole_matrices_equal_the_hand_linearization(M, m, l, g):
    linear = _upright(f"M = {M}, m = {m}, l = {l}, g = {g}")
    A, B = hand_cart_pole(M, m, l, g)
    assert linear.states == ("x", "theta", "x'", "theta'") and linear.inputs == ("F",)
    np.testing.assert_allclose(linear.matrix, A, atol=1e-12)
    np.testing.assert_allclose(linear.B, B, atol=1e-12)


def test_an_lqr_from_the_statespace_stabilizes_the_cart_pole(control):
    system = to_statespace(_upright("M = 1, m = 0.1, l = 0.5, g = 9.81"))
    assert system.input_labels == ["F"] and system.state_labels[1] == "theta"
    assert max(np.linalg.eigvals(system.A).real) > 1        # the pole falls open-loop
    gain, _, closed = control.lqr(system, np.diag([1.0, 10.0, 1.0, 1.0]), np.eye(1))
    assert gain.shape == (1, 4) and max(np.real(closed)) < 0
    np.testing.assert_allclose(sorted(np.linalg.eigvals(system.A - system.B @ gain).real),
                               sorted(np.real(closed)), rtol=1e-8)
    looped = control.feedback(system, control.ss([], [], [], gain), sign=-1)
    assert max(np.real(looped.poles())) < 0


def test_a_constrained_model_has_its_input_matrix_in_the_independent_states():
    # the Cartesian pendulum pushed along N.x at the bottom: x'' = -g/l x + F/m
    model = parse(CARTESIAN_PENDULUM.replace("constraint", "inputs F\nforce P: F*N.x\n"
                                                           "constraint"))
    linear = linear_model(model, dict(model.instant("bottom").values))
    assert linear.states == ("x", "x'")
    np.testing.assert_allclose(linear.matrix, [[0, 1], [-9.81 / 0.7, 0]], atol=1e-9)
    np.testing.assert_allclose(linear.B, [[0], [1 / 2]], atol=1e-12)
    assert linear.essential().B.shape == (2, 1)


def test_an_input_at_the_operating_point_shifts_the_matrices():
    # a spring-mass whose stiffness the input scales: B is dR/dr at the input's value
    model = parse("""constants m = 2, k = 8
inputs u = 3
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
force P: -u*k*x*N.x
instant rest: x = 0
instant off: x = 1
""")
    np.testing.assert_allclose(linear_model(model, dict(model.instant("rest").values)).matrix,
                               [[0, 1], [-12, 0]])
    off = linear_model(model, {**dict(model.instant("off").values), sp.Symbol("u", real=True): 0})
    np.testing.assert_allclose(off.matrix, [[0, 1], [0, 0]], atol=1e-12)
    np.testing.assert_allclose(off.B, [[0], [-4]])


def test_an_input_in_a_constraint_is_refused():
    model = parse(CARTESIAN_PENDULUM.replace("constraint x^2 + y^2 = l^2",
                                             "inputs F\nconstraint x^2 + y^2 = (l + F)^2"))
    with pytest.raises(ModelError, match=r"an input \(F\) enters a constraint"):
        linear_model(model, dict(model.instant("bottom").values))


def test_without_python_control_the_error_says_what_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "control", None)           # import control fails
    with pytest.raises(ToolError, match=r'python-control is not installed[\s\S]*dynsym\[control\]'):
        to_statespace(_upright("M = 1, m = 0.1, l = 0.5, g = 9.81"))


def test_a_model_without_inputs_has_no_statespace():
    model = parse(CARTESIAN_PENDULUM)
    linear = linear_model(model, dict(model.instant("bottom").values))
    assert linear.B.shape == (2, 0)
    with pytest.raises(ModelError, match="no inputs"):
        to_statespace(linear)
