"""Constraint steps: every method's constrained trace ends in the rows it returns."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.model.symbols import coordinate, derivative
from dynsym.trace import explain_eom
from dynsym.trace.constraints import ACCELERATION_LEVEL, CONSTRAINED
from dynsym.trace.eom import row_terms

from ..acceptance.answers import PROBLEMS
from ..models import CARTESIAN_PENDULUM
from .test_newton import same

#: the pendulum's particle in a slot x' = 2 y' instead, on a spring
SLOT = (CARTESIAN_PENDULUM.replace("constants m, g, l", "constants m, g, l, k")
        .replace("constraint x^2 + y^2 = l^2", "constraint x' = 2*y'\nspring P, O: k"))


def _identity(expr):
    return expr


def _trace(text_or_model, method):
    model = dynsym.parse(text_or_model) if isinstance(text_or_model, str) else text_or_model
    eom = derive_eom(model, method)
    return model, eom, explain_eom(model, eom, _identity)


def _rows(derivation):
    return [s for s in derivation.steps if s.principle.startswith(CONSTRAINED)
            or ACCELERATION_LEVEL in s.principle]


@pytest.mark.parametrize("method", ["kane", "lagrange", "newton"])
@pytest.mark.parametrize("text", [CARTESIAN_PENDULUM, SLOT], ids=["cartesian pendulum", "slot"])
def test_the_constrained_steps_are_the_rows(text, method):
    model, eom, derivation = _trace(text, method)
    rows = _rows(derivation)
    assert len(rows) == len(eom.rows())
    for step, row in zip(rows, eom.rows()):
        assert same(step.result[0], row), step.principle
        if step.terms:
            assert same(sum(t.value[0] for t in step.terms), step.result[0])
    for terms, row in zip(row_terms(derivation), eom.rows()):
        if terms:
            assert same(sum(v for _, v in terms), row)


def test_a_configuration_constraint_and_its_rate():
    _, _, derivation = _trace(CARTESIAN_PENDULUM, "lagrange")
    x, y = coordinate("x"), coordinate("y")
    l = sp.Symbol("l", real=True)
    g1 = next(s for s in derivation.steps if s.principle == "configuration constraint 1 (= 0)")
    assert same(g1.result[0], x**2 + y**2 - l**2)
    rate = next(s for s in derivation.steps if "in velocity form" in s.principle)
    assert same(rate.result[0], 2 * x * derivative(x, 1) + 2 * y * derivative(y, 1))
    equation = next(s for s in derivation.steps if s.principle.startswith(CONSTRAINED))
    assert equation.terms[-1].label == "constraint reaction"
    lam = sp.Symbol("lambda_1")
    assert same(equation.terms[-1].value[0], -2 * x * lam)


def test_the_dependent_speed_is_solved_and_eliminated():
    _, _, derivation = _trace(SLOT, "newton")
    x = coordinate("x")
    dependent = next(s for s in derivation.steps if s.principle.startswith("dependent speed"))
    assert dependent.principle == "dependent speed y', solved from the constraints"
    assert same(dependent.result[0], derivative(x, 1) / 2)
    equation = next(s for s in derivation.steps if s.principle.startswith(CONSTRAINED))
    assert [t.label for t in equation.terms] == ["inertia of particle P", "spring force",
                                                 "equation of the dependent speed y'"]


@pytest.mark.parametrize("method", ["kane", "lagrange", "newton"])
def test_the_rolling_disc_trace_is_complete(method):
    """Two rolling constraints: five equations, then two dependent speeds eliminated (or
    two multipliers), the constraints at acceleration level; the rows are the method's."""
    model, eom, derivation = _trace(dynsym.load(PROBLEMS / "rolling_disc.dyn"), method)
    principles = [s.principle for s in derivation.steps]
    assert principles.count("motion constraint 1 (= 0)") == 1
    assert sum(p.startswith("dependent speed") for p in principles) == (
        0 if method == "lagrange" else 2)
    rows = _rows(derivation)
    assert len(rows) == len(eom.rows()) == (7 if method == "lagrange" else 5)
    for step, row in zip(rows, eom.rows()):
        assert same(step.result[0], row), step.principle
