"""Newton-Euler: ``m a_c = F`` for every mass and ``dH_c/dt = M_c`` for every body,
projected onto the partial velocities (Jourdain's principle), which removes the workless
constraint forces.

The inertia terms come straight from the kinematics engine: ``a_c`` as the second
Newtonian derivative of the position, ``dH_c/dt`` by the transport theorem applied to
``H_c = [I] w`` in the body's frame (Euler's equations, 5.31, in principal axes). The
loads are not summed into a resultant and a moment about ``c``: each force is projected on
the partial velocities of its own point, each couple on its frame's partial angular
velocities (:meth:`~dynsym.eom.generalized.Projector.load_forces`), which is the same.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..kinetics.momentum import spin_momentum
from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import assemble
from .state import State


@dataclass(frozen=True, eq=False)
class MomentumRate:
    """What one mass puts into the equations, in the state's algebra: ``m a_c`` in
    ``basis`` with the partial velocities ``jacobian`` of the mass centre ``point``, and
    for a body ``dH_c/dt`` in its frame with the partial angular velocities
    ``angular_jacobian`` (both ``None`` for a particle)."""

    mass: object
    point: str
    basis: str
    jacobian: object
    linear: object
    angular_jacobian: object = None
    angular: object = None

    def projected(self):
        """``m a_c . v_r + dH_c/dt . w_r``, one entry per speed ``r``."""
        total = self.jacobian.T * self.linear
        if self.angular is not None:
            total += self.angular_jacobian.T * self.angular
        return total


def momentum_rates(model: Model, state: State, proj: Projector) -> list[MomentumRate]:
    """The rates of linear and angular momentum of every mass, in the model's order."""
    k = model.kinematics
    newtonian = model.newtonian.name
    rates = []
    for mass in model.masses:
        point = mass.point if isinstance(mass, Particle) else mass.center
        basis, _, jac = proj.point(point)
        linear = proj.in_basis(k.acc(point, newtonian) * mass.mass, basis)
        if isinstance(mass, Body):
            _, jac_w = proj.frame(mass.frame)
            angular = proj.in_basis(k.dt(spin_momentum(model, mass), newtonian), mass.frame)
            rates.append(MomentumRate(mass, point, basis, jac, linear, jac_w, angular))
        else:
            rates.append(MomentumRate(mass, point, basis, jac, linear))
    return rates


def newton(model: Model, fast: bool | None = None) -> EquationsOfMotion:
    """Equations of motion by Newton-Euler equations: ``sum(m a_c . v_r + dH_c/dt . w_r)
    = F_r`` for every speed ``u_r``."""
    state = State.of(model, fast)
    proj = Projector(model, state)
    no_accelerations = {a: 0 for a in state.accs}
    inertia = state.zeros(len(state.u))
    for rate in momentum_rates(model, state, proj):
        inertia += rate.projected()
    mass_matrix = state.jacobian(inertia, state.accs)
    forcing = proj.active_forces() - inertia.xreplace(no_accelerations)
    return assemble("newton", model, state, mass_matrix, forcing)
