"""Direct integration coordinate by coordinate: forces of time and velocity, coupled
equations that separate once a coordinate is known, and what is left to dsolve."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.closedform.direct import separate, substitute, terminal_velocity
from dynsym.closedform.motion import NoClosedForm, motion
from dynsym.model.symbols import coordinate, derivative, t

from .test_motion import PROJECTILE

x, y = coordinate("x"), coordinate("y")
D = derivative
m, c, g, u, w, F, a = sp.symbols("m c g u w F a", positive=True)


def test_force_of_time_case_III():
    found, steps = separate([F * sp.cos(w * t) / m], [x], {x: 0, D(x, 1): u})
    expected = u * t + F / (m * w**2) * (1 - sp.cos(w * t))
    assert sp.simplify(found[x] - expected) == 0
    acceleration, velocity = steps[0].terms
    assert acceleration.label == "acceleration" and acceleration.formula == "x''"
    assert sp.simplify(acceleration.value[0] - F * sp.cos(w * t) / m) == 0
    assert sp.simplify(velocity.value[0] - expected.diff(t)) == 0
    assert steps[0].setting == "from x = 0, x' = u at t = 0"


def test_force_of_velocity_case_II_and_its_terminal_velocity():
    found, _ = separate([-g - c / m * D(x, 1)], [x], {x: 0, D(x, 1): u})
    velocity = found[x].diff(t)
    assert sp.simplify(velocity.subs(t, 0) - u) == 0
    assert sp.simplify(terminal_velocity(velocity) + m * g / c) == 0


def test_coupled_equations_separate_in_order():
    """y'' depends on x', which is found first."""
    found, steps = separate([-c / m * D(y, 1) * D(x, 1), -a * D(x, 1)], [y, x],
                            {x: 0, y: 0, D(x, 1): u, D(y, 1): w})
    assert set(found) == {x, y}
    assert [s.result for s in steps] == [(found[x],), (found[y],)]
    residual = found[y].diff(t, 2) + c / m * found[y].diff(t) * found[x].diff(t)
    assert sp.simplify(residual) == 0


def test_a_force_of_position_is_left_to_dsolve():
    found, steps = separate([-a * x], [x], {x: 1, D(x, 1): 0})
    assert found == {} and steps == ()


def test_substitute_replaces_rates_before_positions():
    expr = D(x, 2) + D(x, 1) * x
    assert substitute(expr, {x: t**2}) == 2 + 2 * t**3


#: the projectile with quadratic drag -|v| v: no closed form in the plane
EXACT_DRAG = PROJECTILE + "drag P: 0, 1\n"


def test_quadratic_drag_in_the_plane_has_no_closed_form():
    with pytest.raises(NoClosedForm, match="no closed form") as info:
        motion(dynsym.parse(EXACT_DRAG))
    assert "numerically" in info.value.diagnostics[0].hint
