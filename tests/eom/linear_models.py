"""Small constrained models shared by the tests of the linearization (dynsym.eom.operating, .system, .reduction) and of dynsym.linear."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import dynsym

PROBLEMS = Path(__file__).resolve().parents[2] / "problems"

#: A particle in the vertical plane, in Cartesian coordinates.
PLANAR = """
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
"""

#: A pendulum in Cartesian coordinates: x^2 + y^2 = l^2 (a holonomic constraint whose
#: force, the tension m g at the bottom, stiffens the linearization: w^2 = g/l).
CARTESIAN_PENDULUM = "constants m = 2, g = 9.81, l = 0.7" + PLANAR + """
constraint x^2 + y^2 = l^2
instant bottom: x = 0, y = -l
instant swinging: x = 0.3
"""

#: A block on a frictionless rail whose height follows y = h sin(k x): the height is
#: the dependent coordinate, solved by Newton's method at the instant.
RAIL = "constants m = 1, g = 9.81, h = 0.2, k = 3" + PLANAR + """
constraint y = h*sin(k*x)
instant valley: x = -pi/6, x' = 0
"""


def parse(text: str):
    return dynsym.parse(text)


def problem(name: str):
    return dynsym.load(PROBLEMS / name)


def constant(model, name: str):
    return next(c.symbol for c in model.constants if c.name == name)


def cart_pole(values: str = "M = 1, m = 0.1, l = 0.5, g = 9.81") -> str:
    """A cart (mass M) on a rail along N.x pushed by the input F; a pole (a uniform rod of
    mass m and length 2 l, inertia m l^2/3 about its centre) hinged on the cart, theta
    from the upward vertical (positive tips the pole towards -N.x)."""
    return f"""constants {values}
inputs F
coordinates x, theta
frame N
frame P = rotate(N, z, theta)
point O
point C = O + x*N.x
point G = C + l*P.y
particle C, mass M
body pole: frame P, center G, mass m, inertia rod(2*l, y)
gravity -g*N.y
force C: F*N.x
instant upright: x = 0, theta = 0
"""


def hand_cart_pole(M, m, l, g):
    """(A, B) of the cart-pole from its Lagrangian linearized by hand: with the pole's
    inertia I = m l^2/3 about its centre,
    (M + m) x'' - m l theta'' = F and (I + m l^2) theta'' - m l x'' - m g l theta = 0."""
    I = m * l**2 / 3
    mass = np.array([[M + m, -m * l], [-m * l, I + m * l**2]])
    stiffness = np.array([[0.0, 0.0], [0.0, -m * g * l]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-np.linalg.solve(mass, stiffness), np.zeros((2, 2))]])
    B = np.vstack([np.zeros((2, 1)), np.linalg.solve(mass, [[1.0], [0.0]])])
    return A, B
