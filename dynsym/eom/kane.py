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
from .constraints import acceleration_rows, project, velocity_form
from .state import State


def generalized_inertia_forces(model: Model, state: State, proj: Projector) -> sp.Matrix:
    total = sp.zeros(len(state.u), 1)
    for mass in model.masses:
        point = mass.point if isinstance(mass, Particle) else mass.center
        basis, v, jac = proj.point(point)
        acc = v.applyfunc(state.dt)
        if basis != model.newtonian.name:          # components in a turning basis
            w, _ = proj.frame(basis)
            acc += w.cross(v)
        total += jac.T * (-mass.mass * acc)
        if isinstance(mass, Body):
            w, jac_w = proj.frame(mass.frame)
            inertia = sp.Matrix(mass.inertia)
            alpha = w.applyfunc(state.dt)
            total += jac_w.T * (-(inertia * alpha + w.cross(inertia * w)))
    return total


def kane(model: Model) -> EquationsOfMotion:
    """Equations of motion by Kane's method."""
    state = State.of(model)
    proj = Projector(model, state)
    residual = proj.active_forces() + generalized_inertia_forces(model, state, proj)
    return from_residual("kane", model, state, -residual)


def from_residual(method: str, model: Model, state: State, residual: sp.Matrix
                  ) -> EquationsOfMotion:
    """``M`` and ``f`` from ``residual = M a - f`` (one row per coordinate), with the
    model's constraints applied: projected (Kane, Newton-Euler) or with multipliers
    (Lagrange); thawed to functions of t."""
    residual = sp.Matrix(residual)
    unknowns = list(state.a)
    multipliers = ()
    if model.constraints:
        A, b = velocity_form(model, state)
        accel = acceleration_rows(state, A, b)
        if method == "lagrange":
            multipliers = tuple(sp.Symbol(f"lambda_{i + 1}") for i in range(A.rows))
            residual = sp.Matrix.vstack(residual - A.T * sp.Matrix(multipliers), accel)
            unknowns += list(multipliers)
        else:
            residual = project(residual, A, accel)
    mass = residual.jacobian(unknowns)
    forcing = -residual.xreplace({x: 0 for x in unknowns})
    return EquationsOfMotion(method, state.coordinates,
                             sp.ImmutableMatrix(mass.applyfunc(state.thaw)),
                             sp.ImmutableMatrix(forcing.applyfunc(state.thaw)), multipliers)
