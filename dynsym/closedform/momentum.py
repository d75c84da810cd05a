"""The mass centre of a system: ``m r_c = sum(m_i r_i)`` (2.14); it moves as a particle of
the total mass under the resultant force, and stays at rest when the momentum is zero and
no external force acts (4.35-4.37).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m1, m2
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m1
... particle O, mass m2
... ''')
>>> m.kinematics.express(mass_centre(m), "N")
(m1*x(t)/(m1 + m2), 0, 0)
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..kinetics.loads import mass_points
from ..model.model import Model
from ..model.vector import Vector


def mass_centre(model: Model) -> Vector:
    """The mass centre's position from the first point (bodies at their centres)."""
    k = model.kinematics
    points = list(mass_points(model))
    if not points:
        raise ModelError(Diagnostic("the model has no masses", hint="declare particles or "
                                    "bodies"))
    total = sum((mass for _, mass in points), sp.Integer(0))
    moment = sum((k.pos(point) * mass for point, mass in points), Vector())
    return moment / total
