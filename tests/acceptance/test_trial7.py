"""A seventh round of problems written as a user would (``tests/acceptance/trial7/``), on
what the earlier rounds touched least: a central-force orbit (its circular orbit's radial
frequency), constraint forces found by Newton's law at an instant (a particle leaving a
sphere at acos(2/3), a bead pushed by a turning rod), a nonholonomic sleigh, bearing
reactions of a rotor spun about an axis that is not principal, a free body's
intermediate-axis instability, a six-coordinate free body with a general inertia tensor, a
double pendulum on a cart stabilized by LQR from its A and B, a statics problem (a toggle
held by a spring: its equilibrium and stiffness), a ten-link chain built in Python with
sympy and written as a standalone C simulator, and a student's bad input. Each is checked
against an independent value: sympy.physics.mechanics, closed forms worked by hand,
scipy's Riccati solver.
"""

from __future__ import annotations

import json
import random
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Point, ReferenceFrame, RigidBody, dynamicsymbols,
                                     inertia)

from dynsym.model.symbols import derivative, t

from ..models import pendulum
from .answers import equal
from .mechanics import kane, ours
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial7"))


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _rates(model):
    return [(q.function, derivative(q.function, 1)) for q in model.coordinates]


def test_circular_orbit_radial_frequency_is_the_orbital_rate():
    """In the inverse-square field the circular orbit r0 turns at Omega = sqrt(mu/r0^3) and
    a small radial disturbance oscillates at Omega too (the orbit closes: an ellipse). The
    frequencies of det(K0 - w^2 M0) alone named it unstable with w^2 = -3 mu/r0^3: the
    Coriolis coupling of r and theta' was left out."""
    model, results = TRIAL.derived("kepler")
    m, mu, r0 = _symbols(model, "m mu r0")
    (r, dr), (th, dth) = _rates(model)
    assert equal(results["T"].value, m * (dr**2 + r**2 * dth**2) / 2)
    assert equal(results["V"].value, -mu * m / r)
    assert equal(results["h"].components[2], m * r**2 * dth)
    Omega = sp.sqrt(mu / r0**3)
    assert [sp.simplify(w - e) for w, e in zip(sp.Matrix(results["w"].matrix), [0, Omega])] == [0, 0]
    assert sorted(sp.simplify(e / (sp.I * Omega)) for e in sp.Matrix(results["lam"].matrix)
                  if e != 0) == [-1, 1]
    assert not results["w"].steps                       # no mode named unstable
    right = "m*r'' + m*mu/r^2 - m*r*theta'^2"
    assert TRIAL.verdict("kepler", "EOM_r", right).correct
    assert not TRIAL.verdict("kepler", "EOM_r", right.replace("+ m*mu", "- m*mu")).correct


def test_circular_orbit_simulated_keeps_energy_and_angular_momentum(capsys, tmp_path):
    from dynsym.cli import main
    out = tmp_path / "kepler.csv"
    assert main(["simulate", str(TRIAL.path("kepler")), "--set", "m=1", "--set", "mu=1",
                 "--set", "r0=1", "--t-end", "8", "-o", str(out), "--no-progress"]) == 0
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert data.dtype.names == ("t", "r", "theta", "r_1", "theta_1")
    energy = (data["r_1"] ** 2 + (data["r"] * data["theta_1"]) ** 2) / 2 - 1 / data["r"]
    momentum = data["r"] ** 2 * data["theta_1"]
    assert np.ptp(energy) < 1e-6 and np.ptp(momentum) < 1e-6
    # the orbit from r = 1 at 1.2 times the circular rate: apoapsis by the closed form
    h, E = 1.2, energy[0]
    apo = (-1 - np.sqrt(1 + 2 * E * h**2)) / (2 * E)
    assert data["r"].max() == pytest.approx(apo, rel=1e-3)


def test_particle_leaves_the_sphere_where_the_normal_force_vanishes():
    """N = m g (3 cos(theta) - 2) by Newton's law along the radius with theta'^2 from the
    energy; it vanishes at acos(2/3). The two roots of cos = 2/3 were offered with the hint
    'where theta > 0', the condition the file gave already."""
    model, results = TRIAL.derived("sphere_slide")
    (m,) = _symbols(model, "m")
    th = model.coordinates[0].function
    g = sp.Rational(981, 100)
    (normal,), (leaves,) = (s.values for s in results.solutions)
    assert equal(normal[1], m * g * (3 * sp.cos(th) - 2))
    assert leaves[1] == sp.acos(sp.Rational(2, 3))
    from dynsym.errors import SolveError
    from dynsym.queries.solve import solve
    text = TRIAL.path("sphere_slide").read_text().replace("where theta < pi", "where theta > 0")
    import dynsym
    broad = dynsym.parse(text)
    with pytest.raises(SolveError) as info:
        solve(broad, broad.queries[-1], {i.name: i for i in broad.instants})
    assert "where theta < 3.1" in info.value.diagnostics[0].hint


def test_the_sphere_in_cartesian_coordinates_by_a_lagrange_multiplier(tmp_path, capsys):
    """The multiplier of x^2 + y^2 = R^2 is N/(2 R), N = m (g y - v^2)/R the normal force,
    at random states on the sphere; simulated from near the top with a stop where N = 0,
    the particle leaves at y = 2 y0/3 (energy). A stop on an acceleration (y'' = 5) was
    never met (the compiled event read y'' as 0)."""
    model, results = TRIAL.derived("sphere_multiplier")
    m, R = _symbols(model, "m R")
    (x, dx), (y, dy) = _rates(model)
    eom = results.eom
    rng = random.Random(11)
    for _ in range(3):
        values = {m: rng.uniform(0.5, 2), R: rng.uniform(0.5, 2), sp.Symbol("g"): 9.81}
        angle, rate = rng.uniform(-3, 3), rng.uniform(-2, 2)
        r = values[R]
        state = {x: r * np.sin(angle), y: r * np.cos(angle),
                 dx: r * rate * np.cos(angle), dy: -r * rate * np.sin(angle)}
        frozen = {k: sp.Dummy() for k in (dx, dy)}
        numbers = {**{frozen[k]: state[k] for k in frozen}, **state, **values,
                   model.constant("g").symbol: 9.81}
        *_, multiplier = np.linalg.solve(
            np.array(eom.mass_matrix.subs(frozen).xreplace(numbers), dtype=float),
            np.array(eom.forcing.subs(frozen).xreplace(numbers), dtype=float).ravel())
        normal = values[m] * (9.81 * state[y] - (r * rate) ** 2) / r
        assert multiplier == pytest.approx(normal / (2 * r), rel=1e-9, abs=1e-12)
    from dynsym.cli import main
    out = tmp_path / "leave.csv"
    for stop in ("g*y - x'^2 - y'^2", "y'' - 5"):
        assert main(["simulate", str(TRIAL.path("sphere_multiplier")), "--set", "m=1",
                     "--set", "R=1", "--t-end", "5", "--stop-when", stop, "-o", str(out),
                     "--no-progress"]) == 0
        last = np.genfromtxt(out, delimiter=",", names=True)[-1]
        if stop.startswith("g"):
            assert last["y"] == pytest.approx(2 * np.sqrt(1 - 1e-4) / 3, rel=1e-7)
        else:           # y'' = (g y - v^2) y - g at v^2 = 2 g (y0 - y)
            y0 = np.sqrt(1 - 1e-4)
            assert (9.81 * last["y"] - 2 * 9.81 * (y0 - last["y"])) * last["y"] - 9.81 \
                == pytest.approx(5, rel=1e-6)
    capsys.readouterr()


def test_chaplygin_sleigh_by_kane_against_its_body_axes_closed_form():
    """With u the forward speed along B.x and w = psi': u' = a w^2,
    w' = -m a u w/(J + m a^2); the sideways speed is a w. At random signed states."""
    model, results = TRIAL.derived("chaplygin_sleigh")
    m, J, a = _symbols(model, "m J a")
    (x, dx), (y, dy), (psi, dpsi) = _rates(model)
    eom = results.eom
    rng = random.Random(3)
    for _ in range(3):
        values = {m: rng.uniform(0.5, 2), J: rng.uniform(0.5, 2), a: rng.uniform(0.3, 2)}
        heading, u, w = (rng.uniform(-2, 2) for _ in range(3))
        c, s = np.cos(heading), np.sin(heading)
        state = {**values, x: rng.uniform(-2, 2), y: rng.uniform(-2, 2), psi: heading,
                 dx: u * c - values[a] * w * s, dy: u * s + values[a] * w * c, dpsi: w}
        frozen = {k: sp.Dummy() for k in (dx, dy, dpsi)}
        numbers = {**{frozen[k]: state[k] for k in frozen}, **state}
        ax, ay, aw = np.linalg.solve(
            np.array(eom.mass_matrix.subs(frozen).xreplace(numbers), dtype=float),
            np.array(eom.forcing.subs(frozen).xreplace(numbers), dtype=float).ravel())
        forward = ax * c + ay * s + w * (-(u * c - values[a] * w * s) * s
                                         + (u * s + values[a] * w * c) * c)
        assert forward == pytest.approx(values[a] * w**2, abs=1e-12)
        assert aw == pytest.approx(-values[m] * values[a] * u * w
                                   / (values[J] + values[m] * values[a] ** 2), abs=1e-12)


def test_rotor_bearing_reactions_of_dynamic_and_static_imbalance():
    """H_O = Omega (-Pzx, -Pyz, Izz + m e^2) in B; dH/dt = Omega^2 (Pyz, -Pzx, 0) is the
    bearings' couple, m e Omega^2 inward their sum: Ax + Cx = -m e Omega^2,
    Ax - Cx = -Omega^2 Pzx/d, Ay = -Cy = -Omega^2 Pyz/(2 d), no drive torque."""
    model, results = TRIAL.derived("unbalanced_rotor")
    m, Pyz, Pzx, e, d, W = _symbols(model, "m Pyz Pzx e d Omega")
    (solution,) = results.solutions
    found = {str(k): v for k, v in solution.values}
    expected = {"Ax": -W**2 * (Pzx / d + m * e) / 2, "Cx": W**2 * (Pzx / d - m * e) / 2,
                "Ay": -W**2 * Pyz / (2 * d), "Cy": W**2 * Pyz / (2 * d), "T": 0}
    assert {k: sp.simplify(found[k] - v) for k, v in expected.items()} == dict.fromkeys(expected, 0)
    assert TRIAL.verdict("unbalanced_rotor", "Ay", "-Omega^2*Pyz/(2*d)").correct
    assert not TRIAL.verdict("unbalanced_rotor", "Ay", "Omega^2*Pyz/(2*d)").correct


def test_free_body_spin_about_its_least_axis_by_declared_speeds(capsys):
    """About the least axis (trial5's racket spun about the other two): the wobble
    s = +-i Omega sqrt((I2 - I1)(I3 - I1)/(I2 I3)) = +-i Omega/sqrt(3), and the angles b, c
    of the axis, seen from the frame spun by a, turn at +-i Omega: b' = w2 + Omega c,
    c' = w3 - Omega b (find eigenvalues gave the wobble alone, its state matrix's top
    block [0, I], while dynsym eigenvalues had both)."""
    model, results = TRIAL.derived("minor_axis_spin")
    (W,) = _symbols(model, "Omega")
    found = [e for e in sp.Matrix(results["lam1"].matrix) if e != 0]
    assert found == [-sp.I * W, -sp.I * W / sp.sqrt(3), sp.I * W / sp.sqrt(3), sp.I * W]
    top = sp.Matrix(results["A1"].matrix)[:3, :]
    assert top == sp.Matrix([[0, 0, 0, 1, 0, 0], [0, 0, W, 0, 1, 0], [0, -W, 0, 0, 0, 1]])
    from dynsym.cli import main
    capsys.readouterr()
    assert main(["eigenvalues", str(TRIAL.path("minor_axis_spin")), "spin1", "--set",
                 "Omega=2", "--format", "json"]) == 0
    table = json.loads(capsys.readouterr().out)["eigenvalues"]
    assert sorted(complex(*e).imag for e in table) == pytest.approx(
        [complex(e.subs(W, 2)).imag for e in found])


def test_six_coordinate_free_body_with_products_of_inertia_agrees_with_sympy_mechanics():
    x, y, z, psi, theta, phi = dynamicsymbols("x y z psi theta phi")
    m, Ixx, Iyy, Izz, Pxy, Pyz, Pzx, k, L0, b, c, g = sp.symbols(
        "m Ixx Iyy Izz Pxy Pyz Pzx k L0 b c g")
    N = ReferenceFrame("N")
    B = N.orientnew("B", "Body", [psi, theta, phi], "ZXZ")
    O = Point("O")
    O.set_vel(N, 0)
    G = O.locatenew("G", x * N.x + y * N.y + z * N.z)
    G.set_vel(N, G.pos_from(O).dt(N))
    Q = G.locatenew("Q", b * B.x + c * B.y)
    Q.v2pt_theory(G, N, B)
    r = Q.pos_from(O)
    length = sp.sqrt(r.dot(r))
    body = RigidBody("brick", G, B, m, (inertia(B, Ixx, Iyy, Izz, -Pxy, -Pyz, -Pzx), G))
    TRIAL.agree("free_body_6dof", kane([x, y, z, psi, theta, phi], [body],
                                       [(G, -m * g * N.z), (Q, -k * (length - L0) * r / length)],
                                       N),
                signed_constants={"Pxy", "Pyz", "Pzx", "b", "c", "g"})


def test_double_pendulum_on_a_cart_linear_model_and_an_lqr_controller():
    """A and B about the upright against a central difference of sympy's Kane equations;
    the LQR gain from scipy's Riccati solver makes every closed-loop eigenvalue stable."""
    import scipy.linalg
    model, results = TRIAL.derived("cart_double_pendulum")
    A = np.array(results["A"].matrix, dtype=float)
    B = np.array(results["Bm"].matrix, dtype=float)
    x, th1, th2 = dynamicsymbols("x th1 th2")
    F = sp.Symbol("F")
    N = ReferenceFrame("N")
    frames = [N.orientnew(f"A{i}", "Axis", [q, N.z]) for i, q in enumerate((th1, th2), 1)]
    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x)
    P1 = C.locatenew("P1", frames[0].y)
    P2 = P1.locatenew("P2", frames[1].y)
    from sympy.physics.mechanics import Particle
    points = [(C, 1), (P1, 0.5), (P2, 0.5)]
    for point, _ in points:
        point.set_vel(N, point.pos_from(O).dt(N))
    loads = [(p, -9.81 * mass * N.y) for p, mass in points] + [(C, F * N.x)]
    reference = kane([x, th1, th2], [Particle(f"p{i}", p, mass)
                                     for i, (p, mass) in enumerate(points)], loads, N)
    coordinates = [x, th1, th2]

    def rhs(z, force=0.0):
        state = {**dict(zip(coordinates, z[:3])),
                 **{q.diff(t): v for q, v in zip(coordinates, z[3:])}}
        return np.concatenate([z[3:], reference(state, {F: force})])
    h = 1e-6
    expected = np.column_stack([(rhs(h * e) - rhs(-h * e)) / (2 * h) for e in np.eye(6)])
    assert np.allclose(A, expected, atol=1e-6)
    assert np.allclose(B[:, 0], (rhs(np.zeros(6), h) - rhs(np.zeros(6), -h)) / (2 * h))
    riccati = scipy.linalg.solve_continuous_are(A, B, np.eye(6), np.eye(1))
    gain = B.T @ riccati
    assert np.linalg.eigvals(A - B @ gain).real.max() < 0
    assert np.linalg.eigvals(A).real.max() > 0


def test_bead_pushed_along_a_turning_rod_by_the_closed_form():
    """r'' = Omega^2 r - g sin(Omega t) from r0 at rest: r = (r0/2 - g/(4 Omega^2))
    e^(Omega t) + (r0/2 + g/(4 Omega^2)) e^(-Omega t) + g sin(Omega t)/(2 Omega^2); the
    rod's push at t = 0 is m (2 Omega r' + g)."""
    model, results = TRIAL.derived("bead_on_spinning_rod")
    m, W, r0 = _symbols(model, "m Omega r0")
    r, dr = _rates(model)[0]
    g = sp.Rational(981, 100)
    q = g / (4 * W**2)
    expected = (r0 / 2 - q) * sp.exp(W * t) + (r0 / 2 + q) * sp.exp(-W * t) \
        + 2 * q * sp.sin(W * t)
    assert sp.simplify(results["x"].value - expected) == 0
    (push,) = results.solutions[0].values
    assert equal(push[1], m * (2 * W * dr + g))


def test_toggle_held_by_a_spring_equilibrium_and_its_stiffness():
    """V = m g l cos(theta) + 2 k l^2 sin(theta)^2: V' = 0 at cos(theta) = m g/(4 k l)
    (sympy's 2*atan(sqrt((4 k l - g m)/(4 k l + g m))) written as that arc cosine), and
    V'' = 4 k l^2 (cos^2 - 1) < 0 there: the toggle snaps through."""
    model, results = TRIAL.derived("toggle_spring")
    m, l, k = _symbols(model, "m l k")
    th = model.coordinates[0].function
    g = sp.Rational(981, 100)
    assert equal(results["V"].value, m * g * l * sp.cos(th) + 2 * k * l**2 * sp.sin(th) ** 2)
    ((_, angle),) = results.solutions[0].values
    assert sp.simplify(angle - sp.acos(m * g / (4 * k * l))) == 0
    (stiffness,) = sp.Matrix(results["K"].matrix)
    assert sp.simplify(stiffness - 4 * k * l**2 * ((m * g / (4 * k * l)) ** 2 - 1)) == 0


def _chain_system(n):
    """A chain of ``n`` uniform bars hinged end to end, as a researcher builds it in
    sympy.physics.mechanics."""
    from sympy.physics.mechanics import Force, System
    q, u = dynamicsymbols(f"q1:{n + 1}"), dynamicsymbols(f"u1:{n + 1}")
    m, l, g = sp.symbols("m l g", positive=True)
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    system = System(N, O)
    joint = O
    for i in range(n):
        A = ReferenceFrame(f"A{i + 1}")
        A.orient_axis(N, N.z, q[i])
        A.set_ang_vel(N, u[i] * N.z)
        G = joint.locatenew(f"G{i + 1}", l / 2 * A.x)
        end = joint.locatenew(f"P{i + 1}", l * A.x)
        G.v2pt_theory(joint, N, A)
        end.v2pt_theory(joint, N, A)
        system.add_bodies(RigidBody(f"b{i + 1}", G, A, m, (inertia(A, 0, 0, m * l**2 / 12), G)))
        system.add_loads(Force(G, -m * g * N.y))
        joint = end
    system.add_coordinates(*q)
    system.add_speeds(*u)
    system.add_kdes(*[a.diff(t) - b for a, b in zip(q, u)])
    return system, q, (m, l, g)


def test_ten_link_chain_from_sympy_and_its_standalone_c_simulator(tmp_path):
    """A 10-bar chain brought in with from_sympy gives sympy's accelerations at a random
    signed state; ``dynsym code --lang c`` of the same chain written as a DSL file
    compiles and its run ends where ``dynsym simulate`` does."""
    import dynsym
    system, q, (m, l, g) = _chain_system(10)
    model = dynsym.from_sympy(system)
    eom = dynsym.derive(model).eom
    rng = np.random.default_rng(5)
    angles, rates = rng.uniform(-2, 2, 10), rng.uniform(-2, 2, 10)
    values = {m: 1.3, l: 0.7, g: 9.81}
    constants = {model.constant(str(s)).symbol: v for s, v in values.items()}
    state = {**dict(zip(eom.coordinates, angles)),
             **{derivative(c, 1): v for c, v in zip(eom.coordinates, rates)}}
    system.form_eoms()
    mass = system.mass_matrix_full.xreplace({**dict(zip(q, angles)), **values})
    forcing = system.forcing_full.xreplace(
        {**dict(zip(system.u, rates)), **dict(zip(q, angles)), **values})
    expected = np.linalg.solve(np.array(mass, dtype=float), np.array(forcing, dtype=float).ravel())
    assert np.allclose(ours(eom, state, constants), expected[10:], rtol=1e-9)
    if shutil.which("cc") is None:
        pytest.skip("no C compiler to build the generated simulator")
    lines = ["constants m = 1, l = 0.5, g = 9.81",
             "coordinates " + ", ".join(f"q{i}" for i in range(1, 11)), "frame N", "point O"]
    joint = "O"
    for i in range(1, 11):
        lines += [f"frame A{i} = rotate(N, z, q{i})", f"point G{i} = {joint} + l/2*A{i}.x",
                  f"point P{i} = {joint} + l*A{i}.x",
                  f"body b{i}: frame A{i}, center G{i}, mass m, inertia rod(l)"]
        joint = f"P{i}"
    lines += ["gravity -g*N.y", "eom kane", "initial " + ", ".join(
        [f"q{i} = {i / 10}" for i in range(1, 11)] + [f"q{i}' = 0" for i in range(1, 11)])]
    path = tmp_path / "chain.dyn"
    path.write_text("\n".join(lines) + "\n")
    from dynsym.cli import main
    assert main(["code", str(path), "--lang", "c", "-o", str(tmp_path / "chain.c"),
                 "--t-end", "1", "--samples", "3"]) == 0
    subprocess.run(["cc", "-O1", "-o", str(tmp_path / "chain"), str(tmp_path / "chain.c"), "-lm"],
                   check=True)
    run = subprocess.run([str(tmp_path / "chain")], check=True, capture_output=True, text=True)
    last = np.array(run.stdout.strip().splitlines()[-1].split(","), dtype=float)
    trajectory = dynsym.load(path).simulate(1.0, samples=3)
    assert last[0] == 1.0 and np.allclose(last[1:], trajectory.y[-1], rtol=1e-6, atol=1e-7)


BAD = {
    "frame AA": ("point P = O + l*AA.x", "6:17", "unknown frame 'AA'", "did you mean 'A'?"),
    "mass vel": ("particle P, mass vel(P, N)", "7:18", "this is a vector; expected a scalar",
                 None),
    "sin of a vector": ("find x = sin(pos(P))", "9:10", "sin cannot take (a vector)", None),
    "units": ("find T = kinetic_energy() + l", "9:29", "the dimension of a length", None),
    "unknown point": ("constraint mag(pos(Q)) = l", "7:20", "unknown point 'Q'", None),
    "open bracket": ("force P: (3*N.x", "7:10", "'(' is never closed", None),
}

#: The simple pendulum with values in mixed units, where each bad line goes.
BASE = pendulum("m = 2 [kg], l = 3 [ft], g = 9.81 [m/s^2]").lstrip("\n")


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_students_bad_input_is_reported_at_its_line_and_column(case, tmp_path, capsys):
    line, where, message, hint = BAD[case]
    lines = BASE.splitlines()
    row = int(where.split(":")[0])          # the line replaced, or one added after them
    lines[row - 1:row] = [line]
    path = tmp_path / "student.dyn"
    path.write_text("\n".join(lines) + "\n")
    from dynsym.cli import EXIT_INPUT, main
    assert main(["derive", str(path), "--no-progress"]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert err.startswith(f"{path}:{where}: error: ") and message in err, err
    assert "Traceback" not in err and (hint is None or hint in err)
