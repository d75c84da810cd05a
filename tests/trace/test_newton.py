"""The Newton-Euler trace: its equations are the derivation's rows, its terms add up, and
each term says where it comes from."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.trace import explain_eom
from dynsym.trace.eom import row_terms

from ..acceptance.answers import PROBLEMS
from ..eom.test_equations import PENDULUM
from ..kinetics.test_loads import EVERYTHING
from .test_eom import PENDULUM_ON_SPRING, POTENTIAL, SPEEDS, TOP

NEWTON_PROBLEMS = sorted(p.relative_to(PROBLEMS).as_posix() for p in PROBLEMS.rglob("*.dyn")
                         if "\neom newton" in p.read_text(encoding="utf-8"))


def _identity(expr):
    return expr


def same(a, b) -> bool:
    """Symbolically equal."""
    difference = sp.expand(a - b)
    return difference == 0 or sp.simplify(difference) == 0


def _trace(model):
    eom = derive_eom(model, "newton")
    return eom, explain_eom(model, eom, _identity)


def _equations(derivation):
    return [s for s in derivation.steps if s.principle.startswith("Newton-Euler equation")]


MODELS = {"pendulum": PENDULUM, "pendulum on a spring": PENDULUM_ON_SPRING, "top": TOP,
          "top with speeds": SPEEDS, "every load": EVERYTHING, "potential": POTENTIAL}


@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_equations_are_the_newton_rows(name):
    eom, derivation = _trace(dynsym.parse(MODELS[name]))
    equations = _equations(derivation)
    assert len(equations) == len(eom.generalized_speeds) == len(eom.rows())
    for step, row in zip(equations, eom.rows()):
        assert same(step.result[0], row), step.principle
        assert same(sum(term.value[0] for term in step.terms), step.result[0])


@pytest.mark.parametrize("name", NEWTON_PROBLEMS)
def test_the_seed_examples_traces_are_their_equations(name):
    model = dynsym.load(PROBLEMS / name)
    eom, derivation = _trace(model)
    for step, row in zip(_equations(derivation), eom.rows()):
        assert same(step.result[0], row), step.principle


def test_every_vector_step_adds_up_in_its_own_basis():
    _, derivation = _trace(dynsym.parse(TOP))
    vector_steps = [s for s in derivation.steps if s.basis is not None and s.terms]
    assert len(vector_steps) >= 3 and {s.basis for s in vector_steps} <= {"N", "B"}
    for step in vector_steps:
        for i, component in enumerate(step.result):
            assert same(sum(t.value[i] for t in step.terms), component), step.principle


def test_the_top_has_weight_acceleration_and_euler_steps_with_the_gyroscopic_term():
    _, derivation = _trace(dynsym.parse(TOP))
    principles = [s.principle for s in derivation.steps]
    assert principles[0] == "free-body diagram: loads at point G"
    assert "Newton's second law m a = F for body top" in principles
    euler = next(s for s in derivation.steps if s.principle.startswith("Euler's equation"))
    assert "about the mass centre G" in euler.principle
    assert [t.kind for t in euler.terms] == ["spin", "gyroscopic"]
    theta = _equations(derivation)[1]
    assert [t.label for t in theta.terms] == [
        "inertia of body top", "rate of spin [I] alpha of body top",
        "gyroscopic term w x H of body top", "weight"]
    m, g, L = (sp.Symbol(n, real=True) for n in ("m", "g", "L"))
    theta_q = dynsym.model.symbols.coordinate("theta")
    assert same(theta.terms[-1].value[0], -m * g * L * sp.sin(theta_q))


def test_loads_are_labelled_by_origin():
    _, derivation = _trace(dynsym.parse(PENDULUM_ON_SPRING))
    loads = derivation.steps[0]
    assert loads.principle == "free-body diagram: loads at point C"
    assert [t.kind for t in loads.terms] == ["spring", "damper", "weight"]
    kinds = {t.kind for s in _equations(derivation) for t in s.terms}
    assert kinds == {"inertia", "spring", "damper", "weight", "applied couple"}


def test_row_terms_name_the_newton_terms_and_add_up():
    eom, derivation = _trace(dynsym.parse(PENDULUM_ON_SPRING))
    rows = row_terms(derivation)
    assert [label for label, _ in rows[0]] == ["inertia of particle C", "inertia of particle P",
                                               "spring force", "damper force"]
    for terms, row in zip(rows, eom.rows()):
        assert same(sum(value for _, value in terms), row)


def test_every_kind_of_load_has_its_term():
    _, derivation = _trace(dynsym.parse(EVERYTHING))
    kinds = {t.kind for s in _equations(derivation) for t in s.terms}
    assert kinds == {"inertia", "spin", "weight", "spring", "damper", "drag", "applied force",
                     "applied couple", "torsion spring", "potential"}
