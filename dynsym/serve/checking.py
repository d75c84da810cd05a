"""A submission from the page or the API, checked by the existing checker.

The answers come as a JSON object ``{name: text}``, as in an answers file's ``[answers]``
table; they are checked as ``dynsym grade`` checks a student's file
(:func:`~dynsym.check.checker.check_in_child`: one limited child, each answer under its
time limit; an unusable answer is a wrong one whose feedback says why), and the report is
``dynsym check --format json``'s object. At most ``jobs`` checks run at once.

Examples
--------
>>> sheet = answer_sheet({"v": "3*N.x"})
>>> [(a.name, a.text) for a in sheet.answers]
[('v', '3*N.x')]
>>> answer_sheet({"v": 3})
Traceback (most recent call last):
...
dynsym.serve.checking.SubmissionError: error: the answer 'v' is not a text (a JSON string)
"""

from __future__ import annotations

import os
import threading

from ..check.answers import Answer, AnswerSheet
from ..check.checker import check_in_child
from ..errors import DynsymError, Source
from .catalogue import Problem


class SubmissionError(DynsymError, ValueError):
    """A submission that is not a JSON object of answers."""


def answer_sheet(answers, limit: int = 100, size: int = 20_000) -> AnswerSheet:
    """The answers of a JSON object ``{name: text}``: at most ``limit`` answers of at most
    ``size`` characters each.

    Raises
    ------
    SubmissionError
        Not an object of strings, or too many or too long answers.
    """
    if not isinstance(answers, dict):
        raise SubmissionError("'answers' must be an object {name: answer text}")
    if len(answers) > limit:
        raise SubmissionError(f"{len(answers)} answers, more than the limit of {limit}")
    sheet = []
    for name, text in answers.items():
        if not isinstance(text, str):
            raise SubmissionError(f"the answer '{name}' is not a text (a JSON string)")
        if len(text) > size:
            raise SubmissionError(f"the answer '{name}' is longer than {size} characters")
        if text.strip():
            sheet.append(Answer(str(name), text, 1, 1, Source(f"answer {name}", text)))
    return AnswerSheet(tuple(sheet), "<submission>")


#: Verdicts a checker remembers per problem before it starts again from none.
MEMO_LIMIT = 20_000


class Checker:
    """Checks submissions, at most ``jobs`` at a time (default: the number of CPUs), an
    answer written alike before checked once per problem (up to :data:`MEMO_LIMIT`
    remembered verdicts)."""

    def __init__(self, jobs: int | None = None):
        self._slots = threading.BoundedSemaphore(jobs or os.cpu_count() or 1)
        self._memos: dict[str, dict] = {}

    def check(self, problem: Problem, answers) -> dict:
        """The report of ``answers`` (``dynsym check --format json``'s object)."""
        sheet = answer_sheet(answers, limit=len(problem.reference.names) + 10,
                             size=problem.settings.limits.max_statement_chars)
        memo = self._memos.setdefault(problem.name, {})
        if len(memo) > MEMO_LIMIT:
            memo.clear()
        with self._slots:
            report = check_in_child(problem.reference, sheet, problem.settings, memo)
        return report.to_dict()
