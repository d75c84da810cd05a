"""Newton-Euler equations as vectors: ``F - m a_c`` and ``M_P - dH_P/dt - m v_P x v_c``.

These are the residuals the seed writes by hand for a particle, a body or the whole system
(2.17-2.21, 4.75, 4.82, 5.24): equated to zero with unknown reaction forces declared as
forces, they give the reactions (the normal force in a slot, the force on a shaft). Which
mass a load acts on is :func:`~dynsym.kinetics.carriers.acts_on`'s rule: the mass whose
point it is, the body it is fixed in, or for an applied force at a contact point the body
of the centre it is located from;
gravity acts on every mass. For the whole system, loads on the ground
(massless points at rest in the Newtonian frame that are not points of a body, couples on
frames that do not turn) are not the system's.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m, g, N1
... coordinates y
... frame N
... point O
... point P = O + y*N.y
... particle P, mass m
... gravity -g*N.y
... force P: N1*N.x
... ''')
>>> m.kinematics.express(newton(m, m.particle_at("P")), "N")
(N1, -g*m - m*Derivative(y(t), (t, 2)), 0)
"""

from __future__ import annotations


from ..model.kinetics import Body, Particle
from ..model.model import Model
from ..model.vector import Vector
from ..expr.simplify import tidy
from .carriers import acts_on, fixed_in, working_body
from .loads import frame_torques, labelled_forces
from .momentum import constant_masses, spin_momentum


def _grounded_point(model: Model, point: str) -> bool:
    """A massless point at rest in the Newtonian frame, and not a point of any body: the
    ground's, not the system's."""
    if model.particle_at(point) is not None or any(
            isinstance(m, Body) and fixed_in(model, m, point) for m in model.masses):
        return False
    k = model.kinematics
    return all(tidy(c) == 0 for c in k.express(k.vel(point, model.newtonian.name),
                                               model.newtonian.name))


def _grounded_frame(model: Model, frame: str) -> bool:
    k = model.kinematics
    newtonian = model.newtonian.name
    return all(tidy(c) == 0 for c in k.express(k.angvel(frame, newtonian), newtonian))


def _acts_on(model: Model, mass, kind: str, point: str) -> bool:
    if mass is None:
        return working_body(model, kind, point) is not None or \
            not _grounded_point(model, point)
    return acts_on(model, mass, kind, point)


def _point_of(mass) -> str:
    return mass.point if isinstance(mass, Particle) else mass.center


def applied_force(model: Model, mass=None) -> Vector:
    """The resultant of the loads on ``mass`` (default: every load of the model)."""
    total = Vector()
    for kind, point, force in labelled_forces(model):
        if _acts_on(model, mass, kind, point):
            total = total + force
    return total


def applied_moment(model: Model, about: str, mass=None) -> Vector:
    """Moment about ``about`` of the forces and couples on ``mass`` (default: all)."""
    k = model.kinematics
    total = Vector()
    for kind, point, force in labelled_forces(model):
        if _acts_on(model, mass, kind, point):
            total = total + k.cross(k.pos(point, about), force)
    for frame, couple in frame_torques(model):
        acts = (not _grounded_frame(model, frame) if mass is None
                else isinstance(mass, Body) and frame == mass.frame)
        if acts:
            total = total + couple
    return total


def newton(model: Model, mass=None) -> Vector:
    """``F - sum(m a_c)``: zero along the motion (with the reactions among the forces)."""
    k = model.kinematics
    constant_masses(model)
    masses = model.masses if mass is None else (mass,)
    total = applied_force(model, mass)
    for m in masses:
        total = total - k.acc(_point_of(m), model.newtonian.name) * m.mass
    return total


def euler(model: Model, about: str, mass=None) -> Vector:
    """``M_P - dH_P/dt - m v_P x v_c`` about point ``about`` (4.75 with absolute H_P).

    Taken by parts, as ``M_P - sum(rho x m a_c + d([I_c] w)/dt)`` over the masses
    (``rho`` from ``about`` to the mass centre): differentiating ``rho x m v_c`` gives
    ``(v_c - v_P) x m v_c + rho x m a_c``, whose first part the correction cancels. Each
    mass's acceleration is the kinematics' (memoized, one short chain each), where the
    derivative of the whole ``H_P`` of a 20-link pendulum took 9 of this query's 14 s."""
    k = model.kinematics
    newtonian = model.newtonian.name
    constant_masses(model)
    total = applied_moment(model, about, mass)
    for m in (model.masses if mass is None else (mass,)):
        centre = _point_of(m)
        total = total - k.cross(k.pos(centre, about), k.acc(centre, newtonian)) * m.mass
        if isinstance(m, Body):
            total = total - k.dt(spin_momentum(model, m), newtonian)
    return total
