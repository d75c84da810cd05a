"""A tenth round, family B: an instructor's and students' workflows through the commands
people type, on three problems of kinds the earlier rounds had not tried
(``tests/acceptance/trial10b/``): a bead sliding on a helix spun about its axis, a
pendulum hanging from the axle of a rolling wheel, and a puck circling a hole in a table,
held by a hanging mass. The instructor finds an example by a word (``dynsym examples``),
writes the problems, typesets a worked solution (``dynsym latex``, compiled, its page
rendered as PNG), studies a parameter (``sweep``, ``eigenvalues --sweep`` and its plot),
generates a simulator in every language whose tool is installed (``code``, run against
``simulate``); students hand in answers (``check``: right ones written otherwise, in
LaTeX too, and a sign error, a missing term, a wrong constant, a syntax error), a folder
of six is graded (``grade``, its gradebook read back), one submission goes through the
Gradescope bundle (``autograder``), and one student answers on the web page (``serve``, in
headless Chromium). Each result is checked against an independent value: closed forms
worked by hand in the docstrings, sympy.physics.mechanics' Kane equations, numpy.
"""

from __future__ import annotations

import csv
import json
import os
import random
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, ReferenceFrame, RigidBody, dynamicsymbols,
                                     inertia)

from dynsym.codegen import LANGUAGES
from dynsym.model.symbols import derivative, t

from ..codegen.test_program import BUILDS, TOOLS
from .answers import equal
from .mechanics import fixed_origin, kane, located, ours
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial10b"))
G = 9.81
WHEEL = ["--set", "M=2", "--set", "m=1", "--set", "R=0.3", "--set", "l=0.5"]


def _symbols(model, names):
    return [model.constant(n).symbol for n in names.split()]


def _rates(model):
    return [(q.function, derivative(q.function, 1)) for q in model.coordinates]


def _cli(capsys, *argv, status=0) -> str:
    """What ``dynsym ARGV`` prints (with exit status ``status``)."""
    from dynsym.cli import main
    capsys.readouterr()
    assert main(list(argv)) == status
    return capsys.readouterr().out


def _csv(path):
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="", replace_space=" ")


def test_the_instructor_finds_the_helix_example_by_a_word_and_copies_it(capsys, tmp_path):
    """``dynsym examples helix`` names no example; the error offers the one whose name
    holds ``helical``; ``pendulum`` (no name is close) the examples holding the word."""
    from dynsym.cli import EXIT_INPUT, main
    capsys.readouterr()
    assert main(["examples", "helical"]) == EXIT_INPUT
    assert capsys.readouterr().err.endswith("expected one of ch1/ex1_07_helical_path\n")
    assert main(["examples", "pendulum"]) == EXIT_INPUT
    offered = capsys.readouterr().err.split("expected one of ")[1].strip().split(", ")
    assert len(offered) >= 5 and all("pendulum" in name for name in offered)
    listed = {e["name"]: e["title"] for e in json.loads(_cli(capsys, "examples", "--format",
                                                             "json"))}
    assert listed["ch1/ex1_07_helical_path"] == "Example 1.7 -- Helical path"
    _cli(capsys, "examples", "ch1/ex1_07_helical_path", "-o", str(tmp_path / "course"))
    (copied,) = (tmp_path / "course").rglob("*.dyn")
    assert copied.read_text() == _cli(capsys, "examples", "ex1_07_helical_path")


def test_bead_on_a_spun_helix_slides_as_on_a_still_one():
    """P = R (cos(phi), sin(phi)) + c phi N.z in the helix frame turned by Omega t: T =
    m (R^2 (phi' + Omega)^2 + c^2 phi'^2)/2, V = m g c phi, so (R^2 + c^2) phi'' = -g c
    whatever Omega (d/dt of m R^2 (phi' + Omega) is m R^2 phi'' at a constant spin: the
    motor does the work); H_z = m R^2 (Omega + phi'), and the motor's torque dH_z/dt =
    m R^2 phi'' = -m g c R^2/(R^2 + c^2). Against sympy's Kane equations, Omega of both
    signs."""
    model, results = TRIAL.derived("bead_on_helix")
    m, R, c, Omega = _symbols(model, "m R c Omega")
    ((phi, dphi),) = _rates(model)
    assert equal(results["EOM"].value, m * ((R**2 + c**2) * derivative(phi, 2) + G * c))
    ((_, accel),) = results.solutions[0].values
    assert equal(accel, -G * c / (R**2 + c**2))
    assert equal(results["Hz"].value, m * R**2 * (Omega + dphi))
    assert equal(results["Tm"].value, -m * G * c * R**2 / (R**2 + c**2))
    q = dynamicsymbols("phi")
    ms, Rs, cs, Ws = sp.symbols("m R c Omega")
    N = ReferenceFrame("N")
    H = N.orientnew("H", "Axis", [Ws * t, N.z])
    bead = located(fixed_origin(N), "P", Rs * sp.cos(q) * H.x + Rs * sp.sin(q) * H.y
                   + cs * q * H.z, N)
    TRIAL.agree("bead_on_helix", kane([q], [Particle("bead", bead, ms)],
                                      [(bead, -ms * G * N.z)], N),
                signed_constants=("Omega",))


def test_helix_sweep_follows_the_closed_form_fall(capsys, tmp_path):
    """From rest, phi(T) = -g c T^2/(2 (R^2 + c^2)) and H_z(T) = m R^2 (Omega - g c T/(R^2
    + c^2)): the sweep's table over c (the fall is fastest at c = R, 0.5) against them."""
    out = tmp_path / "sweep.csv"
    _cli(capsys, "sweep", str(TRIAL.path("bead_on_helix")), "--set", "m=1", "--set", "R=0.5",
         "--set", "Omega=2", "--set", "c=0.1:1:5", "--record", "phi", "--record",
         "m*R^2*(Omega + phi')", "--t-end", "2", "--jobs", "1", "-o", str(out),
         "--no-progress")
    table = _csv(out)
    c, T = table["c"], 2.0
    assert np.allclose(c, np.linspace(0.1, 1, 5))
    assert np.allclose(table["phi final"], -G * c * T**2 / (2 * (0.25 + c**2)), rtol=1e-6)
    assert np.allclose(table["m*R^2*(Omega + phi') final"],
                       0.25 * (2 - G * c * T / (0.25 + c**2)), rtol=1e-6)
    assert np.argmin(table["phi final"]) == 2               # c = 0.55, nearest R


def _wheel_reference():
    """sympy's Kane equations of the wheel pendulum, phi' dependent: x' + R phi' = 0."""
    x, phi, th = dynamicsymbols("x phi theta")
    M, m, R, l = sp.symbols("M m R l")
    N = ReferenceFrame("N")
    D = N.orientnew("D", "Axis", [phi, N.z])
    O = fixed_origin(N)
    Gw = located(O, "G", x * N.x + R * N.y, N)
    bob = located(O, "P", (x + l * sp.sin(th)) * N.x + (R - l * sp.cos(th)) * N.y, N)
    wheel = RigidBody("wheel", Gw, D, M, (inertia(D, 0, 0, M * R**2 / 2), Gw))
    return kane([x, phi, th], [wheel, Particle("bob", bob, m)],
                [(Gw, -M * G * N.y), (bob, -m * G * N.y)], N, dependent=[phi],
                constraints=[x.diff(t) + R * phi.diff(t)])


def test_wheel_pendulum_agrees_with_sympy_mechanics_and_swings_at_the_closed_form(capsys):
    """With phi' = -x'/R: T = (3M/2 + m) x'^2/2 + m l cos(theta) x' theta' + m l^2
    theta'^2/2, V = -m g l cos(theta); x is cyclic, so p = (3M/2 + m) x' + m l cos(theta)
    theta' is kept, and about theta = 0 w^2 = g (3M + 2m)/(3 M l) (M = 2, m = 1, l = 0.5:
    26.16). The equations against sympy's at random states on the rolling; the
    eigenvalues' sweep over M against w at each M; its plot a PNG."""
    model, results = TRIAL.derived("wheel_pendulum")
    M, m, R, l = _symbols(model, "M m R l")
    (x, dx), (phi, dphi), (th, dth) = _rates(model)
    reference, rng = _wheel_reference(), random.Random(10)
    for _ in range(4):
        values = {M: rng.uniform(0.5, 2), m: rng.uniform(0.5, 2), R: rng.uniform(0.2, 1),
                  l: rng.uniform(0.3, 2), model.constant("g").symbol: G}
        state = {x: rng.uniform(-2, 2), phi: rng.uniform(-3, 3), th: rng.uniform(-3, 3),
                 dx: rng.uniform(-2, 2), dth: rng.uniform(-2, 2)}
        state[dphi] = -state[dx] / values[R]
        assert ours(results.eom, state, values) == pytest.approx(
            reference(state, {sp.Symbol(s.name): v for s, v in values.items()}))
    assert equal(results["p"].value.subs(dphi, -dx / R),
                 (3 * M / 2 + m) * dx + m * l * sp.cos(th) * dth)
    report = json.loads(_cli(capsys, "eigenvalues", str(TRIAL.path("wheel_pendulum")),
                             "hanging", "--sweep", "M=0.2:4:5", *WHEEL[2:], "--format",
                             "json"))
    assert report["states"] == ["theta", "theta'"]
    for mass, pair in zip(report["values"], report["eigenvalues"]):
        w = np.sqrt(G * (3 * mass + 2) / (3 * mass * 0.5))
        assert sorted(im for _, im in pair) == pytest.approx([-w, w], rel=1e-9)
    plot = Path(os.environ.get("TMPDIR", "/tmp")) / f"wheel-{os.getpid()}.png"
    _cli(capsys, "eigenvalues", str(TRIAL.path("wheel_pendulum")), "hanging", "--sweep",
         "M=0.2:4:5", *WHEEL[2:], "--plot", str(plot))
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plot.unlink()


def test_wheel_pendulum_programs_in_every_installed_language_print_simulate(capsys,
                                                                          tmp_path):
    """``dynsym code`` in C, Fortran, MATLAB (run by Octave), Python and Rust where their
    tools are installed: each program's CSV is ``simulate``'s to 1e-9; along it p, by
    hand, is constant and the constraint x' + R phi' holds."""
    tight = ["--t-end", "2", "--samples", "21", "--rtol", "1e-11", "--atol", "1e-12"]
    problem = str(TRIAL.path("wheel_pendulum"))
    _cli(capsys, "simulate", problem, *WHEEL, *tight, "-o", str(tmp_path / "sim.csv"),
         "--no-progress")
    data = _csv(tmp_path / "sim.csv")
    p = 4 * data["x'"] + 0.5 * np.cos(data["theta"]) * data["theta'"]
    assert np.ptp(p) < 1e-9 and np.abs(data["x'"] + 0.3 * data["phi'"]).max() < 1e-12
    expected = np.genfromtxt(tmp_path / "sim.csv", delimiter=",", skip_header=1)
    ran = []
    for lang, (tool, build, run) in sorted(BUILDS.items()):
        if tool is None:
            print(f"not run: {TOOLS[lang]} is not installed")
            continue
        source = tmp_path / f"wheel{LANGUAGES[lang][1]}"
        _cli(capsys, "code", problem, "--lang", lang, *WHEEL, *tight, "-o", str(source))
        exe = str(tmp_path / f"wheel_{lang}")
        if build is not None:
            subprocess.run(build(tool, str(source), exe), check=True, capture_output=True,
                           cwd=tmp_path, timeout=300)
        out = subprocess.run(run(tool, source.name if lang == "matlab" else str(source), exe),
                             capture_output=True, text=True, check=True, cwd=tmp_path,
                             timeout=300).stdout
        assert out.splitlines()[0] == "t,x,phi,theta,x',phi',theta'", lang
        printed = np.array([[float(v) for v in row.split(",")]
                            for row in out.splitlines()[1:]])
        assert np.allclose(printed, expected, rtol=1e-9, atol=1e-9), lang
        ran.append(lang)
    assert "python" in ran and "c" in ran


def test_puck_through_a_hole_orbits_and_oscillates_at_the_closed_form(capsys, tmp_path):
    """L = (m1 + m2) r'^2/2 + m1 r^2 theta'^2/2 - m2 g r (+ const): the orbit at r0 turns at
    Omega^2 = m2 g/(m1 r0); with h = m1 r^2 theta' kept, (m1 + m2) r'' = h^2/(m1 r^3) -
    m2 g, whose linearization at r0 gives w^2 = 3 m2 g/((m1 + m2) r0) (and the cyclic
    theta's 0). The equations against sympy's; simulated from r = 1, theta' = 3 (m1 = m2
    = 1, slower than the orbit): h constant, r between 1 and the energy's other turning
    point."""
    model, results = TRIAL.derived("puck_through_hole")
    m1, m2, r0 = _symbols(model, "m1 m2 r0")
    (r, dr), (th, dth) = _rates(model)
    ((_, rate),) = results.solutions[0].values
    assert equal(rate, sp.sqrt(m2 * G / (m1 * r0)))
    w = sp.Matrix(results["w"].matrix)
    assert w[0] == 0 and equal(w[1], sp.sqrt(3 * m2 * G / ((m1 + m2) * r0)))
    assert equal(results["h"].value, m1 * r**2 * dth)
    q, a = dynamicsymbols("r", positive=True), dynamicsymbols("theta")
    M1, M2, L = sp.symbols("m1 m2 L")
    N = ReferenceFrame("N")
    O = fixed_origin(N)
    puck = located(O, "P", q * sp.cos(a) * N.x + q * sp.sin(a) * N.y, N)
    hanging = located(O, "Q", -(L - q) * N.z, N)
    TRIAL.agree("puck_through_hole", kane(
        [q, a], [Particle("puck", puck, M1), Particle("hanging", hanging, M2)],
        [(puck, -M1 * G * N.z), (hanging, -M2 * G * N.z)], N))
    _cli(capsys, "simulate", str(TRIAL.path("puck_through_hole")), "--set", "m1=1", "--set",
         "m2=1", "--set", "L=3", "--set", "r0=1", "--t-end", "3", "-o",
         str(tmp_path / "puck.csv"), "--no-progress")
    data = _csv(tmp_path / "puck.csv")
    h = data["r"]**2 * data["theta'"]
    assert np.ptp(h) < 1e-6 * h[0]
    # E = r'^2 + h^2/(2 r^2) + g r, r' = 0 at r = 1 and at the other turning point: slower
    # than the orbit's sqrt(g) = 3.13, the puck falls in to the root of g r^3 - E r^2 + h^2/2
    E = h[0]**2 / 2 + G
    (near,) = [s for s in np.roots([G, -E, 0, h[0]**2 / 2]).real if 0 < s < 0.99]
    assert data["r"].max() == pytest.approx(1, abs=1e-9)
    assert data["r"].min() == pytest.approx(near, rel=1e-3)


def test_worked_solution_compiles_and_its_page_renders(capsys, tmp_path):
    """``dynsym latex -o FILE.pdf``: pdflatex typesets it; pdftoppm renders its first page
    (a PNG); the document sets the radial frequency and the solved rate with the root of
    3 g and of g, as the text prints them (it set 0.3 sqrt(327), 0.3 sqrt(109))."""
    if shutil.which("pdflatex") is None or shutil.which("pdftoppm") is None:
        pytest.skip("pdflatex or pdftoppm is not installed: the document is NOT typeset")
    pdf = tmp_path / "puck.pdf"
    _cli(capsys, "latex", str(TRIAL.path("puck_through_hole")), "-o", str(pdf),
         "--no-progress")
    tex = pdf.with_suffix(".tex").read_text()
    assert r"\sqrt{29.43} \sqrt{\frac{m_{2}}{r_{0} \left(m_{1} + m_{2}\right)}}" in tex
    assert r"&\dot{\theta} = \sqrt{9.81} \sqrt{\frac{m_{2}}{m_{1} r_{0}}}" in tex
    subprocess.run(["pdftoppm", "-png", "-r", "40", "-f", "1", "-l", "1", str(pdf),
                    str(tmp_path / "page")], check=True)
    (page,) = tmp_path.glob("page*.png")
    assert page.read_bytes()[:4] == b"\x89PNG"


#: Two students' answers to the bead on the helix: ada's right, written otherwise than
#: dynsym prints them (divided by m, g by name, the torque in LaTeX); bob's with a sign
#: error, a missing term, a wrong constant and a syntax error.
ADA = """[answers]
EOM = "(R^2 + c^2)*phi'' + g*c = 0"
Hz = "m*R^2*dt(phi) + m*R^2*Omega"
Tm = '-\\frac{m g c R^{2}}{R^{2} + c^{2}}'
"phi''" = "-g*c/(c^2 + R^2)"
eom_1 = "m*(R^2 + c^2)*phi'' = -9.81*c*m"
"""
BOB = """[answers]
EOM = "(R^2 + c^2)*phi'' - g*c = 0"
Hz = "m*R^2*phi'"
Tm = "-m*g*c*R^2/(R^2 + 2*c^2)"
"phi''" = "-g*c/(c^2 + R^2"
"""


def test_a_students_helix_answers_through_dynsym_check(capsys, tmp_path):
    """ada's are all correct (the solve's phi'' answered but not counted); bob's are each
    told what is wrong: the weight's sign, the spin's term, the constant (no term named),
    and where his bracket is never closed (file, line and column)."""
    problem = str(TRIAL.path("bead_on_helix"))
    (tmp_path / "ada.toml").write_text(ADA)
    (tmp_path / "bob.toml").write_text(BOB)
    report = json.loads(_cli(capsys, "check", problem, "--answers",
                             str(tmp_path / "ada.toml"), "--format", "json"))
    assert report["score"] == 1.0 and all(v["correct"] for v in report["results"])
    assert {v["name"]: v.get("counted", True) for v in report["results"]}["phi''"] is False
    from dynsym.cli import main
    capsys.readouterr()
    assert main(["check", problem, "--answers", str(tmp_path / "bob.toml")]) == 1
    out, err = capsys.readouterr()
    lines = dict(line.split(": ", 1) for line in out.splitlines())
    # named as Bob wrote it, his equation divided by m
    assert lines["EOM"].startswith("wrong (score 0): the sign of the term 9.81*c is wrong")
    assert lines["Hz"].startswith("wrong (score 0): a term is missing: Omega*R^2*m")
    assert lines["Tm"].startswith("wrong (score 0): not equal to the expected result")
    assert lines["phi''"].startswith(f"wrong, unusable answer: {tmp_path / 'bob.toml'}:5:17: "
                                     "answer 'phi''': '(' is never closed")
    # eom_1 is EOM's equation (find EOM = eom(phi)): not asked again, not unanswered
    assert lines["score"].startswith("0 (0 of 3 correct; 1 more answered, not counted: "
                                     "phi'' (unreadable))")
    assert "Traceback" not in err and err.splitlines()[-1] == " " * 20 + "^"


def test_a_rolling_wheels_results_may_be_written_with_the_rolling_used(capsys, tmp_path):
    """The momentum p holds the wheel's spin phi' as derived; a student writes phi' =
    -x'/R in: (3M/2 + m) x' + m l cos(theta) theta' is right, the textbook's equations
    too; one with the wheel's rotational inertia counted twice is told the term."""
    answers = tmp_path / "cy.toml"
    answers.write_text("[answers]\n"
                       "p = \"(3*M/2 + m)*x' + m*l*theta'*cos(theta)\"\n"
                       "EOM = \"l*theta'' + x''*cos(theta) + g*sin(theta) = 0\"\n"
                       "eom_1 = \"(3*M/2 + m)*x'' + m*l*(theta''*cos(theta) - "
                       "theta'^2*sin(theta)) = 0\"\n")
    problem = str(TRIAL.path("wheel_pendulum"))
    report = json.loads(_cli(capsys, "check", problem, "--answers", str(answers),
                             "--format", "json", status=1))
    assert [(v["name"], v["correct"]) for v in report["results"]][:3] == [
        ("p", True), ("EOM", True), ("eom_1", True)]
    answers.write_text("[answers]\np = \"(5*M/2 + m)*x' + m*l*theta'*cos(theta)\"\n")
    out = _cli(capsys, "check", problem, "--answers", str(answers), status=1)
    assert out.startswith("p: wrong (score 0): the term 3*M*x'/2 is off by a constant "
                          "factor: 5*M*x'/2 was given")


#: A class's answers to the puck: each student's file, and what the gradebook shows.
CLASS = {
    "ada": ('"theta\'" = "sqrt(m2*g/(m1*r0))"', 'w = "[sqrt(3*g*m2/((m1 + m2)*r0)), 0]"',
            'h = "m1*r^2*dt(theta)"', 'EOM = "(m1 + m2)*r\'\' - m1*r*theta\'^2 + m2*g = 0"'),
    "bob": ('"theta\'" = "sqrt(m2*g/(m1*r0))"', 'w = "[0, sqrt(3*g*m2/((m1 + m2)*r0))]"',
            'h = "m1*r^2*theta\'"', 'EOM = "(m1 + m2)*r\'\' + m1*r*theta\'^2 + m2*g = 0"'),
    "cy": ('"theta\'" = "sqrt(g*m2/(m1*r0))"', 'w = "[0, sqrt(3*g*m2/((m1 + m2)*r0))]"',
           'h = "m1*r^2*theta\'"', 'EOM = "m1*r\'\' - m1*r*theta\'^2 + m2*g = 0"'),
    "dee": ('"theta\'" = "sqrt(m2*g/(m1*r0))"', 'w = "[0, sqrt(2*g*m2/((m1 + m2)*r0))]"',
            'h = "m1*r^2*theta\'"', 'EOM = "(m1 + m2)*r\'\' - m1*r*theta\'^2 + m2*g = 0"'),
    "eve": ('"theta\'" = "sqrt(m2*g/(m1*r0))"', 'w = "[0, sqrt(3*g*m2/((m1 + m2)*r0))]"',
            'h = "m1*r^2*theta\'*"',
            "EOM = '(m_1 + m_2) \\ddot{r} - m_1 r \\dot{\\theta}^{2} + m_2 g = 0'"),
    "fay": ("\"theta'\" = '\\sqrt{\\frac{m_{2} g}{m_{1} r_{0}}}'",
            "w = '\\left[\\begin{matrix}0\\\\ \\sqrt{\\frac{3 g m_{2}}{r_{0} \\left(m_{1} + "
            "m_{2}\\right)}}\\end{matrix}\\right]'",
            "h = '\\frac{m_1 r^2 \\dot{\\theta}}{1}'",
            "EOM = '\\ddot{r} - \\frac{m_{1}}{m_{1} + m_{2}} r \\dot{\\theta}^2 + "
            "\\frac{m_2 g}{m_1 + m_2} = 0'"),
}
SETTINGS = """[check]
required = ["theta'", "w", "h", "EOM"]

[[mistakes]]
name = "EOM"
answer = "m1*r'' - m1*r*theta'^2 + m2*g = 0"
message = "the hanging mass moves too: its inertia m2*r'' belongs in the equation"
score = 0.5
"""


@pytest.fixture
def course(tmp_path):
    """The puck, the instructor's settings beside it, and a folder of the class's files
    (and a student's notes, which are no answers file)."""
    shutil.copyfile(TRIAL.path("puck_through_hole"), tmp_path / "puck.dyn")
    (tmp_path / "puck.check.toml").write_text(SETTINGS)
    folder = tmp_path / "submissions"
    folder.mkdir()
    for student, answers in CLASS.items():
        (folder / f"{student}.toml").write_text("[answers]\n" + "\n".join(answers) + "\n")
    (folder / "notes.txt").write_text("my answers are in the email\n")
    return tmp_path


def test_the_class_is_graded_and_the_gradebook_reads_back(capsys, course):
    """ada (plain) and fay (LaTeX throughout, the equation divided by m1 + m2) score 1;
    bob's sign error and dee's constant 0 on one result each; cy's anticipated mistake
    half; eve's bracket-less product 0 with its line and column; the notes a row that
    says why they were not graded."""
    out = _cli(capsys, "grade", str(course / "puck.dyn"), str(course / "submissions"), "-o",
               str(course / "out"), "--no-progress")
    # the notes are no student's 0: the mean is the six students' (it was 0.732143 of 7)
    assert out.startswith("graded 6 submissions (mean score 0.854167, 0 unusable; 1 entry "
                          "not graded)")
    with open(course / "out" / "gradebook.csv", newline="") as table:
        rows = {row["student"]: row for row in csv.DictReader(table)}
    scores = {s: (float(r["score"]), [r[n] for n in ("theta'", "w", "h", "EOM")])
              for s, r in rows.items() if s != "notes.txt"}
    assert scores == {"ada": (1.0, ["1.0"] * 4), "bob": (0.75, ["1.0", "1.0", "1.0", "0.0"]),
                      "cy": (0.875, ["1.0", "1.0", "1.0", "0.5"]),
                      "dee": (0.75, ["1.0", "0.0", "1.0", "1.0"]),
                      "eve": (0.75, ["1.0", "1.0", "0.0", "1.0"]), "fay": (1.0, ["1.0"] * 4)}
    assert rows["notes.txt"]["error"] == "not graded: the name does not match *.toml"
    graded = {s["student"]: {r["name"]: r["feedback"] for r in s.get("results", [])}
              for s in json.loads((course / "out" / "grades.json").read_text())["students"]}
    assert graded["bob"]["EOM"].startswith("the sign of the term m1*r*theta'^2 is wrong")
    assert graded["cy"]["EOM"] == ("the hanging mass moves too: its inertia m2*r'' belongs "
                                   "in the equation")
    assert graded["dee"]["w"].startswith("compared in any order, entry (2, 1) is wrong: off "
                                         "by a constant factor: this is sqrt(6)/3 times")
    assert graded["eve"]["h"].startswith("unusable answer: eve.toml:4:20: answer 'h': unexpected "
                                         "end of statement")


def test_one_submission_through_the_gradescope_bundle(capsys, course):
    """The bundle's ``run_autograder``, run as Gradescope runs it (its root and its
    dynsym given by the environment), grades dee's file into results.json: 3 points of 4,
    the frequency's test failed with its feedback; a submission of notes alone gets a
    results.json scoring 0 that says why."""
    bundle, root = course / "bundle", course / "autograder"
    _cli(capsys, "autograder", str(course / "puck.dyn"), "-o", str(bundle))
    (root / "submission").mkdir(parents=True)
    shutil.copyfile(course / "submissions" / "dee.toml", root / "submission" / "dee.toml")
    env = {**os.environ, "AUTOGRADER_ROOT": str(root), "DYNSYM": f"{sys.executable} -m dynsym",
           "PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    subprocess.run(["bash", str(bundle / "run_autograder")], env=env, check=True,
                   capture_output=True)
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 3.0
    tests = {test["name"]: test for test in results["tests"]}
    assert [tests[n]["status"] for n in ("theta'", "w", "h", "EOM")] == [
        "passed", "failed", "passed", "passed"]
    assert "sqrt(6)/3 times the expected result" in tests["w"]["output"]
    (root / "submission" / "dee.toml").unlink()
    shutil.copyfile(course / "submissions" / "notes.txt", root / "submission" / "notes.txt")
    ran = subprocess.run(["bash", str(bundle / "run_autograder")], env=env,
                         capture_output=True, text=True)
    assert ran.returncode == 2 and "Traceback" not in ran.stderr
    results = json.loads((root / "results" / "results.json").read_text())
    assert results["score"] == 0.0 and "no answers file to grade (1 other entries: " \
        "notes.txt)" in results["output"]


def test_a_student_answers_the_wheel_on_the_web_page(tmp_path):
    """``dynsym serve`` with a token for ada, driven in headless Chromium by the browser
    tests' helpers: each equation's input says which it is (``equation of motion 1 (x)``,
    ``3 (constraint 1)``); the momentum written with the rolling used is correct, the
    equation of theta with gravity's sign turned is told so, and the score is 1 of 4 (the
    row of theta is EOM's, not asked again)."""
    browsing = pytest.importorskip("tests.serve.test_browser",
                                   reason="Playwright is not installed: the page is NOT "
                                          "driven")
    if browsing.CHROMIUM is None:
        pytest.skip("Chromium is not installed: the page is NOT driven")
    from ..serve.live import ROOT, serving
    folder = tmp_path / "problems"
    folder.mkdir()
    shutil.copyfile(TRIAL.path("wheel_pendulum"), folder / "wheel.dyn")
    db = f"sqlite:///{tmp_path / 'class.sqlite'}"
    (tmp_path / "roster.csv").write_text("student\nada\n")
    subprocess.run([sys.executable, "-m", "dynsym", "serve", str(folder), "--db", db,
                    "--issue-tokens", str(tmp_path / "roster.csv")], cwd=ROOT, check=True,
                   capture_output=True)
    token = (tmp_path / "roster.tokens.csv").read_text().splitlines()[1].split(",")[-1]
    playwright = browsing.playwright
    with serving(folder, db) as server, playwright.sync_playwright() as driver:
        chromium = driver.chromium.launch(executable_path=browsing.CHROMIUM,
                                          args=browsing.CHROMIUM_ARGS)
        page = chromium.new_page(viewport={"width": 1000, "height": 1600})
        browsing._log_in(page, server.url, token)
        page.goto(server.url + "/problems/wheel")
        page.wait_for_selector(".find .tex .katex")
        # the row of theta is EOM's (find EOM = eom(theta)): not asked twice
        assert page.locator('.find[data-name="eom_2"]').count() == 0
        labels = [page.locator(f'.find[data-name="eom_{i}"] .tex').get_attribute("data-tex")
                  for i in (1, 3)]
        assert labels == [r"\text{equation of motion 1 (x)}",
                          r"\text{equation of motion 3 (constraint 1)}"]
        browsing._answer(page, "p", "(3*M/2 + m)*x' + m*l*theta'*cos(theta)")
        browsing._answer(page, "EOM", "l*theta'' + x''*cos(theta) - g*sin(theta) = 0")
        page.click("button[type=submit]")
        playwright.expect(page.locator("#score")).to_have_text(
            "score: 0.25", timeout=60000)
        said = {name: page.locator(f'.find[data-name="{name}"] .result').inner_text()
                for name in ("p", "EOM", "eom_1")}
        page.screenshot(path=tmp_path / "feedback.png", full_page=True)
        chromium.close()
    assert said["p"] == "correct (score 1): correct (symbolic)"
    assert said["EOM"].startswith("wrong (score 0): the sign of the term ")
    assert said["eom_1"].startswith("wrong (score 0): no answer given")
    assert (tmp_path / "feedback.png").read_bytes()[:4] == b"\x89PNG"
