"""The motion in closed form from the initial state: direct integration of the equations
of motion, regular perturbation in a small constant, and the failures (no initial state,
an incomplete one, no closed form)."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.closedform.motion import NoClosedForm, along, motion
from dynsym.errors import ModelError, SolveError
from dynsym.model.symbols import coordinate, derivative, t

from ..models import pendulum

D = derivative
x, y, theta, phi = (coordinate(n) for n in ("x", "y", "theta", "phi"))

PROJECTILE = """
constants m > 0, g > 0, u, w, h
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass m
gravity -g*N.y
initial x = 0, x' = u, y = h, y' = w
"""

OSCILLATOR = """
constants m > 0, k > 0, x0, v0
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
spring P, O: k
initial x = x0, x' = v0
"""

#: free fall with a small linear drag: x'' = -g - (eps/m) x'
DRAG = """
constants m > 0, g, eps, v0
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
gravity -g*N.x
drag P: eps
initial x = 0, x' = v0
"""

PENDULUM = pendulum("m > 0, g > 0, l > 0")


def _symbols(names, **assumptions):
    return [sp.Symbol(n, real=True, **assumptions) for n in names.split()]


def test_free_fall():
    model = dynsym.parse(PROJECTILE)
    m, g = _symbols("m g", positive=True)
    u, w, h = _symbols("u w h")
    solution = motion(model)
    assert set(solution) == {x, y}
    assert sp.expand(solution[x] - u * t) == 0
    assert sp.expand(solution[y] - (h + w * t - g * t**2 / 2)) == 0


def test_harmonic_oscillator_from_its_initial_values():
    model = dynsym.parse(OSCILLATOR)
    m, k = _symbols("m k", positive=True)
    x0, v0 = _symbols("x0 v0")
    omega = sp.sqrt(k / m)
    expected = x0 * sp.cos(omega * t) + v0 / omega * sp.sin(omega * t)
    found = motion(model)[x]
    assert sp.simplify(found - expected) == 0
    # it satisfies the equation of motion and the initial values
    assert sp.simplify(m * found.diff(t, 2) + k * found) == 0
    assert found.subs(t, 0) == x0 and sp.simplify(found.diff(t).subs(t, 0) - v0) == 0


def test_perturbation_to_first_order():
    """By hand: x0'' = -g, x0 = v0 t - g t^2/2; x1'' = -x0'/m = -(v0 - g t)/m, so
    x1 = (-v0 t^2/2 + g t^3/6)/m."""
    model = dynsym.parse(DRAG)
    eps = model.constant("eps").symbol
    m = model.constant("m").symbol
    g, v0 = model.constant("g").symbol, model.constant("v0").symbol
    found = motion(model, eps, 1)[x]
    expected = v0 * t - g * t**2 / 2 + eps * (-v0 * t**2 / 2 + g * t**3 / 6) / m
    assert sp.expand(found - expected) == 0


def test_perturbation_to_second_order_matches_the_exact_series():
    model = dynsym.parse(DRAG)
    eps, m = model.constant("eps").symbol, model.constant("m").symbol
    g, v0 = model.constant("g").symbol, model.constant("v0").symbol
    # exact: x = -g m t/eps + m (v0 + g m/eps)(1 - exp(-eps t/m))/eps
    exact = -g * m * t / eps + m * (v0 + g * m / eps) * (1 - sp.exp(-eps * t / m)) / eps
    series = sp.series(exact, eps, 0, 3).removeO()
    assert sp.expand(motion(model, eps, 2)[x] - series) == 0


def test_perturbation_order_zero_is_the_unperturbed_motion():
    model = dynsym.parse(DRAG)
    g, v0 = model.constant("g").symbol, model.constant("v0").symbol
    found = motion(model, model.constant("eps").symbol, 0)[x]
    assert sp.expand(found - (v0 * t - g * t**2 / 2)) == 0


def test_motion_in_the_dsl():
    model = dynsym.parse(DRAG + "find X = motion(x, eps, 1)\nfind V = motion(x', eps, 1)\n"
                         "find E = motion(x)")
    results = dynsym.derive(model)
    eps, m = model.constant("eps").symbol, model.constant("m").symbol
    g, v0 = model.constant("g").symbol, model.constant("v0").symbol
    X, V = results["X"].value, results["V"].value
    assert sp.expand(X - (v0 * t - g * t**2 / 2 + eps * (-v0 * t**2 / 2 + g * t**3 / 6) / m)) == 0
    assert sp.expand(V - X.diff(t)) == 0


def test_along_evaluates_rates_and_accelerations():
    model = dynsym.parse(OSCILLATOR)
    solution = {x: sp.cos(t)}
    assert along(model, x + D(x, 1) + D(x, 2) + t, solution) == t - sp.sin(t)


def test_motion_needs_an_initial_state():
    model = dynsym.parse(OSCILLATOR.replace("initial x = x0, x' = v0\n", ""))
    with pytest.raises(ModelError, match="the motion needs initial values") as info:
        motion(model)
    assert "initial q = ..." in info.value.diagnostics[0].hint


@pytest.mark.parametrize("initial, missing", [
    ("initial x = x0", "x'"),
    ("initial x' = v0", "x"),
])
def test_an_incomplete_initial_state_is_refused(initial, missing):
    model = dynsym.parse(OSCILLATOR.replace("initial x = x0, x' = v0", initial))
    with pytest.raises(ModelError) as info:
        motion(model)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.message == f"the initial state lacks {missing}"
    assert diagnostic.hint == "give every coordinate and rate at t = 0"


def test_an_incomplete_initial_state_names_everything_missing():
    model = dynsym.parse(PROJECTILE.replace("initial x = 0, x' = u, y = h, y' = w",
                                            "initial x' = u, y = h"))
    with pytest.raises(ModelError) as info:
        motion(model)
    assert info.value.diagnostics[0].message == "the initial state lacks x, y'"


def test_the_nonlinear_pendulum_has_no_closed_form():
    model = dynsym.parse(PENDULUM + "initial theta = 0, theta' = 1")
    with pytest.raises(NoClosedForm) as info:
        motion(model)
    assert isinstance(info.value, SolveError)
    assert "no closed form" in info.value.diagnostics[0].message


def test_the_no_closed_form_hint_names_an_existing_command():
    from dynsym.cli import _parser
    commands = _parser()._subparsers._group_actions[0].choices
    model = dynsym.parse(PENDULUM + "initial theta = 0, theta' = 1")
    with pytest.raises(NoClosedForm) as info:
        motion(model)
    hint = info.value.diagnostics[0].hint
    named = [word for word in commands if f"dynsym {word}" in hint]
    assert named or "dynsym " not in hint


SPEEDS = """
constants T
coordinates phi, theta
frame N
frame A = rotate(N, z, phi)
frame B = rotate(A, z, theta){speeds}
point O
body a: frame A, center O, mass 1, inertia 1, 1, 1
body b: frame B, center O, mass 1, inertia 1, 1, 2
torque a: T*N.z
initial phi = 0, phi' = 0, theta = 0, theta' = 0
"""


def test_motion_of_two_coaxial_bodies():
    """A torque T on a (I = 1) drives both; b (I = 2) keeps its absolute rate 0:
    phi'' = T, theta'' = -T."""
    model = dynsym.parse(SPEEDS.format(speeds=""))
    T = model.constant("T").symbol
    solution = motion(model)
    assert solution == {coordinate("phi"): T * t**2 / 2, coordinate("theta"): -T * t**2 / 2}


def test_motion_with_a_declared_speed_is_refused():
    """The closed form integrates q'' = ...; with declared speeds the unknowns are the
    speeds' rates, so motion() says it cannot rather than integrate the wrong equations."""
    model = dynsym.parse(SPEEDS.format(speeds=" speeds w"))
    with pytest.raises(ModelError) as info:
        motion(model)
    assert "declared speeds" in info.value.diagnostics[0].message


def test_a_motion_find_keeps_its_steps():
    """``find x = motion(x)`` says how: the accelerations, then the integrated motion."""
    results = dynsym.derive(dynsym.parse(
        "constants g\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
        "particle P, mass 2\ngravity g*N.x\ninitial x = 0, x' = 1\nfind X = motion(x)"))
    g = sp.Symbol("g", real=True)
    (accelerations, integrated) = results["X"].steps
    assert accelerations.principle == "Newton's second law solved for the acceleration of x"
    assert accelerations.result == (g,)
    assert integrated.principle == "integrated from the initial state"
    assert integrated.setting == "from x = 0, x' = 1 at t = 0"
    assert sp.simplify(integrated.result[0] - (g * t**2 / 2 + t)) == 0


def test_no_closed_form_points_to_the_simulate_command():
    from dynsym.cli import _parser
    assert "simulate" in _parser()._subparsers._group_actions[0].choices
    model = dynsym.parse(PENDULUM + "initial theta = 0, theta' = 1")
    with pytest.raises(NoClosedForm) as info:
        motion(model)
    assert "dynsym simulate" in info.value.diagnostics[0].hint
