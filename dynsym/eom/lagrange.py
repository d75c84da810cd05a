"""Lagrange's equations: ``d/dt(dL/dq'_r) - dL/dq_r = Q_r`` with ``L = T - V``.

``T`` and ``V`` come from :mod:`dynsym.kinetics` (gravity, springs, torsion springs and
``potential`` statements are in ``V``); ``Q_r`` are the generalized forces of the
non-conservative loads (applied forces and couples, dampers, drag).
"""

from __future__ import annotations

import sympy as sp

from ..kinetics.loads import potential_energy
from ..kinetics.momentum import kinetic_energy
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import from_residual
from .state import State


def lagrange(model: Model) -> EquationsOfMotion:
    """Equations of motion by Lagrange's equations."""
    state = State.of(model)
    lagrangian = state.freeze(kinetic_energy(model) - potential_energy(model))
    applied = Projector(model, state).active_forces(conservative=False)
    rows = []
    for q, u, force in zip(state.q, state.u, applied):
        momentum = sp.diff(lagrangian, u)
        rows.append(state.dt(momentum) - sp.diff(lagrangian, q) - force)
    return from_residual("lagrange", model, state, sp.Matrix(rows))
