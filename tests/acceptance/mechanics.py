"""sympy.physics.mechanics as the independent reference of the trial problems: Kane's
equations of a model built with sympy, compared with dynsym's at random states whose
coordinates, rates and signed constants take both signs."""

from __future__ import annotations

import functools
import random
from pathlib import Path

import numpy as np
import sympy as sp
from sympy.physics.mechanics import (KanesMethod, Particle, Point, ReferenceFrame,
                                     dynamicsymbols)

import dynsym
from dynsym.model.symbols import derivative, t


@functools.cache
def derived(path: Path):
    """A problem file's model and its results, derived once per test session."""
    model = dynsym.load(path)
    return model, dynsym.derive(model)


def kane(coordinates, bodies, loads, frame, dependent=(), constraints=()):
    """sympy's Kane equations with u = q' (the dependent rates last), as accelerations of
    the coordinates in their order: a function of a state ``{q: value, q': value}``."""
    rates = [q.diff(t) for q in coordinates]
    u = dynamicsymbols(f"u0:{len(coordinates)}")
    to_u = dict(zip(rates, u))
    independent = [u[i] for i, q in enumerate(coordinates) if q not in dependent]
    dependent_u = [u[coordinates.index(q)] for q in dependent]
    method = KanesMethod(frame, q_ind=list(coordinates), u_ind=independent,
                       u_dependent=dependent_u,
                       kd_eqs=[r - v for r, v in zip(rates, u)],
                       velocity_constraints=[c.subs(to_u) for c in constraints] or None)
    method.kanes_equations(bodies, loads)
    order = [coordinates.index(q) for q in [*(q for q in coordinates if q not in dependent),
                                             *dependent]]
    mass, forcing = method.mass_matrix, method.forcing

    def accelerations(state: dict, constants: dict) -> np.ndarray:
        values = {**{u[i]: state[rates[i]] for i in range(len(u))},
                  **{q: state[q] for q in coordinates}, **constants}
        solved = np.linalg.solve(np.array(mass.xreplace(values), dtype=float),
                                 np.array(forcing.xreplace(values), dtype=float)).ravel()
        result = np.empty(len(u))
        result[order] = solved
        return result
    return accelerations


def fixed_origin(frame) -> Point:
    """The point ``O`` at rest in ``frame``."""
    origin = Point("O")
    origin.set_vel(frame, 0)
    return origin


def located(origin: Point, name: str, position, frame) -> Point:
    """The point at ``position`` from ``origin`` (at rest in ``frame``), its velocity in
    ``frame`` the position's derivative there."""
    point = origin.locatenew(name, position)
    point.set_vel(frame, position.dt(frame))
    return point


def driven_pendulum(axis: str):
    """sympy's Kane equations of a bob ``m`` on a rod ``l`` (angle ``theta`` about N.z from
    the downward N.y) whose support moves as ``a cos(w t)`` along ``N.<axis>``, under the
    weight ``-m g N.y``."""
    theta = dynamicsymbols("theta")
    m, l, g, a, w = sp.symbols("m l g a w")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [theta, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", a * sp.cos(w * t) * getattr(N, axis) - l * A.y)
    P.set_vel(N, P.pos_from(O).dt(N))
    return kane([theta], [Particle("bob", P, m)], [(P, -m * g * N.y)], N)


def ours(eom, state: dict, constants: dict) -> np.ndarray:
    """dynsym's accelerations (the first unknowns of M x = f) at the state."""
    values = {**state, **constants}
    rates = [derivative(q, 1) for q in eom.coordinates]
    frozen = {r: sp.Dummy() for r in rates}

    def number(e):
        return e.subs(frozen).xreplace({**{frozen[r]: values[r] for r in rates}, **values})
    mass = np.array(eom.mass_matrix.applyfunc(number), dtype=float)
    forcing = np.array(eom.forcing.applyfunc(number), dtype=float).ravel()
    return np.linalg.solve(mass, forcing)[:len(eom.coordinates)]


def agree(path: Path, reference, signed_constants=()):
    """The equations of the problem file at ``path`` and the reference give the same
    accelerations at 4 random states (coordinates and rates of both signs; signed
    constants of both signs)."""
    model, results = derived(path)
    eom = results.eom
    rng = random.Random(7)
    for _ in range(4):
        constants = {c.symbol: rng.uniform(0.3, 2.0) * (rng.choice((-1, 1)) if c.name in
                                                        signed_constants else 1)
                     for c in model.constants if c.value is None}
        constants.update({c.symbol: c.value for c in model.constants if c.value is not None})
        constants[t] = rng.uniform(-2, 2)
        state = {}
        for q in eom.coordinates:
            state[q] = rng.uniform(-2, 2)
            state[derivative(q, 1)] = rng.uniform(-2, 2)
        named = {sp.Symbol(s.name): v for s, v in constants.items() if s != t}
        named[t] = constants[t]
        expected = reference(state, named)
        assert np.allclose(ours(eom, state, constants), expected, rtol=1e-9, atol=1e-9)
