"""Seed Examples 2.3, 2.4 and 3.4: small oscillations about rest and about a loaded
equilibrium, with a massless coordinate (catalogue: seed_ch2_3.md)."""

from __future__ import annotations

import pytest
import sympy as sp
from sympy import cos, pi, sin, sqrt

from .answers import assert_scalar, c, equal, q, results, t

EX23 = "ch2/ex2_03_crane_locking_mechanism.dyn"
EX24 = "ch2/ex2_04_external_force_on_crane_locking_mechanism.dyn"
EX34 = "ch3/ex3_04_natural_frequency_of_mathematical_pendulum.dyn"

m, g, L, k, F0, w = c("m", "g", "L", "k", "F0", "w")
qq, qd, qdd = q("q")
th, thd, thdd = q("theta")
Omega2 = g / (L + m * g / k)


@pytest.mark.parametrize("name, expected", [
    ("Omega", sqrt(Omega2)),
    ("f", sqrt(Omega2) / (2 * pi)),
    ("T", 2 * pi / sqrt(Omega2)),
    ("f_rigid", sqrt(g / L) / (2 * pi)),
    ("q_small", m * g * th / k),
])
def test_crane_locking_mechanism(name, expected):
    assert_scalar(results(EX23)[name], expected)


def test_crane_nonlinear_equations_h_i():
    found = results(EX23)
    eq_q, eq_th = found["eq_q"].value, found["eq_theta"].value
    # (h) q'' + L th'' cos - L th'^2 sin + k q/m = 0 and (i) q'' cos + L th'' + g sin = 0,
    # each up to a constant factor
    assert equal(eq_q / m, qdd + L * thdd * cos(th) - L * thd**2 * sin(th) + k / m * qq)
    assert equal(eq_th / (m * L), qdd * cos(th) + L * thdd + g * sin(th))


def test_crane_mass_matrix_is_singular_at_rest():
    m0 = sp.Matrix(results(EX23)["M0"].matrix)
    assert equal(m0.det(), 0)
    assert equal(m0[0, 1], m * L)


def test_crane_small_motion_is_harmonic_at_omega():
    """theta = th0 cos(Omega t) + thd0/Omega sin(Omega t) solves the reduced equation."""
    reduced = results(EX24)["reduced"].value.subs(F0, 0)
    th0, thd0 = sp.symbols("th0 thd0")
    W = sqrt(Omega2)
    trial = th0 * cos(W * t) + thd0 / W * sin(W * t)
    residual = reduced.subs({thdd: trial.diff(t, 2)}).subs({th: trial})
    assert equal(residual, 0)


@pytest.mark.parametrize("name, expected", [
    ("Omega", sqrt(Omega2)),
    ("q_small", (m * g * th + F0 * sin(w * t)) / k),
    ("A_amp", w**2 * F0 / (k * g * (1 - w**2 / Omega2))),
])
def test_external_force_on_crane(name, expected):
    assert_scalar(results(EX24)[name], expected)


def test_external_force_reduced_equation_f():
    """(f): theta'' + Omega^2 theta = E sin(w t), E = w^2 F0/(k (L + m g/k)), up to a factor."""
    reduced = results(EX24)["reduced"].value
    E = w**2 * F0 / (k * (L + m * g / k))
    factor = sp.diff(reduced, thdd)
    assert equal(reduced / factor, thdd + Omega2 * th - E * sin(w * t))


M34, g34, l34, C34, k34, th0 = c("m", "g", "l", "C", "k", "theta0")


@pytest.mark.parametrize("name, expected", [
    ("preload_moment", M34 * g34 * l34 * cos(th0)),                    # (h) F0 C = W l cos
    ("p", sqrt((k34 * C34**2 + M34 * g34 * l34 * sin(th0)) / (M34 * l34**2))),
])
def test_pendulum_natural_frequency(name, expected):
    assert_scalar(results(EX34)[name], expected)


def test_pendulum_potential_curvature():
    """V = k C^2 alpha^2/2 + W l sin(theta0) alpha^2/2: its second derivative."""
    v2 = results(EX34)["V2"].matrix[0][0]
    assert equal(v2, k34 * C34**2 + M34 * g34 * l34 * sin(th0))
