"""Equations of motion: Kane's method, Lagrange's equations and Newton-Euler, each a pure
function of the model returning :class:`EquationsOfMotion`.

Examples
--------
>>> sorted(METHODS)
['kane', 'lagrange', 'newton']
"""

from __future__ import annotations

from ..errors import Diagnostic, ModelError
from ..kinetics.momentum import constant_masses
from .equations import EquationsOfMotion
from .kane import kane
from .lagrange import lagrange
from .newton import newton
from .state import with_fallback

#: The registry of methods: name to function of the model.
METHODS = {"kane": kane, "lagrange": lagrange, "newton": newton}


def derive_eom(model, method: str | None = None) -> EquationsOfMotion:
    """The equations of motion of ``model`` by ``method`` (default: the model's ``eom``
    line, else Kane's method), derived once per model and method (``model.derived``).

    Raises
    ------
    ModelError
        For an unknown method, a model without coordinates or without masses (at the
        file's ``eom`` line, if it has one).
    """
    method = method or model.eom_method or "kane"
    if method not in METHODS:
        raise ModelError(Diagnostic(f"unknown method '{method}'",
                                    expected="one of " + ", ".join(METHODS)))
    if not model.coordinates:
        raise ModelError(Diagnostic("the model has no coordinates to write equations for",
                                    span=model.eom_span))
    if not model.masses:
        raise ModelError(Diagnostic("the model has no particle or body", span=model.eom_span))
    constant_masses(model)
    if method not in model.derived:
        model.derived[method] = with_fallback(lambda fast: METHODS[method](model, fast))
    return model.derived[method]


__all__ = ["METHODS", "EquationsOfMotion", "derive_eom"]
