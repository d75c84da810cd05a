"""The operating point: dependent coordinates from the constraints, dependent speeds and
accelerations from the constraints, the constraint forces, and the bad instants."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dynsym.errors import ModelError
from dynsym.eom.operating import operating_point
from dynsym.eom.system import ConstrainedSystem

from .linear_models import CARTESIAN_PENDULUM, PLANAR, RAIL, constant, parse, problem


def _point(model, instant, **extra):
    values = dict(model.instant(instant).values)
    values.update({constant(model, k): v for k, v in extra.items()})
    return operating_point(ConstrainedSystem.of(model), model, values,
                           model.instant(instant).span)


@pytest.fixture(scope="module")
def bicycle():
    return problem("benchmark_bicycle.dyn")


def test_dependent_coordinate_from_the_constraint():
    point = _point(parse(RAIL), "valley")
    assert point.dependent_coordinates == (1,)
    assert point.q == pytest.approx([-math.pi / 6, -0.2])       # y = h sin(k x)
    assert point.dependent_speeds == (1,) and point.u == pytest.approx([0, 0])
    assert point.multipliers[0] == pytest.approx(9.81)           # the normal force m g
    assert point.steady_residual == pytest.approx(0, abs=1e-12)  # an equilibrium


def test_given_coordinates_are_checked_and_the_last_is_dependent():
    point = _point(parse(CARTESIAN_PENDULUM), "bottom")
    assert point.dependent_coordinates == (1,) and point.dependent_speeds == (1,)
    assert abs(point.multipliers[0]) * 2 * 0.7 == pytest.approx(2 * 9.81)   # tension m g


def test_bicycle_pitch_rates_and_front_normal_force(bicycle):
    point = _point(bicycle, "upright", v=5)
    state = ConstrainedSystem.of(bicycle).state
    names = [str(q) for q in state.q]
    assert [names[i] for i in point.dependent_coordinates] == ["theta"]
    assert point.q[names.index("theta")] == pytest.approx(0, abs=1e-12)
    rates = dict(zip(names, point.u))
    assert rates["x"] == pytest.approx(5) and rates["theta_F"] == pytest.approx(-5 / 0.35)
    assert rates["psi"] == pytest.approx(0, abs=1e-12)
    # the front contact carries the moment of the weights about the rear contact
    weights = 9.81 * (85 * 0.3 + 4 * 0.9 + 3 * 1.02) / 1.02
    assert abs(point.multipliers[0]) == pytest.approx(weights)
    assert np.abs(point.multipliers[1:]).max() < 1e-9            # no side or drive force
    assert point.steady_residual < 1e-9


def test_a_constant_without_value(bicycle):
    with pytest.raises(ModelError, match="no numeric value") as info:
        _point(bicycle, "upright")
    assert "v" in str(info.value)


def test_both_sides_of_the_circle_are_listed_to_choose_from():
    """x^2 + y^2 = l^2 at x = 0.3 allows y = +-sqrt(0.7^2 - 0.3^2): both are named at the
    instant's line, none is taken (Newton's method from y = 0 took neither: a singular
    Jacobian there)."""
    model = parse(CARTESIAN_PENDULUM)
    with pytest.raises(ModelError) as info:
        _point(model, "swinging")
    problem, = info.value.diagnostics
    y = math.sqrt(0.7**2 - 0.3**2)
    assert problem.message == ("the operating point leaves out y: the configuration "
                               f"constraints allow y = {-y:.6g} or y = {y:.6g}")
    assert problem.span == model.instant("swinging").span
    assert problem.hint == (f"choose one: y = {-y:.12g} at the instant; or y = {y:.12g} at "
                            "the instant")


@pytest.mark.parametrize("instant, message", [
    ("empty: x' = 0", "leaves out 2 coordinate"),
    ("off: x = 0, y = 1", "violate the configuration constraints"),
    ("fast: x = 0, x' = 1, y' = 0", "given rates violate"),
    ("pushed: x = 0, x' = 0, x'' = 1, y'' = 0", "given accelerations violate"),
])
def test_bad_instants(instant, message):
    model = parse(RAIL + f"instant {instant}\n")
    with pytest.raises(ModelError, match=message):
        _point(model, instant.split(":")[0])


def test_every_problem_of_an_instant_at_once_each_at_its_line():
    """Constants without values at the lines that declare them (one problem per line),
    the coordinates left out and a value without a number at the instant's line; a value
    lacking only a constant already named is not named again; a, which no piece holds,
    needs no value."""
    model = parse("constants m, g\nconstants h = 0.2, k, a\n" + PLANAR
                  + "constraint y = h*sin(k*x)\ninstant bare: x' = k, y' = sqrt(-1)\n")
    with pytest.raises(ModelError) as info:
        _point(model, "bare")
    problems = [(d.span.line if d.span else None, d.message) for d in info.value.diagnostics]
    bare = model.instant("bare").span.line
    assert [line for line, _ in problems] == [1, 2, bare, bare], problems
    assert problems[0][1].endswith(": m, g") and problems[1][1].endswith(": k")
    assert "rate y' is not real" in problems[2][1]
    assert "leaves out 2 coordinate(s) (x, y)" in problems[3][1]


#: A conical pendulum: the azimuth phi enters no equation, only its rate does.
CONICAL = """constants m = 1, l = 1, g = 9.81, th0 = 0.6
coordinates theta, phi
frame N
frame A = rotate(N, z, phi)
frame B = rotate(A, y, theta)
point O
point P = O - l*B.z
particle P, mass m
gravity -g*N.z
eom kane
instant steady: theta = th0, phi' = sqrt(g/(l*cos(th0))), theta' = 0
"""


def test_a_coordinate_no_equation_depends_on_may_be_left_out():
    """Its value changes nothing: the steady cone's small oscillations have
    w^2 = Omega^2 (1 + 3 cos^2 theta0), Omega^2 = g / (l cos theta0) (it was refused as
    'leaves out 1 coordinate')."""
    from dynsym.eom.reduction import linear_model

    model = parse(CONICAL)
    system = ConstrainedSystem.of(model)
    assert [str(system.state.q[i]) for i in system.ignorable] == ["phi"]
    linear = linear_model(model, dict(model.instant("steady").values), system)
    omega2 = 9.81 / math.cos(0.6) * (1 + 3 * math.cos(0.6) ** 2)
    frequencies = sorted(abs(e.imag) for e in linear.eigenvalues())
    assert frequencies[-1] == pytest.approx(math.sqrt(omega2), rel=1e-9)
    assert max(abs(e.real) for e in linear.eigenvalues()) < 1e-9


def test_a_coordinate_given_without_a_number_is_not_also_left_out():
    """A bead's relative equilibrium r = k L0/(k - m Omega^2) at Omega^2 = k/m: one
    problem, the value; it was also said to leave r out."""
    model = parse("constants m = 1, k = 1, L0 = 1, Omega = 1\ncoordinates r\nframe N\n"
                  "frame T = rotate(N, z, Omega*t)\npoint O\npoint P = O + r*T.x\n"
                  "particle P, mass m\nspring P, O: k, L0\n"
                  "instant steady: r = k*L0/(k - m*Omega^2), r' = 0\n")
    with pytest.raises(ModelError) as info:
        _point(model, "steady")
    assert [d.message for d in info.value.diagnostics] == [
        "coordinate r is not real at the operating point: zoo"]


def test_a_coordinate_that_enters_the_pieces_only_as_derived_is_ignorable():
    """A symmetric rotor's spin angle psi enters the unsimplified pieces (as
    ``sin(psi)^2 + cos(psi)^2``) but changes none of them: it may be left out like the
    precession angle phi (it was refused as 'leaves out 1 coordinate(s) (psi)')."""
    from .test_linearize import GYROSCOPE
    model = parse(GYROSCOPE)
    system = ConstrainedSystem.of(model)
    assert [str(system.state.q[i]) for i in system.ignorable] == ["phi", "psi"]
    point = _point(model, "level")
    assert point.steady_residual == pytest.approx(0, abs=1e-9)


def test_constants_without_values_in_a_constrained_model_are_reported_once_with_a_fitting_hint():
    """Two finds at one operating point of a model with constraints (whose linearization
    is numeric) lacking the mass: the problem was reported twice at the constants' line,
    with the hint to write the find eigenvalues(S) the file had, and --set, which derive
    does not take (trial8)."""
    import dynsym
    text = ("constants m, g = 9.81, l = 0.7" + PLANAR + "constraint x^2 + y^2 = l^2\n"
            "instant bottom: x = 0, y = -l\nfind A = state_matrix(bottom)\n"
            "find lam = eigenvalues(bottom)\n")
    with pytest.raises(ModelError) as info:
        dynsym.derive(dynsym.parse(text))
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.span.line == 1
    assert diagnostic.message == "these constants have no numeric value at the operating " \
                                 "point: m"
    assert diagnostic.hint == ("give them values, in the model or at the instant (or with "
                               "--set m=1 on dynsym eigenvalues and linearize); with "
                               "constraints the linearization is numeric")


def test_a_constant_no_piece_holds_needs_no_value():
    """A governor's angle th0 is a constant of another instant's solve only: the
    operating point at the resting instant asked a value for it ('these constants have no
    numeric value at the operating point: th0'); the spring's k it still asks for."""
    model = parse("constants m = 1, g = 9.81, k, th0" + PLANAR + """spring P, O: k
instant rest: x = 0, y = -g/k, x' = 0, y' = 0
instant away: x = th0, y = 0
""")
    system = ConstrainedSystem.of(model)
    assert system.unused == (constant(model, "th0"),)
    point = _point(model, "rest", k=2)
    assert np.allclose(point.q, [0, -9.81 / 2]) and np.allclose(point.u, [0, 0])
    with pytest.raises(ModelError, match="no numeric value at the operating point: k\n"):
        _point(model, "rest")
