"""Answer a model's queries (:mod:`dynsym.queries.answers`) and derive its equations of
motion.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... coordinates beta, phi
... frame N
... frame P = rotate(N, z, beta)
... frame M = rotate(P, (P.x + P.y)/sqrt(2), phi)
... find angacc(M, N) in N at beta = 0, beta' = 5, beta'' = 10, phi' = 3, phi'' = 6
... ''')
>>> derive(m).finds[0].components
(-9*sqrt(2)/2, 21*sqrt(2)/2, 10)
"""

from __future__ import annotations

import functools

import sympy as sp

from ..eom import derive_eom
from ..errors import DynsymError, ErrorCollector
from ..model.model import Model
from .results import Results
from ..expr.collection import textbook
from ..output.signs import textbook_signs


def _units(model: Model, eom) -> tuple:
    """The units of the equations' rows (a model that uses units)."""
    from .dimensions import eom_units
    return eom_units(model, eom)


def _explained(model: Model, eom, simplify: bool):
    """The steps of the equations of motion (``--explain``), each simplified as the
    equations are."""
    from .. import trace
    return trace.explain_eom(model, eom, _textbook if simplify else _same)


def _same(expr):
    return expr


@functools.lru_cache(maxsize=4096)
def _textbook(expr):
    """A step of the equations' derivation as the equations print: collected, the signs
    of its sums as a textbook writes them; once per process for equal expressions (the
    8-link pendulum's Newton-Euler steps print 808 entries, 136 of them distinct: each
    acceleration again in every equation it enters)."""
    return textbook_signs(textbook(expr))


def derive(model: Model, simplify: bool = True, method: str | None = None,
           explain: bool = False) -> Results:
    """Answer every query of ``model``, and derive its equations of motion if it asks for
    them (an ``eom`` line) or ``method`` is given.

    Parameters
    ----------
    model : Model
    simplify : bool
        Simplify each component (default). ``False`` is faster and returns the raw forms.
    method : str, optional
        Derive the equations of motion by this method (overrides the ``eom`` line).
    explain : bool
        Also keep the steps that produce each kinematic result (the ``derivation`` of
        its find, a :class:`~dynsym.trace.Derivation`) and the equations of motion
        (``Results.eom_derivation``).

    Returns
    -------
    Results

    Raises
    ------
    DynsymError
        With a diagnostic for every query that could not be answered.
    """
    errors = ErrorCollector()
    items = []
    if model.queries:
        from .answers import answered
        items = answered(model, model.queries, {i.name: i for i in model.instants}, errors,
                         simplify, explain)
    eom = eom_derivation = None
    units = ()
    if model.eom_method or method:
        try:
            eom = derive_eom(model, method)
            eom = eom.simplified() if simplify else eom
            units = _units(model, eom) if model.uses_units else ()
            eom_derivation = _explained(model, eom, simplify) if explain else None
        except DynsymError as exc:
            errors.extend(exc, at=model.eom_span)
    errors.raise_if_any(DynsymError)
    return Results(tuple(items), eom, eom_derivation, units, _kept_by_name(model, eom))


def _kept_by_name(model: Model, eom) -> tuple:
    """``((constant, value), ...)``: the given constants the equations of motion hold by
    name (the finds and solves put the values in)."""
    if eom is None or not model.given_values:
        return ()
    held = set().union(*(sp.sympify(e).free_symbols
                         for e in (*eom.mass_matrix, *eom.forcing)))
    return tuple((c, v) for c, v in model.given_values.items() if c in held)
