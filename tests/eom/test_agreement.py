"""Agreement of the equations of motion: Kane, Lagrange and Newton-Euler against each other
and against :mod:`sympy.physics.mechanics` as an independent reference.

Every model below is written twice: as DSL text (parsed with :func:`dynsym.parse`) and again
by hand with sympy's ``ReferenceFrame``/``Point``/``Particle``/``RigidBody`` and
``KanesMethod`` or ``LagrangesMethod`` -- from the description of the system, never from a
dynsym object. The row forms differ between methods (projections, multipliers, scaling),
so what is compared is the *accelerations*: ``M x = f`` is solved numerically at a few
random states (coordinates, rates, prescribed functions and their derivatives, constants
and ``t``) and the entries for ``q1'', ..., qn''`` are compared, coordinate by coordinate
(by name).

Values are substituted by *name*: a coordinate ``q(t)`` is ``q``, its rates ``q'`` and
``q''``; a prescribed function ``s(t)`` likewise; constants and ``t`` by their names. This
avoids any symbol-identity issue between dynsym's real functions and sympy's
``dynamicsymbols`` (the time is the same symbol). Kane speeds of the references are named
``u_q`` and take the value of ``q'`` (every reference uses ``u = q'``).

Constrained models are evaluated at states that satisfy the constraints (configuration
and velocity level), so that all formulations describe the same motion.
"""

from __future__ import annotations

import functools
import random
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pytest
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.physics.mechanics import (KanesMethod, LagrangesMethod, Lagrangian, Particle,
                                     Point, ReferenceFrame, RigidBody, dynamicsymbols,
                                     inertia)

import dynsym
from dynsym.eom import derive_eom

from ..models import CARTESIAN_PENDULUM, DOUBLE_PENDULUM, SYMMETRIC_TOP, pendulum

METHODS = ("kane", "lagrange", "newton")
REL_TOL = 1e-8
STATES = 3
T = dynamicsymbols._t          # sympy's time, which is dynsym's


# ---- numbers by name -----------------------------------------------------------------------
def _name(atom) -> str:
    """``q``, ``q'``, ``q''`` for ``q(t)`` and its derivatives; a symbol's name."""
    if isinstance(atom, sp.Derivative):
        order = sum(count for _, count in atom.variable_count)
        return atom.expr.func.__name__ + "'" * order
    if isinstance(atom, AppliedUndef):
        return atom.func.__name__
    return atom.name


def numeric(matrix, values: dict) -> np.ndarray:
    """A sympy matrix at a state given by name -> value (derivatives matched before the
    functions they contain, since ``xreplace`` replaces whole subtrees first)."""
    matrix = sp.Matrix(matrix)
    atoms = set()
    for entry in matrix:
        atoms |= entry.atoms(sp.Derivative, AppliedUndef, sp.Symbol)
    table = {atom: sp.Float(values[_name(atom)], 30) for atom in atoms}
    frozen = matrix.xreplace(table).evalf(30)
    return np.array(frozen.tolist(), dtype=float)


def dynsym_accelerations(eom, values: dict) -> dict:
    """``q''`` by name from an :class:`EquationsOfMotion` at a state (name -> value)."""
    mass, forcing = numeric(eom.mass_matrix, values), numeric(eom.forcing, values)
    x = np.linalg.solve(mass, forcing).ravel()
    return {str(q.func): x[i] for i, q in enumerate(eom.coordinates)}


@dataclass
class Reference:
    """``mass * x = forcing`` from sympy; ``x[start + i]`` is ``names[i]''``."""

    names: list
    mass: sp.Matrix
    forcing: sp.Matrix
    start: int = 0
    aliases: dict = field(default_factory=dict)      # extra name -> name it takes
    checks: list = field(default_factory=list)       # expressions that must vanish

    def accelerations(self, values: dict) -> dict:
        values = dict(values)
        values.update({alias: values[name] for alias, name in self.aliases.items()})
        for residual in self.checks:                 # the state satisfies the constraints
            assert abs(numeric(sp.Matrix([residual]), values)[0, 0]) < 1e-12
        x = np.linalg.solve(numeric(self.mass, values), numeric(self.forcing, values)).ravel()
        return {name: x[self.start + i] for i, name in enumerate(self.names)}


def _qname(q) -> str:
    return q.func.__name__


def kane_reference(frame, q, bodies, loads, dependent=(), velocity_constraints=()):
    """Kane's equations with ``u_q = q'``; ``dependent`` names the coordinates whose
    speeds are dependent (with ``velocity_constraints`` in terms of ``q'``)."""
    u = [dynamicsymbols("u_" + _qname(qi)) for qi in q]
    kd = [ui - qi.diff(T) for qi, ui in zip(q, u)]
    rates = {qi.diff(T): ui for qi, ui in zip(q, u)}
    independent = [ui for qi, ui in zip(q, u) if _qname(qi) not in dependent]
    dep = [ui for qi, ui in zip(q, u) if _qname(qi) in dependent]
    options = {}
    if dep:
        options = dict(u_dependent=dep,
                       velocity_constraints=[sp.sympify(c).xreplace(rates)
                                             for c in velocity_constraints])
    km = KanesMethod(frame, q_ind=list(q), u_ind=independent, kd_eqs=kd, **options)
    km.kanes_equations(bodies, loads)
    names = [_qname(qi) for qi in q if _qname(qi) not in dependent] + list(dependent)
    return Reference(names, km.mass_matrix, km.forcing,
                     aliases={"u_" + _qname(qi): _qname(qi) + "'" for qi in q},
                     checks=list(velocity_constraints))


def lagrange_reference(lagrangian, q, frame=None, loads=None, configuration=()):
    """Lagrange's equations of ``lagrangian`` (with multipliers for ``configuration``)."""
    lm = LagrangesMethod(lagrangian, list(q), forcelist=loads, frame=frame,
                         hol_coneqs=list(configuration) or None)
    lm.form_lagranges_equations()
    names = [_qname(qi) for qi in q]
    if configuration:
        rates = [sp.diff(c, T) for c in configuration]
        return Reference(names, lm.mass_matrix_full, lm.forcing_full, start=len(q),
                         checks=list(configuration) + rates)
    return Reference(names, lm.mass_matrix, lm.forcing)


def _symbols(text):
    return sp.symbols(text, real=True)


def _velocity(point, origin, frame):
    point.set_vel(frame, point.pos_from(origin).dt(frame))
    return point


# ---- the models ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Case:
    id: str
    dsl: str
    reference: Callable[[], Reference]
    ranges: dict = field(default_factory=dict)       # name -> (low, high); default (0.5, 1.5)
    complete: Callable | None = None                 # fills constraint-consistent values


SIMPLE_PENDULUM = pendulum()


def simple_pendulum_ref():
    m, g, l = _symbols("m g l")
    theta = dynamicsymbols("theta")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", l * A.x), O, N)
    bob = Particle("bob", P, m)
    bob.potential_energy = m * g * P.pos_from(O).dot(N.y)
    return lagrange_reference(Lagrangian(N, bob), [theta])




def double_pendulum_ref():
    m1, m2, l1, l2, g = _symbols("m1 m2 l1 l2 g")
    q1, q2 = dynamicsymbols("q1 q2")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q1, N.z))
    B = A.orientnew("B", "Axis", (q2, A.z))
    O = Point("O")
    O.set_vel(N, 0)
    P1 = _velocity(O.locatenew("P1", l1 * A.x), O, N)
    P2 = _velocity(P1.locatenew("P2", l2 * B.x), O, N)
    bodies = [Particle("p1", P1, m1), Particle("p2", P2, m2)]
    loads = [(P1, -m1 * g * N.y), (P2, -m2 * g * N.y)]
    return kane_reference(N, [q1, q2], bodies, loads)


COMPOUND_PENDULUM = """
constants m, g, l, K, theta0, c
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point G = O + l/2*A.x
body rod: frame A, center G, mass m, inertia rod(l)
gravity -g*N.y
torsion_spring A, N: K, theta, theta0
torque A: -c*theta'*A.z
"""


def compound_pendulum_ref():
    m, g, l, K, theta0, c = _symbols("m g l K theta0 c")
    theta = dynamicsymbols("theta")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = Point("O")
    O.set_vel(N, 0)
    G = _velocity(O.locatenew("G", l / 2 * A.x), O, N)
    rod = RigidBody("rod", G, A, m, (inertia(A, 0, m * l**2 / 12, m * l**2 / 12), G))
    rod.potential_energy = m * g * G.pos_from(O).dot(N.y) + K * (theta - theta0)**2 / 2
    loads = [(A, -c * theta.diff(T) * A.z)]
    return lagrange_reference(Lagrangian(N, rod), [theta], frame=N, loads=loads)


SPRING_MASS_DAMPER = """
constants m, k, c, L0, g
coordinates x
functions F
frame N
point O
point P = O + x*N.x
particle P, mass m
spring P, O: k, L0
damper P, O: c
force P: F*N.x
gravity g*N.x
"""


def spring_mass_damper_ref():
    m, k, c, L0, g = _symbols("m k c L0 g")
    x, F = dynamicsymbols("x F")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", x * N.x), O, N)
    # x > 0 at every state: the spring's length is x
    loads = [(P, (-k * (x - L0) - c * x.diff(T) + F + m * g) * N.x)]
    return kane_reference(N, [x], [Particle("p", P, m)], loads)


MOVING_SUPPORT = """
constants m, g, l, a, Omega
coordinates theta
functions s
frame N
frame A = rotate(N, z, theta)
point O
point Q = O + s*N.x + a*sin(Omega*t)*N.y
point P = Q - l*A.y
particle P, mass m
gravity -g*N.y
"""


def moving_support_ref():
    m, g, l, a, Omega = _symbols("m g l a Omega")
    theta, s = dynamicsymbols("theta s")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = Point("O")
    O.set_vel(N, 0)
    Q = O.locatenew("Q", s * N.x + a * sp.sin(Omega * T) * N.y)
    P = _velocity(Q.locatenew("P", -l * A.y), O, N)
    bob = Particle("bob", P, m)
    bob.potential_energy = m * g * P.pos_from(O).dot(N.y)
    return lagrange_reference(Lagrangian(N, bob), [theta])


ROTATING_SLOT = """
constants m, k, c, L0, omega, g
coordinates r
frame N
frame B = rotate(N, z, omega*t)
point O
point P = O + r*B.x
particle P, mass m
spring P, O: k, L0
damper P, O: c
gravity -g*N.y
"""


def rotating_slot_ref():
    m, k, c, L0, omega, g = _symbols("m k c L0 omega g")
    r = dynamicsymbols("r")
    N = ReferenceFrame("N")
    B = N.orientnew("B", "Axis", (omega * T, N.z))
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", r * B.x), O, N)
    # r > 0: spring along B.x of length r; the damper acts on the rate of that length
    loads = [(P, -m * g * N.y - k * (r - L0) * B.x - c * r.diff(T) * B.x)]
    return kane_reference(N, [r], [Particle("p", P, m)], loads)


SPHERICAL_PENDULUM = """
constants m, g, l, k, d
coordinates theta, phi
frame N
frame S = spherical(N, theta, phi)
point O
point D = O + d*N.x
point P = O + l*S.r
particle P, mass m
gravity g*N.z
spring P, D: k
"""


def spherical_pendulum_ref():
    m, g, l, k, d = _symbols("m g l k d")
    theta, phi = dynamicsymbols("theta phi")    # azimuth, polar angle from N.z
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    D = O.locatenew("D", d * N.x)
    P = _velocity(O.locatenew("P", l * (sp.sin(phi) * sp.cos(theta) * N.x
                                        + sp.sin(phi) * sp.sin(theta) * N.y
                                        + sp.cos(phi) * N.z)), O, N)
    bob = Particle("bob", P, m)
    r = P.pos_from(D)
    bob.potential_energy = -m * g * P.pos_from(O).dot(N.z) + k * r.dot(r) / 2
    return lagrange_reference(Lagrangian(N, bob), [theta, phi])




def heavy_top_ref():
    m, g, h, I1, I3 = _symbols("m g h I1 I3")
    psi, theta, phi = dynamicsymbols("psi theta phi")
    N = ReferenceFrame("N")
    E = ReferenceFrame("E")
    E.orient_body_fixed(N, (psi, theta, phi), "ZXZ")
    O = Point("O")
    O.set_vel(N, 0)
    G = _velocity(O.locatenew("G", h * E.z), O, N)
    top = RigidBody("top", G, E, m, (inertia(E, I1, I1, I3), G))
    return kane_reference(N, [psi, theta, phi], [top], [(G, -m * g * N.z)])


ASYMMETRIC_TOP = """
constants m, g, h, e, I1, I2, I3
coordinates psi, theta, phi
frame N
frame E = euler(N, zxz, psi, theta, phi)
point O
point G = O + h*E.z + e*E.x
body top: frame E, center G, mass m, inertia I1, I2, I3
gravity -g*N.z
"""


def asymmetric_top_ref():
    """A heavy top with distinct moments and an offset mass centre: unlike the symmetric
    top, it tells the zxz sequence from the others."""
    m, g, h, e, I1, I2, I3 = _symbols("m g h e I1 I2 I3")
    psi, theta, phi = dynamicsymbols("psi theta phi")
    N = ReferenceFrame("N")
    E = ReferenceFrame("E")
    E.orient_body_fixed(N, (psi, theta, phi), "ZXZ")
    O = Point("O")
    O.set_vel(N, 0)
    G = _velocity(O.locatenew("G", h * E.z + e * E.x), O, N)
    top = RigidBody("top", G, E, m, (inertia(E, I1, I2, I3), G))
    return kane_reference(N, [psi, theta, phi], [top], [(G, -m * g * N.z)])


FREE_BODY = """
constants m, g, d, Ixx, Iyy, Izz, Ixy, Iyz, Izx, F1, F2, T1, T2
coordinates x, y, z, a, b, c
frame N
frame B = euler(N, xyz, a, b, c)
point O
point G = O + x*N.x + y*N.y + z*N.z
point Q = G + d*B.x + d*B.y
body block: frame B, center G, mass m, inertia Ixx, Iyy, Izz, Ixy, Iyz, Izx
gravity -g*N.z
force Q: F1*N.x + F2*B.z
torque B: T1*B.z + T2*N.y
"""


def free_body_ref():
    m, g, d, Ixx, Iyy, Izz, Ixy, Iyz, Izx, F1, F2, T1, T2 = _symbols(
        "m g d Ixx Iyy Izz Ixy Iyz Izx F1 F2 T1 T2")
    x, y, z, a, b, c = dynamicsymbols("x y z a b c")
    N = ReferenceFrame("N")
    B = ReferenceFrame("B")
    B.orient_body_fixed(N, (a, b, c), "XYZ")
    O = Point("O")
    O.set_vel(N, 0)
    G = _velocity(O.locatenew("G", x * N.x + y * N.y + z * N.z), O, N)
    Q = _velocity(G.locatenew("Q", d * B.x + d * B.y), O, N)
    # products of inertia are integrals of x*y dm: the dyadic carries them negated
    I = inertia(B, Ixx, Iyy, Izz, -Ixy, -Iyz, -Izx)
    block = RigidBody("block", G, B, m, (I, G))
    loads = [(G, -m * g * N.z), (Q, F1 * N.x + F2 * B.z), (B, T1 * B.z + T2 * N.y)]
    return kane_reference(N, [x, y, z, a, b, c], [block], loads)


CHAIN_3D = """
constants m1, m2, a, b, g, k, d, J1, J2, J3, K, e
coordinates q1, q2, q3
frame N
frame A = rotate(N, z, q1)
frame B = rotate(A, y, q2)
frame C = rotate(B, x, q3)
point O
point G1 = O + a/2*A.x
point P1 = O + a*A.x
point G2 = P1 + b*C.x + b/2*C.y
point D = O + d*N.x + d*N.z
body arm: frame A, center G1, mass m1, inertia box(a, a/5, a/3)
body link: frame C, center G2, mass m2, inertia J1, J2, J3
gravity -g*N.z
spring G2, D: k
torsion_spring arm, N: K, q1
torque link, arm: -e*q2'*A.y - e*q3'*C.x
"""


def chain_3d_ref():
    m1, m2, a, b, g, k, d, J1, J2, J3, K, e = _symbols("m1 m2 a b g k d J1 J2 J3 K e")
    q1, q2, q3 = dynamicsymbols("q1 q2 q3")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (q1, N.z))
    B = A.orientnew("B", "Axis", (q2, A.y))
    C = B.orientnew("C", "Axis", (q3, B.x))
    O = Point("O")
    O.set_vel(N, 0)
    G1 = _velocity(O.locatenew("G1", a / 2 * A.x), O, N)
    P1 = O.locatenew("P1", a * A.x)
    G2 = _velocity(P1.locatenew("G2", b * C.x + b / 2 * C.y), O, N)
    D = O.locatenew("D", d * N.x + d * N.z)
    w, h = a / 5, a / 3          # box(a, w, h): sides along A.x, A.y, A.z
    arm = RigidBody("arm", G1, A, m1, (inertia(A, m1 * (w**2 + h**2) / 12,
                                                m1 * (a**2 + h**2) / 12,
                                                m1 * (a**2 + w**2) / 12), G1))
    link = RigidBody("link", G2, C, m2, (inertia(C, J1, J2, J3), G2))
    joint = -e * q2.diff(T) * A.y - e * q3.diff(T) * C.x
    loads = [(G1, -m1 * g * N.z), (G2, -m2 * g * N.z - k * G2.pos_from(D)),
             (A, -K * q1 * N.z), (C, joint), (A, -joint)]
    return kane_reference(N, [q1, q2, q3], [arm, link], loads)


DRAG = """
constants m, g, c1, c2
coordinates x, y, z
frame N
point O
point P = O + x*N.x + y*N.y + z*N.z
particle P, mass m
gravity -g*N.z
drag P: c1, c2
"""


def drag_ref():
    m, g, c1, c2 = _symbols("m g c1 c2")
    x, y, z = dynamicsymbols("x y z")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", x * N.x + y * N.y + z * N.z), O, N)
    v = P.vel(N)
    loads = [(P, -m * g * N.z - (c1 + c2 * sp.sqrt(v.dot(v))) * v)]
    return kane_reference(N, [x, y, z], [Particle("p", P, m)], loads)


def cartesian_pendulum_ref():
    m, g, l = _symbols("m g l")
    x, y = dynamicsymbols("x y")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", x * N.x + y * N.y), O, N)
    bob = Particle("bob", P, m)
    bob.potential_energy = m * g * y
    return lagrange_reference(Lagrangian(N, bob), [x, y],
                              configuration=[x**2 + y**2 - l**2])


def cartesian_pendulum_state(values, rng):
    angle, rate, l = rng.uniform(-1.2, 1.2), rng.uniform(-2, 2), values["l"]
    values.update({"x": l * np.sin(angle), "y": -l * np.cos(angle),
                   "x'": l * np.cos(angle) * rate, "y'": l * np.sin(angle) * rate})


VARYING_LENGTH_PENDULUM = """
constants m, g, l, a, Omega
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
constraint x^2 + y^2 = (l + a*sin(Omega*t))^2
"""


def varying_length_pendulum_ref():
    """A rheonomic configuration constraint: the string's length is prescribed."""
    m, g, l, a, Omega = _symbols("m g l a Omega")
    x, y = dynamicsymbols("x y")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", x * N.x + y * N.y), O, N)
    bob = Particle("bob", P, m)
    bob.potential_energy = m * g * y
    length = l + a * sp.sin(Omega * T)
    return lagrange_reference(Lagrangian(N, bob), [x, y],
                              configuration=[x**2 + y**2 - length**2])


def varying_length_pendulum_state(values, rng):
    angle, rate = rng.uniform(-1.2, 1.2), rng.uniform(-2, 2)
    l, a, w, t = values["l"], values["a"], values["Omega"], values["t"]
    length, length_rate = l + a * np.sin(w * t), a * w * np.cos(w * t)
    values.update({
        "x": length * np.sin(angle), "y": -length * np.cos(angle),
        "x'": length_rate * np.sin(angle) + length * np.cos(angle) * rate,
        "y'": -length_rate * np.cos(angle) + length * np.sin(angle) * rate})


ROLLING_DISC = """
constants m, r, g
coordinates x, y, psi, theta, phi
frame N
frame A = rotate(N, z, psi)
frame B = rotate(A, x, theta)
frame D = rotate(B, y, phi)
point O
point C = O + x*N.x + y*N.y
point G = C + r*B.z
body disc: frame D, center G, mass m, inertia disc(r, y)
gravity -g*N.z
constraint dot(vel(G, N) + cross(angvel(D, N), pos(C, G)), N.x) = 0
constraint dot(vel(G, N) + cross(angvel(D, N), pos(C, G)), N.y) = 0
"""


def rolling_disc_ref():
    m, r, g = _symbols("m r g")
    x, y, psi, theta, phi = q = dynamicsymbols("x y psi theta phi")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (psi, N.z))        # heading
    B = A.orientnew("B", "Axis", (theta, A.x))      # lean
    D = B.orientnew("D", "Axis", (phi, B.y))        # spin about the disc's axis B.y
    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x + y * N.y)         # the contact point on the ground
    G = _velocity(C.locatenew("G", r * B.z), O, N)
    contact = G.vel(N) + D.ang_vel_in(N).cross(C.pos_from(G))    # material point of D
    disc = RigidBody("disc", G, D, m, (inertia(D, m * r**2 / 4, m * r**2 / 2,
                                               m * r**2 / 4), G))
    return kane_reference(N, q, [disc], [(G, -m * g * N.z)], dependent=("x", "y"),
                          velocity_constraints=[contact.dot(N.x), contact.dot(N.y)])


def rolling_disc_state(values, rng):
    """Rolling without slip: the contact point moves with ``r phi'`` along the heading."""
    speed = values["r"] * values["phi'"]
    values.update({"x'": speed * np.cos(values["psi"]), "y'": speed * np.sin(values["psi"])})


ROTATING_HOOP = """
constants m, g, R, Omega, c
coordinates theta
frame N
frame H = rotate(N, z, Omega*t)
frame A = rotate(H, y, theta)
point O
point P = O - R*A.z
particle P, mass m
gravity -g*N.z
drag P: c
"""


def rotating_hoop_ref():
    m, g, R, Omega, c = _symbols("m g R Omega c")
    theta = dynamicsymbols("theta")
    N = ReferenceFrame("N")
    H = N.orientnew("H", "Axis", (Omega * T, N.z))
    A = H.orientnew("A", "Axis", (theta, H.y))
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", -R * A.z), O, N)
    loads = [(P, -m * g * N.z - c * P.vel(N))]
    return kane_reference(N, [theta], [Particle("bead", P, m)], loads)


ELASTIC_PENDULUM = """
constants m, g, k, L0, c
coordinates x, y
functions F
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
spring P, O: k, L0
damper P, O: c
force P: F*N.x
"""


def elastic_pendulum_ref():
    m, g, k, L0, c = _symbols("m g k L0 c")
    x, y, F = dynamicsymbols("x y F")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = _velocity(O.locatenew("P", x * N.x + y * N.y), O, N)
    rvec = P.pos_from(O)
    length = sp.sqrt(x**2 + y**2)
    along = rvec / length
    stretch_rate = P.vel(N).dot(along)
    loads = [(P, -m * g * N.y + F * N.x - k * (length - L0) * along
              - c * stretch_rate * along)]
    return kane_reference(N, [x, y], [Particle("bob", P, m)], loads)


COUPLED_PARTICLES = """
constants m1, m2, g, k, L0, c, e
coordinates x1, y1, z1, x2, y2, z2
frame N
point O
point P1 = O + x1*N.x + y1*N.y + z1*N.z
point P2 = O + x2*N.x + y2*N.y + z2*N.z
particle P1, mass m1
particle P2, mass m2
gravity -g*N.z
spring P1, P2: k, L0
damper P2, P1: c
potential e*z1^4/4
"""


def coupled_particles_ref():
    """Two free particles joined by a spring of natural length and a damper (both ends
    moving), with an extra quartic potential."""
    m1, m2, g, k, L0, c, e = _symbols("m1 m2 g k L0 c e")
    x1, y1, z1, x2, y2, z2 = q = dynamicsymbols("x1 y1 z1 x2 y2 z2")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P1 = _velocity(O.locatenew("P1", x1 * N.x + y1 * N.y + z1 * N.z), O, N)
    P2 = _velocity(O.locatenew("P2", x2 * N.x + y2 * N.y + z2 * N.z), O, N)
    r = P1.pos_from(P2)
    length = sp.sqrt(r.dot(r))
    along = r / length                              # from P2 towards P1
    stretch_rate = (P1.vel(N) - P2.vel(N)).dot(along)
    on_p1 = -(k * (length - L0) + c * stretch_rate) * along
    loads = [(P1, on_p1 - m1 * g * N.z - e * z1**3 * N.z), (P2, -on_p1 - m2 * g * N.z)]
    return kane_reference(N, q, [Particle("p1", P1, m1), Particle("p2", P2, m2)], loads)


CART_PENDULUM = """
constants M, m, l, k, g, c
coordinates x, theta
functions F
frame N
frame A = rotate(N, z, theta)
point O
point C = O + x*N.x
point G = C - l/2*A.y
particle C, mass M
body rod: frame A, center G, mass m, inertia rod(l, y)
spring C, O: k
damper C, O: c
force C: F*N.x
gravity -g*N.y
"""


def cart_pendulum_ref():
    M, m, l, k, g, c = _symbols("M m l k g c")
    x, theta, F = dynamicsymbols("x theta F")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (theta, N.z))
    O = Point("O")
    O.set_vel(N, 0)
    C = _velocity(O.locatenew("C", x * N.x), O, N)
    G = _velocity(C.locatenew("G", -l / 2 * A.y), O, N)
    cart = Particle("cart", C, M)
    cart.potential_energy = k * x**2 / 2
    rod = RigidBody("rod", G, A, m, (inertia(A, m * l**2 / 12, 0, m * l**2 / 12), G))
    rod.potential_energy = m * g * G.pos_from(O).dot(N.y)
    loads = [(C, (F - c * x.diff(T)) * N.x)]
    return lagrange_reference(Lagrangian(N, cart, rod), [x, theta], frame=N, loads=loads)


CONTACT_FORCE = """
constants m, r, L, A, C, g, Fn, Ft, Fa
coordinates phi, beta, psi
frame N
frame P = rotate(N, z, phi)
frame B = rotate(P, y, beta)
frame D = rotate(B, x, psi)
point O
point G = O + L*B.x
point K = G + rim(B.x, N.z, r)
body disc: frame D, center G, mass m, inertia C, A, A
gravity -g*N.z
force K: Fn*N.z + Ft*P.y + Fa*P.x
"""


def contact_force_ref():
    """The edge mill's disc (tests/acceptance/trial5/edge_mill.dyn) free of its rolling
    constraint, with a force at its contact point ``K`` (the rim's lowest point, ``-r
    B.z``, which the disc turns past): the force acts on the disc's point at ``K``."""
    m, r, L, A, C, g, Fn, Ft, Fa = _symbols("m r L A C g Fn Ft Fa")
    phi, beta, psi = q = dynamicsymbols("phi beta psi")
    N = ReferenceFrame("N")
    P = N.orientnew("P", "Axis", (phi, N.z))
    B = P.orientnew("B", "Axis", (beta, P.y))
    D = B.orientnew("D", "Axis", (psi, B.x))
    O = Point("O")
    O.set_vel(N, 0)
    G = _velocity(O.locatenew("G", L * B.x), O, N)
    K = G.locatenew("K", -r * B.z)
    K.v2pt_theory(G, N, D)                            # the disc's material point
    disc = RigidBody("disc", G, D, m, (inertia(D, C, A, A), G))
    loads = [(G, -m * g * N.z), (K, Fn * N.z + Ft * P.y + Fa * P.x)]
    return kane_reference(N, q, [disc], loads)


ANGLE = (-1.2, 1.2)
RATE = (-2.0, 2.0)

CASES = [
    Case("simple_pendulum", SIMPLE_PENDULUM, simple_pendulum_ref,
         {"theta": ANGLE, "theta'": RATE}),
    Case("double_pendulum", DOUBLE_PENDULUM, double_pendulum_ref,
         {"q1": ANGLE, "q2": ANGLE, "q1'": RATE, "q2'": RATE}),
    Case("compound_pendulum_torsion_spring", COMPOUND_PENDULUM, compound_pendulum_ref,
         {"theta": ANGLE, "theta'": RATE, "theta0": ANGLE}),
    Case("spring_mass_damper_forced", SPRING_MASS_DAMPER, spring_mass_damper_ref,
         {"x'": RATE, "F": (-2, 2)}),
    Case("pendulum_prescribed_support", MOVING_SUPPORT, moving_support_ref,
         {"theta": ANGLE, "theta'": RATE, "s": (-1, 1), "s'": RATE, "s''": (-3, 3),
          "t": (0, 3)}),
    Case("rotating_slot_spring_damper", ROTATING_SLOT, rotating_slot_ref,
         {"r'": RATE, "omega": RATE, "t": (0, 3)}),
    Case("spherical_pendulum_3d", SPHERICAL_PENDULUM, spherical_pendulum_ref,
         {"theta": (-3, 3), "phi": (0.4, 2.7), "theta'": RATE, "phi'": RATE}),
    Case("heavy_symmetric_top_zxz", SYMMETRIC_TOP, heavy_top_ref,
         {"psi": (-3, 3), "theta": (0.3, 1.2), "phi": (-3, 3),
          "psi'": RATE, "theta'": RATE, "phi'": (5, 10)}),
    Case("heavy_asymmetric_top_zxz", ASYMMETRIC_TOP, asymmetric_top_ref,
         {"psi": (-3, 3), "theta": (0.3, 1.2), "phi": (-3, 3),
          "psi'": RATE, "theta'": RATE, "phi'": RATE}),
    Case("free_body_full_inertia", FREE_BODY, free_body_ref,
         {"x": (-1, 1), "y": (-1, 1), "z": (-1, 1), "a": ANGLE, "b": (-1, 1), "c": ANGLE,
          "x'": RATE, "y'": RATE, "z'": RATE, "a'": RATE, "b'": RATE, "c'": RATE,
          "Ixx": (2, 3), "Iyy": (2, 3), "Izz": (2, 3),
          "Ixy": (0.1, 0.4), "Iyz": (0.1, 0.4), "Izx": (0.1, 0.4),
          "F1": (-2, 2), "F2": (-2, 2), "T1": (-2, 2), "T2": (-2, 2)}),
    Case("two_body_chain_3d", CHAIN_3D, chain_3d_ref,
         {"q1": ANGLE, "q2": ANGLE, "q3": ANGLE, "q1'": RATE, "q2'": RATE, "q3'": RATE}),
    Case("particle_linear_quadratic_drag", DRAG, drag_ref,
         {"x": (-1, 1), "y": (-1, 1), "z": (-1, 1), "x'": RATE, "y'": RATE, "z'": RATE}),
    Case("cartesian_pendulum_constraint", CARTESIAN_PENDULUM, cartesian_pendulum_ref,
         {}, cartesian_pendulum_state),
    Case("varying_length_pendulum_rheonomic", VARYING_LENGTH_PENDULUM,
         varying_length_pendulum_ref, {"a": (0.1, 0.3), "t": (0, 3)},
         varying_length_pendulum_state),
    Case("rolling_disc_nonholonomic", ROLLING_DISC, rolling_disc_ref,
         {"x": (-1, 1), "y": (-1, 1), "psi": (-1.2, 1.2), "theta": (-0.5, 0.5),
          "phi": (-3, 3), "psi'": RATE, "theta'": RATE, "phi'": (2, 5)},
         rolling_disc_state),
    Case("rotating_hoop_3d_prescribed", ROTATING_HOOP, rotating_hoop_ref,
         {"theta": ANGLE, "theta'": RATE, "Omega": RATE, "t": (0, 3)}),
    Case("elastic_pendulum_forced", ELASTIC_PENDULUM, elastic_pendulum_ref,
         {"x": (0.5, 1.5), "y": (-1.5, -0.5), "x'": RATE, "y'": RATE, "F": (-2, 2)}),
    Case("coupled_particles_spring_damper_3d", COUPLED_PARTICLES, coupled_particles_ref,
         {"x1": (-1, 1), "y1": (-1, 1), "z1": (-1, 1), "x2": (1.5, 2.5), "y2": (-1, 1),
          "z2": (-1, 1), "x1'": RATE, "y1'": RATE, "z1'": RATE, "x2'": RATE, "y2'": RATE,
          "z2'": RATE}),
    Case("cart_with_rod_pendulum", CART_PENDULUM, cart_pendulum_ref,
         {"theta": ANGLE, "theta'": RATE, "x'": RATE, "F": (-2, 2)}),
    Case("force_at_a_contact_point", CONTACT_FORCE, contact_force_ref,
         {"phi": (-3, 3), "beta": ANGLE, "psi": (-3, 3), "phi'": RATE, "beta'": RATE,
          "psi'": RATE, "Fn": (-2, 2), "Ft": (-2, 2), "Fa": (-2, 2)}),
]
BY_ID = {case.id: case for case in CASES}


# ---- cached derivations and states -----------------------------------------------------------
@functools.lru_cache(maxsize=None)
def model_of(case_id: str):
    return dynsym.parse(BY_ID[case_id].dsl)


@functools.lru_cache(maxsize=None)
def eom_of(case_id: str, method: str):
    return derive_eom(model_of(case_id), method)


@functools.lru_cache(maxsize=None)
def reference_of(case_id: str) -> Reference:
    return BY_ID[case_id].reference()


def _names_in(*matrices) -> set:
    names = set()
    for matrix in matrices:
        for entry in sp.Matrix(matrix):
            names |= {_name(a) for a in entry.atoms(sp.Derivative, AppliedUndef, sp.Symbol)}
    return names


@functools.lru_cache(maxsize=None)
def states_of(case_id: str) -> tuple:
    """Random states (name -> value) covering every name the equations use."""
    case = BY_ID[case_id]
    ref = reference_of(case_id)
    names = _names_in(ref.mass, ref.forcing, sp.Matrix(ref.checks))
    names -= set(ref.aliases)
    for method in METHODS:
        eom = eom_of(case_id, method)
        names |= _names_in(eom.mass_matrix, eom.forcing)
        names |= {str(q.func) + prime for q in eom.coordinates for prime in ("", "'")}
    names -= {str(m) for method in METHODS for m in eom_of(case_id, method).multipliers}
    rng = random.Random(f"agreement-{case_id}")
    states = []
    for _ in range(STATES):
        values = {n: rng.uniform(*case.ranges.get(n, (0.5, 1.5))) for n in sorted(names)}
        if case.complete:
            case.complete(values, rng)
        states.append(values)
    return tuple(states)


def assert_same(actual: dict, expected: dict, what: str, values: dict) -> None:
    assert sorted(actual) == sorted(expected), what
    a = np.array([actual[n] for n in sorted(expected)])
    b = np.array([expected[n] for n in sorted(expected)])
    scale = max(1.0, float(np.max(np.abs(b))))
    if not np.all(np.abs(a - b) <= REL_TOL * scale):
        state = ", ".join(f"{k} = {v:.6g}" for k, v in sorted(values.items()))
        pytest.fail(f"{what}: accelerations differ\n  got      "
                    + ", ".join(f"{n}'' = {v:.12g}" for n, v in zip(sorted(expected), a))
                    + "\n  expected "
                    + ", ".join(f"{n}'' = {v:.12g}" for n, v in zip(sorted(expected), b))
                    + f"\n  at {state}")


# ---- tests -------------------------------------------------------------------------------
XFAIL: dict = {}      # (case id, method) -> reason, for known dynsym bugs


def _params():
    for case in CASES:
        for method in METHODS:
            marks = ()
            if (case.id, method) in XFAIL:
                marks = pytest.mark.xfail(strict=True, reason=XFAIL[case.id, method])
            yield pytest.param(case.id, method, id=f"{case.id}-{method}", marks=marks)


def test_enough_models():
    assert len(CASES) >= 12


@pytest.mark.parametrize("case_id, method", list(_params()))
def test_method_agrees_with_sympy_mechanics(case_id, method):
    eom = eom_of(case_id, method)
    ref = reference_of(case_id)
    for values in states_of(case_id):
        assert_same(dynsym_accelerations(eom, values), ref.accelerations(values),
                    f"{case_id}: dynsym {method} vs sympy.physics.mechanics", values)


@pytest.mark.parametrize("case_id", [case.id for case in CASES])
def test_methods_agree_with_each_other(case_id):
    for values in states_of(case_id):
        kane = dynsym_accelerations(eom_of(case_id, "kane"), values)
        for method in ("lagrange", "newton"):
            assert_same(dynsym_accelerations(eom_of(case_id, method), values), kane,
                        f"{case_id}: dynsym {method} vs dynsym kane", values)
