"""Seed Chapter 3: the worked examples' answers, derived by dynsym from their problem files.

Expected values are the catalogue's verified answers (``../shared/seed/catalog/seed_ch2_3.md``
in the workplace; copied here as formulas).
"""

from __future__ import annotations

import pytest
from sympy import cos, sin, sqrt

from .answers import assert_catalogue, c, chapter_case, equal, q, results

CH3 = "ch3/"
EX3_4 = "ex3_04_natural_frequency_of_mathematical_pendulum.dyn"
EX3_6 = "ex3_06_energy_of_cart_on_circular_platform.dyn"


case = chapter_case("ch3")


# Ex 3.4
m4, g4, l4, C4, k4, th0 = c("m", "g", "l", "C", "k", "theta0")
# Ex 3.6
qq, qd, _ = q("q")
th, thd, _ = q("theta")
m1, m2, l, w = c("m1", "m2", "l", "omega")
T_36 = (m1 / 2 * (w**2 * qq**2 + qd**2)
        + m2 / 2 * (qq**2 * w**2 + 2 * w**2 * qq * l * sin(th) + w**2 * l**2 * sin(th)**2
                    + qd**2 + 2 * qd * l * thd * cos(th) + l**2 * thd**2))
# (i), the form about the hinge A, as printed
T_36_A = ((m1 + m2) / 2 * (w**2 * qq**2 + qd**2)
          + m2 / 2 * (w**2 * l**2 * sin(th)**2 + l**2 * thd**2)
          + (m1 + m2) * (w**2 * qq * l * m2 / (m1 + m2) * sin(th)
                         + qd * thd * l * m2 / (m1 + m2) * cos(th)))

CASES = [
    # 3.4 the pendulum held by a torsion spring: the preload (h), F0 C = W l cos(theta0),
    # and the natural frequency
    case(EX3_4, "preload_moment", m4 * g4 * l4 * cos(th0)),
    case(EX3_4, "p", sqrt((k4 * C4**2 + m4 * g4 * l4 * sin(th0)) / (m4 * l4**2))),
    # 3.6 the velocities (a), (b), (g), (h)
    case(EX3_6, "v1", [-w * qq, qd, 0]),
    case(EX3_6, "v2", [-w * (qq + l * sin(th)), qd + l * thd * cos(th), l * thd * sin(th)]),
    case(EX3_6, "rhodot2", [-w * l * sin(th), l * thd * cos(th), l * thd * sin(th)]),
    case(EX3_6, "rhodot_c", [-w * l * m2 / (m1 + m2) * sin(th),
                             thd * l * m2 / (m1 + m2) * cos(th),
                             thd * l * m2 / (m1 + m2) * sin(th)]),
    # the kinetic energy (d), three ways: Eq. 3.46, Eq. 3.53 about A, Eq. 3.54 about C
    case(EX3_6, "T", T_36),
    case(EX3_6, "T_1", T_36),
    case(EX3_6, "T_A", T_36),
    case(EX3_6, "T_A", T_36_A),
    case(EX3_6, "T_C", T_36),
]


@pytest.mark.parametrize("path, name, expected", CASES)
def test_catalogue_answer(path, name, expected):
    assert_catalogue(path, name, expected)


def test_ex3_4_potential_curvature():
    """V = k C^2 alpha^2/2 + W l sin(theta0) alpha^2/2: its second derivative."""
    v2 = results(CH3 + EX3_4)["V2"].matrix[0][0]
    assert equal(v2, k4 * C4**2 + m4 * g4 * l4 * sin(th0))
