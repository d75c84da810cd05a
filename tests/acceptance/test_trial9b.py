"""A ninth round of problems written as a user would (``tests/acceptance/trial9b/``), on
vibration, stability, inputs and impulse, of kinds the earlier rounds had not tried: the
swinging spring (its two frequencies, the 2:1 resonance that trades the bounce for the
swing, the energy kept in ``simulate``), a gyropendulum whose motor-driven rotor
stabilizes it upright above a spin found by ``eigenvalues --sweep``, a dumbbell satellite
librating in a circular orbit under inverse-square gravity (sqrt(3) times the orbit's
rate), a ball and beam driven by a torque (``linearize``'s A and B, a ``code`` program
run against ``simulate``), a billiard ball struck by a cue above its centre (it rolls at
once when struck at 7/5 of its radius), a tuned vibration absorber, Ziegler's column
under a follower force (flutter), and a student's answers through ``dynsym check``. Each is checked against an independent value:
sympy.physics.mechanics' Kane equations, closed forms worked by hand in the docstrings,
numpy and scipy.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, Point, ReferenceFrame, RigidBody,
                                     dynamicsymbols, inertia)

from dynsym.model.symbols import derivative, t

from .answers import equal
from .mechanics import kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial9b"))
G = 9.81


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _rates(model):
    return [(q.function, derivative(q.function, 1)) for q in model.coordinates]


def _cli(capsys, *argv) -> str:
    """What ``dynsym ARGV`` prints (it must succeed)."""
    from dynsym.cli import main
    capsys.readouterr()
    assert main(list(argv)) == 0
    return capsys.readouterr().out


def _simulated(capsys, tmp_path, name, *options):
    out = tmp_path / f"{name}.csv"
    _cli(capsys, "simulate", str(TRIAL.path(name)), *options, "-o", str(out), "--no-progress")
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def test_swinging_spring_frequencies_resonance_and_energy(capsys, tmp_path):
    """Hanging at l = L0 + m g/k: the swing sqrt(g/l), the bounce sqrt(k/m) (always the
    higher: g k/(k L0 + m g) < k/m); their ratio 2 where k L0 = 3 m g. Simulated at that
    tuning, a bounce started with the swing at 0.001 rad hands its energy to the swing
    (14 times larger within 20 s), detuned (k = 50) it does not; T + V of the CSV, by
    hand, is constant."""
    model, results = TRIAL.derived("swinging_spring")
    m, k, L0 = _symbols(model, "m k L0")
    swing, bounce = sp.Matrix(results["w"].matrix)
    assert equal(swing, sp.sqrt(G / (L0 + m * G / k))) and equal(bounce, sp.sqrt(k / m))
    ratio = results["ratio"].value
    assert equal(ratio, sp.sqrt((k * L0 + m * G) / (m * G)))
    assert equal(ratio.subs(k, 3 * m * G / L0), 2)
    (r, dr), (th, dth) = _rates(model)
    energy = (m * (dr**2 + r**2 * dth**2) / 2 + k * (r - L0)**2 / 2
              - m * G * r * sp.cos(th))
    assert equal(results["E"].value, energy)
    swings = {}
    for stiffness in (3 * G, 50.0):
        hanging = 1 + G / stiffness
        data = _simulated(capsys, tmp_path, "swinging_spring", "--set", "m=1", "--set",
                          "L0=1", "--set", f"k={stiffness!r}", "--init",
                          f"r={hanging + 0.1!r}", "--init", "theta=0.001", "--t-end", "20")
        swings[stiffness] = np.abs(data["theta"]).max()
        E = ((data["r'"]**2 + data["r"]**2 * data["theta'"]**2) / 2
             + stiffness * (data["r"] - 1)**2 / 2 - G * data["r"] * np.cos(data["theta"]))
        assert np.ptp(E) < 1e-6 * np.abs(E).max()
    assert swings[3 * G] > 0.01 and swings[50.0] < 0.0011


def test_swinging_spring_equations_agree_with_sympy_mechanics():
    r, theta = dynamicsymbols("r", positive=True), dynamicsymbols("theta")
    m, k, L0 = sp.symbols("m k L0")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [theta, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", -r * A.y)
    P.set_vel(N, P.pos_from(O).dt(N))
    spring = -k * (r - L0) * (-A.y)
    TRIAL.agree("swinging_spring", kane([r, theta], [Particle("bob", P, m)],
                                        [(P, -m * G * N.y + spring)], N))


def _gyropendulum():
    """sympy's Kane equations of the gyropendulum, the rotor spun at n about B.z."""
    a, b = dynamicsymbols("a b")
    m, l, M, J, C, n = sp.symbols("m l M J C n")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [a, N.x])
    B = A.orientnew("B", "Axis", [b, A.y])
    R = B.orientnew("R", "Axis", [n * t, B.z])
    O = Point("O")
    O.set_vel(N, 0)
    Gr, Q = O.locatenew("G", l / 2 * B.z), O.locatenew("Q", l * B.z)
    for point in (Gr, Q):
        point.v2pt_theory(O, N, B)
    rod = RigidBody("rod", Gr, B, m, (inertia(B, m * l**2 / 12, m * l**2 / 12, 0), Gr))
    rotor = RigidBody("rotor", Q, R, M, (inertia(R, J, J, C), Q))
    return kane([a, b], [rod, rotor], [(Gr, -m * G * N.z), (Q, -M * G * N.z)], N)


def test_gyropendulum_stands_above_the_closed_form_spin(capsys, tmp_path):
    """Linearized upright: I0 a'' + C n b' - K a = 0, I0 b'' - C n a' - K b = 0, with
    I0 = m l^2/3 + M l^2 + J and K = (m/2 + M) g l, so I0^2 s^4 + (C^2 n^2 - 2 I0 K) s^2
    + K^2 = 0: stable (neutrally) for C^2 n^2 >= 4 I0 K. The equations against sympy's;
    each symbolic eigenvalue a root of that quartic at random signed n; the sweep's
    crossing at n_c = 2 sqrt(I0 K)/C (77.2512136 for m = 1, l = 1, M = 2, J = 0.1,
    C = 0.2), the two like modes at n = 0 parted by the spin. Simulated from a = 0.05: it
    stays within 0.1 rad at n = 100, falls past 1 rad at n = 50."""
    TRIAL.agree("gyropendulum", _gyropendulum(), signed_constants=("n",))
    model, results = TRIAL.derived("gyropendulum")
    m, l, M, J, C, n = _symbols(model, "m l M J C n")
    I0, K, s = m * l**2 / 3 + M * l**2 + J, (m / 2 + M) * G * l, sp.Symbol("s")
    quartic = I0**2 * s**4 + (C**2 * n**2 - 2 * I0 * K) * s**2 + K**2
    for root in results["lam"].matrix:
        assert equal(quartic.subs(s, root[0]) / K**2, 0)
    report = json.loads(_cli(capsys, "eigenvalues", str(TRIAL.path("gyropendulum")),
                             "upright", "--sweep", "n=0:150:16", "--set", "m=1", "--set",
                             "l=1", "--set", "M=2", "--set", "J=0.1", "--set", "C=0.2",
                             "--format", "json"))
    critical = 2 * np.sqrt((1 / 3 + 2 + 0.1) * 2.5 * G) / 0.2
    (crossing,) = report["crossings"]
    assert crossing["value"] == pytest.approx(critical, rel=1e-7)
    assert crossing["stabilizing"] and crossing["oscillatory"]
    assert report["stable_ranges"] == [[crossing["value"], 150.0]]
    assert [v < critical for v in report["values"]] == [
        s == "unstable" for s in report["status"]]
    assert [(d["value"], d["pairs_below"], d["pairs_above"])
            for d in report["critical_damping"]] == [(0.0, 0, 2)]
    values = ["--set", "m=1", "--set", "l=1", "--set", "M=2", "--set", "J=0.1", "--set",
              "C=0.2", "--t-end", "5"]
    fast = _simulated(capsys, tmp_path, "gyropendulum", *values, "--set", "n=100")
    assert fast["t"][-1] == 5 and np.hypot(fast["a"], fast["b"]).max() < 0.1
    slow = _simulated(capsys, tmp_path, "gyropendulum", *values, "--set", "n=50",
                      "--stop-when", "a^2 + b^2 - 1")
    assert slow["t"][-1] < 2          # tilted by 1 rad from 0.05 within 2 s


def test_dumbbell_satellite_librates_at_sqrt3_times_the_orbit_rate(capsys, tmp_path):
    """V = -mu m (1/|R + d| + 1/|R - d|), d = l/2 (cos(theta), sin(theta)) in the orbit
    frame; the pitch's moment of inertia m l^2/2, and the frame's turning adds no
    torque: p^2 = V''(0)/(m l^2/2) = (mu R/l) (1/(R - l/2)^3 - 1/(R + l/2)^3) by hand,
    3 mu/R^3 + O(l^2). Along the orbit (theta = pi/2) it topples: s^2 =
    3 mu R^2/(R^2 + l^2/4)^(5/2) (V'' = -3 mu m R^2 l^2/(2 d^5), d^2 = R^2 + l^2/4). Simulated with l << R, the pitch follows
    theta0 cos(p t) (to 1e-4 of the amplitude). The LaTeX document ends the limit's line
    with sqrt(3)."""
    model, results = TRIAL.derived("dumbbell_satellite")
    m, l, R, mu = _symbols(model, "m l R mu")
    hand = sp.sqrt(mu * R / l * (1 / (R - l / 2)**3 - 1 / (R + l / 2)**3))
    p = results["p"].value
    for point in ({R: 2.0, l: 0.7, mu: 1.3}, {R: 7.0, l: 1.1, mu: 0.4}):
        assert complex(p.xreplace(point)) == pytest.approx(complex(hand.xreplace(point)))
    assert results["p_small"].value == sp.sqrt(3)
    document = _cli(capsys, "latex", str(TRIAL.path("dumbbell_satellite")), "--no-progress")
    (line,) = [s for s in document.splitlines() if s.startswith(r"p_{\mathrm{small}}")]
    assert line.endswith(r"&= \sqrt{3}")
    lam = sp.Matrix(results["lam"].matrix)
    assert equal(lam[1], sp.sqrt(3 * mu * R**2 / (R**2 + l**2 / 4)**sp.Rational(5, 2)))
    assert lam[0] == -lam[1]
    data = _simulated(capsys, tmp_path, "dumbbell_satellite", "--set", "m=1", "--set",
                      "l=0.01", "--set", "R=1", "--set", "mu=1", "--init", "theta=0.001",
                      "--t-end", "6")
    rate = float(hand.xreplace({R: 1, l: 0.01, mu: 1}))
    assert rate == pytest.approx(np.sqrt(3), rel=1e-4)
    assert np.allclose(data["theta"], 0.001 * np.cos(rate * data["t"]), atol=1e-7)


def test_ball_and_beam_linear_model_and_generated_program(capsys, tmp_path):
    """With u = theta' - r'/b the ball's spin, T = m |v_G|^2/2 + (2/5 m b^2) u^2/2 +
    I theta'^2/2, v_G = (r' - b theta') A.x + r theta' A.y, V = m g (r sin(theta) +
    b cos(theta)): about the level beam M = [[7m/5, -7mb/5], [-7mb/5, I + 7mb^2/5]],
    K = [[0, mg], [mg, -mgb]], so A = [[0, 1], [-M^-1 K, 0]] and B = [0; M^-1 (0, 1)]
    (numpy at m = 0.1, b = 0.02, I = 0.05), in symbols too. The Python and C programs
    ``dynsym code`` writes (C where a compiler is), run with T = 0.01, print the CSV
    ``simulate`` writes."""
    model, results = TRIAL.derived("ball_and_beam")
    m, b, I = _symbols(model, "m b I")
    mass = sp.Matrix([[7 * m / 5, -7 * m * b / 5], [-7 * m * b / 5, I + 7 * m * b**2 / 5]])
    stiffness = sp.Matrix([[0, m * G], [m * G, -m * G * b]])
    A = sp.zeros(4)
    A[:2, 2:] = sp.eye(2)
    A[2:, :2] = -mass.inv() * stiffness
    B = sp.zeros(2, 1).col_join(mass.inv() * sp.Matrix([0, 1]))
    for found, expected in ((results["A_lin"].matrix, A), (results["B_lin"].matrix, B)):
        assert all(equal(x, y) for x, y in zip(sp.Matrix(found), expected))
    values = ["--set", "m=0.1", "--set", "b=0.02", "--set", "I=0.05"]
    report = json.loads(_cli(capsys, "linearize", str(TRIAL.path("ball_and_beam")), "level",
                             *values, "--format", "json"))
    assert report["states"] == ["r", "theta", "r'", "theta'"] and report["inputs"] == ["T"]
    point = {m: 0.1, b: 0.02, I: 0.05}
    assert np.allclose(report["A"], np.array(A.xreplace(point), dtype=float), atol=1e-12)
    assert np.allclose(report["B"], np.array(B.xreplace(point), dtype=float), atol=1e-12)
    expected = np.linalg.eigvals(np.array(A.xreplace(point), dtype=float))
    found = np.array([complex(*z) for z in report["eigenvalues"]])
    assert np.allclose(np.sort_complex(found), np.sort_complex(expected), atol=1e-9)
    data = _simulated(capsys, tmp_path, "ball_and_beam", *values, "--set", "T=0.01",
                      "--t-end", "2")
    simulated = np.column_stack([data[c] for c in ("t", "r", "theta", "r'", "theta'")])
    compiler = shutil.which("cc")
    for language in ("python", "c") if compiler else ("python",):
        source = tmp_path / f"ball_and_beam.{'py' if language == 'python' else 'c'}"
        _cli(capsys, "code", str(TRIAL.path("ball_and_beam")), "--lang", language, "-o",
             str(source), *values)
        command = [sys.executable, str(source)]
        if language == "c":
            subprocess.run([compiler, "-O2", "-o", str(tmp_path / "bb"), str(source), "-lm"],
                           check=True)
            command = [str(tmp_path / "bb")]
        run = subprocess.run([*command, "0.01", "2"], capture_output=True, text=True,
                             check=True)
        lines = run.stdout.splitlines()
        assert lines[0] == "t,r,theta,r',theta'"
        printed = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
        assert printed.shape == simulated.shape
        assert np.allclose(printed, simulated, atol=1e-6), language


def test_ball_and_beam_equation_agrees_with_sympy_mechanics():
    r, theta = dynamicsymbols("r theta")
    m, b, I, T = sp.symbols("m b I T")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [theta, N.z])
    D = A.orientnew("D", "Axis", [-r / b, A.z])
    O = Point("O")
    O.set_vel(N, 0)
    Gb = O.locatenew("G", r * A.x + b * A.y)
    Gb.set_vel(N, Gb.pos_from(O).dt(N))
    beam = RigidBody("beam", O, A, 0, (inertia(A, 0, 0, I), O))
    ball = RigidBody("ball", Gb, D, m, (inertia(D, *[2 * m * b**2 / 5] * 3), Gb))
    TRIAL.agree("ball_and_beam", kane([r, theta], [beam, ball],
                                      [(Gb, -m * G * N.y), (A, T * N.z)], N),
                signed_constants=("T",))


def test_cue_strike_rolls_at_once_at_seven_fifths_of_the_radius():
    """The cue's impulse P at height h: m v = P, (2/5 m r^2) w = P (h - r), so the
    contact's slip v - r w = P (7 r - 5 h)/(2 m r), zero at h = 7 r/5 whatever the cue's
    mass and the restitution; P = (1 + e) me mc u/(me + mc), 1/me = 1/m + (h - r)^2/(2/5
    m r^2) the ball's effective mass at the struck point."""
    model, results = TRIAL.derived("cue_strike")
    m, r, mc, u, h, e = _symbols(model, "m r mc u h e")
    effective = 2 * m * r**2 / (2 * r**2 + 5 * (h - r)**2)
    P = (1 + e) * effective * mc * u / (effective + mc)
    assert equal(results["v"].value, P / m)
    assert equal(results["w"].value, 5 * P * (h - r) / (2 * m * r**2))
    assert equal(results["slip"].value, P * (7 * r - 5 * h) / (2 * m * r))
    assert equal(results["slip"].value.subs(h, 7 * r / 5), 0)
    assert TRIAL.verdict("cue_strike", "w",
                         "5*mc*u*(1 + e)*(h - r)/(2*m*r^2 + mc*(7*r^2 - 10*h*r + 5*h^2))").correct
    assert not TRIAL.verdict("cue_strike", "w",
                             "5*mc*u*(1 + e)*(h - r)/(2*m*r^2 + mc*(7*r^2 + 5*h^2))").correct


def test_tuned_absorber_frequencies_straddle_the_tuning_by_den_hartogs_formula():
    """K = [[K + k, -k], [-k, k]]; the frequencies against numpy's generalized
    eigenvalues at random masses and stiffnesses, and tuned (k/m = K/M) w^2 =
    p^2 (1 + mu/2 -+ sqrt(mu + mu^2/4)), mu = m/M."""
    model, results = TRIAL.derived("vibration_absorber")
    M, K, m, k = _symbols(model, "M K m k")
    assert sp.Matrix(results["Kmat"].matrix) == sp.Matrix([[K + k, -k], [-k, k]])
    w = sp.Matrix(results["w"].matrix)
    rng = np.random.default_rng(9)
    for _ in range(3):
        point = dict(zip((M, K, m, k), rng.uniform(0.3, 3, 4)))
        stiffness = np.array([[point[K] + point[k], -point[k]], [-point[k], point[k]]])
        squares = np.sort(np.linalg.eigvals(np.diag([1 / point[M], 1 / point[m]]) @ stiffness))
        assert np.allclose([float(x.xreplace(point))**2 for x in w], squares)
    mu, p = m / M, sp.sqrt(K / M)
    tuned = {k: m * K / M}
    assert equal(w[0].subs(tuned), p * sp.sqrt(1 + mu / 2 - sp.sqrt(mu + mu**2 / 4)))
    assert equal(w[1].subs(tuned), p * sp.sqrt(1 + mu / 2 + sp.sqrt(mu + mu**2 / 4)))


def test_ziegler_column_flutters_at_the_closed_form_load(capsys, tmp_path):
    """By hand, with p = P l/k: M = m l^2 [[3, 1], [1, 1]], K = [[2k - P l, P l - k],
    [-k, k]] (the follower force's generalized force P l sin(th1 - th2) on th1 only: K
    not symmetric), so with mu = w^2 m l^2/k, 2 mu^2 + (2p - 7) mu + 1 = 0: the two
    frequencies merge where (2p - 7)^2 = 8, p = 7/2 - sqrt(2), at w^2 = k/(sqrt(2) m l^2),
    and are complex beyond (flutter). The sweep's crossing there; simulated from th1 =
    0.01 the column stays within it at P = 1.9 and grows past 0.1 at P = 2.3; at
    P = 3 k/l, frequency(S) says the mode flutters."""
    model, results = TRIAL.derived("ziegler_column")
    m, l, k, P = _symbols(model, "m l k P")
    assert sp.Matrix(results["Kmat"].matrix) == sp.Matrix([[2 * k - P * l, P * l - k],
                                                         [-k, k]])
    p = P * l / k
    root = sp.sqrt((2 * p - 7)**2 - 8)
    low, high = sp.Matrix(results["w"].matrix)
    scale = k / (m * l**2)
    assert equal(low**2, scale * (7 - 2 * p - root) / 4)
    assert equal(high**2, scale * (7 - 2 * p + root) / 4)
    flutter = sp.Rational(7, 2) - sp.sqrt(2)
    merged = {P: flutter * k / l}
    assert equal(low.subs(merged), high.subs(merged))
    assert equal(low.subs(merged)**2, scale / sp.sqrt(2))
    report = json.loads(_cli(capsys, "eigenvalues", str(TRIAL.path("ziegler_column")),
                             "upright", "--sweep", "P=0:4:9", "--set", "m=1", "--set", "l=1",
                             "--set", "k=1", "--format", "json"))
    (crossing,) = report["crossings"]
    assert crossing["value"] == pytest.approx(float(flutter), rel=1e-8)
    assert not crossing["stabilizing"] and report["critical_damping"] == []
    for load, bound in (("1.9", 0.0101), ("2.3", None)):
        data = _simulated(capsys, tmp_path, "ziegler_column", "--set", "m=1", "--set",
                          "l=1", "--set", "k=1", "--set", f"P={load}", "--t-end", "60")
        swing = np.abs(data["th1"]).max()
        assert swing < bound if bound else swing > 0.1
    past = tmp_path / "past.dyn"
    past.write_text(TRIAL.path("ziegler_column").read_text().replace(
        "k > 0, P", "k > 0, P = 3*k/l").replace("natural_frequencies(upright)",
                                               "frequency(upright)"))
    from dynsym.cli import EXIT_INPUT, main
    assert main(["derive", str(past), "--no-progress"]) == EXIT_INPUT
    assert "is not real (flutter), so this mode oscillates and grows" in \
        capsys.readouterr().err


def test_a_students_ball_and_beam_homework_through_dynsym_check(capsys, tmp_path):
    """One student's answers written otherwise than dynsym prints them (the equation
    divided by m, g by name, 5 g/7 for -981/140), all correct; another's with the
    weight's sign turned and a term of A left out, each told which."""
    from dynsym.cli import main
    right = tmp_path / "right.toml"
    right.write_text('[answers]\n'
                     'EOM = "7/5*r\'\' - 7*b/5*theta\'\' - r*theta\'^2 + g*sin(theta) = 0"\n'
                     'A_lin = "[[0, 0, 1, 0], [0, 0, 0, 1], [-g*m*b/I, -5*g/7, 0, 0], '
                     '[-m*g/I, 0, 0, 0]]"\n'
                     'B_lin = "[[0], [0], [b/I], [1/I]]"\n')
    wrong = tmp_path / "wrong.toml"
    wrong.write_text(right.read_text().replace("+ g*sin", "- g*sin").replace(
        "[-g*m*b/I, -5*g/7", "[0, -5*g/7"))
    problem = str(TRIAL.path("ball_and_beam"))
    capsys.readouterr()
    assert main(["check", problem, "--answers", str(right), "--format", "json"]) == 1
    report = json.loads(capsys.readouterr().out)
    verdicts = {v["name"]: v for v in report["results"]}
    assert all(verdicts[n]["correct"] for n in ("EOM", "A_lin", "B_lin"))
    assert report["unanswered"] == ["eom_2"]     # eom_1 is EOM's (find EOM = eom(r))
    assert main(["check", problem, "--answers", str(wrong)]) == 1
    lines = dict(line.split(": ", 1) for line in capsys.readouterr().out.splitlines())
    # named as the student wrote it, divided by m (it said 9.81*m*sin(theta))
    assert lines["EOM"].startswith("wrong (score 0): the sign of the term "
                                   "9.81*sin(theta) is wrong")
    assert lines["A_lin"].startswith("wrong (score 0): entry (3, 1) is wrong: a term is "
                                     "missing: -9.81*b*m/I")
    assert lines["B_lin"] == "correct (symbolic)"
    assert lines["score"].startswith("0.25 (1 of 4 correct, 1 not answered)")


def test_the_printed_forms_read_as_the_hand_results(capsys):
    """What users see: the swinging spring's frequencies (g as given, not 3*sqrt(109*k/
    (100*L0*k + 981*m))) and equations, the gyropendulum's gyroscopic terms, the ball and
    beam's vectors named apart from its coordinate r, the ball's state after the strike
    signed as its finds; the JSON agrees."""
    text = _cli(capsys, "derive", str(TRIAL.path("swinging_spring")), "--no-progress")
    assert "[sqrt(9.81)*sqrt(k/(L0*k + 9.81*m))]\n    [sqrt(k/m)]" in text     # g as given
    assert "eom_1 (r): m*r'' = L0*k + g*m*cos(theta) - k*r + m*r*theta'^2" in text
    text = _cli(capsys, "derive", str(TRIAL.path("gyropendulum")), "--no-progress")
    assert "- C*n*cos(b)*b'" in text and "= C*n*cos(b)*a'" in text
    text = _cli(capsys, "linearize", str(TRIAL.path("ball_and_beam")), "level", "--set",
                "m=0.1", "--set", "b=0.02", "--set", "I=0.05")
    assert text.startswith("linearized at level: z' = A z + B u\nstates z: r, theta, r', "
                           "theta'\ninputs u: T\n")
    text = _cli(capsys, "derive", str(TRIAL.path("cue_strike")), "--no-progress")
    assert "phi' = 5*mc*u*(e + 1)*(h - r)/(" in text
    data = json.loads(_cli(capsys, "derive", str(TRIAL.path("cue_strike")), "--format",
                           "json", "--no-progress"))
    finds = {f["name"]: sp.sympify(f["value"]) for f in data["finds"]}
    model, results = TRIAL.derived("cue_strike")
    names = {sp.Symbol(s.name): s for s in results["slip"].value.free_symbols}
    assert finds["slip"].xreplace(names) == results["slip"].value


BAD = {
    "frequency index": ("swinging_spring", "frequency(hanging, 2)", "frequency(hanging, 3)",
                        "frequency(S, 3): the model has 2 finite natural frequencies"),
    "undeclared input": ("ball_and_beam", "inputs T\n", "\n", "unknown name 'T'"),
    "one body": ("cue_strike", "before: Cue, K", "before: G, K",
                 "G and K are points of one rigid body, ball"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_students_bad_input_is_reported_at_its_line(case, tmp_path, capsys):
    name, old, new, message = BAD[case]
    path, line, err = TRIAL.refused(name, old, new, tmp_path, capsys)
    assert err.startswith(f"{path}:{line or ''}") and message in err, err
