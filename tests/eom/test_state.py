"""The state's conversion of derived (symengine) expressions back to the model's sympy."""

import random

import pytest
import sympy as sp
import symengine as se

import dynsym
from dynsym.eom.state import State, _plain_angle, _sine_or_cosine, _turned
from dynsym.model.symbols import coordinate, derivative

from ..models import DOUBLE_PENDULUM, pendulum

#: A pendulum with a prescribed function of time.
DRIVEN = pendulum(extra="functions Omega\n")


def _state(source: str) -> State:
    state = State.of(dynsym.parse(source))
    assert state.fast
    return state


def _by_symengine(state: State, expr) -> sp.Expr:
    """What symengine's own conversion and a substitution give (the reference)."""
    return sp.sympify(expr).xreplace(state._plain_to_model)


@pytest.mark.parametrize("source", [DOUBLE_PENDULUM, DRIVEN])
def test_back_is_the_same_tree_as_symengines_conversion(source):
    state = _state(source)
    q, u, a = state.qs, state.us, state.accs
    consts = [se.Symbol(c.name) for c in dynsym.parse(source).constants]
    time = se.Symbol("t")
    exprs = [
        consts[0] * se.cos(q[0] - 2 * q[-1]) * u[-1] ** 2 - se.sin(q[-1]) / consts[1],
        se.exp(-consts[-1] * time) * se.atan2(q[0], q[-1]) + se.log(2 + se.tan(q[-1])) * a[0],
        se.Rational(3, 2) * u[0] * u[-1] + se.Float(0.25) * se.sinh(q[0]) ** -2,
        se.Integer(0),
    ]
    matrix = se.Matrix([exprs])
    converted = state.back_matrix(matrix)
    for got, expr in zip(converted, exprs):
        expected = _by_symengine(state, expr)
        assert sp.srepr(got) == sp.srepr(expected)
    assert converted[0].has(derivative(state.coordinates[-1], 1))
    assert converted[1].has(derivative(state.coordinates[0], 2))


def test_back_reaches_a_prescribed_function():
    state = _state(DRIVEN)
    omega = se.Function("Omega")(se.Symbol("t"))
    converted = state.back(state.qs[0] * omega)
    model = dynsym.parse(DRIVEN)
    assert converted == state.coordinates[0] * model.functions[0].function


def test_a_shared_subtree_is_converted_once():
    state = _state(DOUBLE_PENDULUM)
    q = state.qs
    shared = se.cos(q[0] - q[1])
    memo: dict = {}
    first = state.back(shared * q[0], memo)
    second = state.back(shared + q[1], memo)
    assert memo[shared] in first.args
    assert memo[shared] in second.args


def test_sines_and_cosines_of_plain_angles_are_built_as_sympy_evaluates_them():
    """The equations' conversion back to sympy builds ``sin``/``cos`` of integer
    combinations of coordinates without sympy's evaluation (its sign taken out by hand):
    the same expressions, tree for tree, as evaluating them, on random signed angles."""
    names = [coordinate(f"q{i}") for i in range(1, 5)] + [sp.Symbol("a")]
    rng = random.Random(3)
    checked = 0
    for _ in range(400):
        angle = sum(rng.choice((-2, -1, 1, 3)) * rng.choice(names)
                    for _ in range(rng.randint(1, 3)))
        if angle == 0 or not _plain_angle(angle):
            continue
        for func in (sp.sin, sp.cos):
            assert sp.srepr(_sine_or_cosine(func, angle)) == sp.srepr(func(angle))
            checked += 1
    assert checked > 500
    assert not _plain_angle(sp.pi / 2 + names[0]) and not _plain_angle(names[0] / 2)


def test_a_difference_of_two_names_turns_as_sympy_turns_it():
    """The sign of ``qi - qj`` read from the names' sort keys (not sympy's comparison of
    the two sums) is sympy's: at random pairs of coordinates (``q2`` and ``q10``), names
    and a mixture, either sign of either term."""
    names = [coordinate(f"q{i}") for i in (1, 2, 3, 10, 12, 20)] + \
        [coordinate("theta"), *sp.symbols("a b10 b2 phi")]
    rng = random.Random(5)
    turned = 0
    for _ in range(400):
        x, y = rng.sample(names, 2)
        angle = rng.choice((-1, 1)) * x + rng.choice((-1, 1)) * y
        assert _turned(angle) is angle.could_extract_minus_sign(), angle
        turned += _turned(angle)
    assert 100 < turned < 300
