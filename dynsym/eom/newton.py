"""Newton-Euler: ``m a_c = F`` for every mass and ``dH_c/dt = M_c`` for every body,
projected onto the partial velocities (Jourdain's principle), which removes the workless
constraint forces.

The inertia terms come straight from the kinematics engine: ``a_c`` as the second
Newtonian derivative of the position, ``dH_c/dt`` by the transport theorem applied to
``H_c = [I] w`` in the body's frame (Euler's equations, 5.31, in principal axes).
"""

from __future__ import annotations

from ..kinetics.momentum import spin_momentum
from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import assemble
from .state import State


def newton(model: Model, fast: bool | None = None) -> EquationsOfMotion:
    """Equations of motion by Newton-Euler equations."""
    state = State.of(model, fast)
    proj = Projector(model, state)
    k = model.kinematics
    newtonian = model.newtonian.name
    n = len(state.u)
    mass_matrix, forcing = state.zeros(n, n), proj.active_forces()
    no_accelerations = {a: 0 for a in state.accs}

    def add(jac, rate):
        """Project a momentum rate ``rate`` (linear in the accelerations) onto ``jac``."""
        nonlocal mass_matrix, forcing
        mass_matrix += jac.T * state.jacobian(rate, state.accs)
        forcing -= jac.T * rate.xreplace(no_accelerations)

    for mass in model.masses:
        point = mass.point if isinstance(mass, Particle) else mass.center
        basis, _, jac = proj.point(point)
        add(jac, proj.in_basis(k.acc(point, newtonian) * mass.mass, basis))
        if isinstance(mass, Body):
            _, jac_w = proj.frame(mass.frame)
            add(jac_w, proj.in_basis(k.dt(spin_momentum(model, mass), newtonian), mass.frame))
    return assemble("newton", model, state, mass_matrix, forcing)
