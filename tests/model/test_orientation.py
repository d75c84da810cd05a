"""Orientation steps and the Euler-sequence table, tested as data.

Every one of the twelve body-fixed sequences is checked the same way: the composed
direction-cosine matrix is a proper rotation, it equals the product of the elementary
passive rotations in the right order, and the composed angular velocity agrees with
Poisson's relation ``skew(w) = -C' C^T`` obtained by differentiating the matrix.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from dynsym.model.orientation import (EULER_SEQUENCES, UNIT_AXES, AxisRotation, ExplicitDcm,
                                      FixedDcm, Spin, compose_angvel, compose_dcm,
                                      euler_steps, skew, unskew)
from dynsym.model.symbols import coordinate, derivative, t

SETTINGS = settings(max_examples=40, deadline=None)

angles = st.floats(min_value=-math.pi, max_value=math.pi, allow_nan=False)
rates = st.floats(min_value=-5, max_value=5, allow_nan=False)
Q = sp.symbols("q1:4", real=True)
U = sp.symbols("u1:4", real=True)


def _diff_t(expr):
    """d/dt with q_i' = u_i (angles as plain symbols, rates as symbols)."""
    return sum((sp.diff(expr, q) * u for q, u in zip(Q, U)), sp.Integer(0))


def _elementary(axis: str, angle):
    """The passive rotation matrix about a coordinate axis: [v]_new = R [v]_old."""
    c, s = sp.cos(angle), sp.sin(angle)
    return {"x": sp.Matrix([[1, 0, 0], [0, c, s], [0, -s, c]]),
            "y": sp.Matrix([[c, 0, -s], [0, 1, 0], [s, 0, c]]),
            "z": sp.Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])}[axis]


@functools.cache
def _numeric(sequence: str):
    """Lambdified C(q), C'(q, u) and w(q, u) of one sequence."""
    steps = euler_steps(sequence, Q)
    c = compose_dcm(steps)
    c_dot = c.applyfunc(_diff_t)
    w = sp.Matrix(compose_angvel(steps, _diff_t))
    expected = (_elementary(sequence[2], Q[2]) * _elementary(sequence[1], Q[1])
                * _elementary(sequence[0], Q[0]))
    args = (*Q, *U)
    return (sp.lambdify(args, c, "numpy"), sp.lambdify(args, c_dot, "numpy"),
            sp.lambdify(args, w, "numpy"), sp.lambdify(args, expected, "numpy"))


# ---- the table itself ------------------------------------------------------------------

def test_there_are_twelve_distinct_sequences():
    assert len(EULER_SEQUENCES) == 12
    assert len(set(EULER_SEQUENCES)) == 12


def test_table_holds_six_tait_bryan_and_six_proper_euler_sequences():
    tait_bryan = [s for s in EULER_SEQUENCES if len(set(s)) == 3]
    proper = [s for s in EULER_SEQUENCES if s[0] == s[2] and s[0] != s[1]]
    assert len(tait_bryan) == 6 and len(proper) == 6
    # every admissible sequence (no axis repeated twice in a row) is present
    admissible = {a + b + c for a in "xyz" for b in "xyz" for c in "xyz" if a != b and b != c}
    assert set(EULER_SEQUENCES) == admissible


@pytest.mark.parametrize("sequence", EULER_SEQUENCES)
def test_euler_steps_follow_the_letters_of_the_sequence(sequence):
    steps = euler_steps(sequence, (1, 2, 3))
    assert [s.axis for s in steps] == [UNIT_AXES[a] for a in sequence]
    assert [s.angle for s in steps] == [1, 2, 3]


@pytest.mark.parametrize("bad", ["xxy", "xyzx", "abc", ""])
def test_euler_steps_rejects_unknown_sequences(bad):
    with pytest.raises(ValueError):
        euler_steps(bad, (1, 2, 3))


# ---- properties of every sequence --------------------------------------------------------

@pytest.mark.parametrize("sequence", EULER_SEQUENCES)
@SETTINGS
@given(q=st.tuples(angles, angles, angles), u=st.tuples(rates, rates, rates))
def test_sequence_dcm_is_a_proper_rotation_and_satisfies_poisson(sequence, q, u):
    c_f, c_dot_f, w_f, expected_f = _numeric(sequence)
    c = np.array(c_f(*q, *u), dtype=float)
    assert np.allclose(c @ c.T, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(c), 1.0, abs_tol=1e-12)
    # [v]_child = R3 R2 R1 [v]_parent: the first rotation acts first
    assert np.allclose(c, np.array(expected_f(*q, *u), dtype=float), atol=1e-12)
    # Poisson: skew(w) = -C' C^T, with w in the final (child) basis
    w = np.array(w_f(*q, *u), dtype=float).reshape(3)
    poisson = -np.array(c_dot_f(*q, *u), dtype=float) @ c.T
    wx, wy, wz = w
    assert np.allclose(poisson, [[0, -wz, wy], [wz, 0, -wx], [-wy, wx, 0]], atol=1e-10)


def test_zxz_gives_the_body_rates_of_eq_1_99():
    psi, theta, phi = (coordinate(n) for n in ("psi", "theta", "phi"))
    d = lambda f: derivative(f, 1)  # noqa: E731
    w = compose_angvel(euler_steps("zxz", (psi, theta, phi)), lambda e: sp.diff(e, t))
    expected = (d(psi) * sp.sin(theta) * sp.sin(phi) + d(theta) * sp.cos(phi),
                d(psi) * sp.sin(theta) * sp.cos(phi) - d(theta) * sp.sin(phi),
                d(psi) * sp.cos(theta) + d(phi))
    for got, want in zip(w, expected):
        assert sp.simplify(got - want) == 0


def test_zxz_dcm_matches_the_classical_matrix():
    psi, theta, phi = sp.symbols("psi theta phi", real=True)
    c = compose_dcm(euler_steps("zxz", (psi, theta, phi)))
    # the last row is the body z axis in the parent basis
    expected_row = sp.Matrix([[sp.sin(theta) * sp.sin(psi), -sp.sin(theta) * sp.cos(psi),
                               sp.cos(theta)]])
    assert sp.simplify(c[2, :] - expected_row) == sp.zeros(1, 3)


# ---- single axis rotations ---------------------------------------------------------------

unit_axes = (st.tuples(*(st.floats(-1, 1, allow_nan=False),) * 3)
             .filter(lambda v: sum(x * x for x in v) > 0.05)
             .map(lambda v: tuple(x / math.sqrt(sum(y * y for y in v)) for x in v)))


@SETTINGS
@given(axis=unit_axes, angle=angles)
def test_axis_rotation_is_orthonormal_and_leaves_its_axis_invariant(axis, angle):
    rotation = AxisRotation(tuple(sp.Float(a) for a in axis), sp.Float(angle))
    c = np.array(rotation.dcm().evalf(), dtype=float)
    u = np.array(axis)
    assert np.allclose(c @ c.T, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(c), 1.0, abs_tol=1e-12)
    assert np.allclose(c @ u, u, atol=1e-12)
    # right-hand rule: the child's basis vectors are the parent's turned by +angle about u
    # (Rodrigues), i.e. C^T v = v cos a + (u x v) sin a + u (u . v)(1 - cos a)
    v = np.array([0.3, -0.7, 0.2])
    turned = (v * math.cos(angle) + np.cross(u, v) * math.sin(angle)
              + u * (u @ v) * (1 - math.cos(angle)))
    assert np.allclose(c.T @ v, turned, atol=1e-12)


def test_rotation_about_z_maps_components_passively():
    a = sp.Symbol("a", real=True)
    c = AxisRotation(UNIT_AXES["z"], a).dcm()
    # N.x has components (cos a, -sin a, 0) in the rotated basis
    assert sp.simplify(c * sp.Matrix([1, 0, 0]) - sp.Matrix([sp.cos(a), -sp.sin(a), 0])) \
        == sp.zeros(3, 1)


@pytest.mark.parametrize("axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1),
                                  (sp.sqrt(2) / 2, sp.sqrt(2) / 2, 0)])
def test_axis_rotation_angular_velocity_is_rate_times_axis(axis):
    q = coordinate("q")
    w = AxisRotation(axis, 3 * q).angvel(lambda e: sp.diff(e, t))
    for got, a in zip(w, axis):
        assert sp.simplify(got - 3 * a * derivative(q, 1)) == 0


@SETTINGS
@given(axis=unit_axes, angle=angles, rate=rates)
def test_axis_rotation_angular_velocity_agrees_with_poisson(axis, angle, rate):
    q, u = sp.symbols("q u", real=True)
    rotation = AxisRotation(tuple(sp.Float(a) for a in axis), q)
    c = rotation.dcm()
    w = sp.Matrix(rotation.angvel(lambda e: sp.diff(e, q) * u))
    poisson = -c.diff(q) * u * c.T
    values = {q: angle, u: rate}
    assert np.allclose(np.array(skew(w).subs(values).evalf(), dtype=float),
                       np.array(poisson.subs(values).evalf(), dtype=float), atol=1e-10)


# ---- other kinds of steps ----------------------------------------------------------------

def test_fixed_dcm_has_no_rate():
    m = sp.ImmutableMatrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    step = FixedDcm(m)
    assert step.dcm() == sp.Matrix(m)
    assert step.angvel(lambda e: sp.diff(e, t)) == (0, 0, 0)


def test_explicit_dcm_computes_its_angular_velocity_by_poisson():
    q = coordinate("q")
    matrix = sp.ImmutableMatrix(AxisRotation((0, 0, 1), q).dcm())
    w = ExplicitDcm(matrix).angvel(lambda e: sp.diff(e, t))
    assert [sp.simplify(c) for c in w] == [0, 0, derivative(q, 1)]


def test_explicit_dcm_returns_a_given_angular_velocity_unchanged():
    given_w = (sp.Symbol("a"), 0, sp.Symbol("b"))
    step = ExplicitDcm(sp.ImmutableMatrix(sp.eye(3)), given_w)
    assert step.angvel(lambda e: sp.diff(e, t)) == given_w


def test_spin_direction_cosines_follow_poisson():
    w = sp.symbols("w1:4", real=True)
    step = Spin("E", w)
    c = step.dcm()
    assert c[0, 1] == sp.Function("C_E_12", real=True)(t)
    assert step.angvel(lambda e: e) == w
    rules = step.derivative_rules()
    assert len(rules) == 9
    rates = -skew(w) * c
    for i in range(3):
        for j in range(3):
            assert rules[sp.Derivative(c[i, j], t)] == rates[i, j]


# ---- helpers ------------------------------------------------------------------------------

@SETTINGS
@given(w=st.tuples(rates, rates, rates), v=st.tuples(rates, rates, rates))
def test_skew_is_the_cross_product_matrix(w, v):
    assert np.allclose(np.array(skew(w) * sp.Matrix(v), dtype=float).reshape(3),
                       np.cross(w, v), atol=1e-9)
    assert unskew(skew(w)) == tuple(w)


def test_compose_of_no_steps_is_the_identity():
    assert compose_dcm(()) == sp.eye(3)
    assert compose_angvel((), lambda e: e) == (0, 0, 0)


def test_composed_angular_velocities_add_in_the_final_basis():
    a, b = coordinate("a"), coordinate("b")
    steps = (AxisRotation((0, 0, 1), a), AxisRotation((1, 0, 0), b))
    w = compose_angvel(steps, lambda e: sp.diff(e, t))
    # w = a' z (expressed in the second basis) + b' x
    expected = (AxisRotation((1, 0, 0), b).dcm() * sp.Matrix([0, 0, derivative(a, 1)])
                + sp.Matrix([derivative(b, 1), 0, 0]))
    assert sp.simplify(sp.Matrix(w) - expected) == sp.zeros(3, 1)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@pytest.mark.parametrize("angle", [coordinate("q"), 2 * coordinate("q") - sp.Symbol("a"),
                                   sp.pi / 10, sp.Float(0.3),
                                   sp.Integer(0)])
def test_a_rotation_about_a_unit_axis_is_rodrigues_formula_exactly(axis, angle):
    u = sp.Matrix(UNIT_AXES[axis])
    c, s = sp.cos(angle), sp.sin(angle)
    rodrigues = (c * sp.eye(3) + s * skew(UNIT_AXES[axis]) + (1 - c) * (u * u.T)).T
    assert sp.srepr(AxisRotation(UNIT_AXES[axis], angle).dcm()) == sp.srepr(rodrigues)
