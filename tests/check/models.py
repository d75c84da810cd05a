"""Small problems the checking tests share (derived once per session)."""

from __future__ import annotations

import functools

import dynsym
from dynsym.check.reference import reference

#: A pendulum hanging from a point of a turntable (rates, a via decomposition, an EOM).
PENDULUM = """\
constants m > 0, g > 0, l > 0, a, w
coordinates theta
frame N
frame A = rotate(N, z, w*t)
frame B = rotate(A, x, theta)
point O
point Q = O + a*A.y
point P = Q - l*B.z
particle P, mass m
gravity -g*N.z
eom kane
find v_P = vel(P, N) in A
find acc(P, N) via A from Q in A
find x = dot(P - O, A.y)
find omega = angvel(B, N) in B
find K = kinetic_energy()
"""


@functools.cache
def pendulum():
    """The pendulum's reference."""
    return reference(dynsym.parse(PENDULUM, "pendulum.dyn"))


#: A damped oscillator: its free response is piecewise in the damping regimes; a result
#: written with cases(...) has a region of measure zero.
OSCILLATOR = """\
constants m > 0, k > 0, c > 0, a, y0, v0
coordinates y
frame N
point O
point P = O + y*N.x
particle P, mass m
spring P, O: k
damper P, O: c
initial y = y0, y' = v0
find Y = free_response(y)
find h = cases(a*t if a < 0, k*t^2 if a == 0, a^2 otherwise)
"""


@functools.cache
def oscillator():
    """The damped oscillator's reference."""
    return reference(dynsym.parse(OSCILLATOR, "oscillator.dyn"))


#: A pendulum on a cart held by a spring: two coupled equations of motion of several terms.
CART = """\
constants M > 0, m > 0, l > 0, g > 0, k > 0
coordinates x, theta
frame N
frame A = rotate(N, z, theta)
point O
point C = O + x*N.x
point P = C - l*A.y
particle C, mass M
particle P, mass m
spring C, O: k
gravity -g*N.y
eom lagrange
"""


@functools.cache
def cart():
    """The cart pendulum's reference."""
    return reference(dynsym.parse(CART, "cart.dyn"))
