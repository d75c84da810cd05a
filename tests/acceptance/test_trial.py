"""Problems written as a user would, none from the catalogue (``tests/acceptance/trial/``),
each checked against an independent value: the equations of motion against
sympy.physics.mechanics' KanesMethod on the same model at random states over signed
ranges (bodies with inertia, a gyroscope in a turning gimbal, a ball rolling on a turning
table: nonholonomic), closed forms by hand (an impact, a banked curve, the critical speed
of a bead on a turning parabola) and the ball's known motion (its centre circles at
2/7 of the table's rate).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (
    Point,
    ReferenceFrame,
    RigidBody,
    dynamicsymbols,
    inertia,
)

from dynsym.model.symbols import t

from .answers import equal
from .mechanics import kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial"))
_derived, _agree = TRIAL.derived, TRIAL.agree


def test_double_pendulum_of_bodies_agrees_with_sympy_mechanics():
    q1, q2 = dynamicsymbols("q1 q2")
    m1, m2, a1, a2, l1, I1, I2, g = sp.symbols("m1 m2 a1 a2 l1 I1 I2 g")
    N = ReferenceFrame("N")
    A, B = N.orientnew("A", "Axis", [q1, N.z]), N.orientnew("B", "Axis", [q2, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    G1, E = O.locatenew("G1", -a1 * A.y), O.locatenew("E", -l1 * A.y)
    G2 = E.locatenew("G2", -a2 * B.y)
    G1.v2pt_theory(O, N, A), E.v2pt_theory(O, N, A), G2.v2pt_theory(E, N, B)
    bodies = [RigidBody("b1", G1, A, m1, (inertia(A, 0, 0, I1), G1)),
              RigidBody("b2", G2, B, m2, (inertia(B, 0, 0, I2), G2))]
    loads = [(G1, -m1 * g * N.y), (G2, -m2 * g * N.y)]
    _agree("double_pendulum_bodies", kane([q1, q2], bodies, loads, N))


def test_gyroscope_on_a_turntable_agrees_with_sympy_mechanics():
    beta, psi = dynamicsymbols("beta psi")
    Omega, A_, C, m, K = sp.symbols("Omega A C m K")
    N = ReferenceFrame("N")
    T = N.orientnew("T", "Axis", [Omega * t, N.z])
    G = T.orientnew("G", "Axis", [beta, T.x])
    R = G.orientnew("R", "Axis", [psi, G.z])
    O = Point("O")
    O.set_vel(N, 0)
    rotor = RigidBody("rotor", O, R, m, (inertia(R, A_, A_, C), O))
    loads = [(G, -K * beta * G.x), (T, K * beta * G.x)]
    _agree("gyro_on_turntable", kane([beta, psi], [rotor], loads, N),
           signed_constants={"Omega"})


def test_ball_rolling_on_a_turning_table_agrees_with_sympy_mechanics():
    """Nonholonomic: the contact moves with the table, v_C = W k x r_C."""
    x, y, a, b, c = dynamicsymbols("x y a b c")
    m, r, W = sp.symbols("m r W")
    N, D = ReferenceFrame("N"), ReferenceFrame("D")
    D.orient_body_fixed(N, (a, b, c), "xyz")
    O = Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", x * N.x + y * N.y + r * N.z)
    G.set_vel(N, G.pos_from(O).dt(N))
    C = G.locatenew("C", -r * N.z)
    C.v2pt_theory(G, N, D)
    ball = RigidBody("ball", G, D, m, (inertia(D, *[2 * m * r**2 / 5] * 3), G))
    constraints = [C.vel(N).dot(N.x) + W * y, C.vel(N).dot(N.y) - W * x]
    _agree("ball_on_turntable", kane([x, y, a, b, c], [ball], [], N, dependent=[x, a],
                                      constraints=constraints), signed_constants={"W"})


def test_ball_on_a_turning_table_circles_at_two_sevenths_of_its_rate():
    model, _ = _derived("ball_on_turntable")
    run = model.simulate(3.0, {"m": 1, "r": 0.1, "W": 2}, samples=301)
    names = list(run.names)
    vx, vy = (run.y[:, names.index(n)] for n in ("x'", "y'"))
    heading = np.unwrap(np.arctan2(vy, vx))
    assert np.polyfit(run.t, heading, 1)[0] == pytest.approx(2 * 2 / 7, rel=1e-6)
    assert np.ptp(np.hypot(vx, vy)) < 1e-6                     # at constant speed


def test_impact_with_restitution_by_hand():
    _, results = _derived("collision")
    m1, m2, e, u = sp.symbols("m1 m2 e u")
    assert equal(results["v1"].value, (m1 - e * m2) * u / (m1 + m2))
    assert equal(results["v2"].value, (1 + e) * m1 * u / (m1 + m2))
    assert equal(results["dT"].value, -(1 - e**2) * m1 * m2 * u**2 / (2 * (m1 + m2)))


def test_banked_curve_reactions_by_hand():
    _, results = _derived("banked_curve")
    m, g, alpha, v, Rt = sp.symbols("m g alpha v Rt")
    assert equal(results["N_reaction"].value, m * g * sp.cos(alpha)
                 + m * v**2 / Rt * sp.sin(alpha))
    assert equal(results["friction"].value, m * g * sp.sin(alpha)
                 - m * v**2 / Rt * sp.cos(alpha))


@pytest.mark.parametrize("answer, correct", [
    ("A*beta'' + C*Omega*sin(beta)*psi' + K*beta - (A - C)*Omega^2*sin(beta)*cos(beta) = 0",
     True),
    ("A*beta'' - C*Omega*sin(beta)*psi' + K*beta - (A - C)*Omega^2*sin(beta)*cos(beta) = 0",
     False),                                       # the gyroscopic term's sign
    (("A*beta'' + C*abs(Omega)*sin(beta)*psi' + K*beta - (A - C)*Omega^2*sin(beta)"
      "*cos(beta) = 0"), False),                   # right for Omega > 0 only
])
def test_the_gyroscope_s_equation_is_checked(answer, correct):
    verdict = TRIAL.verdict("gyro_on_turntable", "EOM_beta", answer)
    assert verdict.correct is correct, verdict.feedback


def test_a_sleeping_top_is_steady_above_its_critical_spin():
    """Upright and spinning at w3 (Euler angles xyz): steady above
    C w3 = sqrt(4 (A + m h^2) m g h), the one crossing of a sweep; neutral there (a
    conservative system's eigenvalues are imaginary)."""
    from dynsym.linear.sweep import ParameterStudy
    model, _ = _derived("sleeping_top")
    given = {"m": 1.0, "h": 0.1, "A": 0.002, "C": 0.004}
    values = {**dict(model.instant("sleeping").values),
              **{model.constant(k).symbol: v for k, v in given.items()}}
    study = ParameterStudy(model, values, model.constant("w3").symbol)
    sweep = study.sweep(np.linspace(40, 70, 7))
    (crossing,) = sweep.crossings
    m, h, A, C, g = (*given.values(), 9.81)
    assert crossing.value == pytest.approx(np.sqrt(4 * (A + m * h**2) * m * g * h) / C,
                                           rel=1e-7)
    assert crossing.oscillatory and crossing.stabilizing
    assert sweep.statuses[-1] == "neutral"
