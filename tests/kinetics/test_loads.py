"""Loads: potential energy of gravity, springs, torsion springs and potential statements;
the same loads as forces and couples (conservative or not); spring, damper and drag
forces; Rayleigh's dissipation function of the dampers and drags."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.kinetics.loads import (dissipation, extra_potential, frame_torques,
                                   labelled_couples, labelled_forces, mass_points,
                                   point_forces, potential_energy, torsion_axis)
from dynsym.model.kinetics import (Damper, Drag, Force, Gravity, Potential, Spring, Torque,
                                   TorsionSpring)
from dynsym.model.symbols import coordinate, derivative, t

from .helpers import same, same_vector, vanishes

D = derivative
x, y, theta, phi = (coordinate(n) for n in ("x", "y", "theta", "phi"))
m, M, g, k, L0, c, c1, c2, K, th0, e, F, T, l = sp.symbols(
    "m M g k L0 c c1 c2 K th0 e F T l", real=True)

EVERYTHING = """
constants m, M, g, k, L0, c, c1, c2, K, th0, e, F, T, l
coordinates x, y, theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + x*N.x + y*N.y
point G = P + l*A.x
point Q = G + l*A.y
particle P, mass m
body rod: frame A, center G, mass M, inertia rod(l)
gravity -g*N.y
spring P, O: k, L0
damper P, O: c
torsion_spring A, N: K, theta, th0
drag Q: c1, c2
potential e*x^4/4
force Q, O: F*N.x
torque rod, N: T*N.z
"""


@pytest.fixture(scope="module")
def everything():
    return dynsym.parse(EVERYTHING)


def _parse(body: str, constants="m, M, g, k, L0, c, c1, c2, K, th0, e, F, T, l",
           coordinates="x, y, theta"):
    return dynsym.parse(f"constants {constants}\ncoordinates {coordinates}\n" + body)


def _kinds(forces):
    return [name for name, _ in forces]


# ---- potential energy ---------------------------------------------------------------------------

def test_gravity_potential_is_zero_at_the_origin():
    model = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\n"
                   "point P = O + x*N.x + y*N.y\npoint G = P + l*A.x\nparticle P, mass m\n"
                   "body rod: frame A, center G, mass M, inertia rod(l)\ngravity -g*N.y")
    V = potential_energy(model)
    assert sp.expand(V - (m * g * y + M * g * (y + l * sp.sin(theta)))) == 0
    # the field may point anywhere: V = -sum(m g . r)
    turned = _parse("frame N\npoint O\npoint P = O + x*N.x + y*N.y\nparticle P, mass m\n"
                    "gravity g*(N.x + N.y)")
    assert sp.expand(potential_energy(turned) + m * g * (x + y)) == 0


def test_spring_potential_without_natural_length():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x + y*N.y\nparticle P, mass m\n"
                   "spring P, O: k")
    assert sp.expand(potential_energy(model) - k * (x**2 + y**2) / 2) == 0


def test_spring_potential_with_natural_length():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x + y*N.y\nparticle P, mass m\n"
                   "spring P, O: k, L0")
    expected = k * (sp.sqrt(x**2 + y**2) - L0)**2 / 2
    assert same(potential_energy(model), expected)


def test_spring_between_two_moving_points():
    model = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\npoint P = O + x*N.x\n"
                   "point Q = O + l*A.x\nparticle P, mass m\nparticle Q, mass m\n"
                   "spring P, Q: k, L0")
    distance = sp.sqrt((x - l * sp.cos(theta))**2 + (l * sp.sin(theta))**2)
    assert same(potential_energy(model), k * (distance - L0)**2 / 2)


def test_torsion_spring_potential():
    with_neutral = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\n"
                          "body b: frame A, center O, mass m, inertia 1, 1, 1\n"
                          "torsion_spring A, N: K, theta, th0")
    assert potential_energy(with_neutral) == K * (theta - th0)**2 / 2
    default = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\n"
                     "body b: frame A, center O, mass m, inertia 1, 1, 1\n"
                     "torsion_spring b, N: K, theta")
    assert potential_energy(default) == K * theta**2 / 2


def test_potential_statements_add_up():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x\nparticle P, mass m\n"
                   "potential e*x^4/4\npotential k*x^2/2")
    assert extra_potential(model) == e * x**4 / 4 + k * x**2 / 2
    assert potential_energy(model) == e * x**4 / 4 + k * x**2 / 2


def test_the_whole_potential(everything):
    expected = (m * g * y + M * g * (y + l * sp.sin(theta))
                + k * (sp.sqrt(x**2 + y**2) - L0)**2 / 2 + K * (theta - th0)**2 / 2
                + e * x**4 / 4)
    assert same(potential_energy(everything), expected)
    assert extra_potential(everything) == e * x**4 / 4


def test_non_conservative_loads_have_no_potential():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x\nparticle P, mass m\n"
                   "damper P, O: c\ndrag P: c1, c2\nforce P: F*N.x")
    assert potential_energy(model) == 0


# ---- loads as forces and couples ------------------------------------------------------------------

def test_mass_points(everything):
    assert list(mass_points(everything)) == [("P", m), ("G", M)]


def test_conservative_forces_are_included_only_when_asked(everything):
    # gravity on each mass, the spring on both ends, the damper, the drag, the force
    # and its reaction
    assert _kinds(point_forces(everything)) == ["P", "G", "P", "O", "P", "O", "Q", "Q", "O"]
    # without gravity and the spring
    assert _kinds(point_forces(everything, conservative=False)) == ["P", "O", "Q", "Q", "O"]


def test_every_load_is_labelled_by_its_origin(everything):
    forces = labelled_forces(everything)
    assert [kind for kind, _, _ in forces] == ["weight", "weight", "spring", "spring",
                                               "damper", "damper", "drag", "applied force",
                                               "applied force"]
    assert [(p, f) for _, p, f in forces] == point_forces(everything)
    couples = labelled_couples(everything, conservative=False)
    assert [(kind, frame) for kind, frame, _ in couples] == [("applied couple", "A"),
                                                             ("applied couple", "N")]
    assert [kind for kind, _, _ in labelled_couples(everything)][:2] == ["torsion spring"] * 2


def test_gravity_acts_at_every_mass_centre(everything):
    gravity = point_forces(everything)[:2]
    assert same_vector(everything, gravity[0][1], (0, -m * g, 0))
    assert same_vector(everything, gravity[1][1], (0, -M * g, 0))


def test_force_and_its_reaction(everything):
    forces = point_forces(everything, conservative=False)
    assert same_vector(everything, forces[3][1], (F, 0, 0))
    assert same_vector(everything, forces[4][1], (-F, 0, 0))


def test_torques_and_torsion_springs(everything):
    torques = frame_torques(everything)
    # the torque on the body acts on its frame; the torsion spring on both frames
    assert _kinds(torques) == ["A", "N", "A", "N"]
    assert same_vector(everything, torques[0][1], (0, 0, -K * (theta - th0)))
    assert same_vector(everything, torques[1][1], (0, 0, K * (theta - th0)))
    assert same_vector(everything, torques[2][1], (0, 0, T))
    assert same_vector(everything, torques[3][1], (0, 0, -T))
    assert _kinds(frame_torques(everything, conservative=False)) == ["A", "N"]


def test_load_elements_are_resolved_at_build_time(everything):
    kinds = [type(load) for load in everything.loads]
    assert kinds == [Gravity, Spring, Damper, TorsionSpring, Drag, Potential, Force, Torque]
    torque = everything.loads[-1]
    assert (torque.frame, torque.reaction) == ("A", "N")


@pytest.mark.parametrize("axis, components", [
    ("x", (1, 0, 0)),
    ("A.y", (0, 1, 0)),
    pytest.param("(A.x + A.y)/sqrt(2)", (1 / sp.sqrt(2), 1 / sp.sqrt(2), 0), id="inclined"),
])
def test_torsion_axis_is_the_joint_axis(axis, components):
    model = _parse("frame N\nframe A = rotate(N, z, phi)\n"
                   f"frame B = rotate(A, {axis}, theta)\npoint O\n"
                   "body b: frame B, center O, mass m, inertia 1, 2, 3\n"
                   "torsion_spring B, A: K, theta", coordinates="theta, phi")
    spring = model.loads[0]
    axis_vector = torsion_axis(model, spring)
    assert same_vector(model, axis_vector, components, "A")
    couple, reaction = frame_torques(model)
    assert couple[0] == "B" and reaction[0] == "A"
    assert same_vector(model, couple[1], axis_vector * (-K * theta), "A")
    assert vanishes(model, couple[1] + reaction[1])
    assert potential_energy(model) == K * theta**2 / 2


def _generalized_forces(model, forces, torques):
    """``Q_r = sum(F . dv/dq_r') + sum(T . dw/dq_r')``."""
    kin = model.kinematics
    newtonian = model.newtonian.name
    totals = []
    for q in model.generalized_coordinates:
        rate = derivative(q, 1)
        total = sp.Integer(0)
        for point, force in forces:
            partial = kin.vel(point, newtonian).applyfunc(lambda comp: sp.diff(comp, rate))
            total += kin.dot(force, partial)
        for frame, torque in torques:
            partial = kin.angvel(frame, newtonian).applyfunc(lambda comp: sp.diff(comp, rate))
            total += kin.dot(torque, partial)
        totals.append(total)
    return totals


def test_conservative_forces_are_minus_the_gradient_of_the_potential():
    """Gravity, springs (with and without natural length, one or two moving ends) and
    torsion springs, as forces and couples, do the work that V says: Q_r = -dV/dq_r."""
    model = _parse("""frame N
frame A = rotate(N, z, theta)
frame B = rotate(A, x, phi)
point O
point P = O + x*N.x + y*N.y
point G = P + l*A.x
point H = G + l*B.z
particle P, mass m
body rod: frame A, center G, mass M, inertia rod(l)
particle H, mass m
gravity -g*N.y + g/3*N.z
spring P, O: k, L0
spring H, P: k
spring G, O: k/2, l
torsion_spring A, N: K, theta, th0
torsion_spring B, A: K/3, phi""", coordinates="x, y, theta, phi")
    conservative = [f for f in point_forces(model)
                    if f not in point_forces(model, conservative=False)]
    couples = [f for f in frame_torques(model) if f not in frame_torques(model, False)]
    Q = _generalized_forces(model, conservative, couples)
    V = potential_energy(model)
    for q, force in zip(model.generalized_coordinates, Q):
        assert same(force, -sp.diff(V, q)), q


# ---- springs, dampers, drag -----------------------------------------------------------------------

def test_spring_force_pulls_when_stretched_and_pushes_when_compressed():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x\nparticle P, mass m\n"
                   "spring P, O: k, L0")
    (on_p, force), (on_o, reaction) = point_forces(model)
    assert (on_p, on_o) == ("P", "O")
    kin = model.kinematics
    for stretch, sign in ((2, -1), (sp.Rational(1, 2), 1)):
        values = {x: stretch * L0, k: 3, L0: 1}
        fx = kin.express(force, "N")[0].subs(values)
        assert sp.sign(fx) == sign
        assert fx == -3 * (stretch - 1)
    assert vanishes(model, force + reaction)


CHAIN = """
constants m > 0, k > 0, a > 0, b
coordinates x1, x2
frame N
point O
point P1 = O + (a + x1)*N.x
point P2 = O + (2*a + x2)*N.x
particle P1, mass m
particle P2, mass m
spring O, P1: k, a
spring P1, P2: k, a
"""


@pytest.mark.parametrize("method", ["lagrange", "kane"])
def test_a_spring_along_a_line_is_as_long_as_it_is_where_the_coordinates_are_zero(method):
    """Two masses joined in a line by springs of natural length a: the textbook's
    m x1'' = -k (2 x1 - x2), no |a + x1| nor sign(a + x1) (the springs are a long there)."""
    x1, x2 = coordinate("x1"), coordinate("x2")
    a_, k_, m_ = sp.symbols("a k m", real=True, positive=True)
    eom = dynsym.derive(dynsym.parse(CHAIN + f"eom {method}\n")).eom
    rows = sp.Matrix(eom.mass_matrix) * sp.Matrix([D(x1, 2), D(x2, 2)]) - sp.Matrix(eom.forcing)
    expected = [m_ * D(x1, 2) + k_ * (2 * x1 - x2), m_ * D(x2, 2) + k_ * (x2 - x1)]
    for row, want in zip(rows, expected):
        assert not row.has(sp.Abs, sp.sign)
        assert sp.expand(row - want) == 0


def test_a_spring_of_unknown_sign_where_the_coordinates_are_zero_keeps_its_absolute_value():
    from dynsym.kinetics.loads import spring_length
    model = dynsym.parse(CHAIN.replace("(a + x1)", "(b + x1)"))
    unsigned = spring_length(model, model.loads[0])
    b_, x1 = sp.Symbol("b", real=True), coordinate("x1")
    assert unsigned in (sp.sqrt((b_ + x1)**2), sp.Abs(b_ + x1))


def test_spring_without_natural_length_is_linear_in_the_offset():
    model = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\n"
                   "point P = O + x*N.x + y*N.y\npoint Q = O + l*A.x\nparticle P, mass m\n"
                   "spring P, Q: k")
    (_, force), _ = point_forces(model)
    offset = model.kinematics.pos("P", "Q")
    assert vanishes(model, force + offset * k)


def test_damper_force_is_along_the_line_and_dissipates():
    model = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\n"
                   "point P = O + x*N.x + y*N.y\npoint Q = O + l*A.x\nparticle P, mass m\n"
                   "particle Q, mass m\ndamper P, Q: c")
    kin = model.kinematics
    (first, force), (second, reaction) = point_forces(model)
    assert (first, second) == ("P", "Q")
    r = kin.pos("P", "Q")
    relative = kin.vel("P", "N") - kin.vel("Q", "N")
    assert vanishes(model, kin.cross(force, r))               # along the line PQ
    assert vanishes(model, force + reaction)
    # the damper acts on the rate of its length: F = -c (d|r|/dt) r/|r|
    length = kin.magnitude(r)
    rate = sp.diff(length, t)
    assert same(kin.dot(force, r) / length, -c * rate)
    # power: F . (v_P - v_Q) = -c (d|r|/dt)^2 <= 0
    assert same(kin.dot(force, relative), -c * rate**2)


def test_damper_ignores_motion_across_the_line():
    model = _parse("frame N\nframe A = rotate(N, z, theta)\npoint O\npoint P = O + l*A.x\n"
                   "particle P, mass m\ndamper P, O: c")
    (_, force), _ = point_forces(model)
    assert vanishes(model, force)


def test_linear_drag():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x + y*N.y\nparticle P, mass m\n"
                   "drag P: c1")
    (point, force), = point_forces(model)
    assert point == "P"
    assert same_vector(model, force, (-c1 * derivative(x, 1), -c1 * derivative(y, 1), 0))
    assert point_forces(model, conservative=False) == point_forces(model)


def test_quadratic_drag():
    model = _parse("frame N\npoint O\npoint P = O + x*N.x + y*N.y\nparticle P, mass m\n"
                   "drag P: c1, c2")
    (_, force), = point_forces(model)
    speed = sp.sqrt(derivative(x, 1)**2 + derivative(y, 1)**2)
    assert same_vector(model, force, (-(c1 + c2 * speed) * derivative(x, 1),
                                      -(c1 + c2 * speed) * derivative(y, 1), 0))


def test_drag_uses_the_newtonian_velocity():
    model = _parse("constants w\nframe N\nframe B = rotate(N, z, w*t)\npoint O\n"
                   "point P = O + x*B.x\nparticle P, mass m\ndrag P: c1")
    (_, force), = point_forces(model)
    w = sp.Symbol("w", real=True)
    assert same_vector(model, force, (-c1 * derivative(x, 1), -c1 * w * x, 0), "B")


def test_torsion_spring_on_a_frame_with_a_declared_speed():
    from dynsym.eom import derive_eom
    model = _parse("frame N\nframe B = rotate(N, z, theta) speeds w\npoint O\n"
                   "body b: frame B, center O, mass m, inertia 1, 1, 2\n"
                   "torsion_spring B, N: K, theta", coordinates="theta")
    assert potential_energy(model) == K * theta**2 / 2
    w = coordinate("w")
    assert same(derive_eom(model).row(w), 2 * D(w, 1) + K * theta)


def test_dissipation_gives_the_generalized_forces_of_the_dampers_and_drags(everything):
    """-dR/dq' is sum F . dv/dq' of the damper's and the drag's forces, at a signed state."""
    R = dissipation(everything)
    kin = everything.kinematics
    forces = [(point, f) for kind, point, f in labelled_forces(everything, conservative=False)
              if kind in ("damper", "drag")]
    coordinates = (x, y, theta)
    state = {**dict(zip((D(q, 1) for q in coordinates), (0.7, -1.3, 0.4))),
             **dict(zip(coordinates, (-0.6, 1.1, -2.0)))}
    values = dict(zip((c, c1, c2, l), (0.3, 0.8, 1.7, 1.2)))

    def number(e):
        return float(e.subs(state).xreplace(values))
    for q in coordinates:
        rate = D(q, 1)
        generalized = sum(kin.dot(f, kin.vel(point, "N").applyfunc(lambda e: sp.diff(e, rate)))
                          for point, f in forces)
        assert number(-sp.diff(R, rate)) == pytest.approx(number(generalized), rel=1e-12)


def test_a_model_without_dampers_dissipates_nothing():
    assert dissipation(_parse("frame N\npoint O\npoint P = O + x*N.x\nparticle P, mass m\n"
                              "spring P, O: k")) == 0
