"""The instructor's gradebook: each student's best and latest submission of each problem.

Examples
--------
>>> from dynsym.serve.store import Store
>>> store = Store("sqlite://")
>>> for score in (0.5, 1.0, 0.25):
...     _ = store.record("ada", "spin", {}, {"score": score})
>>> [(e.student, e.best, e.latest, e.count) for e in entries(store.submissions())]
[('ada', 1.0, 0.25, 3)]
>>> print(plain_csv(entries(store.submissions())), end="")
student,problem,best,latest,submissions,last_submitted
ada,spin,1.0,0.25,3,...
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from datetime import datetime

from ..check.grading import neutral
from ..check.lms import GRADEBOOK_CSV
from .store import Submission


@dataclass(frozen=True)
class Entry:
    """One student's standing on one problem."""

    student: str
    problem: str
    best: float
    latest: float
    count: int
    last: datetime
    latest_report: dict
    latest_answers: dict


def entries(submissions: list[Submission]) -> list[Entry]:
    """The entries of ``submissions`` (oldest first), by student then problem."""
    found: dict[tuple[str, str], Entry] = {}
    for s in submissions:
        before = found.get((s.student, s.problem))
        best = s.score if before is None else max(before.best, s.score)
        count = 1 if before is None else before.count + 1
        found[(s.student, s.problem)] = Entry(s.student, s.problem, best, s.score, count,
                                              s.received, s.report, s.answers)
    return [found[key] for key in sorted(found)]


def plain_csv(table: list[Entry]) -> str:
    """``student,problem,best,latest,submissions,last_submitted``, one row per entry."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", "problem", "best", "latest", "submissions", "last_submitted"])
    for e in table:
        writer.writerow(map(neutral, [e.student, e.problem, e.best, e.latest, e.count,
                                      e.last.isoformat(timespec="seconds")]))
    return out.getvalue()


def lms_csv(table: list[Entry], lms: str) -> str:
    """Each student's best score of each problem (an assignment column each, out of 1),
    as ``lms``'s gradebook import (``canvas`` or ``moodle``)."""
    scores: dict[str, dict[str, float]] = {}
    for e in table:
        scores.setdefault(e.student, {})[e.problem] = e.best
    problems = sorted({e.problem for e in table})
    return GRADEBOOK_CSV[lms](scores, problems)


#: The gradebook's CSV exports by name.
EXPORTS = {"plain": plain_csv, **{lms: (lambda table, lms=lms: lms_csv(table, lms))
                                  for lms in GRADEBOOK_CSV}}
