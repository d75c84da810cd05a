"""LMS formats, checked against the field names each system publishes."""

from __future__ import annotations

import csv
import io
import json

import pytest

from dynsym.check.grading import Gradebook, Row
from dynsym.check.lms import (canvas_csv, gradebook_csv, gradescope, moodle_csv,
                              one_submission, prairielearn, write_format)
from dynsym.check.verdict import Report, Verdict
from dynsym.errors import DynsymError

# Gradescope's autograder specification, "Output format" (results.json; the repository
# gradescope/autograder_samples, docs/specs.md): top-level and per-test keys.
GRADESCOPE_TOP = {"score", "execution_time", "output", "output_format", "test_output_format",
                  "test_name_format", "visibility", "stdout_visibility", "extra_data",
                  "tests", "leaderboard"}
GRADESCOPE_TEST = {"score", "max_score", "status", "name", "name_format", "number", "output",
                   "output_format", "tags", "visibility", "extra_data"}
# PrairieLearn's external grading (the repository PrairieLearn/PrairieLearn,
# docs/externalGrading.md: the results that <pl-external-grader-results> renders).
PRAIRIELEARN_TOP = {"gradable", "score", "format_errors", "message", "output", "images",
                    "tests"}
PRAIRIELEARN_TEST = {"name", "description", "points", "max_points", "message", "output",
                     "images"}

REPORT = Report((Verdict("v", True, 1.0, "correct (symbolic)", "symbolic"),
                 Verdict("a", False, 0.5, "forgot the Coriolis term", "mistake"),
                 Verdict("K", False, 0.0, "no answer given", "missing")))


def test_gradescope_results_use_its_fields_and_points():
    results = json.loads(json.dumps(gradescope(REPORT)))
    assert set(results) <= GRADESCOPE_TOP and {"score", "tests"} <= set(results)
    assert all(set(t) <= GRADESCOPE_TEST for t in results["tests"])
    assert results["score"] == 1.5
    assert [(t["name"], t["score"], t["max_score"], t["status"]) for t in results["tests"]] \
        == [("v", 1.0, 1.0, "passed"), ("a", 0.5, 1.0, "failed"), ("K", 0.0, 1.0, "failed")]
    assert results["tests"][1]["output"] == "a: wrong (score 0.5): forgot the Coriolis term"
    unusable = gradescope(None, "not valid TOML")
    assert unusable == {"score": 0.0, "output": "not valid TOML", "tests": []}


def test_prairielearn_results_use_its_fields_and_a_fraction():
    results = prairielearn(REPORT)
    assert set(results) <= PRAIRIELEARN_TOP and all(set(t) <= PRAIRIELEARN_TEST
                                                    for t in results["tests"])
    assert (results["gradable"], results["score"]) == (True, 0.5)
    assert results["message"] == "score: 0.5 (1 of 3 correct, 1 not answered)"
    assert results["tests"][1] == {"name": "a", "points": 0.5, "max_points": 1.0,
                                   "message": "forgot the Coriolis term",
                                   "output": "a: wrong (score 0.5): forgot the Coriolis term"}
    assert prairielearn(None, "bad file")["gradable"] is False


def test_canvas_and_moodle_csv_read_back_with_their_headers():
    scores = {"bob": {"hw1": 0.5}, "ada": {"hw1": 1.0, "hw2": 0.25}, "@x": {"hw2": 1.0}}
    rows = list(csv.reader(io.StringIO(canvas_csv(scores, ["hw1", "hw2"], points=4))))
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "hw1", "hw2"]
    assert rows[1] == ["Points Possible", "", "", "", "", "4", "4"]
    assert rows[2][0] == "'@x" and rows[3] == ["ada", "", "ada", "ada", "", "4.0", "1.0"]
    moodle = list(csv.DictReader(io.StringIO(moodle_csv(scores, ["hw1", "hw2"]))))
    assert moodle[2] == {"Username": "bob", "hw1": "0.5", "hw2": ""}


def _book(*rows):
    return Gradebook(tuple(rows), ("v", "a", "K"))


def test_an_autograder_format_grades_the_one_answers_file(tmp_path):
    book = _book(Row("answers", REPORT), Row("notes.txt", error="not graded: the name does "
                                                                  "not match *.toml"))
    assert one_submission(book, "gradescope")["score"] == 1.5
    path = write_format(book, "prairielearn", tmp_path, "hw1")
    assert path.name == "results.json" and json.loads(path.read_text())["score"] == 0.5
    with pytest.raises(DynsymError, match="grades one answers file .*has 2: a, b"):
        one_submission(_book(Row("a", REPORT), Row("b", REPORT)), "gradescope")
    with pytest.raises(DynsymError, match="has 0: none"):
        one_submission(_book(), "gradescope")


def test_a_gradebook_csv_scores_each_student_out_of_the_results(tmp_path):
    book = _book(Row("ada", REPORT), Row("eve", error="not valid TOML"))
    rows = list(csv.reader(io.StringIO(gradebook_csv(book, "canvas", "hw1"))))
    assert rows[1][-1] == "3" and rows[2][-1] == "1.5" and rows[3][-1] == "0.0"
    assert write_format(book, "moodle", tmp_path, "hw1").name == "gradebook-moodle.csv"
