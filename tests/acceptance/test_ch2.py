"""Seed Chapter 2: the worked examples' answers, derived by dynsym from their problem files.

Expected values are the catalogue's verified answers (``../shared/seed/catalog/seed_ch2_3.md``
in the workplace; copied here as formulas).
"""

from __future__ import annotations

import pytest
import sympy as sp
from sympy import cos, pi, sin, sqrt

import dynsym

from .answers import (PROBLEMS, assert_catalogue, assert_same_equation, assert_scalar,
                      assert_vector, c, chapter_case, equal, q, results, t)

CH2 = "ch2/"
EX2_3 = "ex2_03_crane_locking_mechanism.dyn"
EX2_4 = "ex2_04_external_force_on_crane_locking_mechanism.dyn"
EX2_5 = "ex2_05_mass_on_spring_in_rotating_viscous_slot.dyn"
EX2_6 = "ex2_06_force_on_weather_vane_shaft.dyn"


case = chapter_case("ch2")


# Ex 2.3, 2.4: small oscillations about rest and about a loaded equilibrium, with a massless
# coordinate
m3, g3, L3, k3, F0, w4 = c("m", "g", "L", "k", "F0", "w")
q3, qd3, qdd3 = q("q")
th3, thd3, thdd3 = q("theta")
Omega2 = g3 / (L3 + m3 * g3 / k3)
# Ex 2.5: omega is a prescribed function of time
y, yd, ydd = q("y")
w, wd, _ = q("omega")
m5, a5, k5, c5 = c("m", "a", "k", "c")
# Ex 2.6
m6, g6, R6, r6, w1, w2 = c("m", "g", "R", "r", "w1", "w2")
W = w1 + w2

CASES = [
    # 2.3 the crane's locking mechanism: natural frequency, period, the static deflection
    case(EX2_3, "Omega", sqrt(Omega2)),
    case(EX2_3, "f", sqrt(Omega2) / (2 * pi)),
    case(EX2_3, "T", 2 * pi / sqrt(Omega2)),
    case(EX2_3, "f_rigid", sqrt(g3 / L3) / (2 * pi)),
    case(EX2_3, "q_small", m3 * g3 * th3 / k3),
    # 2.4 the same under an external force F0 sin(w t)
    case(EX2_4, "Omega", sqrt(Omega2)),
    case(EX2_4, "q_small", (m3 * g3 * th3 + F0 * sin(w4 * t)) / k3),
    case(EX2_4, "A_amp", w4**2 * F0 / (k3 * g3 * (1 - w4**2 / Omega2))),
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
    assert_catalogue(path, name, expected)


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


def test_ex2_3_nonlinear_equations_h_i():
    found = results(CH2 + EX2_3)
    eq_q, eq_th = found["eq_q"].value, found["eq_theta"].value
    # (h) q'' + L th'' cos - L th'^2 sin + k q/m = 0 and (i) q'' cos + L th'' + g sin = 0,
    # each up to a constant factor
    assert equal(eq_q / m3, qdd3 + L3 * thdd3 * cos(th3) - L3 * thd3**2 * sin(th3)
                 + k3 / m3 * q3)
    assert equal(eq_th / (m3 * L3), qdd3 * cos(th3) + L3 * thdd3 + g3 * sin(th3))


def test_ex2_3_mass_matrix_is_singular_at_rest():
    m0 = sp.Matrix(results(CH2 + EX2_3)["M0"].matrix)
    assert equal(m0.det(), 0)
    assert equal(m0[0, 1], m3 * L3)


def test_ex2_4_small_motion_is_harmonic_at_omega():
    """theta = th0 cos(Omega t) + thd0/Omega sin(Omega t) solves the reduced equation."""
    reduced = results(CH2 + EX2_4)["reduced"].value.subs(F0, 0)
    th0, thd0 = sp.symbols("th0 thd0")
    W = sqrt(Omega2)
    trial = th0 * cos(W * t) + thd0 / W * sin(W * t)
    residual = reduced.subs({thdd3: trial.diff(t, 2)}).subs({th3: trial})
    assert equal(residual, 0)


def test_ex2_4_reduced_equation_f():
    """(f): theta'' + Omega^2 theta = E sin(w t), E = w^2 F0/(k (L + m g/k)), up to a factor."""
    reduced = results(CH2 + EX2_4)["reduced"].value
    E = w4**2 * F0 / (k3 * (L3 + m3 * g3 / k3))
    factor = sp.diff(reduced, thdd3)
    assert equal(reduced / factor, thdd3 + Omega2 * th3 - E * sin(w4 * t))
