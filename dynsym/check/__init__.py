"""Homework checking: students' answers against a problem's derived results.

answers text --read--> expression nodes --evaluate--> sympy values --compare--> Verdict

:mod:`answers` reads answers files (TOML), :mod:`reading` parses one answer (the DSL's
expression syntax, or LaTeX by :mod:`latex`), :mod:`reference` holds the results an answer
is compared with, :mod:`equivalence` decides equality (:mod:`piecewise` for a piecewise
result, region by region: :mod:`regions`), :mod:`feedback` says what is wrong,
:mod:`verdict` holds the outcome, :mod:`sandbox` runs each answer in a limited child
process, :mod:`checker` checks one answers file and :mod:`grading` a whole class;
:mod:`lms` writes grades in the formats of Gradescope, PrairieLearn, Canvas and Moodle, and
:mod:`autograder` a Gradescope autograder bundle.

Examples
--------
>>> import dynsym.check as hw
>>> reference, settings = hw.prepare("problems/ch1/ex1_06_slotted_guide.dyn")
>>> report = hw.check(reference, hw.parse_answers("[answers]\\nv = '[-3, 3*sqrt(3), 0]'"))
>>> report.results[0].feedback, report.unanswered, report.score
('correct (symbolic)', ('a', 'sdot', 'a_n'), 0.25)
"""

from .answers import AnswersError, load_answers, parse_answers
from .checker import check, prepare
from .grading import grade
from .verdict import Report, Verdict

__all__ = ["AnswersError", "Report", "Verdict", "check", "grade", "load_answers",
           "parse_answers", "prepare"]
