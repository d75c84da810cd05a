"""A private compile cache for the numeric tests, and the models they share."""

import pytest

import dynsym

from ..models import pendulum

PENDULUM = pendulum("m = 1, g = 9.81, l = 1", "initial theta = 0, theta' = 0\n")

DOUBLE = """\
constants m1, m2, l1, l2, g = 9.81
coordinates q1, q2
frame N
frame A = rotate(N, z, q1)
frame B = rotate(N, z, q2)
point O
point P = O + l1*A.x
point Q = P + l2*B.x
particle P, mass m1
particle Q, mass m2
gravity -g*N.y
initial q1 = 0.5, q2 = 1.0, q1' = 0, q2' = -0.5
"""

# a forced, damped oscillator on a platform turning at a prescribed rate
FORCED = """\
constants m, k, c, a
coordinates y
functions omega
frame N
frame B = rotate(N, z, a*t)
point O
point P = O + y*B.y
particle P, mass m
spring P, O: k
damper P, O: c
force P: m*omega*B.y
initial y = 0.1, y' = 0
"""

# a free rigid body (Euler angles, body-axis speeds)
TOP = """\
constants A = 1, C = 2, m = 1
coordinates a, b, c
frame N
frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3
point O
body top: frame B, center O, mass m, inertia A, 1.5*A, C
"""

# the pendulum as a particle in the plane held on a circle
CIRCLE = """\
constants m = 1, g = 9.81, l = 1
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
constraint x^2 + y^2 = l^2
initial x = 1, y = 0, x' = 0, y' = 0
"""


@pytest.fixture(autouse=True, scope="session")
def private_cache(tmp_path_factory):
    patch = pytest.MonkeyPatch()
    patch.setenv("DYNSYM_CACHE", str(tmp_path_factory.mktemp("dynsym-cache")))
    yield
    patch.undo()


@pytest.fixture(scope="session")
def models():
    return {name: dynsym.parse(text) for name, text in
            (("pendulum", PENDULUM), ("double", DOUBLE), ("forced", FORCED), ("top", TOP),
             ("circle", CIRCLE))}
