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
# Robot arm.
# 1 joint (shoulder), converted by dynsym convert.
constants g = 9.81
coordinates shoulder
frame world
point O_world
<BLANKLINE>
# joint shoulder: revolute about (0, 1, 0)
frame arm = rotate(world, y, shoulder)
point O_arm = O_world
constants m_arm = 2
constants cz_arm = -0.5
point G_arm = O_arm + cz_arm*arm.z
constants Ixx_arm = 0.1, Iyy_arm = 0.1
body arm_body: frame arm, center G_arm, mass m_arm, inertia Ixx_arm, Iyy_arm, 0, 0, 0, 0
constants d_shoulder = 0.1
torque arm, world: -d_shoulder*shoulder'*arm.y
<BLANKLINE>
gravity -g*world.z
eom kane
# at rest in the zero configuration, as --recursive starts (--init changes it)
initial shoulder = 0, shoulder' = 0
"""

from __future__ import annotations

import math

import numpy as np

from ..model.robot import Robot
from .builder import RESERVED
from .urdf import dsl_name

AXES = "xyz"
#: The longest line a statement is written on before it is continued.
WIDTH = 88
#: Angles from a rotation matrix are exact to about this (absolute, radians).
ANGLE_ROUNDING = 1e-15


def number(x: float, tolerance: float = 0.0) -> str:
    """The shortest decimal within a few units in the last place of ``|x|`` (or within
    ``tolerance``; the caller writes the sign): ``2`` for ``2.0``, ``0.4`` for
    ``0.4000000000000001``.

    >>> number(0.4000000000000001), number(-2.0), number(2.6279e-13)
    ('0.4', '2', '2.6279e-13')
    """
    x = abs(float(x))
    text = next((t for t in (f"{x:.{d}g}" for d in range(1, 18))
                 if abs(float(t) - x) <= max(4e-16 * x, tolerance)), repr(x))
    return text[:-2] if text.endswith(".0") else text


def angle(x: float) -> str:
    """An angle, exactly as a multiple of pi/12 where it is one to 1e-12.

    >>> angle(1.5707963267948966), angle(-2.356194490192345), angle(0.3)
    ('pi/2', '-3*pi/4', '0.3')
    """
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


def wrapped(line: str, width: int = WIDTH) -> str:
    """A statement continued (``\\``) on indented lines after commas, each line at most
    about ``width`` characters (a longer piece stays whole).

    >>> print(wrapped("constants a = 1, b = 2, c = 3", 20))
    constants a = 1, \\
        b = 2, c = 3
    """
    if len(line) <= width or line.startswith("#"):
        return line
    lines, current = [], ""
    for piece in line.split(", "):
        candidate = f"{current}, {piece}" if current else piece
        if current and len(candidate) + 3 > width:
            lines.append(current + ",")
            current = piece
        else:
            current = candidate
    lines.append(current)
    return " \\\n    ".join(lines)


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


def joint_torques(robot: Robot, texts) -> dict:
    """``JOINT=EXPR`` texts (``--torque``) as joint name to the expression in canonical DSL
    text (parsed by the DSL's grammar: one expression, nothing else).

    Raises
    ------
    DynsymError
        Naming an unknown joint or with the expression's problem and column.

    Examples
    --------
    >>> from dynsym.model.robot import NO_BODY, Joint, Robot
    >>> robot = Robot("r", "base", (Joint("j1", "revolute", -1, "l1", (0, 0, 1), NO_BODY),))
    >>> joint_torques(robot, ["j1 = -2*(j1 - 1) - 0.5*j1'"])
    {'j1': "-2*(j1 - 1) - 0.5*j1'"}
    """
    from ..errors import Diagnostic, ModelError
    from ..dsl.nodes import unparse
    from ..dsl.parser import parse_expression

    torques = {}
    for text in texts:
        name, sep, expression = (part.strip() for part in text.partition("="))
        if not sep or name not in robot.coordinates:
            raise ModelError(Diagnostic(f"--torque {text!r}: not JOINT=EXPR of a joint",
                                        expected="one of " + ", ".join(robot.coordinates)))
        torques[name] = unparse(parse_expression(expression, f"--torque {name}"))
    return torques


def robot_dsl(robot: Robot, source: str = "", torques: dict | None = None) -> str:
    """The DSL text of ``robot`` (``source``: the file it was read from, for the title).

    ``torques`` maps joint names to DSL expressions (checked by the caller) applied as
    the joint's torque (or force, prismatic) between its link and the parent link.
    """
    return _Writer(robot, torques or {}).text(source)


class _Writer:
    """The DSL statements of a robot, joint by joint: each number of the robot (masses,
    centres, inertias, joint offsets) a named constant with its value, so that the
    equations read in symbols and a study can vary them (``--set m_link1=2``)."""

    def __init__(self, robot: Robot, torques: dict):
        self.robot, self.torques, self.names = robot, torques, _Names()
        self.coords = [self.names(j.name) for j in robot.joints]
        self.base = self.names(robot.base)
        self.links = [self.names(j.link) for j in robot.joints]
        self.frames, self.origins = {-1: self.base}, {-1: self.names("O_" + robot.base)}

    def text(self, source: str) -> str:
        robot = self.robot
        count = f"{robot.dof} joint{'s' * (robot.dof != 1)} ({', '.join(self.coords)})"
        lines = [f"# Robot {robot.name}" + (f" from {source}" if source else "") + ".",
                 f"# {count}, converted by dynsym convert.",
                 f"constants g = {number(math.sqrt(sum(c * c for c in robot.gravity)))}",
                 f"coordinates {', '.join(self.coords)}", f"frame {self.base}",
                 f"point {self.origins[-1]}"]
        for i in range(robot.dof):
            lines += [""] + self._joint(i)
        g = np.asarray(robot.gravity, dtype=float) / (np.linalg.norm(robot.gravity) or 1)
        lines += ["", f"gravity -g*({_vector(-g, self.base)})" if np.count_nonzero(g) > 1
                  else "gravity " + combination([(c, f"g*{self.base}.{a}")
                                                 for c, a in zip(g, AXES)]), "eom kane",
                  "# at rest in the zero configuration, as --recursive starts "
                  "(--init changes it)",
                  "initial " + ", ".join([f"{q} = 0" for q in self.coords]
                                         + [f"{q}' = 0" for q in self.coords])]
        return "\n".join(map(wrapped, lines))

    def _constants(self, owner: str, values: dict, out: list) -> list:
        """Names of the nonzero ``values`` (quantity to number) declared as constants
        ``quantity_owner`` (``m_link1``: subscripted by the link in the documents);
        ``"0"`` for the zeros."""
        named = [(self.names(f"{k}_{owner}"), v) if v != 0 else ("0", v)
                 for k, v in values.items()]
        declared = [f"{n} = {'-' if v < 0 else ''}{number(v)}" for n, v in named if v != 0]
        if declared:
            out.append("constants " + ", ".join(declared))
        return [n for n, _ in named]

    def _sum(self, start: str, names, frame: str) -> str:
        terms = [f"{n}*{frame}.{a}" for n, a in zip(names, AXES) if n != "0"]
        return " + ".join([start] + terms)

    def _joint(self, i: int) -> list:
        joint, names = self.robot.joints[i], self.names
        parent, link, q = self.frames[joint.parent], self.links[i], self.coords[i]
        limits = ("" if joint.lower is None else
                  f", limits {'-' * (joint.lower < 0)}{number(joint.lower)} .. "
                  f"{'-' * (joint.upper < 0)}{number(joint.upper)}")
        axis_text = ", ".join(("-" if c < 0 else "") + number(c) for c in joint.axis)
        out = [f"# joint {joint.name}: {joint.kind} about ({axis_text}){limits}"]
        placed, angles = parent, _euler(joint.rotation)
        if angles is not None:
            placed = names("J_" + joint.name)
            out.append(f"frame {placed} = euler({parent}, zyx, "
                       f"{', '.join(map(angle, angles))})")
        turn = (_axis(joint.axis, placed), q) if joint.kind == "revolute" else ("z", "0")
        out.append(f"frame {link} = rotate({placed}, {turn[0]}, {turn[1]})")
        origin = names("O_" + joint.link)
        offset = self._constants(joint.name, dict(zip(AXES, joint.offset)), out)
        position = self._sum(self.origins[joint.parent], offset, parent)
        if joint.kind == "prismatic":
            position += f" + {q}*{_vector(joint.axis, link)}" if sum(
                c != 0 for c in joint.axis) == 1 and max(joint.axis) > 0 else \
                f" + {q}*({_vector(joint.axis, link)})"
        out.append(f"point {origin} = {position}")
        self.frames[i], self.origins[i] = link, origin
        out += self._body(joint, link, origin)
        if joint.damping:
            d = self._constants(joint.name, {"d": joint.damping}, out)[0]
            out += self._load(i, f"-{d}*{q}'")
        if joint.name in self.torques:
            out += self._load(i, f"({self.torques[joint.name]})")
        return out

    def _body(self, joint, link: str, origin: str) -> list:
        body, out = joint.body, []
        if body.mass <= 0:
            return out
        mass = self._constants(joint.link, {"m": body.mass}, out)[0]
        centre = self._constants(joint.link, {f"c{a}": c for a, c in zip(AXES, body.centre)},
                                 out)
        point = self.names("G_" + joint.link)
        out.append(f"point {point} = {self._sum(origin, centre, link)}")
        t = np.asarray(body.inertia)
        inertia = self._constants(joint.link, {
            "Ixx": t[0, 0], "Iyy": t[1, 1], "Izz": t[2, 2], "Ixy": -t[0, 1], "Iyz": -t[1, 2],
            "Izx": -t[2, 0]}, out)
        out.append(f"body {self.names(joint.link + '_body')}: frame {link}, center {point}, "
                   f"mass {mass}, inertia {', '.join(inertia)}")
        return out

    def _load(self, i: int, size: str) -> list:
        """The joint load ``size`` (a torque about the axis, a force along it) on joint
        ``i``'s link, its reaction on the parent link (along the same line)."""
        joint = self.robot.joints[i]
        link, parent = self.links[i], self.frames[joint.parent]
        along = _vector(joint.axis, link)
        along = along if " " not in along and not along.startswith("-") else f"({along})"
        if joint.kind == "revolute":
            return [f"torque {link}, {parent}: {size}*{along}"]
        origin, below = self.origins[i], self.origins[joint.parent]
        out = [f"force {origin}, {below}: {size}*{along}"]
        if joint.parent >= 0:     # the reaction on the parent acts on the slide's line
            out.append(f"torque {parent}: -cross(pos({origin}, {below}), {size}*{along})")
        return out
