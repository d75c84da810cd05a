"""Newton-Euler: ``m a_c = F`` for every mass and ``dH_c/dt = M_c`` for every body,
projected onto the partial velocities (Jourdain's principle), which removes the workless
constraint forces.

The projected momentum rates are built in small pieces, as Kane's inertia forces are
(:func:`~dynsym.eom.kane.inertia_terms`, whose negatives they are): ``m a_c . v_r`` with
the acceleration split into the rates' part ``v_s u_s'`` and the rest, part of the
velocity by part in the frame it is written in (:meth:`~dynsym.eom.generalized.Projector.
inertia`); ``dH_c/dt . w_r`` by the transport theorem applied to ``H_c = [I] w`` in the
body's frame, ``[I] w' + w x [I] w`` (Euler's equations, 5.31, in principal axes). The
loads are not summed into a resultant and a moment about ``c``: each force is projected on
the partial velocities of its own point, each couple on its frame's partial angular
velocities (:meth:`~dynsym.eom.generalized.Projector.load_forces`), which is the same.
The momentum rates as vectors (:func:`momentum_rates`) are the derivation's steps
(:mod:`dynsym.trace.newton`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..kinetics.momentum import spin_momentum
from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import assemble, inertia_terms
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
    = F_r`` for every speed ``u_r``, the momentum rates' projections ``M u' - f*``."""
    state = State.of(model, fast)
    proj = Projector(model, state)
    mass_matrix, rest = inertia_terms(model, state, proj)
    return assemble("newton", model, state, mass_matrix, proj.active_forces() + rest)
