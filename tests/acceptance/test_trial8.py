"""An eighth round of problems written as a user would (``tests/acceptance/trial8/``), of
kinds the earlier rounds had not tried: Euler-angle kinematics in body and space axes, a
disc's rim point two rotations deep, a cone rolling about its fixed apex, a stone dropped
on the rotating Earth (its eastward deflection to first order in Omega), the inverse
dynamics of spatial arms with prescribed joint motion (one from a URDF), a double
pendulum struck at its tip, a spinning rod caught at its end, a rolling ball bouncing off
a wall and rolling again, a Jeffcott rotor's whirl (and its internal-damping
instability), pendulums on a shaken support and in an accelerating elevator, the two-body
problem, Coulomb friction's work along two paths, a plate's principal axes at its corner,
a gyrocompass, and a student's bad input. Each is checked against an independent value:
sympy.physics.mechanics, Pinocchio, closed forms worked by hand, numpy, scipy's
integrator.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial8"))


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _rates(model):
    return [(q.function, derivative(q.function, 1)) for q in model.coordinates]


def _vector(result):
    return sp.Matrix(result.components)


def _same(actual, expected) -> bool:
    """Two matrices (or vectors' components) agree entry by entry at random points."""
    actual, expected = sp.Matrix(actual), sp.Matrix(expected)
    return actual.shape == expected.shape and all(equal(a, b) for a, b in zip(actual, expected))


def _simulated(capsys, tmp_path, name, *options):
    from dynsym.cli import main
    out = tmp_path / f"{name}.csv"
    assert main(["simulate", str(TRIAL.path(name)), *options, "-o", str(out),
                 "--no-progress"]) == 0
    capsys.readouterr()
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def test_euler_angle_rates_in_body_and_space_axes_agree_with_sympy_mechanics():
    """3-2-1 and 3-1-3 angles: the angular velocity in the body's and the space frame's
    axes and the angular acceleration in the body's, against sympy's orient_body_fixed,
    at random signed angles, rates and accelerations."""
    model, results = TRIAL.derived("euler_kinematics")
    (psi, dpsi), (th, dth), (phi, dphi) = _rates(model)
    ours = {c.name: c.function for c in model.coordinates}
    a, b, c = dynamicsymbols("psi theta phi")
    to_ours = {a: ours["psi"], b: ours["theta"], c: ours["phi"]}
    N = ReferenceFrame("N")
    rng = random.Random(8)
    for frame, sequence in (("B", "ZYX"), ("E", "ZXZ")):
        body = ReferenceFrame(frame)
        body.orient_body_fixed(N, (a, b, c), sequence)
        w = body.ang_vel_in(N)
        expected = {f"w{frame}": w.to_matrix(body), f"w{frame}N": w.to_matrix(N),
                    f"a{frame}": body.ang_acc_in(N).to_matrix(body)}
        for name, components in expected.items():
            theirs = components.subs(to_ours).doit()
            found = _vector(results[name])
            for _ in range(3):
                point = {}
                for q in (psi, th, phi):
                    point[q.diff(t, 2)] = rng.uniform(-2, 2)
                    point[q.diff(t)] = rng.uniform(-2, 2)
                    point[q] = rng.uniform(-3, 3)
                value = (found - theirs).subs(point)
                assert max(abs(complex(e)) for e in value) < 1e-12, name


def test_rim_point_two_rotations_deep_agrees_with_sympy_mechanics():
    """A disc spun on an arm raised on a turntable: w, v and a of a rim point against
    sympy's v2pt_theory and a2pt_theory, at random signed states; the five labelled terms
    relative to the arm (transport, Euler, centripetal, relative, Coriolis) add up to it
    and each is its textbook formula: the relative ones are the rim's motion seen on the
    arm, the Coriolis one 2 w_A x that velocity."""
    model, results = TRIAL.derived("disc_on_turning_arm")
    L, r = _symbols(model, "L r")
    ours = [c.function for c in model.coordinates]
    psi, theta, phi = dynamicsymbols("psi theta phi")
    N = ReferenceFrame("N")
    T = N.orientnew("T", "Axis", [psi, N.z])
    A = T.orientnew("A", "Axis", [-theta, T.y])
    D = A.orientnew("D", "Axis", [phi, A.x])
    O = Point("O")
    O.set_vel(N, 0)
    O.set_acc(N, 0)
    Q = O.locatenew("Q", L * A.x)
    Q.v2pt_theory(O, N, A)
    Q.a2pt_theory(O, N, A)
    P = Q.locatenew("P", r * D.y)
    P.v2pt_theory(Q, N, D)
    P.a2pt_theory(Q, N, D)
    rho_r = r * D.y.dt(A)
    w_A = A.ang_vel_in(N)
    expected = {"w": D.ang_vel_in(N).to_matrix(A), "v": P.vel(N).to_matrix(A),
                "a": P.acc(N).to_matrix(A)}
    parts = {"relative": (r * D.y).dt(A).dt(A).to_matrix(A),
             "coriolis": (2 * w_A.cross(rho_r)).to_matrix(A)}
    back = dict(zip((psi, theta, phi), ours))
    terms = {term.name: sp.Matrix(term.components) for term in results["parts"].terms}
    assert sorted(terms) == ["centripetal", "coriolis", "euler", "relative", "transport"]
    rng = random.Random(12)
    for _ in range(3):
        point = {L: rng.uniform(0.5, 2), r: rng.uniform(0.5, 2)}
        for q in ours:
            point[q.diff(t, 2)] = rng.uniform(-2, 2)
            point[q.diff(t)] = rng.uniform(-2, 2)
            point[q] = rng.uniform(-3, 3)

        def at(matrix):
            return np.array(matrix.subs(back).subs(point).evalf(), dtype=float).ravel()
        for name, value in expected.items():
            assert np.allclose(at(_vector(results[name])), at(value), atol=1e-12), name
        assert np.allclose(sum(at(m) for m in terms.values()), at(expected["a"]), atol=1e-12)
        for name, value in parts.items():
            assert np.allclose(at(terms[name]), at(value), atol=1e-12), name


def test_cone_rolling_about_its_apex_by_the_closed_form(capsys, tmp_path):
    """psi' = -phi'/sin(alpha): w = -phi' cot(alpha) A.x along the contact line, the
    line at rest; T = I_line w^2/2 with I_line = I1 cos^2 + I2 sin^2 about the apex
    (3 m h^2 (cos^2 + 1/5)/4 phi'^2/2 once reduced); phi'' = 0. Simulated: the rates keep
    the constraint and the energy."""
    model, results = TRIAL.derived("rolling_cone")
    m, h, al = _symbols(model, "m h alpha")
    (phi, dphi), (psi, dpsi) = _rates(model)
    rolling = {dpsi: -dphi / sp.sin(al)}
    assert _same(_vector(results["wS"]), sp.Matrix([-2 / sp.tan(al), 0, 0]))
    assert _same(_vector(results["vG"]), sp.Matrix([0, 3 * h * sp.cos(al) / 2, 0]))
    assert _same(_vector(results["vC"]).subs(rolling), sp.zeros(3, 1))
    r = h * sp.tan(al)
    apex_axial, apex_transverse = 3 * m * r**2 / 10, 3 * m * (r**2 / 4 + h**2) / 5
    line = apex_axial * sp.cos(al)**2 + apex_transverse * sp.sin(al)**2
    assert equal(results["T"].value.subs(rolling), line * (dphi / sp.tan(al))**2 / 2)
    eom = results.eom
    reduced = eom.mass_matrix[0, 0] - eom.mass_matrix[0, 1] / sp.sin(al)
    assert equal(reduced, 3 * m * h**2 * (sp.cos(al)**2 + sp.Rational(1, 5)) / 4)
    assert eom.forcing[0] == 0
    data = _simulated(capsys, tmp_path, "rolling_cone", "--set", "m=1", "--set", "h=1",
                      "--set", "alpha=0.5", "--t-end", "3")
    assert np.allclose(data["psi'"], -data["phi'"] / np.sin(0.5), rtol=1e-6)
    assert np.ptp(data["phi'"]) < 1e-6


def test_stone_dropped_on_the_turning_earth_falls_east_by_the_closed_form():
    """x = Omega g t^3 cos(lat)/3 to first order in Omega (the textbook's eastward
    deflection), the fall h - g t^2/2 unchanged; the Coriolis terms of the equations
    are -2 Omega x v with Omega = Omega (cos(lat) L.y + sin(lat) L.z)."""
    model, results = TRIAL.derived("falling_on_earth")
    m, g, h, W, lat = _symbols(model, "m g h Omega lat")
    (x, dx), (y, dy), (z, dz) = _rates(model)
    assert equal(results["east"].value, W * g * t**3 * sp.cos(lat) / 3)
    assert equal(results["fall"].value, h - g * t**2 / 2)
    forcing = results.eom.forcing
    coriolis = -2 * m * sp.Matrix([0, W * sp.cos(lat), W * sp.sin(lat)]).cross(
        sp.Matrix([dx, dy, dz]))
    velocity_terms = forcing.applyfunc(lambda e: sum(e.diff(r) * r for r in (dx, dy, dz)))
    assert sp.simplify(velocity_terms - coriolis) == sp.zeros(3, 1)
    right = "g*Omega*t^3*cos(lat)/3"
    assert TRIAL.verdict("falling_on_earth", "east", "Omega*cos(lat)*g*t^2*t/3").correct
    assert not TRIAL.verdict("falling_on_earth", "east", "-" + right).correct


def test_arm_inverse_dynamics_agrees_with_sympy_mechanics_along_the_prescribed_motion():
    """T1 and T2 from the equations with q1 = a sin(w t), q2 = b t^2 put in: with them as
    the joint torques, sympy's Kane equations give the prescribed accelerations, at random
    times and signed constants."""
    model, results = TRIAL.derived("arm_inverse_dynamics")
    m, l, J, a, b, w = _symbols(model, "m l J a b w")
    q1, q2 = dynamicsymbols("q1 q2")
    T1, T2 = sp.symbols("T1 T2")
    g = sp.Rational(981, 100)
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [q1, N.z])
    B = A.orientnew("B", "Axis", [q2, A.y])
    O = Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", l / 2 * B.x)
    G.set_vel(N, G.pos_from(O).dt(N))
    bodies = [RigidBody("turret", O, A, 0, (inertia(A, 0, 0, J), O)),
              RigidBody("rod", G, B, m, (inertia(B, 0, m * l**2 / 12, m * l**2 / 12), G))]
    loads = [(G, -m * g * N.z), (A, T1 * N.z - T2 * A.y), (B, T2 * A.y)]
    accelerations = kane([q1, q2], bodies, loads, N)
    (solution,) = results.solutions
    torques = {str(k): v for k, v in solution.values}
    rng = random.Random(4)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), l: rng.uniform(0.5, 2), J: rng.uniform(0.5, 2),
                  a: rng.uniform(-1, 1), b: rng.uniform(-1, 1), w: rng.uniform(-3, 3)}
        time = rng.uniform(-2, 2)
        motion = {q1: values[a] * sp.sin(values[w] * t), q2: values[b] * t**2}
        state = {}
        for q, f in motion.items():
            state[q] = float(f.subs(t, time))
            state[q.diff(t)] = float(f.diff(t).subs(t, time))
        wanted = [float(f.diff(t, 2).subs(t, time)) for f in motion.values()]
        drive = {T: float(torques[str(T)].xreplace({**values, t: time})) for T in (T1, T2)}
        assert accelerations(state, {**values, **drive}) == pytest.approx(wanted, abs=1e-9)


def test_urdf_arm_inverse_dynamics_by_prescribed_motion_agrees_with_pinocchio(tmp_path, capsys):
    """A research user's flow: ``dynsym convert`` a 3-joint arm (yaw, shoulder, elbow; an
    rpy on a joint and on an inertial, products of inertia), add the prescribed motion and
    ``replace(eom(q), R)`` finds: the joint torques along the motion, from the JSON, are
    Pinocchio's ``rnea`` at random times."""
    pin = pytest.importorskip("pinocchio")
    from dynsym.cli import main
    urdf = TRIAL.folder / "arm3.urdf"
    dyn = tmp_path / "arm3.dyn"
    assert main(["convert", str(urdf), "-o", str(dyn)]) == 0
    motion = {"yaw": 0.5 * sp.sin(2 * t), "shoulder": 0.3 * t**2 - sp.Rational(1, 5),
              "elbow": sp.cos(3 * t)}
    with dyn.open("a") as file:
        file.write("instant R: yaw = 0.5*sin(2*t), shoulder = 0.3*t^2 - 0.2, elbow = cos(3*t)\n")
        file.writelines(f"find tau_{q} = replace(eom({q}), R)\n" for q in motion)
    capsys.readouterr()
    assert main(["derive", str(dyn), "--format", "json", "--no-progress"]) == 0
    torques = [sp.sympify(f["value"]) for f in json.loads(capsys.readouterr().out)["finds"]]
    time = sp.Symbol("t")
    robot = pin.buildModelFromUrdf(str(urdf))
    data = robot.createData()
    rng = random.Random(9)
    for _ in range(3):
        when = rng.uniform(-2, 2)
        q, v, a = (np.array([float(f.diff(t, n).subs(t, when)) for f in motion.values()])
                   for n in range(3))
        expected = pin.rnea(robot, data, q, v, a)
        found = [float(tau.subs(time, when)) for tau in torques]
        assert found == pytest.approx(expected, rel=1e-9, abs=1e-9)


def test_double_pendulum_struck_at_its_tip_by_the_impulse_momentum_equations():
    """An impulse P at the tip of two hanging bars: [[4/3, 1/2], [1/2, 1/3]] m l^2 w =
    P l [1, 1], w = (-6, 30) P/(7 m l); the tip's effective mass 7m/24 in the collision
    with the ball, P = (1 + e) m_eff mb u/(m_eff + mb); the energy lost
    m_eff mb u^2 (1 - e^2)/(2 (m_eff + mb))."""
    model, results = TRIAL.derived("struck_double_pendulum")
    m, l, mb, u, e = _symbols(model, "m l mb u e")
    effective = 7 * m / 24
    P = (1 + e) * effective * mb * u / (effective + mb)
    assert equal(results["w1"].value, -6 * P / (7 * m * l))
    assert equal(results["w2"].value, 30 * P / (7 * m * l))
    assert equal(results["vb"].value, u - P / mb)
    assert equal(results["lost"].value,
                 effective * mb * u**2 * (1 - e**2) / (2 * (effective + mb)))
    assert TRIAL.verdict("struck_double_pendulum", "w2",
                         "30*mb*u*(1 + e)/(7*m*l + 24*mb*l)").correct
    assert not TRIAL.verdict("struck_double_pendulum", "w2",
                             "30*mb*u*(1 - e)/(7*m*l + 24*mb*l)").correct


def test_spinning_rod_caught_at_its_end_keeps_its_angular_momentum_about_the_hook():
    """H_K = m l^2 w0/12 - m v l/2 before and (m l^2/3) w after: w = w0/4 - 3 v/(2 l),
    the centre moving at l w/2; the energy lost m (l w0 + 2 v)^2/32 by hand."""
    model, results = TRIAL.derived("caught_rod")
    m, l, v, w0 = _symbols(model, "m l v w0")
    w = w0 / 4 - 3 * v / (2 * l)
    assert equal(results["w"].value, w)
    assert _same(_vector(results["vG"]), sp.Matrix([0, l * w / 2, 0]))
    assert equal(results["HK"].value, m * l**2 * w0 / 12 - m * v * l / 2)
    assert equal(results["lost"].value, m * (l * w0 + 2 * v)**2 / 32)
    assert TRIAL.verdict("caught_rod", "w", "(l*w0 - 6*v)/(4*l)").correct
    assert not TRIAL.verdict("caught_rod", "w", "(l*w0 + 6*v)/(4*l)").correct


def test_ball_bounces_off_a_smooth_wall_and_rolls_again_at_the_closed_form(capsys, tmp_path):
    """Just after: x' = -e v0, the spin unchanged; the angular momentum about the floor
    contact m r v0 (e - 2/5) is kept by friction, so the ball rolls again at
    (2 - 5 e) v0/7 (back to the wall for e > 2/5), when the slip x' + r phi' = -3 v0/2
    (e = 1/2) has grown to 0 at 7 mu g/2: simulated to the event that stops it there."""
    model, results = TRIAL.derived("ball_hits_wall")
    m, r, v0, e = _symbols(model, "m r v0 e")
    assert equal(results["v_after"].value, -e * v0)
    assert equal(results["w_after"].value, -v0 / r)
    assert equal(results["H"].value, m * r * v0 * (e - sp.Rational(2, 5)))
    data = _simulated(capsys, tmp_path, "ball_hits_wall", "--set", "m=1", "--set", "r=0.5",
                      "--set", "v0=1", "--set", "e=0.5", "--set", "mu=0.3", "--t-end", "2",
                      "--stop-when", "x' + r*phi'")
    last = data[-1]
    assert last["x'"] == pytest.approx((2 - 5 * 0.5) / 7, rel=1e-7)
    # the step that crosses the switch of the friction's sign evaluates past it: the
    # event's time is found on that step's interpolant (2e-6 late, RK45 alike), its state
    # exact (the contact's angular momentum is kept whatever the friction force is)
    assert last["t"] == pytest.approx(1.5 / (3.5 * 0.3 * 9.81), rel=1e-5)


def test_jeffcott_rotor_whirl_frequencies_and_their_printed_form(capsys):
    """In the rotor's frame the steady whirl x = eps Omega^2/(k/m - Omega^2) has the
    frequencies |Omega - p| and Omega + p (p = sqrt(k/m), the critical speed) and the
    eigenvalues +-i times them. They printed as sqrt(Omega^2 - 2*Omega*sqrt(k/m) + k/m)
    and as -sqrt(2*Omega*sqrt(k)*m - ...)/m^(3/4), a real-looking root of a radicand
    never positive."""
    model, results = TRIAL.derived("whirling_shaft")
    m, k, W = _symbols(model, "m k Omega")
    p = sp.sqrt(k / m)
    slow, fast = sp.Matrix(results["w"].matrix)
    assert equal(slow, sp.Abs(W - p)) and equal(fast, W + p)
    lam = sp.Matrix(results["lam"].matrix)
    for point in ({m: 1.3, k: 2.0, W: 0.4}, {m: 0.7, k: 1.1, W: 3.0}):
        assert [complex(e.xreplace(point)) for e in (lam[3], lam[2])] == pytest.approx(
            [1j * complex(e.xreplace(point)) for e in (W + p, sp.Abs(W - p))])
    assert lam[0] == -lam[3] and lam[1] == -lam[2]
    assert equal(results["whirl"].value.subs(derivative(model.coordinates[0].function, 2), 0),
                 0)
    from dynsym.cli import main
    capsys.readouterr()
    assert main(["derive", str(TRIAL.path("whirling_shaft")), "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "abs(Omega*sqrt(m) - sqrt(k))/sqrt(m)" in text and "sqrt(-" not in text
    assert "-sqrt(" not in text.split("[3] lam")[1].split("[eom]")[0]
    assert main(["derive", str(TRIAL.path("whirling_shaft")), "--format", "json"]) == 0
    finds = {f["name"]: f for f in json.loads(capsys.readouterr().out)["finds"]}
    names = {sp.Symbol(s.name): s for s in (m, k, W)}
    assert [sp.sympify(e).xreplace(names) for (e,) in finds["w"]["matrix"]] == [slow, fast]
    assert TRIAL.verdict("whirling_shaft", "w",
                         "[[abs(Omega - sqrt(k/m))], [Omega + sqrt(k/m)]]").correct
    assert not TRIAL.verdict("whirling_shaft", "w",
                             "[[Omega - sqrt(k/m)], [Omega + sqrt(k/m)]]").correct


def test_internal_damping_destabilizes_the_whirl_above_the_closed_form_speed(capsys):
    """Forward whirl m s^2 + (ce + ci) s + k - i ci Omega = 0 (in N) crosses the
    imaginary axis at s = i p, p = sqrt(k/m), where Omega = p (1 + ce/ci): 3 for k = 4,
    m = 1, ce = 0.1, ci = 0.2; the rotor's-frame eigenvalues there are -0.3 -+ 5i and
    -+i (s - i Omega)."""
    from dynsym.cli import main
    found = {}
    for speed in ("2.95", "3", "3.05"):
        main(["eigenvalues", str(TRIAL.path("whirl_internal_damping")), "S", "--set", "m=1",
              "--set", "k=4", "--set", "ce=0.1", "--set", "ci=0.2", "--set",
              f"Omega={speed}", "--format", "json"])
        report = json.loads(capsys.readouterr().out)
        found[speed] = report["status"], [complex(*e) for e in report["eigenvalues"]]
    assert [found[s][0] for s in ("2.95", "3", "3.05")] == ["stable", "neutral", "unstable"]
    assert sorted(found["3"][1], key=lambda z: (round(z.real, 6), z.imag)) == pytest.approx(
        [-0.3 - 5j, -0.3 + 5j, -1j, 1j], abs=1e-9)


def test_pendulum_on_a_shaken_support_against_sympy_and_scipy(capsys, tmp_path):
    """The support's x = A sin(w t) forces m l A w^2 sin(w t) cos(theta): the equation
    against sympy's Kane equations at random signed states and times, and the simulated
    CSV against scipy's integration of the hand equation."""
    from scipy.integrate import solve_ivp
    from sympy.physics.mechanics import Particle
    model, results = TRIAL.derived("shaken_pendulum")
    m, l, A, w = _symbols(model, "m l A w")
    theta = dynamicsymbols("theta")
    N = ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [theta, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", A * sp.sin(w * t) * N.x - l * B.y)
    P.set_vel(N, P.pos_from(O).dt(N))
    g = sp.Rational(981, 100)
    theirs = kane([theta], [Particle("bob", P, m)], [(P, -m * g * N.y)], N)
    (th, dth), = _rates(model)
    eom = results.eom
    rng = random.Random(6)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), l: rng.uniform(0.5, 2), A: rng.uniform(-1, 1),
                  w: rng.uniform(-3, 3)}
        time, angle, rate = rng.uniform(-2, 2), rng.uniform(-3, 3), rng.uniform(-2, 2)
        ours = (eom.forcing[0] / eom.mass_matrix[0, 0]).subs(dth, rate).xreplace(
            {**values, th: angle, t: time, model.constant("g").symbol: g})
        theirs_at = theirs({theta: angle, theta.diff(t): rate},
                           {**values, t: time})[0]
        assert float(ours) == pytest.approx(theirs_at, rel=1e-10)
    data = _simulated(capsys, tmp_path, "shaken_pendulum", "--set", "m=1", "--set", "l=1",
                      "--set", "A=0.1", "--set", "w=3", "--t-end", "5")

    def hand(time, z):
        return [z[1], 0.1 * 9 * np.sin(3 * time) * np.cos(z[0]) - 9.81 * np.sin(z[0])]
    expected = solve_ivp(hand, (0, 5), [0.2, 0], t_eval=data["t"], rtol=1e-10, atol=1e-12)
    assert np.allclose(data["theta"], expected.y[0], atol=1e-5)


def test_pendulum_in_an_accelerating_elevator_swings_as_in_gravity_g_plus_a0():
    model, results = TRIAL.derived("elevator_pendulum")
    l, a0 = _symbols(model, "l a0")
    assert equal(results["p"].value, sp.sqrt((sp.Rational(981, 100) + a0) / l))
    assert TRIAL.verdict("elevator_pendulum", "p", "sqrt(g/l + a0/l)").correct
    assert not TRIAL.verdict("elevator_pendulum", "p", "sqrt((g - a0)/l)").correct


def test_two_body_problem_breathes_at_the_reduced_mass_frequency(capsys, tmp_path):
    """sqrt(k/mu), mu = m1 m2/(m1 + m2), beside three zero frequencies (two translations
    and the rotation); simulated, momentum, angular momentum about O and energy kept."""
    model, results = TRIAL.derived("two_body")
    m1, m2, k = _symbols(model, "m1 m2 k")
    w = sp.Matrix(results["w"].matrix)
    assert list(w[:3]) == [0, 0, 0] and equal(w[3], sp.sqrt(k * (m1 + m2) / (m1 * m2)))
    data = _simulated(capsys, tmp_path, "two_body", "--set", "m1=1", "--set", "m2=2",
                      "--set", "k=10", "--set", "L=1", "--t-end", "5")
    x1, y1, x2, y2 = (data[c] for c in ("x1", "y1", "x2", "y2"))
    u1, v1, u2, v2 = (data[c + "'"] for c in ("x1", "y1", "x2", "y2"))
    momentum = np.column_stack([u1 + 2 * u2, v1 + 2 * v2])
    spin = x1 * v1 - y1 * u1 + 2 * (x2 * v2 - y2 * u2)
    stretch = np.hypot(x2 - x1, y2 - y1) - 1
    energy = (u1**2 + v1**2) / 2 + (u2**2 + v2**2) + 5 * stretch**2
    assert np.ptp(momentum, axis=0).max() < 1e-9
    assert np.ptp(spin) < 1e-5 and np.ptp(energy) < 1e-5


def test_coulomb_friction_work_depends_on_the_path():
    """-mu m g times the length: R pi/2 on the quarter circle, R sqrt(2) on the chord."""
    model, results = TRIAL.derived("friction_on_a_path")
    m, R, mu = _symbols(model, "m R mu")
    g = sp.Rational(981, 100)
    assert equal(results["W_arc"].value, -mu * m * g * R * sp.pi / 2)
    assert equal(results["W_line"].value, -mu * m * g * R * sp.sqrt(2))


def test_plate_principal_axes_at_its_corner():
    """About the corner: Ixx = m b^2/3, Iyy = m a^2/3, Izz = m (a^2 + b^2)/3, the
    product m a b/4 (entered negated); the principal moments ascending (Izz, the sum of
    the other two, last) and the axes diagonalizing the tensor, against numpy."""
    model, results = TRIAL.derived("plate_principal_axes")
    m, a, b = _symbols(model, "m a b")
    corner = sp.Matrix(results["IK"].matrix)
    assert _same(corner, sp.Matrix([[m * b**2 / 3, -m * a * b / 4, 0],
                                    [-m * a * b / 4, m * a**2 / 3, 0],
                                    [0, 0, m * (a**2 + b**2) / 3]]))
    moments, axes = sp.Matrix(results["pm"].matrix), sp.Matrix(results["pa"].matrix)
    rng = np.random.default_rng(3)
    for _ in range(3):
        point = dict(zip((m, a, b), rng.uniform(0.5, 2, 3)))
        tensor = np.array(corner.xreplace(point).tolist(), dtype=float)
        found = np.array(moments.xreplace(point).tolist(), dtype=float).ravel()
        assert np.allclose(found, np.linalg.eigvalsh(tensor))
        L = np.array(axes.xreplace(point).evalf().tolist(), dtype=float)
        assert np.allclose(L @ tensor @ L.T, np.diag(found), atol=1e-12)


def test_gyrocompass_settles_on_the_meridian_at_the_closed_form_frequency():
    """A psi'' + (C s Omega cos(lat) - A Omega^2 cos(lat)^2) psi = 0 with s = n +
    Omega cos(lat) the spin about the rotor's axis (cyclic: conserved)."""
    model, results = TRIAL.derived("gyrocompass")
    A, C, W, n, lat = _symbols(model, "A C Omega n lat")
    c = sp.cos(lat)
    zero, w = sp.Matrix(results["w"].matrix)
    assert zero == 0
    assert equal(w**2, (C * (n + W * c) * W * c - A * W**2 * c**2) / A)


def test_cone_written_with_rolls_is_told_to_write_its_one_constraint(capsys, tmp_path):
    text = TRIAL.path("rolling_cone").read_text().replace(
        "constraint dot(vel(C, N, cone), A.y) = 0", "rolls cone on N at C")
    path = tmp_path / "cone.dyn"
    path.write_text(text)
    from dynsym.cli import EXIT_INPUT, main
    assert main(["derive", str(path), "--no-progress"]) == EXIT_INPUT
    err = capsys.readouterr().err
    line = next(i for i, s in enumerate(text.splitlines(), 1) if s.startswith("rolls"))
    assert err.startswith(f"{path}:{line}:1: error: the no-slip constraints along N.x and "
                          "N.y are not independent")
    assert "constraint dot(vel(C, N, cone), U) = 0" in err and "Traceback" not in err


BAD = {
    "impact axis": ("struck_double_pendulum", "e, along N.x", "e, along N.q",
                    "frame N has no axis 'q'"),
    "unknown coordinate": ("arm_inverse_dynamics", "replace(eom(q2), R)",
                           "replace(eom(q3), R)", "unknown name 'q3'"),
    "sequence": ("falling_on_earth", "zxz", "zxq", "unknown rotation sequence"),
    "cases": ("ball_hits_wall", "-1 otherwise", "-1", "expected one of 'if', 'otherwise'"),
    "shape": ("plate_principal_axes", "plate(a, b)", "plate(a, b, c)", "plate"),
    "point for a body": ("plate_principal_axes", "principal_moments(plate)",
                         "principal_moments(G)", "principal_moments cannot take (a point)"),
    "series order": ("falling_on_earth", "motion(x, Omega, 1)", "motion(x, Omega, -1)",
                     "must be a whole number from 1 to 10"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_students_bad_input_is_reported_at_its_line_and_column(case, tmp_path, capsys):
    name, old, new, message = BAD[case]
    path, line, err = TRIAL.refused(name, old, new, tmp_path, capsys)
    assert err.startswith(f"{path}:{line}:") and message in err, err
