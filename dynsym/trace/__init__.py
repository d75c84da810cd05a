"""Derivation traces: the steps that produce a result, as data (see :mod:`.steps`)."""

from .steps import Derivation, Step, Term

__all__ = ["Derivation", "Step", "Term", "explain", "explain_eom"]


def __getattr__(name: str):
    # the explanations (and the traces of every stage they use, about 7 ms of imports)
    # are loaded by their first use, --explain: the steps alone are the closed forms'
    if name in ("explain", "explain_eom"):
        from importlib import import_module
        module = import_module(".explain", __name__)
        globals().update(explain=module.explain, explain_eom=module.explain_eom)
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
