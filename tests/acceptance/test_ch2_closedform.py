"""Seed Chapter 2, closed-form answers: direct integration (2.1, 2.2) and variable mass
(2.7), derived by dynsym from their problem files and compared with the catalogue's
verified answers (``seed_ch2_3.md``)."""

from __future__ import annotations

import pytest
from sympy import exp, log, sqrt

from .answers import assert_same_equation, assert_scalar, c, q, results, t

EX2_1 = "ch2/ex2_01_projectile_with_laminar_viscosity.dyn"
EX2_2 = "ch2/ex2_02_projectile_with_turbulent_viscosity.dyn"
EX2_2B = "ch2/ex2_02b_turbulent_drag_exact_equations.dyn"

m, g, C, x0, y0, xd0, yd0 = c("m", "g", "C", "x0", "y0", "u0", "v0")
K = C / m


@pytest.mark.parametrize("name, expected", [
    ("xd", xd0 * exp(-C * t / m)),
    ("X", x0 - m / C * xd0 * (exp(-C * t / m) - 1)),
    ("yd", exp(-C * t / m) * (yd0 + m * g / C) - m * g / C),
    ("Y", y0 - m * g * t / C - m / C * (yd0 + m * g / C) * (exp(-C * t / m) - 1)),
    ("v_terminal", -m * g / C),          # downwards: the notes print it without the sign
    ("v_terminal_x", 0),
    ("yd_no_drag", -g * t + yd0),
])
def test_laminar_drag_2_1(name, expected):
    assert_scalar(results(EX2_1)[name], expected)


@pytest.mark.parametrize("name, expected", [
    ("xd", xd0 / (K * xd0 * t + 1)),
    ("X", x0 + m / C * log(C * xd0 * t / m + 1)),
    ("yd", (yd0 + g * m / (2 * C * xd0)) / (C * xd0 * t / m + 1)
     - m * g / (2 * C * xd0) * (C * xd0 * t / m + 1)),
    ("Y", (yd0 + g * m / (2 * C * xd0)) * m / (C * xd0) * log(C * xd0 * t / m + 1)
     - m * g * t / (2 * C * xd0) * (C * xd0 * t / (2 * m) + 1) + y0),
])
def test_shallow_turbulent_drag_2_2(name, expected):
    assert_scalar(results(EX2_2)[name], expected)


def test_exact_turbulent_drag_equations_2_2():
    x, xd, xdd = q("x")
    y, yd, ydd = q("y")
    speed = sqrt(xd**2 + yd**2)
    found = results(EX2_2B)
    assert_same_equation(found["eq_x"].value, m * xdd + C * xd * speed, xdd)
    assert_same_equation(found["eq_y"].value, m * ydd + C * yd * speed + m * g, ydd)


EX2_7 = "ch2/ex2_07_force_of_falling_chain.dyn"


def test_falling_chain_2_7():
    y, yd, ydd = q("y")
    l, mm = c("l", "m")
    found = results(EX2_7)
    assert_scalar(found["yc"], (l - y)**2 / (2 * l))
    assert_scalar(found["ycdd"], -(l - y) * ydd / l + yd**2 / l)
    assert_scalar(found["yd"], sqrt(2 * g * y))
    assert_scalar(found["N_scale"], 3 * mm * g * y / l)


@pytest.mark.parametrize("query", ["kinetic_energy()", "energy(release)", "eom(y)",
                                   "momentum()", "newton(H)"])
def test_falling_chain_refuses_energy_and_per_part_methods_2_7(query):
    import dynsym
    from dynsym.errors import ModelError
    from .answers import PROBLEMS
    text = (PROBLEMS / EX2_7).read_text() + f"\nfind refused = {query}\n"
    with pytest.raises(ModelError, match="energy methods do not apply"):
        dynsym.derive(dynsym.parse(text))


EX2_5B = "ch2/ex2_05b_damping_regimes_in_rotating_slot.dyn"


@pytest.mark.parametrize("regime, numbers", [
    ("underdamped", {"m": 1.0, "k": 5.0, "c": 1.0, "omega": 1.0}),     # wn^2 - w^2 > gamma^2
    ("critical", {"m": 1.0, "k": 2.0, "c": 2.0, "omega": 1.0}),        # equal
    ("overdamped", {"m": 1.0, "k": 2.0, "c": 3.0, "omega": 1.0}),
    ("unstable", {"m": 1.0, "k": 1.0, "c": 0.5, "omega": 2.0}),        # w > wn: a root > 0
])
def test_damping_regimes_2_5(regime, numbers):
    """Each branch of the piecewise free motion is the catalogue's form for its regime
    (constants fitted to y0, v0), and the condition picks the right one."""
    import sympy as sp
    found = results(EX2_5B)["Y"].value
    values = {**numbers, "y0": 0.7, "v0": -0.4, "a": 0.3}
    y = found.subs({s: values[s.name] for s in found.free_symbols if s.name != "t"})
    m_, k_, c_, w_ = (numbers[n] for n in ("m", "k", "c", "omega"))
    gamma, shift = c_ / (2 * m_), k_ / m_ - w_**2
    tt = [s for s in found.free_symbols if s.name == "t"][0]
    if regime == "underdamped":
        wd = sp.sqrt(shift - gamma**2)
        B2, B1 = 0.7, (-0.4 + gamma * 0.7) / wd
        expected = sp.exp(-gamma * tt) * (B1 * sp.sin(wd * tt) + B2 * sp.cos(wd * tt))
    elif regime == "critical":
        expected = (0.7 + (-0.4 + gamma * 0.7) * tt) * sp.exp(-gamma * tt)
    else:
        root = sp.sqrt(gamma**2 - shift)
        a1, a2 = gamma - root, gamma + root              # y = A1 e^-a1 t + A2 e^-a2 t
        A1 = (-0.4 + a2 * 0.7) / (a2 - a1)
        expected = A1 * sp.exp(-a1 * tt) + (0.7 - A1) * sp.exp(-a2 * tt)
        assert (regime == "unstable") == (a1 < 0)
    for time in (0.0, 0.6, 2.5):
        assert abs(float(y.subs(tt, time)) - float(expected.subs(tt, time))) < 1e-9
