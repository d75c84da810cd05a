"""The syntax tree of a DSL file: one frozen statement node per logical line.

These nodes say what was written, with source spans; :mod:`dynsym.build.builder` turns them
into a :class:`~dynsym.model.Model`. Expressions inside statements are
:mod:`dynsym.dsl.nodes` trees.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import Span
from .nodes import Node, Unit


@dataclass(frozen=True)
class Ident:
    """A name as written, with its place."""

    text: str
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Statement:
    span: Span | None = field(default=None, kw_only=True, compare=False, repr=False)


@dataclass(frozen=True)
class ConstantItem:
    name: Ident
    sign: str | None          # "positive", "nonnegative" or None
    value: Node | None
    unit: Unit | None = None


@dataclass(frozen=True)
class ConstantsDecl(Statement):
    items: tuple[ConstantItem, ...]


@dataclass(frozen=True)
class InputsDecl(ConstantsDecl):
    """``inputs F, T``: constants that are the inputs of the linearized model (B's columns);
    a value is the input at the operating point (default 0)."""


@dataclass(frozen=True)
class CoordinatesDecl(Statement):
    names: tuple[Ident, ...]
    signs: tuple[str | None, ...] = ()     # "positive", "nonnegative" or None, per name
    units: tuple[Unit | None, ...] = ()    # per name


@dataclass(frozen=True)
class FunctionsDecl(Statement):
    names: tuple[Ident, ...]
    units: tuple[Unit | None, ...] = ()    # per name


@dataclass(frozen=True)
class FrameDecl(Statement):
    name: Ident
    definition: Node | None
    origin: Ident | None
    speeds: tuple[Ident, ...] = ()


@dataclass(frozen=True)
class PointDecl(Statement):
    name: Ident
    definition: Node | None


@dataclass(frozen=True)
class VectorDecl(Statement):
    name: Ident
    definition: Node


@dataclass(frozen=True)
class Assignment:
    target: Node              # a Name or a Primed node
    value: Node
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class InstantRef:
    name: Ident


@dataclass(frozen=True)
class InstantDecl(Statement):
    name: Ident
    assignments: tuple[Assignment, ...]


@dataclass(frozen=True)
class FindStmt(Statement):
    name: Ident | None
    expr: Node
    frame: Ident | None
    via: Ident | None
    via_origin: Ident | None
    at: tuple[Assignment | InstantRef, ...]


@dataclass(frozen=True)
class Relation:
    op: str                   # "=", "<", ">", "<=", ">="
    left: Node
    right: Node
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class SolveStmt(Statement):
    unknowns: tuple[Node, ...]
    instant: Ident
    equations: tuple[Relation, ...]
    conditions: tuple[Relation, ...]


@dataclass(frozen=True)
class ParticleDecl(Statement):
    point: Ident
    mass: Node


@dataclass(frozen=True)
class BodyDecl(Statement):
    name: Ident
    items: tuple[tuple[str | None, Node], ...]   # ("frame", node), ..., (None, more value)


@dataclass(frozen=True)
class GravityDecl(Statement):
    vector: Node


@dataclass(frozen=True)
class LoadDecl(Statement):
    kind: str                 # "force" (on a point) or "torque" (on a body or frame)
    target: Ident
    reaction: Ident | None    # the point or body that takes the opposite load
    vector: Node


@dataclass(frozen=True)
class ElementDecl(Statement):
    kind: str                 # "spring", "damper", "torsion_spring", "drag"
    first: Ident
    second: Ident | None
    values: tuple[Node, ...]


@dataclass(frozen=True)
class PotentialDecl(Statement):
    expr: Node


@dataclass(frozen=True)
class ConstraintDecl(Statement):
    relations: tuple[Relation, ...]


@dataclass(frozen=True)
class RollsDecl(Statement):
    """``rolls WHEEL on GROUND at CONTACT``: no slip at the contact, in the ground plane."""

    wheel: Ident
    ground: Ident
    contact: Ident


@dataclass(frozen=True)
class EomDecl(Statement):
    method: Ident


@dataclass(frozen=True)
class CheckDecl(Statement):
    """``check rtol = 1e-6``: a setting of the checking of answers to this problem."""

    setting: Ident
    value: Node


@dataclass(frozen=True)
class UnitsDecl(Statement):
    """``units US``: the system of units the file's numbers are converted to."""

    system: Ident


@dataclass(frozen=True)
class InitialDecl(Statement):
    assignments: tuple[Assignment, ...]


@dataclass(frozen=True)
class ImpactDecl(Statement):
    """``impact NAME at BEFORE: P, Q, restitution e[, along n]``."""

    name: Ident
    before: Ident
    first: Ident
    second: Ident
    restitution: Node
    normal: Node | None
