"""The outcome of checking: a verdict per answer, a report per answers file.

Examples
--------
>>> report = Report((Verdict("v", True, 1.0, "correct (symbolic)"),
...                  Verdict("a", False, 0.0, "sign error")))
>>> report.to_dict()
{'score': 0.5, 'results': [{'name': 'v', 'correct': True, 'score': 1.0, 'feedback': 'correct (symbolic)'}, {'name': 'a', 'correct': False, 'score': 0.0, 'feedback': 'sign error'}], 'unanswered': [], 'unreadable': []}
>>> print(report.text())
v: correct (symbolic)
a: wrong (score 0): sign error
score: 0.5 (1 of 2 correct)
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from ..output.latex import escape_text


@dataclass(frozen=True)
class Verdict:
    """One answer: right or wrong, its score (0..1) and the feedback."""

    name: str
    correct: bool
    score: float
    feedback: str
    method: str = ""   # what decided: "symbolic", "numeric", "undecided", "mistake",
                       # "dimension" (the answer's dimension is wrong), "missing" (no
                       # answer was given) or "unusable" (it could not be read)
    errors: tuple[str, ...] = ()   # an unusable answer's errors, rendered with carets
    counts: bool = True            # False: an answer to a result that does not count (a
                                   # solve's value no setting requires): checked, not scored

    @property
    def answered(self) -> bool:
        return self.method != "missing"

    def to_dict(self) -> dict:
        out = {"name": self.name, "correct": self.correct, "score": self.score,
               "feedback": self.feedback}
        return out if self.counts else {**out, "counted": False}

    def line(self) -> str:
        if not self.counts:
            return f"{self.name}: {'' if self.correct else 'wrong, '}" \
                   f"{self.feedback} (not counted)"
        if self.correct:
            return f"{self.name}: {self.feedback}"
        return f"{self.name}: wrong (score {self.score:g}): {self.feedback}"

    def _repr_latex_(self) -> str:
        """The verdict's line, upright (Jupyter's display)."""
        return f"$\\displaystyle \\text{{{escape_text(self.line())}}}$"


@dataclass(frozen=True)
class Report:
    """All verdicts of one answers file; the score is the mean of those that count (an
    answer to a result that does not count is checked, and leaves the score as it is)."""

    results: tuple[Verdict, ...]

    @property
    def counted(self) -> tuple[Verdict, ...]:
        return tuple(v for v in self.results if v.counts)

    @property
    def score(self) -> float:
        if not self.counted:
            return 0.0
        return round(sum(v.score for v in self.counted) / len(self.counted), 6)

    @property
    def unanswered(self) -> tuple[str, ...]:
        """The results that count and have no answer (each scored 0)."""
        return tuple(v.name for v in self.results if not v.answered)

    @property
    def unreadable(self) -> tuple[str, ...]:
        """The answers that could not be read (each scored 0, its feedback saying where)."""
        return tuple(v.name for v in self.results if v.method == "unusable")

    @property
    def all_correct(self) -> bool:
        return bool(self.results) and all(v.correct for v in self.results)

    @property
    def errors(self) -> tuple[str, ...]:
        """The rendered errors of the answers that could not be read (file order)."""
        return tuple(e for v in self.results for e in v.errors)

    def to_dict(self) -> dict:
        return {"score": self.score, "results": [v.to_dict() for v in self.results],
                "unanswered": list(self.unanswered), "unreadable": list(self.unreadable)}

    def json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def text(self) -> str:
        return "\n".join(self._lines())

    def _lines(self) -> list:
        """A line per answer, then the score line: the answers that count (how many are
        right, not answered, unreadable), then those that do not, by name (each said once:
        ``1 more answered, not counted: v (unreadable)``)."""
        right = sum(v.correct for v in self.counted)
        missing = f", {len(self.unanswered)} not answered" if self.unanswered else ""
        unreadable = sum(v.method == "unusable" for v in self.counted)
        unread = f", {unreadable} unreadable" if unreadable else ""
        extra = [v.name + (" (unreadable)" if v.method == "unusable" else "")
                 for v in self.results if not v.counts]
        aside = f"; {len(extra)} more answered, not counted: {', '.join(extra)}" if extra \
            else ""
        return [v.line() for v in self.results] + [
            f"score: {self.score:g} ({right} of {len(self.counted)} correct{missing}{unread}"
            f"{aside})"]

    def _repr_latex_(self) -> str:
        """The text report's lines, upright (Jupyter's display)."""
        rows = " \\\\ ".join(rf"\text{{{escape_text(line)}}}" for line in self._lines())
        return f"$\\displaystyle \\begin{{array}}{{l}}{rows}\\end{{array}}$"


#: Report writers of ``dynsym check --format``.
REPORT_FORMATS = {"text": Report.text, "json": Report.json}
