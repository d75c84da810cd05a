"""Seed Chapter 3, closed-form answers: work and potentials (3.2, 3.3, 3.5), work-energy
(3.1, 3.7) and Rayleigh's method (3.8), derived by dynsym from their problem files and
compared with the catalogue's verified answers (``seed_ch2_3.md``)."""

from __future__ import annotations

import pytest
import sympy as sp

from .answers import assert_matrix, assert_scalar, c, equal, q, results

EX3_2 = "ch3/ex3_02_conservative_force_systems.dyn"
EX3_3 = "ch3/ex3_03_potential_energy_of_springs_weights_gravitation.dyn"
EX3_5 = "ch3/ex3_05_work_done_by_gravity.dyn"

x, _, _ = q("x")
y, _, _ = q("y")
z, _, _ = q("z")
r, _, _ = q("r")
C1 = c("C1")


@pytest.mark.parametrize("name, expected", [
    ("phi", x**2 * y + x * y - y**3 / 3 + C1),
    ("V", -x**2 * y - x * y + y**3 / 3),
    ("W_OA", 0), ("W_AB", 9), ("W_BO", -9), ("W", 0),
])
def test_conservative_force_3_2(name, expected):
    assert_scalar(results(EX3_2)[name], expected)


def test_conservative_force_curl_is_zero_3_2():
    assert_matrix(results(EX3_2)["curl_F"], [[0, 0], [0, 0]])


K, W, G, m1, m2, me, m, re = c("K", "W", "G", "m1", "m2", "me", "m", "re")


@pytest.mark.parametrize("name, expected", [
    ("V_spring", K * x**2 / 2), ("phi_spring", -K * x**2 / 2),
    ("V_weight", W * z), ("phi_weight", -W * z),
    ("V_gravitation", -G * m1 * m2 / r), ("phi_gravitation", G * m1 * m2 / r),
    ("V_surface", G * me * m * (1 / re - 1 / r)),
])
def test_potentials_3_3(name, expected):
    assert_scalar(results(EX3_3)[name], expected)


def test_potential_at_the_surface_is_about_g0_m_z_3_3():
    """V = G me m z/(re (re + z)) at the height z = r - re, and V/z -> g0 m at z = 0."""
    h = sp.Symbol("h", positive=True)
    frozen = {r: re + h}
    V = results(EX3_3)["V_surface"].value.subs(frozen)
    assert equal(V, G * me * m * h / (re * (re + h)))
    assert equal(sp.limit(V / h, h, 0), G * me / re**2 * m)


def test_work_of_gravity_is_weight_times_drop_3_5():
    found = results(EX3_5)
    assert sp.Matrix(found["curl_gravity"].matrix).is_zero_matrix
    assert equal(found["Wk"].value, found["W_dh"].value)
    g, mm1, mm2, mm3 = c("g", "m1", "m2", "m3")
    heights = [c(n) for n in ("c1", "c2", "c3", "f1", "f2", "f3")]
    zc1 = sum(mi * hi for mi, hi in zip((mm1, mm2, mm3), heights[:3])) / (mm1 + mm2 + mm3)
    zc2 = sum(mi * hi for mi, hi in zip((mm1, mm2, mm3), heights[3:])) / (mm1 + mm2 + mm3)
    assert equal(found["Wk"].value, -(mm1 + mm2 + mm3) * g * (zc2 - zc1))


EX3_1 = "ch3/ex3_01_crate_stopped_by_bumper.dyn"
EX3_7 = "ch3/ex3_07_hammer_stamping_mechanism.dyn"
EX3_8 = "ch3/ex3_08_vibrating_beam.dyn"


@pytest.mark.parametrize("name, printed, relative", [
    ("k_design", 9180, 1e-3),   # the notes' rounded intermediates; exact 9172.3 (0.08 %)
    ("v_C", 31.9, 0.05 / 31.9),
    ("N_C", 1340, 5 / 1340),
    ("W_weight", 5500, 5 / 5500),
    ("W_friction", -910, 5 / 910),
    ("N_ramp", 228, 0.5 / 228),
])
def test_crate_stopped_by_bumper_3_1(name, printed, relative):
    value = float(results(EX3_1)[name].value)
    assert abs(value - printed) <= relative * abs(printed)


def test_crate_unrounded_values_3_1():
    """The catalogue's unrounded work-energy values: k = 9172.3, vC = 31.894, N = 1339.2."""
    found = results(EX3_1)
    for name, exact in (("k_design", 9172.3), ("v_C", 31.894), ("N_C", 1339.2)):
        assert abs(float(found[name].value) - exact) < 0.06


th, thd, _ = q("theta")
m, l, g, k = c("m", "l", "g", "k")


@pytest.mark.parametrize("name, expected", [
    ("T", 7 * m * l**2 * thd**2 / 6),
    ("Wk", 5 * m * g * l / 2 + sp.pi**2 * k / 8),
    ("thetad", -sp.sqrt(15 * g * l / 7 + 3 * sp.pi**2 * k / (28 * m)) / l),    # falling
    ("v", sp.sqrt(15 * g * l / 7 + 3 * sp.pi**2 * k / (28 * m))),
])
def test_hammer_stamping_mechanism_3_7(name, expected):
    assert_scalar(results(EX3_7)[name], expected)


a, ad, _ = q("a")
M, EI, kb, b = c("M", "EI", "k", "b")
lb = c("l")


def test_vibrating_beam_rayleigh_3_8():
    found = results(EX3_8)
    assert_scalar(found["T"], M * ad**2 * (b**2 + 4 * b / sp.pi + sp.Rational(1, 2)) / 2)
    assert_scalar(found["V_beam"], EI / 2 * (lb / 2) * (sp.pi / lb)**4 * a**2)
    assert_scalar(found["V_springs"], kb * b**2 * a**2 / 2)
    w2 = (EI * (sp.pi / lb)**4 * (lb / 2) + kb * b**2) / (M * (sp.Rational(1, 2) + 4 * b / sp.pi
                                                                 + b**2))
    assert equal(found["w"].value**2, w2)
    # a rigid beam on the springs as the heave dominates: w^2 -> k/M
    assert equal(sp.limit(found["w"].value**2, [s for s in found["w"].value.free_symbols
                                                 if s.name == "b"][0], sp.oo), kb / M)
