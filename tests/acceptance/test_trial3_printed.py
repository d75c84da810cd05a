"""The third trial round's results as the text report prints them (``derive``), each read
back with the DSL's reader and compared with the unprinted value at random signed points:
forms a textbook writes (one fraction, one root, the positive term first), none of them
changing a value."""

from __future__ import annotations

import re

import pytest
import sympy as sp

from dynsym.dsl.parser import parse_expression
from dynsym.expr.evaluate import Evaluator
from dynsym.output.formats import text_report
from dynsym.queries.functions import FUNCTIONS

from .answers import equal
from .test_trial3 import TRIAL


def _printed(name: str) -> tuple[object, dict[str, str]]:
    """The problem's model and its report's printed values by label (a find's name, a
    solved unknown's name)."""
    model, results = TRIAL.derived(name)
    report = text_report(results)
    values = dict(re.findall(r"^\[\d+\] (\w+) = .*\n +(?:= )?(.*)$", report, re.M))
    values.update(re.findall(r"^ +(\w+'*) = (.*)$", report, re.M))
    return model, values, results


def _read(model, written: str):
    return Evaluator(model, functions=FUNCTIONS).scalar(parse_expression(written))


def test_the_crank_sliders_piston_acceleration_is_over_one_denominator():
    """It printed as a 49-operation sum of six fractions in cos(phi)."""
    model, printed, results = _printed("crank_slider")
    written = printed["aP"]
    assert sp.count_ops(_read(model, written)) <= 20, written
    assert equal(_read(model, written), results["aP"].value)


def test_the_conical_pendulums_rate_is_one_root():
    """sympy splits sqrt(g/(l cos(th0))) into three roots for positive g and l."""
    model, printed, results = _printed("conical_pendulum")
    written = printed["psi'"]
    assert written == "sqrt(g/(l*cos(th0)))"
    ((_, rate),) = results.solutions[0].values
    assert equal(_read(model, written), rate)


def _first_entry(written: str) -> str:
    return written.strip("[]")


def test_the_damped_pendulums_eigenvalues_are_the_quadratic_formula():
    """They printed (-3*c/2 - sqrt(-1200*K*l^2*m + 900*c^2 - 5886*l^3*m^2)/20)/(l^2*m): a
    fraction in a fraction, the radicand scaled by 400 (g = 9.81 put in before the roots
    were found)."""
    model, printed, results = _printed("damped_compound_pendulum")
    written = _first_entry(printed["lam"])
    assert written == "(-3*c - sqrt(9*c^2 - 12*K*l^2*m - 58.86*l^3*m^2))/(2*l^2*m)"
    assert equal(_read(model, written), results["lam"].matrix[0][0])


@pytest.mark.parametrize("name, label, written", [
    ("hooke_joint", "ratio", "cos(beta)/(1 - sin(beta)^2*cos(q)^2)"),
    ("hooke_joint", "q2'", "w*cos(beta)/(1 - sin(beta)^2*cos(q)^2)"),
    ("satellite_pitch", "p", "sqrt((3*I2 - 3*I1)/I3)*abs(n)"),
    ("bead_on_hoop", "lam_off", "-sqrt(96.2361 - Omega^4*R^2)/(Omega*R)"),
])
def test_sums_lead_with_a_positive_term_where_the_minus_can_go(name, label, written):
    """They printed -cos(beta)/(sin(beta)^2*cos(q)^2 - 1), sqrt(-3*I1 + 3*I2)/sqrt(I3)
    and sqrt(-Omega^4*R^2 + 96.2361)."""
    model, printed, results = _printed(name)
    assert _first_entry(printed[label]) == written
    finds = {find.name: find for find in results.finds}
    if label not in finds:
        ((_, value),) = results.solutions[0].values
    else:
        value = finds[label].value if finds[label].matrix is None else finds[label].matrix[0][0]
    assert equal(_read(model, written), value)
