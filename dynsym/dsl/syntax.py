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
    """A statement: one logical line of the file, at ``span``."""

    span: Span | None = field(default=None, kw_only=True, compare=False, repr=False)


@dataclass(frozen=True)
class ConstantItem:
    """One name of a ``constants`` line: ``m [kg] > 0 = 2``."""

    name: Ident
    sign: str | None          # "positive", "nonnegative" or None
    value: Node | None
    unit: Unit | None = None


@dataclass(frozen=True)
class ConstantsDecl(Statement):
    """``constants m, g = 9.81``: named values of the problem."""

    items: tuple[ConstantItem, ...]


@dataclass(frozen=True)
class InputsDecl(ConstantsDecl):
    """``inputs F, T``: constants that are the inputs of the linearized model (B's columns);
    a value is the input at the operating point (default 0)."""


@dataclass(frozen=True)
class CoordinatesDecl(Statement):
    """``coordinates x, theta``: the generalized coordinates."""

    names: tuple[Ident, ...]
    signs: tuple[str | None, ...] = ()     # "positive", "nonnegative" or None, per name
    units: tuple[Unit | None, ...] = ()    # per name


@dataclass(frozen=True)
class FunctionsDecl(Statement):
    """``functions f``: prescribed functions of time."""

    names: tuple[Ident, ...]
    units: tuple[Unit | None, ...] = ()    # per name


@dataclass(frozen=True)
class FrameDecl(Statement):
    """``frame A = rotate(N, z, q) origin P speeds w1, w2, w3``."""

    name: Ident
    definition: Node | None
    origin: Ident | None
    speeds: tuple[Ident, ...] = ()


@dataclass(frozen=True)
class PointDecl(Statement):
    """``point P = O + l*A.x`` (no definition: a fixed origin)."""

    name: Ident
    definition: Node | None


@dataclass(frozen=True)
class VectorDecl(Statement):
    """``vector r = l*A.x``: a named vector."""

    name: Ident
    definition: Node


@dataclass(frozen=True)
class Assignment:
    """``q = value`` (or ``q' = value``) in an instant or an initial line."""

    target: Node              # a Name or a Primed node
    value: Node
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class InstantRef:
    """``at NAME``: an instant declared by its own line."""

    name: Ident


@dataclass(frozen=True)
class InstantDecl(Statement):
    """``instant NAME: q = 0, q' = 1``: values of the state at once."""

    name: Ident
    assignments: tuple[Assignment, ...]


@dataclass(frozen=True)
class FindStmt(Statement):
    """``find NAME = EXPR in FRAME via POINT at ...``: a quantity asked for."""

    name: Ident | None
    expr: Node
    frame: Ident | None
    via: Ident | None
    via_origin: Ident | None
    at: tuple[Assignment | InstantRef, ...]


@dataclass(frozen=True)
class Relation:
    """``left OP right``: an equation or an inequality."""

    op: str                   # "=", "<", ">", "<=", ">="
    left: Node
    right: Node
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class SolveStmt(Statement):
    """``solve x, y at NAME: equations where conditions``."""

    unknowns: tuple[Node, ...]
    instant: Ident
    equations: tuple[Relation, ...]
    conditions: tuple[Relation, ...]


@dataclass(frozen=True)
class ParticleDecl(Statement):
    """``particle P, mass m``."""

    point: Ident
    mass: Node


@dataclass(frozen=True)
class BodyDecl(Statement):
    """``body B, frame A, mass m, centre G, inertia ...``."""

    name: Ident
    items: tuple[tuple[str | None, Node], ...]   # ("frame", node), ..., (None, more value)


@dataclass(frozen=True)
class GravityDecl(Statement):
    """``gravity -g*N.z``."""

    vector: Node


@dataclass(frozen=True)
class LoadDecl(Statement):
    """``force P: F`` or ``torque B: T`` (``on`` a reaction point or body)."""

    kind: str                 # "force" (on a point) or "torque" (on a body or frame)
    target: Ident
    reaction: Ident | None    # the point or body that takes the opposite load
    vector: Node


@dataclass(frozen=True)
class ElementDecl(Statement):
    """``spring P, Q: k, l0`` and the other elements between two places."""

    kind: str                 # "spring", "damper", "torsion_spring", "drag"
    first: Ident
    second: Ident | None
    values: tuple[Node, ...]


@dataclass(frozen=True)
class PotentialDecl(Statement):
    """``potential EXPR``: a potential energy of its own."""

    expr: Node


@dataclass(frozen=True)
class ConstraintDecl(Statement):
    """``constraint f(q) = 0``: configuration or motion constraints."""

    relations: tuple[Relation, ...]


@dataclass(frozen=True)
class RollsDecl(Statement):
    """``rolls WHEEL on GROUND at CONTACT``: no slip at the contact, in the ground plane."""

    wheel: Ident
    ground: Ident
    contact: Ident


@dataclass(frozen=True)
class EomDecl(Statement):
    """``eom kane``: the method of the equations of motion."""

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
    """``initial q = 0.5, q' = 0``: the initial state of a simulation."""

    assignments: tuple[Assignment, ...]


@dataclass(frozen=True)
class ImpactDecl(Statement):
    """``impact NAME at BEFORE: P, Q[, restitution e][, along n]`` (no restitution: 0, a
    plastic impact)."""

    name: Ident
    before: Ident
    first: Ident
    second: Ident
    restitution: Node | None
    normal: Node | None
