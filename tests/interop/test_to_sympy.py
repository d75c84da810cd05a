"""dynsym -> sympy.physics.mechanics: a System whose Kane equations (formed by sympy) give
dynsym's accelerations at random signed states that satisfy the constraints, on the
suite's models and problem files; the features sympy has no counterpart for refused by
name at their line."""

from __future__ import annotations

import pytest
import sympy as sp
from sympy.physics import mechanics as me

import dynsym
from dynsym.errors import ModelError
from dynsym.interop import to_sympy
from dynsym.model.symbols import coordinate, t

from ..eom.test_agreement import COMPOUND_PENDULUM, CONTACT_FORCE
from ..eom.test_constraints import TURNTABLE
from ..eom.linear_models import cart_pole
from ..models import (ATWOOD_PULLEY, CARTESIAN_PENDULUM, CHAPLYGIN_SLEIGH, DOUBLE_PENDULUM,
                      HEAVY_TOP, pendulum)
from .states import assert_same, dynsym_accelerations, state, sympy_accelerations

PROBLEMS = "problems/"

#: Two masses on a line between springs and a damper, one pushed by a force with its
#: reaction on the other.
OSCILLATORS = """
constants m1, m2, k, c, L, F
coordinates x1, x2
frame N
point O
point P1 = O + x1*N.x
point P2 = O + x2*N.x + L*N.y
particle P1, mass m1
particle P2, mass m2
spring O, P1: k, L
spring P1, P2: 2*k
damper P1, P2: c
force P1, P2: F*N.x
drag P2: c, c/3
"""

TEXTS = {"pendulum": pendulum(), "double pendulum": DOUBLE_PENDULUM,
         "Cartesian pendulum": CARTESIAN_PENDULUM, "Atwood pulley": ATWOOD_PULLEY,
         "Chaplygin sleigh": CHAPLYGIN_SLEIGH, "compound pendulum": COMPOUND_PENDULUM,
         "oscillators": OSCILLATORS, "cart-pole": cart_pole(), "top with speeds": HEAVY_TOP,
         "ball on a turntable (speeds and plain rates)": TURNTABLE,
         "force at a contact point (on the disc's point there)": CONTACT_FORCE}
FILES = ["rolling_disc.dyn", "ch5/eq5_50_symmetric_body_in_euler_angles.dyn",
         "ch5/ex5_01_force_of_rolling_disc_constrained_by_rod.dyn",
         "ch2/ex2_02b_turbulent_drag_exact_equations.dyn",
         "ch2/ex2_05b_damping_regimes_in_rotating_slot.dyn",
         "ch1/ex1_15_projectile_with_coriolis_effects.dyn",
         "ch3/ex3_07_hammer_stamping_mechanism.dyn", "ch4/ex4_07_spring_lever_system.dyn",
         "ch4/ex4_08_elastic_mechanism_on_rotating_platform.dyn"]


def models():
    """(id, model) of every model of the round trips."""
    from ..eom.linear_models import PROBLEMS as ROOT
    cases = [(name, dynsym.parse(text)) for name, text in TEXTS.items()]
    return cases + [(name, dynsym.load(ROOT / name)) for name in FILES]


MODELS = models()


@pytest.mark.parametrize("model", [m for _, m in MODELS], ids=[i for i, _ in MODELS])
def test_sympy_equations_equal_dynsyms(model):
    system = to_sympy(model)
    for seed in (1, 2):
        values = state(model, seed)
        assert_same(dynsym_accelerations(model, values), sympy_accelerations(system, values))


def test_the_system_holds_the_models_objects():
    system = to_sympy(dynsym.parse(ATWOOD_PULLEY))
    assert [b.name for b in system.bodies] == ["A", "B", "pulley"]
    assert isinstance(system.bodies[2], me.RigidBody) and system.bodies[2].frame.name == "P"
    x, beta = coordinate("x"), coordinate("beta")
    assert list(system.q_ind) == [x] and list(system.q_dep) == [beta]
    assert list(system.holonomic_constraints) == [x + sp.Symbol("a", real=True) * beta]
    assert list(system.kdes) == [coordinate("u_x") - x.diff(t),
                                 coordinate("u_beta") - beta.diff(t)]
    assert len(system.loads) == 3                          # gravity on each mass


def test_coordinates_are_dynamicsymbols():
    model = dynsym.parse(DOUBLE_PENDULUM)
    assert model.coordinates[0].function == me.dynamicsymbols("q1")
    assert list(to_sympy(model).q) == list(me.dynamicsymbols("q1 q2"))
    assert me.dynamicsymbols._t == t


def test_a_sympy_mechanics_expression_passes_into_dynsyms_results():
    """A velocity sympy's mechanics computes with plain dynamicsymbols, subtracted from
    dynsym's (and its rate from dynsym's acceleration), simplifies to zero."""
    results = dynsym.derive(dynsym.parse(
        "coordinates theta, x\nframe N\nframe A = rotate(N, z, theta)\npoint O\n"
        "point P = O + x*N.x + 2*A.x\nfind v = vel(P, N) in N\nfind a = acc(P, N) in N\n"))
    theta, x = me.dynamicsymbols("theta x")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = me.Point("O")
    P = O.locatenew("P", x * N.x + 2 * A.x)
    velocity = P.pos_from(O).dt(N)
    for name, theirs in (("v", velocity), ("a", velocity.dt(N))):
        mine = results[name].components
        assert [sp.simplify(m - theirs.dot(e)) for m, e in zip(mine, (N.x, N.y, N.z))] \
            == [0, 0, 0]


def test_declared_speeds_are_kept_with_their_kinematic_equations():
    model = dynsym.parse(HEAVY_TOP)
    system = to_sympy(model)
    assert list(system.u) == [s.function for s in model.speeds]
    assert list(system.kdes) == [rate - value
                                 for rate, value in model.kinematic_equations.items()]


def test_coordinates_no_speed_governs_get_speeds_of_their_own():
    """A ball's Euler angles governed by its declared speeds, its position by plain rates:
    the System has both (it had only the declared ones, and took the wrong ones as the
    dependent speeds)."""
    model = dynsym.parse(TURNTABLE)
    system = to_sympy(model)
    x, y = (coordinate(n) for n in "xy")
    u_x, u_y = coordinate("u_x"), coordinate("u_y")
    assert set(system.u) == {*(s.function for s in model.speeds), u_x, u_y}
    assert list(system.u_dep) == [u_x, u_y]
    assert {u_x - x.diff(t), u_y - y.diff(t)} <= set(system.kdes)


@pytest.mark.parametrize("text, feature", [
    (pendulum(extra="potential k*theta^4\n").replace("m, g, l", "m, g, l, k"),
     ":10:1: error: a potential energy line"),
    ("coordinates q\nframe N\nframe B = spin(N, q*B.x + B.z)\npoint O\npoint P = O + B.x\n"
     "particle P, mass 1\n", ":3:7: error: frame B, known only by its angular velocity"),
])
def test_what_sympy_lacks_is_refused_by_name(text, feature):
    with pytest.raises(ModelError, match="has no counterpart in sympy.physics.mechanics") \
            as error:
        to_sympy(dynsym.parse(text))
    assert feature in str(error.value)


def test_a_varying_mass_is_refused():
    text = ("constants m, g\ncoordinates y\nframe N\npoint O\npoint P = O + y*N.y\n"
            "particle P, mass m*y\ngravity -g*N.y\n")
    with pytest.raises(ModelError, match="the mass at P changes with the motion"):
        to_sympy(dynsym.parse(text))


def test_a_model_has_the_method_form():
    model = dynsym.parse(DOUBLE_PENDULUM)
    assert list(model.to_sympy().q) == list(to_sympy(model).q)


def test_sympys_linearizer_gives_dynsyms_a_and_b():
    """The cart-pole with its push F as a prescribed function (sympy's inputs are functions
    of time): KanesMethod.linearize(A_and_B=True) on to_sympy's System against dynsym's
    (A, B) with F declared an input."""
    import numpy as np

    from dynsym.eom.reduction import linear_model
    model = dynsym.parse(cart_pole().replace("inputs F", "functions F"))
    system = to_sympy(model)
    system.form_eoms()
    push = model.functions[0].function
    point = {x: 0 for x in [*system.q, *system.u, push]}
    A, B, inputs = system.eom_method.linearize(A_and_B=True, op_point=point)
    assert list(inputs) == [push]
    values = {c.symbol: c.value for c in model.constants}
    inputs_model = dynsym.parse(cart_pole())
    linear = linear_model(inputs_model, dict(inputs_model.instant("upright").values))
    np.testing.assert_allclose(np.array(A.subs(values), dtype=float), linear.matrix, atol=1e-12)
    np.testing.assert_allclose(np.array(B.subs(values), dtype=float), linear.B, atol=1e-12)
