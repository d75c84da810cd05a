"""Piecewise answers: equal when they agree on every region of the reference; feedback
names the branch by its condition."""

from __future__ import annotations

import pytest
import sympy as sp

from dynsym.check.answers import Answer
from dynsym.check.checker import judge
from dynsym.check.piecewise import piecewise_feedback, same_piecewise, wrong_branches
from dynsym.check.settings import DEFAULT_RTOL, Settings
from dynsym.model.symbols import t
from dynsym.output.printing import latex, text

from .models import oscillator, pendulum

x = sp.Symbol("x", positive=True)
a = sp.Symbol("a", real=True)
EXPECTED = sp.Piecewise((a * t, a < 0), (x * t**2, sp.Eq(a, 0)), (a**2, True))


def test_the_same_branches_are_equal_symbolically():
    decision = same_piecewise(sp.Piecewise((a * t, 0 > a), (x * t**2, sp.Eq(0, a)),
                                           (a**2, True)), EXPECTED)
    assert decision.equal and decision.method == "symbolic"


def test_other_conditions_with_the_same_values_on_every_region_are_equal():
    # a**2 at a = 0 is 0, not x*t**2: only the middle branch's own value counts there
    rewritten = sp.Piecewise((a**2, a > 0), (x * t**2, sp.Eq(a, 0)), (a * t, True))
    assert same_piecewise(rewritten, EXPECTED).equal
    assert same_piecewise(rewritten, EXPECTED).method == "numeric"


def test_a_branch_of_measure_zero_counts():
    without = sp.Piecewise((a * t, a < 0), (a**2, True))
    assert not same_piecewise(without, EXPECTED).equal
    assert wrong_branches(without, EXPECTED) == (1,)
    assert piecewise_feedback(without, EXPECTED).startswith("the branch for a == 0 is wrong")


@pytest.mark.parametrize("answer, message", [
    (sp.Piecewise((-a * t, a < 0), (x * t**2, sp.Eq(a, 0)), (a**2, True)),
     "the branch for a < 0 is wrong: sign error: this is the negative of the expected "
     "result"),
    (sp.Piecewise((a * t, a < 0), (3 * x * t**2, sp.Eq(a, 0)), (a**2, True)),
     "the branch for a == 0 is wrong: off by a constant factor: this is 3 times the "
     "expected result"),
    (sp.Piecewise((a * t, a < 0), (x * t**2, sp.Eq(a, 0)), (a**2 + t, True)),
     "the 'otherwise' branch is wrong: a term is extra: t"),
    (sp.Piecewise((a**2, a < 0), (x * t**2, sp.Eq(a, 0)), (a * t, True)),
     "the condition of the branch for a < 0 is wrong: its value was given otherwise; the "
     "condition of the 'otherwise' branch is wrong: its value was given for a < 0"),
    (sp.Piecewise((a * t, a < 0), (a**2, a > 0)),
     "the branch for a == 0 is missing"),
])
def test_feedback_names_the_branch_and_what_is_wrong_in_it(answer, message):
    assert piecewise_feedback(answer, EXPECTED) == message


def _judged(name, written, ref=None):
    ref = ref or oscillator()
    return judge(ref, Answer(name, written), Settings(), DEFAULT_RTOL)


def test_a_printed_piecewise_result_checks_as_correct_in_both_syntaxes():
    for target in oscillator().targets:
        for written in (text(target.values[0]), latex(target.values[0])):
            verdict = _judged(target.name, written)
            assert verdict.correct, f"{written}: {verdict.feedback}"


def test_a_piecewise_answer_in_the_dsl_syntax():
    assert _judged("h", "cases(a^2 if a > 0, k*t^2 if a == 0, a*t otherwise)").correct
    verdict = _judged("h", "cases(a*t if a < 0, a^2 otherwise)")
    assert not verdict.correct and "the branch for a == 0" in verdict.feedback


def test_a_piecewise_answer_in_latex():
    written = r"\begin{cases} a t & a < 0 \\ k t^{2} & a = 0 \\ a^{2} & \text{otherwise}" \
              r"\end{cases}"
    assert _judged("h", written).correct


def test_one_formula_for_a_piecewise_result_is_missing_a_branch():
    (under, _), *_ = oscillator()["Y"].values[0].args
    verdict = _judged("Y", text(under))
    assert not verdict.correct
    assert "the branch for c^2 - 4*k*m == 0 is missing" in verdict.feedback


def test_a_piecewise_answer_to_a_plain_result_is_compared_as_usual():
    ref = pendulum()
    assert _judged("x", "cases(a + l*sin(theta) if l > 0, 0 otherwise)", ref).correct
    # w is not declared positive: it is sampled with both signs
    assert not _judged("x", "cases(a + l*sin(theta) if w > 0, 0 otherwise)", ref).correct
    assert not _judged("x", "cases(a + l*sin(theta) if w < 0, 0 otherwise)", ref).correct


def test_a_vector_for_a_piecewise_result_is_the_wrong_kind():
    verdict = _judged("h", "a*N.x")
    assert not verdict.correct and "cases(" in verdict.feedback
