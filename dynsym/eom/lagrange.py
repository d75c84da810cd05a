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
from .kane import assemble
from .state import State


def lagrange(model: Model) -> EquationsOfMotion:
    """Equations of motion by Lagrange's equations."""
    state = State.of(model)
    lagrangian = state.freeze(kinetic_energy(model) - potential_energy(model))
    applied = Projector(model, state).active_forces(conservative=False)
    n = len(state.u)
    mass_matrix, forcing = sp.zeros(n, n), sp.zeros(n, 1)
    for r, (q, u, force) in enumerate(zip(state.q, state.u, applied)):
        momentum = sp.diff(lagrangian, u)
        for s, speed in enumerate(state.u):       # d/dt p = sum(dp/du_s a_s) + rest
            mass_matrix[r, s] = sp.diff(momentum, speed)
        forcing[r] = force + sp.diff(lagrangian, q) - state.dt_rest(momentum)
    return assemble("lagrange", model, state, mass_matrix, forcing)
