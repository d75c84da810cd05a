"""A third round of problems written as a user would (``tests/acceptance/trial3/``), none
from the catalogue nor the earlier rounds, each checked against an independent value:
sympy.physics.mechanics' Kane equations of the same model at random signed states, closed
forms and eigenvalues worked by hand, and the checker's verdicts on a student's answers
(right, a sign error, a wrong factor, an equivalent form written differently).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, Point, ReferenceFrame, RigidBody,
                                     dynamicsymbols, inertia)

import dynsym
from dynsym.model.symbols import t

from .answers import equal
from .mechanics import driven_pendulum, kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial3"))


def _linear(name: str, instant: str, **given):
    """The linear model at the instant, the named constants given."""
    from dynsym.eom.reduction import linear_model
    model, _ = TRIAL.derived(name)
    values = {**dict(model.instant(instant).values),
              **{model.constant(k).symbol: v for k, v in given.items()}}
    return linear_model(model, values)


def test_bead_on_a_turning_hoop_agrees_with_sympy_mechanics():
    theta = dynamicsymbols("theta")
    m, R, g, Omega = sp.symbols("m R g Omega")
    N = ReferenceFrame("N")
    H = N.orientnew("H", "Axis", [Omega * t, N.z])
    A = H.orientnew("A", "Axis", [theta, H.x])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", -R * A.z)
    P.set_vel(N, P.pos_from(O).dt(N))
    TRIAL.agree("bead_on_hoop", kane([theta], [Particle("p", P, m)], [(P, -m * g * N.z)], N),
                signed_constants={"Omega"})


@pytest.mark.parametrize("Omega", [2.0, -4.0, 5.0])
def test_bead_on_a_hoop_bottom_loses_stability_at_the_root_of_g_over_r(Omega):
    """theta'' = (Omega^2 cos(theta) - g/R) sin(theta): lambda^2 = Omega^2 - g/R at the
    bottom; about cos(theta) = g/(R Omega^2), lambda^2 = -Omega^2 sin(theta)^2."""
    R, g = 0.7, 9.81
    bottom = _linear("bead_on_hoop", "bottom", m=1.0, R=R, Omega=Omega).eigenvalues()
    expected = np.sqrt(complex(Omega**2 - g / R))
    assert np.abs(np.sort_complex(bottom) - np.sort_complex([-expected, expected])).max() < 1e-9
    if Omega**2 > g / R:
        off = _linear("bead_on_hoop", "off", m=1.0, R=R, Omega=Omega).eigenvalues()
        rate = abs(Omega) * np.sqrt(1 - (g / (R * Omega**2))**2)
        np.testing.assert_allclose(np.sort(off.imag), [-rate, rate], atol=1e-9)
        np.testing.assert_allclose(off.real, 0, atol=1e-9)


def test_pendulum_on_a_driven_support_agrees_with_sympy_mechanics():
    """The support x = a cos(w t): explicit time in the equations."""
    TRIAL.agree("driven_pendulum", driven_pendulum("x"), signed_constants={"a", "w"})


def test_pendulum_on_a_driven_support_is_not_said_to_conserve_its_energy():
    """The support feeds energy in: the balance checked is power's, never T + V's."""
    model, _ = TRIAL.derived("driven_pendulum")
    run = model.simulate(5.0, {"m": 1.0, "l": 1.0, "a": 0.1, "w": 3.0}, samples=1001)
    assert run.balance == "power-h", run.balance
    assert run.balance_error < 1e-6


def test_reaction_wheel_pendulum_agrees_with_sympy_mechanics():
    theta, phi = dynamicsymbols("theta phi")
    m, l, mw, J, g, T = sp.symbols("m l mw J g T")
    N = ReferenceFrame("N")
    R = N.orientnew("R", "Axis", [theta, N.z])
    W = R.orientnew("W", "Axis", [phi, R.z])
    O = Point("O")
    O.set_vel(N, 0)
    G, E = O.locatenew("G", l / 2 * R.y), O.locatenew("E", l * R.y)
    G.v2pt_theory(O, N, R), E.v2pt_theory(O, N, R)
    bodies = [RigidBody("rod", G, R, m, (inertia(R, m * l**2 / 12, 0, m * l**2 / 12), G)),
              RigidBody("wheel", E, W, mw, (inertia(W, 0, 0, J), E))]
    loads = [(G, -m * g * N.y), (E, -mw * g * N.y), (W, T * N.z), (R, -T * N.z)]
    TRIAL.agree("reaction_wheel", kane([theta, phi], bodies, loads, N),
                signed_constants={"T"})


def test_reaction_wheel_linear_model_by_hand():
    """About the top: theta'' = (g (m/2 + mw) l theta - T)/(l^2 (m/3 + mw)) and
    phi'' = T/J - theta''."""
    m, l, mw, J, g = 1.0, 0.8, 0.5, 0.02, 9.81
    linear = _linear("reaction_wheel", "up", m=m, l=l, mw=mw, J=J)
    body = l**2 * (m / 3 + mw)
    assert linear.states == ("theta", "phi", "theta'", "phi'") and linear.inputs == ("T",)
    np.testing.assert_allclose(linear.matrix[2:], [[g * l * (m / 2 + mw) / body, 0, 0, 0],
                                                   [-g * l * (m / 2 + mw) / body, 0, 0, 0]])
    np.testing.assert_allclose(linear.B[2:, 0], [-1 / body, 1 / J + 1 / body])
    np.testing.assert_allclose(linear.B[:2], 0)


def test_ladder_leaves_the_wall_at_two_thirds_of_its_starting_cosine():
    """Released from rest at th0: theta'^2 = 3 g (cos(th0) - cos(theta))/(2 l); the wall's
    push Nw = 3/4 m g sin(theta) (3 cos(theta) - 2 cos(th0)), the floor's
    Nf = m g (1 + 9 cos^2 - 6 cos cos(th0))/4."""
    model, results = TRIAL.derived("ladder")
    m, th0 = model.constant("m").symbol, model.constant("th0").symbol
    theta = model.coordinates[0].function
    g = sp.Rational(981, 100)
    c = sp.cos(theta)
    assert equal(results["wall"].value,
                 sp.Rational(3, 4) * m * g * sp.sin(theta) * (3 * c - 2 * sp.cos(th0)))
    assert equal(results["floor"].value, m * g * (1 + 9 * c**2 - 6 * c * sp.cos(th0)) / 4)


def test_crank_slider_piston_acceleration_by_hand():
    """x = r cos(q) + sqrt(L^2 - r^2 sin(q)^2) at a steady crank rate w."""
    model, results = TRIAL.derived("crank_slider")
    phi, w = model.coordinates[1].function, model.constant("w").symbol
    r, L, q = 0.1, 0.4, np.pi / 3
    angle = np.arcsin(r * np.sin(q) / L)
    Q = sp.Symbol("Q")
    x = r * sp.cos(Q) + sp.sqrt(L**2 - r**2 * sp.sin(Q)**2)
    for rate in (1.7, -3.0):
        at = {phi: angle, w: rate}
        assert float(results["aP"].value.xreplace(at)) == pytest.approx(
            float(x.diff(Q, 2).subs(Q, q)) * rate**2, rel=1e-10)
        assert float(results["vP"].value.xreplace(at)) == pytest.approx(
            float(x.diff(Q).subs(Q, q)) * rate, rel=1e-10)


def test_satellite_pitch_frequency_by_hand():
    """I3 theta'' = -3 n^2 (I2 - I1) sin(theta) cos(theta): p = |n| sqrt(3 (I2 - I1)/I3)."""
    model, results = TRIAL.derived("satellite_pitch")
    n, I1, I2, I3 = (model.constant(k).symbol for k in ("n", "I1", "I2", "I3"))
    assert equal(results["p"].value, sp.Abs(n) * sp.sqrt(3 * (I2 - I1) / I3))


def test_rod_striking_the_ground_by_hand():
    """J = m (1 + e) v/(1 + 3 cos^2), theta' = -3 (1 + e) v cos/(l (1 + 3 cos^2)), the
    loss (1 - e^2) m v^2/(2 (1 + 3 cos^2))."""
    model, results = TRIAL.derived("rod_strikes_ground")
    m, l, th0, v, e = (model.constant(k).symbol for k in ("m", "l", "th0", "v", "e"))
    d = 1 + 3 * sp.cos(th0)**2
    assert equal(results["w"].value, -3 * (1 + e) * v * sp.cos(th0) / (l * d))
    assert equal(results["vG"].value, -v + (1 + e) * v / d)
    assert results["vx"].value == 0
    assert equal(results["dT"].value, -(1 - e**2) * m * v**2 / (2 * d))


def test_conical_pendulum_rate_by_hand():
    model, results = TRIAL.derived("conical_pendulum")
    g, l, th0 = (model.constant(k).symbol for k in ("g", "l", "th0"))
    ((_, rate),) = results.solutions[0].values
    for angle in (0.4, 1.2):
        values = {g: 9.81, l: 0.7, th0: angle}
        assert float(rate.xreplace(values)) == pytest.approx(
            np.sqrt(9.81 / (0.7 * np.cos(angle))), rel=1e-12)


def test_spring_chain_modes_by_hand():
    model, results = TRIAL.derived("spring_chain")
    k, m = model.constant("k").symbol, model.constant("m").symbol
    assert [equal(p, sp.sqrt(c * k / m)) for (p,), c in zip(
        results["ps"].matrix, (2 - sp.sqrt(2), 2, 2 + sp.sqrt(2)))] == [True] * 3
    x1, x2, x3 = (c.function for c in model.coordinates)
    f = sp.Matrix(results.eom.forcing)
    assert sp.expand(f - sp.Matrix([k * (x2 - 2 * x1), k * (x1 - 2 * x2 + x3),
                                    k * (x2 - 2 * x3)])) == sp.zeros(3, 1)


def test_damped_compound_pendulum_is_critically_damped_by_hand():
    """(m l^2/3) theta'' + c theta' + (K + m g l/2) theta = 0: lambda = (-c +- sqrt(c^2 -
    4 I k))/(2 I), one double root at c = 2 sqrt(I k)."""
    m, l, K, g = 1.2, 0.9, 3.0, 9.81
    inertia_, stiffness = m * l**2 / 3, K + m * g * l / 2
    critical = 2 * np.sqrt(inertia_ * stiffness)
    for c in (0.0, 0.5 * critical, 2 * critical):
        eigen = _linear("damped_compound_pendulum", "down", m=m, l=l, K=K, c=c).eigenvalues()
        root = np.sqrt(complex(c**2 - 4 * inertia_ * stiffness))
        expected = (-c + np.array([root, -root])) / (2 * inertia_)
        assert np.abs(np.sort_complex(eigen) - np.sort_complex(expected)).max() < 1e-9


def test_hooke_joint_velocity_ratio_by_hand():
    _, results = TRIAL.derived("hooke_joint")
    beta, q = sp.symbols("beta q")
    assert equal(results["ratio"].value, sp.cos(beta) / (1 - sp.sin(beta)**2 * sp.cos(q)**2))


def test_collar_on_a_turning_rod_with_a_dashpot_by_hand():
    model, results = TRIAL.derived("rod_with_dashpot")
    m, c, Omega = (model.constant(k).symbol for k in ("m", "c", "Omega"))
    r = model.coordinates[0].function
    ((_, push),) = results.solutions[0].values
    assert equal(push, 2 * m * Omega * r.diff(t))
    roots = (-c + sp.sqrt(c**2 + 4 * m**2 * Omega**2) * np.array([1, -1])) / (2 * m)
    assert [equal(a, b) for (a,) in results["lam"].matrix for b in roots].count(True) == 2


def test_a_pendulum_on_a_cart_held_by_a_spring_built_in_python():
    """The Python API: a sympy.physics.mechanics System (a cart M on a spring k, a bob m on
    a rod l from the cart) through dynsym.from_sympy. By hand, about the rest position the
    squared frequencies solve M l w^4 - (k l + (M + m) g) w^2 + k g = 0; the power balance
    holds along the motion (the spring, a force in sympy, does work)."""
    from sympy.physics.mechanics import System
    x, th = dynamicsymbols("x theta")
    M, m, l, k, g = sp.symbols("M m l k g", positive=True)
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [th, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x)
    C.set_vel(N, x.diff(t) * N.x)
    P = C.locatenew("P", -l * A.y)
    P.v2pt_theory(C, N, A)
    system = System(N, O)
    system.add_coordinates(x, th)
    u = dynamicsymbols("u_x u_theta")
    system.add_speeds(*u)
    system.add_kdes(x.diff(t) - u[0], th.diff(t) - u[1])
    system.add_bodies(Particle("cart", C, M), Particle("bob", P, m))
    system.apply_uniform_gravity(-g * N.y)
    system.add_loads((C, -k * x * N.x))
    model = dynsym.from_sympy(system)
    numbers = {"M": 2.0, "m": 0.5, "l": 0.8, "k": 30.0, "g": 9.81}
    rest = {c.function: 0 for c in model.coordinates}
    rest.update({c.function.diff(t): 0 for c in model.coordinates})
    values = {**rest, **{model.constant(n).symbol: v for n, v in numbers.items()}}
    Mv, mv, lv, kv, gv = numbers.values()
    by_hand = np.sort(np.roots([Mv * lv, -(kv * lv + (Mv + mv) * gv), kv * gv]))
    from dynsym.eom.reduction import linear_model
    eigen = linear_model(model, values).eigenvalues()
    np.testing.assert_allclose(np.sort(np.abs(eigen.imag))[::2], np.sqrt(by_hand), rtol=1e-9)
    np.testing.assert_allclose(eigen.real, 0, atol=1e-9)
    run = model.simulate(3.0, numbers, {"x": 0.1, "theta": 0.4, "x'": 0.0, "theta'": 0.0},
                         samples=1001)
    assert run.balance.startswith("power"), run.balance    # the spring is a force in sympy
    assert run.balance_error < 1e-6


@pytest.mark.parametrize("name, result, answer, correct, feedback", [
    ("bead_on_hoop", "EOM",
     "m*R^2*theta'' + m*R*(g - R*Omega^2*cos(theta))*sin(theta) = 0", True, "correct"),
    ("bead_on_hoop", "EOM", "theta'' = Omega^2*sin(2*theta)/2 - g/R*sin(theta)", True,
     "correct"),                                              # another form, another factor
    ("bead_on_hoop", "EOM",
     "m*R^2*theta'' + m*R*(g + R*Omega^2*cos(theta))*sin(theta) = 0", False, "sign"),
    ("bead_on_hoop", "lam", "[sqrt(Omega^2 - g/R), -sqrt(Omega^2 - g/R)]", True, "correct"),
    ("bead_on_hoop", "lam", "[sqrt(Omega^2 - 2*g/R), -sqrt(Omega^2 - 2*g/R)]", False,
     "wrong"),
    ("bead_on_hoop", "lam_off", "[1j*sqrt(Omega^2 - g^2/(R^2*Omega^2)), "
                                "-1j*sqrt(Omega^2 - g^2/(R^2*Omega^2))]", True, "correct"),
    ("spring_chain", "eom_1", "m*x1'' + 2*k*x1 - k*x2 = 0", True, "correct"),  # the textbook's
    ("spring_chain", "eom_1", "m*x1'' + 2*k*x1 + k*x2 = 0", False, "wrong"),
    ("spring_chain", "p1", "2*sqrt(k/m)*sqrt(2 - sqrt(2))", False, "2 times"),
    ("spring_chain", "K", "[[2*k, k, 0], [k, 2*k, k], [0, k, 2*k]]", False, "sign error"),
    ("ladder", "wall", "3/4*m*g*sin(theta)*(3*cos(theta) - 2*cos(th0))", True, "correct"),
    ("ladder", "floor", "m*g/2*(1 + 9*cos(theta)^2 - 6*cos(theta)*cos(th0))", False,
     "2 times"),
    ("ladder", "E", "2/3*m*l^2*theta'^2 + 2*m*g*l*cos(theta)", False, "constant factor"),
])
def test_a_student_s_answers_are_checked(name, result, answer, correct, feedback):
    verdict = TRIAL.verdict(name, result, answer)
    assert verdict.correct is correct, verdict.feedback
    assert feedback in verdict.feedback


def test_a_student_s_typo_is_reported_at_its_column():
    from dynsym.errors import DynsymError
    with pytest.raises(DynsymError) as info:
        TRIAL.verdict("bead_on_hoop", "EOM", "theta'' = (Omega^2*cos(theta) - g/R)*sin(theta")
    message = str(info.value)
    assert "'(' is never closed" in message and "2:" in message and "^" in message


def test_crank_slider_runs_from_its_dead_straight_rod():
    """phi = 0 (the rod along the line) is an ordinary state: the elimination's pivot
    put 1/sin(phi) into the equations and the simulation stopped at t = 0."""
    model, results = TRIAL.derived("crank_slider")
    assert not any(e.has(sp.sin(model.coordinates[1].function) ** -1)
                   for e in results.eom.mass_matrix)
    run = model.simulate(0.5, {"w": 1.0}, samples=11)
    assert run.success, run.message
    assert run.constraint_error < 1e-6


def test_ball_rolling_in_a_bowl_agrees_with_sympy_mechanics():
    """Nonholonomic, in Euler angles (b', c' dependent, as dynsym picks them): the ball's
    point at the contact C = O - R B.z is at rest in N."""
    psi, theta, a, b, c = dynamicsymbols("psi theta a b c")
    m, r, R, g = sp.symbols("m r R g")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [psi, N.z])
    B = A.orientnew("B", "Axis", [theta, A.y])
    D = ReferenceFrame("D")
    D.orient_body_fixed(N, (a, b, c), "xyz")
    O = Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", -(R - r) * B.z)
    G.set_vel(N, G.pos_from(O).dt(N))
    C = G.locatenew("C", -r * B.z)
    C.v2pt_theory(G, N, D)
    ball = RigidBody("ball", G, D, m, (inertia(D, *[2 * m * r**2 / 5] * 3), G))
    constraints = [C.vel(N).dot(B.x), C.vel(N).dot(B.y)]
    TRIAL.agree("ball_in_bowl", kane([psi, theta, a, b, c], [ball], [(G, -m * g * N.z)], N,
                                     dependent=[b, c], constraints=constraints))


def test_collar_with_coulomb_friction_keeps_its_damping_when_linearized():
    """The friction mu |2 m Omega r'| sign(r') is 2 mu m |Omega| r': lambda = -mu |Omega|
    +- |Omega| sqrt(1 + mu^2) (the product rule's sign(0) = 0 dropped the damping)."""
    model, results = TRIAL.derived("rod_with_friction")
    mu, Omega = model.constant("mu").symbol, model.constant("Omega").symbol
    expected = [-mu * sp.Abs(Omega) + s * sp.Abs(Omega) * sp.sqrt(1 + mu**2) for s in (1, -1)]
    assert [equal(a, b) for (a,) in results["lam"].matrix for b in expected].count(True) == 2
    for mu_, Omega_ in ((0.3, 2.0), (0.5, -1.5)):
        eigen = _linear("rod_with_friction", "start", m=1.0, mu=mu_, Omega=Omega_).eigenvalues()
        root = abs(Omega_) * np.sqrt(1 + mu_**2)
        np.testing.assert_allclose(np.sort(eigen.real),
                                   -mu_ * abs(Omega_) + np.array([-root, root]), rtol=1e-9)
