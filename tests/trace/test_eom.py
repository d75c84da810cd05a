"""Derivation traces of the equations of motion: recomputed step by step in plain sympy,
they must give the same rows as the fast derivations of :mod:`dynsym.eom`."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.trace import explain_eom

from ..acceptance.answers import equal

PENDULUM_ON_SPRING = """
constants m1, m2, l, k, c, g, T
coordinates x, theta
frame N
frame A = rotate(N, z, theta)
point O
point C = O + x*N.x
point P = C - l*A.y
particle C, mass m1
particle P, mass m2
spring C, O: k
damper C, O: c
torque A: T*N.z
gravity -g*N.y
"""

TOP = """
constants m, g, L, I1, I3
coordinates psi, theta, phi
frame N
frame B = euler(N, zxz, psi, theta, phi)
point O
point G = O + L*B.z
body top: frame B, center G, mass m, inertia I1, I1, I3
gravity -g*N.z
"""

SPEEDS = TOP.replace("euler(N, zxz, psi, theta, phi)",
                     "euler(N, zxz, psi, theta, phi) speeds w1, w2, w3")

POTENTIAL = """
constants m, k4
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
potential k4*x^4/4
"""

MODELS = {"pendulum on a spring": PENDULUM_ON_SPRING, "top": TOP, "potential": POTENTIAL}


def _identity(expr):
    return expr


def _rows(model, method):
    eom = derive_eom(model, method)
    return eom, explain_eom(model, eom, _identity)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_lagrange_trace_gives_the_lagrange_rows(name):
    eom, derivation = _rows(dynsym.parse(MODELS[name]), "lagrange")
    equations = [s for s in derivation.steps if s.principle.startswith("Lagrange's equation")]
    assert len(equations) == len(eom.coordinates)
    for step, row in zip(equations, eom.rows()):
        assert equal(step.result[0], row), step.principle
        assert equal(sum(term.value[0] for term in step.terms), step.result[0])


@pytest.mark.parametrize("text", [PENDULUM_ON_SPRING, TOP, SPEEDS, POTENTIAL],
                         ids=["pendulum on a spring", "top", "top with speeds", "potential"])
def test_kane_trace_gives_the_kane_rows(text):
    """``F_r + F_r* = 0`` is the row ``M u' - f = 0`` with the other sign."""
    eom, derivation = _rows(dynsym.parse(text), "kane")
    equations = [s for s in derivation.steps if s.principle.startswith("Kane's equation")]
    assert len(equations) == len(eom.generalized_speeds)
    for step, row in zip(equations, eom.rows()):
        assert equal(step.result[0], -row), step.principle


def test_kane_terms_are_grouped_by_point_and_mass():
    eom, derivation = _rows(dynsym.parse(PENDULUM_ON_SPRING), "kane")
    active = derivation.steps[0]
    assert active.principle == "generalized active force for x'"
    assert [term.label for term in active.terms] == ["loads at C"]   # gravity on P: 0
    inertia = derivation.steps[1]
    assert [term.label for term in inertia.terms] == ["inertia of particle C",
                                                      "inertia of particle P"]
    torque = derivation.steps[3]
    assert [term.label for term in torque.terms] == ["loads at P", "couples on A"]
    T = sp.Symbol("T", real=True)
    assert [term.value for term in torque.terms if term.label == "couples on A"] == [(T,)]


def test_kinetic_energy_is_split_by_mass():
    _, derivation = _rows(dynsym.parse(PENDULUM_ON_SPRING), "lagrange")
    energy = derivation.steps[0]
    assert [term.label for term in energy.terms] == ["particle C", "particle P"]
    x = dynsym.model.symbols.coordinate("x")
    m1 = sp.Symbol("m1", real=True)
    assert equal(energy.terms[0].value[0], m1 * sp.diff(x, dynsym.model.symbols.t)**2 / 2)


def test_derive_with_explain_keeps_the_eom_derivation():
    results = dynsym.derive(dynsym.parse(POTENTIAL + "eom lagrange"), explain=True)
    assert results.eom_derivation.steps[-1].principle == "Lagrange's equation for x (= 0)"
    assert dynsym.derive(dynsym.parse(POTENTIAL + "eom lagrange")).eom_derivation is None


@pytest.mark.parametrize("method", ["kane", "lagrange"])
def test_row_terms_add_up_to_the_rows(method):
    from dynsym.trace.eom import row_terms
    eom, derivation = _rows(dynsym.parse(PENDULUM_ON_SPRING), method)
    rows = row_terms(derivation)
    assert len(rows) == len(eom.coordinates)
    for terms, row in zip(rows, eom.rows()):
        assert len(terms) > 1
        assert equal(sum(value for _, value in terms), row)


@pytest.mark.parametrize("text", [TOP, SPEEDS], ids=["top", "top with speeds"])
def test_kane_names_a_body_gyroscopic_term(text):
    """The top's rows have a term "gyroscopic term w x H of body top", which with the
    rest of its inertia adds up to the row; check feedback names it when it is left out."""
    from dynsym.check.equivalence import Tolerance
    from dynsym.check.feedback import equation_feedback
    from dynsym.check.reference import reference
    ref = reference(dynsym.parse(text + "eom kane"))
    named = 0
    for target in (t for t in ref.targets if t.kind == "equation"):
        terms = {term.name: term.components[0] for term in target.terms}
        assert equal(sum(terms.values()), target.values[0])
        gyroscopic = terms.get("gyroscopic term w x H of body top", 0)
        if gyroscopic != 0:
            named += 1
            message = equation_feedback(target.values[0] - gyroscopic, target.values[0],
                                        Tolerance(), target.terms)
            assert "gyroscopic" in message, message
    assert named


def test_lagrange_names_the_mass_of_a_missing_rate_or_gradient():
    """Lagrange's rows are split mass by mass into the rate ``d/dt dT_m/dq'`` and the
    gradient ``-dT_m/dq`` (then ``dV/dq``, ``-Q``); check feedback names the body whose
    kinetic-energy gradient an answer leaves out. (A body's gyroscopic term is part of both
    its rate and its gradient, so Lagrange's rows do not name it; Kane's do.)"""
    from dynsym.check.equivalence import Tolerance
    from dynsym.check.feedback import equation_feedback
    from dynsym.check.reference import reference
    ref = reference(dynsym.parse(TOP + "eom lagrange"))
    named = 0
    for target in (t for t in ref.targets if t.kind == "equation"):
        terms = {term.name: term.components[0] for term in target.terms}
        assert equal(sum(terms.values()), target.values[0])
        assert "gyroscopic term w x H of body top" not in terms
        gradient = terms.get("gradient of the kinetic energy of body top", 0)
        if gradient != 0 and len(terms) > 2:
            named += 1
            message = equation_feedback(target.values[0] - gradient, target.values[0],
                                        Tolerance(), target.terms)
            assert "gradient of the kinetic energy of body top" in message, message
    assert named


def test_lagrange_terms_say_their_sign_in_the_text():
    """The text printed ``gradient of the kinetic energy of particle P`` beside the value
    of ``-dT/dtheta`` (the term as Lagrange's equation adds it): each term now shows its
    formula, as the LaTeX does."""
    from dynsym.output.derivation import derivation_text
    _, derivation = _rows(dynsym.parse(PENDULUM_ON_SPRING), "lagrange")
    text = derivation_text(derivation)
    assert "gradient of the kinetic energy of particle P (-dT/dtheta)" in text
    assert "rate of the generalized momentum of particle P (d/dt dT/dtheta')" in text
    assert "gradient of the potential energy (dV/dx)" in text
    assert "generalized force of the non-conservative loads (-Q_x)" in text


def test_the_constrained_rows_negate_a_gyroscopic_term_once():
    """A constrained top's rows hold each Kane term negated: the gyroscopic
    ``-(w x H) . w_r`` becomes ``(w x H) . w_r`` in the LaTeX, not ``--(w x H) . w_r``
    (a document printed ``- -(...)``)."""
    from dynsym.trace.eom import equation_terms
    model = dynsym.parse(TOP.replace("center G", "center O") + "constraint psi' = theta'\n"
                         + "eom kane")
    derivation = explain_eom(model, derive_eom(model), _identity)
    symbols = [term.symbol for row in equation_terms(derivation.steps) for term in row]
    assert any(s.startswith(r"\left(\vec\omega") for s in symbols), symbols
    assert not any(s.startswith("--") for s in symbols), symbols


def test_kane_leaves_out_the_inertia_of_a_mass_the_speed_does_not_move():
    from benchmarks.eom_derivation import pendulum_dsl
    eom, derivation = _rows(dynsym.parse(pendulum_dsl(3) + "eom kane\n"), "kane")
    inertia = [s for s in derivation.steps if s.principle.startswith("generalized inertia")]
    assert [[term.label for term in step.terms] for step in inertia] == [
        ["inertia of particle P1", "inertia of particle P2", "inertia of particle P3"],
        ["inertia of particle P2", "inertia of particle P3"],
        ["inertia of particle P3"]]
    for step in inertia:             # the terms left still add up to the step's result
        assert equal(sum(term.value[0] for term in step.terms), step.result[0])
