"""Path (normal-tangential) coordinates of a point's trajectory: the seed's 1.31-1.48.

With ``v`` and ``a`` the velocity and acceleration of the point in the frame:

- speed ``s' = |v|`` and tangent ``e_t = v/|v|`` (1.31, 1.37);
- curvature ``kappa = |v x a|/|v|^3`` and radius of curvature ``rho = 1/kappa`` (1.38-1.40);
- principal normal ``e_n``: the unit part of ``a`` perpendicular to ``v`` (1.34-1.36);
- binormal ``e_b = e_t x e_n = (v x a)/|v x a|``;
- torsion ``k_tau = (v x a) . a'/|v x a|^2`` (1.47, 1.48);
- the Frenet triad rotates at the Darboux vector ``s' (k_tau e_t + kappa e_b)``.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants R > 0, w > 0
... frame N
... point O
... point P = O + R*cos(w*t)*N.x + R*sin(w*t)*N.y
... ''')
>>> import sympy as sp
>>> sp.simplify(radius_of_curvature(m.kinematics, "P", "N"))
R
"""

from __future__ import annotations

import sympy as sp

from ..model.vector import Vector
from ..model.engine import Kinematics


def speed(k: Kinematics, point: str, frame: str) -> sp.Expr:
    return k.magnitude(k.vel(point, frame))


def tangent(k: Kinematics, point: str, frame: str) -> Vector:
    return k.vel(point, frame) / speed(k, point, frame)


def _v_cross_a(k: Kinematics, point: str, frame: str) -> Vector:
    return k.cross(k.vel(point, frame), k.acc(point, frame))


def curvature(k: Kinematics, point: str, frame: str) -> sp.Expr:
    return k.magnitude(_v_cross_a(k, point, frame)) / speed(k, point, frame) ** 3


def radius_of_curvature(k: Kinematics, point: str, frame: str) -> sp.Expr:
    return speed(k, point, frame) ** 3 / k.magnitude(_v_cross_a(k, point, frame))


def tangential_acc(k: Kinematics, point: str, frame: str) -> sp.Expr:
    """``s''``, the component of the acceleration along the path."""
    return k.dot(k.acc(point, frame), tangent(k, point, frame))


def normal(k: Kinematics, point: str, frame: str) -> Vector:
    e_t = tangent(k, point, frame)
    a = k.acc(point, frame)
    a_n = a - e_t * k.dot(a, e_t)
    return a_n / k.magnitude(a_n)


def binormal(k: Kinematics, point: str, frame: str) -> Vector:
    vxa = _v_cross_a(k, point, frame)
    return vxa / k.magnitude(vxa)


def torsion(k: Kinematics, point: str, frame: str) -> sp.Expr:
    vxa = _v_cross_a(k, point, frame)
    jerk = k.dt(k.acc(point, frame), frame)
    return k.dot(vxa, jerk) / k.dot(vxa, vxa)


def frenet_basis(k: Kinematics, point: str, frame: str):
    """Direction cosines of (e_t, e_n, e_b) in ``frame`` and the triad's angular velocity
    in its own basis, ``(s' k_tau, 0, s' kappa)``."""
    rows = [k.express(vec(k, point, frame), frame) for vec in (tangent, normal, binormal)]
    s_dot = speed(k, point, frame)
    omega = (s_dot * torsion(k, point, frame), sp.Integer(0), s_dot * curvature(k, point, frame))
    return sp.ImmutableMatrix(rows), omega
