"""Robot dynamics by recursive algorithms, emitted symbolically as straight-line programs.

Where the closed form of a long chain explodes, the recursions stay linear in the number
of joints: every link's velocity, acceleration, force and composite inertia is a new named
intermediate (a common subexpression by construction), each one a short expression in
the ones before. The programs, in symengine, are

- :func:`inverse_dynamics`: the recursive Newton-Euler algorithm (Luh, Walker and Paul
  1980; Featherstone, *Rigid Body Dynamics Algorithms*, 2008, table 5.1): outward the
  links' angular velocity ``w_i = R^T w_p + a q'_i``, angular acceleration
  ``w'_i = R^T w'_p + a q''_i + (R^T w_p) x a q'_i`` and the acceleration of the origin
  ``a_i = R^T (a_p + w'_p x p + w_p x (w_p x p))`` (plus ``2 w_i x a q'_i + a q''_i`` for a
  prismatic joint), gravity entering as the base's acceleration ``-g``; inward Newton's
  ``f_i = m a_G + sum R f_child`` and Euler's equation about the origin
  ``n_i = I_G w'_i + w_i x I_G w_i + c x m a_G + sum (R n_child + p x R f_child)``;
  ``tau_i = a . n_i`` (revolute) or ``a . f_i`` (prismatic);
- :func:`mass_matrix`: the composite-rigid-body algorithm (Featherstone 2008, table 6.2):
  each subtree's mass, first moment and inertia about the joint, the force of a unit
  acceleration of joint ``i`` carried down to the base, ``M_ji = S_j . (f, n)``;
- :func:`bias`: ``h(q, q') = tau(q, q', 0)`` (Coriolis, centrifugal and gravity forces).

Forward dynamics is ``q'' = M^-1 (tau - h)``, solved in the generated code
(:mod:`dynsym.numeric.robot`). Joint damping is not part of ``tau`` (as in Pinocchio's
``rnea``): the DSL file of a robot writes it as joint torques.

Examples
--------
>>> import math
>>> from dynsym.model.robot import Body, Joint, Robot
>>> rod = Body(2.0, (0.0, 0.0, -1.0), ((0.0,) * 3,) * 3)
>>> robot = Robot("pendulum", "world", (Joint("q", "revolute", -1, "arm", (0, 1, 0), rod),))
>>> program = mass_matrix(robot)
>>> [float(v) for v in program.evaluate({"q_q": 0.3})]      # m l^2
[2.0]
>>> h = bias(robot).evaluate({"q_q": 0.5, "v_q": 0.0})[0]
>>> abs(h - 2.0 * 9.81 * 1.0 * math.sin(0.5)) < 1e-12         # m g l sin(q)
True
"""

from __future__ import annotations

from dataclasses import dataclass

import symengine as se

from ..model.robot import Robot

#: Placement entries closer to zero than this are zero (``cos(pi/2)`` of an ``rpy``).
ROUNDING = 1e-15


@dataclass(frozen=True)
class StraightLine:
    """A program without branches: ``assignments`` ``(name, expression)`` in order, then
    ``outputs`` (expressions in the inputs and the names); ``inputs`` are the symbols
    it reads, by name."""

    inputs: tuple
    assignments: tuple
    outputs: tuple

    def evaluate(self, values: dict) -> list:
        """The outputs as floats, the inputs given by name (for checks, not for speed)."""
        env = {se.Symbol(name): se.RealDouble(float(values[name])) for name in self.inputs}
        for name, expr in self.assignments:
            env[name] = se.RealDouble(float(expr.subs(env)))
        return [float(se.sympify(e).subs(env)) for e in self.outputs]


class _Tape:
    """The assignments of a program being written; each non-trivial value gets a name."""

    def __init__(self, prefix: str):
        self.prefix, self.items, self._memo = prefix, [], {}

    def put(self, expr):
        expr = se.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        if expr in self._memo:
            return self._memo[expr]
        name = se.Symbol(f"{self.prefix}{len(self.items)}")
        self.items.append((name, expr))
        self._memo[expr] = name
        return name

    def vector(self, v) -> tuple:
        return tuple(self.put(x) for x in v)

    def program(self, inputs, outputs) -> "StraightLine":
        """The program computing ``outputs``, without the assignments they do not read."""
        outputs = tuple(se.sympify(e) for e in outputs)
        needed = set().union(*(e.free_symbols for e in outputs))
        kept = []
        for name, expr in reversed(self.items):
            if name in needed:
                kept.append((name, expr))
                needed |= expr.free_symbols
        return StraightLine(tuple(inputs), tuple(reversed(kept)), outputs)


def _clean(x: float):
    """A placement's or body's number: exact where it is a small integer (no ``1.0*x``)."""
    if abs(x) < ROUNDING:
        return se.Integer(0)
    return se.Integer(int(x)) if float(x).is_integer() and abs(x) < 2 ** 31 else \
        se.RealDouble(float(x))


def _cross(a, b) -> tuple:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _matvec(m, v) -> tuple:
    return tuple(_dot(row, v) for row in m)


def _transpose(m) -> tuple:
    return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))


def _add(*vectors) -> tuple:
    return tuple(sum(parts, se.Integer(0)) for parts in zip(*vectors))


def _scale(k, v) -> tuple:
    return tuple(k * x for x in v)


ZERO = (se.Integer(0),) * 3


class _Kinematics:
    """Each joint's placement in its parent link: ``R = R_fixed R_joint(q)`` and the
    origin ``p``, on a tape."""

    def __init__(self, robot: Robot, tape: _Tape):
        self.robot, self.tape = robot, tape
        self.q = _symbols(robot, "q_")
        self.axes = [tuple(_clean(x) for x in j.axis) for j in robot.joints]
        self.rotations, self.offsets = [], []
        for joint, q, a in zip(robot.joints, self.q, self.axes):
            fixed = tuple(tuple(_clean(x) for x in row) for row in joint.rotation)
            offset = tuple(_clean(x) for x in joint.offset)
            if joint.kind == "revolute":
                c, s = tape.put(se.cos(q)), tape.put(se.sin(q))
                turn = tuple(tuple((c if i == j else 0) + (1 - c) * a[i] * a[j]
                                   + s * _skew(a)[i][j] for j in range(3)) for i in range(3))
                rotation = tuple(tape.vector(_matvec(fixed, col)) for col in
                                 _transpose(turn))
                self.rotations.append(_transpose(rotation))
            else:
                self.rotations.append(fixed)
                offset = tape.vector(_add(offset, _scale(q, _matvec(fixed, a))))
            self.offsets.append(offset)

    def down(self, i, v) -> tuple:
        """``R_i^T v``: a vector of the parent's axes in joint ``i``'s link axes."""
        return self.tape.vector(_matvec(_transpose(self.rotations[i]), v))

    def up(self, i, v) -> tuple:
        """``R_i v``: a vector of link ``i``'s axes in its parent's."""
        return self.tape.vector(_matvec(self.rotations[i], v))


def _skew(a) -> tuple:
    return ((0, -a[2], a[1]), (a[2], 0, -a[0]), (-a[1], a[0], 0))


def _body(joint) -> tuple:
    b = joint.body
    inertia = tuple(tuple(_clean(x) for x in row) for row in b.inertia)
    return _clean(b.mass), tuple(_clean(x) for x in b.centre), inertia


def _rnea(robot: Robot, kin: _Kinematics, v, a, gravity: bool) -> list:
    """The joint forces of the motion ``q, v, a`` (a list of expressions on the tape)."""
    tape, n = kin.tape, robot.dof
    base = tuple(-_clean(g) for g in robot.gravity) if gravity else ZERO
    w, wd, acc, forces, moments = [], [], [], [None] * n, [None] * n
    for i, joint in enumerate(robot.joints):
        p = joint.parent
        w_p, wd_p, a_p = (ZERO, ZERO, base) if p < 0 else (w[p], wd[p], acc[p])
        r, axis = kin.offsets[i], kin.axes[i]
        moved = _add(a_p, _cross(wd_p, r), _cross(w_p, _cross(w_p, r)))
        w_down = kin.down(i, w_p)
        if joint.kind == "revolute":
            w_i = tape.vector(_add(w_down, _scale(v[i], axis)))
            wd_i = tape.vector(_add(kin.down(i, wd_p), _scale(a[i], axis),
                                    _cross(w_down, _scale(v[i], axis))))
            a_i = kin.down(i, moved)
        else:
            w_i, wd_i = w_down, kin.down(i, wd_p)
            a_i = tape.vector(_add(kin.down(i, moved), _cross(_scale(2 * v[i], w_i), axis),
                                   _scale(a[i], axis)))
        w.append(w_i), wd.append(wd_i), acc.append(a_i)
        m, c, inertia = _body(joint)
        a_c = tape.vector(_add(a_i, _cross(wd_i, c), _cross(w_i, _cross(w_i, c))))
        force = tape.vector(_scale(m, a_c))
        moment = _add(_matvec(inertia, wd_i), _cross(w_i, tape.vector(_matvec(inertia, w_i))),
                      _cross(c, force))
        forces[i], moments[i] = force, moment
    tau = [None] * n
    for i in reversed(range(n)):
        joint = robot.joints[i]
        f, m_ = tape.vector(forces[i]), tape.vector(moments[i])
        tau[i] = _dot(kin.axes[i], m_ if joint.kind == "revolute" else f)
        if joint.parent >= 0:
            f_up = kin.up(i, f)
            forces[joint.parent] = _add(forces[joint.parent], f_up)
            moments[joint.parent] = _add(moments[joint.parent], kin.up(i, m_),
                                         _cross(kin.offsets[i], f_up))
    return tau


def _crba(robot: Robot, kin: _Kinematics) -> list:
    """The mass matrix's entries, row by row (the composite-rigid-body algorithm)."""
    tape, n = kin.tape, robot.dof
    mass, first, inertia = [], [], []
    for joint in robot.joints:          # each body about its link's origin
        m, c, i_g = _body(joint)
        mass.append(m)
        first.append(_scale(m, c))
        inertia.append(_about(i_g, m, c, ZERO))
    for i in reversed(range(n)):
        parent = robot.joints[i].parent
        if parent < 0:
            continue
        r, p = kin.rotations[i], kin.offsets[i]
        h = kin.up(i, tape.vector(first[i]))
        turned = _transpose([kin.up(i, col) for col in _transpose(inertia[i])])     # R I
        rotated = tuple(tape.vector(_matvec(turned, row)) for row in r)   # R I R^T
        moved = _about(rotated, mass[i], p, h)
        mass[parent] = mass[parent] + mass[i]
        first[parent] = _add(first[parent], h, _scale(mass[i], p))
        inertia[parent] = tuple(_add(a, b) for a, b in zip(inertia[parent], moved))
    matrix = [[None] * n for _ in range(n)]
    for i, joint in enumerate(robot.joints):
        axis = kin.axes[i]
        m_i, h_i = tape.put(mass[i]), tape.vector(first[i])
        i_o = tuple(tape.vector(row) for row in inertia[i])
        if joint.kind == "revolute":
            f, n_ = tape.vector(_cross(axis, h_i)), tape.vector(_matvec(i_o, axis))
        else:
            f, n_ = tape.vector(_scale(m_i, axis)), tape.vector(_cross(h_i, axis))
        j = i
        while True:
            s = kin.axes[j]
            entry = tape.put(_dot(s, n_ if robot.joints[j].kind == "revolute" else f))
            matrix[i][j] = matrix[j][i] = entry
            parent = robot.joints[j].parent
            if parent < 0:
                break
            f = kin.up(j, f)
            n_ = tape.vector(_add(kin.up(j, n_), _cross(kin.offsets[j], f)))
            j = parent
    return [entry for row in matrix for entry in row]


def _about(tensor, m, r, h) -> tuple:
    """The inertia about a point ``B`` of a body whose inertia about ``A`` is ``tensor``,
    first moment about ``A`` is ``h`` and mass ``m``, ``A`` at ``r`` from ``B``:
    ``I_B = I_A + m (r.r 1 - r r^T) + 2 r.h 1 - r h^T - h r^T``."""
    rr, rh = _dot(r, r), _dot(r, h)
    return tuple(tuple(tensor[i][j] + m * ((rr if i == j else 0) - r[i] * r[j])
                       + ((2 * rh) if i == j else 0) - r[i] * h[j] - h[i] * r[j]
                       for j in range(3)) for i in range(3))


def _names(robot: Robot, *prefixes) -> tuple:
    return tuple(f"{prefix}{j.name}" for prefix in prefixes for j in robot.joints)


def _symbols(robot: Robot, prefix: str) -> list:
    return [se.Symbol(f"{prefix}{j.name}") for j in robot.joints]


def mass_matrix(robot: Robot) -> StraightLine:
    """``M(q)``, row by row, of ``robot``; the inputs are ``q_`` and each joint's name."""
    tape = _Tape("x")
    outputs = _crba(robot, _Kinematics(robot, tape))
    return tape.program(_names(robot, "q_"), outputs)


def inverse_dynamics(robot: Robot, gravity: bool = True) -> StraightLine:
    """``tau(q, q', q'')``; the inputs are ``q_j``, ``v_j``, ``a_j`` for each joint ``j``."""
    tape = _Tape("x")
    kin = _Kinematics(robot, tape)
    tau = _rnea(robot, kin, _symbols(robot, "v_"), _symbols(robot, "a_"), gravity)
    return tape.program(_names(robot, "q_", "v_", "a_"), tau)


def bias(robot: Robot) -> StraightLine:
    """``h(q, q')``: the joint forces at rest in acceleration, ``tau(q, q', 0)``."""
    tape = _Tape("x")
    kin = _Kinematics(robot, tape)
    h = _rnea(robot, kin, _symbols(robot, "v_"), [se.Integer(0)] * robot.dof, True)
    return tape.program(_names(robot, "q_", "v_"), h)


def mass_and_bias(robot: Robot) -> StraightLine:
    """``M(q)`` row by row then ``h(q, q')`` on one tape (their kinematics shared): what
    forward dynamics needs."""
    tape = _Tape("x")
    kin = _Kinematics(robot, tape)
    entries = _crba(robot, kin)
    h = _rnea(robot, kin, _symbols(robot, "v_"), [se.Integer(0)] * robot.dof, True)
    return tape.program(_names(robot, "q_", "v_"), entries + h)


__all__ = ["StraightLine", "bias", "inverse_dynamics", "mass_and_bias", "mass_matrix"]
