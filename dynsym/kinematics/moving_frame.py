"""Velocity and acceleration through a moving (translating and rotating) frame.

With ``R`` the position of the moving frame's origin ``Q``, ``rho`` the position of the
point from ``Q``, ``w`` and ``w'`` the moving frame's angular velocity and acceleration,
and ``(.)_r`` derivatives seen in the moving frame (the seed's 1.60-1.66):

- ``v = R' + w x rho + rho'_r``
- ``a = R'' + w' x rho + w x (w x rho) + rho''_r + 2 w x rho'_r``

Each term is returned separately, labelled by its physical name, so a derivation can show
(and a checker can name) the Coriolis term and the others.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants w
... coordinates s
... frame N
... frame B = rotate(N, z, w*t)
... point O
... point P = O + s*B.x
... ''')
>>> [term.name for term in acceleration_terms(m.kinematics, "P", "N", "B", "O")]
['transport', 'euler', 'centripetal', 'relative', 'coriolis']
"""

from __future__ import annotations

from dataclasses import dataclass

from ..model.vector import Vector
from ..model.engine import Kinematics


@dataclass(frozen=True)
class Term:
    """One term of a moving-frame decomposition."""

    name: str        # transport, rotation, euler, centripetal, relative, coriolis
    formula: str     # plain text, e.g. "2 w x rho'_r"
    latex: str
    value: Vector


def _parts(k: Kinematics, point: str, frame: str, moving: str, origin: str):
    rho = k.pos(point, origin)
    return rho, k.angvel(moving, frame), k.dt(rho, moving)


def velocity_terms(k: Kinematics, point: str, frame: str, moving: str, origin: str
                   ) -> tuple[Term, ...]:
    """``v = R' + w x rho + rho'_r`` (1.63), moving frame ``moving`` with origin ``origin``."""
    rho, w, rho_r = _parts(k, point, frame, moving, origin)
    return (
        Term("transport", "R'", r"\dot{\vec R}", k.vel(origin, frame)),
        Term("rotation", "w x rho", r"\vec\omega\times\vec\rho", k.cross(w, rho)),
        Term("relative", "rho'_r", r"(\dot{\vec\rho})_r", rho_r),
    )


def acceleration_terms(k: Kinematics, point: str, frame: str, moving: str, origin: str
                       ) -> tuple[Term, ...]:
    """The five-term acceleration (1.66), moving frame ``moving`` with origin ``origin``."""
    rho, w, rho_r = _parts(k, point, frame, moving, origin)
    return (
        Term("transport", "R''", r"\ddot{\vec R}", k.acc(origin, frame)),
        Term("euler", "w' x rho", r"\dot{\vec\omega}\times\vec\rho",
             k.cross(k.angacc(moving, frame), rho)),
        Term("centripetal", "w x (w x rho)", r"\vec\omega\times(\vec\omega\times\vec\rho)",
             k.cross(w, k.cross(w, rho))),
        Term("relative", "rho''_r", r"(\ddot{\vec\rho})_r", k.dt(rho, moving, 2)),
        Term("coriolis", "2 w x rho'_r", r"2\,\vec\omega\times(\dot{\vec\rho})_r",
             k.cross(w, rho_r) * 2),
    )


def total(terms) -> Vector:
    """The sum of a decomposition's terms."""
    result = Vector()
    for term in terms:
        result = result + term.value
    return result
