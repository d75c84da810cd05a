"""The functions an expression may call, as a registry of signatures and implementations.

Each entry lists its accepted argument kinds (possibly several overloads) and the kind of
its result, so that the same table serves type checking (errors at build time, with
columns) and evaluation.

Examples
--------
>>> sorted(n for n in FUNCTIONS if FUNCTIONS[n].group == "kinematics")
['acc', 'angacc', 'angvel', 'dt', 'ic', 'pos', 'vel']
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from ..errors import KinematicsError, ModelError
from ..kinematics import path
from ..kinetics import loads as loads_
from ..kinetics import momentum as momentum_
from ..kinematics.instant_centre import NoInstantCentre, instant_centre
from ..model.symbols import t
from .values import Kind

S, V, F, P = Kind.SCALAR, Kind.VECTOR, Kind.FRAME, Kind.POINT


class CallError(ValueError):
    """Raised by an implementation; the evaluator adds the call's location and raises
    ``kind`` (a :class:`~dynsym.errors.DynsymError` subclass)."""

    def __init__(self, message: str, kind=ModelError):
        super().__init__(message)
        self.kind = kind


@dataclass(frozen=True)
class Function:
    name: str
    signatures: tuple[tuple[tuple[Kind, ...], Kind], ...]
    impl: Callable
    doc: str
    group: str


FUNCTIONS: dict[str, Function] = {}


def _register(name, signatures, doc, group):
    def decorate(impl):
        FUNCTIONS[name] = Function(name, tuple(signatures), impl, doc, group)
        return impl
    return decorate


# ---- scalar functions ------------------------------------------------------------------
_SCALAR = {
    "sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin,
    "acos": sp.acos, "atan": sp.atan, "exp": sp.exp, "log": sp.log, "abs": sp.Abs,
    "sec": sp.sec, "csc": sp.csc, "cot": sp.cot, "sinh": sp.sinh, "cosh": sp.cosh,
    "tanh": sp.tanh, "sign": sp.sign,
}
for _name, _func in _SCALAR.items():
    _register(_name, [((S,), S)], f"{_name}(x)", "scalar")(
        lambda k, args, f=_func: f(args[0]))


@_register("atan2", [((S, S), S)], "atan2(y, x): the angle of the point (x, y)", "scalar")
def _atan2(k, args):
    return sp.atan2(args[0], args[1])


def _order(value) -> int:
    if not (isinstance(value, sp.Integer) and 1 <= value <= 10):
        raise CallError("the order of a derivative must be a whole number from 1 to 10")
    return int(value)


@_register("period", [((S,), S)], "period(f): the smallest period of f in time", "scalar")
def _period(k, args):
    period = sp.periodicity(args[0], t)
    if period is None or period == 0:
        raise CallError("the expression is not periodic in t (or its period cannot be found)")
    return period


# ---- vector algebra ----------------------------------------------------------------------
@_register("dot", [((V, V), S)], "dot(u, v): scalar product", "vector")
def _dot(k, args):
    return k.dot(args[0], args[1])


@_register("cross", [((V, V), V)], "cross(u, v): vector product", "vector")
def _cross(k, args):
    return k.cross(args[0], args[1])


@_register("mag", [((V,), S)], "mag(v): magnitude |v|", "vector")
def _mag(k, args):
    return k.magnitude(args[0])


@_register("unit", [((V,), V)], "unit(v): v/|v|", "vector")
def _unit(k, args):
    return args[0] / k.magnitude(args[0])


# ---- kinematics -----------------------------------------------------------------------------
@_register("angvel", [((F, F), V)], "angvel(B, A): angular velocity of B relative to A",
           "kinematics")
def _angvel(k, args):
    return k.angvel(args[0], args[1])


@_register("angacc", [((F, F), V)], "angacc(B, A): angular acceleration of B relative to A",
           "kinematics")
def _angacc(k, args):
    return k.angacc(args[0], args[1])


@_register("pos", [((P,), V), ((P, P), V)],
           "pos(P[, Q]): position of P from Q (default: the first point)", "kinematics")
def _pos(k, args):
    return k.pos(*args)


@_register("vel", [((P, F), V)], "vel(P, A): velocity of P relative to frame A",
           "kinematics")
def _vel(k, args):
    return k.vel(args[0], args[1])


@_register("acc", [((P, F), V)], "acc(P, A): acceleration of P relative to frame A",
           "kinematics")
def _acc(k, args):
    return k.acc(args[0], args[1])


@_register("dt", [((S,), S), ((S, S), S), ((V, F), V), ((V, F, S), V)],
           "dt(f[, n]) or dt(v, A[, n]): n-th time derivative (of a vector, as seen in A)",
           "kinematics")
def _dt(k, args):
    if isinstance(args[0], sp.Basic):
        order = _order(args[1]) if len(args) > 1 else 1
        result = args[0]
        for _ in range(order):
            result = k.diff_t(result)
        return result
    order = _order(args[2]) if len(args) > 2 else 1
    return k.dt(args[0], args[1], order)


@_register("ic", [((F, F, P), V)],
           "ic(B, A, Q): instant centre of body B's plane motion relative to A, using the "
           "body point Q; its position from A's origin", "kinematics")
def _ic(k, args):
    try:
        return instant_centre(k, *args)
    except NoInstantCentre as exc:
        raise CallError(str(exc), KinematicsError) from None
    except ZeroDivisionError:
        raise CallError(f"{args[0]} does not rotate relative to {args[1]}: its motion is a "
                        "translation, with no instant centre", KinematicsError) from None


# ---- path coordinates ---------------------------------------------------------------------
_PATH = {
    "speed": (path.speed, S, "speed(P, A): |v| of P relative to A"),
    "tangent": (path.tangent, V, "tangent(P, A): unit tangent e_t of P's path in A"),
    "normal": (path.normal, V, "normal(P, A): principal normal e_n of P's path in A"),
    "binormal": (path.binormal, V, "binormal(P, A): binormal e_b = e_t x e_n"),
    "curvature": (path.curvature, S, "curvature(P, A): curvature kappa of P's path in A"),
    "radius_of_curvature": (path.radius_of_curvature, S,
                            "radius_of_curvature(P, A): 1/kappa"),
    "torsion": (path.torsion, S, "torsion(P, A): torsion of P's path in A"),
    "tangential_acc": (path.tangential_acc, S,
                       "tangential_acc(P, A): s'', the acceleration along the path"),
}
for _name, (_impl, _kind, _doc) in _PATH.items():
    _register(_name, [((P, F), _kind)], _doc, "path")(
        lambda k, args, f=_impl: f(k, args[0], args[1]))


# ---- kinetics --------------------------------------------------------------------------------
B = Kind.BODY


def _masses(k, args):
    """The masses named by a leading body or particle-point argument (all when absent)."""
    if not args:
        return None
    name = args[0]
    model = k.model
    if model.kind_of(name) == "body":
        return (model.body(name),)
    particle = model.particle_at(name)
    if particle is None:
        raise CallError(f"no particle at point {name}")
    return (particle,)


@_register("kinetic_energy", [((), S), ((B,), S), ((P,), S)],
           "kinetic_energy([X]): of the system, or of body X, or of the particle at X",
           "kinetics")
def _kinetic_energy(k, args):
    return momentum_.kinetic_energy(k.model, _masses(k, args))


@_register("potential_energy", [((), S)],
           "potential_energy(): of gravity, springs and potentials (gravity zero at the "
           "origin)", "kinetics")
def _potential_energy(k, args):
    return loads_.potential_energy(k.model)


@_register("momentum", [((), V), ((B,), V), ((P,), V)],
           "momentum([X]): linear momentum of the system, a body or a particle", "kinetics")
def _momentum(k, args):
    return momentum_.momentum(k.model, _masses(k, args))


@_register("angular_momentum", [((P,), V), ((B, P), V), ((P, P), V)],
           "angular_momentum([X,] P): about point P, of the system or of X (absolute "
           "velocities, H_P)", "kinetics")
def _angular_momentum(k, args):
    return momentum_.angular_momentum(k.model, args[-1], _masses(k, args[:-1]))


@_register("relative_angular_momentum", [((P,), V), ((B, P), V), ((P, P), V)],
           "relative_angular_momentum([X,] P): h_P, with velocities relative to P",
           "kinetics")
def _relative_angular_momentum(k, args):
    return momentum_.relative_angular_momentum(k.model, args[-1], _masses(k, args[:-1]))


@_register("eom", [((S,), S)],
           "eom(q): the equation of motion of coordinate q, as an expression equal to zero "
           "(M q'' - f, by the model's method)", "kinetics")
def _eom(k, args):
    from ..eom import derive_eom
    model = k.model
    if args[0] not in model.generalized_coordinates:
        raise CallError("eom(...) takes a coordinate")
    return derive_eom(model).row(args[0])


@_register("motion", [((S,), S), ((S, S, S), S)],
           "motion(f[, eps, n]): f along the motion from the initial state, in closed form "
           "(to order n in the small constant eps)", "kinetics")
def _motion(k, args):
    from ..closedform.motion import along, motion
    model = k.model
    small, order = None, 1
    if len(args) == 3:
        small = args[1]
        if not (isinstance(small, sp.Symbol) and model.kind_of(str(small)) == "constant"):
            raise CallError("the small parameter of motion(f, eps, n) is a constant")
        order = _order(args[2])
    solution = k.cached(("motion", small, order), lambda: motion(model, small, order))
    value = along(model, args[0], solution)
    if small is not None:
        value = sp.series(value, small, 0, order + 1).removeO()
    return value
