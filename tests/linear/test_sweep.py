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
    assert result.critical_damping == ()          # the pair meets at 0: the crossing's


#: Two blocks on springs and dashpots of one damping c, not coupled: each mode is
#: critically damped at its own c = 2 sqrt(k m).
TWO_BLOCKS = """
constants k1 = 3, m1 = 1.5, k2 = 8, m2 = 0.5, c
coordinates x1, x2
frame N
point O
point P1 = O + x1*N.x
point P2 = O + x2*N.y
particle P1, mass m1
particle P2, mass m2
spring P1, O: k1
damper P1, O: c
spring P2, O: k2
damper P2, O: c
instant rest: x1 = 0, x2 = 0
"""


def test_critical_damping_of_each_mode():
    """c = 2 sqrt(k m) for each block (4 and 2 sqrt(4.5)), both between the same two
    grid values; the text, the JSON and the LaTeX say them."""
    from dynsym.linear.report import table, to_dict
    result = _study(parse(TWO_BLOCKS), "rest", "c").sweep(np.linspace(0.5, 9.5, 7))
    first, second = result.critical_damping
    assert first.value == pytest.approx(4, rel=1e-10)                    # k2 = 8, m2 = 0.5
    assert second.value == pytest.approx(2 * math.sqrt(4.5), rel=1e-10)  # k1 = 3, m1 = 1.5
    assert (first.pairs_below, first.pairs_above) == (2, 1)
    assert (second.pairs_below, second.pairs_above) == (1, 0)
    text = table(result)
    assert ("c = 4: two eigenvalues meet on the real axis at -4 (a critically damped "
            "mode); two real above, a complex pair below") in text       # -c/(2 m2)
    assert "c = 4.24264069: two eigenvalues meet on the real axis at -1.41421 (a " \
        "critically damped mode); two real above, a complex pair below" in text
    assert [d["at"] for d in to_dict(result)["critical_damping"]] == [
        [pytest.approx(-4)], [pytest.approx(-math.sqrt(2))]]
    assert [d["value"] for d in to_dict(result)["critical_damping"]] == \
        [first.value, second.value]
    assert r"c = 4: two eigenvalues meet" in result._repr_latex_()


def test_critical_stiffness_and_two_modes_at_once():
    """Sweeping k of one block (m = 1.5, c = 3): oscillating above k = c^2/(4 m) = 1.5;
    two equal blocks meet at once, said as two modes."""
    one = parse(OSCILLATOR.replace("constants k = 4, c, m = 1", "constants k, c = 3, m = 1.5"))
    (meeting,) = _study(one, "rest", "k").sweep(np.linspace(0.2, 3.1, 5)).critical_damping
    assert meeting.value == pytest.approx(1.5, rel=1e-10)
    assert (meeting.pairs_below, meeting.pairs_above) == (0, 1)
    twins = parse(TWO_BLOCKS.replace("k2 = 8, m2 = 0.5", "k2 = 3, m2 = 1.5"))
    (both,) = _study(twins, "rest", "c").sweep(np.linspace(1, 8, 4)).critical_damping
    assert both.value == pytest.approx(2 * math.sqrt(4.5), rel=1e-10)
    assert both.text("c") == ("c = 4.24264069: 4 eigenvalues meet in pairs on the real axis "
                              "at -1.41421 (2 critically damped modes); 4 real above, 2 complex pairs "
                              "below")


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


#: A particle on a hilltop (-k (x^2 + y^2)/2) under a gyroscopic force G v x N.z: at
#: G = 0 each real eigenvalue +-1 is double; any G parts them into the complex
#: +-sqrt(1 - G^2/4) +- i G/2, their imaginary parts growing as G itself.
HILLTOP = """
constants G
coordinates x, y
frame N
point O
point P = O + x*N.x + y*N.y
particle P, mass 1
potential -(x^2 + y^2)/2
force P: G*(y'*N.x - x'*N.y)
instant top: x = 0, y = 0
"""


def test_a_double_eigenvalue_parted_by_a_gyroscopic_force_meets_at_the_grid_value():
    """trial9b: a gyropendulum's spin sweep from n = 0 said its eigenvalues met at
    n = 7.7e-06, where their imaginary parts, growing as n, pass the count's threshold
    (REAL): the meeting is at G = 0 itself, the grid's first value."""
    (meeting,) = _study(parse(HILLTOP), "top", "G").sweep(np.linspace(0, 1, 3)).critical_damping
    assert meeting.value == 0.0
    assert (meeting.pairs_below, meeting.pairs_above) == (0, 2)
    # undamped: the pairs meet at -1 and 1 (+-sqrt of the potential's curvature), and the
    # text calls neither mode critically damped (it did: nothing here is damped)
    assert meeting.at == pytest.approx((-1, 1))
    assert "(2 modes on the edge of oscillating, 1 decaying and 1 growing)" in \
        meeting.text("G") and "damped" not in meeting.text("G")
    # at the grid's first value nothing is told below it (it said "4 real below": the
    # count at G = 0 itself; below, G < 0 parts them as G > 0 does)
    assert meeting.text("G").endswith("; 2 complex pairs above")


def test_an_undamped_mode_turned_unstable_is_a_divergence_not_a_pair():
    """+-i sqrt(k - 1) for k > 1, +-sqrt(1 - k) for k < 1: the pair meets at 0 and parts
    along the real axis. At the root the pair kept an imaginary part of sqrt(tolerance),
    and the crossing was called a complex pair (oscillatory, a Hopf bifurcation); past it
    the mode is real."""
    model = parse(OSCILLATOR.replace("constants k = 4, c, m = 1", "constants k, c = 0, m = 1")
                  .replace("spring P, W: k, L", "spring P, W: k - 1, L"))
    (crossing,) = _study(model, "rest", "k").sweep(np.linspace(-0.3, 2.9, 5)).crossings
    assert crossing.value == pytest.approx(1, abs=1e-9)
    assert crossing.stabilizing and not crossing.oscillatory
    damped = parse(OSCILLATOR.replace("constants k = 4, c, m = 1", "constants k = 4, c, m = 1"))
    (hopf,) = _study(damped, "rest", "c").sweep(np.linspace(-1, 1, 4)).crossings
    assert hopf.oscillatory
