"""sympy.physics.mechanics -> dynsym: models built from a sympy System (or KanesMethod)
whose equations are sympy's, the round trip dynsym -> sympy -> dynsym on the suite's
models and problem files, the dynsym commands on such a model, and what dynsym cannot hold
refused by name."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.physics import mechanics as me

import dynsym
from dynsym.codegen import Program, python_program
from dynsym.errors import ModelError
from dynsym.interop import from_sympy, to_sympy
from dynsym.output.document import document

from .states import assert_same, dynsym_accelerations, state, sympy_accelerations
from .test_to_sympy import MODELS

#: The round trips: every model of test_to_sympy but the one with declared speeds (which
#: come back as the coordinates' rates, whose accelerations are other numbers).
ROUND_TRIPS = [(i, m) for i, m in MODELS if not m.speeds]


@pytest.mark.parametrize("model", [m for _, m in ROUND_TRIPS], ids=[i for i, _ in ROUND_TRIPS])
def test_the_round_trip_keeps_the_equations(model):
    back = from_sympy(to_sympy(model))
    assert [c.name for c in back.coordinates] == [c.name for c in model.coordinates]
    for seed in (3, 4):
        values = state(model, seed)
        assert_same(dynsym_accelerations(model, values), dynsym_accelerations(back, values))


def test_there_are_at_least_ten_round_trips():
    assert len(ROUND_TRIPS) >= 10


def spring_pendulum():
    """A pendulum on a spring, written with sympy alone: a rod frame A at angle q, a bob
    at r along A.x, gravity along -N.y, a spring O-P (stiffness k, length L), a torque T
    on A, speeds u1 = q', u2 = r'."""
    m, g, k, L, T = sp.symbols("m g k L T")
    q, r, u1, u2 = me.dynamicsymbols("q r u1 u2")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", r * A.x)
    system = me.System(N, O)
    system.add_coordinates(q, r)
    system.add_speeds(u1, u2)
    system.add_kdes(u1 - q.diff(), u2 - r.diff())
    system.add_bodies(me.Particle("bob", P, m))
    system.apply_uniform_gravity(-g * N.y)
    system.add_actuators(me.LinearSpring(k, me.LinearPathway(O, P), L))
    system.add_loads(me.Torque(A, T * N.z))
    return system


def test_a_sympy_system_gives_sympys_equations():
    system = spring_pendulum()
    model = from_sympy(system)
    assert [c.name for c in model.coordinates] == ["q", "r"]
    assert model.generalized_coordinates == tuple(system.q)      # the very dynamicsymbols
    assert sorted(c.name for c in model.constants) == ["L", "T", "g", "k", "m"]
    for seed in (5, 6):
        values = state(model, seed)
        values.update({"u1": values["q'"], "u2": values["r'"]})
        sympy_side = {("q'" if n == "u1" else "r'"): v
                      for n, v in sympy_accelerations(system, values).items()}
        assert_same(dynsym_accelerations(model, values), sympy_side)


def test_a_kanes_method_gives_its_equations():
    """The rolling disc of sympy's documentation, by KanesMethod with a rolling contact
    written as nonholonomic constraints in u: the contact point C is located from the
    disc's centre, itself located from the fixed point."""
    m, r, g = sp.symbols("m r g")
    x, y, q1, q2, q3 = me.dynamicsymbols("x y q1 q2 q3")
    u = me.dynamicsymbols("u1:6")
    N = me.ReferenceFrame("N")
    Y = N.orientnew("Y", "Axis", (q1, N.z))
    L = Y.orientnew("L", "Axis", (q2, Y.x))
    R = L.orientnew("R", "Axis", (q3, L.y))
    O = me.Point("O")
    O.set_vel(N, 0)
    Dmc = O.locatenew("Dmc", x * N.x + y * N.y + r * L.z)
    Dmc.set_vel(N, Dmc.pos_from(O).dt(N))
    C = Dmc.locatenew("C", -r * L.z)
    rolling = Dmc.vel(N) + R.ang_vel_in(N).cross(C.pos_from(Dmc))   # the disc's point at C
    rates = [x, y, q1, q2, q3]
    kd = [ui - qi.diff() for ui, qi in zip(u, rates)]
    qdots = {qi.diff(): ui for ui, qi in zip(u, rates)}
    constraints = [rolling.dot(N.x).xreplace(qdots), rolling.dot(N.y).xreplace(qdots)]
    disc = me.RigidBody("disc", Dmc, R, m, (me.inertia(R, m * r**2 / 4, m * r**2 / 2,
                                                       m * r**2 / 4), Dmc))
    kane = me.KanesMethod(N, q_ind=rates, u_ind=u[2:], u_dependent=u[:2], kd_eqs=kd,
                          velocity_constraints=constraints)
    kane.kanes_equations([disc], [(Dmc, -m * g * N.z)])
    model = from_sympy(kane)
    assert [c.kind for c in model.constraints] == ["motion", "motion"]
    for seed in (7, 8):
        values = state(model, seed)
        values.update({f"u{i + 1}": values[q.func.__name__ + "'"] for i, q in enumerate(rates)})
        mass = np.array(kane.mass_matrix.xreplace(_numbers(kane.mass_matrix, values))
                        .evalf(), dtype=float)
        forcing = np.array(kane.forcing.xreplace(_numbers(kane.forcing, values)).evalf(),
                           dtype=float)
        accelerations = np.linalg.solve(mass, forcing).ravel()       # of kane.u, in order
        sympy_side = {rates[u.index(ui)].func.__name__ + "'": a
                      for ui, a in zip(kane.u, accelerations)}
        assert_same(dynsym_accelerations(model, values), sympy_side)


def _numbers(matrix, values):
    from .states import _name
    atoms = set().union(*(e.atoms(sp.Derivative, sp.core.function.AppliedUndef, sp.Symbol)
                          for e in matrix))
    return {a: values[_name(a) if not _name(a).startswith("u") else a.func.__name__]
            for a in atoms}


def test_the_dynsym_commands_work_on_a_model_from_sympy():
    model = from_sympy(spring_pendulum())
    results = dynsym.derive(model)
    assert results.eom is not None and len(results.eom.coordinates) == 2
    assert r"\ddot{q}" in document(model, results)
    params = {"m": 1.0, "g": 9.81, "k": 40.0, "L": 1.0, "T": 0.0}
    start = {"q": 0.3, "r": 1.0, "q'": 0.0, "r'": 0.0}
    motion = model.simulate(0.5, params, start)
    assert motion.t[-1] == pytest.approx(0.5) and np.isfinite(motion.y).all()
    assert "def " in python_program(Program.of(model, params, start, t_end=0.5))


def test_a_point_known_only_by_its_velocity_is_refused():
    m = sp.Symbol("m")
    q, u = me.dynamicsymbols("q u")
    N = me.ReferenceFrame("N")
    O, P = me.Point("O"), me.Point("P")
    P.set_vel(N, u * N.x)
    system = me.System(N, O)
    system.add_coordinates(q)
    system.add_speeds(u)
    system.add_kdes(u - q.diff())
    system.add_bodies(me.Particle("P", P, m))
    with pytest.raises(ModelError, match="point P has no position from the fixed point O"):
        from_sympy(system)
    P.set_pos(O, 0 * N.x)
    with pytest.raises(ModelError, match="point P's velocity, set by set_vel, is not the "
                                         "rate of its position"):
        from_sympy(system)


def test_kinematic_equations_without_the_speeds_are_refused():
    q, u = me.dynamicsymbols("q u")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    system = me.System(N, O)
    system.add_coordinates(q)
    system.add_speeds(u)
    system.add_kdes(u**2 - q.diff())
    system.add_bodies(me.Particle("P", O.locatenew("P", q * N.x), sp.Symbol("m")))
    with pytest.raises(ModelError, match="kinematic differential equations that do not "
                                         r"give every speed \(u\(t\)\)"):
        from_sympy(system)


def test_something_else_is_refused():
    with pytest.raises(ModelError, match="cannot build a model from a str"):
        from_sympy("pendulum")


def test_uniform_gravity_becomes_a_gravity_load():
    """apply_uniform_gravity's forces (two bodies sharing a centre, one more force there)
    are the model's gravity, whose potential energy the energy checks count: a
    simulation's energy drift was 1 (T alone, gravity being forces)."""
    from dynsym.model.kinetics import Force, Gravity
    m1, g, l, F = sp.symbols("m1 g l F")
    q, u = me.dynamicsymbols("q u")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q, N.z))
    O = me.Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", l * A.x)
    system = me.System(N, O)
    system.add_coordinates(q)
    system.add_speeds(u)
    system.add_kdes(u - q.diff())
    system.add_bodies(me.Particle("a", P, m1), me.Particle("b", P, m1))
    system.apply_uniform_gravity(-g * N.y)
    system.add_loads(me.Force(P, F * N.x))
    model = from_sympy(system)
    (gravity,) = [x for x in model.loads if isinstance(x, Gravity)]
    assert gravity.acceleration.parts == (("N", (0, -model.constant("g").symbol, 0)),)
    (force,) = [x for x in model.loads if isinstance(x, Force)]
    assert force.vector.parts == (("N", (model.constant("F").symbol, 0, 0)),)
    run = model.simulate(2.0, {"m1": 1.0, "g": 9.81, "l": 0.5, "F": 0.0},
                         {"q": 0.4, "q'": 0.0}, samples=21)
    assert run.energy_drift < 1e-6
