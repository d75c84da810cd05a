"""Systems whose mass passes between parts: the mass-centre equation (seed 2.14-2.19,
Example 2.7).

When a part's mass changes with the configuration (the links of a chain passing from the
air onto a scale), Newton's law per part and the energy methods do not apply; the system
as a whole keeps its mass ``m`` and its mass centre moves by ``F = m r_c''`` with
``m r_c = sum(m_i(q) r_i)`` (2.19). The residual ``F - d^2/dt^2 (sum(m_i r_i))`` is zero
along the motion; with an unknown reaction among the forces, it gives the reaction.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m, l, g
... coordinates y
... frame N
... point O
... point H = O + (l - y)/2*N.y
... particle H, mass m*(l - y)/l
... particle O, mass m*y/l
... gravity -g*N.y
... ''')
>>> import sympy as sp
>>> from dynsym.model.symbols import derivative
>>> y, = m.generalized_coordinates
>>> g = m.constant("g").symbol
>>> sp.factor(m.kinematics.express(mass_centre_equation(m), "N")[1].subs(derivative(y, 2), g))
... # no reaction declared: the platform must supply m (g y + y'^2)/l = 3 m g y/l
-m*(g*y(t) + Derivative(y(t), t)**2)/l
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..kinetics.newton_euler import applied_force
from ..model.model import Model
from ..model.vector import Vector
from .momentum import mass_centre


def mass_centre_equation(model: Model) -> Vector:
    """``F - d^2/dt^2 (m r_c)`` of the whole system (the resultant of the loads ``F``).

    Raises
    ------
    ModelError
        When the total mass changes (mass enters or leaves the system).
    """
    total = sum((mass.mass for mass in model.masses), sp.Integer(0))
    k = model.kinematics
    if k.diff_t(total) != 0 and sp.simplify(k.diff_t(total)) != 0:
        raise ModelError(Diagnostic(f"the total mass {sp.simplify(total)} changes: mass "
                                    "enters or leaves the system",
                                    hint="the mass-centre equation needs a system of "
                                         "constant mass"))
    newtonian = model.newtonian.name
    return applied_force(model) - k.dt(mass_centre(model) * total, newtonian, 2)
