"""A :class:`~dynsym.model.robot.Robot` written as a readable DSL file: per joint a frame
placing the joint (``euler(parent, zyx, yaw, pitch, roll)`` from the origin's ``rpy``), the
link's frame turned about the joint axis by its coordinate (or the joint frame, for a
prismatic joint), the link's origin and mass centre as points, the body with its inertia in
the link's axes, the joint's damping as a torque (or force) with its own constant, gravity.

Angles within 1e-12 of a multiple of pi/12 are written as that multiple (``pi/2``), the
other numbers as the shortest decimal that reads back as the same float.

Examples
--------
>>> from dynsym.model.robot import Body, Joint, Robot
>>> rod = Body(2.0, (0.0, 0.0, -0.5), ((0.1, 0, 0), (0, 0.1, 0), (0, 0, 0.0)))
>>> robot = Robot("arm", "world", (Joint("shoulder", "revolute", -1, "arm", (0.0, 1.0, 0.0),
...                                      rod, damping=0.1),))
>>> print(robot_dsl(robot))                 # doctest: +NORMALIZE_WHITESPACE
# Robot arm: 1 joint (shoulder), converted by dynsym convert.
constants g = 9.81
constants d_shoulder = 0.1        # damping of shoulder
coordinates shoulder
frame world
point O_world
<BLANKLINE>
# joint shoulder: revolute about (0, 1, 0)
frame arm = rotate(world, y, shoulder)
point O_arm = O_world
point G_arm = O_arm - 0.5*arm.z
body arm_body: frame arm, center G_arm, mass 2, inertia 0.1, 0.1, 0, 0, 0, 0
torque arm, world: -d_shoulder*shoulder'*arm.y
<BLANKLINE>
gravity -g*world.z
eom kane
"""

from __future__ import annotations

import math

import numpy as np

from ..model.robot import Robot
from .builder import RESERVED
from .urdf import dsl_name

AXES = "xyz"
#: Angles from a rotation matrix are exact to about this (absolute, radians).
ANGLE_ROUNDING = 1e-15


def number(x: float, tolerance: float = 0.0) -> str:
    """The shortest decimal within a few units in the last place of ``|x|`` (or within
    ``tolerance``; the caller writes the sign): ``2`` for ``2.0``, ``0.4`` for
    ``0.4000000000000001``."""
    x = abs(float(x))
    text = next((t for t in (f"{x:.{d}g}" for d in range(1, 18))
                 if abs(float(t) - x) <= max(4e-16 * x, tolerance)), repr(x))
    return text[:-2] if text.endswith(".0") else text


def angle(x: float) -> str:
    """An angle, exactly as a multiple of pi/12 where it is one to 1e-12."""
    k = round(x / (math.pi / 12))
    if abs(x - k * math.pi / 12) > 1e-12:
        return ("-" if x < 0 else "") + number(x, ANGLE_ROUNDING)
    if k == 0:
        return "0"
    g = math.gcd(k, 12)
    top, bottom = k // g, 12 // g
    text = ("-" if top < 0 else "") + ("pi" if abs(top) == 1 else f"{abs(top)}*pi")
    return text if bottom == 1 else f"{text}/{bottom}"


def combination(terms, zero: str = "0") -> str:
    """``a*U + b*V ...`` of ``(coefficient, text)`` pairs, signs merged, zeros left out.

    >>> combination([(1.0, "A.x"), (-0.5, "A.z"), (0.0, "A.y")])
    'A.x - 0.5*A.z'
    """
    text = ""
    for c, t in terms:
        if c == 0:
            continue
        term = ("" if abs(c) == 1 else number(c) + "*") + t
        text += (("-" if c < 0 else "") + term if not text
                 else (" - " if c < 0 else " + ") + term)
    return text or zero


def _plus(start: str, shift: str) -> str:
    """``start + shift`` (``start - ...`` when ``shift`` is negative, ``start`` when empty)."""
    if not shift:
        return start
    return f"{start} - {shift[1:]}" if shift.startswith("-") else f"{start} + {shift}"


def _vector(v, frame: str) -> str:
    return combination([(c, f"{frame}.{a}") for c, a in zip(v, AXES)])


def _axis(axis, frame: str) -> str:
    """A unit axis fixed in ``frame``: ``x``, ``-frame.y`` or a normalized combination."""
    big = [i for i, c in enumerate(axis) if c != 0]
    if len(big) == 1:
        i = big[0]
        return AXES[i] if axis[i] > 0 else f"-{frame}.{AXES[i]}"
    squares = " + ".join(f"{number(c)}^2" for c in axis if c)
    return f"({_vector(axis, frame)})/sqrt({squares})"


class _Names:
    """DSL names, unique and none reserved."""

    def __init__(self):
        self.used = set(RESERVED) | {"t", "g", "pi", "e"}

    def __call__(self, raw: str) -> str:
        name = dsl_name(raw)
        while name in self.used:
            name += "_"
        self.used.add(name)
        return name


def _euler(rotation) -> tuple | None:
    """``(yaw, pitch, roll)`` of a rotation matrix (body-fixed z, y, x), ``None`` for the
    identity."""
    import warnings

    from scipy.spatial.transform import Rotation

    r = np.asarray(rotation, dtype=float)
    if np.allclose(r, np.eye(3), atol=1e-15):
        return None
    with warnings.catch_warnings():     # at pitch +-pi/2 (gimbal lock) roll is 0: still exact
        warnings.simplefilter("ignore", UserWarning)
        return tuple(float(a) for a in Rotation.from_matrix(r).as_euler("ZYX"))


def robot_dsl(robot: Robot, source: str = "") -> str:
    """The DSL text of ``robot`` (``source``: the file it was read from, for the title)."""
    names = _Names()
    coords = [names(j.name) for j in robot.joints]
    damping = {i: names("d_" + j.name) for i, j in enumerate(robot.joints) if j.damping}
    base = names(robot.base)
    links = [names(j.link) for j in robot.joints]
    frames = {-1: base}
    origins = {-1: names("O_" + robot.base)}
    count = f"{robot.dof} joint{'s' * (robot.dof != 1)} ({', '.join(coords)})"
    lines = [f"# Robot {robot.name}: {count}, converted"
             + (f" from {source}" if source else "") + " by dynsym convert.",
             f"constants g = {number(math.sqrt(sum(c * c for c in robot.gravity)))}"]
    lines += [f"constants {damping[i]} = {number(j.damping)}        # damping of {coords[i]}"
              for i, j in enumerate(robot.joints) if i in damping]
    lines += [f"coordinates {', '.join(coords)}", f"frame {base}", f"point {origins[-1]}"]
    for i, joint in enumerate(robot.joints):
        lines += [""] + _joint(robot, i, names, coords, links, frames, origins, damping)
    g = np.asarray(robot.gravity, dtype=float) / (np.linalg.norm(robot.gravity) or 1)
    lines += ["", f"gravity -g*({_vector(-g, base)})" if np.count_nonzero(g) > 1
              else f"gravity {combination([(c, 'g*' + base + '.' + a) for c, a in zip(g, AXES)])}",
              "eom kane"]
    return "\n".join(lines)


def _joint(robot, i, names, coords, links, frames, origins, damping) -> list:
    joint = robot.joints[i]
    parent, link, q = frames[joint.parent], links[i], coords[i]
    limits = ("" if joint.lower is None else
              f", limits {'-' * (joint.lower < 0)}{number(joint.lower)} .. "
              f"{'-' * (joint.upper < 0)}{number(joint.upper)}")
    axis_text = ", ".join(number(c) if c >= 0 else "-" + number(c) for c in joint.axis)
    out = [f"# joint {joint.name}: {joint.kind} about ({axis_text}){limits}"]
    placed = parent
    angles = _euler(joint.rotation)
    if angles is not None:
        placed = names("J_" + joint.name)
        out.append(f"frame {placed} = euler({parent}, zyx, {', '.join(map(angle, angles))})")
    if joint.kind == "revolute":
        out.append(f"frame {link} = rotate({placed}, {_axis(joint.axis, placed)}, {q})")
    else:
        out.append(f"frame {link} = rotate({placed}, z, 0)")
    origin = names("O_" + joint.link)
    offset = [(c, f"{parent}.{a}") for c, a in zip(joint.offset, AXES)]
    if joint.kind == "prismatic":
        offset += [(c, f"{q}*{link}.{a}") for c, a in zip(joint.axis, AXES)]
    out.append(f"point {origin} = {_plus(origins[joint.parent], combination(offset, ''))}")
    body = joint.body
    if body.mass > 0:
        centre = names("G_" + joint.link)
        shift = combination([(c, f"{link}.{a}") for c, a in zip(body.centre, AXES)], "")
        out.append(f"point {centre} = {_plus(origin, shift)}")
        t = np.asarray(body.inertia)
        values = [t[0, 0], t[1, 1], t[2, 2], -t[0, 1], -t[1, 2], -t[2, 0]]
        out.append(f"body {names(joint.link + '_body')}: frame {link}, center {centre}, mass {number(body.mass)}, "
                   "inertia " + ", ".join(("-" if v < 0 else "") + number(v) for v in values))
    if i in damping:
        along = _vector(joint.axis, link)
        kind = "torque" if joint.kind == "revolute" else "force"
        ends = f"{link}, {parent}" if kind == "torque" else f"{origin}, {origins[joint.parent]}"
        simple = " " not in along and not along.startswith("-")
        rate = f"{damping[i]}*{q}'*" + (along if simple else f"({along})")
        out.append(f"{kind} {ends}: -{rate}")
        if kind == "force" and joint.parent >= 0:     # the reaction's line is the slide's
            out.append(f"torque {parent}: cross(pos({origin}, {origins[joint.parent]}), "
                       f"{rate})")
    frames[i], origins[i] = link, origin
    return out
