"""How large an equation-of-motion entry may grow before the collection leaves it as
derived: the terms its expansion would hold, counted without expanding it, and the
harmonics writing a group's products of sines and cosines as sums would give; and how much
work the collection of one matrix may do (:class:`Work`), so that its time is bounded
whatever the model.

Examples
--------
>>> import symengine as se
>>> x, y = se.symbols("x y")
>>> within_budget((x + y)**3), expanded_terms((x + y)**3)
(True, 4)
"""

from __future__ import annotations

import math

#: :func:`~dynsym.expr.collection.collected` leaves an entry as it is when its expansion
#: would hold more terms.
EXPANDED_TERMS = 20000
#: ... and a group of its terms as it is when writing their products of sines and cosines
#: as sums (a product of k of them is 2**(k - 1) harmonics) would give more.
HARMONIC_TERMS = 2 ** 20
#: The sum form of a product form is left out when its harmonics before they cancel would
#: be more than this many per monomial (and more than SUM_FORM_SLACK in all): a product of
#: the sines and cosines of k angles is 2**(k - 1) harmonics, and the forms that read as a
#: textbook's (``cos(q1 - q2)``, ``sin(2*theta)``) come from products of two or three.
SUM_FORM_RATIO, SUM_FORM_SLACK = 8, 64
#: The work units the collection of one matrix may spend (:class:`Work`): a term of an
#: expanded entry costs :data:`WORK_PER_TERM` plus the square of the number of its sines
#: and cosines (the pairs the rules try). A unit took 10-12 microseconds on a 2-core
#: machine, in pendulums (one sine or cosine a term) as in 3-D chains in relative Euler
#: angles (ten or more), so a matrix's collection stays within about 6 CPU seconds.
WORK = 500_000
WORK_PER_TERM = 4


class Work:
    """The work units left to the collection of one matrix (:data:`WORK` at first); the
    entries it cannot pay for are left as derived.

    Examples
    --------
    >>> work = Work(10)
    >>> work.spend(7), work.spend(7), work.spend(3), work.left
    (True, False, True, 0)
    """

    def __init__(self, limit: int | None = None):
        self.left = WORK if limit is None else limit

    def spend(self, units: int) -> bool:
        """Take ``units`` if that many are left (True); else take none (False)."""
        if units > self.left:
            return False
        self.left -= units
        return True


def work_of(groups: dict) -> int:
    """The work units of collecting the groups of an expanded entry (``{key: [(constant,
    trig), ...]}``, ``trig`` its sines and cosines)."""
    return sum(WORK_PER_TERM + len(trig) ** 2 for items in groups.values() for _, trig in items)


def expanded_terms(expr, counted: dict | None = None) -> int:
    """How many terms expanding ``expr`` (symengine) gives at most (none cancelling),
    counted without expanding (``counted``: the counts of subtrees so far, filled in).

    Examples
    --------
    >>> import symengine as se
    >>> x, y = se.symbols("x y")
    >>> expanded_terms((x + y + 1)**2 * (x - y) + se.sin(x + y))
    13
    """
    seen = {} if counted is None else counted
    if expr not in seen:
        if expr.is_Add:
            count = sum(expanded_terms(a, seen) for a in expr.args)
        elif expr.is_Mul:
            count = math.prod(expanded_terms(a, seen) for a in expr.args)
        elif expr.is_Pow and expr.exp.is_Integer and expr.exp > 0:
            k, n = expanded_terms(expr.base, seen), int(expr.exp)
            count = math.comb(k + n - 1, n)
        else:
            count = 1
        seen[expr] = count
    return seen[expr]


def within_budget(expr, counted: dict | None = None) -> bool:
    """True when :func:`~dynsym.expr.collection.collected` simplifies ``expr``
    (symengine): its expansion holds at most :data:`EXPANDED_TERMS` terms (``counted``:
    the subtrees' counts so far, shared by the entries of one matrix)."""
    return expanded_terms(expr, counted) <= EXPANDED_TERMS
