"""Piecewise answers: compared with a piecewise reference region by region.

Two values are equal when they agree on every region of the reference (each branch where
it applies, :mod:`.regions`): the answer, piecewise or not, is evaluated at the points of
each region and compared with that branch's value. Symbolically first, when the answer
has the reference's conditions and each value is the same. A branch that disagrees is
named by its condition: its value is wrong the way a scalar can be (a sign, a factor, a
term: the scalar diagnoses), given under another condition, or missing (undefined there).

Examples
--------
>>> import sympy as sp
>>> x, a = sp.Symbol("x", positive=True), sp.Symbol("a")
>>> expected = sp.Piecewise((a, x < 1), (2*a, True))
>>> same_piecewise(sp.Piecewise((a, 1 > x), (2*a, True)), expected)
Decision(equal=True, method='symbolic')
>>> same_piecewise(sp.Piecewise((2*a, x >= 1), (a, True)), expected)
Decision(equal=True, method='numeric')
>>> piecewise_feedback(sp.Piecewise((-a, x < 1), (2*a, True)), expected)
'the branch for x < 1 is wrong: sign error: this is the negative of the expected result'
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

from ..model.symbols import freeze
from ..output.printing import text
from .equivalence import Decision, Tolerance, value_at
from .feedback import NOT_EQUAL, scalar_feedback
from .regions import Region, regions


@dataclass(frozen=True)
class Analysis:
    """An answer against a piecewise reference (functions of time frozen): the regions
    of the reference and, for each, ``"equal"``, ``"wrong"`` or ``"missing"``."""

    answer: sp.Expr
    regions: tuple[Region, ...]
    outcomes: tuple[str, ...]
    back: dict
    symbolic: bool = False

    @property
    def equal(self) -> bool:
        return all(o == "equal" for o in self.outcomes)


def agreement(value, region: Region, tolerance: Tolerance) -> str:
    """``"equal"`` when ``value`` is the branch's value at the region's points,
    ``"missing"`` when it is undefined at some point where the branch is defined, else
    ``"wrong"``."""
    outcome = "equal"
    for point in region.points:
        wanted = value_at(region.value, point)
        if wanted is None:
            continue
        got = value_at(value, point)
        if got is None:
            outcome = "missing"
        elif not tolerance.close(got, wanted):
            return "wrong"
    return outcome


def _branches(expr) -> tuple[tuple, ...]:
    """The (value, condition) pairs of a piecewise value; one ``otherwise`` branch else."""
    return expr.args if isinstance(expr, sp.Piecewise) else ((expr, sp.true),)


def _same_branches(answer, expected) -> bool:
    """The answer has the reference's conditions, in order, and each value expands to
    the reference's."""
    pairs = list(zip(_branches(answer), _branches(expected)))
    return len(_branches(answer)) == len(pairs) == len(_branches(expected)) and all(
        c == d and sp.expand(a - b) == 0 for (a, c), (b, d) in pairs)


@functools.lru_cache(maxsize=64)
def analysed(answer, expected, tolerance: Tolerance) -> Analysis:
    """The regions of ``expected`` (a piecewise value) and how ``answer`` fares on each."""
    (a, b), back = freeze(sp.Tuple(sp.piecewise_fold(sp.sympify(answer)),
                                   sp.piecewise_fold(sp.sympify(expected))))
    found = regions(b, tolerance, a.free_symbols | b.free_symbols)
    if _same_branches(a, b):
        return Analysis(a, found, ("equal",) * len(found), back, symbolic=True)
    return Analysis(a, found, tuple(agreement(a, r, tolerance) for r in found), back)


def same_piecewise(answer, expected, tolerance: Tolerance = Tolerance()) -> Decision:
    """Whether ``answer`` agrees with the piecewise ``expected`` on each of its regions."""
    analysis = analysed(answer, expected, tolerance)
    return Decision(analysis.equal, "symbolic" if analysis.symbolic else "numeric")


def wrong_branches(answer, expected, tolerance: Tolerance = Tolerance()) -> tuple[int, ...]:
    """The positions of the reference's branches the answer disagrees with."""
    analysis = analysed(answer, expected, tolerance)
    return tuple(i for i, o in enumerate(analysis.outcomes) if o != "equal")


def _condition(condition, back) -> str:
    return text(condition.xreplace(back))


def _active(branches, point: dict):
    """The value of the answer's branch that applies at ``point`` (``None``: none does)."""
    for value, condition in branches:
        try:
            if condition.xreplace(point) == sp.true:
                return value
        except TypeError:
            return None
    return None


def _branch_feedback(analysis: Analysis, region: Region, outcome: str,
                     tolerance: Tolerance) -> str:
    back = analysis.back
    name = "the 'otherwise' branch" if region.is_otherwise else \
        f"the branch for {_condition(region.condition, back)}"
    branches = _branches(analysis.answer)
    active = _active(branches, region.points[0]) if region.points else None
    why = None
    if outcome == "wrong" and active is not None:
        why = scalar_feedback(active.xreplace(back), region.value.xreplace(back), tolerance)
        if why != NOT_EQUAL:
            return f"{name} is wrong: {why}"
    elsewhere = [c for v, c in branches if agreement(v, region, tolerance) == "equal"]
    if elsewhere:
        given = "otherwise" if elsewhere[0] == sp.true else \
            f"for {_condition(elsewhere[0], back)}"
        return f"the condition of {name} is wrong: its value was given {given}"
    return f"{name} is wrong: {why}" if why else f"{name} is missing"


def piecewise_feedback(answer, expected, tolerance: Tolerance = Tolerance()) -> str:
    """Which branches of the reference the answer gets wrong, and how."""
    analysis = analysed(answer, expected, tolerance)
    return "; ".join(_branch_feedback(analysis, r, o, tolerance)
                     for r, o in zip(analysis.regions, analysis.outcomes) if o != "equal")


__all__ = ["Analysis", "agreement", "analysed", "piecewise_feedback", "same_piecewise",
           "wrong_branches"]
