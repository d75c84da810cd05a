"""A derivation as data: the principles applied, in order, and the labelled terms.

A :class:`Derivation` is what a worked solution shows: each :class:`Step` applies one
principle (the transport theorem, the five-term acceleration, the addition of angular
velocities, ...) to get one quantity, as a sum of :class:`Term` values each labelled by its
physical origin (Coriolis, centripetal, ...). Values are final: expressed in the result's
basis, evaluated at the find's instant and simplified, so printers only lay them out.

Examples
--------
>>> import sympy as sp
>>> term = Term("relative", r"(\\dot{\\vec\\rho})_r", (sp.Integer(0), sp.Integer(2), sp.Integer(0)))
>>> step = Step("transport theorem", r"\\vec v_{P/N}", (term,), term.value)
>>> Derivation("vel(P, N)", "N", (step,), step.result).result
(0, 2, 0)
"""

from __future__ import annotations

from dataclasses import dataclass

from ..output.derivation import derivation_latex, derivation_text

#: Plain-language names of the terms of a moving-frame decomposition.
TERM_NAMES = {
    "transport": "motion of the moving origin",
    "rotation": "rotation of the moving frame",
    "relative": "motion relative to the moving frame",
    "euler": "Euler (tangential) acceleration",
    "centripetal": "centripetal acceleration",
    "coriolis": "Coriolis acceleration",
    "rates": "rates of the components",
    "simple": "simple angular velocity",
    "rate": "rate of the generalized momentum",
    "gradient": "gradient of the kinetic energy",
    "potential gradient": "gradient of the potential energy",
    "generalized": "generalized force of the non-conservative loads",
    "potential": "gradient of the potential statements",
    "weight": "weight",
    "applied force": "applied force",
    "spring": "spring force",
    "damper": "damper force",
    "drag": "drag",
    "applied couple": "applied couple",
    "torsion spring": "torsion spring couple",
    "inertia": "inertia",
    "spin": "rate of spin [I] alpha",
    "gyroscopic": "gyroscopic term w x H",
    "constraint reaction": "constraint reaction",
    "eliminated": "equation of the dependent speed",
}


@dataclass(frozen=True)
class Term:
    """One labelled term: ``kind`` (a key of :data:`TERM_NAMES`, or the label itself in
    words), its symbolic form in LaTeX (and in plain text), and its components in the
    derivation's basis (or its scalar value, alone in a 1-tuple)."""

    kind: str
    symbol: str
    value: tuple
    formula: str = ""        # the symbolic form in plain text, where there is one
    where: str = ""          # whose term it is: "of particle P", "on body disc", ...

    @property
    def label(self) -> str:
        """The term's physical origin in words."""
        name = TERM_NAMES.get(self.kind, self.kind)
        return f"{name} {self.where}" if self.where else name

    @property
    def is_zero(self) -> bool:
        return all(c == 0 for c in self.value)


@dataclass(frozen=True)
class Step:
    """One principle applied: ``quantity = sum of terms = result``; ``setting`` says in
    which frame and about which point the principle is applied; ``basis`` is the basis of
    the step's vectors where it is not the derivation's. Terms that combine otherwise than
    by their sum give their ``relation``: the LaTeX of the quantity in the terms' symbols."""

    principle: str
    quantity: str
    terms: tuple[Term, ...]
    result: tuple
    setting: str = ""
    relation: str = ""
    basis: str | None = None


@dataclass(frozen=True)
class Derivation:
    """The steps that produce one result, with the basis its vectors are written in
    (``frame`` is ``None`` for scalar steps, whose values are 1-tuples)."""

    query: str
    frame: str | None
    steps: tuple[Step, ...]
    result: tuple

    def _repr_latex_(self) -> str:
        return derivation_latex(self)

    def __str__(self) -> str:
        return derivation_text(self)
