"""Newton-Euler residuals ``F - m a_c`` and ``M_P - dH_P/dt - m v_P x v_c``: zero along
the motion (the accelerations solved from the equations of motion substituted), which
loads belong to a mass and which to the system."""

from __future__ import annotations

import random

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.kinetics.newton_euler import applied_force, applied_moment, euler, newton
from dynsym.model.symbols import coordinate, derivative, freeze
from dynsym.model.vector import Vector

from ..models import pendulum
from .helpers import same, same_vector, vanishes

D = derivative
x, y, theta = (coordinate(n) for n in ("x", "y", "theta"))
m, g, l, F, T, k = sp.symbols("m g l F T k", real=True)


def vanish_along_the_motion(model, expressions, method="kane", samples=3, seed=3,
                            solve_for=()):
    """Every expression is zero at random states once ``q''`` are the accelerations of the
    equations of motion; ``solve_for`` names unknown constants (reactions) fixed by the
    first expressions, one each."""
    eom = derive_eom(model, method)
    accelerations = [D(q, 2) for q in eom.coordinates]
    entries = list(eom.mass_matrix) + list(eom.forcing)
    bundle, back = freeze(sp.Tuple(*entries, *expressions))
    forward = {v: s for s, v in back.items()}
    acc = [forward.get(a, sp.Dummy()) for a in accelerations]
    n = len(accelerations)
    mass, forcing, rest = bundle[:n * n], bundle[n * n:n * n + n], bundle[n * n + n:]
    unknowns = [sp.Symbol(name, real=True) for name in solve_for]
    rng = random.Random(seed)
    for _ in range(samples):
        symbols = set().union(*(e.free_symbols for e in bundle)) - set(acc) - set(unknowns)
        values = {s: sp.Float(rng.uniform(0.3, 1.2), 30) for s in symbols}
        M = np.array([float(e.xreplace(values)) for e in mass]).reshape(n, n)
        f = np.array([float(e.xreplace(values)) for e in forcing])
        values.update(zip(acc, (sp.Float(v, 30) for v in np.linalg.solve(M, f))))
        numbers = [sp.expand(e.xreplace(values)) for e in rest]
        for unknown, equation in zip(unknowns, numbers):
            values[unknown] = sp.solve(equation, unknown)[0]
        for e in numbers[len(unknowns):]:
            value = complex(e.xreplace(values))
            assert abs(value) < 1e-9 * (1 + max(abs(complex(v)) for v in values.values())), e


def components(model, vector, frame=None):
    return list(model.kinematics.express(vector, frame or model.newtonian.name))


# ---- a free rigid body ------------------------------------------------------------------------

FREE_BODY = """
constants m, g, d, F1, F2, T1
coordinates x, y, z, a, b, c
frame N
frame B = euler(N, xyz, a, b, c)
point O
point G = O + x*N.x + y*N.y + z*N.z
point Q = G + d*B.x + d*B.y
point R = O + d*N.z
body block: frame B, center G, mass m, inertia 2, 3, 4, 1/2, 1/3, 1/4
gravity -g*N.z
force Q: F1*N.x + F2*B.z
torque block: T1*B.z
"""


@pytest.fixture(scope="module")
def free_body():
    return dynsym.parse(FREE_BODY)


def test_newton_of_a_free_body_vanishes_along_the_motion(free_body):
    body = free_body.body("block")
    vanish_along_the_motion(free_body, components(free_body, newton(free_body, body)))


@pytest.mark.parametrize("about", ["G", "O", "Q", "R"])
def test_euler_of_a_free_body_vanishes_along_the_motion(free_body, about):
    """About the mass centre, a fixed point, a point of the body and a point moving on its
    own, the residual is zero along the motion."""
    body = free_body.body("block")
    vanish_along_the_motion(free_body, components(free_body, euler(free_body, about, body),
                                                  "B"), samples=2)


def test_loads_on_a_body(free_body):
    body = free_body.body("block")
    F1, F2, T1 = sp.symbols("F1 F2 T1", real=True)
    k_ = free_body.kinematics
    # gravity at G and the force at Q, a point fixed in the body
    force = (Vector.unit("N", "x") * F1
             + Vector.unit("B", "z") * F2
             - Vector.unit("N", "z") * (m * g))
    assert same_vector(free_body, applied_force(free_body, body), force)
    # the couple and the moment of the force at Q about G
    moment = (Vector.unit("B", "z") * T1
              + k_.cross(k_.pos("Q", "G"), force + Vector.unit("N", "z")
                         * (m * g)))
    assert same_vector(free_body, applied_moment(free_body, "G", body), moment, "B")


# ---- a pendulum with its reaction declared ------------------------------------------------------

PENDULUM = pendulum("m, g, l > 0, T", "force P: T*unit(pos(O, P))\n")


def test_newton_of_a_pendulum_gives_the_tension():
    """The radial row of ``F - m a`` fixes the tension; the tangential row is then zero."""
    model = dynsym.parse(PENDULUM)
    residual = newton(model, model.particle_at("P"))
    radial, tangential, normal = components(model, residual, "A")
    assert normal == 0
    vanish_along_the_motion(model, [radial, tangential], solve_for=["T"])
    tension = sp.solve(radial, sp.Symbol("T", real=True))[0]
    length = sp.Symbol("l", positive=True)
    assert same(tension, m * length * D(theta, 1)**2 - m * g * sp.sin(theta))


@pytest.mark.parametrize("method", ["kane", "lagrange", "newton"])
def test_euler_of_a_pendulum_about_its_pivot_vanishes(method):
    """The tension has no moment about O: ``M_O - H_O'`` is zero along the motion."""
    model = dynsym.parse(PENDULUM)
    residual = euler(model, "O", model.particle_at("P"))
    vanish_along_the_motion(model, components(model, residual), method=method)


def test_euler_about_a_moving_point_has_the_correction_term():
    """About the bob itself (moving), ``M_P = 0`` and ``H_P = 0``: the residual is zero
    identically, the correction ``m v_P x v_c`` vanishing too."""
    model = dynsym.parse(PENDULUM)
    assert vanishes(model, euler(model, "P", model.particle_at("P")))


# ---- which loads belong to the system -------------------------------------------------------------

GROUNDED = """
constants m, g, k, F, T, l
coordinates x, theta
frame N
frame A = rotate(N, z, theta)
point O
point W = O + l*N.y
point P = O + x*N.x
point G = P + l*A.x
point Q = G + l*A.y
particle P, mass m
body rod: frame A, center G, mass m, inertia rod(l)
gravity -g*N.y
spring P, W: k
force Q, O: F*N.x
torque rod, N: T*N.z
"""


@pytest.fixture(scope="module")
def grounded():
    return dynsym.parse(GROUNDED)


def test_system_force_leaves_out_loads_on_the_ground(grounded):
    """The spring's pull on W and the reaction -F at O act on the ground, not the system."""
    model = grounded
    kin = model.kinematics
    spring_on_p = kin.pos("W", "P") * k
    expected = (spring_on_p + Vector.unit("N", "x") * F
                - Vector.unit("N", "y") * (2 * m * g))
    assert same_vector(model, applied_force(model), expected)
    assert not vanishes(model, applied_force(model))


def test_system_newton_leaves_out_loads_on_the_ground(grounded):
    model = grounded
    kin = model.kinematics
    total = applied_force(model) - kin.acc("P", "N") * m - kin.acc("G", "N") * m
    assert same_vector(model, newton(model), total)
    # with nothing unknown among the loads, the system's residual vanishes along the motion
    vanish_along_the_motion(model, components(model, newton(model))[:1])


def test_system_moment_leaves_out_couples_on_the_ground(grounded):
    model = grounded
    kin = model.kinematics
    moment = applied_moment(model, "P")
    couples = moment - applied_moment(model, "P", model.particle_at("P"))
    forces = [kin.cross(kin.pos("G", "P"), Vector.unit("N", "y")
                        * (-m * g)),
              kin.cross(kin.pos("Q", "P"), Vector.unit("N", "x") * F)]
    expected = forces[0] + forces[1] + Vector.unit("N", "z") * T
    assert same_vector(model, couples, expected)


def test_force_at_a_massless_moving_point_belongs_to_the_system(grounded):
    model = grounded
    F_x = Vector.unit("N", "x") * F
    # Q carries no mass but moves with the rod: its force is the system's and the rod's,
    # not the particle's
    rod, cart = model.body("rod"), model.particle_at("P")
    on_rod = applied_force(model, rod) + Vector.unit("N", "y") * (m * g)
    assert same_vector(model, on_rod, F_x)
    on_cart = applied_force(model, cart) + Vector.unit("N", "y") * (m * g)
    assert same_vector(model, on_cart, model.kinematics.pos("W", "P") * k)


def test_force_at_a_massless_point_moving_on_its_own_belongs_to_the_system():
    model = dynsym.parse("constants m, F\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\npoint Q = O + t*N.y\nparticle P, mass m\n"
                         "force Q: F*N.x")
    assert same_vector(model, applied_force(model), (F, 0, 0))
    assert vanishes(model, applied_force(model, model.particle_at("P")))


PIVOTED_ROD = """
constants m, g, l, Rx, Ry
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point G = O + l/2*A.x
body rod: frame A, center G, mass m, inertia rod(l)
gravity -g*N.y
force O: Rx*N.x + Ry*N.y
"""


def test_the_pivot_reaction_of_a_body_from_its_newton_residual():
    """The pin force at O, a point of the rod, acts on the rod: newton(rod) fixes it."""
    model = dynsym.parse(PIVOTED_ROD)
    rod = model.body("rod")
    Rx, Ry = sp.symbols("Rx Ry", real=True)
    assert same_vector(model, applied_force(model, rod), (Rx, Ry - m * g, 0))
    vanish_along_the_motion(model, components(model, newton(model, rod)),
                            solve_for=["Rx", "Ry"])
    # the reaction has no moment about the pivot
    vanish_along_the_motion(model, components(model, euler(model, "O", rod)))
    vanish_along_the_motion(model, components(model, euler(model, "O")))


def test_a_one_body_system_has_the_loads_of_its_body():
    model = dynsym.parse(PIVOTED_ROD)
    rod = model.body("rod")
    assert same_vector(model, applied_force(model), applied_force(model, rod))
    assert same_vector(model, newton(model), newton(model, rod))


@pytest.mark.parametrize("model_text, mass, about", [
    (FREE_BODY, "block", "O"), (FREE_BODY, "block", "Q"), (FREE_BODY, "block", "R"),
    (GROUNDED, None, "O"), (GROUNDED, None, "Q"), (GROUNDED, "rod", "P")],
    ids=["block-O", "block-Q", "block-R", "grounded-O", "grounded-Q", "rod-P"])
def test_euler_by_parts_is_its_definition(model_text, mass, about):
    """``euler`` sums ``rho x m a_c + d([I_c] w)/dt`` over the masses: it equals
    ``M_P - dH_P/dt - m v_P x v_c`` formed from the angular momentum and differentiated,
    about fixed points, points of a body and points moving on their own, at signed
    states."""
    from dynsym.kinetics.momentum import angular_momentum, momentum
    model = dynsym.parse(model_text)
    k, newtonian = model.kinematics, model.newtonian.name
    selected = None if mass is None else (model.body(mass),)
    definition = (applied_moment(model, about, None if mass is None else selected[0])
                  - k.dt(angular_momentum(model, about, selected), newtonian)
                  - k.cross(k.vel(about, newtonian), momentum(model, selected)))
    found = euler(model, about, None if mass is None else selected[0])
    for a, b in zip(components(model, found), components(model, definition)):
        assert same(a, b, low=-2, high=2), (a, b)
