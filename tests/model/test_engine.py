"""The kinematics engine: direction cosines, angular velocity, transport theorem,
positions, velocities, accelerations, and the frames built by the DSL constructors."""

from __future__ import annotations

import random

import pytest
import sympy as sp

import dynsym
from dynsym.check.sampling import draw
from dynsym.model.symbols import constant, coordinate, derivative, freeze, t
from dynsym.model.vector import Vector

r, theta, phi, z = (coordinate(n) for n in ("r", "theta", "phi", "z"))
D = lambda f, n=1: derivative(f, n)  # noqa: E731


def same(a, b, points=3, seed=0) -> bool:
    """``a == b`` numerically at random values of every symbol, function and rate."""
    frozen, _ = freeze(sp.Tuple(sp.sympify(a), sp.sympify(b)))
    symbols = sorted(frozen.free_symbols, key=str)
    rng = random.Random(seed)
    for _ in range(points):
        values = {s: sp.Float(draw(s, rng)) for s in symbols}    # signed, 0.1 to 10
        x, y = (complex(sp.N(e.xreplace(values))) for e in frozen)
        if abs(x - y) > 1e-9 * (1 + abs(x)):
            return False
    return True


def same_vector(k, u, v, frame) -> bool:
    return all(same(a, b) for a, b in zip(k.express(u, frame), k.express(v, frame)))


def zero_vector(k, v, frame) -> bool:
    return all(same(c, 0) for c in k.express(v, frame))


@pytest.fixture(scope="module")
def chain():
    return dynsym.parse("""
constants a, b
coordinates q1, q2, q3, s
frame N
frame A = rotate(N, z, q1)
frame B = rotate(A, x, q2)
frame C = rotate(B, y, q3)
frame D = rotate(N, y, q2)
point O
point Q = O + a*A.x
point P = Q + s*B.y + b*C.z
""")


# ---- direction cosines -----------------------------------------------------------------------

def test_dcm_of_a_frame_and_its_inverse(chain):
    k = chain.kinematics
    for child, parent in (("A", "N"), ("C", "N"), ("C", "D"), ("D", "B")):
        product = k.dcm(child, parent) * k.dcm(parent, child)
        assert all(same(x, y) for x, y in zip(product, sp.eye(3)))
    assert k.dcm("N", "N") == sp.eye(3)


def test_dcm_chains_through_intermediate_frames(chain):
    k = chain.kinematics
    chained = k.dcm("C", "B") * k.dcm("B", "A") * k.dcm("A", "N")
    assert all(same(x, y) for x, y in zip(k.dcm("C", "N"), chained))
    # across branches of the tree: C -> N -> D
    assert all(same(x, y) for x, y in zip(k.dcm("C", "D"), k.dcm("C", "N") * k.dcm("N", "D")))


def test_dcm_entries_are_direction_cosines(chain):
    k = chain.kinematics
    c = k.dcm("A", "N")
    q1 = coordinate("q1")
    # C_ij = a_i . n_j
    assert c[0, 0] == sp.cos(q1) and c[0, 1] == sp.sin(q1) and c[1, 0] == -sp.sin(q1)
    assert k.dot(Vector.unit("A", "x"), Vector.unit("N", "y")) == sp.sin(q1)


def test_results_are_memoized(chain):
    k = chain.kinematics
    assert k.dcm("C", "D") is k.dcm("C", "D")
    assert k.vel("P", "N") is k.vel("P", "N")


# ---- angular velocity --------------------------------------------------------------------------

def test_angular_velocity_addition_rule(chain):
    k = chain.kinematics
    total = k.angvel("C", "A") + k.angvel("A", "N")
    assert same_vector(k, k.angvel("C", "N"), total, "N")
    assert same_vector(k, k.angvel("N", "C"), -k.angvel("C", "N"), "C")
    assert k.angvel("B", "B").is_zero
    # w_C/D = w_C/N - w_D/N for frames on different branches
    assert same_vector(k, k.angvel("C", "D"), k.angvel("C", "N") - k.angvel("D", "N"), "N")


def test_simple_angular_velocities(chain):
    k = chain.kinematics
    q1, q2 = coordinate("q1"), coordinate("q2")
    assert k.express(k.angvel("A", "N"), "N") == (0, 0, D(q1))
    w = k.express(k.angvel("B", "N"), "A")
    assert all(same(x, y) for x, y in zip(w, (D(q2), 0, D(q1))))


def test_angular_acceleration_is_the_same_in_both_frames(chain):
    k = chain.kinematics
    w = k.angvel("C", "N")
    assert same_vector(k, k.dt(w, "N"), k.dt(w, "C"), "N")
    assert same_vector(k, k.angacc("C", "N"), k.dt(w, "N"), "C")


# ---- vector algebra and derivatives ---------------------------------------------------------

def test_dot_cross_and_magnitude_across_frames(chain):
    k = chain.kinematics
    u = Vector.unit("A", "x") * 3 + Vector.unit("C", "z")
    v = Vector.unit("B", "y") - Vector.unit("N", "z") * 2
    un, vn = (sp.Matrix(k.express(x, "N")) for x in (u, v))
    assert same(k.dot(u, v), un.dot(vn))
    assert all(same(x, y) for x, y in zip(k.express(k.cross(u, v), "N"), un.cross(vn)))
    assert same(k.magnitude(u) ** 2, un.dot(un))
    assert k.cross(u, u).parts == () or zero_vector(k, k.cross(u, u), "N")
    assert k.dot(Vector(), Vector()) == 0


def test_transport_theorem(chain):
    k = chain.kinematics
    s, q3 = coordinate("s"), coordinate("q3")
    v = Vector.unit("B", "x") * s ** 2 + Vector.unit("C", "y") * sp.sin(q3) + Vector.unit("N", "z") * t
    for moving in ("A", "B", "C", "D"):
        rhs = k.dt(v, moving) + k.cross(k.angvel(moving, "N"), v)
        assert same_vector(k, k.dt(v, "N"), rhs, "N")


def test_higher_order_vector_derivatives(chain):
    k = chain.kinematics
    v = Vector.unit("C", "x")
    assert same_vector(k, k.dt(v, "N", 2), k.dt(k.dt(v, "N"), "N"), "N")
    assert k.dt(v, "C").is_zero


def test_diff_t_is_the_total_time_derivative(chain):
    k = chain.kinematics
    s = coordinate("s")
    assert k.diff_t(s ** 2 * t) == 2 * s * D(s) * t + s ** 2


# ---- points -----------------------------------------------------------------------------------

def test_positions_between_points(chain):
    k = chain.kinematics
    a, b = constant("a"), constant("b")
    s = coordinate("s")
    expected = Vector.unit("A", "x") * a + Vector.unit("B", "y") * s + Vector.unit("C", "z") * b
    assert same_vector(k, k.pos("P"), expected, "N")
    assert same_vector(k, k.pos("P", "Q"), expected - Vector.unit("A", "x") * a, "N")
    assert same_vector(k, k.pos("Q", "P"), -(expected - Vector.unit("A", "x") * a), "N")
    assert k.pos("O").is_zero


def test_velocity_and_acceleration_are_derivatives_of_position(chain):
    k = chain.kinematics
    assert same_vector(k, k.vel("P", "N"), k.dt(k.pos("P"), "N"), "N")
    assert same_vector(k, k.acc("P", "N"), k.dt(k.pos("P"), "N", 2), "N")
    assert k.vel("O", "N").is_zero


def test_velocity_relative_to_a_moving_frame_uses_its_origin():
    m = dynsym.parse("""
constants a
coordinates q, s
frame N
point O
point Q = O + s*N.x
frame A = rotate(N, z, q) origin Q
point P = Q + a*A.y
""")
    k = m.kinematics
    assert k.vel("P", "A").is_zero or zero_vector(k, k.vel("P", "A"), "A")
    assert k.vel("Q", "A").is_zero
    # v_P/N = v_Q/N + w x r_QP
    q = coordinate("q")
    expected = Vector.unit("N", "x") * D(coordinate("s")) + \
        Vector.unit("A", "x") * (-constant("a") * D(q))
    assert same_vector(k, k.vel("P", "N"), expected, "N")


def test_rotating_arm_velocity_and_acceleration():
    m = dynsym.parse("constants l\ncoordinates q\nframe N\nframe A = rotate(N, z, q)\n"
                     "point O\npoint P = O + l*A.x")
    k, l, q = m.kinematics, constant("l"), coordinate("q")
    assert k.express(k.vel("P", "N"), "A") == (0, l * D(q), 0)
    acc = k.express(k.acc("P", "N"), "A")
    assert all(same(x, y) for x, y in zip(acc, (-l * D(q) ** 2, l * D(q, 2), 0)))


# ---- frames given by their angular velocity ------------------------------------------------

def test_spin_frame_second_derivative_identity_of_example_1_1():
    m = dynsym.parse("functions A, w1, w2, w3\nframe N\n"
                     "frame E = spin(N, w1*E.x + w2*E.y + w3*E.z)\nvector V = A*E.x")
    k = m.kinematics
    w1, w2, w3, A = (coordinate(n) for n in ("w1", "w2", "w3", "A"))
    assert k.express(k.angvel("E", "N"), "E") == (w1, w2, w3)
    V = m.vector("V").value
    w = k.angvel("E", "N")
    e_a = Vector.unit("E", "x")
    expected = (e_a * D(A, 2) + k.cross(w, e_a * D(A)) * 2 + k.cross(k.angacc("E", "N"), V)
                + k.cross(w, k.cross(w, V)))
    got, want = k.express(k.dt(V, "N", 2), "E"), k.express(expected, "E")
    assert [sp.simplify(x - y) for x, y in zip(got, want)] == [0, 0, 0]


def test_spin_direction_cosines_obey_poisson():
    m = dynsym.parse("functions w\nframe N\nframe E = spin(N, w*E.z)")
    k = m.kinematics
    # d/dt of E.x seen in N is w E.y
    assert k.express(k.dt(Vector.unit("E", "x"), "N"), "E") == (0, coordinate("w"), 0)
    c = k.dcm("E", "N")
    assert k.diff_t(c[0, 0]) == coordinate("w") * c[1, 0]


def test_spin_angular_velocity_may_be_given_in_the_parent_basis():
    """About an axis that turns (a part along E.x, a part along N.z): the parent's part is
    carried by the unknown direction cosines."""
    m = dynsym.parse("functions w, u\nframe N\nframe E = spin(N, w*N.z + u*E.x)")
    k = m.kinematics
    c = k.dcm("E", "N")
    got = k.express(k.angvel("E", "N"), "E")
    assert list(got) == list(c * sp.Matrix([0, 0, coordinate("w")])
                             + sp.Matrix([coordinate("u"), 0, 0]))


def test_spin_about_a_fixed_axis_at_a_prescribed_rate_has_that_angular_velocity():
    m = dynsym.parse("functions w\nframe N\nframe E = spin(N, w*N.z)")
    k = m.kinematics
    assert k.express(k.angvel("E", "N"), "E") == (0, 0, coordinate("w"))


# ---- cylindrical and spherical frames ------------------------------------------------------------

@pytest.fixture(scope="module")
def curvilinear():
    return dynsym.parse("""
coordinates r, theta, phi, z
frame N
frame C = cylindrical(N, theta)
frame S = spherical(N, theta, phi)
point O
point Pc = O + r*C.R + z*C.z
point Ps = O + r*S.r
""")


def test_cylindrical_velocity_and_acceleration_eqs_1_21_1_23(curvilinear):
    k = curvilinear.kinematics
    v = k.express(k.vel("Pc", "N"), "C")
    assert all(same(x, y) for x, y in zip(v, (D(r), r * D(theta), D(z))))
    a = k.express(k.acc("Pc", "N"), "C")
    expected = (D(r, 2) - r * D(theta) ** 2, r * D(theta, 2) + 2 * D(r) * D(theta), D(z, 2))
    assert all(same(x, y) for x, y in zip(a, expected))


def test_spherical_unit_vectors(curvilinear):
    k = curvilinear.kinematics
    e_r = k.express(Vector.unit("S", "x"), "N")
    assert all(same(x, y) for x, y in zip(e_r, (sp.sin(phi) * sp.cos(theta),
                                                sp.sin(phi) * sp.sin(theta), sp.cos(phi))))
    e_phi = k.express(Vector.unit("S", "y"), "N")
    assert all(same(x, y) for x, y in zip(e_phi, (sp.cos(phi) * sp.cos(theta),
                                                  sp.cos(phi) * sp.sin(theta), -sp.sin(phi))))
    # e_r x e_phi = e_theta (a right-handed triad)
    cross = k.cross(Vector.unit("S", "x"), Vector.unit("S", "y"))
    assert same_vector(k, cross, Vector.unit("S", "z"), "N")
    e_theta = k.express(Vector.unit("S", "z"), "N")
    assert all(same(x, y) for x, y in zip(e_theta, (-sp.sin(theta), sp.cos(theta), 0)))


def test_spherical_angular_velocity_eq_1_26(curvilinear):
    k = curvilinear.kinematics
    w = k.express(k.angvel("S", "N"), "S")
    expected = (D(theta) * sp.cos(phi), -D(theta) * sp.sin(phi), D(phi))
    assert [sp.simplify(x - y) for x, y in zip(w, expected)] == [0, 0, 0]


def test_spherical_velocity_eq_1_28(curvilinear):
    k = curvilinear.kinematics
    v = k.express(k.vel("Ps", "N"), "S")
    expected = (D(r), r * D(phi), r * D(theta) * sp.sin(phi))
    assert [sp.simplify(x - y) for x, y in zip(v, expected)] == [0, 0, 0]


def test_spherical_acceleration_eq_1_30(curvilinear):
    k = curvilinear.kinematics
    a = k.express(k.acc("Ps", "N"), "S")
    expected = (
        D(r, 2) - r * D(phi) ** 2 - r * D(theta) ** 2 * sp.sin(phi) ** 2,
        r * D(phi, 2) + 2 * D(r) * D(phi) - r * D(theta) ** 2 * sp.sin(phi) * sp.cos(phi),
        r * D(theta, 2) * sp.sin(phi) + 2 * D(r) * D(theta) * sp.sin(phi)
        + 2 * r * D(phi) * D(theta) * sp.cos(phi))
    assert [sp.simplify(x - y) for x, y in zip(a, expected)] == [0, 0, 0]


def test_euler_frame_from_the_dsl_matches_the_orientation_table():
    from dynsym.model.orientation import compose_dcm, euler_steps
    m = dynsym.parse("coordinates a, b, c\nframe N\nframe E = euler(N, yzx, a, b, c)")
    angles = [coordinate(n) for n in "abc"]
    assert m.kinematics.dcm("E", "N") == compose_dcm(euler_steps("yzx", angles))


def test_rotation_about_a_fixed_oblique_axis():
    m = dynsym.parse("coordinates q\nframe N\nframe A = rotate(N, (N.x + N.y)/sqrt(2), q)")
    k = m.kinematics
    axis = Vector.from_components("N", [1, 1, 0]) / sp.sqrt(2)
    # the axis has the same components in both frames
    assert all(same(x, y) for x, y in zip(k.express(axis, "A"), k.express(axis, "N")))
    w = k.express(k.angvel("A", "N"), "N")
    assert all(same(x, y) for x, y in zip(w, (D(coordinate("q")) / sp.sqrt(2),) * 2 + (0,)))


def test_the_numeric_comparison_helper_is_not_vacuous():
    assert same(sp.sin(theta) ** 2 + sp.cos(theta) ** 2, 1)
    assert not same(sp.sin(theta), sp.cos(theta))
    assert not same(D(theta), D(theta, 2))
