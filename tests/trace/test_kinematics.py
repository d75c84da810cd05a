"""Derivation traces of kinematic results: each step's terms add up to its result, the
last step gives the find's answer, and the terms carry the physics they are named for."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.model.symbols import coordinate, derivative

from ..acceptance.answers import PROBLEMS, equal, explained

FILES = sorted(p.relative_to(PROBLEMS).as_posix() for p in PROBLEMS.rglob("*.dyn"))


def _explained(text: str):
    return dynsym.derive(dynsym.parse(text), explain=True)


def _terms(step) -> dict:
    return {term.kind: term.value for term in step.terms}


@pytest.mark.parametrize("name", FILES)
def test_every_step_adds_up_to_its_result(name):
    """The moving-frame and addition formulas against the engine's direct derivatives."""
    _, results = explained(name)
    for find in results.finds:
        if find.derivation is None:
            continue
        for step in find.derivation.steps:
            if step.terms:
                total = [sum(parts, sp.Integer(0))
                         for parts in zip(*(term.value for term in step.terms))]
                assert all(equal(a, b) for a, b in zip(total, step.result)), step.principle
        last = find.derivation.steps[-1].result if find.derivation.steps else (0, 0, 0)
        assert all(equal(a, b) for a, b in zip(last, find.components)), find.query


SLIDER = """
constants w
coordinates s
frame N
frame B = rotate(N, z, w*t)
point O
point P = O + s*B.x
find acc(P, N) in B
find vel(P, N) in B
"""


def test_the_five_terms_of_a_slider_on_a_turning_rod():
    """a = s'' - w^2 s (relative, centripetal) along the rod, 2 w s' (Coriolis) across."""
    w = sp.Symbol("w", real=True)
    s = coordinate("s")
    results = _explained(SLIDER)
    (step,) = results[1].derivation.steps
    assert step.principle.startswith("five-term acceleration")
    terms = _terms(step)
    assert terms["coriolis"] == (0, 2 * w * derivative(s, 1), 0)
    assert terms["centripetal"] == (-w**2 * s, 0, 0)
    assert terms["relative"] == (derivative(s, 2), 0, 0)
    assert terms["euler"] == terms["transport"] == (0, 0, 0)
    velocity = _terms(results[2].derivation.steps[0])
    assert velocity["rotation"] == (0, w * s, 0)
    assert velocity["relative"] == (derivative(s, 1), 0, 0)


def test_angular_velocities_add_along_the_frame_tree():
    results = _explained("coordinates a, b\nframe N\nframe A = rotate(N, z, a)\n"
                         "frame B = rotate(A, x, b)\nframe C = rotate(N, y, 2*t)\n"
                         "find angvel(B, C) in N")
    (step,) = results[1].derivation.steps
    assert step.principle.startswith("addition of angular velocities")
    assert [term.symbol for term in step.terms] == [
        r"\vec{\omega}_{A/N}", r"\vec{\omega}_{B/A}", r"-\vec{\omega}_{C/N}"]
    assert step.terms[-1].value == (0, -2, 0)


def test_angular_acceleration_is_the_derivative_of_the_angular_velocity():
    """A disc spinning at constant rate about an axis that turns: alpha = W x w (1.57)."""
    results = _explained("constants W, p\nframe N\nframe A = rotate(N, z, W*t)\n"
                         "frame D = rotate(A, x, p*t)\nfind angacc(D, N) in A")
    addition, derivative_step = results[1].derivation.steps
    W, p = sp.symbols("W p", real=True)
    assert addition.result == (p, 0, W)
    assert derivative_step.result == (0, W * p, 0)
    rotation = [term for term in derivative_step.terms if term.kind == "rotation"]
    assert sum((sp.Matrix(term.value) for term in rotation), sp.zeros(3, 1)) == \
        sp.Matrix([0, W * p, 0])


def test_a_chain_of_points_has_one_step_per_link():
    results = _explained("constants l, r\ncoordinates q\nframe N\nframe A = rotate(N, z, q)\n"
                         "point O\npoint Q = O + l*N.x\npoint P = Q + r*A.x\n"
                         "find vel(P, N) in A")
    steps = results[1].derivation.steps
    assert [s.setting for s in steps] == ["moving frame N with origin O",
                                          "moving frame A with origin Q"]
    assert steps[0].result == (0, 0, 0)          # Q is fixed in N


def test_seen_from_a_moving_frame_the_first_point_moves():
    """Relative to a frame A turning about Q, the fixed first point O has a velocity of its
    own: v_O/A = -w N.z x (O - Q) = -w N.x, and v_P/A = -w N.x - 2 w N.y."""
    results = _explained("constants w\nframe N\npoint O\npoint Q = O + N.y\n"
                         "frame A = rotate(N, z, w*t) origin Q\n"
                         "point P = O + 2*N.x\nfind vel(P, A) in N")
    first = results[1].derivation.steps[0]
    w = sp.Symbol("w", real=True)
    assert first.principle == "the first point is fixed in the Newtonian frame"
    assert all(equal(a, b) for a, b in zip(first.result, (-w, 0, 0)))
    assert all(equal(a, b) for a, b in zip(results[1].components, (-w, -2 * w, 0)))


def test_a_find_via_a_frame_explains_through_that_frame():
    results = _explained(SLIDER.replace("find acc(P, N) in B", "find acc(P, N) via B in N"))
    find = results[1]
    (step,) = find.derivation.steps
    assert step.setting == "moving frame B with origin O"
    assert [term.kind for term in step.terms] == [term.name for term in find.terms]


def test_composite_and_kinetic_queries_have_no_derivation():
    results = _explained("constants m\nframe N\nframe A = rotate(N, z, 3*t)\npoint O\n"
                         "point P = O + N.x\nparticle P, mass m\n"
                         "find 2*angvel(A, N) in N\nfind kinetic_energy()")
    assert [find.derivation for find in results.finds] == [None, None]


def test_without_explain_no_derivation_is_kept():
    results = dynsym.derive(dynsym.parse(SLIDER))
    assert results[1].derivation is None
