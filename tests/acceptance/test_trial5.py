"""A fifth round of problems written as a user would (``tests/acceptance/trial5/``), none
from the catalogue nor the earlier rounds, on what those touched least: 3-D bodies whose
axes are not principal at the point used (a plate turning about its corner, a disc keyed
askew), a gyroscope in gimbals driven by its motor and one precessing steadily, rolling
with its constraint forces (Lagrange's multipliers, a reaction declared as a force and
solved for), the rotating-frame rule in several frames, impacts that catch and strike,
and a free body's spin about its three axes. Each is checked against an independent
value: sympy.physics.mechanics' Kane equations at random signed states, sympy.physics'
vectors, closed forms worked by hand.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial5"))


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _unknowns(eom, state: dict, constants: dict) -> np.ndarray:
    """The accelerations and multipliers of ``M x = f`` at a state (rates put in before
    the coordinates)."""
    frozen = {k: sp.Dummy() for k in state if k.is_Derivative}

    def number(matrix):
        return np.array(matrix.xreplace(constants).subs(frozen).xreplace(
            {**{frozen[k]: state[k] for k in frozen}, **state}), dtype=float)
    return np.linalg.solve(number(eom.mass_matrix), number(eom.forcing).ravel())


def _turned(*rotations):
    """A Newtonian frame ``N`` and frames each turned from the one before by an angle
    about one of its axes (``(angle, "z")``, ...), with a point ``O`` fixed in ``N``."""
    frames = [ReferenceFrame("N")]
    for i, (angle, axis) in enumerate(rotations, start=1):
        frames.append(frames[-1].orientnew(f"F{i}", "Axis", [angle, getattr(frames[-1], axis)]))
    origin = Point("O")
    origin.set_vel(frames[0], 0)
    return frames, origin


def _solved(results, instant):
    (solution,) = [s for s in results.solutions if s.instant == instant]
    return {str(k): v for k, v in solution.values}


def test_plate_turning_about_its_corner_by_the_parallel_axis_theorem():
    """About the corner O the product -integral x*z dm is m*a*b/4 (G at a/2, -b/2); the
    bearing moment that keeps the plate turning steadily is m*a*(b*Omega^2/2 - g)/2
    about B.y (dH_O/dt = Omega B.z x H_O against the weight's m*g*a/2)."""
    model, results = TRIAL.derived("plate_on_shaft")
    m, a, b, g, Omega = _symbols(model, "m a b g Omega")
    phi = model.coordinates[0].function
    J = sp.Matrix(results["J"].matrix)
    assert all(equal(J[i, j], e) for (i, j), e in np.ndenumerate(np.array(
        [[m * b**2 / 3, 0, m * a * b / 4], [0, m * (a**2 + b**2) / 3, 0],
         [m * a * b / 4, 0, m * a**2 / 3]], dtype=object)))
    w = sp.Matrix([0, 0, phi.diff(t)])
    assert all(equal(c, e) for c, e in zip(results["H"].components, J * w))
    solved = _solved(results, "turning")
    assert equal(solved["My"], m * a * (b * Omega**2 / 2 - g) / 2)
    assert solved["Mx"] == 0 and solved["T"] == 0


def test_disc_keyed_askew_needs_the_bearing_moment_of_eulers_equations():
    """H = R diag(A, A, C) R^T w in the shaft's axes; the steady bearing moment is
    Omega S.z x H: (C - A) Omega^2 sin(alpha) cos(alpha) about S.x, C = m r^2/2,
    A = m r^2/4."""
    model, results = TRIAL.derived("skew_disc")
    m, r, alpha, Omega = _symbols(model, "m r alpha Omega")
    phi = model.coordinates[0].function
    R = sp.Matrix([[1, 0, 0], [0, sp.cos(alpha), -sp.sin(alpha)],
                   [0, sp.sin(alpha), sp.cos(alpha)]])          # D's axes in S
    H = R * sp.diag(m * r**2 / 4, m * r**2 / 4, m * r**2 / 2) * R.T * sp.Matrix(
        [0, 0, phi.diff(t)])
    assert all(equal(c, e) for c, e in zip(results["H"].components, H))
    solved = _solved(results, "steady")
    assert equal(solved["Mx"], m * r**2 * Omega**2 * sp.sin(alpha) * sp.cos(alpha) / 4)
    assert solved["My"] == 0 and solved["T"] == 0


def test_gimbals_and_motor_agree_with_sympy_mechanics():
    al, be, ps = dynamicsymbols("alpha beta psi")
    J1, J2, J3, A, C, m, T = sp.symbols("J1 J2 J3 A C m T")
    (N, G1, G2, R), O = _turned((al, "z"), (be, "x"), (ps, "z"))
    bodies = [RigidBody("outer", O, G1, m, (inertia(G1, 0, 0, J1), O)),
              RigidBody("inner", O, G2, m, (inertia(G2, J2, J2, J3), O)),
              RigidBody("rotor", O, R, m, (inertia(R, A, A, C), O))]
    TRIAL.agree("gimbal_gyro", kane([al, be, ps], bodies, [(R, T * G2.z), (G2, -T * G2.z)], N),
                signed_constants={"T"})


def test_gimbals_simulation_keeps_the_vertical_momentum_and_the_energy(tmp_path):
    """With the motor off, H_z (the find Hz) and T (the find E) stay as they started."""
    from dynsym.cli import main
    out = tmp_path / "gimbal.csv"
    sets = ["T=0", "J1=1", "J2=0.5", "J3=0.7", "A=0.2", "C=0.3", "m=1"]
    assert main(["simulate", str(TRIAL.path("gimbal_gyro")), "--t-end", "5", "-o", str(out),
                 "--no-progress", *[a for s in sets for a in ("--set", s)]]) == 0
    data = np.genfromtxt(out, delimiter=",", names=True)
    model, results = TRIAL.derived("gimbal_gyro")
    values = {c.symbol: float(s.split("=")[1]) for s in sets
              for c in [model.constant(s.split("=")[0])]}
    names = {q: q.func.__name__ for q in (c.function for c in model.coordinates)}
    state = {**{q: data[n] for q, n in names.items()},
             **{derivative(q, 1): data[n + "_1"] for q, n in names.items()}}
    for find in ("Hz", "E"):
        expr = results[find].value.xreplace(values)
        frozen = {k: sp.Dummy() for k in reversed(list(state))}    # rates before angles
        f = sp.lambdify(list(frozen.values()), expr.subs(frozen), "numpy")
        series = f(*[state[k] for k in frozen])
        assert np.ptp(series) < 1e-6 * abs(series[0]), find


def test_differential_drive_cart_agrees_with_sympy_mechanics():
    """Three no-slip constraints (each wheel rolls, the chassis does not skid); x, y and
    phi2 the dependent rates, as dynsym picks them."""
    x, y, th, p1, p2 = dynamicsymbols("x y theta phi1 phi2")
    M, I, mw, r, d, Ia, Id, T1, T2 = sp.symbols("M I mw r d Ia Id T1 T2")
    N = ReferenceFrame("N")
    B = N.orientnew("B", "Axis", [th, N.z])
    W1, W2 = (B.orientnew(f"W{i}", "Axis", [p, B.y]) for i, p in ((1, p1), (2, p2)))
    O = Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", x * N.x + y * N.y + r * N.z)
    G.set_vel(N, G.pos_from(O).dt(N))
    P1, P2 = G.locatenew("P1", d * B.y), G.locatenew("P2", -d * B.y)
    for P in (P1, P2):
        P.v2pt_theory(G, N, B)
    bodies = [RigidBody("chassis", G, B, M, (inertia(B, 0, 0, I), G)),
              RigidBody("wheel1", P1, W1, mw, (inertia(W1, Id, Ia, Id), P1)),
              RigidBody("wheel2", P2, W2, mw, (inertia(W2, Id, Ia, Id), P2))]
    loads = [(W1, T1 * B.y), (B, -T1 * B.y), (W2, T2 * B.y), (B, -T2 * B.y)]
    rolling = [(P.vel(N) + W.ang_vel_in(N).cross(-r * N.z)).dot(B.x)
               for P, W in ((P1, W1), (P2, W2))]
    TRIAL.agree("diff_drive", kane([x, y, th, p1, p2], bodies, loads, N,
                                   dependent=[x, y, p2],
                                   constraints=[*rolling, G.vel(N).dot(B.y)]),
                signed_constants={"T1", "T2"})


def test_sphere_on_an_incline_multipliers_are_the_contact_forces():
    """x'' = 5 g sin(beta)/7; lambda_1 the normal force m g cos(beta), lambda_2 the
    friction -2 m g sin(beta)/7 (up the slope), at random signed states and slopes."""
    model, results = TRIAL.derived("sphere_on_incline")
    eom = results.eom
    m, r, g, beta = _symbols(model, "m r g beta")
    rng = np.random.default_rng(5)
    for _ in range(3):
        constants = {m: rng.uniform(0.5, 2), r: rng.uniform(0.5, 2), g: rng.uniform(0.5, 2),
                     beta: rng.uniform(-1.5, 1.5)}
        state = {}
        for q in eom.coordinates:
            state[q], state[derivative(q, 1)] = rng.uniform(-2, 2, 2)
        xdd, ydd, _, lam1, lam2 = _unknowns(eom, state, constants)
        s, c = np.sin(constants[beta]), np.cos(constants[beta])
        np.testing.assert_allclose([xdd, ydd, lam1, lam2],
                                   [5 * constants[g] * s / 7, 0,
                                    constants[m] * constants[g] * c,
                                    -2 * constants[m] * constants[g] * s / 7], atol=1e-12)


def test_cartesian_pendulum_multiplier_is_the_rod_tension():
    """-2 l lambda_1 = m (v^2/l - g y/l): the tension, at random states on the circle."""
    model, results = TRIAL.derived("cartesian_pendulum")
    eom = results.eom
    m, l, g = _symbols(model, "m l g")
    x, y = eom.coordinates
    rng = np.random.default_rng(3)
    for _ in range(3):
        values = {m: rng.uniform(0.5, 2), l: rng.uniform(0.5, 2), g: rng.uniform(0.5, 2)}
        angle, rate = rng.uniform(-3, 3), rng.uniform(-2, 2)
        L = values[l]
        state = {x: L * np.sin(angle), y: -L * np.cos(angle),
                 derivative(x, 1): L * rate * np.cos(angle),
                 derivative(y, 1): L * rate * np.sin(angle)}
        (lam,) = _unknowns(eom, state, values)[2:]
        tension = values[m] * (L * rate**2 + values[g] * np.cos(angle))
        assert -2 * L * lam == pytest.approx(tension, rel=1e-10)


def test_bug_on_a_disc_on_a_turntable_by_sympy_vectors():
    """The angular acceleration of the compound rotation and the bug's velocity and
    acceleration in three frames, against sympy.physics.vector."""
    model, results = TRIAL.derived("crawling_bug")
    R, W1 = _symbols(model, "R W1")
    q, s = (c.function for c in model.coordinates)
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [W1 * t, N.z])
    D = A.orientnew("D", "Axis", [q, A.x])
    r = R * A.x + s * D.y
    in_A = [A.x, A.y, A.z]
    in_D = [D.x, D.y, D.z]
    expected = {"wD": (D.ang_vel_in(N), in_A), "alpha": (D.ang_acc_in(N), in_A),
                "vA": (r.dt(A), in_D), "vN": (r.dt(N), in_D), "aD": (r.dt(D).dt(D), in_D),
                "aN": (r.dt(N).dt(N), in_D)}
    for name, (vector, basis) in expected.items():
        assert all(equal(c, vector.dot(e)) for c, e in zip(results[name].components, basis)), \
            name
    terms = results["aN"].terms
    total = [sum(term.components[i] for term in terms) for i in range(3)]
    assert all(equal(c, r.dt(N).dt(N).dot(e)) for c, e in zip(total, in_D))
    W2 = model.constant("W2").symbol
    assert results["alphaI"].components == (0, W1 * W2, 0)


def test_block_catching_on_a_curb_by_angular_momentum_about_the_edge():
    """m v h/2 = m (a^2 + h^2)/3 theta': theta' = -3 v h/(2 (a^2 + h^2)), G moving about
    the edge, the energy lost m v^2 (4 a^2 + h^2)/(8 (a^2 + h^2))."""
    model, results = TRIAL.derived("block_hits_curb")
    m, a, h, v = _symbols(model, "m a h v")
    w = -3 * v * h / (2 * (a**2 + h**2))
    assert equal(results["w"].value, w)
    assert equal(results["vx"].value, -w * h / 2)
    assert equal(results["vy"].value, -w * a / 2)
    assert equal(results["dT"].value, -m * v**2 * (4 * a**2 + h**2) / (8 * (a**2 + h**2)))


def test_puck_striking_a_rod_end_by_momentum_and_restitution():
    model, results = TRIAL.derived("puck_strikes_rod")
    M, m, l, u, e = _symbols(model, "M m l u e")
    vG = (1 + e) * m * u / (4 * m + M)
    assert equal(results["vG"].value, vG)
    assert equal(results["w"].value, -3 * vG / l)
    assert equal(results["vP"].value, u - M * vG / m)
    assert equal(results["lost"].value, (1 - e**2) * m * M * u**2 / (2 * (4 * m + M)))


def test_free_body_spin_is_unstable_about_the_intermediate_axis_only():
    """lambda^2 = Omega^2 (C - B)(B - A)/(A C) about B (real: unstable), -Omega^2 (C - A)
    (C - B)/(A B) about C (imaginary: stable)."""
    from dynsym.eom.reduction import linear_model
    model, results = TRIAL.derived("racket")
    A, B, C, Omega = 1, 2, 3, 2
    middle = sorted(complex(e).real for (e,) in results["lam"].matrix)
    assert [middle[0], middle[-1]] == pytest.approx(
        [-Omega * np.sqrt((C - B) * (B - A) / (A * C)), Omega * np.sqrt((C - B) * (B - A)
                                                                        / (A * C))])
    major = linear_model(model, dict(model.instant("major").values)).eigenvalues()
    assert max(abs(z.real) for z in major) < 1e-9
    assert max(abs(z.imag) for z in major) == pytest.approx(
        Omega * np.sqrt((C - A) * (C - B) / (A * B)))


def test_edge_mill_agrees_with_sympy_mechanics_and_its_normal_force_by_hand():
    """Fn = m g + C Omega^2/r: the gyroscopic moment of the spin -L Omega/r about the
    precession, as the solve gives it."""
    ph, be, ps = dynamicsymbols("phi beta psi")
    m, r, L, A, C, g, Fn, Omega = sp.symbols("m r L A C g Fn Omega")
    (N, P, B, D), O = _turned((ph, "z"), (be, "y"), (ps, "x"))
    G = O.locatenew("G", L * B.x)
    G.v2pt_theory(O, N, B)
    down = N.z - N.z.dot(B.x) * B.x
    K = G.locatenew("K", -r * down / sp.sqrt(1 - N.z.dot(B.x)**2))
    K.v2pt_theory(G, N, D)
    TRIAL.agree("edge_mill", kane([ph, be, ps], [RigidBody("disc", G, D, m,
                                                           (inertia(D, C, A, A), G))],
                                  [(G, -m * g * N.z), (K, Fn * N.z)], N, dependent=[ps],
                                  constraints=[K.vel(N).dot(P.y)]),
                signed_constants={"Fn"})
    model, results = TRIAL.derived("edge_mill")
    m, r, C, g, Omega = _symbols(model, "m r C g Omega")
    assert equal(_solved(results, "steady")["Fn"], m * g + C * Omega**2 / r)


def test_gyroscope_steady_precession_and_its_nutation():
    """Omega = m g L/(C s) solved at the level instant; about it, the nutation at
    sqrt((C s/I)^2 + Omega^2), I = A + m L^2 (the find's eigenvalues, the solved Omega
    put in: they came out in Omega, and so did the rates at the instant)."""
    _, results = TRIAL.derived("gyro_precession")
    m, L, A, C, g, s = 2, 0.1, 0.02, 0.03, 9.81, 60
    Omega = m * g * L / (C * s)
    assert float(_solved(results, "level")["Omega"]) == pytest.approx(Omega)
    assert results["wl"].components[2] == pytest.approx(Omega)
    nutation = np.hypot(C * s / (A + m * L**2), Omega)
    found = sorted(complex(e).imag for (e,) in results["lam"].matrix)
    assert [found[0], found[-1]] == pytest.approx([-nutation, nutation])


@pytest.mark.parametrize("name, result, answer, correct", [
    ("plate_on_shaft", "H", "[m*a*b*phi'/4, 0, m*a^2*phi'/3]", True),
    ("plate_on_shaft", "J", "[[m*b^2/3, 0, -m*a*b/4], [0, m*(a^2+b^2)/3, 0],"
                            " [-m*a*b/4, 0, m*a^2/3]]", False),             # the products
    ("skew_disc", "eom_1", "4*T/(m*r^2) = (2 - sin(alpha)^2)*phi''", True),
    ("skew_disc", "E", "(2 - sin(alpha)^2)*phi'' + 4*T/(m*r^2)", False),    # T's sign
    ("sphere_on_incline", "eom_3", "2*m*r*theta''/5 = lambda_2", True),
    ("sphere_on_incline", "eom_1", "m*x'' = m*g*sin(beta) - lambda_2", False),
    ("crawling_bug", "aN", "-R*W1^2*A.x + W1^2*s*cos(q)*(-cos(q)*D.y + sin(q)*D.z)"
                           " + (s'' - s*q'^2)*D.y + (s*q'' + 2*q'*s')*D.z", False),  # Coriolis
    ("block_hits_curb", "dT", "-m*v^2/2 + 3*m*v^2*h^2/(8*(a^2 + h^2))", True),
    ("puck_strikes_rod", "lost", "(e^2 - 1)*M*m*u^2/(2*(M + 4*m))", False)])
def test_the_checker_on_the_fifth_round(name, result, answer, correct):
    assert TRIAL.verdict(name, result, answer).correct is correct


def test_coin_in_a_steady_turn_solved_then_linearized(capsys):
    """The spin that holds the lean at the yaw rate sympy's equations give for the spin 8
    is 8; about the turn, dynsym eigenvalues gives sympy's Linearizer's nutation
    +-11.6390431j (it refused the turn as 'changes along the reference motion', and the
    matrix it had was off)."""
    import json

    from dynsym.cli import main
    _, results = TRIAL.derived("coin_turn")
    assert float(_solved(results, "turn")["Derivative(theta(t), t)"]) == pytest.approx(8, rel=1e-9)
    assert [float(c) for c in results["vC"].components] == pytest.approx([4, 0, 0])
    assert main(["eigenvalues", str(TRIAL.path("coin_turn")), "turn", "--format",
                 "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["status"] == "neutral"
    assert sorted(im for _, im in data["eigenvalues"] if abs(im) > 1e-6) == pytest.approx(
        [-11.6390431, 11.6390431], rel=1e-8)
