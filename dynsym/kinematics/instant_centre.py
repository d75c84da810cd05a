"""The instantaneous centre of zero velocity of a body in plane motion (seed 1.95-1.97).

A body (frame ``B``) moves in a plane relative to frame ``F``; ``Q`` is a point of the body
with velocity ``v_Q``. The point ``C`` of the body's plane with ``v_Q + w x (C - Q) = 0``
is ``C = Q + w x v_Q / |w|^2``. It exists when the motion is plane (``w . v_Q = 0``) and
the body rotates (``w != 0``; parallel velocities mean translation, 1.97).

Examples
--------
>>> import dynsym, sympy as sp
>>> m = dynsym.parse('''
... constants r > 0
... coordinates x
... frame N
... frame B = rotate(N, z, -x/r)
... point O
... point D = O + x*N.x + r*N.y
... ''')
>>> c = instant_centre(m.kinematics, "B", "N", "D")       # a rolling wheel
>>> [sp.simplify(c_i) for c_i in m.kinematics.express(c, "N")]
[x(t), 0, 0]
"""

from __future__ import annotations

import sympy as sp

from ..model.vector import Vector
from ..model.engine import Kinematics


class NoInstantCentre(ValueError):
    """The motion is not plane, so it has no instant centre."""


def instant_centre(k: Kinematics, body: str, frame: str, point: str) -> Vector:
    """Position of the instant centre of ``body``'s motion relative to ``frame``, from the
    origin of ``frame``, using ``point`` (a point moving with the body)."""
    w = k.angvel(body, frame)
    v = k.vel(point, frame)
    if sp.simplify(k.dot(w, v)) != 0:
        raise NoInstantCentre(
            f"the motion of {body} relative to {frame} is not plane: the angular velocity "
            f"is not perpendicular to the velocity of {point}")
    return k.pos(point, k.model.origin_of(frame)) + k.cross(w, v) / k.dot(w, w)
