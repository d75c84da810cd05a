"""A fixed-base robot as a tree of joints, each carrying the rigid body of its child link
(links welded by fixed joints merged in), in numbers: what the robot-dynamics algorithms
(:mod:`dynsym.eom.recursive`) and the DSL writer (:mod:`dynsym.build.robot_text`) read.

Conventions (those of URDF): a joint's ``rotation`` and ``offset`` place the joint frame in
its parent link's frame (``p_parent = rotation @ p_joint + offset``); the joint moves the
child link's frame relative to the joint frame by a rotation about ``axis`` (revolute) or a
translation along it (prismatic), ``axis`` in the joint frame. A body's centre and inertia
tensor (about the centre, tensor entries, ``Ixy = -integral of x*y dm``) are in its link's
frame.

Examples
--------
>>> rod = Body(1.0, (0.0, 0.0, -0.5), ((0.1, 0, 0), (0, 0.1, 0), (0, 0, 0.0)))
>>> j = Joint("shoulder", "revolute", -1, "arm", (0.0, 1.0, 0.0), rod)
>>> Robot("pendulum", "world", (j,)).coordinates
('shoulder',)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

IDENTITY = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
JOINT_KINDS = ("revolute", "prismatic")


def _matrix(rows) -> tuple:
    return tuple(tuple(float(v) for v in row) for row in np.asarray(rows, dtype=float))


@dataclass(frozen=True)
class Body:
    """A rigid body's mass, centre (in its link's frame) and inertia tensor about the
    centre (in the link's axes)."""

    mass: float
    centre: tuple
    inertia: tuple

    def __post_init__(self):
        tensor = np.asarray(self.inertia, dtype=float)
        if tensor.shape != (3, 3) or not np.allclose(tensor, tensor.T, atol=1e-12):
            raise ValueError("an inertia tensor is a symmetric 3x3 matrix")
        if not (self.mass >= 0 and np.all(np.isfinite(tensor)) and
                np.all(np.isfinite(self.centre))):
            raise ValueError("a mass is a number not negative, a centre and a tensor finite")

    def moved(self, rotation, offset) -> "Body":
        """The same body described in the frame where this link's frame has ``rotation``
        and origin ``offset``."""
        r = np.asarray(rotation, dtype=float)
        return Body(self.mass, tuple(float(v) for v in r @ self.centre + offset),
                    _matrix(r @ np.asarray(self.inertia) @ r.T))

    def plus(self, other: "Body") -> "Body":
        """The rigid union of two bodies described in the same frame."""
        mass = self.mass + other.mass
        if mass == 0:
            return self
        c1, c2 = np.asarray(self.centre), np.asarray(other.centre)
        centre = (self.mass * c1 + other.mass * c2) / mass

        def about(body_mass, c, tensor):
            d = c - centre
            return np.asarray(tensor) + body_mass * (d @ d * np.eye(3) - np.outer(d, d))
        tensor = about(self.mass, c1, self.inertia) + about(other.mass, c2, other.inertia)
        return Body(mass, tuple(float(v) for v in centre), _matrix((tensor + tensor.T) / 2))


NO_BODY = Body(0.0, (0.0, 0.0, 0.0), ((0.0,) * 3,) * 3)


@dataclass(frozen=True)
class Joint:
    """One moving joint and the body its child link carries.

    Attributes
    ----------
    name : str
        The joint's name in the robot description (its coordinate's, made a DSL name).
    kind : str
        ``revolute`` (also URDF's ``continuous``) or ``prismatic``.
    parent : int
        The index of the parent joint in :attr:`Robot.joints`, ``-1`` for the base.
    link : str
        The child link's name.
    axis : tuple
        A unit vector in the joint frame.
    body : Body
        The child link's body, fixed links welded to it included.
    rotation, offset : tuple
        The joint frame in the parent link's frame.
    lower, upper : float or None
        The joint's limits; ``damping`` its viscous damping; ``line`` its line in the file.
    """

    name: str
    kind: str
    parent: int
    link: str
    axis: tuple
    body: Body
    rotation: tuple = IDENTITY
    offset: tuple = (0.0, 0.0, 0.0)
    lower: float | None = None
    upper: float | None = None
    damping: float = 0.0
    line: int | None = None

    def __post_init__(self):
        if self.kind not in JOINT_KINDS:
            raise ValueError(f"a joint is one of {', '.join(JOINT_KINDS)}, not {self.kind!r}")
        if not abs(float(np.linalg.norm(self.axis)) - 1) <= 1e-9:       # (NaN too)
            raise ValueError(f"joint {self.name}: the axis {self.axis} is not a unit vector")
        r = np.asarray(self.rotation, dtype=float)
        if not np.allclose(r @ r.T, np.eye(3), atol=1e-9) or np.linalg.det(r) < 0:
            raise ValueError(f"joint {self.name}: the rotation is not proper orthonormal")


@dataclass(frozen=True)
class Robot:
    """A fixed-base tree of joints, parents before children, and uniform ``gravity`` (in
    the base frame)."""

    name: str
    base: str
    joints: tuple
    gravity: tuple = (0.0, 0.0, -9.81)

    def __post_init__(self):
        for i, joint in enumerate(self.joints):
            if not -1 <= joint.parent < i:
                raise ValueError(f"joint {joint.name}: its parent comes after it")

    @property
    def coordinates(self) -> tuple:
        return tuple(j.name for j in self.joints)

    @property
    def dof(self) -> int:
        return len(self.joints)
