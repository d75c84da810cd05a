"""Derivation traces: the steps that produce a result, as data (see :mod:`.steps`)."""

from .explain import explain, explain_eom
from .steps import Derivation, Step, Term

__all__ = ["Derivation", "Step", "Term", "explain", "explain_eom"]
