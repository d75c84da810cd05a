"""The gradebook's summary and its CSV exports."""

from __future__ import annotations

import csv
import io

from dynsym.serve.gradebook import EXPORTS, entries
from dynsym.serve.store import Store


def _book():
    store = Store("sqlite://")
    for student, problem, score in [("bob", "p2", 0.5), ("ada", "p1", 1.0), ("bob", "p2", 0.0),
                                    ("ada", "p2", 0.25), ("=cmd", "p1", 0.5)]:
        store.record(student, problem, {}, {"score": score, "results": []})
    return entries(store.submissions())


def test_best_and_latest_per_student_and_problem():
    assert [(e.student, e.problem, e.best, e.latest, e.count) for e in _book()] == [
        ("=cmd", "p1", 0.5, 0.5, 1), ("ada", "p1", 1.0, 1.0, 1), ("ada", "p2", 0.25, 0.25, 1),
        ("bob", "p2", 0.5, 0.0, 2)]


def test_each_export_reads_back_and_no_cell_is_a_formula():
    table = _book()
    plain = list(csv.DictReader(io.StringIO(EXPORTS["plain"](table))))
    assert plain[3]["student"] == "bob" and plain[3]["best"] == "0.5"
    assert plain[0]["student"] == "'=cmd"
    canvas = list(csv.reader(io.StringIO(EXPORTS["canvas"](table))))
    assert canvas[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "p1", "p2"]
    assert canvas[1][0] == "Points Possible" and canvas[3] == ["ada", "", "ada", "ada", "",
                                                               "1.0", "0.25"]
    moodle = list(csv.DictReader(io.StringIO(EXPORTS["moodle"](table))))
    assert moodle[2] == {"Username": "bob", "p1": "", "p2": "0.5"}
