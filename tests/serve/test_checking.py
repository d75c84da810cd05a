"""Submissions checked by the existing checker."""

from __future__ import annotations

import pytest

from dynsym.serve.catalogue import Catalogue
from dynsym.serve.checking import Checker, SubmissionError, answer_sheet

from .conftest import RIGHT


def test_a_submission_is_checked_as_an_answers_file(problems):
    problem = Catalogue(problems).get("slotted")
    checker = Checker(jobs=1)
    report = checker.check(problem, {**RIGHT, "a": "36*N.y", "zz": "1", "sdot": " "})
    # zz names no result: checked (unusable), not counted in the score of the four results
    assert report["score"] == 0.5 and report["unanswered"] == ["sdot"]
    verdicts = {r["name"]: r for r in report["results"]}
    assert verdicts["v"]["correct"] and not verdicts["a"]["correct"]
    assert "sign error" in verdicts["a"]["feedback"]
    assert verdicts["zz"]["feedback"] == ("unusable answer: answer zz:1:1: there is no result "
                                          "named 'zz'; expected one of v, a, sdot, a_n, "
                                          "theta', theta''")
    assert verdicts["zz"]["counted"] is False and "counted" not in verdicts["a"]
    assert checker.check(problem, RIGHT)["score"] == 1.0


@pytest.mark.parametrize("answers, message", [
    ([], "must be an object"),
    ({"v": None}, "the answer 'v' is not a text"),
    ({str(i): "1" for i in range(101)}, "101 answers, more than the limit of 100"),
    ({"v": "x" * 20_001}, "longer than 20000 characters"),
])
def test_a_submission_that_is_not_answers_is_refused(answers, message):
    with pytest.raises(SubmissionError, match=message):
        answer_sheet(answers)
