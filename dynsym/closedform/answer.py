"""The steps of a closed-form answer (an :class:`~dynsym.expr.values.Answer`), kept as
data so that an output can show the method: which principle, which terms, the value.

The steps are :class:`dynsym.trace.Step` values with scalar terms (each value alone in a
1-tuple), so one printer lays out every derivation, kinematic or closed-form.

Examples
--------
>>> import sympy as sp
>>> from dynsym.expr.values import Answer
>>> T1, W = sp.symbols("T1 W")
>>> a = Answer(T1 + W, (step("work-energy", "T_2", T1 + W,
...                          (term("kinetic energy in state 1", "T_1", T1),
...                           term("work of the loads", "W", W))),))
>>> a.steps[0].principle, a.steps[0].terms[0].value, a.value
('work-energy', (T1,), T1 + W)
"""

from __future__ import annotations

from ..errors import SolveError
from ..trace.steps import Step, Term


class NoClosedForm(SolveError):
    """sympy finds no closed form (a motion, an integral, a period): the numeric route is
    the way on."""


def term(label: str, symbol: str, value, formula: str | None = None) -> Term:
    """A scalar term: its ``label`` in words, its LaTeX ``symbol`` and plain ``formula``
    (by default the symbol) and its value."""
    return Term(label, symbol, (value,), symbol if formula is None else formula)


def step(principle: str, quantity: str, result, terms=(), relation: str = "",
         setting: str = "") -> Step:
    """A scalar step: ``quantity = relation (or the sum) of the terms = result``."""
    return Step(principle, quantity, tuple(terms), (result,), setting, relation)
