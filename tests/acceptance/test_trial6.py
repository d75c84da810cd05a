"""A sixth round of problems written as a user would (``tests/acceptance/trial6/``), on what
the earlier rounds touched least: prescribed motion (a support shaken on a time law, a hoop
turned by a motor angle given as a function of t, a spring's end carried round a circle,
a spring whose two ends fly freely), a torsion spring and a viscous damper between two
bodies, linear models with an input (the B matrix of a rotary pendulum and of two rotors)
and about a spinning operating point, the Python API of a researcher (a
sympy.physics.mechanics System brought in with ``from_sympy``), simulation diagnostics (a
stop condition's time, the constraint error and energy drift a run reports) and the work
of non-conservative forces. Each is checked against an independent value:
sympy.physics.mechanics, closed forms worked by hand, scipy's elliptic integral.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import Particle, Point, ReferenceFrame, dynamicsymbols

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import driven_pendulum, kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial6"))


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _simulated(capsys, tmp_path, name, *arguments):
    """``dynsym simulate`` of a problem: its CSV as a record array and its JSON summary."""
    from dynsym.cli import main
    out = tmp_path / f"{name}.csv"
    capsys.readouterr()
    assert main(["simulate", str(TRIAL.path(name)), "-o", str(out), "--no-progress",
                 "--format", "json", *arguments]) == 0
    return np.genfromtxt(out, delimiter=",", names=True), json.loads(capsys.readouterr().out)


def test_shaken_support_agrees_with_sympy_mechanics():
    """Kapitza's pendulum: the support's acceleration -a w^2 cos(w t) N.y adds to g."""
    TRIAL.agree("kapitza", driven_pendulum("y"), signed_constants={"a", "w"})


def test_shaken_support_energy_and_a_sign_wrong_equation():
    model, results = TRIAL.derived("kapitza")
    m, l, a, w = _symbols(model, "m l a w")
    th = model.coordinates[0].function
    assert equal(results["V"].value, sp.Rational(981, 100) * m * (a * sp.cos(w * t)
                                                                  - l * sp.cos(th)))
    right = "m*l^2*theta'' + m*l*(g - a*w^2*cos(w*t))*sin(theta)"
    assert TRIAL.verdict("kapitza", "EOM", right).correct
    wrong = TRIAL.verdict("kapitza", "EOM", right.replace("g - a", "g + a"))
    assert not wrong.correct and "sign" in wrong.feedback


def test_rotors_twisted_against_each_other_by_a_torsion_spring(capsys, tmp_path):
    """``torsion_spring R2, R1: K, q2 - q1``: the twist between two rotors turned from one
    frame (it was refused: 'the angle of a torsion spring is a coordinate'). The twist mode
    s^2 + c s/mu + K/mu = 0 with mu = J1 J2/(J1 + J2), the rigid mode 0, 0; B = [0, 0,
    1/J1, 0]."""
    model, results = TRIAL.derived("torsion_rotors")
    J1, J2, K, c = _symbols(model, "J1 J2 K c")
    q1, q2 = (q.function for q in model.coordinates)
    assert equal(results["V"].value, K * (q2 - q1) ** 2 / 2)
    mu = J1 * J2 / (J1 + J2)
    s = sp.Symbol("s")
    expected = sp.Poly(s**2 * (s**2 + c / mu * s + K / mu), s)
    found = sp.Poly(sp.prod(s - e for e in sp.Matrix(results["lam"].matrix)), s)
    sample = {J1: 0.7, J2: 1.9, K: 3.1, c: 0.4}
    assert np.allclose([float(x.subs(sample)) for x in found.all_coeffs()],
                       [float(x.subs(sample)) for x in expected.all_coeffs()])
    assert list(sp.Matrix(results["B"].matrix)) == [0, 0, 1 / J1, 0]
    # the same equations by Newton-Euler's couples about the joint axis
    from dynsym.queries.derive import derive
    newton = derive(model, method="newton").eom
    assert sp.expand(newton.mass_matrix.LUsolve(newton.forcing)
                     - results.eom.mass_matrix.LUsolve(results.eom.forcing)) == sp.zeros(2, 1)
    # undamped and unforced the energy is kept, as well as the summary says
    data, summary = _simulated(capsys, tmp_path, "torsion_rotors", "--set", "J1=1", "--set", "J2=2",
                         "--set", "K=3", "--set", "c=0", "--set", "T=0", "--t-end", "5")
    energy = (data["q1_1"] ** 2 + 2 * data["q2_1"] ** 2 + 3 * (data["q2"] - data["q1"]) ** 2) / 2
    assert np.ptp(energy) < 1e-6 * energy[0]
    assert summary["balance_error"] == pytest.approx(np.ptp(energy) / energy[0], rel=0.05)


def test_hoop_turned_by_a_motor_angle_given_as_a_function_of_time():
    """theta'' = (phi'^2 cos(theta) - g/R) sin(theta) with phi(t) prescribed; a cos for a
    sin in the kinetic energy is named as the wrong term."""
    model, results = TRIAL.derived("hoop_motor")
    (R,) = _symbols(model, "R")
    phi = model.functions[0].function
    th = model.coordinates[0].function
    eom = results.eom
    (acc,) = eom.mass_matrix.LUsolve(eom.forcing)
    g = sp.Rational(981, 100)
    rate = sp.Derivative(phi, t)
    assert sp.simplify(acc.xreplace({sp.Symbol("g"): g}).subs(model.given_values)
                       - (rate**2 * sp.cos(th) - g / R) * sp.sin(th)) == 0
    assert TRIAL.verdict("hoop_motor", "T", "m*R^2*(theta'^2 + phi'^2*sin(theta)^2)/2").correct
    assert not TRIAL.verdict("hoop_motor", "T",
                             "m*R^2*(theta'^2 + phi'^2*cos(theta)^2)/2").correct


def test_spring_whose_end_is_carried_round_a_circle_agrees_with_sympy_mechanics():
    x, y, z = dynamicsymbols("x y z")
    m, k, L0, b, W, g = sp.symbols("m k L0 b W g")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", x * N.x + y * N.y + z * N.z)
    P.set_vel(N, P.pos_from(O).dt(N))
    r = P.pos_from(O) - b * (sp.cos(W * t) * N.x + sp.sin(W * t) * N.y)
    stretch = sp.sqrt(r.dot(r))
    spring = -k * (stretch - L0) * r / stretch
    TRIAL.agree("moving_anchor_spring",
                kane([x, y, z], [Particle("bob", P, m)], [(P, spring - m * g * N.z)], N),
                signed_constants={"b", "W"})


def test_rotary_pendulum_state_and_input_matrices_by_hand():
    """About the upright: M0 = [[J + m r^2, -m L r], [-m L r, 4 m L^2/3]], stiffness
    -m g L in theta, the torque T - c phi' on the arm."""
    model, results = TRIAL.derived("furuta")
    J, m, r, L, c = _symbols(model, "J m r L c")
    g = sp.Rational(981, 100)
    M0 = sp.Matrix([[J + m * r**2, -m * L * r], [-m * L * r, 4 * m * L**2 / 3]])
    A = sp.zeros(4)
    A[:2, 2:] = sp.eye(2)
    A[2:, :2] = M0.LUsolve(sp.Matrix([[0, 0], [0, m * g * L]]))
    A[2:, 2:] = M0.LUsolve(sp.Matrix([[-c, 0], [0, 0]]))
    B = sp.Matrix([0, 0, *M0.LUsolve(sp.Matrix([1, 0]))])
    for sample in ({J: 0.1, m: 0.2, r: 0.3, L: 0.2, c: 0.01}, {J: 2, m: 0.7, r: 1.3, L: 0.4, c: 3}):
        for found, expected in ((results["A_up"], A), (results["B_up"], B)):
            assert np.allclose(np.array(sp.Matrix(found.matrix).xreplace(sample), float),
                               np.array(expected.xreplace(sample), float), rtol=1e-12)
    assert TRIAL.verdict("furuta", "B_up",
                         "[[0], [0], [4/(4*J + m*r^2)], [3*r/(L*(4*J + m*r^2))]]").correct
    assert not TRIAL.verdict("furuta", "B_up",
                             "[[0], [0], [4/(4*J + m*r^2)], [-3*r/(L*(4*J + m*r^2))]]").correct


def test_rotary_pendulum_built_in_python_with_sympy_is_the_dsl_file():
    """A researcher's System (speeds u1, u2, the arm's torque through its speed) brought in
    with dynsym.from_sympy gives the DSL file's mass matrix and forcing."""
    from sympy.physics import mechanics as me

    import dynsym
    J, m, r, L, g, c, T = sp.symbols("J m r L g c T")
    phi, theta, u1, u2 = dynamicsymbols("phi theta u1 u2")
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", (phi, N.z))
    B = A.orientnew("B", "Axis", (theta, A.x))
    O = me.Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("H", r * A.x).locatenew("G", L * B.z)
    system = me.System(N, O)
    system.add_coordinates(phi, theta)
    system.add_speeds(u1, u2)
    system.add_kdes(u1 - phi.diff(), u2 - theta.diff())
    system.add_bodies(me.RigidBody("arm", O, A, 0, (me.inertia(A, 0, 0, J), O)),
                      me.RigidBody("rod", G, B, m, (me.inertia(B, m * L**2 / 3,
                                                               m * L**2 / 3, 0), G)))
    system.apply_uniform_gravity(-g * N.z)
    system.add_loads(me.Torque(A, (T - c * u1) * N.z))
    ours = dynsym.derive(dynsym.from_sympy(system)).eom
    _, results = TRIAL.derived("furuta")

    def plain(matrix):           # the DSL's constants carry their signs: compared by name
        return matrix.xreplace({s: sp.Symbol(s.name) for s in matrix.free_symbols})
    for left, right in ((ours.mass_matrix, results.eom.mass_matrix),
                        (ours.forcing, results.eom.forcing)):
        assert (plain(left) - plain(right)).applyfunc(sp.simplify) == sp.zeros(*left.shape)


def test_released_pendulum_stops_at_the_bottom_after_a_quarter_period(capsys, tmp_path):
    """--stop-when theta ends the run at K(sin^2(th0/2))/sqrt(g/l) (scipy's ellipk, the
    parameter m = k^2); the period's printed elliptic_k reads back in dynsym check (it was
    'unknown function')."""
    from scipy.special import ellipk
    data, summary = _simulated(capsys, tmp_path, "released_pendulum", "--set", "m=1", "--set", "l=1",
                         "--stop-when", "theta", "--t-end", "10")
    assert data["t"][-1] == pytest.approx(ellipk(np.sin(1.25) ** 2) / np.sqrt(9.81), abs=1e-7)
    assert abs(data["theta"][-1]) < 1e-7
    assert summary["message"] == "stopped by an event"
    for answer in ("4*sqrt(l/g)*elliptic_k(sin(th0/2)^2)",
                   "40*sqrt(109*l)*elliptic_k(sin(1.25)^2)/327"):     # as printed
        assert TRIAL.verdict("released_pendulum", "Tq", answer).correct, answer
    assert not TRIAL.verdict("released_pendulum", "Tq", "2*pi*sqrt(l/g)").correct


def test_cartesian_spherical_pendulum_reports_its_true_constraint_error(capsys, tmp_path):
    """The summary's constraint error is the largest residual along the run, in positions
    or rates, as the CSV gives it; the energy and the vertical angular momentum are kept."""
    data, summary = _simulated(capsys, tmp_path, "sphere_cartesian", "--set", "m=1",
                               "--set", "l=1", "--t-end", "5")
    x, y, z = data["x"], data["y"], data["z"]
    u, v, w = data["x_1"], data["y_1"], data["z_1"]
    residual = max(np.abs(x**2 + y**2 + z**2 - 1).max(),
                   np.abs(2 * (x * u + y * v + z * w)).max())
    assert summary["constraint_error"] == pytest.approx(residual, rel=1e-6)
    energy = (u**2 + v**2 + w**2) / 2 + 9.81 * z
    assert np.ptp(energy) < 1e-6 * abs(energy[0])
    assert np.ptp(x * v - y * u) < 1e-6


def test_pushed_crate_work_of_the_push_and_of_friction():
    """W = d (P0 cos(beta) - m g sin(beta) - mu (m g cos(beta) + P0 sin(beta)))."""
    model, results = TRIAL.derived("pushed_crate")
    m, P0, d = _symbols(model, "m P0 d")
    g, beta, mu = sp.Rational(981, 100), sp.pi / 6, sp.Rational(1, 5)
    work = d * (P0 * sp.cos(beta) - m * g * sp.sin(beta)
                - mu * (m * g * sp.cos(beta) + P0 * sp.sin(beta)))
    assert equal(results["W"].value, work)
    assert equal(results["W_push"].value, P0 * d * sp.cos(beta))
    (solution,) = results.solutions
    assert equal(dict(solution.values)[derivative(model.coordinates[0].function, 1)],
                 sp.sqrt(2 * work / m))


def test_spinning_rotor_splits_the_swing_of_its_pendulum():
    """About the hanging rotor spinning at Omega (an operating point that is not at rest)
    the eigenvalues are 0, 0 (the spin angle and rate) and +-i w, w = (sqrt(C^2 Omega^2 +
    4 It m g l) +- C Omega)/(2 It), It = A + m l^2."""
    model, results = TRIAL.derived("spinning_bob")
    m, A, C, l, Omega = _symbols(model, "m A C l Omega")
    for sample in ({m: 1, A: 0.01, C: 0.02, l: 0.5, Omega: 50},
                   {m: 2.5, A: 0.3, C: 0.1, l: 1.5, Omega: -7}):
        found = sorted((complex(e.xreplace(sample)) for e in sp.Matrix(results["lam"].matrix)),
                       key=lambda z: z.imag)
        It, spin = A + m * l**2, C * Omega
        root = sp.sqrt(spin**2 + 4 * It * m * sp.Rational(981, 100) * l)
        w = sorted(float(((root + s * spin) / (2 * It)).xreplace(sample)) for s in (1, -1))
        expected = sorted([0, 0, *(1j * x for x in w), *(-1j * x for x in w)],
                          key=lambda z: z.imag)
        assert np.allclose(found, expected, atol=1e-9)


def test_balls_on_a_flying_spring_keep_their_centre_in_free_fall(capsys, tmp_path):
    """A spring whose two ends move in 3-D: the centre of mass falls as a free particle,
    the energy k (|r| - L0)^2/2 + m g z + T stays."""
    data, summary = _simulated(capsys, tmp_path, "spring_dumbbell", "--set", "m1=1",
                               "--set", "m2=2", "--set", "k=50", "--set", "L0=1",
                               "--t-end", "3")
    time = data["t"]
    centre = (data["z1"] + 2 * data["z2"]) / 3
    assert np.allclose(centre, 0.2 / 3 + 8 / 3 * time - 9.81 * time**2 / 2, atol=1e-9)
    r = np.sqrt(sum((data[f"{c}1"] - data[f"{c}2"]) ** 2 for c in "xyz"))
    speed2 = [sum(data[f"{c}{i}_1"] ** 2 for c in "xyz") for i in (1, 2)]
    energy = (speed2[0] + 2 * speed2[1]) / 2 + 50 * (r - 1) ** 2 / 2 + 9.81 * (
        data["z1"] + 2 * data["z2"])
    assert summary["balance"] == "energy" and np.ptp(energy) < 1e-7 * np.abs(energy).max()
