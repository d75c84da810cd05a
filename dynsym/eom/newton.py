"""Newton-Euler: ``m a_c = F`` for every mass and ``dH_c/dt = M_c`` for every body,
projected onto the partial velocities (Jourdain's principle), which removes the workless
constraint forces.

The inertia terms come straight from the kinematics engine: ``a_c`` as the second
Newtonian derivative of the position, ``dH_c/dt`` by the transport theorem applied to
``H_c = [I] w`` in the body's frame (Euler's equations, 5.31, in principal axes).
"""

from __future__ import annotations

import sympy as sp

from ..kinetics.momentum import spin_momentum
from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import from_residual
from .state import State


def newton(model: Model) -> EquationsOfMotion:
    """Equations of motion by Newton-Euler equations."""
    state = State.of(model)
    proj = Projector(model, state)
    k = model.kinematics
    newtonian = model.newtonian.name
    inertia = sp.zeros(len(state.u), 1)
    for mass in model.masses:
        point = mass.point if isinstance(mass, Particle) else mass.center
        basis, _, jac = proj.point(point)
        inertia += jac.T * proj.in_basis(k.acc(point, newtonian) * (-mass.mass), basis)
        if isinstance(mass, Body):
            _, jac_w = proj.frame(mass.frame)
            rate = k.dt(spin_momentum(model, mass), newtonian)
            inertia += jac_w.T * proj.in_basis(-rate, mass.frame)
    return from_residual("newton", model, state, -(proj.active_forces() + inertia))
