"""Model elements for kinetics: masses, loads, constraints (frozen data only).

Masses are particles (a mass at a declared point) and rigid bodies (a frame, a mass
centre, a mass and the central inertia tensor in the frame's axes). Loads are resolved at
build time into vectors and scalars of the model. What they *do* (forces, potentials,
generalized forces) is computed in :mod:`dynsym.kinetics` and :mod:`dynsym.eom`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import Span
from .vector import Vector


@dataclass(frozen=True)
class Particle:
    """A point mass at ``point``; it is named by its point."""

    point: str
    mass: sp.Expr
    span: Span | None = field(default=None, compare=False, repr=False)

    @property
    def name(self) -> str:
        return self.point


@dataclass(frozen=True)
class Body:
    """A rigid body: ``frame`` fixed in it, mass centre ``center``, central ``inertia``
    (a 3x3 matrix in ``frame``'s axes, products entered negated)."""

    name: str
    frame: str
    center: str
    mass: sp.Expr
    inertia: sp.ImmutableMatrix
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Gravity:
    """A uniform field: every mass ``m`` feels ``m * acceleration`` at its mass centre."""

    acceleration: Vector
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Force:
    """``vector`` applied at ``point``; ``-vector`` at ``reaction`` (if given)."""

    point: str
    vector: Vector
    reaction: str | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Torque:
    """A couple ``vector`` on the body of ``frame``; ``-vector`` on ``reaction`` (a frame)."""

    frame: str
    vector: Vector
    reaction: str | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Spring:
    """A linear spring between two points, ``stiffness`` and natural ``length``."""

    first: str
    second: str
    stiffness: sp.Expr
    length: sp.Expr = sp.Integer(0)
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Damper:
    """A linear viscous damper acting along the line between two points."""

    first: str
    second: str
    coefficient: sp.Expr
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class TorsionSpring:
    """A torsional spring between two frames: potential ``stiffness*(angle - neutral)^2/2``,
    where ``angle`` is a coordinate of the rotation of ``frame`` relative to ``reference``."""

    frame: str
    reference: str
    stiffness: sp.Expr
    angle: sp.Expr
    neutral: sp.Expr = sp.Integer(0)
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Drag:
    """Velocity-dependent drag on a point: ``-(linear + quadratic*|v|) v``, with ``v``
    relative to the Newtonian frame."""

    point: str
    linear: sp.Expr
    quadratic: sp.Expr = sp.Integer(0)
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Potential:
    """An extra potential energy term (its generalized forces are ``-dV/dq``)."""

    energy: sp.Expr
    span: Span | None = field(default=None, compare=False, repr=False)


Load = Gravity | Force | Torque | Spring | Damper | TorsionSpring | Drag | Potential


@dataclass(frozen=True)
class Constraint:
    """``residual = 0``: a configuration constraint when it involves no rates, a motion
    (velocity) constraint when it is linear in them."""

    residual: sp.Expr
    kind: str                     # "configuration" or "motion"
    span: Span | None = field(default=None, compare=False, repr=False)
