"""A tenth round of problems written as a user would (``tests/acceptance/trial10a/``),
family A: mechanisms and machines. A quick-return (slotted-lever) mechanism whose lever
follows the crank's pin by ``atan2`` (its angular velocity and acceleration, the pin's
speed along the slot and the five terms of its acceleration seen from the lever, Coriolis
among them, in all four quadrants of the crank), Watt's flyball governor with a sleeve and
a spring (the steady spin-angle relation; the eigenvalues over a range of the spin, at the
steady angle and with the arms down), a planetary gear train driven by its arm (two
rolling meshes; the equivalent inertia at the arm, the kinetic energy), a double Atwood
machine with massive pulleys (four rope constraints; the accelerations and the ropes'
pulls as multipliers), a wheeled inverted pendulum (linearize's A and B about upright, the
unstable eigenvalue, a generated Python simulator against ``simulate``), an eccentric cam
with a spring-loaded flat follower (the contact force and the motor torque for a constant
speed; the speed at which the follower leaves the cam) and a reciprocating engine with a
rigid connecting rod (the crank torque for a constant crank speed, inverse dynamics).
Each is checked against an independent value: sympy.physics.mechanics, closed forms
worked by hand in the docstrings, numpy finite differences and scipy.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, ReferenceFrame, RigidBody, dynamicsymbols,
                                     inertia)

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import fixed_origin, kane, located, ours
from .trials import Trial, named, rates, run, symbols

TRIAL = Trial(Path(__file__).with_name("trial10a"))
G_EARTH = 9.81


def _sets(values):
    return [f"--set={k}={v}" for k, v in values.items()]


def test_quick_return_lever_by_hand_in_all_four_quadrants(capsys):
    """By hand, the pin at (r cos(theta), d + r sin(theta)) from the lever's pivot:
    s^2 = d^2 + 2 d r sin(theta) + r^2, phi' = (x y' - y x')/s^2 = r (r + d sin(theta))
    theta'/s^2, s' = (x x' + y y')/s = d r cos(theta) theta'/s; seen from the lever the
    pin moves along the slot only, so its acceleration across it is s phi'' + 2 s' phi',
    the Coriolis part 2 s' phi', and along it s'' - s phi'^2. Each result against these
    (phi'' and s'' by sympy's differentiation of the hand rates), at random signed rates
    and accelerations; the lever's rate against numpy's central difference of its angle
    atan2(y, x) at a crank angle in each quadrant (the lever's angle jumps by 2 pi across
    the negative x axis, its rate does not). The text shows the five labelled terms."""
    model, results = TRIAL.derived("quick_return")
    r, d = symbols(model, "r d")
    ((th, dth),) = rates(model)
    ddth = derivative(th, 2)
    s = sp.sqrt(d**2 + 2 * d * r * sp.sin(th) + r**2)
    rate = r * (r + d * sp.sin(th)) * dth / s**2
    along = d * r * sp.cos(th) * dth / s
    assert equal(results["wL"].components[2], rate)
    assert equal(results["aL"].components[2], rate.diff(t))
    assert equal(results["s"].value, s)
    assert equal(results["vs"].value, along)
    acc = results["aP"]
    assert equal(acc.components[0], along.diff(t) - s * rate**2)
    assert equal(acc.components[1], s * rate.diff(t) + 2 * along * rate)
    terms = {term.name: term.components for term in acc.terms}
    assert equal(terms["coriolis"][1], 2 * along * rate) and terms["coriolis"][0] == 0
    assert equal(terms["centripetal"][0], -s * rate**2)
    total = [sum(c[i] for c in terms.values()) for i in range(3)]
    assert all(equal(a, b) for a, b in zip(total, acc.components))
    rng = random.Random(101)
    rv, dv = 0.4, 1.0

    def lever(angle):
        return np.arctan2(dv + rv * np.sin(angle), rv * np.cos(angle))
    for angle in (0.7, 2.4, -2.5, -0.6):                  # quadrants I, II, III, IV
        speed = rng.uniform(-3, 3)
        point = {th: angle, dth: speed, ddth: rng.uniform(-3, 3), r: rv, d: dv}
        step = 1e-6
        turn = np.unwrap([lever(angle - step), lever(angle + step)])
        numeric = (turn[1] - turn[0]) / (2 * step) * speed
        assert float(results["wL"].components[2].subs(point)) == pytest.approx(numeric,
                                                                             rel=1e-7)
        stroke = np.hypot(rv * np.cos(angle), dv + rv * np.sin(angle))
        assert float(results["s"].value.subs(point)) == pytest.approx(stroke)
    printed = run(capsys, "derive", str(TRIAL.path("quick_return")), "--no-progress")
    assert "coriolis     2 w x rho'_r   [0, 2*d*r^2*(d*sin(theta) + r)*cos(theta)*theta'^2" \
        in printed
    across = next(line for line in printed.splitlines() if line.strip().startswith("L.y"))
    assert len(across) < 120, across


def _governor_reference():
    """sympy's Kane equations of the governor: the shaft's frame turned by Omega t, the
    sleeve's spring pushing along N.z with k (2 l cos(theta) - L0)."""
    q = dynamicsymbols("theta")
    m, M, l, k, L0, W, g = sp.symbols("m M l k L0 Omega g")
    N = ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [W * t, N.z])
    O = fixed_origin(N)
    balls = [located(O, f"P{i}", side * l * sp.sin(q) * B.x - l * sp.cos(q) * B.z, N)
             for i, side in ((1, 1), (2, -1))]
    sleeve = located(O, "S", -2 * l * sp.cos(q) * N.z, N)
    loads = [(p, -m * g * N.z) for p in balls]
    loads.append((sleeve, -M * g * N.z + k * (2 * l * sp.cos(q) - L0) * N.z))
    return kane([q], [Particle("b1", balls[0], m), Particle("b2", balls[1], m),
                      Particle("s", sleeve, M)], loads, N)


def test_flyball_governor_spin_angle_relation_and_stability_over_the_spin(capsys):
    """By hand, T = m l^2 (theta'^2 + Omega^2 sin^2) + 2 M l^2 sin^2 theta'^2 and
    V = -2 (m + M) g l cos + k (2 l cos - L0)^2/2; the steady angle solves
    m l Omega^2 cos(th0) = (m + M) g + k L0 - 2 k l cos(th0), and there the effective
    stiffness over the mass gives w^2 = sin^2(th0) (2 k + m Omega^2)/(m + 2 M sin^2(th0)):
    stable at every spin that lifts the arms. With the arms down (theta = 0) the mode's
    w^2 = ((m + M) g + k L0 - 2 k l - m l Omega^2)/(m l) turns negative above Omega_c,
    a divergence. The equations against sympy's at random states; the solve's Omega; the
    sweep's eigenvalues at both instants against these; the crossing at Omega_c, real."""
    model, results = TRIAL.derived("flyball_governor")
    m, M, l, k, L0, W, th0 = symbols(model, "m M l k L0 Omega th0")
    g = sp.Rational(981, 100)
    TRIAL.agree("flyball_governor", _governor_reference())
    (((_, spin),),) = (s.values for s in results.solutions)
    assert equal(spin**2, ((m + M) * g + k * L0 - 2 * k * l * sp.cos(th0))
                 / (m * l * sp.cos(th0)))
    text = run(capsys, "derive", str(TRIAL.path("flyball_governor")), "--no-progress")
    assert "Omega = sqrt((L0*k + 9.81*M - 2*k*l*cos(th0) + 9.81*m)/(l*m*cos(th0)))" in text
    assert "abs(" not in text                     # the spring is 2 l cos(theta) long
    numbers = {"m": 1, "M": 2, "l": 0.3, "k": 50, "L0": 0.5}
    report = json.loads(run(capsys, "eigenvalues", str(TRIAL.path("flyball_governor")), "R",
                             *_sets(numbers), "--sweep", "Omega=10:16:4", "--format", "json"))
    assert report["status"] == ["neutral"] * 4 and report["crossings"] == []
    for spin_value, pair in zip(report["values"], report["eigenvalues"]):
        cosine = (3 * G_EARTH + 25) / (0.3 * (spin_value**2 + 100))
        sine2 = 1 - cosine**2
        expected = np.sqrt(sine2 * (100 + spin_value**2) / (1 + 4 * sine2))
        assert sorted(im for _, im in pair) == pytest.approx([-expected, expected], rel=1e-8)
    down = json.loads(run(capsys, "eigenvalues", str(TRIAL.path("flyball_governor")), "U",
                           *_sets(numbers), "--sweep", "Omega=8:10:5", "--format", "json"))
    (crossing,) = down["crossings"]
    critical = np.sqrt((3 * G_EARTH + 25 - 30) / 0.3)
    assert crossing["value"] == pytest.approx(critical, rel=1e-8)
    assert not crossing["oscillatory"] and not crossing["stabilizing"]
    assert down["status"][-1] == "unstable"


def test_planetary_gear_train_equivalent_inertia_at_the_arm(capsys, tmp_path):
    """By hand, the planet's point at the fixed ring at rest: (a + b) psi' + b phi' = 0;
    its point at the sun moving with the sun's: (a + b) psi' - b phi' = a theta', so
    phi' = -(a + b) psi'/b and theta' = 2 (a + b) psi'/a (Willis: (ring + sun)/sun). The
    equivalent inertia at the arm I = Ia + mp (a + b)^2 + Ip (a + b)^2/b^2
    + 4 Is (a + b)^2/a^2, the kinetic energy I w^2/2 and psi'' = T/I; against sympy's Kane
    equations (phi', theta' dependent) at random signed torques; simulated from rest,
    psi = T t^2/(2 I) and the meshes kept."""
    model, results = TRIAL.derived("planetary_gears")
    a, b, mp, Ia, Ip, Is, T, w = symbols(model, "a b mp Ia Ip Is T w")
    (psi, dpsi), (phi, dphi), (th, dth) = rates(model)
    moment = Ia + mp * (a + b)**2 + Ip * (a + b)**2 / b**2 + 4 * Is * (a + b)**2 / a**2
    assert equal(results["T1"].value, moment * w**2 / 2)
    assert equal(results["wD"].components[2], -(a + b) * w / b)
    assert equal(results["wS"].components[2], 2 * (a + b) * w / a)
    (((_, accel),),) = (s.values for s in results.solutions)
    assert equal(accel, T / moment)
    qpsi, qphi, qth = dynamicsymbols("psi phi theta")
    at, bt, mpt, Iat, Ipt, Ist, Tt = sp.symbols("a b mp Ia Ip Is T")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [qpsi, N.z])
    D = N.orientnew("D", "Axis", [qphi, N.z])
    S = N.orientnew("S", "Axis", [qth, N.z])
    O = fixed_origin(N)
    G = located(O, "G", (at + bt) * A.x, N)
    ring, sun = G.locatenew("R", bt * A.x), G.locatenew("C", -bt * A.x)
    ring.v2pt_theory(G, N, D)
    sun.v2pt_theory(G, N, D)
    sun_point = O.locatenew("Cs", at * A.x)
    sun_point.set_vel(N, S.ang_vel_in(N).cross(at * A.x))
    bodies = [RigidBody("arm", O, A, 0, (inertia(A, 0, 0, Iat), O)),
              RigidBody("planet", G, D, mpt, (inertia(D, 0, 0, Ipt), G)),
              RigidBody("sun", O, S, 0, (inertia(S, 0, 0, Ist), O))]
    reference = kane([qpsi, qphi, qth], bodies, [(A, Tt * N.z)], N, dependent=[qphi, qth],
                     constraints=[ring.vel(N).dot(A.y), (sun.vel(N) - sun_point.vel(N)).dot(A.y)])
    rng = random.Random(103)
    for _ in range(4):
        values = {a: rng.uniform(0.2, 1), b: rng.uniform(0.1, 0.5), mp: rng.uniform(0.5, 2),
                  Ia: rng.uniform(0.1, 1), Ip: rng.uniform(0.1, 1), Is: rng.uniform(0.1, 1),
                  T: rng.uniform(-3, 3), w: 0}
        state = {psi: rng.uniform(-3, 3), phi: rng.uniform(-3, 3), th: rng.uniform(-3, 3),
                 dpsi: rng.uniform(-2, 2)}
        state[dphi] = -(values[a] + values[b]) * state[dpsi] / values[b]
        state[dth] = 2 * (values[a] + values[b]) * state[dpsi] / values[a]
        found = ours(results.eom, state, values)
        assert found == pytest.approx(reference(state, named(values)))
        assert found[0] == pytest.approx(float(accel.subs(values)))
    numbers = {"a": 0.3, "b": 0.1, "mp": 0.5, "Ia": 0.02, "Ip": 0.001, "Is": 0.004, "T": 1.5}
    data = TRIAL.simulated(capsys, tmp_path, "planetary_gears", *_sets(numbers), "--t-end", "2")
    inertia_value = 0.02 + 0.5 * 0.16 + 0.001 * 16 + 4 * 0.004 * 0.16 / 0.09
    assert np.allclose(data["psi"], 1.5 * data["t"]**2 / (2 * inertia_value), atol=1e-8)
    assert np.allclose(0.4 * data["psi'"] + 0.1 * data["phi'"], 0, atol=1e-9)
    assert np.allclose(data["theta'"], 2 * 0.4 * data["psi'"] / 0.3, atol=1e-8)


def test_double_atwood_accelerations_and_rope_pulls_by_newtons_law(capsys, tmp_path):
    """By hand, with the pulls T1 (m1's side), TB (B's side of the rope over A), T2 and
    T3 (the second rope's sides) and depths measured down: m1 y1'' = m1 g - T1,
    mB yB'' = mB g - TB + T2 + T3, m2 y2'' = m2 g - T2, m3 y3'' = m3 g - T3,
    I1 y1''/R1^2 = T1 - TB, I2 (y2'' - yB'')/R2^2 = T2 - T3, with y1'' = -yB'' and
    y2'' + y3'' = 2 yB'': solved by sympy. dynsym's Lagrange equations give, at random
    masses, the same accelerations, and its multipliers the pulls: T1 = l3 - l1,
    TB = -l1, T2 = l4 - l2, T3 = -l2 (each rope's constraint is y1 + yB = L1, ..., its
    no-slip R1 thA = y1). The JSON's equations agree; simulated from rest, y1 = 1 + a1 t^2/2."""
    model, results = TRIAL.derived("double_atwood")
    m1, mB, m2, m3, R1, R2, I1, I2 = symbols(model, "m1 mB m2 m3 R1 R2 I1 I2")
    g = sp.Symbol("g")
    a1, aB, a2, a3, T1, TB, T2, T3 = sp.symbols("a1 aB a2 a3 T1 TB T2 T3")
    hand = sp.solve([m1 * a1 - m1 * g + T1, mB * aB - mB * g + TB - T2 - T3,
                     m2 * a2 - m2 * g + T2, m3 * a3 - m3 * g + T3,
                     I1 * a1 / R1**2 - T1 + TB, I2 * (a2 - aB) / R2**2 - T2 + T3,
                     a1 + aB, a2 + a3 - 2 * aB], [a1, aB, a2, a3, T1, TB, T2, T3], dict=True)[0]
    eom = results.eom
    rng = random.Random(104)
    for _ in range(3):
        values = {s: rng.uniform(0.3, 3) for s in (m1, mB, m2, m3, R1, R2, I1, I2)}
        values[model.constant("g").symbol] = G_EARTH
        frozen = {derivative(q, 1): 0 for q in eom.coordinates}
        mass = np.array(eom.mass_matrix.subs(frozen).xreplace(values), dtype=float)
        forcing = np.array(eom.forcing.subs(frozen).xreplace(values), dtype=float).ravel()
        solved = np.linalg.solve(mass, forcing)
        y1a, yBa, y2a, y3a, _, _, l1, l2, l3, l4 = solved
        expected = {k: float(v.subs({**values, g: G_EARTH})) for k, v in hand.items()}
        assert [y1a, yBa, y2a, y3a] == pytest.approx([expected[s] for s in (a1, aB, a2, a3)])
        assert [l3 - l1, -l1, l4 - l2, -l2] == pytest.approx(
            [expected[s] for s in (T1, TB, T2, T3)])
    report = json.loads(run(capsys, "derive", str(TRIAL.path("double_atwood")), "--format",
                             "json", "--no-progress"))
    assert report["eom"]["multipliers"] == ["lambda_1", "lambda_2", "lambda_3", "lambda_4"]
    numbers = {"m1": 3, "mB": 1, "m2": 1, "m3": 2, "R1": 0.2, "R2": 0.1, "I1": 0.01,
               "I2": 0.002, "L1": 2, "L2": 2}
    data = TRIAL.simulated(capsys, tmp_path, "double_atwood", *_sets(numbers), "--t-end", "1")
    point = {**{model.constant(k).symbol: v for k, v in numbers.items()}, g: G_EARTH}
    drop = float(hand[a1].subs(point))
    assert np.allclose(data["y1"], 1 + drop * data["t"]**2 / 2, atol=1e-7)
    assert np.allclose(data["y2"] + data["y3"] - 2 * data["yB"], 2, atol=1e-8)


WHEELED = {"mw": 1, "r": 0.1, "Iw": 0.005, "M": 5, "l": 0.3, "Ib": 0.2}


def test_wheeled_pendulum_linearized_upright_and_its_generated_simulator(capsys, tmp_path):
    """By hand, about upright: M0 = [[Iw + (M + mw) r^2, M l r], [M l r, Ib + M l^2]],
    K0 = diag(0, -M g l), the motor's torque entering as (1, -1): A = [[0, I],
    [-M0^-1 K0, 0]], B = [0; M0^-1 (1, -1)]. The unstable eigenvalue
    s = sqrt(M g l M0[0, 0]/det(M0)). The equations against sympy's Kane equations at
    random signed states and torques; ``dynsym code --lang python`` writes a program whose
    CSV is simulate's."""
    model, results = TRIAL.derived("wheeled_pendulum")
    qphi, qth = dynamicsymbols("phi theta")
    mwt, rt, Iwt, Mt, lt, Ibt, gt, taut = sp.symbols("mw r Iw M l Ib g tau")
    N = ReferenceFrame("N")
    W = N.orientnew("W", "Axis", [-qphi, N.z])
    B = N.orientnew("B", "Axis", [-qth, N.z])
    O = fixed_origin(N)
    X = located(O, "X", rt * qphi * N.x + rt * N.y, N)
    G = located(O, "G", rt * qphi * N.x + rt * N.y + lt * B.y, N)
    bodies = [RigidBody("w", X, W, mwt, (inertia(W, 0, 0, Iwt), X)),
              RigidBody("b", G, B, Mt, (inertia(B, 0, 0, Ibt), G))]
    loads = [(X, -mwt * gt * N.y), (G, -Mt * gt * N.y), (W, -taut * N.z), (B, taut * N.z)]
    TRIAL.agree("wheeled_pendulum", kane([qphi, qth], bodies, loads, N),
                signed_constants=("tau",))
    report = json.loads(run(capsys, "linearize", str(TRIAL.path("wheeled_pendulum")), "U",
                             *_sets(WHEELED), "--format", "json"))
    mass = np.array([[0.005 + 6 * 0.01, 5 * 0.3 * 0.1], [5 * 0.3 * 0.1, 0.2 + 5 * 0.09]])
    stiffness = np.diag([0, -5 * G_EARTH * 0.3])
    expected_a = np.block([[np.zeros((2, 2)), np.eye(2)],
                           [-np.linalg.solve(mass, stiffness), np.zeros((2, 2))]])
    expected_b = np.vstack([np.zeros((2, 1)), np.linalg.solve(mass, [[1], [-1]])])
    assert report["states"] == ["phi", "theta", "phi'", "theta'"]
    assert np.allclose(report["A"], expected_a, rtol=1e-10, atol=1e-12)
    assert np.allclose(report["B"], expected_b, rtol=1e-10, atol=1e-12)
    growth = np.sqrt(5 * G_EARTH * 0.3 * mass[0, 0] / np.linalg.det(mass))
    eigen = json.loads(run(capsys, "eigenvalues", str(TRIAL.path("wheeled_pendulum")), "U",
                            *_sets(WHEELED), "--format", "json"))
    assert max(re for re, _ in eigen["eigenvalues"]) == pytest.approx(growth, rel=1e-9)
    program = tmp_path / "robot.py"
    run(capsys, "code", str(TRIAL.path("wheeled_pendulum")), "--lang", "python", "-o",
         str(program), *_sets({**WHEELED, "tau": 0.2}), "--t-end", "0.5", "--samples", "26")
    ran = subprocess.run([sys.executable, str(program)], capture_output=True, text=True,
                         check=True, timeout=60)
    generated = np.genfromtxt(ran.stdout.splitlines(), delimiter=",", names=True,
                              deletechars="")
    data = TRIAL.simulated(capsys, tmp_path, "wheeled_pendulum", *_sets({**WHEELED, "tau": 0.2}),
                      "--t-end", "0.5", "--samples", "26")
    assert np.allclose(generated["t"], data["t"])
    for name in ("phi", "theta", "phi'", "theta'"):
        assert np.allclose(generated[name], data[name], rtol=1e-6, atol=1e-7), name
    assert data["theta"][-1] > 0.05                       # it falls, the motor too weak


def test_cam_follower_contact_force_motor_torque_and_when_it_leaves(capsys, tmp_path):
    """By hand, the follower's height y = R + e sin(theta), at the constant rate w
    y'' = -e w^2 sin(theta); Newton along N.y: Nf = m y'' + m g + k (L0 - L1 + e sin)
    (the spring squeezed by L0 - L1 + e sin(theta)). The cam's moment about O: its weight
    at Q and the follower's push -Nf at K, e cos(theta) from O across: Tc = e cos(theta)
    (Nf + mc g). Nf is least at theta = pi/2 once m w^2 > k, and zero there at
    w^2 = (m g + k (L0 - L1 + e))/(m e): above that the follower leaves the cam. Against
    numpy: the force by central differences of y(t) = R + e sin(w t); the JSON's solves
    the same; the LaTeX document compiles."""
    model, results = TRIAL.derived("cam_follower")
    R, e, m, mc, k, L0, L1, w = symbols(model, "R e m mc k L0 L1 w")
    ((th, _),) = rates(model)
    g = sp.Rational(981, 100)
    (at_run, at_leave) = results.solutions
    found = dict(at_run.values)
    Nf, Tc = (model.constant(n).symbol for n in ("Nf", "Tc"))
    push = -m * e * w**2 * sp.sin(th) + m * g + k * (L0 - L1 + e * sp.sin(th))
    assert equal(found[Nf], push)
    assert equal(found[Tc], e * sp.cos(th) * (push + mc * g))
    ((_, leaving),) = at_leave.values
    assert equal(leaving**2, (m * g + k * (L0 - L1 + e)) / (m * e))
    values = {R: 0.05, e: 0.02, m: 0.4, mc: 1.2, k: 300, L0: 0.12, L1: 0.1, w: 40}
    rate = values[w]
    for angle in (-2.5, -0.4, 1.1, 2.9):
        time_at, step = angle / rate, 1e-5

        def height(when):
            return values[R] + values[e] * np.sin(rate * when)
        accel = (height(time_at + step) - 2 * height(time_at) + height(time_at - step)) / step**2
        squeeze = values[L0] - values[L1] + height(time_at) - values[R]
        numeric = values[m] * (accel + G_EARTH) + values[k] * squeeze
        assert float(found[Nf].subs({**values, th: angle})) == pytest.approx(numeric, rel=1e-5)
    report = json.loads(run(capsys, "derive", str(TRIAL.path("cam_follower")), "--format",
                             "json", "--no-progress"))
    names = {sp.Symbol(s.name): s for s in (R, e, m, mc, k, L0, L1, w)}
    names[sp.Function("theta")(sp.Symbol("t"))] = th
    solved = {v["unknown"]: sp.sympify(v["value"]).xreplace(names)
              for v in report["solutions"][0]["values"]}
    assert equal(solved["Nf"], push) and equal(solved["Tc"], found[Tc])
    text = run(capsys, "derive", str(TRIAL.path("cam_follower")), "--no-progress")
    assert "Nf = L0*k - L1*k + e*(k - m*w^2)*sin(theta) + 9.81*m" in text
    assert "theta' = sqrt((L0*k - L1*k + e*k + 9.81*m)/(e*m))" in text


def test_engine_crank_torque_for_a_constant_speed_by_the_energy_method(capsys):
    """By hand, beta from the loop, sin(beta) = r sin(theta)/L; the piston at x = r cos +
    L cos(beta), the rod's centre at A + a (cos(beta), -sin(beta)). With KE = J(theta)
    theta'^2/2 (sympy's differentiation of these positions) Lagrange's equation at the
    constant rate w, with the gas force -Fp N.x on the piston, is J'(theta) w^2/2 = T -
    Fp dx/dtheta: T = J'(theta) w^2/2 + Fp dx/dtheta. The solve's T against
    it at random crank angles of both signs (beta from the loop) and signed gas forces;
    the piston's speed at theta = pi/3 is -r w (sin(theta) + cos(theta) tan(beta))."""
    model, results = TRIAL.derived("engine_torque")
    r, L, a, Ic, mr, Ir, mp, Fp, w = symbols(model, "r L a Ic mr Ir mp Fp w")
    (th, _), (be, _), (x, _) = rates(model)
    (((_, torque),),) = (s.values for s in results.solutions)
    q = sp.Symbol("q")
    lean = sp.asin(r * sp.sin(q) / L)
    stroke = r * sp.cos(q) + L * sp.cos(lean)
    centre = sp.Matrix([r * sp.cos(q) + a * sp.cos(lean), r * sp.sin(q) - a * sp.sin(lean)])
    J = Ic + mr * (centre.diff(q).T * centre.diff(q))[0] + Ir * lean.diff(q)**2 \
        + mp * stroke.diff(q)**2
    hand = J.diff(q) * w**2 / 2 + Fp * stroke.diff(q)
    rng = random.Random(107)
    for _ in range(4):
        values = {r: rng.uniform(0.05, 0.2), L: rng.uniform(0.4, 0.8), Ic: rng.uniform(0.1, 1),
                  mr: rng.uniform(0.5, 2), Ir: rng.uniform(0.01, 0.1), mp: rng.uniform(0.5, 2),
                  Fp: rng.uniform(-500, 500), w: rng.uniform(-50, 50)}
        values[a] = rng.uniform(0.1, 0.9) * values[L]
        angle = rng.uniform(-np.pi, np.pi)
        point = {**values, th: angle,
                 be: float(sp.asin(values[r] * np.sin(angle) / values[L]))}
        assert float(torque.subs(point)) == pytest.approx(float(hand.subs({**values, q: angle})),
                                                          rel=1e-9)
    speed = results["vP"].value
    assert equal(speed, -r * w * (sp.sin(sp.pi / 3) + sp.cos(sp.pi / 3) * sp.tan(be)))


@pytest.mark.parametrize("name", ["cam_follower", "flyball_governor"])
def test_the_worked_solution_compiles_within_the_page(name, capsys, tmp_path):
    """``dynsym latex FILE -o FILE.pdf``: the document typesets (pdflatex) with no line
    past the page; its solve or its decomposition is there as the text gives it."""
    from dynsym.output import pdf
    if pdf.engine() is None:
        pytest.skip("no TeX engine installed")
    out = tmp_path / f"{name}.pdf"
    run(capsys, "latex", str(TRIAL.path(name)), "-o", str(out), "--no-progress")
    assert out.read_bytes().startswith(b"%PDF")
    tex = out.with_suffix(".tex").read_text(encoding="utf-8")
    expected = {"cam_follower": r"\mathrm{Nf} &= L_{0} k - L_{1} k + e \left(k - m w^{2}\right)",
                "flyball_governor": r"\Omega = \sqrt{"}[name]
    assert expected in tex, tex[-3000:]
    log = out.with_suffix(".log")
    if log.exists():
        assert max(pdf.overfull(log.read_text(encoding="latin-1")), default=0.0) <= 1.0


def test_a_constraint_row_times_a_factor_that_may_vanish_is_wrong():
    """The verdict fuzz: the engine's second constraint row times L - r was accepted
    (numeric: equal at 12 random points). With its dependent speeds put in, the row is a
    sum of sines that cancel, not 0 as written, so it was compared on the manifold too,
    where both sides are zero. Twice the row stays right; L - r times it is told."""
    row = ("L*sin(beta)*beta'^2 - L*cos(beta)*beta'' - r*sin(theta)*theta'^2"
           " + r*cos(theta)*theta''")
    vanishing = TRIAL.verdict("engine_torque", "eom_3", f"(L - r)*({row}) = 0")
    assert not vanishing.correct and "a factor that can be zero, L - r" in vanishing.feedback
    assert TRIAL.verdict("engine_torque", "eom_3", f"2*({row}) = 0").correct
    assert not TRIAL.verdict("engine_torque", "eom_3", "0 = 0").correct
