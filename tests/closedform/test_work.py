"""Work along a path between states, the curl test and the potential function; the
property that the work-energy route equals the change of T + V on random conservative
models (the work of the loads against the kinetic energy of a numerically integrated
motion)."""

from __future__ import annotations

import random

import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import dynsym
from dynsym.closedform.work import (curl, force_work, generalized_forces, load_forces,
                                    load_work, potential_function, work)
from dynsym.errors import ModelError
from dynsym.eom import derive_eom
from dynsym.kinetics.loads import potential_energy
from dynsym.kinetics.momentum import kinetic_energy
from dynsym.model.symbols import derivative, freeze
from dynsym.model.vector import Vector

PLANE = """
constants c
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
"""


@pytest.fixture(scope="module")
def plane():
    return dynsym.parse(PLANE)


def _field(model, fx, fy):
    return generalized_forces(model, Vector.from_components("N", [fx, fy, 0]), "P")


def test_work_of_a_non_conservative_field_depends_on_the_path(plane):
    x, y = plane.generalized_coordinates
    Q = _field(plane, -y, x)                     # a swirl: curl 2
    assert curl(plane, Q)[0, 1] == 2
    direct = work(plane, Q, {x: 0, y: 0}, {x: 1, y: 1})
    around = (work(plane, Q, {x: 0, y: 0}, {x: 1, y: 0})
              + work(plane, Q, {x: 1, y: 0}, {x: 1, y: 1}))
    assert direct == 0 and around == 1
    with pytest.raises(ModelError, match="not conservative"):
        potential_function(plane, Q, {x: 0, y: 0})


def test_the_work_of_a_force_shows_its_generalized_forces(plane):
    x, y = plane.generalized_coordinates
    answer = force_work(plane, Vector.from_components("N", [2 * x, 3, 0]), "P",
                        {x: 0, y: 0}, {x: 3, y: 1})
    (step,) = answer.steps
    assert [(t.formula, t.value) for t in step.terms] == [("Q_x", (2 * x,)), ("Q_y", (3,))]
    assert answer.value == 12 and step.result == (12,) and step.quantity == "W"


def test_friction_opposes_the_motion_along_the_path(plane):
    x, y = plane.generalized_coordinates
    v = plane.kinematics.vel("P", "N")
    friction = plane.kinematics.magnitude(v)
    Q = generalized_forces(plane, v * (-3 / friction), "P")
    assert sp.simplify(work(plane, Q, {x: 0, y: 0}, {x: 3, y: 4}) + 15) == 0


def test_a_speed_dependent_force_has_no_path_work(plane):
    x, y = plane.generalized_coordinates
    Q = generalized_forces(plane, plane.kinematics.vel("P", "N") * -2, "P")
    with pytest.raises(ModelError, match="depends on the speed"):
        work(plane, Q, {x: 0, y: 0}, {x: 1, y: 0})


def test_a_time_dependent_force_has_no_path_work(plane):
    x, y = plane.generalized_coordinates
    with pytest.raises(ModelError, match="depends on time"):
        work(plane, _field(plane, sp.cos(dynsym.model.symbols.t), 0), {x: 0}, {x: 1})


def test_potential_with_the_reference_at_infinity(plane):
    x, _ = plane.generalized_coordinates
    k = sp.Symbol("k", positive=True)
    V = potential_function(plane, _field(plane, -k / x**2, 0), {x: sp.oo})
    assert sp.simplify(V + k / x) == 0
    y = plane.generalized_coordinates[1]
    with pytest.raises(ModelError, match="infinity"):
        potential_function(plane, _field(plane, -k / x**2, 0), {x: sp.oo, y: 0})


def _random_model(rng: random.Random) -> str:
    """Two particles in a vertical plane: a pendulum, and a mass on springs to the
    pendulum's bob and to a fixed anchor, under gravity (all conservative)."""
    n = {name: round(rng.uniform(0.5, 2.0), 3) for name in
         ("m1", "m2", "l", "k1", "k2", "ax", "ay", "g")}
    return f"""
coordinates theta, x, y
frame N
frame A = rotate(N, z, theta)
point O
point P = O - {n['l']}*A.y
point Q = O + x*N.x + y*N.y
point K = O + {n['ax']}*N.x + {n['ay']}*N.y
particle P, mass {n['m1']}
particle Q, mass {n['m2']}
gravity -{n['g']}*N.y
spring P, Q: {n['k1']}
spring Q, K: {n['k2']}
potential {n['k2']}*x^4/10
"""


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_work_energy_route_equals_the_change_of_kinetic_energy(seed):
    """W(S1 -> S2) of every load = T2 - T1 along the integrated motion, and = V1 - V2."""
    rng = random.Random(seed)
    model = dynsym.parse(_random_model(rng))
    coords = model.generalized_coordinates
    rates = [derivative(q, 1) for q in coords]
    accelerations = derive_eom(model).accelerations(simplify=False)
    frozen, back = freeze(sp.Matrix(list(accelerations)), extra=coords + tuple(rates))
    forward = {v: k for k, v in back.items()}
    state = [forward[q] for q in coords] + [forward[r] for r in rates]
    rhs = sp.lambdify(state, list(frozen))
    y0 = [rng.uniform(-0.5, 0.5), rng.uniform(0.5, 1.5), rng.uniform(-1.5, -0.5),
          rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)]
    solution = solve_ivp(lambda _, s: list(s[3:]) + list(rhs(*s)), (0, 0.8), y0,
                         rtol=1e-11, atol=1e-12)
    y1 = solution.y[:, -1]
    start = dict(zip(coords + tuple(rates), map(sp.Float, y0)))
    end = dict(zip(coords + tuple(rates), map(sp.Float, y1)))
    W = float(work(model, load_forces(model), start, end))       # the path integral
    answer = load_work(model, start, end)
    assert abs(float(answer.value) - W) < 1e-9 * (1 + abs(W))
    loads, energy = answer.steps
    assert [t.formula for t in loads.terms] == ["V1", "-V2", "W_nc"]
    assert abs(float(sum(t.value[0] for t in loads.terms)) - W) < 1e-9 * (1 + abs(W))
    T, V = kinetic_energy(model), potential_energy(model)
    T1, T2 = (float(T.subs(s)) for s in (
        {**{r: start[r] for r in rates}, **{q: start[q] for q in coords}},
        {**{r: end[r] for r in rates}, **{q: end[q] for q in coords}}))
    V1, V2 = (float(V.subs({q: s[q] for q in coords})) for s in (start, end))
    assert abs(W - (T2 - T1)) < 1e-6 * (1 + abs(W))
    assert abs(float(energy.result[0]) - T2) < 1e-6 * (1 + abs(T2))   # T2 = T1 + W
    assert abs(W - (V1 - V2)) < 1e-9 * (1 + abs(W))
    assert curl(model, load_forces(model)).is_zero_matrix


FALLING = """\
constants m, g
coordinates y
frame N
point O
point P = O + y*N.y
particle P, mass {mass}
gravity -g*N.y
"""


@pytest.mark.parametrize("mass, start, work_done, steps", [
    # T1 known: the work-energy principle gives T2
    ("m", "rest", "2*g*m", ["W", "T_2"]),
    # no rate in the first state: no T2 to give
    ("m", "configuration", "2*g*m", ["W"]),
    # a varying mass (V = m y g y): the principle does not apply, the work still does
    ("m*y", "rest", "4*g*m", ["W"]),
])
def test_load_work_gives_t2_only_where_the_principle_applies(mass, start, work_done, steps):
    model = dynsym.parse(FALLING.format(mass=mass))
    y = model.generalized_coordinates[0]
    first = {y: 2, derivative(y, 1): 0} if start == "rest" else {y: 2}
    answer = load_work(model, first, {y: 0})
    names = {s.name: s for s in answer.value.free_symbols}     # the model's own symbols
    assert sp.simplify(answer.value - sp.sympify(work_done, locals=names)) == 0
    assert [s.quantity for s in answer.steps] == steps
