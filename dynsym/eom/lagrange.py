"""Lagrange's equations: ``d/dt(dL/dq'_r) - dL/dq_r = Q_r`` with ``L = T - V``.

``T`` and ``V`` come from :mod:`dynsym.kinetics` (gravity, springs, torsion springs and
``potential`` statements are in ``V``); ``Q_r`` are the generalized forces of the
non-conservative loads (applied forces and couples, dampers, drag).
"""

from __future__ import annotations

from ..errors import Diagnostic, ModelError
from ..kinetics.loads import potential_energy
from ..kinetics.momentum import kinetic_energy
from ..model.model import Model
from .equations import EquationsOfMotion
from .generalized import Projector
from .kane import assemble
from .state import State


def lagrange(model: Model, fast: bool | None = None) -> EquationsOfMotion:
    """Equations of motion by Lagrange's equations."""
    state = State.of(model, fast)
    if state.has_speeds:
        raise ModelError(Diagnostic(
            "Lagrange's equations need the coordinates' rates as the speeds",
            hint="drop the frames' 'speeds', or use eom kane or eom newton"))
    lagrangian = state.convert(kinetic_energy(model) - potential_energy(model))
    applied = Projector(model, state).active_forces(conservative=False)
    n = len(state.u)
    mass_matrix, forcing = state.zeros(n, n), state.zeros(n)
    for r, (q, u) in enumerate(zip(state.qs, state.us)):
        momentum = lagrangian.diff(u)
        for s, speed in enumerate(state.us):       # d/dt p = sum(dp/du_s a_s) + rest
            mass_matrix[r, s] = momentum.diff(speed)
        forcing[r] = applied[r] + lagrangian.diff(q) - state.dt_rest(momentum)
    return assemble("lagrange", model, state, mass_matrix, forcing)
