"""Inertia tensors: the table of shapes as data, the parallel-axis theorem, inclined axes,
principal moments and the sign convention of the products of inertia (the seed's
appendices B-G)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import dynsym
from dynsym.kinetics.inertia import (AXIS_INDEX, SHAPES, parallel_axis, principal, rotate_axes,
                                     tensor)

SETTINGS = settings(max_examples=30, deadline=None)

positive = st.fractions(min_value=sp.Rational(1, 10), max_value=10).map(sp.Rational)
coordinate_values = st.fractions(min_value=-5, max_value=5).map(sp.Rational)
axes = st.sampled_from([None, "x", "y", "z"])
AXISYMMETRIC = sorted(name for name, shape in SHAPES.items() if shape.axis)


def _central(shape_name, data):
    shape = SHAPES[shape_name]
    mass = data.draw(positive, label="mass")
    dims = tuple(data.draw(positive, label=d) for d in shape.dims)
    axis = data.draw(axes, label="axis") if shape.axis else None
    return shape, mass, dims, axis, shape.tensor(mass, dims, axis)


def _point_masses_tensor(masses, about=(0, 0, 0)):
    """``sum m (|r|^2 E - r r^T)`` with ``r`` from ``about``: the definition (B.1, F.4)."""
    total = sp.zeros(3)
    for m, *position in masses:
        r = sp.Matrix(position) - sp.Matrix(about)
        total += m * ((r.T * r)[0] * sp.eye(3) - r * r.T)
    return total


# ---- the table of shapes ---------------------------------------------------------------------

def test_the_table_lists_the_readme_shapes():
    assert set(SHAPES) == {"rod", "disc", "ring", "cylinder", "cone", "sphere", "shell",
                           "box", "plate"}
    for name, shape in SHAPES.items():
        assert shape.name == name and shape.doc
        assert shape.axis in (None, "x", "y", "z")


@SETTINGS
@given(data=st.data())
@pytest.mark.parametrize("name", sorted(SHAPES))
def test_every_shape_is_positive_semidefinite_and_symmetric(name, data):
    *_, inertia = _central(name, data)
    assert inertia == inertia.T
    assert all(e >= 0 for e in inertia.eigenvals(multiple=True))


@SETTINGS
@given(data=st.data())
@pytest.mark.parametrize("name", sorted(SHAPES))
def test_every_shape_satisfies_the_triangle_inequalities(name, data):
    *_, inertia = _central(name, data)
    moments = inertia.eigenvals(multiple=True)
    assert len(moments) == 3
    for i in range(3):
        others = [moments[j] for j in range(3) if j != i]
        assert sum(others) >= moments[i]


@SETTINGS
@given(data=st.data())
@pytest.mark.parametrize("name, normal", [("plate", "z"), ("disc", None), ("ring", None)])
def test_plane_shapes_obey_the_perpendicular_axis_theorem(name, normal, data):
    """For a lamina, the moment about the normal is the sum of the two in its plane."""
    shape, _, _, axis, inertia = _central(name, data)
    normal = normal or axis or shape.axis
    n = AXIS_INDEX[normal]
    in_plane = [inertia[i, i] for i in range(3) if i != n]
    assert inertia[n, n] == sum(in_plane)


@SETTINGS
@given(mass=positive, length=positive, axis=st.sampled_from(["x", "y", "z"]))
def test_a_rod_has_no_moment_about_its_own_axis(mass, length, axis):
    inertia = SHAPES["rod"].tensor(mass, (length,), axis)
    i = AXIS_INDEX[axis]
    assert inertia[i, i] == 0
    assert [inertia[j, j] for j in range(3) if j != i] == [mass * length**2 / 12] * 2


@SETTINGS
@given(data=st.data(), axis=st.sampled_from(["x", "y", "z"]))
@pytest.mark.parametrize("name", AXISYMMETRIC)
def test_the_axis_argument_moves_the_symmetry_axis(name, data, axis):
    shape = SHAPES[name]
    mass = data.draw(positive)
    dims = tuple(data.draw(positive) for _ in shape.dims)
    default = shape.tensor(mass, dims)
    moved = shape.tensor(mass, dims, axis)
    d, a = AXIS_INDEX[shape.axis], AXIS_INDEX[axis]
    assert moved[a, a] == default[d, d]                      # the axial moment moves
    transverse = default[(d + 1) % 3, (d + 1) % 3]
    assert [moved[j, j] for j in range(3) if j != a] == [transverse, transverse]
    assert moved.is_diagonal()
    assert sorted(moved.diagonal()) == sorted(default.diagonal())


def test_the_default_axes():
    assert {n: s.axis for n, s in SHAPES.items()} == {
        "rod": "x", "disc": "z", "ring": "z", "cylinder": "z", "cone": "z", "sphere": None,
        "shell": None, "box": None, "plate": None}


def test_the_axis_argument_in_the_dsl():
    model = dynsym.parse("constants m, l, r\nframe N\npoint O\n"
                         "body a: frame N, center O, mass m, inertia rod(l, y)\n"
                         "point Q = O + N.x\n"
                         "body b: frame N, center Q, mass m, inertia disc(r, x)")
    m, l, r = (sp.Symbol(n, real=True) for n in "mlr")
    assert model.body("a").inertia == sp.diag(m * l**2 / 12, 0, m * l**2 / 12)
    assert model.body("b").inertia == sp.diag(m * r**2 / 2, m * r**2 / 4, m * r**2 / 4)


# The shapes' moments from their definition: integrals of (y^2 + z^2) dm etc. over the
# body, with a uniform density (per length, area or volume).
m_, a_, b_, c_, r_, h_ = sp.symbols("m a b c r h", positive=True)
x_, y_, z_, rho_, th_, ph_ = sp.symbols("x y z rho theta phi", real=True)


def _moments_by_integration(points, measure, limits):
    """``(Ixx, Iyy, Izz)`` of a uniform body: ``points`` are (x, y, z) of the parameters,
    ``measure`` the element of length/area/volume, integrated over ``limits``."""
    def integral(f):
        return sp.integrate(f * measure, *limits)
    total = integral(1)
    x, y, z = points
    return [sp.simplify(m_ * integral(e) / total) for e in (y**2 + z**2, x**2 + z**2,
                                                           x**2 + y**2)]


INTEGRALS = {
    "rod": ((a_,), ((x_, 0, 0), 1, [(x_, -a_ / 2, a_ / 2)])),
    "plate": ((a_, b_), ((x_, y_, 0), 1, [(x_, -a_ / 2, a_ / 2), (y_, -b_ / 2, b_ / 2)])),
    "box": ((a_, b_, c_), ((x_, y_, z_), 1, [(x_, -a_ / 2, a_ / 2), (y_, -b_ / 2, b_ / 2),
                                             (z_, -c_ / 2, c_ / 2)])),
    "disc": ((r_,), ((rho_ * sp.cos(th_), rho_ * sp.sin(th_), 0), rho_,
                     [(rho_, 0, r_), (th_, 0, 2 * sp.pi)])),
    "ring": ((r_,), ((r_ * sp.cos(th_), r_ * sp.sin(th_), 0), r_, [(th_, 0, 2 * sp.pi)])),
    "cylinder": ((r_, h_), ((rho_ * sp.cos(th_), rho_ * sp.sin(th_), z_), rho_,
                            [(rho_, 0, r_), (th_, 0, 2 * sp.pi), (z_, -h_ / 2, h_ / 2)])),
    # the mass centre h/4 above the base: the apex at z = 3h/4
    "cone": ((r_, h_), ((rho_ * sp.cos(th_), rho_ * sp.sin(th_), z_), rho_,
                        [(rho_, 0, r_ * (3 * h_ / 4 - z_) / h_), (th_, 0, 2 * sp.pi),
                         (z_, -h_ / 4, 3 * h_ / 4)])),
    "sphere": ((r_,), ((rho_ * sp.sin(ph_) * sp.cos(th_), rho_ * sp.sin(ph_) * sp.sin(th_),
                        rho_ * sp.cos(ph_)), rho_**2 * sp.sin(ph_),
                       [(rho_, 0, r_), (ph_, 0, sp.pi), (th_, 0, 2 * sp.pi)])),
    "shell": ((r_,), ((r_ * sp.sin(ph_) * sp.cos(th_), r_ * sp.sin(ph_) * sp.sin(th_),
                       r_ * sp.cos(ph_)), r_**2 * sp.sin(ph_),
                      [(ph_, 0, sp.pi), (th_, 0, 2 * sp.pi)])),
}


@pytest.mark.parametrize("name", sorted(INTEGRALS))
def test_every_shape_against_its_defining_integral(name):
    """The default axes: the rod along x, the disc, ring and cylinder about z."""
    assert set(INTEGRALS) == set(SHAPES)
    dims, (points, measure, limits) = INTEGRALS[name]
    expected = _moments_by_integration(points, measure, limits)
    inertia = SHAPES[name].tensor(m_, dims)
    assert inertia.is_diagonal()
    assert [sp.simplify(e) for e in inertia.diagonal()] == expected


# ---- parallel axes -----------------------------------------------------------------------------

point_mass = st.tuples(positive, coordinate_values, coordinate_values, coordinate_values)


@SETTINGS
@given(masses=st.lists(point_mass, min_size=1, max_size=5),
       about=st.tuples(coordinate_values, coordinate_values, coordinate_values))
def test_parallel_axis_against_direct_summation(masses, about):
    total = sum(m for m, *_ in masses)
    centre = sum((m * sp.Matrix(p) for m, *p in masses), sp.zeros(3, 1)) / total
    central = _point_masses_tensor(masses, centre)
    direct = _point_masses_tensor(masses, about)
    offset = sp.Matrix(about) - centre
    assert parallel_axis(central, total, offset) == direct
    assert parallel_axis(central, total, -offset) == direct   # only d d^T and |d|^2 enter
    assert parallel_axis(central, total, (0, 0, 0)) == central


def test_parallel_axis_of_a_rod_about_its_end():
    m, l = sp.symbols("m l", positive=True)
    end = parallel_axis(SHAPES["rod"].tensor(m, (l,)), m, (l / 2, 0, 0))
    assert end == sp.diag(0, m * l**2 / 3, m * l**2 / 3)


# ---- inclined axes -------------------------------------------------------------------------------

angle = st.floats(min_value=-math.pi, max_value=math.pi, allow_nan=False)


def _rotation(a, b, c) -> np.ndarray:
    """Direction cosines of axes turned by ``a`` about z, ``b`` about x, ``c`` about y."""
    def about(i, q):
        m = np.eye(3)
        j, k = [n for n in range(3) if n != i]
        m[j, j] = m[k, k] = math.cos(q)
        m[j, k], m[k, j] = math.sin(q), -math.sin(q)
        return m
    return about(1, c) @ about(0, b) @ about(2, a)


@SETTINGS
@given(masses=st.lists(point_mass, min_size=1, max_size=4), a=angle, b=angle, c=angle)
def test_rotate_axes_keeps_the_trace_and_the_eigenvalues(masses, a, b, c):
    inertia = _point_masses_tensor(masses)
    L = _rotation(a, b, c)
    assert np.allclose(L @ L.T, np.eye(3))
    turned = np.array(rotate_axes(inertia, sp.Matrix(L)).tolist(), dtype=float)
    original = np.array(inertia.tolist(), dtype=float)
    scale = 1 + np.abs(original).max()
    assert abs(np.trace(turned) - np.trace(original)) < 1e-9 * scale
    assert np.allclose(np.linalg.eigvalsh(turned), np.linalg.eigvalsh(original),
                       atol=1e-9 * scale)
    assert np.allclose(turned, turned.T, atol=1e-9 * scale)


def test_rotate_axes_rows_are_the_new_axes():
    """Row i of the directions is new axis i in old components: I'_11 = e1' . I e1'."""
    q = sp.Symbol("q", real=True)
    inertia = tensor(*sp.symbols("A B C D E F", real=True))
    L = sp.Matrix([[sp.cos(q), sp.sin(q), 0], [-sp.sin(q), sp.cos(q), 0], [0, 0, 1]])
    turned = rotate_axes(inertia, L)
    for i in range(3):
        e = L[i, :].T
        assert sp.expand(turned[i, i] - (e.T * inertia * e)[0]) == 0
    # a quarter turn about z swaps the x and y moments and negates the xy product
    quarter = rotate_axes(tensor(1, 2, 3, sp.Rational(1, 2)),
                          sp.Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 1]]))
    assert quarter == tensor(2, 1, 3, -sp.Rational(1, 2))


# ---- principal moments -----------------------------------------------------------------------------

def test_cube_about_its_corner():
    """M s^2 (1/6, 11/12, 11/12), the first about the body diagonal (the seed's G)."""
    M, s = sp.symbols("M s", positive=True)
    corner = parallel_axis(SHAPES["box"].tensor(M, (s, s, s)), M, (s / 2, s / 2, s / 2))
    assert corner == M * s**2 * sp.Matrix([[sp.Rational(2, 3), -sp.Rational(1, 4),
                                            -sp.Rational(1, 4)],
                                           [-sp.Rational(1, 4), sp.Rational(2, 3),
                                            -sp.Rational(1, 4)],
                                           [-sp.Rational(1, 4), -sp.Rational(1, 4),
                                            sp.Rational(2, 3)]])
    moments, axes = principal(corner)
    assert [sp.simplify(e / (M * s**2)) for e in moments] == [
        sp.Rational(1, 6), sp.Rational(11, 12), sp.Rational(11, 12)]
    diagonal = sp.Matrix([[1, 1, 1]]) / sp.sqrt(3)
    assert sp.simplify(abs((axes[0, :] * diagonal.T)[0])) == 1
    assert sp.simplify(axes * axes.T) == sp.eye(3)
    assert sp.simplify(axes * corner * axes.T - sp.diag(*moments)) == sp.zeros(3)


def test_principal_of_a_numeric_tensor_is_ascending():
    moments, axes = principal(tensor(3, 1, 2))
    assert moments == [1, 2, 3]
    assert axes == sp.Matrix([[0, 1, 0], [0, 0, 1], [1, 0, 0]])


def test_symbolic_principal_moments_are_ascending_with_their_axes():
    """A plate a x b about its corner: the moment about the normal, the sum of the other
    two, came first (sympy's order, not sorted: the key was 0 for every symbolic moment);
    each axis diagonalizes the tensor with its moment, at random sizes."""
    m, a, b = sp.symbols("m a b", positive=True)
    corner = parallel_axis(SHAPES["plate"].tensor(m, (a, b)), m, (a / 2, b / 2, 0))
    moments, axes = principal(corner)
    assert sp.simplify(moments[2] - m * (a**2 + b**2) / 3) == 0
    rng = np.random.default_rng(8)
    for _ in range(4):
        point = {m: rng.uniform(0.5, 2), a: rng.uniform(0.5, 2), b: rng.uniform(0.5, 2)}
        values = [float(e.xreplace(point)) for e in moments]
        assert values == sorted(values)
        L = np.array(axes.xreplace(point).evalf().tolist(), dtype=float)
        I = np.array(corner.xreplace(point).tolist(), dtype=float)
        assert np.allclose(L @ I @ L.T, np.diag(values), atol=1e-12)


def _cayley(a, b, c) -> sp.Matrix:
    """A rational rotation: ``(E - S)(E + S)^-1`` for the skew matrix ``S`` of (a, b, c)."""
    S = sp.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])
    return (sp.eye(3) - S) * (sp.eye(3) + S).inv()


small = st.fractions(min_value=-3, max_value=3, max_denominator=4).map(sp.Rational)
moment = st.sampled_from([sp.Integer(1), sp.Integer(2), sp.Rational(5, 2), sp.Integer(3)])


@SETTINGS
@given(moments=st.tuples(moment, moment, moment), a=small, b=small, c=small)
def test_principal_moments_and_axes_of_an_inclined_tensor(moments, a, b, c):
    """``I = Q^T diag(I1, I2, I3) Q``: principal() finds the moments (ascending, repeated
    ones included) and orthonormal axes that diagonalize ``I``."""
    Q = _cayley(a, b, c)
    assert Q * Q.T == sp.eye(3)
    inertia = Q.T * sp.diag(*moments) * Q
    found, axes = principal(inertia)
    assert found == sorted(moments)
    assert sp.simplify(axes * axes.T) == sp.eye(3)
    assert sp.simplify(axes * inertia * axes.T) == sp.diag(*found)


FLOAT_TENSORS = [
    # a point mass 0.1 at (1, 1, 1): moments 0, 0.3, 0.3
    pytest.param((0.2, 0.2, 0.2, 0.1, 0.1, 0.1), id="point-mass-on-the-diagonal"),
    # a point mass 0.1 at (1, 2, 2): moments 0, 0.9, 0.9
    pytest.param((0.8, 0.5, 0.5, 0.2, 0.4, 0.2), id="point-mass-off-the-diagonal"),
    # the moments 0, 0.75, 0.75
    pytest.param((0.5, 0.5, 0.5, 0.25, 0.25, 0.25), id="repeated-moment"),
]


@pytest.mark.parametrize("values", FLOAT_TENSORS)
def test_principal_of_a_float_tensor(values):
    inertia = tensor(*(sp.Float(v) for v in values))
    moments, axes = principal(inertia)
    found = [complex(e) for e in moments]
    assert all(abs(z.imag) < 1e-12 for z in found)
    found = [z.real for z in found]
    expected = np.linalg.eigvalsh(np.array(inertia.tolist(), dtype=float))
    assert np.allclose(found, expected)
    L = np.array(axes.evalf().tolist(), dtype=complex).real
    I = np.array(inertia.tolist(), dtype=float)
    assert np.allclose(L @ L.T, np.eye(3), atol=1e-9)
    assert np.allclose(L @ I @ L.T, np.diag(found), atol=1e-9)


# ---- the sign of the products ------------------------------------------------------------------------

def test_tensor_enters_the_products_negated():
    ixx, iyy, izz, ixy, iyz, izx = sp.symbols("Ixx Iyy Izz Ixy Iyz Izx", real=True)
    assert tensor(ixx, iyy, izz, ixy, iyz, izx) == sp.Matrix([[ixx, -ixy, -izx],
                                                              [-ixy, iyy, -iyz],
                                                              [-izx, -iyz, izz]])
    assert tensor(ixx, iyy, izz) == sp.diag(ixx, iyy, izz)


@SETTINGS
@given(masses=st.lists(point_mass, min_size=1, max_size=4))
def test_products_are_integrals_of_x_y_dm(masses):
    """With ``Ixy = sum(m x y)`` (B.1), tensor() gives the tensor of the definition."""
    def total(f):
        return sum((m * f(x, y, z) for m, x, y, z in masses), sp.Integer(0))
    built = tensor(total(lambda x, y, z: y**2 + z**2), total(lambda x, y, z: x**2 + z**2),
                   total(lambda x, y, z: x**2 + y**2), total(lambda x, y, z: x * y),
                   total(lambda x, y, z: y * z), total(lambda x, y, z: z * x))
    assert built == _point_masses_tensor(masses)


def test_six_values_in_the_dsl_are_moments_then_positive_products():
    model = dynsym.parse("frame N\npoint O\n"
                         "body b: frame N, center O, mass 1, inertia 4, 5, 6, 1, 1/2, 1/4")
    half, quarter = sp.Rational(1, 2), sp.Rational(1, 4)
    assert model.body("b").inertia == sp.Matrix([[4, -1, -quarter], [-1, 5, -half],
                                                 [-quarter, -half, 6]])
