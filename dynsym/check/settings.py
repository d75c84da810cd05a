"""The instructor's check file: tolerance, limits, required answers and common mistakes.

It sits next to the problem (``ex1_06_slotted_guide.dyn`` ->
``ex1_06_slotted_guide.check.toml``) or is given with ``--settings``::

    [check]
    rtol = 1e-6              # relative tolerance of the numeric comparison (over the
                             # problem file's "check rtol = ...")
    seconds = 10             # CPU time limit per answer (a limit of 5 times it on
                             # waiting is only a safety net for an answer that waits)
    memory_mb = 1024         # memory limit per answer (beyond what dynsym itself uses)
    required = ["v", "a"]    # the results that count (default: all; a missing answer
                             # scores 0)

    [[mistakes]]
    name = "a"                               # the result it belongs to
    answer = "[0, -18, 0]"                   # written like a student's answer
    message = "the centripetal part of the acceleration is r*theta'^2, not r*theta'^2/2"
    score = 0.5                              # partial credit

Examples
--------
>>> s = parse_settings('[check]\\nrtol = 1e-6\\n[[mistakes]]\\nname = "v"\\n'
...                    'answer = "-3*N.x"\\nmessage = "only x"\\nscore = 0.25\\n', "p.toml")
>>> s.rtol, s.mistakes[0].message, s.mistakes[0].answer.line
(1e-06, 'only x', 5)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..errors import Diagnostic, Span
from ..limits import DEFAULT_LIMITS, Limits
from ..streams import name_of, read_bytes
from ..model.model import MAX_CHECK_RTOL
from .answers import Answer, AnswersError, decode, locate_key, read_toml
from .sandbox import Budget

DEFAULT_RTOL = 1e-8


@dataclass(frozen=True)
class Mistake:
    """A wrong answer the instructor anticipated, with its own message and credit."""

    answer: Answer
    message: str
    score: float = 0.0


@dataclass(frozen=True)
class Settings:
    """How answers are checked (``rtol`` ``None``: the problem file's, or the default)."""

    rtol: float | None = None
    budget: Budget = field(default_factory=Budget)
    required: tuple[str, ...] = ()
    mistakes: tuple[Mistake, ...] = ()
    limits: Limits = DEFAULT_LIMITS

    def tolerance_for(self, problem_rtol: float | None = None) -> float:
        """The tolerance answers are compared with: the instructor's check file's, else
        the problem file's (``check rtol = ...``), else the default. Nothing a student
        writes changes it.

        Examples
        --------
        >>> Settings().tolerance_for(problem_rtol=1e-6), Settings().tolerance_for()
        (1e-06, 1e-08)
        >>> Settings(rtol=1e-3).tolerance_for(problem_rtol=1e-6)
        0.001
        """
        if self.rtol is not None:
            return self.rtol
        return DEFAULT_RTOL if problem_rtol is None else problem_rtol

    def counted(self, names) -> tuple[str, ...]:
        """The results that count among ``names`` (every one unless some are required).

        Examples
        --------
        >>> Settings().counted(["v", "a"]), Settings(required=("a",)).counted(["v", "a"])
        (('v', 'a'), ('a',))
        """
        return self.required or tuple(names)

    def mistakes_for(self, name: str) -> tuple[Mistake, ...]:
        return tuple(m for m in self.mistakes if m.answer.name == name)


def _number(table: dict, key: str, source, low: float, high: float, default):
    value = table.get(key, default)
    if value is default:
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not low <= value <= high:
        line, _ = locate_key(source, "check", key)
        raise AnswersError(Diagnostic(f"[check] {key} must be a number from {low:g} to "
                                      f"{high:g}", Span(source, line, 1, line, 2)))
    return value


def _mistake(item, index: int, source) -> Mistake:
    def fail(message: str):
        raise AnswersError(Diagnostic(f"mistake {index}: {message}",
                                      Span(source, 1, 1, 1, 2),
                                      expected="name, answer, message (and score) strings"))
    if not isinstance(item, dict):
        fail("not a table")
    for key in ("name", "answer", "message"):
        if not isinstance(item.get(key), str):
            fail(f"'{key}' is missing or not a string")
    score = item.get("score", 0.0)
    if isinstance(score, bool) or not isinstance(score, (int, float)) or not 0 <= score <= 1:
        fail("'score' must be a number from 0 to 1")
    line = _nth_answer_line(source, index)
    answer = Answer(item["name"], item["answer"], line[0], line[1], source)
    return Mistake(answer, item["message"], float(score))


def _nth_answer_line(source, index: int) -> tuple[int, int]:
    """Where the ``answer`` string of the ``index``-th ``[[mistakes]]`` entry starts."""
    seen = 0
    for number, text in enumerate(source.text.splitlines(), start=1):
        if text.strip().startswith("[[mistakes]]"):
            seen += 1
        elif seen == index and text.lstrip().startswith("answer"):
            quote = min((text.find(q) for q in "\"'" if q in text), default=-1)
            return number, quote + 2
    return 1, 1


def parse_settings(text: str, name: str = "<settings>", limits: Limits = DEFAULT_LIMITS
                   ) -> Settings:
    """Read an instructor's check file (see the module's documentation)."""
    data, source = read_toml(text, name, limits)
    table = data.get("check", {})
    if not isinstance(table, dict):
        raise AnswersError(Diagnostic("[check] must be a table", Span(source, 1, 1, 1, 2)))
    rtol = _number(table, "rtol", source, 0, MAX_CHECK_RTOL, None)
    seconds = _number(table, "seconds", source, 0.1, 600, Budget.seconds)
    memory = _number(table, "memory_mb", source, 16, 65536, Budget.memory_mb)
    required = table.get("required", [])
    if not isinstance(required, list) or not all(isinstance(r, str) for r in required):
        line, _ = locate_key(source, "check", "required")
        raise AnswersError(Diagnostic("[check] required must be a list of result names",
                                      Span(source, line, 1, line, 2)))
    mistakes = data.get("mistakes", [])
    if not isinstance(mistakes, list):
        raise AnswersError(Diagnostic("mistakes must be written [[mistakes]]",
                                      Span(source, 1, 1, 1, 2)))
    return Settings(rtol, Budget(float(seconds), int(memory)), tuple(required),
                    tuple(_mistake(m, i, source) for i, m in enumerate(mistakes, start=1)),
                    limits)


def settings_path(problem) -> Path:
    """``PROBLEM.check.toml`` next to the problem file."""
    problem = Path(problem)
    return problem.with_name(problem.stem + ".check.toml")


def load_settings(path=None, problem=None, limits: Limits = DEFAULT_LIMITS) -> Settings:
    """The settings at ``path`` (``-``: standard input), else those next to ``problem``,
    else the defaults."""
    if path is None and problem is not None and settings_path(problem).exists():
        path = settings_path(problem)
    if path is None:
        return Settings(limits=limits)
    return parse_settings(decode(read_bytes(path), name_of(path)), name_of(path), limits)


__all__ = ["DEFAULT_RTOL", "Mistake", "Settings", "load_settings", "parse_settings",
           "settings_path"]
