"""Kinetic energy, linear and angular momentum of particles and rigid bodies.

- ``T = sum(m v.v/2) + sum(w . [I] w/2)`` (3.53, 3.54, with Koenig's split for bodies);
- ``p = sum(m v_c)``;
- ``H_P = sum(rho x m v) + sum([I_c] w)`` about a point ``P`` with absolute velocities (the
  seed's 4.54, 4.85 and 5.18); :func:`relative_angular_momentum` uses velocities relative to
  ``P`` instead (``h_P``, 4.57, 4.84).

All velocities are relative to the Newtonian frame.

Examples
--------
>>> import dynsym, sympy as sp
>>> m = dynsym.parse('''
... constants m, l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... ''')
>>> kinetic_energy(m)
l**2*m*Derivative(theta(t), t)**2/2
>>> m.kinematics.express(angular_momentum(m, "O"), "N")
(0, 0, l**2*m*Derivative(theta(t), t))
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.kinetics import Body, Particle
from ..model.model import Model
from ..model.symbols import t, time_functions
from ..model.vector import Vector


def constant_masses(model: Model) -> None:
    """Refuse masses that change with the configuration or time (a falling chain's parts):
    Newton's law per mass, momentum and energy do not apply to them.

    Raises
    ------
    ModelError
        Naming the first variable mass.
    """
    mass = varying_mass(model)
    if mass is not None:
        where = mass.point if isinstance(mass, Particle) else mass.name
        raise ModelError(Diagnostic(
            f"the mass at {where} changes with the motion ({mass.mass}): mass passes "
            "between parts, so Newton's law per mass, momentum and energy methods do "
            "not apply (the arriving parts' impacts dissipate energy)", mass.span,
            hint="use mass_centre_equation() for the system as a whole"))


def varying_mass(model: Model):
    """The first mass that changes with the configuration or time, or ``None``."""
    return next((m for m in model.masses
                 if time_functions(m.mass) or t in m.mass.free_symbols), None)


def _selected(model: Model, masses):
    constant_masses(model)
    return model.masses if masses is None else masses


def kinetic_energy(model: Model, masses=None) -> sp.Expr:
    """Kinetic energy of ``masses`` (default: all)."""
    k = model.kinematics
    newtonian = model.newtonian.name
    total = sp.Integer(0)
    for mass in _selected(model, masses):
        point = mass.point if isinstance(mass, Particle) else mass.center
        v = k.vel(point, newtonian)
        total += mass.mass * k.dot(v, v) / 2
        if isinstance(mass, Body):
            w = sp.Matrix(k.express(k.angvel(mass.frame, newtonian), mass.frame))
            total += (w.T * sp.Matrix(mass.inertia) * w)[0] / 2
    return total


def momentum(model: Model, masses=None) -> Vector:
    """Linear momentum ``sum(m v_c)``."""
    k = model.kinematics
    total = Vector()
    for mass in _selected(model, masses):
        point = mass.point if isinstance(mass, Particle) else mass.center
        total = total + k.vel(point, model.newtonian.name) * mass.mass
    return total


def spin_momentum(model: Model, body: Body) -> Vector:
    """``[I_c] w`` of a body, in its own frame."""
    k = model.kinematics
    w = sp.Matrix(k.express(k.angvel(body.frame, model.newtonian.name), body.frame))
    return Vector.from_components(body.frame, sp.Matrix(body.inertia) * w)


def _angular_momentum(model: Model, point: str, masses, relative: bool) -> Vector:
    k = model.kinematics
    newtonian = model.newtonian.name
    base = k.vel(point, newtonian) if relative else Vector()
    total = Vector()
    for mass in _selected(model, masses):
        at = mass.point if isinstance(mass, Particle) else mass.center
        v = k.vel(at, newtonian) - base
        total = total + k.cross(k.pos(at, point), v) * mass.mass
        if isinstance(mass, Body):
            total = total + spin_momentum(model, mass)
    return total


def angular_momentum(model: Model, point: str, masses=None) -> Vector:
    """``H_P``: moments about ``point`` of the absolute momenta (4.54, 4.85, 5.18)."""
    return _angular_momentum(model, point, masses, relative=False)


def relative_angular_momentum(model: Model, point: str, masses=None) -> Vector:
    """``h_P``: moments about ``point`` of the momenta relative to ``point`` (4.57, 4.84)."""
    return _angular_momentum(model, point, masses, relative=True)
