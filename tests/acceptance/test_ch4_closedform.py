"""Seed Chapter 4, closed-form answers: impulse and convolution (4.1, 4.2), Fourier series
(4.3), momentum and impacts (4.4, 4.5, 4.9, 4.10) and the large-amplitude period of 4.6
(Table 4.1), derived by dynsym from their problem files and compared with the catalogue's
verified answers (``seed_ch4_5.md``)."""

from __future__ import annotations

import pytest
from sympy import elliptic_k, pi, sin, sqrt

from .answers import assert_scalar, c, results

EX4_6B = "ch4/ex4_06b_large_amplitude_pendulum_period.dyn"

m, g, l, theta0 = c("m", "g", "l", "theta0")

#: Table 4.1: theta0 (degrees), K = F(k, pi/2), Te/Ta
TABLE_4_1 = [(10, 1.5738, 1.0019), (20, 1.5828, 1.0076), (30, 1.5981, 1.0174),
             (40, 1.6200, 1.0313), (50, 1.6490, 1.0498), (60, 1.6858, 1.0732),
             (70, 1.7313, 1.1022), (80, 1.7868, 1.1375), (90, 1.8541, 1.1804)]


@pytest.mark.parametrize("name, expected", [
    ("Omega", sqrt(g / l)),
    ("Ta", 2 * pi * sqrt(l / g)),
    ("Te", 4 / sqrt(g / l) * elliptic_k(sin(theta0 / 2)**2)),
])
def test_large_amplitude_period_4_6(name, expected):
    assert_scalar(results(EX4_6B)[name], expected)


@pytest.mark.parametrize("degrees, K, ratio", TABLE_4_1)
def test_table_4_1(degrees, K, ratio):
    """To the table's four decimals; the notes computed Te/Ta from the rounded K (20
    degrees: 1.00767 printed 1.0076) and round K(70) = 1.731245 up, so 1e-4 is allowed."""
    found = results(EX4_6B)
    for name, expected in (("K", K), ("ratio", ratio)):
        value = found[name].value
        angle = {s: degrees * pi / 180 for s in value.free_symbols if s.name == "theta0"}
        assert abs(float(value.subs(angle)) - expected) <= 1e-4
