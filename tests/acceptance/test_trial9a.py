"""A ninth round of problems written as a user would (``tests/acceptance/trial9a/``), family
A: rolling, contact and constraints of kinds the earlier rounds had not tried. A cylinder
rolling on a plank that slides on a smooth floor (rolling between two moving bodies, by a
constraint and by ``rolls`` on the plank's frame), a cylinder rolling off a fixed cylinder
(its normal force and friction from Newton's law, the angle where it leaves, a simulation
stopped there), a disc rolling inside a ring a motor turns (the ring's rate drops out), a
top whose tip slides on a smooth floor (a configuration constraint on the tip's height; its
steady precession against the fixed-tip top's), a trebuchet's beam with a hinged
counterweight (linearized about its hanging rest), a block sliding on a wedge with
friction between them (the normal force, an unknown of the solve, sets the friction), and
a spool pulled by its string that rolls toward the pull or away from it. Each
is checked against an independent value: sympy.physics.mechanics, closed forms worked by
hand in the docstrings, scipy's integration of the hand equations.
"""

from __future__ import annotations

import json
import random
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, ReferenceFrame, RigidBody, dynamicsymbols,
                                     inertia)

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import fixed_origin, kane, located, ours
from .trials import Trial, given, named, rates, run, symbols

TRIAL = Trial(Path(__file__).with_name("trial9a"))
G_EARTH = 9.81


def _derived_text(tmp_path, name, *replacements):
    """The problem's results once each ``(old, new)`` of ``replacements`` is made in its
    file."""
    import dynsym
    text = TRIAL.path(name).read_text()
    for old, new in replacements:
        assert old in text
        text = text.replace(old, new)
    path = tmp_path / f"{name}.dyn"
    path.write_text(text)
    return dynsym.derive(dynsym.load(path))


def test_cylinder_rolling_on_a_pulled_plank_by_the_closed_form(capsys, tmp_path):
    """By hand, the plank's friction f on the cylinder: m a_G = f, (m r^2/2) phi'' = f r,
    and the contact kept on the plank, a_G + r phi'' = a_plank: f = m a_plank/3, and
    M a_plank = F - f. The plank runs at 3F/(3M + m), the cylinder's centre at a third of
    that (s'' = -2F/(3M + m) along the plank), phi'' = 2F/(r (3M + m)). At random signed
    states and forces; against sympy's Kane equations with phi' dependent; the same
    equations from ``rolls cylinder on P at C`` with the plank a body whose frame P moves
    with it; simulated, x = 3F t^2/(2 (3M + m))."""
    model, results = TRIAL.derived("cylinder_on_plank")
    m, M, r, F = symbols(model, "m M r F")
    (x, dx), (s, ds), (phi, dphi) = rates(model)
    eom = results.eom
    assert equal(results["vC"].components[0], dx + ds + r * dphi)
    assert equal(results["T"].value.subs(dphi, -ds / r),
                 M * dx**2 / 2 + m * (dx + ds)**2 / 2 + m * ds**2 / 4)
    qx, qs, qphi = dynamicsymbols("x s phi")
    mt, Mt, rt, Ft, gt = sp.symbols("m M r F g")
    N = ReferenceFrame("N")
    D = N.orientnew("D", "Axis", [qphi, N.z])
    O = fixed_origin(N)
    K = located(O, "K", qx * N.x, N)
    Gp = located(O, "G", (qx + qs) * N.x + rt * N.y, N)
    cylinder = RigidBody("c", Gp, D, mt, (inertia(D, 0, 0, mt * rt**2 / 2), Gp))
    reference = kane([qx, qs, qphi], [Particle("plank", K, Mt), cylinder],
                     [(K, Ft * N.x - Mt * gt * N.y), (Gp, -mt * gt * N.y)], N,
                     dependent=[qphi], constraints=[qs.diff(t) + rt * qphi.diff(t)])
    rng = random.Random(91)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), M: rng.uniform(0.5, 2), r: rng.uniform(0.3, 2),
                  F: rng.uniform(-3, 3), **given(model)}
        state = {x: rng.uniform(-2, 2), s: rng.uniform(-2, 2), phi: rng.uniform(-3, 3),
                 dx: rng.uniform(-2, 2), ds: rng.uniform(-2, 2)}
        state[dphi] = -state[ds] / values[r]
        found = ours(eom, state, values)
        plank = 3 * values[F] / (3 * values[M] + values[m])
        assert found == pytest.approx([plank, -2 * plank / 3, 2 * plank / (3 * values[r])])
        assert found == pytest.approx(reference(state, named(values)))
    plank_body = ("particle K, mass M", "frame P = rotate(N, z, 0) origin K\n"
                  "body plank: frame P, center K, mass M, inertia 0, 0, 0")
    contact = ("constraint dot(vel(C, N, cylinder) - vel(K, N), N.x) = 0",
               "rolls cylinder on P at C")
    by_rolls = _derived_text(tmp_path, "cylinder_on_plank", plank_body, contact).eom
    assert by_rolls.mass_matrix == eom.mass_matrix and by_rolls.forcing == eom.forcing
    data = TRIAL.simulated(capsys, tmp_path, "cylinder_on_plank", "--set", "m=1", "--set", "M=2",
                      "--set", "r=0.3", "--set", "F=2", "--t-end", "2")
    assert np.allclose(data["x"], 3 * 2 / (3 * 2 + 1) * data["t"]**2 / 2, atol=1e-8)
    assert np.allclose(data["s"], -2 * 2 / (3 * 2 + 1) * data["t"]**2 / 2, atol=1e-8)
    assert np.allclose(data["s'"] + 0.3 * data["phi'"], 0, atol=1e-9)


def test_cylinder_rolling_off_a_fixed_cylinder_leaves_it_at_acos_4_7(capsys, tmp_path):
    """By hand: rolling, (R + r) theta' = r phi'; the energy from rest at the top,
    (3/4) m (R + r)^2 theta'^2 = m g (R + r)(1 - cos(theta)); Newton along the line of
    centres m g cos(theta) - Nf = m (R + r) theta'^2, across it m (R + r) theta'' =
    m g sin(theta) + Ff with theta'' = 2 g sin(theta)/(3 (R + r)): Nf = m g (7 cos(theta) -
    4)/3, Ff = -m g sin(theta)/3, and Nf = 0 at cos(theta) = 4/7. The equations against
    sympy's Kane equations (phi' dependent); the JSON's and the LaTeX document's solutions
    the same; simulated from
    theta0 = 0.01 and stopped where the normal force vanishes, cos(theta) = 4 cos(theta0)/7."""
    model, results = TRIAL.derived("cylinder_on_cylinder")
    m, r, R = symbols(model, "m r R")
    (th, dth), (phi, dphi) = rates(model)
    g = sp.Rational(981, 100)
    (normal, friction), ((_, leaves),) = (s.values for s in results.solutions)
    assert equal(normal[1], m * g * (7 * sp.cos(th) - 4) / 3)
    assert equal(friction[1], -m * g * sp.sin(th) / 3)
    assert leaves == sp.acos(sp.Rational(4, 7))
    qt, qp = dynamicsymbols("theta phi")
    mt, rt, Rt, gt = sp.symbols("m r R g")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [-qt, N.z])
    D = N.orientnew("D", "Axis", [-qp, N.z])
    O = fixed_origin(N)
    Gp = located(O, "G", (Rt + rt) * A.y, N)
    wheel = RigidBody("w", Gp, D, mt, (inertia(D, 0, 0, mt * rt**2 / 2), Gp))
    Cp = Gp.locatenew("C", -rt * A.y)
    Cp.v2pt_theory(Gp, N, D)
    reference = kane([qt, qp], [wheel], [(Gp, -mt * gt * N.y)], N, dependent=[qp],
                     constraints=[Cp.vel(N).dot(A.x)])
    rng = random.Random(92)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), r: rng.uniform(0.3, 2), R: rng.uniform(0.3, 2),
                  **given(model)}
        state = {th: rng.uniform(-3, 3), phi: rng.uniform(-3, 3), dth: rng.uniform(-2, 2)}
        state[dphi] = (values[R] + values[r]) * state[dth] / values[r]
        found = ours(results.eom, state, values)
        assert found == pytest.approx(reference(state, named(values)))
        assert found[0] == pytest.approx(2 * G_EARTH * np.sin(state[th])
                                         / (3 * (values[R] + values[r])))
    report = json.loads(run(capsys, "derive", str(TRIAL.path("cylinder_on_cylinder")),
                             "--format", "json", "--no-progress"))
    names = {sp.Symbol(s.name): s for s in (m, r, R)}
    names[sp.Function("theta")(sp.Symbol("t"))] = th
    solved = {v["unknown"]: sp.sympify(v["value"]).xreplace(names)
              for s in report["solutions"] for v in s["values"]}
    assert equal(solved["Nf"], normal[1]) and equal(solved["Ff"], friction[1])
    assert solved["theta"] == leaves
    document = run(capsys, "latex", str(TRIAL.path("cylinder_on_cylinder")), "--format",
                    "markdown", "--no-progress")
    assert r"\mathrm{Nf} = 3.27 m \left(7 \cos{\left(\theta \right)} - 4\right)" in document
    assert r"\theta = \operatorname{acos}{\left(\frac{4}{7} \right)}" in document
    data = TRIAL.simulated(capsys, tmp_path, "cylinder_on_cylinder", "--set", "m=1", "--set",
                      "r=0.2", "--set", "R=1", "--t-end", "10",
                      "--stop-when", "g*cos(theta) - (R + r)*theta'^2")
    last = data[-1]
    assert last["t"] < 9 and np.cos(last["theta"]) == pytest.approx(4 * np.cos(0.01) / 7,
                                                                   rel=1e-6)
    assert np.allclose(1.2 * data["theta'"], 0.2 * data["phi'"], atol=1e-9)


def test_disc_rolling_in_a_turning_ring_swings_as_if_the_ring_stood_still(capsys, tmp_path):
    """The contact moves with the ring's point under it, r phi' + (R - r) theta' =
    R Omega; Omega constant, phi'' = -(R - r) theta''/r as in a still ring, so by hand
    (3/2) m (R - r)^2 theta'' = -m g (R - r) sin(theta) whatever Omega (signed here). At
    random states against sympy's Kane equations; ``dynsym eigenvalues`` at the bottom
    gives +-i sqrt(2 g/(3 (R - r))) for every Omega; simulated, theta against scipy's
    integration of the hand equation and the contact kept on the ring."""
    from scipy.integrate import solve_ivp
    model, results = TRIAL.derived("disc_in_turning_ring")
    m, r, R, W = symbols(model, "m r R Omega")
    (th, dth), (phi, dphi) = rates(model)
    assert equal(results["vC"].components[0], r * dphi + (R - r) * dth)
    qt, qp = dynamicsymbols("theta phi")
    mt, rt, Rt, Wt, gt = sp.symbols("m r R Omega g")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [qt, N.z])
    B = N.orientnew("B", "Axis", [Wt * t, N.z])
    D = N.orientnew("D", "Axis", [qp, N.z])
    O = fixed_origin(N)
    Gp = located(O, "G", -(Rt - rt) * A.y, N)
    contact = Gp.locatenew("C", -rt * A.y)
    contact.v2pt_theory(Gp, N, D)
    ring_point = O.locatenew("Cr", -Rt * A.y)
    ring_point.set_vel(N, B.ang_vel_in(N).cross(ring_point.pos_from(O)))
    disc = RigidBody("d", Gp, D, mt, (inertia(D, 0, 0, mt * rt**2 / 2), Gp))
    slip = (contact.vel(N) - ring_point.vel(N)).dot(A.x)
    reference = kane([qt, qp], [disc], [(Gp, -mt * gt * N.y)], N, dependent=[qp],
                     constraints=[slip])
    rng = random.Random(93)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), r: rng.uniform(0.1, 0.4), R: rng.uniform(0.6, 2),
                  W: rng.uniform(-3, 3), t: rng.uniform(-2, 2), **given(model)}
        state = {th: rng.uniform(-3, 3), phi: rng.uniform(-3, 3), dth: rng.uniform(-2, 2)}
        state[dphi] = (values[R] * values[W]
                       - (values[R] - values[r]) * state[dth]) / values[r]
        found = ours(results.eom, state, values)
        assert found == pytest.approx(reference(state, {**named(values), t: values[t]}))
        assert found[0] == pytest.approx(-2 * G_EARTH * np.sin(state[th])
                                         / (3 * (values[R] - values[r])))
    frequency = np.sqrt(2 * G_EARTH / (3 * 0.8))
    for rate in ("-2", "0", "5"):
        report = json.loads(run(
            capsys, "eigenvalues", str(TRIAL.path("disc_in_turning_ring")), "S", "--set",
            "m=1", "--set", "r=0.2", "--set", "R=1", "--set", f"Omega={rate}", "--format",
            "json"))
        assert sorted(complex(*e).imag for e in report["eigenvalues"]) == pytest.approx(
            [-frequency, frequency])
        assert all(abs(complex(*e).real) < 1e-9 for e in report["eigenvalues"])
    data = TRIAL.simulated(capsys, tmp_path, "disc_in_turning_ring", "--set", "m=1", "--set",
                      "r=0.2", "--set", "R=1", "--set", "Omega=3", "--t-end", "4")

    def hand(time, z):
        return [z[1], -2 * G_EARTH * np.sin(z[0]) / (3 * 0.8)]
    expected = solve_ivp(hand, (0, 4), [0.5, 0], t_eval=data["t"], rtol=1e-11, atol=1e-12)
    assert np.allclose(data["theta"], expected.y[0], atol=1e-6)
    assert np.allclose(0.2 * data["phi'"] + 0.8 * data["theta'"], 3, atol=1e-8)


def _slow_precession(moment, C, w3, weight_arm, angle):
    """The slower root psi' of m g h = psi' (C w3 - moment psi' cos(theta))."""
    return (C * w3 - sp.sqrt(C**2 * w3**2 - 4 * moment * weight_arm * sp.cos(angle))) / (
        2 * moment * sp.cos(angle))


def test_top_sliding_on_a_smooth_floor_precesses_with_its_central_moment(capsys, tmp_path):
    """No horizontal force: x'' = y'' = 0 and z = h cos(theta) by the tip's constraint.
    The steady precession's rate solves m g h = psi' (C w3 - A psi' cos(theta0)), with
    the central moment A where the fixed-tip top (the same file, its tip held at O) has
    A + m h^2. Against sympy's Kane equations in the five coordinates left once z = h
    cos(theta) is put in, at random signed states; simulated at the slow rate, the axis
    keeps its tilt, G its place and the tip the floor."""
    model, results = TRIAL.derived("top_on_smooth_floor")
    m, h, A, C, w3, th0 = symbols(model, "m h A C w3 th0")
    g = sp.Rational(981, 100)
    (((_, rate),),) = (s.values for s in results.solutions)
    assert equal(rate.subs(th0, 0.4), _slow_precession(A, C, w3, m * g * h, 0.4))
    fixed = _derived_text(
        tmp_path, "top_on_smooth_floor", ("coordinates x, y, z,", "coordinates"),
        ("point G = O + x*N.x + y*N.y + z*N.z", "point G = O + h*B.z"),
        ("constraint dot(pos(K), N.z) = 0\n", ""), ("th0, x' = 0, y' = 0,", "th0,"),
        ("where 2*A*", "where 2*(A + m*h^2)*"),
        ("initial x = 0, y = 0, z = 0.1*cos(0.3), ", "initial "),
        ("x' = 0, y' = 0, \\\n    z' = 0, ", ""))
    (((_, fixed_rate),),) = (s.values for s in fixed.solutions)
    assert equal(fixed_rate.subs(th0, 0.4),
                 _slow_precession(A + m * h**2, C, w3, m * g * h, 0.4))
    (x, dx), (y, dy), (z, dz), (psi, dpsi), (th, dth), (phi, dphi) = rates(model)
    qx, qy, qpsi, qth, qphi = dynamicsymbols("x y psi theta phi")
    mt, ht, At, Ct, gt = sp.symbols("m h A C g")
    N = ReferenceFrame("N")
    B = ReferenceFrame("B")
    B.orient_body_fixed(N, (qpsi, qth, qphi), "zxz")
    Gp = located(fixed_origin(N), "G", qx * N.x + qy * N.y + ht * sp.cos(qth) * N.z, N)
    top = RigidBody("top", Gp, B, mt, (inertia(B, At, At, Ct), Gp))
    reference = kane([qx, qy, qpsi, qth, qphi], [top], [(Gp, -mt * gt * N.z)], N)
    rng = random.Random(94)
    for _ in range(4):
        values = {m: rng.uniform(0.5, 2), h: rng.uniform(0.3, 2), A: rng.uniform(0.5, 2),
                  C: rng.uniform(0.5, 2), w3: 0, th0: 0, **given(model)}
        state = {q: rng.uniform(-2, 2) for q in (x, y, psi, phi, dx, dy, dpsi, dth, dphi)}
        state[th] = rng.uniform(0.2, 2.9)
        state[z] = values[h] * np.cos(state[th])
        state[dz] = -values[h] * np.sin(state[th]) * state[dth]
        ax, ay, az, apsi, ath, aphi = ours(results.eom, state, values)
        assert [ax, ay, apsi, ath, aphi] == pytest.approx(reference(state, named(values)))
        assert az == pytest.approx(-values[h] * (np.cos(state[th]) * state[dth]**2
                                                  + np.sin(state[th]) * ath))
    steady = float(_slow_precession(0.002, 0.004, 50, 9.81 * 0.1, 0.3))
    data = TRIAL.simulated(capsys, tmp_path, "top_on_smooth_floor", "--set", "m=1", "--set",
                      "h=0.1", "--set", "A=0.002", "--set", "C=0.004", "--set", "w3=50",
                      "--set", "th0=0.3", "--init", f"psi'={steady}",
                      "--init", f"phi'={50 - steady * np.cos(0.3)}", "--t-end", "2")
    assert np.ptp(data["theta"]) < 1e-6 and np.ptp(data["x"]) + np.ptp(data["y"]) == 0
    assert np.allclose(data["psi'"], steady, rtol=1e-5)
    assert np.allclose(data["z"] - 0.1 * np.cos(data["theta"]), 0, atol=1e-9)


def test_trebuchet_with_a_hinged_counterweight_against_sympy_and_its_hanging_modes(
        capsys, tmp_path):
    """The beam's moment about O, mb (a^2 - a b + b^2)/3 (a rod of length a + b, its
    centre (b - a)/2 from O) + M a^2 + m b^2; V = g (m b - M a + mb (b - a)/2) sin(q1)
    - M g c cos(q2). Hanging (q1 = pi/2, q2 = 0): M0 = [[I_O, M a c], [M a c, M c^2]],
    K0 = diag(g (M a - m b - mb (b - a)/2), M g c), and ``dynsym linearize``'s A is
    [[0, 1], [-M0^-1 K0, 0]]. The equations against sympy's Kane equations at random
    signed states; ``dynsym check`` on a student's T and V, one right, one with cos(q1)."""
    model, results = TRIAL.derived("trebuchet")
    mb, M, m, a, b, c = symbols(model, "mb M m a b c")
    (q1, d1), (q2, d2) = rates(model)
    g = sp.Rational(981, 100)
    moment = mb * (a**2 - a * b + b**2) / 3 + M * a**2 + m * b**2
    assert equal(results["T"].value, moment * d1**2 / 2 + M * c**2 * d2**2 / 2
                 + M * a * c * sp.sin(q1 - q2) * d1 * d2)
    assert equal(results["V"].value, g * (m * b - M * a + mb * (b - a) / 2) * sp.sin(q1)
                 - M * g * c * sp.cos(q2))
    p1, p2 = dynamicsymbols("q1 q2")
    mbt, Mt, mt, at, bt, ct, gt = sp.symbols("mb M m a b c g")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [p1, N.z])
    L = N.orientnew("L", "Axis", [p2, N.z])
    O = fixed_origin(N)
    points = {name: located(O, name, where, N) for name, where in (
        ("W", -at * A.x - ct * L.y), ("P", bt * A.x), ("G", (bt - at) / 2 * A.x))}
    length = at + bt
    beam = RigidBody("beam", points["G"], A, mbt,
                     (inertia(A, 0, mbt * length**2 / 12, mbt * length**2 / 12), points["G"]))
    loads = [(points["G"], -mbt * gt * N.y), (points["W"], -Mt * gt * N.y),
             (points["P"], -mt * gt * N.y)]
    TRIAL.agree("trebuchet", kane([p1, p2], [beam, Particle("W", points["W"], Mt),
                                             Particle("P", points["P"], mt)], loads, N))
    values = {"mb": 2, "M": 20, "m": 1, "a": 1, "b": 3, "c": 0.8}
    report = json.loads(run(capsys, "linearize", str(TRIAL.path("trebuchet")), "S",
                             *(f"--set={k}={v}" for k, v in values.items()),
                             "--format", "json"))
    numbers = {s: values[s.name] for s in (mb, M, m, a, b, c)}
    mass = sp.Matrix([[moment, M * a * c], [M * a * c, M * c**2]]).xreplace(numbers)
    stiffness = sp.diag(g * (M * a - m * b - mb * (b - a) / 2), M * g * c).xreplace(numbers)
    lower = -np.array(mass.inv() * stiffness, dtype=float)
    expected = np.block([[np.zeros((2, 2)), np.eye(2)], [lower, np.zeros((2, 2))]])
    assert report["states"] == ["q1", "q2", "q1'", "q2'"]
    assert np.allclose(np.array(report["A"]), expected, rtol=1e-12, atol=1e-12)
    answers = tmp_path / "answers.toml"
    kinetic = ("M*c^2*q2'^2/2 + M*a*c*sin(q1 - q2)*q1'*q2' "
               "+ (M*a^2 + m*b^2 + mb*(a^2 - a*b + b^2)/3)*q1'^2/2")
    answers.write_text(f'[answers]\nT = "{kinetic}"\n'
                       'V = "g*(m*b - M*a + mb*(b - a)/2)*cos(q1) - M*g*c*cos(q2)"\n')
    from dynsym.cli import main
    capsys.readouterr()
    main(["check", str(TRIAL.path("trebuchet")), "--answers", str(answers), "--format",
          "json"])
    verdicts = {v["name"]: v for v in json.loads(capsys.readouterr().out)["results"]}
    assert verdicts["T"]["correct"] and not verdicts["V"]["correct"]


def test_block_sliding_on_a_wedge_with_friction_by_the_hand_newton_equations(capsys):
    """By hand, with W.x down the face: the block's m (x'' N.x + s'' W.x) = Nf W.y -
    mu Nf W.x - m g N.y (two components) and the wedge's M x'' = -(Nf W.y - mu Nf W.x).N.x,
    solved by sympy for x'', s'' and Nf: the wedge recoils while the block slides down,
    x'' = -m g cos(alpha) (sin(alpha) - mu cos(alpha))/(M + m sin^2 - m mu sin cos). The
    solve's three values against them at random signed friction coefficients and angles
    (mu is declared positive: both signs of sin - mu cos); the text shows them, the JSON
    agrees."""
    model, results = TRIAL.derived("block_on_wedge_friction")
    m, M, al, mu = symbols(model, "m M alpha mu")
    (x, _), (s, _) = rates(model)
    g = sp.Rational(981, 100)
    ax, as_, normal = sp.symbols("ax as N")
    down = sp.Matrix([sp.cos(al), -sp.sin(al)])
    out = sp.Matrix([sp.sin(al), sp.cos(al)])
    push = normal * out - mu * normal * down
    block = m * (ax * sp.Matrix([1, 0]) + as_ * down) - push - m * g * sp.Matrix([0, -1])
    wedge = M * ax + push[0]
    hand = sp.solve([block[0], block[1], wedge], [ax, as_, normal], dict=True)[0]
    (solved,) = results.solutions
    found = dict(solved.values)
    Nf = model.constant("Nf").symbol
    pairs = ((Nf, normal), (derivative(x, 2), ax), (derivative(s, 2), as_))
    assert set(found) == {ours for ours, _ in pairs}
    for ours_, unknown in pairs:
        assert equal(found[ours_], hand[unknown]), ours_
    assert equal(hand[ax], -m * g * sp.cos(al) * (sp.sin(al) - mu * sp.cos(al))
                 / (M + m * sp.sin(al)**2 - m * mu * sp.sin(al) * sp.cos(al)))
    text = run(capsys, "derive", str(TRIAL.path("block_on_wedge_friction")), "--no-progress")
    assert "[solve] at I" in text and "Nf = " in text and "Traceback" not in text
    report = json.loads(run(capsys, "derive", str(TRIAL.path("block_on_wedge_friction")),
                             "--format", "json", "--no-progress"))
    names = {sp.Symbol(c.name): c for c in (m, M, al, mu)}
    values = {v["unknown"]: sp.sympify(v["value"]).xreplace(names)
              for v in report["solutions"][0]["values"]}
    assert equal(values["Nf"], hand[normal])


def test_spool_pulled_by_its_string_rolls_toward_or_away_from_the_pull(capsys, tmp_path):
    """By hand, the floor's friction Ff along N.x at the rim's bottom: m x'' = F cos(beta)
    + Ff, m k^2 phi'' = F b + R Ff (the string leaves the hub where its radius is normal to
    the pull: a moment b F), and rolling, x'' = -R phi''. So x'' = F R (R cos(beta) -
    b)/(m (R^2 + k^2)): toward the pull for cos(beta) > b/R, away from it below (the spool
    paradox). The solve's x'' and Ff against sympy's solution of these at random signed
    forces and angles; the checker takes x'' written over R and refuses it without the
    hub's moment; simulated at beta = 0.5 and 1.4 (b/R = 1/3), x = x'' t^2/2."""
    model, results = TRIAL.derived("spool")
    m, k, R, b, F, beta = symbols(model, "m k R b F beta")
    (x, _), (phi, _) = rates(model)
    ax, aphi, friction = sp.symbols("ax aphi Ff")
    hand = sp.solve([m * ax - F * sp.cos(beta) - friction,
                     m * k**2 * aphi - F * b - R * friction, ax + R * aphi],
                    [ax, aphi, friction], dict=True)[0]
    (solved,) = results.solutions
    found = dict(solved.values)
    assert equal(found[derivative(x, 2)], hand[ax])
    assert equal(found[model.constant("Ff").symbol], hand[friction])
    assert equal(hand[ax], F * R * (R * sp.cos(beta) - b) / (m * (R**2 + k**2)))
    assert TRIAL.verdict("spool", "x''", "F*(cos(beta) - b/R)/(m*(1 + k^2/R^2))").correct
    assert not TRIAL.verdict("spool", "x''", "F*cos(beta)/(m*(1 + k^2/R^2))").correct
    for angle in (0.5, 1.4):
        data = TRIAL.simulated(capsys, tmp_path, "spool", "--set", "m=1", "--set", "k=0.2",
                          "--set", "R=0.3", "--set", "b=0.1", "--set", "F=2", "--set",
                          f"beta={angle}", "--t-end", "1")
        rate = 2 * 0.3 * (0.3 * np.cos(angle) - 0.1) / (0.3**2 + 0.2**2)
        assert np.sign(rate) == (1 if angle < np.arccos(1 / 3) else -1)
        assert np.allclose(data["x"], rate * data["t"]**2 / 2, atol=1e-9)
        assert np.allclose(data["x'"] + 0.3 * data["phi'"], 0, atol=1e-9)


#: A user's slip: (file, text, its replacement, the line the error is at, what it says).
BAD = {
    "rolls on a curved track": (
        "cylinder_on_cylinder", "constraint dot(vel(C, N, wheel), A.x) = 0",
        "rolls wheel on N at C", "rolls", "the contact's normal lies in it, a wheel "
                                          "rolling on a cylinder or in a ring"),
    "contact point off the body": (
        "cylinder_on_cylinder", "point C = G - r*A.y", "point C = O + R*A.y",
        "solve Nf", "Nf, Ff appear in none of them"),
    "frequency with a constraint": (
        "disc_in_turning_ring", "initial theta", "find p = frequency(S)\ninitial theta",
        "find p", "not defined in its coordinates"),
    "precession root not picked": (
        "top_on_smooth_floor", " where 2*A*cos(th0)*psi' < C*w3", "", "solve psi'",
        "picks one (e.g. where 2*A*cos(th0)*psi' < C*w3, or > for the other)"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_users_slip_is_reported_at_its_line(case, tmp_path, capsys):
    name, old, new, at, message = BAD[case]
    path, _, err = TRIAL.refused(name, old, new, tmp_path, capsys)
    line = next(i for i, s in enumerate(path.read_text().splitlines(), 1) if s.startswith(at))
    assert err.startswith(f"{path}:{line}:") and message in err, err
    assert "Traceback" not in err
