"""Seed Chapter 1: every worked example's answer, derived by dynsym from its problem file.

Expected values are the catalogue's verified answers (``../shared/seed/catalog/seed_ch1.md``
in the workplace; copied here as formulas). Where the notes misprint, the verified value is
used and the case says so.
"""

from __future__ import annotations

import pytest
import sympy as sp
from sympy import cos, pi, sin, sqrt

from .answers import assert_catalogue, assert_vector, c, chapter_case, q, results, t

CH1 = "ch1/"


case = chapter_case("ch1")


theta, thetadot, thetaddot = q("theta")
phi, phidot, phiddot = q("phi")
beta, betadot, betaddot = q("beta")
alpha, alphadot, alphaddot = q("alpha")

# Ex 1.2 / 1.8: Omega = beta', the motor axis e_phi = (i + j)/sqrt(2)
r2 = sqrt(2)
# Ex 1.5
A, K, bb = c("A", "K", "beta")
tI = pi / (2 * bb)
# Ex 1.7
a7, b7, W = c("a", "b", "Omega", positive=True)      # as the problem declares them
# Ex 1.9/1.10
rho = c("rho")
# Ex 1.11a
a11, l11, w11 = c("a", "l", "omega")
# Ex 1.13/1.14
l13, v13, a13 = c("l", "v", "a")
r16 = c("r")

CASES = [
    # 1.2 motor on platform: w_m and w_m' at the instant, and the symbolic form (e)
    case("ex1_02_motor_on_platform.dyn", "w_m", [3 / r2, 3 / r2, 5]),
    case("ex1_02_motor_on_platform.dyn", "wdot_m", [-9 / r2, 21 / r2, 10]),
    case("ex1_02_motor_on_platform.dyn", "wdot_m_symbolic",
         [(phiddot - phidot * betadot) / r2, (phiddot + phidot * betadot) / r2, betaddot]),
    # 1.3 radius of curvature (exact values of the catalogue; the notes round them)
    case("ex1_03_radius_of_curvature.dyn", "v", [3, 6, -2]),
    case("ex1_03_radius_of_curvature.dyn", "a", [4, 6, -10]),
    case("ex1_03_radius_of_curvature.dyn", "e_t", [3 / 7, 6 / 7, -2 / 7]),
    case("ex1_03_radius_of_curvature.dyn", "a_n",
         [sp.Rational(-8, 49), sp.Rational(-114, 49), sp.Rational(-354, 49)]),
    case("ex1_03_radius_of_curvature.dyn", "rho", 343 / sqrt(2824)),
    # 1.4 Scotch yoke
    case("ex1_04_circular_to_rectilinear_mechanism.dyn", "x_Q",
         c("r") * cos(c("omega") * t) + c("l")),
    case("ex1_04_circular_to_rectilinear_mechanism.dyn", "v_Q",
         [-c("r") * c("omega") * sin(c("omega") * t), 0, 0]),
    case("ex1_04_circular_to_rectilinear_mechanism.dyn", "a_Q",
         [-c("r") * c("omega") ** 2 * cos(c("omega") * t), 0, 0]),
    case("ex1_04_circular_to_rectilinear_mechanism.dyn", "T", 2 * pi / c("omega")),
    case("ex1_04_circular_to_rectilinear_mechanism.dyn", "shm", 0),
    # 1.5 oscillating particle in a groove
    case("ex1_05_oscillating_particle_in_groove.dyn", "v",
         [A * bb * cos(bb * t), A * K * t * sin(bb * t), 0]),
    case("ex1_05_oscillating_particle_in_groove.dyn", "a",
         [-(bb**2 + K**2 * t**2) * A * sin(bb * t),
          K * A * (sin(bb * t) + 2 * bb * t * cos(bb * t)), 0]),
    case("ex1_05_oscillating_particle_in_groove.dyn", "v_I", [0, pi * A * K / (2 * bb), 0]),
    case("ex1_05_oscillating_particle_in_groove.dyn", "a_I",
         [-A * (bb**2 + pi**2 * K**2 / (4 * bb**2)), K * A, 0]),
    case("ex1_05_oscillating_particle_in_groove.dyn", "theta_I", pi**2 * K / (8 * bb**2)),
    case("ex1_05_oscillating_particle_in_groove.dyn", "rho",
         A / (1 + 4 * bb**4 / (pi**2 * K**2))),
    case("ex1_05_oscillating_particle_in_groove.dyn", "e_n", [-1, 0, 0]),
    # 1.6 slotted guide (the notes' Eq. (e) has a sign slip; the printed answers are right)
    case("ex1_06_slotted_guide.dyn", "v", [-3, 3 * sqrt(3), 0]),
    case("ex1_06_slotted_guide.dyn", "a", [0, -36, 0]),
    case("ex1_06_slotted_guide.dyn", "sdot", 6),
    case("ex1_06_slotted_guide.dyn", "a_n", 18),
    # 1.7 helical path, four ways
    case("ex1_07_helical_path.dyn", "v",
         [-a7 * W * sin(W * t), a7 * W * cos(W * t), b7]),
    case("ex1_07_helical_path.dyn", "a",
         [-a7 * W**2 * cos(W * t), -a7 * W**2 * sin(W * t), 0]),
    case("ex1_07_helical_path.dyn", "speed", sqrt(a7**2 * W**2 + b7**2)),
    case("ex1_07_helical_path.dyn", "accel", a7 * W**2),
    case("ex1_07_helical_path.dyn", "v_cyl", [0, a7 * W, b7]),
    case("ex1_07_helical_path.dyn", "a_cyl", [-a7 * W**2, 0, 0]),
    case("ex1_07_helical_path.dyn", "sdot", sqrt(a7**2 * W**2 + b7**2)),
    case("ex1_07_helical_path.dyn", "sddot", 0),
    case("ex1_07_helical_path.dyn", "rho", (a7**2 * W**2 + b7**2) / (a7 * W**2)),
    case("ex1_07_helical_path.dyn", "e_n", [-cos(W * t), -sin(W * t), 0]),
    case("ex1_07_helical_path.dyn", "r", sqrt(a7**2 + b7**2 * t**2)),
    case("ex1_07_helical_path.dyn", "phidot", -a7 * b7 / (a7**2 + b7**2 * t**2)),
    # 1.8 by rotating frames
    case("ex1_08_motor_on_platform_2.dyn", "wdot_platform",
         [(phiddot - phidot * betadot) / r2, (phiddot + phidot * betadot) / r2, betaddot]),
    case("ex1_08_motor_on_platform_2.dyn", "w_motor",
         [phidot, betadot * sin(phi), betadot * cos(phi)]),
    case("ex1_08_motor_on_platform_2.dyn", "wdot_motor",
         [phiddot, betaddot * sin(phi) + phidot * betadot * cos(phi),
          betaddot * cos(phi) - phidot * betadot * sin(phi)]),
    case("ex1_08_motor_on_platform_2.dyn", "wdot_motor_0", [phiddot, phidot * betadot, betaddot]),
    case("ex1_08_motor_on_platform_2.dyn", "wdot_ground", [-9 / r2, 21 / r2, 10]),
    case("ex1_08_motor_on_platform_2.dyn", "same_body", [0, 0, 0]),
    # 1.9 and 1.10 particle on a rotating platform
    case("ex1_09_particle_relative_to_rotating_platform.dyn", "v",
         [0, rho * (thetadot + phidot), 0]),
    case("ex1_09_particle_relative_to_rotating_platform.dyn", "a",
         [-rho * (thetadot + phidot) ** 2, 0, 0]),
    case("ex1_09_particle_relative_to_rotating_platform.dyn", "v_transport",
         [0, rho * (thetadot + phidot), 0]),
    case("ex1_09_particle_relative_to_rotating_platform.dyn", "a_transport",
         [-rho * (thetadot + phidot) ** 2, 0, 0]),
    case("ex1_10_particle_on_platform_rotating_frame.dyn", "v",
         [0, rho * (thetadot + phidot), 0]),
    case("ex1_10_particle_on_platform_rotating_frame.dyn", "a",
         [-rho * (thetadot + phidot) ** 2, 0, 0]),
    # 1.11a pendulum on a circular platform, by both origins
    *[case("ex1_11a_pendulum_on_circular_platform.dyn", name,
           [-2 * w11 * l11 * thetadot * cos(theta),
            -w11**2 * (a11 + l11 * sin(theta)) + l11 * thetaddot * cos(theta)
            - l11 * thetadot**2 * sin(theta),
            l11 * thetaddot * sin(theta) + l11 * thetadot**2 * cos(theta)])
      for name in ("a", "a_origin_O", "a_origin_Q")],
    *[case("ex1_11a_pendulum_on_circular_platform.dyn", name,
           [-w11 * (a11 + l11 * sin(theta)), l11 * thetadot * cos(theta),
            l11 * thetadot * sin(theta)])
      for name in ("v", "v_origin_Q")],
    # 1.11b cutting tool: the notes are ~1% off; these are the verified exact values
    case("ex1_11b_cutting_tool_mechanism.dyn", "omega_OD", [0, 0, sp.Rational(850, 169)]),
    case("ex1_11b_cutting_tool_mechanism.dyn", "omegadot_OD",
         [0, 0, sp.Rational(3500, 28561)]),
    case("ex1_11b_cutting_tool_mechanism.dyn", "rhodot_r", sp.Rational(-350, 13)),
    case("ex1_11b_cutting_tool_mechanism.dyn", "rhoddot_r", sp.Rational(-714000, 2197)),
    case("ex1_11b_cutting_tool_mechanism.dyn", "v_P", [-50, 50, 0]),
    case("ex1_11b_cutting_tool_mechanism.dyn", "a_P", [-500, -500, 0]),
    # 1.13 and 1.14 slewing gun turret
    case("ex1_13_projectile_from_slewing_gun_turret.dyn", "w", [alphadot, 0, betadot]),
    case("ex1_13_projectile_from_slewing_gun_turret.dyn", "wdot",
         [alphaddot, alphadot * betadot, betaddot]),
    *[case(file, name,
           [-l13 * betadot * cos(alpha),
            v13 * cos(alpha) - l13 * alphadot * sin(alpha),
            v13 * sin(alpha) + l13 * alphadot * cos(alpha)])
      for file, name in (("ex1_13_projectile_from_slewing_gun_turret.dyn", "v_P"),
                         ("ex1_14_projectile_from_slewing_gun_turret_2.dyn", "v0"))],
    *[case(file, name,
           [2 * l13 * alphadot * betadot * sin(alpha) - l13 * betaddot * cos(alpha)
            - 2 * v13 * betadot * cos(alpha),
            -(l13 * betadot**2 * cos(alpha) + l13 * alphadot**2 * cos(alpha)
              + l13 * alphaddot * sin(alpha) + 2 * v13 * alphadot * sin(alpha)
              - a13 * cos(alpha)),
            l13 * alphaddot * cos(alpha) + 2 * v13 * alphadot * cos(alpha)
            - l13 * alphadot**2 * sin(alpha) + a13 * sin(alpha)])
      for file, name in (("ex1_13_projectile_from_slewing_gun_turret.dyn", "a_P"),
                         ("ex1_13_projectile_from_slewing_gun_turret.dyn", "a_P_terms"),
                         ("ex1_14_projectile_from_slewing_gun_turret_2.dyn", "a0"))],
    case("ex1_14_projectile_from_slewing_gun_turret_2.dyn", "v1",
         [0, v13 * cos(alpha) - l13 * alphadot * sin(alpha),
          v13 * sin(alpha) + l13 * alphadot * cos(alpha)]),
    case("ex1_14_projectile_from_slewing_gun_turret_2.dyn", "a1",
         [0, a13 * cos(alpha) - l13 * alphaddot * sin(alpha) - l13 * alphadot**2 * cos(alpha)
          - 2 * v13 * alphadot * sin(alpha),
          a13 * sin(alpha) + l13 * alphaddot * cos(alpha) - l13 * alphadot**2 * sin(alpha)
          + 2 * v13 * alphadot * cos(alpha)]),
    # 1.15 projectile with Coriolis effects, first order in omega_e (the notes' x = -5120 ft
    # is an arithmetic slip: the verified value is -4 omega_e z0'^3/(3 g^2) = -2524.2 ft)
    case("ex1_15_projectile_with_coriolis_effects.dyn", "t_land",
         2 * 3000 / sp.Rational("32.2")),
    case("ex1_15_projectile_with_coriolis_effects.dyn", "y_land",
         4000 * 2 * 3000 / sp.Rational("32.2")),
    case("ex1_15_projectile_with_coriolis_effects.dyn", "x_land",
         -4 * sp.Rational("7.27e-5") * 3000**3 / (3 * sp.Rational("32.2") ** 2)),
    # 1.16 gears (the notes' omega_B = +240 k in case (b) has the wrong sign)
    case("ex1_16_instantaneous_center_of_gears.dyn", "v_D_a", [0, 120 * r16, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "ic_B_a", [3 * r16, 0, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "v_F_a", [0, 240 * r16, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "omega_A_a", [0, 0, 240]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "omega_B_a", [0, 0, -120]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "v_E_b", [0, -120 * r16, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "ic_B_b", [5 * r16 / 2, 0, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "omega_B_b", [0, 0, -240]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "v_F_b", [0, 360 * r16, 0]),
    case("ex1_16_instantaneous_center_of_gears.dyn", "omega_A_b", [0, 0, 360]),
    # 1.17 crank (exact values; the notes truncate a_P to -48.3)
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "v_B", [12, -9, 0]),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "omega_BP",
         [0, 0, 3 * sqrt(21) / 14]),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "v_P",
         [12 + 6 * sqrt(21) / 7, 0, 0]),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "q1", 10 * sqrt(21) / 3),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "q2", 4 + 8 * sqrt(21) / 3),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "a_B", [-47, -21, 0]),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "a_P",
         [-47 - 29 * sqrt(21) / 98, 0, 0]),
    case("ex1_17_instantaneous_center_of_crank_mechanism.dyn", "omegadot_BP",
         [0, 0, 20 * sqrt(21) / 49]),
]


@pytest.mark.parametrize("path, name, expected", CASES)
def test_catalogue_answer(path, name, expected):
    assert_catalogue(path, name, expected)


def test_second_derivative_of_a_vector_identity():
    """Ex 1.1: A'' = A'' e_A + 2 w_A x (A' e_A) + w_A' x A + w_A x (w_A x A), for a frame
    known by its angular velocity and for a general 1-2-3 body orientation."""
    found = results(CH1 + "ex1_01_second_derivative_of_vector.dyn")
    assert_vector(found["A_ddot"], found["elongation_rotation"].components)
    assert_vector(found["U_ddot"], found["U_terms"].components)
    # the textbook identity written out with plain matrices, w_A = (w1, w2, w3) in E
    from dynsym.model.symbols import coordinate, derivative
    mag = coordinate("A")
    w = sp.Matrix([coordinate(n) for n in ("w1", "w2", "w3")])
    e = sp.Matrix([1, 0, 0])
    wdot = w.diff(t)
    expected = (derivative(mag, 2) * e + 2 * derivative(mag, 1) * w.cross(e)
                + mag * wdot.cross(e) + mag * w.cross(w.cross(e)))
    assert_vector(found["A_ddot"], list(expected))


def test_helix_in_spherical_coordinates_is_the_cartesian_motion():
    """Ex 1.7: Eqs. 1.28 and 1.30 in e_r, e_phi, e_theta give the Cartesian v and a."""
    found = results(CH1 + "ex1_07_helical_path.dyn")
    r = sqrt(a7**2 + b7**2 * t**2)
    ph = sp.atan(a7 / (b7 * t))
    th = W * t
    rd, phd = r.diff(t), ph.diff(t)
    thd = th.diff(t)
    assert_vector(found["v_sph"], [rd, r * phd, r * thd * sin(ph)])
    rdd, phdd = rd.diff(t), phd.diff(t)
    assert_vector(found["a_sph"], [
        rdd - r * phd**2 - r * thd**2 * sin(ph) ** 2,
        r * phdd + 2 * rd * phd - r * thd**2 * sin(ph) * cos(ph),
        2 * rd * thd * sin(ph) + 2 * r * phd * thd * cos(ph)])


def test_slotted_guide_picks_the_root_moving_left():
    """Ex 1.6: two roots theta' = +-3; "moving to the left" selects +3."""
    solved = results(CH1 + "ex1_06_slotted_guide.dyn").solutions[0]
    values = dict(solved.values)
    assert values[thetadot] == 3
    assert sp.simplify(values[thetaddot] + 9 * sqrt(3)) == 0


def test_decomposition_terms_are_labelled():
    """Ex 1.10: the five terms of the relative acceleration, each by its name."""
    a = results(CH1 + "ex1_10_particle_on_platform_rotating_frame.dyn")["a"]
    terms = {term.name: term.components for term in a.terms}
    assert list(terms) == ["transport", "euler", "centripetal", "relative", "coriolis"]
    assert_vector(a, [-rho * (thetadot + phidot) ** 2, 0, 0])
    from .answers import equal
    assert equal(terms["coriolis"][0], -2 * rho * thetadot * phidot)
    assert equal(terms["centripetal"][0], -rho * thetadot**2)
    assert equal(terms["relative"][0], -rho * phidot**2)


def test_coriolis_projectile_lands_2524_ft_west():
    """Ex 1.15: x = -2524.2 ft (the notes print -5120 ft), t = 186.34 s, y = 745,342 ft."""
    found = results(CH1 + "ex1_15_projectile_with_coriolis_effects.dyn")
    assert abs(float(found["x_land"].value) + 2524.2) < 0.05
    assert abs(float(found["t_land"].value) - 186.34) < 0.01
    assert abs(float(found["y_land"].value) - 745342) < 1


def test_coriolis_relative_equations_of_motion_are_eq_1_80():
    """Ex 1.15 / Eqs. 1.80: the relative equations of motion of the projectile."""
    eom = results(CH1 + "ex1_15_projectile_with_coriolis_effects.dyn").eom
    x, xd, _ = q("x")
    y, yd, _ = q("y")
    z, zd, _ = q("z")
    w, lam, g, R = c("omega_e", "lambda", "g", "R")
    expected = [2 * w * (yd * sin(lam) - zd * cos(lam)) + x * w**2,
                -2 * w * xd * sin(lam) - R * w**2 * sin(lam) * cos(lam)
                - w**2 * sin(lam) * (z * cos(lam) - y * sin(lam)),
                -g + 2 * w * xd * cos(lam) + R * w**2 * cos(lam) ** 2
                + w**2 * cos(lam) * (z * cos(lam) - y * sin(lam))]
    from .answers import equal
    for got, want in zip(eom.accelerations(), expected):
        assert equal(got, want)
