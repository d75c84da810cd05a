"""The third trial round's results as the text report prints them (``derive``), each read
back with the DSL's reader and compared with the unprinted value at random signed points:
forms a textbook writes (one fraction, one root, the positive term first), none of them
changing a value."""

from __future__ import annotations

import re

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
