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

#: A four-bar linkage in the vertical plane: the crank O-A (angle q1), the coupler A-B
#: (q2) and the rocker D-B (q3), all from N.x; the loop closes where the coupler's and the
#: rocker's ends meet. With the crank given, B is either intersection of two circles: two
#: assembly modes (the coupler above or below the line A-D).
FOUR_BAR = """constants a = 1, b = 2, c = 2, d = 2, m = 1, g = 9.81
coordinates q1, q2, q3
frame N
frame F1 = rotate(N, z, q1)
frame F2 = rotate(N, z, q2)
frame F3 = rotate(N, z, q3)
point O
point D = O + d*N.x
point A = O + a*F1.x
point B = A + b*F2.x
point E = D + c*F3.x
particle A, mass m
particle B, mass m
gravity -g*N.y
constraint dot(pos(E, B), N.x) = 0, dot(pos(E, B), N.y) = 0
instant S: q1 = pi/2, q1' = 0
"""


def four_bar_modes() -> list:
    """``(q2, q3)`` of the four-bar's two assembly modes at q1 = pi/2, from the circles
    about A = (0, 1) and D = (2, 0) of radius 2: B = (1, 1/2) +- sqrt(11)/2 (1, 2)/sqrt(5)."""
    a, d = np.array([0.0, 1.0]), np.array([2.0, 0.0])
    modes = []
    for sign in (1, -1):
        b = (a + d) / 2 + sign * np.sqrt(11) / 2 * np.array([1.0, 2.0]) / np.sqrt(5)
        modes.append((float(np.arctan2(*(b - a)[::-1])), float(np.arctan2(*(b - d)[::-1]))))
    return sorted(modes)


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
