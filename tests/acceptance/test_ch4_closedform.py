"""Seed Chapter 4, closed-form answers: impulse and convolution (4.1, 4.2), Fourier series
(4.3), momentum and impacts (4.4, 4.5, 4.9, 4.10) and the large-amplitude period of 4.6
(Table 4.1), derived by dynsym from their problem files and compared with the catalogue's
verified answers (``seed_ch4_5.md``)."""

from __future__ import annotations

import pytest
from sympy import acos, cos, elliptic_k, pi, sec, sin, sqrt

from .answers import assert_scalar, c, equal, q, results, t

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


EX4_4 = "ch4/ex4_04_linear_momentum_of_man_and_boat.dyn"
EX4_5 = "ch4/ex4_05_impacting_cars.dyn"
EX4_9 = "ch4/ex4_09_astronauts_walking_in_spinning_space_station.dyn"
EX4_10 = "ch4/ex4_10_projectile_striking_pendulum.dyn"


def _number(path, name):
    return float(results(path)[name].value)


def test_man_and_boat_4_4():
    assert abs(_number(EX4_4, "x_boat") + 9.6) < 1e-9       # -mm/(mm + mB) x_m/B
    assert abs(_number(EX4_4, "x_c") - 3.2) < 1e-9          # the mass centre from the man


@pytest.mark.parametrize("name, printed, tolerance", [
    ("v2_after", 25.4, 0.05), ("v1_after", 34, 0.05),
    ("v1_before", 17, 0.05),
    ("v2_before", 40.2, 0.1),        # from the notes' rounded 29.5 and 25.4; exact 40.12
    ("restitution", 0.1, 0.005),     # (29.5 - 25.4)/40.2; exact 0.1024
])
def test_impacting_cars_4_5(name, printed, tolerance):
    assert abs(_number(EX4_5, name) - printed) <= tolerance


def test_impacting_cars_unrounded_4_5():
    assert abs(_number(EX4_5, "v2_before") - 40.12) < 0.005
    assert abs(_number(EX4_5, "restitution") - 0.1024) < 5e-5


M, mm, r, w0, v_r, th = c("M", "m", "r", "w0", "v_r", "th")
_, phid, _ = q("phi")


def test_astronauts_4_9():
    found = results(EX4_9)
    assert_scalar(found["H_0"], (M * r**2 + 2 * mm * r**2) * w0)
    # (c), with the station's rate phi' = w_f
    assert_scalar(found["H_c"], M * r**2 * phid + sqrt(2) * mm * r * v_r
                  + mm * r**2 * phid * sec(th)**2)
    assert_scalar(found["w_f"], ((M * r**2 + 2 * mm * r**2) * w0 - sqrt(2) * mm * r * v_r)
                  / (M * r**2 + mm * r**2 * sec(th)**2))


m_b, v = c("m_b", "v")


@pytest.mark.parametrize("name, expected", [
    ("w", 4 * m_b * v / (5 * (10 * m + m_b) * l)),
    ("H_before", 4 * l * m_b * v / 5), ("H_after", 4 * l * m_b * v / 5),
    ("theta_max", acos(1 - 8 * m_b**2 * v**2 / (25 * (9 * m + m_b) * (10 * m + m_b) * g * l))),
])
def test_projectile_striking_pendulum_4_10(name, expected):
    assert_scalar(results(EX4_10)[name], expected)


def test_projectile_striking_pendulum_h_form_4_10():
    """(h): theta_max = acos(1 - (10 m + m_b) l w^2/(2 (9 m + m_b) g))."""
    w = 4 * m_b * v / (5 * (10 * m + m_b) * l)
    assert_scalar(results(EX4_10)["theta_max"],
                  acos(1 - (10 * m + m_b) * l * w**2 / (2 * (9 * m + m_b) * g)))


EX4_1 = "ch4/ex4_01_displacement_under_transient_force.dyn"
EX4_2 = "ch4/ex4_02_spring_mass_under_transient_force.dyn"
EX4_3 = "ch4/ex4_03_fourier_series_of_forcing_function.dyn"

F0, T = c("F0", "T")


def _at_times(expr, cases, numbers):
    """``expr`` against the expected expressions at the times ``t = fraction*T``."""
    for fraction, expected in cases:
        values = {**numbers, "t": fraction * numbers["T"]}
        got, want = (e.subs({s: values[s.name] for s in e.free_symbols})
                     for e in (expr, expected))
        assert abs(float(got) - float(want)) < 1e-9 * (1 + abs(float(want))), fraction


def test_transient_force_on_a_free_particle_4_1():
    found = results(EX4_1)
    assert_scalar(found["g"], t / m)
    assert_scalar(found["h"], t**2 / (2 * m))
    for name, expected in (("v_half", F0 * T / (4 * m)), ("v_end", F0 * T / (2 * m)),
                           ("x_half", F0 * T**2 / (24 * m)), ("x_end", F0 * T**2 / (4 * m))):
        assert_scalar(found[name], expected)
    t1 = t - T / 2
    _at_times(found["X"].value, [
        (0.3, F0 * t**3 / (3 * m * T)),                                       # [0, T/2]
        (0.8, F0 / m * (t1**2 / 2 + T * t1 / 4 - t1**3 / (3 * T) + T**2 / 24)),  # [T/2, T]
        (1.4, F0 * T / (2 * m) * (t - T / 2)), (3.7, F0 * T / (2 * m) * (t - T / 2)),
    ], {"F0": 1.3, "m": 0.7, "T": 1.9})


def test_spring_mass_under_transient_force_4_2():
    k, a1, a2, xbar = c("k", "alpha1", "alpha2", "xbar")
    wn = sqrt(k / m)
    found = results(EX4_2)
    assert_scalar(found["g"], sin(wn * t) / (m * wn))
    before = a1 / k * (t - sin(wn * t) / wn)                                  # (k)
    after = before - a2 / k * ((t - T) - sin(wn * (t - T)) / wn)              # (l)
    _at_times(found["X"].value, [(0.4, xbar * cos(wn * t) + before),          # (n)
                                 (0.9, xbar * cos(wn * t) + before),
                                 (1.6, xbar * cos(wn * t) + after),            # (o)
                                 (4.2, xbar * cos(wn * t) + after)],
              {"m": 0.8, "k": 2.3, "alpha1": 1.1, "alpha2": 0.6, "T": 1.7, "xbar": 0.4})


def test_fourier_series_of_triangle_wave_4_3():
    n = c("n")
    found = results(EX4_3)
    assert_scalar(found["a0"], F0 / 2)
    assert_scalar(found["b_n"], 0)
    a_n = found["a_n"].value
    assert equal(a_n, 2 * F0 * (1 - (-1)**n) / (n**2 * pi**2))
    odd, even = (a_n.subs({s: v for s in a_n.free_symbols if s.name == "n"}) for v in (3, 4))
    assert equal(odd, 4 * F0 / (9 * pi**2)) and equal(even, 0)
    # the partial sum reproduces the wave (200 terms: 1e-3 at the corner t = 0, where the
    # error falls as 1/N, far better between corners)
    numbers = {"F0": 1.0, "p": 1.0}
    terms = [a_n.subs({s: (j if s.name == "n" else numbers[s.name]) for s in a_n.free_symbols})
             for j in range(1, 201)]
    for time, wave in ((0.25, 0.75), (1.5, 0.5), (0.0, 1.0)):
        partial = 0.5 + sum(float(a) * float(cos(j * pi * time)) for j, a in
                            enumerate(terms, start=1))
        assert abs(partial - wave) < (1.2e-3 if time == 0.0 else 1e-4)
