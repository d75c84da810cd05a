"""A second round of problems written as a user would (``tests/acceptance/trial2/``),
none from the catalogue nor the first round, each checked against an independent value:
sympy.physics.mechanics' Kane equations of the same model at random signed states, closed
forms and eigenvalues worked by hand.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import Particle, Point, ReferenceFrame, dynamicsymbols

import dynsym
from dynsym.model.symbols import t

from .mechanics import agree, kane

TRIAL = Path(__file__).with_name("trial2")


@functools.cache
def _derived(name: str):
    model = dynsym.load(TRIAL / f"{name}.dyn")
    return model, dynsym.derive(model)


def _agree(name: str, reference, signed_constants=()):
    model, results = _derived(name)
    agree(model, results.eom, reference, signed_constants)


def test_swinging_atwood_machine_agrees_with_sympy_mechanics():
    r, theta = dynamicsymbols("r theta")
    M, m, g, L, d = sp.symbols("M m g L d")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [theta, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    P, Q = O.locatenew("P", -r * A.y), O.locatenew("Q", d * N.x - (L - r) * N.y)
    P.set_vel(N, P.pos_from(O).dt(N)), Q.set_vel(N, Q.pos_from(O).dt(N))
    loads = [(P, -m * g * N.y), (Q, -M * g * N.y)]
    _agree("swinging_atwood", kane([r, theta], [Particle("p", P, m), Particle("q", Q, M)],
                                   loads, N))


def test_foucault_pendulum_agrees_with_sympy_mechanics():
    a, b = dynamicsymbols("a b")
    Omega, lat, Re, l, m, g = sp.symbols("Omega lat Re l m g")
    N = ReferenceFrame("N")
    E = N.orientnew("E", "Axis", [Omega * t, N.z])
    L = E.orientnew("L", "Axis", [sp.pi / 2 - lat, E.y])
    A = L.orientnew("A", "Axis", [a, L.x])
    B = A.orientnew("B", "Axis", [b, A.y])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", Re * L.z + l * L.z - l * B.z)
    P.set_vel(N, P.pos_from(O).dt(N))
    _agree("foucault", kane([a, b], [Particle("p", P, m)], [(P, -m * g * L.z)], N),
           signed_constants={"Omega", "lat"})
