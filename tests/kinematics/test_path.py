"""Path (normal-tangential) coordinates: speed, Frenet triad, curvature, torsion."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.kinematics import path
from dynsym.model.symbols import constant

a, b, W, R = (constant(n, "positive") for n in ("a", "b", "W", "R"))
t = dynsym.model.symbols.t


@pytest.fixture(scope="module")
def model():
    return dynsym.parse("""
constants a > 0, b > 0, W > 0, R > 0
frame N
point O
point H = O + a*cos(W*t)*N.x + a*sin(W*t)*N.y + b*t*N.z
point C = O + R*cos(W*t)*N.x + R*sin(W*t)*N.y
point F = O + (t^5/5 + 2*t)*N.x + 3*t^2*N.y - t^6/3*N.z
frame T = path(H, N)
""")


def zero(expr) -> bool:
    return sp.simplify(expr) == 0


def components(model, vector, frame="N"):
    return [sp.simplify(c) for c in model.kinematics.express(vector, frame)]


def test_circle_has_curvature_one_over_radius(model):
    k = model.kinematics
    assert zero(path.curvature(k, "C", "N") - 1 / R)
    assert zero(path.radius_of_curvature(k, "C", "N") - R)
    assert zero(path.torsion(k, "C", "N"))
    assert zero(path.speed(k, "C", "N") - R * W)
    assert zero(path.tangential_acc(k, "C", "N"))


def test_circle_normal_points_to_the_centre(model):
    k = model.kinematics
    assert components(model, path.normal(k, "C", "N")) == [-sp.cos(W * t), -sp.sin(W * t), 0]
    assert components(model, path.binormal(k, "C", "N")) == [0, 0, 1]
    assert components(model, path.tangent(k, "C", "N")) == [-sp.sin(W * t), sp.cos(W * t), 0]


def test_helix_speed_curvature_and_torsion(model):
    k = model.kinematics
    # r = (a cos Wt, a sin Wt, b t): v = (-aW sin, aW cos, b), a = -aW^2 (cos, sin, 0),
    # v x a = (abW^2 sin, -abW^2 cos, a^2 W^3), jerk = aW^3 (sin, -cos, 0)
    # kappa = |v x a|/|v|^3 = a W^2/(a^2 W^2 + b^2)
    # tau = (v x a).jerk/|v x a|^2 = a^2 b W^5/(a^2 W^4 (a^2 W^2 + b^2)) = b W/(a^2 W^2 + b^2)
    assert zero(path.speed(k, "H", "N") - sp.sqrt(a ** 2 * W ** 2 + b ** 2))
    assert zero(path.tangential_acc(k, "H", "N"))
    assert zero(path.curvature(k, "H", "N") - a * W ** 2 / (a ** 2 * W ** 2 + b ** 2))
    assert zero(path.radius_of_curvature(k, "H", "N") - (a ** 2 * W ** 2 + b ** 2) / (a * W ** 2))
    assert zero(path.torsion(k, "H", "N") - b * W / (a ** 2 * W ** 2 + b ** 2))


def test_helix_frenet_triad(model):
    k = model.kinematics
    speed = sp.sqrt(a ** 2 * W ** 2 + b ** 2)
    e_t = components(model, path.tangent(k, "H", "N"))
    assert [zero(x - y) for x, y in zip(e_t, (-a * W * sp.sin(W * t) / speed,
                                               a * W * sp.cos(W * t) / speed, b / speed))] \
        == [True] * 3
    assert components(model, path.normal(k, "H", "N")) == [-sp.cos(W * t), -sp.sin(W * t), 0]
    e_b = components(model, path.binormal(k, "H", "N"))
    assert [zero(x - y) for x, y in zip(e_b, (b * sp.sin(W * t) / speed,
                                               -b * sp.cos(W * t) / speed, a * W / speed))] \
        == [True] * 3


@pytest.mark.parametrize("point", ["H", "C", "F"])
def test_frenet_triad_is_orthonormal_and_right_handed(model, point):
    k = model.kinematics
    e_t, e_n, e_b = (f(k, point, "N") for f in (path.tangent, path.normal, path.binormal))
    values = {t: sp.Rational(7, 10), a: 2, b: 3, W: sp.Rational(3, 2), R: 5}
    num = lambda e: float(sp.N(sp.sympify(e).xreplace(values)))  # noqa: E731
    assert abs(num(k.dot(e_t, e_n))) < 1e-12            # the normal is perpendicular
    assert abs(num(k.dot(e_b, e_t))) < 1e-12
    assert abs(num(k.dot(e_b, e_n))) < 1e-12
    for e in (e_t, e_n, e_b):
        assert abs(num(k.dot(e, e)) - 1) < 1e-12
    cross = k.express(k.cross(e_t, e_n), "N")
    assert all(abs(num(x - y)) < 1e-12 for x, y in zip(cross, k.express(e_b, "N")))


def test_acceleration_splits_into_tangential_and_normal_parts(model):
    k = model.kinematics
    for point in ("H", "F"):
        a_vec = k.acc(point, "N")
        s_dot = path.speed(k, point, "N")
        rebuilt = (path.tangent(k, point, "N") * path.tangential_acc(k, point, "N")
                   + path.normal(k, point, "N") * (s_dot ** 2 * path.curvature(k, point, "N")))
        values = {t: sp.Rational(13, 10), a: 2, b: 3, W: 2}
        for x, y in zip(k.express(a_vec, "N"), k.express(rebuilt, "N")):
            assert abs(float(sp.N((x - y).xreplace(values)))) < 1e-9


def test_radius_of_curvature_of_example_1_3(model):
    k = model.kinematics
    # v(1) = (3, 6, -2), a(1) = (4, 6, -10): rho = |v|^3/|v x a| = 343/sqrt(2824)
    rho = path.radius_of_curvature(k, "F", "N").subs(t, 1)
    assert sp.simplify(rho - 343 / sp.sqrt(2824)) == 0
    assert abs(float(rho) - 6.4545) < 1e-4
    assert sp.simplify(path.speed(k, "F", "N").subs(t, 1)) == 7


def test_path_frame_is_the_frenet_triad_rotating_at_the_darboux_vector(model):
    k = model.kinematics
    speed = sp.sqrt(a ** 2 * W ** 2 + b ** 2)
    assert model.frame("T").kind == "path"
    assert dict(model.frame("T").aliases) == {"t": "x", "n": "y", "b": "z"}
    w = components(model, k.angvel("T", "N"), "T")
    # s' (tau e_t + kappa e_b)
    assert zero(w[0] - b * W / speed) and w[1] == 0 and zero(w[2] - a * W ** 2 / speed)
    assert components(model, k.vel("H", "N"), "T") == [speed, 0, 0]
    assert components(model, k.acc("H", "N"), "T") == [0, a * W ** 2, 0]
    # the triad's own unit vectors change as the Frenet-Serret formulas say
    de_t = k.dt(dynsym.model.Vector.unit("T", "x"), "N")
    kappa = a * W ** 2 / (a ** 2 * W ** 2 + b ** 2)
    assert [zero(x - y) for x, y in zip(k.express(de_t, "T"), (0, speed * kappa, 0))] == [True] * 3


def test_path_functions_from_the_dsl():
    results = dynsym.derive(dynsym.parse("""
constants R > 0
frame N
point O
point P = O + R*cos(t)*N.x + R*sin(t)*N.y
find curvature(P, N)
find radius_of_curvature(P, N)
find torsion(P, N)
find speed(P, N)
find normal(P, N) in N at t = 0
"""))
    assert [f.value for f in results.finds[:4]] == [1 / R, R, 0, R]
    assert results.finds[4].components == (-1, 0, 0)


def _chain_curvature(links: int):
    """The find's curvature of a planar chain's tip and the chain's independently: from
    the tip's Cartesian position differentiated by sympy, ``|x' y'' - y' x''|/|v|^3``."""
    from benchmarks.eom_derivation import pendulum_dsl
    from dynsym.model.symbols import coordinate, freeze
    model = dynsym.parse(pendulum_dsl(links) + f"find curvature(P{links}, N)\n")
    found = dynsym.derive(model).finds[0].value
    qs = [coordinate(f"q{i}") for i in range(1, links + 1)]
    ls = [sp.Symbol(f"l{i}") for i in range(1, links + 1)]
    x = sum(l * sp.cos(q) for l, q in zip(ls, qs))
    y = sum(l * sp.sin(q) for l, q in zip(ls, qs))
    dx, dy = x.diff(t), y.diff(t)
    independent = abs(dx * dy.diff(t) - dy * dx.diff(t)) / (dx**2 + dy**2) ** sp.Rational(3, 2)
    return freeze(found)[0], freeze(independent)[0]


@pytest.mark.parametrize("links", [1, 3])
def test_curvature_of_a_chain_agrees_with_the_cartesian_path_at_signed_points(links):
    import random
    found, independent = _chain_curvature(links)
    assert found.has(sp.Abs)         # |v x a| of a plane path, one component
    rng = random.Random(links)
    for _ in range(5):
        point = {s.name: rng.uniform(-2, 2) for s in independent.free_symbols}
        value = [float(e.xreplace({s: point[s.name] for s in e.free_symbols}))
                 for e in (found, independent)]
        assert value[0] == pytest.approx(value[1], rel=1e-9)
