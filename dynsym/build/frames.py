"""Frame constructors of the DSL: ``frame A = rotate(N, z, theta)`` and the others.

Each constructor takes the call's argument nodes, evaluates them with the builder's
evaluator and returns the new frame's parent, orientation steps, kind and axis aliases.
The table :data:`FRAME_CONSTRUCTORS` is the registry the builder dispatches on.

=================================  ======================================================
``rotate(A, axis, angle)``          about ``x``/``y``/``z`` of ``A`` or a unit vector fixed in
                                    ``A`` (right-hand rule)
``euler(A, seq, a1, a2, a3)``       body-fixed sequence, one of the 12 (``zxz``, ``xyz``...)
``spin(A, w)``                      given angular velocity ``w`` relative to ``A`` (may use
                                    the new frame's own unit vectors)
``cylindrical(A, theta)``           ``e_R, e_theta, e_z`` (= x, y, z; aliases R, theta)
``spherical(A, theta, phi)``        ``e_r, e_phi, e_theta`` with ``phi`` from ``A.z`` and
                                    azimuth ``theta`` (aliases r, phi, theta; 1.24-1.30)
``path(P, A)``                      Frenet triad ``e_t, e_n, e_b`` of ``P``'s path in ``A``
                                    (aliases t, n, b; 1.31-1.48)
=================================  ======================================================
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..dsl import nodes as ex
from ..expr.evaluate import Evaluator
from ..expr.values import Kind
from ..kinematics.path import frenet_basis
from ..model.orientation import (EULER_SEQUENCES, UNIT_AXES, AxisRotation, ExplicitDcm,
                                 FixedDcm, Spin, euler_steps)
from ..model.symbols import t, time_functions


@dataclass(frozen=True)
class FrameSpec:
    """A frame's orientation as a constructor gives it: its parent, the rotation steps,
    the constructor's kind and the aliases of its axes."""

    parent: str
    steps: tuple
    kind: str
    aliases: tuple = ()


def _fail(node: ex.Node, message: str, expected: str | None = None, hint: str | None = None):
    raise ModelError(Diagnostic(message, node.span, expected=expected, hint=hint))


def _frame_arg(ev: Evaluator, node: ex.Node) -> str:
    return ev.expect(node, Kind.FRAME, "the reference frame").data


def _axis(ev: Evaluator, node: ex.Node, parent: str) -> tuple:
    """A unit axis fixed in ``parent``: ``x``/``y``/``z`` or a vector expression."""
    if isinstance(node, ex.Name) and node.ident in UNIT_AXES:
        return UNIT_AXES[node.ident]
    if isinstance(node, ex.Name) and ev.model.kind_of(node.ident) is None:
        _fail(node, f"unknown axis '{node.ident}'", expected=f"x, y or z (of {parent}), or "
              f"a unit vector fixed in {parent}", hint=f"e.g. rotate({parent}, z, angle) or "
              f"rotate({parent}, ({parent}.x + {parent}.y)/sqrt(2), angle)")
    vector = ev.expect(node, Kind.VECTOR, "the rotation axis").data
    comps = ev.model.kinematics.express(vector, parent)
    if any(c.has(t) or time_functions(c) for c in comps):
        _fail(node, f"the rotation axis is not fixed in frame {parent}",
              hint=f"write the axis with {parent}'s unit vectors and constant components")
    length2 = sp.simplify(sum(c ** 2 for c in comps))
    if length2 != 1:
        _fail(node, f"the rotation axis is not a unit vector (its squared length is "
                    f"{length2})", hint="divide it by its length, e.g. (A.x + A.y)/sqrt(2)")
    return tuple(sp.simplify(c) for c in comps)


def _check_arity(call: ex.Call, count: int, usage: str) -> None:
    if len(call.args) != count:
        _fail(call, f"{call.func} takes {count} arguments, got {len(call.args)}",
              expected=usage)


def rotate(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    _check_arity(call, 3, "rotate(frame, axis, angle)")
    parent = _frame_arg(ev, call.args[0])
    axis = _axis(ev, call.args[1], parent)
    angle = ev.scalar(call.args[2])
    return FrameSpec(parent, (AxisRotation(axis, angle),), "rotate")


def euler(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    _check_arity(call, 5, "euler(frame, sequence, angle1, angle2, angle3)")
    parent = _frame_arg(ev, call.args[0])
    seq = call.args[1]
    if not (isinstance(seq, ex.Name) and seq.ident in EULER_SEQUENCES):
        _fail(seq, "unknown rotation sequence", expected="one of " + ", ".join(EULER_SEQUENCES))
    angles = [ev.scalar(a) for a in call.args[2:]]
    return FrameSpec(parent, euler_steps(seq.ident, angles), "euler")


def spin(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    """A frame known by its angular velocity ``w``. When ``w`` keeps a direction ``u``
    fixed in the parent (so fixed in the frame too), the frame is the rotation about ``u``
    by the integral of the rate from t = 0 (``q`` for a rate ``q'``): it coincides with
    the parent at t = 0 (where the coordinates are zero). Otherwise (or when the rate has
    no closed-form integral, e.g. a prescribed function) its direction cosines are unknown
    functions of time obeying Poisson's equation; along a fixed axis its angular velocity
    is then ``rate * u`` in its own basis too, free of them."""
    _check_arity(call, 2, "spin(frame, angular_velocity)")
    parent = _frame_arg(ev, call.args[0])
    local = Evaluator(ev.model, local_frames=(name,), limits=ev.limits,
                      functions=ev.functions)
    omega = local.expect(call.args[1], Kind.VECTOR, "the angular velocity").data
    own, carried = sp.zeros(3, 1), sp.zeros(3, 1)
    for frame, comps in omega.parts:
        if frame == name:
            own += sp.Matrix(comps)
        else:
            carried += ev.model.kinematics.dcm(parent, frame) * sp.Matrix(comps)
    fixed = fixed_axis(own, carried)
    if fixed is None:
        placeholder = Spin(name, (0, 0, 0))
        return FrameSpec(parent, (Spin(name, tuple(own + placeholder.dcm() * carried)),),
                         "spin")
    axis, rate = fixed
    angle = integral_from_zero(rate)
    if angle is None:             # the axis has the same components in both bases
        return FrameSpec(parent, (Spin(name, tuple(rate * sp.sympify(a) for a in axis)),),
                         "spin")
    return FrameSpec(parent, (AxisRotation(axis, angle),), "spin")


def _constant(expr) -> bool:
    return not (expr.has(t) or time_functions(expr))


def fixed_axis(own, carried) -> tuple[tuple, sp.Expr] | None:
    """``(u, rate)`` when the angular velocity ``own`` (components in the new frame) plus
    ``carried`` (in the parent) is ``rate * u`` with both parts along one constant unit
    vector ``u`` (whose components are then the same in both bases); else ``None``.

    Examples
    --------
    >>> W = sp.Symbol("W")
    >>> fixed_axis(sp.zeros(3, 1), sp.Matrix([0, 0, W]))
    ((0, 0, 1), W)
    >>> fixed_axis(sp.Matrix([0, 0, W]), sp.Matrix([W, 0, 0])) is None
    True
    """
    total = own + carried
    pivot = next((c for c in total if sp.simplify(c) != 0), None)
    if pivot is None:
        return None
    direction = [sp.simplify(c / pivot) for c in total]
    if not all(_constant(c) for c in direction) or any(
            sp.simplify(c) != 0 for part in (own, carried)
            for c in part.cross(sp.Matrix(direction))):
        return None
    length = sp.sqrt(sp.simplify(sum(c ** 2 for c in direction)))
    return tuple(sp.simplify(c / length) for c in direction), sp.simplify(pivot * length)


def integral_from_zero(rate) -> sp.Expr | None:
    """``q`` for a rate ``q'`` (times constants), plus the integral from 0 to t of the
    rest when that is known in closed form and holds no function of time; else ``None``.

    Examples
    --------
    >>> q = sp.Function("q", real=True)(t)
    >>> integral_from_zero(3*q.diff(t) + 2*t)
    t**2 + 3*q(t)
    """
    rates = [d for d in time_functions(rate) if isinstance(d, sp.Derivative)
             and d.derivative_count == 1]
    coefficients = [sp.expand(rate).coeff(d) for d in rates]
    rest = sp.simplify(rate - sum(c * d for c, d in zip(coefficients, rates)))
    if not all(_constant(c) for c in coefficients) or time_functions(rest):
        return None
    s = sp.Dummy("s", nonnegative=True)
    integral = sp.integrate(rest.subs(t, s), (s, 0, t))
    if integral.has(sp.Integral):
        return None
    return sum((c * d.expr for c, d in zip(coefficients, rates)), sp.Integer(0)) + integral


def cylindrical(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    _check_arity(call, 2, "cylindrical(frame, theta)")
    parent = _frame_arg(ev, call.args[0])
    angle = ev.scalar(call.args[1])
    return FrameSpec(parent, (AxisRotation(UNIT_AXES["z"], angle),), "cylindrical",
                     (("R", "x"), ("theta", "y")))


#: Relabel (x, y, z) after rotating about z then y so that x = e_r, y = e_phi, z = e_theta.
_SPHERICAL_RELABEL = sp.ImmutableMatrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])


def spherical(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    _check_arity(call, 3, "spherical(frame, theta, phi)")
    parent = _frame_arg(ev, call.args[0])
    theta, phi = ev.scalar(call.args[1]), ev.scalar(call.args[2])
    steps = (AxisRotation(UNIT_AXES["z"], theta), AxisRotation(UNIT_AXES["y"], phi),
             FixedDcm(_SPHERICAL_RELABEL))
    return FrameSpec(parent, steps, "spherical", (("r", "x"), ("phi", "y"), ("theta", "z")))


def path(ev: Evaluator, call: ex.Call, name: str) -> FrameSpec:
    _check_arity(call, 2, "path(point, frame)")
    point = ev.expect(call.args[0], Kind.POINT, "the moving point").data
    frame = _frame_arg(ev, call.args[1])
    k = ev.model.kinematics
    try:
        matrix, omega = frenet_basis(k, point, frame)
    except ZeroDivisionError:           # a zero velocity, or a zero normal acceleration
        at_rest = all(c == 0 for c in k.express(k.vel(point, frame), frame))
        _fail(call, f"the path frame of {point} in {frame} is undefined: {point} "
              + (f"is at rest in {frame}, so its path has no tangent" if at_rest else
                 f"moves on a straight line in {frame}, so its path has no normal"),
              hint="path(P, A) needs a point moving on a curve in A; use rotate(...) "
                   "or the frame A itself")
    return FrameSpec(frame, (ExplicitDcm(matrix, omega),), "path",
                     (("t", "x"), ("n", "y"), ("b", "z")))


FRAME_CONSTRUCTORS: dict[str, Callable[[Evaluator, ex.Call, str], FrameSpec]] = {
    "rotate": rotate, "euler": euler, "spin": spin, "cylindrical": cylindrical,
    "spherical": spherical, "path": path,
}
