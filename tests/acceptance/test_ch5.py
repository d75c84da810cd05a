"""Seed Chapter 5 and the appendices: rigid-body kinetics and the inertia transfer formulas,
derived by dynsym from the problem files (catalogue: seed_ch4_5.md)."""

from __future__ import annotations

import pytest
import sympy as sp
from sympy import Rational, sqrt

from .answers import assert_scalar, assert_vector, c, equal, results

EX51 = "ch5/ex5_01_force_of_rolling_disc_constrained_by_rod.dyn"
APP = "appendix/appendix_inertia_transfer.dyn"

W, g, r, l, Nr = c("W", "g", "r", "l", "Nr")
n = -Nr * l / r
M, X, Y, Z, s = c("M", "X", "Y", "Z", "s")


@pytest.mark.parametrize("name, expected", [
    ("n", n),                                                          # rolling
    ("H_O", [W * r**2 * n / (2 * g), (W * r**2 / (4 * g) + W * l**2 / g) * Nr, 0]),
    ("M_O", [0, 0, -W * r**2 * n * Nr / (2 * g)]),                     # w x H_O
    ("R_reaction", W * (1 + r * Nr**2 / (2 * g))),
    ("N_rate", sqrt(2 * g / r)),                                       # R = 2 W
], ids=lambda x: x if isinstance(x, str) else "")
def test_rolling_disc_constrained_by_rod(name, expected):
    result = results(EX51)[name]
    (assert_vector if isinstance(expected, list) else assert_scalar)(result, expected)


def _matrix(result):
    assert result.matrix is not None, f"{result.query} is not a matrix"
    return sp.Matrix(result.matrix)


def test_central_inertia_of_a_block():
    expected = sp.diag(M * (Y**2 + Z**2), M * (X**2 + Z**2), M * (X**2 + Y**2)) / 12
    assert all(equal(a, b) for a, b in zip(_matrix(results(APP)["I_G"]), expected))


def test_parallel_axes_C3_C5():
    """About a corner: I_x = I_x' + (b^2 + c^2) M (C.3), I_xy = I_x'y' + a b M (C.5),
    products entered negated."""
    got = _matrix(results(APP)["I_O"])
    a, b, cc = X / 2, Y / 2, Z / 2
    central = sp.diag(M * (Y**2 + Z**2), M * (X**2 + Z**2), M * (X**2 + Y**2)) / 12
    assert equal(got[0, 0], central[0, 0] + (b**2 + cc**2) * M)
    assert equal(got[0, 1], -(a * b * M))
    assert equal(got[1, 2], -(b * cc * M))
    assert equal(got[0, 2], -(a * cc * M))


def test_inclined_axes_D5_is_L_I_LT():
    """The tensor in rotated axes by direct integration of the definitions: each moment is
    sum over the new axis' direction cosines (D.5), checked against L I L^T by hand."""
    found = results(APP)
    central = _matrix(found["I_G"])
    u = sp.Matrix([Rational(3, 5), Rational(4, 5), 0])
    angle = sp.pi / 3
    rot = (sp.cos(angle) * sp.eye(3) + sp.sin(angle) * sp.Matrix(
        [[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        + (1 - sp.cos(angle)) * u * u.T)
    L = rot.T                              # rows: the new axes in the old components
    expected = L * central * L.T
    assert all(equal(a, b) for a, b in zip(_matrix(found["I_R"]), expected))
    # moment about the new x axis, e' . I e' (D.5 written out)
    e = L[0, :].T
    assert equal(_matrix(found["I_R"])[0, 0], (e.T * central * e)[0])


def test_cube_about_its_corner_has_the_body_diagonal_as_an_axis():
    got = _matrix(results(APP)["cube_corner"])
    expected = [M * s**2 / 6, 11 * M * s**2 / 12, 11 * M * s**2 / 12]
    assert all(equal(a, b) for a, b in zip(got, expected))
    axes = _matrix(results(APP)["cube_axes"])
    diagonal = axes[0, :]
    assert all(equal(abs(x), 1 / sqrt(3)) for x in diagonal)
    assert equal((axes * axes.T - sp.eye(3)).norm(), 0)          # orthonormal


# ---- Eqs. 5.43-5.51: a symmetric body in Euler angles -------------------------------------
EQ550 = "ch5/eq5_50_symmetric_body_in_euler_angles.dyn"


def _euler_angles():
    from .answers import q
    return q("psi"), q("theta"), q("phi")


def test_symmetric_body_angular_velocities_5_44_5_46():
    (psi, psid, _), (th, thd, _), (ph, phd, _) = _euler_angles()
    found = results(EQ550)
    assert_vector(found["w_axes"], [thd, psid * sp.sin(th), psid * sp.cos(th)])
    assert_vector(found["w_body"], [thd * sp.cos(ph) + psid * sp.sin(th) * sp.sin(ph),
                                    -thd * sp.sin(ph) + psid * sp.sin(th) * sp.cos(ph),
                                    psid * sp.cos(th) + phd])


def test_symmetric_body_momentum_and_moments_5_50_5_51():
    (psi, psid, psidd), (th, thd, thdd), (ph, phd, phdd) = _euler_angles()
    A, C = c("A", "C")
    spin = psid * sp.cos(th) + phd
    found = results(EQ550)
    assert_vector(found["h"], [A * thd, A * psid * sp.sin(th), C * spin])
    assert_vector(found["M"], [
        A * thdd + C * psid * sp.sin(th) * spin - A * psid**2 * sp.sin(th) * sp.cos(th),
        A * psidd * sp.sin(th) + 2 * A * thd * psid * sp.cos(th) - C * thd * spin,
        C * (psidd * sp.cos(th) - psid * thd * sp.sin(th) + phdd)])
