"""Kinetic energy, linear momentum and angular momentum (absolute ``H_P`` and relative
``h_P``) of particles, rigid bodies and systems.

The main check is independent of the formulas under test: a rigid body is compared with
the rigid set of particles it stands for (the same mass, mass centre and central inertia,
computed from the particles by the definition), which must have the same energy and
momenta in every motion.
"""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.kinetics.momentum import (angular_momentum, kinetic_energy, momentum,
                                      relative_angular_momentum, spin_momentum)
from dynsym.model.kinetics import Body, Particle
from dynsym.model.symbols import coordinate, derivative
from dynsym.model.vector import Vector

from .helpers import same, same_vector, vanishes

D = derivative
x, y, z, theta = (coordinate(n) for n in ("x", "y", "z", "theta"))
m, l, g = sp.symbols("m l g", real=True)

#: (mass, offset in B) of three particles whose mass centre is the body's origin G.
CLUSTER = [(1, (1, 2, 0)), (2, (-1, 0, 1)), (1, (1, -2, -2))]


def _cluster_inertia():
    """Moments and positive products of the cluster about G, in B's axes (B.1)."""
    def total(f):
        return sum(mass * f(*r) for mass, r in CLUSTER)
    return (total(lambda a, b, c: b * b + c * c), total(lambda a, b, c: a * a + c * c),
            total(lambda a, b, c: a * a + b * b), total(lambda a, b, c: a * b),
            total(lambda a, b, c: b * c), total(lambda a, b, c: c * a))


def _rigid_cluster_model():
    assert [sum(mass * r[i] for mass, r in CLUSTER) for i in range(3)] == [0, 0, 0]
    inertia = ", ".join(str(v) for v in _cluster_inertia())
    points = "\n".join(f"point P{i} = G + {r[0]}*B.x + {r[1]}*B.y + {r[2]}*B.z\n"
                       f"particle P{i}, mass {mass}" for i, (mass, r) in enumerate(CLUSTER))
    return dynsym.parse(f"""constants d
coordinates x, y, z, a, b, c
frame N
frame B = euler(N, xyz, a, b, c)
point O
point G = O + x*N.x + y*N.y + z*N.z
point Q = O + d*sin(a)*N.x + t*N.y
{points}
body block: frame B, center G, mass {sum(mass for mass, _ in CLUSTER)}, inertia {inertia}
""")


@pytest.fixture(scope="module")
def cluster():
    model = _rigid_cluster_model()
    body = model.body("block")
    particles = [mass for mass in model.masses if isinstance(mass, Particle)]
    assert len(particles) == len(CLUSTER)
    return model, (body,), tuple(particles)


# ---- kinetic energy ---------------------------------------------------------------------

def test_kinetic_energy_of_a_particle():
    model = dynsym.parse("constants m\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x + y*N.y\nparticle P, mass m")
    assert kinetic_energy(model) == m * (D(x, 1)**2 + D(y, 1)**2) / 2


def test_kinetic_energy_of_a_body_is_koenigs_split():
    """T = m v_c^2/2 + w . [I] w/2: a rod pivoted at its end, T = m l^2 theta'^2/6."""
    model = dynsym.parse("constants m, l\ncoordinates theta\nframe N\n"
                         "frame A = rotate(N, z, theta)\npoint O\npoint G = O + l/2*A.x\n"
                         "body rod: frame A, center G, mass m, inertia rod(l)")
    assert same(kinetic_energy(model), m * l**2 * D(theta, 1)**2 / 6)
    k = model.kinematics
    v = k.vel("G", "N")
    translation = m * k.dot(v, v) / 2
    rotation = m * l**2 / 12 * D(theta, 1)**2 / 2
    assert same(kinetic_energy(model), translation + rotation)


def test_kinetic_energy_of_a_body_equals_its_particles(cluster):
    model, body, particles = cluster
    assert same(kinetic_energy(model, body), kinetic_energy(model, particles))
    # the system counts both
    assert same(kinetic_energy(model), 2 * kinetic_energy(model, body))


def test_kinetic_energy_of_a_spinning_body_uses_its_tensor_in_its_axes():
    model = dynsym.parse("constants A, B, C, P, Q, R\ncoordinates a, b, c\nframe N\n"
                         "frame E = euler(N, xyz, a, b, c)\npoint O\n"
                         "body top: frame E, center O, mass 5, inertia A, B, C, P, Q, R")
    k = model.kinematics
    w1, w2, w3 = k.express(k.angvel("E", "N"), "E")
    A, B, C, P, Q, R = sp.symbols("A B C P Q R", real=True)
    expected = (A * w1**2 + B * w2**2 + C * w3**2) / 2 - P * w1 * w2 - Q * w2 * w3 - R * w3 * w1
    assert same(kinetic_energy(model), expected)


# ---- linear momentum ------------------------------------------------------------------------

def test_linear_momentum(cluster):
    model, body, particles = cluster
    p = momentum(model, body)
    assert same_vector(model, p, model.kinematics.vel("G", "N") * 4)
    assert same_vector(model, p, momentum(model, particles))
    assert same_vector(model, momentum(model), p * 2)


# ---- angular momentum -----------------------------------------------------------------------

def test_angular_momentum_of_a_pendulum_bob():
    model = dynsym.parse("constants m, l\ncoordinates theta\nframe N\n"
                         "frame A = rotate(N, z, theta)\npoint O\npoint P = O + l*A.x\n"
                         "particle P, mass m")
    assert same_vector(model, angular_momentum(model, "O"), (0, 0, m * l**2 * D(theta, 1)))
    # O is fixed: h_O = H_O
    assert same_vector(model, relative_angular_momentum(model, "O"),
                       angular_momentum(model, "O"))


@pytest.mark.parametrize("about", ["O", "G", "Q", "P0"])
def test_angular_momentum_of_a_body_equals_its_particles(cluster, about):
    """About a fixed point, the mass centre, a point moving on its own, a point of the
    body: the body's ``r x m v + [I] w`` is the particles' ``sum(r x m v)``."""
    model, body, particles = cluster
    assert same_vector(model, angular_momentum(model, about, body),
                       angular_momentum(model, about, particles), "B")
    assert same_vector(model, relative_angular_momentum(model, about, body),
                       relative_angular_momentum(model, about, particles), "B")


def test_spin_momentum_is_the_tensor_times_the_angular_velocity(cluster):
    model, (body,), _ = cluster
    k = model.kinematics
    w = sp.Matrix(k.express(k.angvel("B", "N"), "B"))
    expected = sp.Matrix(body.inertia) * w
    assert same_vector(model, spin_momentum(model, body), tuple(expected), "B")
    # about the mass centre, H_G is the spin
    assert same_vector(model, angular_momentum(model, "G", (body,)),
                       spin_momentum(model, body), "B")


def test_angular_momentum_about_a_fixed_point_of_the_body():
    """A top pivoted at O: H_O = [I_O] w, with I_O from the parallel-axis theorem."""
    model = dynsym.parse("constants m, h, I1, I3\ncoordinates psi, theta, phi\nframe N\n"
                         "frame E = euler(N, zxz, psi, theta, phi)\npoint O\n"
                         "point G = O + h*E.z\n"
                         "body top: frame E, center G, mass m, inertia I1, I1, I3")
    k = model.kinematics
    h, I1, I3 = sp.symbols("h I1 I3", real=True)
    w = sp.Matrix(k.express(k.angvel("E", "N"), "E"))
    about_o = sp.diag(I1 + m * h**2, I1 + m * h**2, I3)
    assert same_vector(model, angular_momentum(model, "O"), tuple(about_o * w), "E")


MOVING_HINGE = """
constants m, l, M, a
coordinates theta
functions q, beta
frame N
frame C = rotate(N, y, beta)
frame L = rotate(C, z, theta)
point O
point A = O + q*N.x
point P = A - l*L.y
point G = A + a*C.x
particle P, mass m
body arm: frame L, center G, mass M, inertia rod(a)
"""


@pytest.mark.parametrize("masses", ["P", "arm", None])
@pytest.mark.parametrize("about", ["A", "O", "P"])
def test_absolute_and_relative_angular_momentum(masses, about):
    """``H_P = h_P + rho_c x m v_P`` (the seed's 4.79 and 4.85): ``rho_c`` from P to the
    mass centre of the masses, ``m`` their total mass."""
    model = dynsym.parse(MOVING_HINGE)
    k = model.kinematics
    selected = (None if masses is None else
                (model.particle_at(masses) or model.body(masses),))
    chosen = model.masses if selected is None else selected
    total = sum(mass.mass for mass in chosen)
    centre = sum((k.pos(mass.point if isinstance(mass, Particle) else mass.center, about)
                  * mass.mass for mass in chosen), Vector()) / total
    H = angular_momentum(model, about, selected)
    h = relative_angular_momentum(model, about, selected)
    v_about = k.vel(about, "N")
    assert same_vector(model, H, h + k.cross(centre, v_about) * total, "C")


def test_relative_angular_momentum_of_the_pendulum_on_a_cart():
    """The seed's example 4.6 (bb): h_A of the bob in the carriage axes, at beta = 0."""
    model = dynsym.parse(MOVING_HINGE)
    h = relative_angular_momentum(model, "A", (model.particle_at("P"),))
    beta = coordinate("beta")
    w1 = D(beta, 1)
    s, c = sp.sin(theta), sp.cos(theta)
    expected = (m * l**2 * w1 * s * c, m * l**2 * w1 * s**2, m * l**2 * D(theta, 1))
    assert same_vector(model, h, expected, "C")


def test_angular_momentum_about_the_mass_centre_is_the_same_both_ways(cluster):
    model, body, particles = cluster
    assert same_vector(model, angular_momentum(model, "G", particles),
                       relative_angular_momentum(model, "G", particles), "B")


def test_masses_default_to_all():
    model = dynsym.parse(MOVING_HINGE)
    bob, arm = model.masses
    assert isinstance(bob, Particle) and isinstance(arm, Body)
    assert same(kinetic_energy(model), kinetic_energy(model, (bob,)) + kinetic_energy(model, (arm,)))
    assert vanishes(model, momentum(model) - momentum(model, (bob,)) - momentum(model, (arm,)))
    assert vanishes(model, angular_momentum(model, "A") - angular_momentum(model, "A", (bob,))
                    - angular_momentum(model, "A", (arm,)))
