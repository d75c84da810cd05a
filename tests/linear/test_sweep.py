"""Eigenvalues over a parameter: crossings by root finding, their kinds, the stable
ranges and the stability status (stable, neutral, unstable)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dynsym.linear.sweep import ParameterStudy, margin, status

from tests.eom.linear_models import constant, parse, problem

OSCILLATOR = """
constants k = 4, c, m = 1, L = 1
coordinates x, y
frame N
point O
point W = O - L*N.x
point P = O + x*N.x + y*N.y
particle P, mass m
spring P, W: k, L
damper P, W: c
constraint y' = 0
instant rest: x = 0, y = 0
"""


def _study(model, instant, name):
    return ParameterStudy(model, dict(model.instant(instant).values), constant(model, name))


def test_damping_crossing():
    """Eigenvalues -c/2 +- i sqrt(k - c^2/4): a complex pair crosses at c = 0."""
    result = _study(parse(OSCILLATOR), "rest", "c").sweep(np.linspace(-1.3, 0.7, 6))
    assert result.states == ("x", "x'")
    (crossing,) = result.crossings
    assert crossing.value == pytest.approx(0, abs=1e-12)
    assert crossing.oscillatory and crossing.stabilizing
    assert result.stable_ranges() == [(pytest.approx(0, abs=1e-12), 0.7)]
    assert result.statuses[0] == "unstable" and result.statuses[-1] == "stable"
    expected = [-0.35 - 1j * math.sqrt(4 - 0.35**2), -0.35 + 1j * math.sqrt(4 - 0.35**2)]
    assert np.allclose(result.eigenvalues[-1], expected)


def test_rolling_disc_critical_speed():
    """The upright disc is no longer unstable above v = sqrt(g r/3): a real pair meets
    at zero and turns imaginary (neutral, not asymptotic, stability)."""
    result = _study(problem("rolling_disc.dyn"), "upright", "v").sweep(np.linspace(0, 3, 7))
    (crossing,) = result.crossings
    assert crossing.value == pytest.approx(math.sqrt(9.81 * 0.5 / 3), abs=1e-9)
    assert not crossing.oscillatory and crossing.stabilizing
    assert result.statuses[-1] == "neutral"
    assert result.stable_ranges() == [(crossing.value, 3.0)]


def test_never_stable():
    result = _study(parse(OSCILLATOR), "rest", "c").sweep(np.linspace(-2, -1, 3))
    assert result.crossings == () and result.stable_ranges() == []


def test_status_and_margin():
    assert status([-1 + 2j, -1 - 2j]) == "stable"
    assert status([0, -1]) == "neutral"
    # a sleeping top above its critical spin: every real part zero to rounding (it said
    # "stable": the zero tolerance was subtracted twice)
    assert status([-8.9e-16 + 14.27j, -8.9e-16 - 14.27j, -8.9e-16 + 5.7j]) == "neutral"
    assert status([1e-3, -1]) == "unstable"
    assert margin([1e-3]) == pytest.approx(1e-3)


#: A bead in a turning tube held by a spring to the axis: the relative equilibrium
#: r = k L0/(k - m Omega^2) is one for Omega < sqrt(k/m) only (beyond, r < 0 balances no
#: spring force: the spring pulls towards O from either side).
TUBE = """
constants m = 1, k = 1, L0 = 1, Omega
coordinates r
frame N
frame T = rotate(N, z, Omega*t)
point O
point P = O + r*T.x
particle P, mass m
spring P, O: k, L0
instant steady: r = k*L0/(k - m*Omega^2), r' = 0
"""


def test_values_where_the_instant_is_no_equilibrium_are_said_so():
    """Frequency sqrt(k/m - Omega^2) below the critical rate; above it the rows are
    marked, and a line says where (it read as a true instability)."""
    from dynsym.linear.report import table, to_dict
    result = _study(parse(TUBE), "steady", "Omega").sweep(np.linspace(0, 2, 8))
    below = result.values < 1
    assert np.allclose(result.eigenvalues[below].imag.max(axis=1),
                       np.sqrt(1 - result.values[below] ** 2))
    assert result.steady == tuple(below)
    assert result.unsteady_ranges() == [(pytest.approx(8 / 7), 2.0)]
    text = table(result)
    assert text.count("unstable (no equilibrium)") == 4
    assert ("not an equilibrium or a steady motion for 1.14285714 <= Omega <= 2 "
            "(generalized forces unbalanced)") in text
    unbalanced = to_dict(result)["unbalanced"]
    assert [u == 0 for u in unbalanced] == list(below)


def test_a_value_without_an_operating_point_is_named():
    from dynsym.errors import ModelError
    with pytest.raises(ModelError, match="at Omega = 1: coordinate r is not real"):
        _study(parse(TUBE), "steady", "Omega").sweep(np.linspace(0, 2, 5))
