"""Seed Chapter 2: the worked examples' answers, derived by dynsym from their problem files.

Expected values are the catalogue's verified answers (``../shared/seed/catalog/seed_ch2_3.md``
in the workplace; copied here as formulas).
"""

from __future__ import annotations

import pytest
import sympy as sp
from sympy import cos, sin

import dynsym

from .answers import (PROBLEMS, assert_same_equation, assert_scalar, assert_vector, c, equal,
                      q, results, t)

CH2 = "ch2/"
EX2_5 = "ex2_05_mass_on_spring_in_rotating_viscous_slot.dyn"
EX2_6 = "ex2_06_force_on_weather_vane_shaft.dyn"


def case(file, name, expected):
    example = "_".join(file.split("_")[:2])
    return pytest.param(CH2 + file, name, expected, id=f"{example}-{name}")


# Ex 2.5: omega is a prescribed function of time
y, yd, ydd = q("y")
w, wd, _ = q("omega")
m5, a5, k5, c5 = c("m", "a", "k", "c")
# Ex 2.6
m6, g6, R6, r6, w1, w2 = c("m", "g", "R", "r", "w1", "w2")
W = w1 + w2

CASES = [
    # 2.5 mass on a spring in a rotating viscous slot: (a), (b) and the normal force (t)
    case(EX2_5, "v", [-w * y, w * a5 + yd, 0]),
    case(EX2_5, "acc", [-w**2 * a5 - wd * y - 2 * w * yd, -w**2 * y + wd * a5 + ydd, 0]),
    case(EX2_5, "N", -m5 * (w**2 * a5 + wd * y + 2 * w * yd)),
    # 2.6 the force transmitted to the shaft A-A (-F: the force of the vane on the shaft)
    case(EX2_6, "F_I", [0, 4 * m6 * R6 * w2**2, -4 * m6 * g6]),
    case(EX2_6, "F_II", [2 * m6 * r6 * W**2, 2 * m6 * r6 * W**2 + 10 * m6 * R6 * w2**2,
                         -10 * m6 * g6]),
    # at any time the r-part (w1 + w2)^2 sum(m_i rho_i) = 2 m r W^2 (V.x + V.y) turns
    # with the vane
    case(EX2_6, "F_II_t", [2 * m6 * r6 * W**2 * (cos(w1 * t) - sin(w1 * t)),
                           2 * m6 * r6 * W**2 * (sin(w1 * t) + cos(w1 * t))
                           + 10 * m6 * R6 * w2**2, -10 * m6 * g6]),
]


@pytest.mark.parametrize("path, name, expected", CASES)
def test_catalogue_answer(path, name, expected):
    result = results(path)[name]
    if isinstance(expected, list):
        assert_vector(result, expected)
    else:
        assert_scalar(result, expected)


def test_ex2_5_equation_of_motion():
    """(d): m y'' + c y' + (k - m omega^2) y + m a omega' = 0, by the acceleration it gives;
    Kane's row M y'' - f is the notes' form itself."""
    expected = m5 * ydd + c5 * yd + (k5 - m5 * w**2) * y + m5 * a5 * wd
    found = results(CH2 + EX2_5)
    assert_same_equation(found["EOM"].value, expected, ydd)
    assert_scalar(found["EOM"], expected)
    assert found.eom.method == "kane"


def test_ex2_5_coriolis_part_of_the_normal_force():
    """The time-dependent part of N at constant omega is the Coriolis term -2 m omega y'."""
    n = results(CH2 + EX2_5)["N"].value
    assert equal(sp.diff(n, yd), -2 * m5 * w)


def test_ex2_6_newton_equals_zero():
    text = (PROBLEMS / CH2 / EX2_6).read_text()
    text = text.replace("dot(newton(), P.x) = 0, dot(newton(), P.y) = 0, "
                        "dot(newton(), P.z) = 0", "newton() = 0")
    found = dynsym.derive(dynsym.parse(text), simplify=False)
    assert_vector(found["F_I"], [0, 4 * m6 * R6 * w2**2, -4 * m6 * g6])
