"""Lagrange's equations: ``d/dt(dL/dq'_r) - dL/dq_r = Q_r`` with ``L = T - V``.

``T`` and ``V`` come from :mod:`dynsym.kinetics` (gravity, springs, torsion springs and
``potential`` statements are in ``V``); ``Q_r`` are the generalized forces of the
non-conservative loads (applied forces and couples, dampers, drag).

``L`` is quadratic in the rates, ``L = u^T M u / 2 + b . u + L0``; where the equations are
built in symengine, its pieces ``M = d2L/du2``, ``b`` and ``L0`` are put in textbook form
(:func:`~dynsym.expr.collection.collected`) before they are differentiated, so that the
forcing is built from a 3-D chain's short mass-matrix entries rather than from ``L`` as
the velocities give it, whose derivatives expand past the simplification's budget.
"""

from __future__ import annotations

from ..errors import Diagnostic, ModelError
from ..expr.collection import collected_entries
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
    lagrangian = _compact(state, state.convert(kinetic_energy(model) - potential_energy(model)))
    applied = Projector(model, state).active_forces(conservative=False)
    n = len(state.u)
    mass_matrix, forcing = state.zeros(n, n), state.zeros(n)
    for r, (q, u) in enumerate(zip(state.qs, state.us)):
        momentum = lagrangian.diff(u)
        for s, speed in enumerate(state.us):       # d/dt p = sum(dp/du_s a_s) + rest
            mass_matrix[r, s] = momentum.diff(speed)
        forcing[r] = applied[r] + lagrangian.diff(q) - state.dt_rest(momentum)
    return assemble("lagrange", model, state, mass_matrix, forcing)


def _compact(state: State, lagrangian):
    """``lagrangian`` (in the state's algebra) as ``u^T M u / 2 + b . u + L0`` with each
    piece collected, where the algebra is symengine and ``L`` is quadratic in the speeds
    ``u``; else as it is."""
    us = state.us
    if not state.fast or not us:
        return lagrangian
    momenta = [lagrangian.diff(u) for u in us]
    n = len(us)
    pairs = [(r, s) for r in range(n) for s in range(r, n)]
    mass = [momenta[r].diff(us[s]) for r, s in pairs]
    if any(e.has(u) for e in mass for u in us):
        return lagrangian                          # not quadratic in the speeds
    rest = {u: 0 for u in us}
    pieces = mass + [p.subs(rest) for p in momenta] + [lagrangian.subs(rest)]
    found, _ = collected_entries(pieces, frozenset(state.qs + state.us + state.accs))
    mass, momentum, free = found[:len(pairs)], found[len(pairs):-1], found[-1]
    zero = state.algebra.sympify(0)
    quadratic = sum(((e / 2 if r == s else e) * us[r] * us[s] for (r, s), e in zip(pairs, mass)),
                    zero)
    return quadratic + sum((b * u for b, u in zip(momentum, us)), zero) + free
