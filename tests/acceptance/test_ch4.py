"""Seed Chapter 4: the worked examples' answers, derived by dynsym from their problem files.

Expected values are the catalogue's verified answers (``../shared/seed/catalog/seed_ch4_5.md``
in the workplace; copied here as formulas). Where the notes misprint, the verified value is
used and the test says so. Equations of motion are compared by the accelerations they give.
"""

from __future__ import annotations

import pytest
from sympy import cos, pi, sin, sqrt

import dynsym

from .answers import (PROBLEMS, assert_catalogue, assert_matrix, assert_same_equation,
                      assert_scalar, assert_vector, c, chapter_case, equal, q, results,
                      solved_for)

CH4 = "ch4/"
EX4_6 = "ex4_06_pendulum_on_cart_by_angular_momentum.dyn"
EX4_7 = "ex4_07_spring_lever_system.dyn"
EX4_8 = "ex4_08_elastic_mechanism_on_rotating_platform.dyn"


case = chapter_case("ch4")


th, thd, thdd = q("theta")
s, co = sin(th), cos(th)
# Ex 4.6: the cart's travel q and the carriage's turn beta are prescribed; w1 = beta'
qc, qcd, qcdd = q("q")
beta, w1, w1d = q("beta")
m, l, g, T = c("m", "l", "g", "T")
# Ex 4.7
KT = c("K_T")
# Ex 4.8
K, a, w = c("K", "a", "omega")

CASES = [
    # 4.6 (a) A fixed: (e)
    case(EX4_6, "thetadd_a", -g / l * s),
    # (b) about the hinge A: (x)
    case(EX4_6, "thetadd_b", -g / l * s - qcdd / l * co),
    # (b) about the fixed point O, with the tension: (u) as M_O - H_O' = 0
    case(EX4_6, "M_O_b", (T * qc * co - m * g * qc - m * g * l * s)
         - (m * l**2 * thdd + m * l * qcdd * co + m * qc * l * thdd * s
            + m * qc * l * thd**2 * co)),
    # (c) at beta = 0: the k row of (ff)
    case(EX4_6, "thetadd_c", -(-l * w1**2 * s * co + qcdd * co + g * s) / l),
    # (bb), in the carriage axes
    case(EX4_6, "h_A", [m * l**2 * w1 * s * co, m * l**2 * w1 * s**2, m * l**2 * thd]),
    # the right sides of (ee)
    case(EX4_6, "rhs_ee", [m * l**2 * (w1d * s * co + 2 * w1 * thd * co**2),
                           m * l**2 * (w1d * s**2 + 2 * w1 * thd * s * co),
                           m * l**2 * thdd - m * l**2 * w1**2 * s * co + qcdd * m * l * co]),
    # the out-of-plane force, which the notes leave out (at beta = 0; in general it also
    # carries m q'' sin(beta))
    case(EX4_6, "N_z", -m * l * (w1d * s + 2 * w1 * thd * co) + m * qcdd * sin(beta)),
    case(EX4_6, "ee_j", 0),
    # 4.7 spring-lever system
    case(EX4_7, "H_O", [0, 0, 3 * m * l**2 * thd]),
    case(EX4_7, "C", -m * g * l / (2 * m * g * l + KT)),
    # 4.8 elastic mechanism on a rotating platform
    case(EX4_8, "h_A", [-m * l**2 * thd / 3, -m * l**2 * w * sin(2 * th) / 6,
                        m * l**2 * w * s**2 / 3]),
    case(EX4_8, "a_A", [0, -a * w**2, 0]),
    case(EX4_8, "C", a * w**2 / (2 * K * l / m - g - 2 * l * w**2 / 3)),
    # (s), with the notes' own (l) for M_z: sin(2 theta), not the printed cos(2 theta)
    case(EX4_8, "M_b", [0, -m * l**2 * w * thd * (1 + cos(2 * th)) / 3,
                        m * l**2 * w * thd * sin(2 * th) / 3]),
]


@pytest.mark.parametrize("path, name, expected", CASES)
def test_catalogue_answer(path, name, expected):
    assert_catalogue(path, name, expected)


# ---- 4.6 pendulum on a cart ----------------------------------------------------------------
def test_ex4_6_equation_of_motion_in_general():
    """The k-equation at any carriage angle: its q'' term carries cos(beta)."""
    found = results(CH4 + EX4_6)
    expected = l * thdd - l * w1**2 * s * co + qcdd * cos(beta) * co + g * s
    assert_same_equation(found["EOM"].value, expected, thdd)
    assert found.eom.method == "kane"


def test_ex4_6_steady_state_corrects_the_notes():
    """theta' = theta'' = 0 at a constant rate: w1^2 = (q'' cos + g sin)/(l sin cos). The
    notes' (hh), w1^2 = (q'' cos + g)/(l sin), does not satisfy the equation."""
    steady = results(CH4 + EX4_6)["steady"].value
    w1c = c("w1")
    assert equal(solved_for(steady, qcdd), l * w1c**2 * s - g * s / co)
    corrected = steady.subs(w1c, sqrt((qcdd * co + g * s) / (l * s * co)))
    printed = steady.subs(w1c, sqrt((qcdd * co + g) / (l * s)))
    assert equal(corrected, 0)
    assert not equal(printed, 0)


FUNCTION_VALUES_REASON = ("the operating point of linearize/natural_frequencies ignores the "
                          "instant's values of prescribed functions (q'' = 0, beta = 0, "
                          "beta' = 0): eom/linearize.py operating_point keeps only symbols")


def test_ex4_6_small_angle_frequency_of_case_a():
    """(f): Omega = sqrt(g/l) about theta = 0 with the cart and carriage at rest, and the
    period 2 pi sqrt(l/g)."""
    found = results(CH4 + EX4_6)
    assert_scalar(found["W_a"], sqrt(g / l))
    assert_scalar(found["T_a"], 2 * pi * sqrt(l / g))


def test_ex4_6_small_angle_equation_of_case_b():
    """(y): theta'' + (g/l) theta = -q''/l, with beta = beta' = 0 at the operating point."""
    lin = results(CH4 + EX4_6)["lin_b"].value
    assert equal(solved_for(lin, thdd), -g / l * th - qcdd / l)


def test_ex4_6_out_of_plane_force_from_both_rows():
    """The i and j rows of (ee) are proportional; both together fix Nz."""
    model = (PROBLEMS / CH4 / EX4_6).read_text().split("\nfind EOM")[0]   # no queries
    text = model + (
        "\ninstant S2\n"
        "solve Nz at S2: dot(euler(P, A), C.x) = 0, dot(euler(P, A), C.y) = 0\n"
        "find N_z2 = Nz at S2\n")
    found = dynsym.derive(dynsym.parse(text), simplify=False)
    assert_scalar(found["N_z2"],
                  -m * l * (w1d * s + 2 * w1 * thd * co) + m * qcdd * sin(beta))


# ---- 4.7 spring-lever system ---------------------------------------------------------------
def test_ex4_7_equation_of_motion():
    """Corrected (b): 3 m l^2 theta'' + m g l (2 sin + cos) + K_T theta = 0."""
    found = results(CH4 + EX4_7)
    assert_same_equation(found["EOM"].value,
                         3 * m * l**2 * thdd + m * g * l * (2 * s + co) + KT * th, thdd)


def test_ex4_7_linearised_equation_and_frequency():
    """Corrected (d) and (f): theta'' + (2 g/(3 l) + K_T/(3 m l^2)) theta = -g/(3 l); the
    notes' Omega^2 = g/(3 l) + K_T/(3 m l^2) drops the 2."""
    found = results(CH4 + EX4_7)
    omega2 = 2 * g / (3 * l) + KT / (3 * m * l**2)
    assert equal(solved_for(found["lin"].value, thdd), -omega2 * th - g / (3 * l))
    assert_scalar(found["Omega"], sqrt(omega2))
    assert_scalar(found["f"], sqrt(omega2) / (2 * pi))
    assert_matrix(found["Omegas"], [[sqrt(omega2)]])
    assert not equal(found["Omega"].value, sqrt(g / (3 * l) + KT / (3 * m * l**2)))
    # the pieces: M0 theta'' + K0 theta = -R0
    k0, m0, r0 = (found[n].matrix[0][0] for n in ("K0", "M0", "R0"))
    assert equal(k0 / m0, omega2)
    assert equal(-r0 / k0, -m * g * l / (2 * m * g * l + KT))


GROUND_REACTION_REASON = ("moment()/euler() of the whole system also count the torsion "
                          "spring's reaction couple on the Newtonian frame N (the ground), "
                          "so the spring's -K_T theta cancels out of M_O")


def test_ex4_7_moment_about_O():
    """The left side of (a): -m g l sin - m g (l sin + l cos) - K_T theta, along k."""
    assert_vector(results(CH4 + EX4_7)["M_O"],
                  [0, 0, -m * g * l * s - m * g * (l * s + l * co) - KT * th])


def test_ex4_7_euler_about_O_vanishes_along_the_motion():
    """M_O - H_O' = 0 is the equation of motion: the same theta'' as eom(theta)."""
    found = results(CH4 + EX4_7)
    assert_same_equation(found["euler_O"].value, found["EOM"].value, thdd)


# ---- 4.8 elastic mechanism on a rotating platform -------------------------------------------
def test_ex4_8_equation_of_motion():
    """The i row of (l): -m g l sin/2 + K l^2 sin cos = -m l^2 theta''/3
    + m l^2 w^2 sin(2 theta)/6 + m l a w^2 cos/2."""
    found = results(CH4 + EX4_8)
    expected = (-m * g * l * s / 2 + K * l**2 * s * co) - (
        -m * l**2 * thdd / 3 + m * l**2 * w**2 * sin(2 * th) / 6 + m * l * a * w**2 * co / 2)
    assert_same_equation(found["EOM"].value, expected, thdd)
    assert_same_equation(found["row_i"].value, expected, thdd)


def test_ex4_8_linearised_equation_frequency_and_stability():
    """(m), (o) and (r): stable about theta = 0 when K > m w^2/3 + m g/(2 l)."""
    found = results(CH4 + EX4_8)
    expected = (m * l**2 * thdd / 3 + (K * l**2 - m * g * l / 2 - m * l**2 * w**2 / 3) * th
                - m * l * a * w**2 / 2)
    assert_same_equation(found["lin"].value, expected, thdd)
    assert_scalar(found["Omega"], sqrt(3 * K / m - w**2 - 3 * g / (2 * l)))
    k_critical = m * w**2 / 3 + m * g / (2 * l)
    assert_scalar(found["K_critical"], k_critical)
    k0 = found["K0"].matrix[0][0]
    assert equal(k0, l**2 * (K - k_critical))          # K0 > 0 exactly when K > K_critical
