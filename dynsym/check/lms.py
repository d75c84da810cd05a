"""Grades in the formats of learning-management systems.

* Gradescope's autograder ``results.json``: ``score`` (points), ``output``, and
  ``tests[]``, each with ``name``, ``score``, ``max_score``, ``status`` and ``output``
  (one test per result, worth one point).
* PrairieLearn's external-grader ``results.json``: ``gradable``, ``score`` (0 to 1),
  ``message``, ``output`` and ``tests[]`` with ``name``, ``points``, ``max_points``,
  ``message`` and ``output`` (PrairieLearn shows the whole object as the submission's
  feedback).
* Gradebook CSV files to import: Canvas's (``Student``, ``ID``, ``SIS User ID``, ``SIS
  Login ID``, ``Section``, then one column per assignment, after a ``Points Possible``
  row) and Moodle's (``Username``, then one column per grade item; each student's row is
  matched on the username).

Scores are the checker's: each result 0 to 1 (an anticipated mistake may give part).
Every CSV cell a spreadsheet would read as a formula starts with ``'``.

Examples
--------
>>> from dynsym.check.verdict import Report, Verdict
>>> report = Report((Verdict("v", True, 1.0, "correct (symbolic)"),
...                  Verdict("a", False, 0.0, "sign error")))
>>> results = gradescope(report)
>>> results["score"], [(t["name"], t["score"], t["max_score"]) for t in results["tests"]]
(1.0, [('v', 1.0, 1.0), ('a', 0.0, 1.0)])
>>> prairielearn(report)["score"]
0.5
>>> print(canvas_csv({"ada": {"hw1": 0.5}}, ["hw1"]), end="")
Student,ID,SIS User ID,SIS Login ID,Section,hw1
Points Possible,,,,,1
ada,,ada,ada,,0.5
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from .grading import Gradebook, SubmissionError, neutral, replace_file
from .verdict import Report

def _table(rows) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in rows:
        writer.writerow(map(neutral, row))
    return out.getvalue()


def gradescope(report: Report | None, error: str | None = None) -> dict:
    """Gradescope's ``results.json`` of one submission (``error``: why it was unusable)."""
    if report is None:
        return {"score": 0.0, "output": error or "the submission could not be graded",
                "tests": []}
    tests = [{"name": v.name, "score": v.score if v.counts else 0.0,
              "max_score": 1.0 if v.counts else 0.0,
              "status": "passed" if v.correct else "failed", "output": v.line()}
             for v in report.results]
    return {"score": round(sum(v.score for v in report.counted), 6),
            "output": report.text(), "tests": tests}


def prairielearn(report: Report | None, error: str | None = None) -> dict:
    """PrairieLearn's external-grader ``results.json`` of one submission."""
    if report is None:
        message = error or "the submission could not be graded"
        return {"gradable": False, "score": 0.0, "message": message, "output": message,
                "tests": []}
    message = report.text().splitlines()[-1]
    tests = [{"name": v.name, "points": v.score if v.counts else 0.0,
              "max_points": 1.0 if v.counts else 0.0,
              "message": v.feedback, "output": v.line()} for v in report.results]
    return {"gradable": True, "score": report.score, "message": message,
            "output": report.text(), "tests": tests}


def canvas_csv(scores: dict[str, dict[str, float]], assignments, points: float = 1.0
               ) -> str:
    """Canvas's gradebook import: one row per student (by SIS user and login ID), one
    column per assignment scored out of ``points``."""
    head = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", *assignments]
    possible = ["Points Possible", "", "", "", "", *(f"{points:g}" for _ in assignments)]
    rows = [[student, "", student, student, "",
             *(_points(marks.get(a), points) for a in assignments)]
            for student, marks in sorted(scores.items())]
    return _table([head, possible, *rows])


def moodle_csv(scores: dict[str, dict[str, float]], assignments, points: float = 1.0
               ) -> str:
    """Moodle's grade import (``Username`` mapped to the user, each grade item a column)."""
    rows = [[student, *(_points(marks.get(a), points) for a in assignments)]
            for student, marks in sorted(scores.items())]
    return _table([["Username", *assignments], *rows])


def _points(score: float | None, points: float):
    return "" if score is None else round(score * points, 6)


#: Gradebook CSV writers by LMS: ``(scores, assignments) -> text``.
GRADEBOOK_CSV = {"canvas": canvas_csv, "moodle": moodle_csv}

#: One submission's results file by autograder: ``(report, error) -> JSON object``.
RESULTS = {"gradescope": gradescope, "prairielearn": prairielearn}


def one_submission(book: Gradebook, lms: str) -> dict:
    """The ``results.json`` of ``lms`` (:data:`RESULTS`) for the one graded file of
    ``book`` (an autograder's submission folder; other entries are ignored).

    Raises
    ------
    SubmissionError
        The folder has no answers file, or more than one.
    """
    graded = [row for row in book.rows if row.graded]
    if len(graded) != 1:
        names = ", ".join(row.student for row in graded) or "none"
        raise SubmissionError(f"the {lms} format grades one answers file (*.toml); the "
                          f"submission has {len(graded)}: {names}")
    row, = graded
    return RESULTS[lms](row.report, row.error)


def gradebook_csv(book: Gradebook, lms: str, assignment: str) -> str:
    """``book`` as ``lms``'s gradebook import (:data:`GRADEBOOK_CSV`), its score in the
    column ``assignment`` (the total out of the number of results)."""
    points = float(len(book.names) or 1)
    scores = {row.student: {assignment: row.score} for row in book.rows}
    return GRADEBOOK_CSV[lms](scores, [assignment], points)


def write_unusable(lms: str, folder, error: SubmissionError) -> Path:
    """Write the ``results.json`` of ``lms`` (:data:`RESULTS`) for a submission that
    could not be graded, scoring 0, its output saying why (without it, Gradescope shows
    the student only that the autograder produced no results)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "results.json"
    replace_file(path, json.dumps(RESULTS[lms](None, str(error)), indent=2) + "\n")
    return path


def write_format(book: Gradebook, lms: str, folder, assignment: str) -> Path:
    """Write ``book`` in ``lms``'s format into ``folder``: ``results.json`` (one
    submission) or ``gradebook-LMS.csv``; return the file written (replaced whole)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if lms in RESULTS:
        path, text = folder / "results.json", json.dumps(one_submission(book, lms), indent=2)
    else:
        path, text = folder / f"gradebook-{lms}.csv", gradebook_csv(book, lms, assignment)
    replace_file(path, text + ("\n" if not text.endswith("\n") else ""))
    return path


#: ``dynsym grade --format``: dynsym's own (gradebook.csv and grades.json, the summary as
#: text or JSON) and the LMS formats.
GRADE_FORMATS = ("text", "json", *RESULTS, *GRADEBOOK_CSV)
