"""Kane's method with generalized speeds ``u = q'``.

``F_r + F_r* = 0`` with the generalized inertia forces
``F_r* = sum(-m a . v_r) + sum(-(I alpha + w x I w) . w_r)``; accelerations are obtained by
differentiating the frozen velocity components with the chain rule, part by part in the
frame each part is written in, with the transport theorem's ``w_F x v`` (1.52); each body's
``alpha`` has the components ``d/dt`` of ``w``'s in its own basis, since ``w'`` is the same
in both frames (1.57).
"""

from __future__ import annotations

import re

import sympy as sp

from ..model.kinetics import Body, Particle
from ..model.model import Model
from .equations import Deferred, EquationsOfMotion
from .generalized import Projector
from .constraints import acceleration_rest, project, velocity_form
from .state import State


def inertia_terms(model: Model, state: State, proj: Projector):
    """``(M, f*)``: the generalized inertia forces are ``F_r* = -M a + f*``.

    ``M = sum(m v_r . v_s) + sum(J_w^T I J_w)`` from the partial velocities ``v_r`` (of
    the mass centres, formed part by part where that is smaller:
    :meth:`~dynsym.eom.generalized.Projector.inertia`) and the partial angular velocities
    ``J_w`` (in each body's frame); ``f*`` from the acceleration terms that the
    accelerations do not multiply.
    """
    mass_matrix, rest = proj.inertia(
        [(mass.point if isinstance(mass, Particle) else mass.center, state.convert(mass.mass))
         for mass in model.masses])
    rest = -rest
    for mass in model.masses:
        if isinstance(mass, Body):
            w, jac_w = proj.frame(mass.frame)
            inertia = state.algebra.Matrix([[state.convert(e) for e in row]
                                            for row in mass.inertia.tolist()])
            alpha = w.applyfunc(state.dt_rest)
            mass_matrix += jac_w.T * inertia * jac_w
            rest -= jac_w.T * (inertia * alpha + w.cross(inertia * w))
    return mass_matrix, rest


#: How a multiplier is named: ``lambda_k``, k from 1.
MULTIPLIER_NAME = re.compile(r"lambda_([1-9][0-9]*)")


def multiplier_symbol(k: int) -> sp.Symbol:
    """``lambda_k``: the multiplier of the ``k``-th constraint row (from 1) in Lagrange's
    equations of a constrained model, the name the equations print and an answer or a
    simulation's event may use.

    Examples
    --------
    >>> multiplier_symbol(2)
    lambda_2
    """
    return sp.Symbol(f"lambda_{k}")


def kane(model: Model, fast: bool | None = None) -> EquationsOfMotion:
    """Equations of motion by Kane's method."""
    state = State.of(model, fast)
    proj = Projector(model, state)
    mass_matrix, rest = inertia_terms(model, state, proj)
    return assemble("kane", model, state, mass_matrix, proj.active_forces() + rest)


def assemble(method: str, model: Model, state: State, mass_matrix, forcing
             ) -> EquationsOfMotion:
    """The equations ``M a = f`` (one row per coordinate) with the model's constraints
    applied: projected (Kane, Newton-Euler) or with multipliers (Lagrange); converted back
    to the model's sympy, with functions of t."""
    multipliers = row_speeds = ()
    if model.constraints:
        A, b = velocity_form(model, state)
        rest = acceleration_rest(state, A, b)          # A a + rest = 0
        if method == "lagrange":
            multipliers = tuple(multiplier_symbol(i + 1) for i in range(A.rows))
            algebra = state.algebra
            mass_matrix = algebra.vstack(algebra.hstack(mass_matrix, -A.T),
                                         algebra.hstack(A, algebra.zeros(A.rows, A.rows)))
            forcing = algebra.vstack(forcing, -rest)
        else:
            mass_matrix, forcing, independent = project(state, mass_matrix, forcing, A, rest)
            row_speeds = tuple(state.speeds[i] for i in independent)
    kinematics = tuple(model.kinematic_equations.items()) if state.has_speeds else ()
    varying = frozenset(state.qs + state.us + state.accs) if state.fast else frozenset()
    return EquationsOfMotion(method, state.coordinates,
                             Deferred(mass_matrix, state.back_matrix, varying,
                                      state.back_matrix_with),
                             Deferred(forcing, state.back_matrix, varying,
                                      state.back_matrix_with), multipliers,
                             state.speeds if state.has_speeds else (), kinematics,
                             row_speeds)
