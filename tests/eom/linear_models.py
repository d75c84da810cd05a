"""Small constrained models shared by the tests of the linearization (dynsym.eom.operating, .system, .reduction) and of dynsym.linear."""

from __future__ import annotations

from pathlib import Path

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
