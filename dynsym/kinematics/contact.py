"""The contact of a disc with a plane: from the disc's centre to its rim's lowest point.

For a disc of radius ``r`` with unit axle ``a`` touching a plane of unit normal ``n``, the
contact is ``r d / |d|`` with ``d = a x (a x n) = (a.n) a - n`` (in the disc's plane, pointing
down the normal). ``|d| = sqrt(1 - (a.n)^2)`` is the cosine of the disc's lean from the
normal; it is taken without absolute value, as the (trigonometrically simplified) base of
the square, with the sign that makes it positive where every coordinate is zero: the
textbook vector ``-r B.z`` of a leaning disc, valid while the disc is not past horizontal.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants r
... coordinates psi, phi
... frame N
... frame A = rotate(N, z, psi)
... frame B = rotate(A, x, phi)
... ''')
>>> from dynsym.model.vector import Vector
>>> k = m.kinematics
>>> r = m.constant("r").symbol
>>> k.express(rim_vector(k, Vector.unit("B", "y"), Vector.unit("N", "z"), r), "B")
(0, 0, -r)
"""

from __future__ import annotations

import sympy as sp

from ..model.symbols import on_reals, time_functions
from ..model.vector import Vector


def lean_cosine(k, axle: Vector, normal: Vector) -> sp.Expr:
    """``sqrt(1 - (a.n)^2)`` without absolute values, positive where the coordinates are
    zero (the disc upright or leaning less than a right angle)."""
    along = k.dot(axle, normal)
    square = sp.trigsimp(sp.factor(1 - along ** 2))
    root = on_reals(lambda e: sp.sqrt(e).replace(sp.Abs, lambda a: a), square)
    at_zero = root.xreplace({f: 0 for f in sorted(time_functions(root), key=str,
                                                   reverse=True)})
    return -root if at_zero.is_negative else root


def rim_vector(k, axle: Vector, normal: Vector, radius) -> Vector:
    """From the centre of a disc (``radius``, unit ``axle``) to its point lowest along the
    unit ``normal``; see the module notes for the sign of the lean's cosine."""
    down = k.cross(axle, k.cross(axle, normal))          # (a.n) a - n: in the disc's plane
    frame = down.parts[0][0] if down.parts else k.model.newtonian.name
    scale = radius / lean_cosine(k, axle, normal)
    components = [c * scale for c in k.express(down, frame)]
    return Vector.from_components(frame, components)
