"""Partial velocities part by part (``Projector.by_parts``): the same dot products as in
one basis at random signed states, the compact entries they are made for (the n-link
pendulum's ``M[i, j]`` a constant times ``cos(qi - qj)`` straight from the derivation), and
Kane's equations so formed agreeing with Lagrange's on a model mixing axes."""

from __future__ import annotations

import itertools
import random

import pytest
import symengine as se

import dynsym
from benchmarks.eom_derivation import chain_dsl, pendulum_dsl
from dynsym.eom import derive_eom
from dynsym.eom.generalized import Projector
from dynsym.eom.state import State
from dynsym.model.vector import Vector

#: A turret turning about N.z carrying a planar double pendulum that swings about the
#: turret's x axis: parts in T, A and B, the last two joined by one rotation about T.x.
TURRET = """constants m1, m2, l1, l2, g, r, I1, I2, I3
coordinates psi, q1, q2
frame N
frame T = rotate(N, z, psi)
frame A = rotate(T, x, q1)
frame B = rotate(T, x, q2)
point O
point H = O + r*T.y
point P = H + l1*A.z
point G = P + l2/2*B.z
particle P, mass m1
body rod: frame B, center G, mass m2, inertia I1, I2, I3
gravity -g*N.z
force G: r*m2*g*psi'*A.y
"""

MODELS = {"pendulum4": (pendulum_dsl(4), "P1 P2 P3 P4"), "turret": (TURRET, "P G"),
          "chain2": (chain_dsl(2), "G1 G2")}


def _signed_values(exprs, rng) -> dict:
    symbols = set()
    for e in exprs:
        symbols |= e.free_symbols
    return {s: rng.choice((-1, 1)) * rng.uniform(0.3, 1.7) for s in sorted(symbols, key=str)}


def _assert_equal_at_random_states(left, right, states: int = 3) -> None:
    pairs = [(a, b) for a, b in zip(left, right)]
    rng = random.Random(13)
    for _ in range(states):
        values = _signed_values([a for a, _ in pairs] + [b for _, b in pairs], rng)
        for i, (a, b) in enumerate(pairs):
            x, y = float(a.subs(values)), float(b.subs(values))
            assert abs(x - y) <= 1e-9 * max(1.0, abs(y)), (i, a, b, x, y)


def _projector(text: str):
    model = dynsym.parse(text)
    state = State.of(model)
    return model, state, Projector(model, state)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_by_parts_equals_one_basis(name):
    """``v_r . v_s``, ``v_r . a~`` and ``v_r . F`` by parts equal ``J^T J``, ``J^T a~``
    and ``J^T F`` with every part written in the Newtonian basis."""
    text, points = MODELS[name]
    model, state, proj = _projector(text)
    newtonian = model.newtonian.name
    gravity = Vector.unit(newtonian, "z") * model.constant("g").symbol
    for point in points.split():
        assert proj.by_parts(point) is not None, point
        gram, rest = proj.inertia([(point, state.algebra.sympify(1))])
        v = proj.in_basis(model.kinematics.vel(point, newtonian), newtonian)
        jac = state.jacobian(v, state.us)
        _assert_equal_at_random_states(list(gram), list(jac.T * jac))
        _assert_equal_at_random_states(
            list(rest), list(jac.T * proj.acceleration_rest(point, newtonian)))
        _assert_equal_at_random_states(list(proj.force(point, gravity)),
                                       list(jac.T * proj.in_basis(gravity, newtonian)))


#: Frames joined by one step of each kind (about a basis axis by a coordinate or by a
#: constant, about a tilted axis) and by several (an Euler sequence on a tilted rotation).
TILTED = """constants m, l, c
coordinates beta, phi, theta
frame N
frame P = rotate(N, z, beta)
frame M = rotate(P, (P.x + P.y)/sqrt(2), phi)
frame E = euler(M, zxz, theta, c, beta)
frame F = rotate(N, y, theta)
frame K = rotate(F, x, c)
point O
point Q = O + l*E.x + l*K.z
particle Q, mass m
"""


@pytest.mark.parametrize("text", [TILTED, TURRET, chain_dsl(2), pendulum_dsl(3)],
                         ids=["tilted", "turret", "chain2", "pendulum3"])
def test_a_dcm_known_the_other_way_is_the_one_composed(text):
    """``dcm(b, a)`` after ``dcm(a, b)`` (the transpose, for one step) is the matrix
    composed afresh, entry for entry (so the equations do not depend on which pair of
    parts came first), and the inverse of ``dcm(a, b)`` at random signed states."""
    model = dynsym.parse(text)
    frames = [f.name for f in model.frames]
    for a, b in itertools.permutations(frames, 2):
        _, _, after = _projector(text)
        forth = after.dcm(a, b)
        back = after.dcm(b, a)
        _, _, fresh = _projector(text)
        assert back == fresh.dcm(b, a), (a, b)
        _assert_equal_at_random_states(list(back * forth), list(se.eye(3)),
                                       states=1)


def _trig(expr) -> list:
    return [f for f in expr.atoms(se.Function) if isinstance(f, (se.sin, se.cos))]


def test_pendulum_mass_matrix_is_cosines_of_differences_as_derived():
    """Before any simplification, the n-link pendulum's ``M[i, j]`` is a constant times
    ``cos(qi - qj)``, and no term of the forcing holds a product of sines or cosines."""
    n = 5
    eom = derive_eom(dynsym.parse(pendulum_dsl(n)), "kane")
    mass, forcing = eom._mass.raw, eom._forcing.raw
    q = [se.Symbol(f"q{i + 1}") for i in range(n)]
    for i in range(n):
        assert not _trig(mass[i, i]) and not set(q) & mass[i, i].free_symbols
        for j in range(n):
            if i == j:
                continue
            cosines = _trig(mass[i, j])
            assert len(cosines) == 1 and isinstance(cosines[0], se.cos)
            assert se.expand(cosines[0].args[0] ** 2 - (q[i] - q[j]) ** 2) == 0
            assert not set(q) & se.expand(mass[i, j] / cosines[0]).free_symbols
    for entry in forcing:
        for term in se.Add.make_args(se.expand(entry)):
            assert len([f for f in se.Mul.make_args(term) if _trig(f)]) <= 1, term


def test_one_basis_where_nothing_is_joined():
    """A point moving in the Newtonian basis alone keeps it: no pair of frames to join."""
    _, _, proj = _projector("""constants m
coordinates x, y
frame N
frame A = rotate(N, z, x)
point O
point P = O + x*N.x + y*N.y
particle P, mass m""")
    assert proj.by_parts("P") is None


def test_kane_by_parts_agrees_with_lagrange_on_mixed_axes():
    """Kane's (by parts) and Lagrange's (energy, no partial velocities) accelerations
    are equal at random signed states on the turret."""
    import numpy as np
    import sympy as sp
    from dynsym.model.symbols import freeze

    model = dynsym.parse(TURRET)
    kane, lagrange = derive_eom(model, "kane"), derive_eom(model, "lagrange")
    frozen = freeze(sp.Matrix([*kane.mass_matrix, *kane.forcing, *lagrange.mass_matrix,
                               *lagrange.forcing]))[0]
    rng = random.Random(5)
    for _ in range(3):
        values = {s: rng.choice((-1, 1)) * rng.uniform(0.3, 1.7)
                  for s in sorted(frozen.free_symbols, key=str)}
        numbers = np.array([float(e.xreplace(values)) for e in frozen])
        a = [np.linalg.solve(numbers[k:k + 9].reshape(3, 3), numbers[k + 9:k + 12])
             for k in (0, 12)]
        assert np.allclose(a[0], a[1], rtol=1e-9, atol=1e-9)


def test_turret_simplified_equals_derived():
    """The default simplification keeps the turret's equations (formed by parts)."""
    from .test_simplified import assert_same_equations

    eom = derive_eom(dynsym.parse(TURRET), "kane")
    assert_same_equations(eom, eom.simplified())


@pytest.mark.parametrize("name", ["pendulum4", "turret"])
def test_sympy_algebra_gives_the_same_equations(name):
    """By parts in sympy (the fallback for functions symengine does not differentiate
    exactly) as in symengine."""
    from dynsym.eom.kane import kane
    from .test_simplified import assert_same_equations

    model = dynsym.parse(MODELS[name][0])
    assert_same_equations(kane(model, True), kane(model, False))


#: Rotations about one axis merging into an angle with symbols (A to C, q1 and a
#: constant), into a number (B to D: pi/2 - pi/2) and meeting another axis (E).
FIXED_TURNS = "constants m, l, b\ncoordinates q1, q2\nframe N\n" + "".join(
    f"frame {name} = rotate({parent}, {axis}, {angle})\n" for name, parent, axis, angle in (
        ("A", "N", "z", "q1"), ("B", "A", "z", "b"), ("C", "B", "z", "pi/2"),
        ("D", "C", "z", "-pi/2"), ("E", "D", "x", "q2"), ("F", "N", "z", "1/5"))) + \
    "point O\npoint P = O + l*E.y + l*F.x\nparticle P, mass m\n"

#: Models whose direction cosines the tests compose, and their names.
DCM_MODELS = {"tilted": TILTED, "turret": TURRET, "fixed-turns": FIXED_TURNS,
              "chain2": chain_dsl(2), "pendulum3": pendulum_dsl(3)}


@pytest.mark.parametrize("text", DCM_MODELS.values(), ids=DCM_MODELS.keys())
def test_a_dcm_merged_in_the_algebra_is_the_merged_steps(text):
    """The direction cosines composed from the path's runs of rotations, each run's
    angles added in the algebra, are those of the engine's merged steps (their angles
    added in sympy) converted, entry for entry, for every pair of frames."""
    model = dynsym.parse(text)
    frames = [f.name for f in model.frames]
    for a, b in itertools.permutations(frames, 2):
        _, _, projector = _projector(text)
        steps = [projector._step_dcm(s) for s in model.kinematics.relative_steps(a, b)]
        expected = steps[0] if steps else se.eye(3)
        for step in steps[1:]:
            expected = step * expected
        assert projector.dcm(a, b) == expected, (a, b)
