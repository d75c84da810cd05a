"""A closed-form answer with the steps that produced it, kept as data so that an output
can show the method: which principle, which terms.

Examples
--------
>>> import sympy as sp
>>> a = Answer(sp.Integer(2), (Step("work-energy", (("T1", sp.Integer(1)),)),))
>>> a.steps[0].principle, a.value
('work-energy', 2)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..errors import SolveError


class NoClosedForm(SolveError):
    """sympy finds no closed form (a motion, an integral, a period): the numeric route is
    the way on."""


@dataclass(frozen=True)
class Step:
    """One step: the principle applied and the terms it combined, ``((label, expr), ...)``."""

    principle: str
    terms: tuple[tuple[str, sp.Expr], ...] = ()


@dataclass(frozen=True)
class Answer:
    """A value and its steps."""

    value: object
    steps: tuple[Step, ...] = ()
