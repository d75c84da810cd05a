"""Kane's method with generalized speeds ``u = q'``.

``F_r + F_r* = 0`` with the generalized inertia forces
``F_r* = sum(-m a . v_r) + sum(-(I alpha + w x I w) . w_r)``; accelerations are obtained by
differentiating the frozen velocity components with the chain rule: in a basis ``F`` that
turns at ``w_F``, ``a = (v_F)' + w_F x v`` (the transport theorem, 1.52); each body's
``alpha`` has the components ``d/dt`` of ``w``'s in its own basis, since ``w'`` is the same
in both frames (1.57).
"""

from __future__ import annotations

import sympy as sp

from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .constraints import acceleration_rest, project, velocity_form
from .state import State


def inertia_terms(model: Model, state: State, proj: Projector):
    """``(M, f*)``: the generalized inertia forces are ``F_r* = -M a + f*``.

    ``M = sum(m J^T J) + sum(J_w^T I J_w)`` from the partial velocities ``J``; ``f*`` from
    the acceleration terms that the accelerations do not multiply.
    """
    n = len(state.u)
    mass_matrix, rest = sp.zeros(n, n), sp.zeros(n, 1)
    for mass in model.masses:
        point = mass.point if isinstance(mass, Particle) else mass.center
        basis, v, jac = proj.point(point)
        acc = v.applyfunc(state.dt_rest)
        if basis != model.newtonian.name:          # components in a turning basis
            w, _ = proj.frame(basis)
            acc += w.cross(v)
        mass_matrix += mass.mass * (jac.T * jac)
        rest -= mass.mass * (jac.T * acc)
        if isinstance(mass, Body):
            w, jac_w = proj.frame(mass.frame)
            inertia = sp.Matrix(mass.inertia)
            alpha = w.applyfunc(state.dt_rest)
            mass_matrix += jac_w.T * inertia * jac_w
            rest -= jac_w.T * (inertia * alpha + w.cross(inertia * w))
    return mass_matrix, rest


def kane(model: Model) -> EquationsOfMotion:
    """Equations of motion by Kane's method."""
    state = State.of(model)
    proj = Projector(model, state)
    mass_matrix, rest = inertia_terms(model, state, proj)
    return assemble("kane", model, state, mass_matrix, proj.active_forces() + rest)


def assemble(method: str, model: Model, state: State, mass_matrix: sp.Matrix,
             forcing: sp.Matrix) -> EquationsOfMotion:
    """The equations ``M a = f`` (one row per coordinate) with the model's constraints
    applied: projected (Kane, Newton-Euler) or with multipliers (Lagrange); thawed to
    functions of t."""
    multipliers = ()
    if model.constraints:
        A, b = velocity_form(model, state)
        rest = acceleration_rest(state, A, b)          # A a + rest = 0
        if method == "lagrange":
            multipliers = tuple(sp.Symbol(f"lambda_{i + 1}") for i in range(A.rows))
            mass_matrix = sp.Matrix.vstack(sp.Matrix.hstack(mass_matrix, -A.T),
                                           sp.Matrix.hstack(A, sp.zeros(A.rows)))
            forcing = sp.Matrix.vstack(forcing, -rest)
        else:
            mass_matrix, forcing = project(mass_matrix, forcing, A, rest)
    return EquationsOfMotion(method, state.coordinates,
                             sp.ImmutableMatrix(mass_matrix.applyfunc(state.thaw)),
                             sp.ImmutableMatrix(forcing.applyfunc(state.thaw)), multipliers)
