"""``dynsym simulate FILE``: files written, bad values reported with exit status 2."""

import csv
from pathlib import Path

import pytest
from PIL import Image

from dynsym.cli import EXIT_INPUT, EXIT_OK, EXIT_WRONG, main

from ..models import SHAKEN_SUPPORT

LEVER = (Path(__file__).resolve().parents[2] / "problems" / "ch4"
         / "ex4_07_spring_lever_system.dyn")
VALUES = ["--set", "m=1", "--set", "l=1", "--set", "g=9.81", "--set", "K_T=10"]


def test_simulate_writes_csv_png_and_gif(tmp_path, capsys):
    out, png, gif = tmp_path / "t.csv", tmp_path / "t.png", tmp_path / "t.gif"
    status = main(["simulate", str(LEVER), "--t-end", "2", *VALUES, "--init", "theta=0.5",
                   "--init", "theta'=0", "--samples", "21", "--out", str(out),
                   "--plot", str(png), "--animate", str(gif), "--record-when", "theta"])
    assert status == EXIT_OK
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["t [s]", "theta [rad]", "theta' [rad/s]"] and len(rows) == 22
    assert Image.open(png).format == "PNG" and Image.open(gif).format == "GIF"
    report = capsys.readouterr().out
    assert "reached the end time" in report and "energy drift" in report
    assert "event theta: t = 0.379" in report


def test_stop_when(tmp_path, capsys):
    assert main(["simulate", str(LEVER), *VALUES, "--init", "theta=0.5", "--init",
                 "theta'=0", "--stop-when", "theta"]) == EXIT_OK
    assert "stopped by an event" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["--set", "m=x"], "unknown name 'x'"),
    (["--set", "q=1"], "--set q: not a constant or prescribed function; expected one of m, l"),
    (["--set", "m"], "--set 'm' is not name=value"),
    (["--init", "theta''=1"], "--init theta'': not a state variable"),
    (["--init", "thet'=1"], "expected a coordinate q, its rate q' or a speed: theta\n"
                            "    hint: did you mean --init theta'=1?"),
    (["--init", "theta=(1"], "--init theta"),
    ([], "the parameters m, l, g, K_T have no values"),
    (VALUES, "the initial state lacks theta, theta'"),
    (["--set", "m=-1"], "--set m: m is declared > 0 but is given -1"),
    (["--stop-when", "lamda"], "hint: an event may name t, the constants (m, l, g, K_T), "
                               "the coordinates, their rates and accelerations (theta, "
                               "theta', theta''), the multipliers of Lagrange's equations of "
                               "a constrained model (lambda_1, ...), and in functions the "
                               "frames, points and vectors (dot(P - O, N.x)); not a find's"),
    (["--stop-when", "lambda_1"], "lambda_1 is not a multiplier of these equations: they "
                                  "have none\n    hint: Lagrange's equations of a constrained "
                                  "model have one multiplier per constraint row"),
])
def test_bad_values_exit_2_with_a_message(argv, message, capsys):
    assert main(["simulate", str(LEVER), *argv]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_bad_values_are_reported_together(capsys):
    assert main(["simulate", str(LEVER), "--set", "m=x", "--init", "zz=1"]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert "unknown name 'x'" in err and "--init zz" in err


def test_progress_bar_on_request(capsys):
    assert main(["simulate", str(LEVER), *VALUES, "--init", "theta=0.5", "--init", "theta'=0",
                 "--t-end", "1", "--progress"]) == EXIT_OK
    err = capsys.readouterr().err
    assert "] 100%" in err and "#" * 40 in err


def test_an_impulse_in_the_equations_is_refused_at_its_load(tmp_path, capsys):
    problem = tmp_path / "blow.dyn"
    problem.write_text("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                       "particle P, mass 1\nspring P, O: 4\n"
                       "force P: unit_impulse(t - 1)*N.x\ninitial x = 0, x' = 0\n")
    assert main(["simulate", str(problem)]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert f"{problem}:7:1: error: cannot integrate an impulse (unit_impulse)" in err
    assert "as an impact" in err


def test_drawing_the_animation_is_not_integration_time(tmp_path, capsys):
    assert main(["simulate", str(LEVER), *VALUES, "--init", "theta=0.5", "--init",
                 "theta'=0", "--t-end", "1", "--animate", str(tmp_path / "a.gif")]) == EXIT_OK
    line = capsys.readouterr().out.splitlines()[-1]
    prepare, integrate, write = (float(part.split()[0]) for part in
                                 line.removeprefix("time: ").split(", "))
    assert line.startswith("time: ") and "s to integrate" in line
    assert 0 < integrate < write and prepare > 0


@pytest.mark.parametrize("samples, rtol, explained", [
    (201, 1e-8, True),       # 6 samples a period of the shaking: the quadrature's residual
    (20001, 1e-8, False),    # resolved: what is left (1e-8) is the motion's
    (20001, 1e-4, False),    # a loose tolerance: the motion's own error
])
def test_a_power_residual_that_is_the_quadratures_says_so(tmp_path, capsys, samples, rtol,
                                                           explained):
    import json

    path = tmp_path / "shaken.dyn"
    path.write_text(SHAKEN_SUPPORT, encoding="utf-8")
    argv = ["simulate", str(path), "--t-end", "1", "--samples", str(samples), "--rtol",
            str(rtol), "--atol", str(rtol)]
    assert main(argv) == EXIT_OK
    out = capsys.readouterr().out
    assert ("most of it is the power's integral over the" in out) == explained
    assert main(argv + ["--format", "json"]) == EXIT_OK
    run = json.loads(capsys.readouterr().out)
    residual, quadrature = run["balance_error"], run["balance_quadrature_error"]
    assert (quadrature >= 0.5 * residual) == explained
    if explained:
        assert 0.5 < quadrature / residual < 2      # Richardson's estimate is the residual


def _stalled(message, last_rate, success=False, switching=("x'",)):
    from types import SimpleNamespace
    return SimpleNamespace(success=success, message=message, names=("x", "x'"),
                           y=[[0.5, 0.0], [0.2, -1.3], [0.03, last_rate]], t=[0.0, 0.5, 1.0],
                           switching=switching, steps=10_000_000, reached=1.25)


@pytest.mark.parametrize("run, said", [
    (_stalled("too many steps", 7e-9), "chatters"),              # Coulomb friction, stuck
    (_stalled("the step size became too small", -2e-8), "chatters"),
    (_stalled("too many steps", 0.4), "too fast or too stiff"),  # stalled while moving
    # at rest, but no sign(x') in the equations: a gyrostat spun at 1e9 rad/s (it was
    # told of Coulomb friction it does not have)
    (_stalled("too many steps", 7e-9, switching=()), "too fast or too stiff"),
    (_stalled("the step size became too small", -2e-8, switching=()), None),
    (_stalled("reached the end time", 0.0, success=True), None),
])
def test_a_stall_says_why_and_what_to_do(run, said):
    from dynsym.numeric.command import _stalled

    lines = _stalled(run)
    assert (said in lines[0]) if said else not lines
    if said == "chatters":
        assert lines[0].startswith("  x' is ") and "sign(x')" in lines[0]
        assert "--stop-when \"x'\"" in lines[0]
    if said == "too fast or too stiff":
        assert "about 1.2e-07 s a step" in lines[0]


def test_a_run_that_fails_between_samples_says_how_far_it_got():
    """10,000,000 steps reached t = 0.0012 before the first output sample: the summary
    said 't = 0 .. 0' (the last sample's time)."""
    import numpy as np

    from dynsym.numeric.command import summary, summary_dict
    from dynsym.numeric.trajectory import Trajectory

    run = Trajectory(np.array([0.0]), np.array([[0.0, 1e9]]), ("x", "x'"),
                     message="too many steps", success=False, nfev=7, steps=10_000_000,
                     reached=0.0012)
    lines = summary(run, 0.0, 0.0).splitlines()
    assert lines[0] == ("t = 0 .. 0.0012: too many steps; 10000000 steps, 7 right-hand side "
                        "evaluations")
    assert lines[1] == "  the output samples end at t = 0, before it"
    assert lines[2].startswith("  about 1.2e-10 s a step: the motion is too fast")
    data = summary_dict(run, 0.0, 0.0)
    assert (data["t_end"], data["t_reached"]) == (0.0, 0.0012)


def test_the_compiled_stepper_says_where_it_stopped(tmp_path):
    """The C stepper's own time, past the last output time where it stops between two."""
    import dynsym
    from dynsym.numeric.integration import Settings, integrate
    from dynsym.numeric.rhs import make_rhs

    m = dynsym.parse("constants k = 100\ncoordinates x\nframe N\npoint O\n"
                     "point P = O + x*N.x\nparticle P, mass 1\npotential k*x^2/2")
    f = make_rhs(m, backend="c")
    run = integrate(f, [1.0, 0.0], f.parameter_vector({}), [0.0, 1.0, 2.0],
                    settings=Settings(max_steps=20))
    assert not run.success and run.message == "too many steps"
    assert list(run.t) == [0.0] and 0 < run.reached < 1


def test_a_power_residual_over_too_few_samples_says_it_cannot_be_judged(tmp_path, capsys):
    """``--samples 3``: a residual of 0.1 was printed as the motion's, with no word that
    three samples cannot integrate the power (the estimate needs 5)."""
    path = tmp_path / "shaken.dyn"
    path.write_text(SHAKEN_SUPPORT, encoding="utf-8")
    assert main(["simulate", str(path), "--t-end", "1", "--samples", "3"]) == EXIT_OK
    out = capsys.readouterr().out
    assert "the power's integral over only 3 output samples is too coarse" in out
    assert main(["simulate", str(path), "--t-end", "1", "--samples", "5"]) == EXIT_OK
    assert "too coarse" not in capsys.readouterr().out


#: A mass on a spring, pulled through a massless point Q by a damper: no mass moves with y.
MASSLESS = """constants m = 1, k = 1, c = 1
coordinates x, y
frame N
point O
point P = O + x*N.x
point Q = P + y*N.x
particle P, mass m
spring O, P: k
damper P, Q: c
initial x = 0.1, y = 0.2, x' = 0, y' = 0.3
"""


def test_a_run_stopped_by_a_singular_mass_matrix_says_so_cold_and_cached(tmp_path, capsys):
    """It said only "the state is no longer finite; 0 steps" (and, from the cache, would
    again): the mass matrix is singular, and the coordinate without mass is named."""
    path = tmp_path / "massless.dyn"
    path.write_text(MASSLESS, encoding="utf-8")
    for _ in ("cold", "cached"):
        assert main(["simulate", str(path), "--t-end", "1"]) == EXIT_WRONG   # not reached
        first = capsys.readouterr().out.splitlines()[0]
        assert "the mass matrix is singular at t = 0 (no mass moves with y: a massless " \
            "coordinate" in first, first


#: Two coordinates along one axis (the point placed at x*N.x + y*N.x).
TWO_ALONG_ONE_AXIS = MASSLESS.replace("point Q = P + y*N.x", "point Q = O + x*N.x + y*N.x") \
    .replace("particle P, mass m", "particle Q, mass m")

#: A ball on a turntable whose first rolling constraint is written in the ball's frame:
#: solving it for the dependent speeds divides by sin(b), zero at the start.
BALL_AT_A_SINGULAR_START = """constants m = 1, r = 1, W = 1
coordinates x, y, a, b, c
frame N
frame D = euler(N, xyz, a, b, c)
point O
point G = O + x*N.x + y*N.y + r*N.z
point C = O + x*N.x + y*N.y
body ball: frame D, center G, mass m, inertia sphere(r)
constraint dot(vel(C, D, ball), D.x) = -W*y
constraint dot(vel(C, N, ball), N.y) = W*x
initial x = 1, y = 0, a = 0, b = 0, c = 0, y' = 0.5, b' = 0, c' = 0
"""


#: A pendulum whose string's length is prescribed, sin(t): zero at the start, nowhere
#: else. It was called "a massless coordinate; eliminate it or give it mass".
LENGTH_ZERO_AT_THE_START = """\
constants m = 1, g = 9.81
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O - sin(t)*A.y
particle P, mass m
gravity -g*N.y
initial theta = 0.2, theta' = 0
"""


#: A bob at the distance a - b from its pivot, with a = b: no mass moves with theta for
#: these values only. It was called "a massless coordinate; eliminate it".
EQUAL_LENGTHS = """\
constants m = 1, a = 1.3, b = 1.3
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + (a - b)*A.x
particle P, mass m
initial theta = 0.2, theta' = 1
"""


@pytest.mark.parametrize("model, said", [
    (EQUAL_LENGTHS, "the mass matrix is singular at t = 0 (no mass moves with theta with "
                    "these values of the constants, unlike with others"),
    (LENGTH_ZERO_AT_THE_START, "the mass matrix is singular at t = 0 (no mass moves with "
                               "theta in this state, unlike in others: a singular "
                               "configuration"),
    (TWO_ALONG_ONE_AXIS, "the mass matrix is singular at t = 0 (no mass moves at the rates "
                         "x' = 1, y' = -1 with the others at rest: x and y do not move the "
                         "masses independently"),
    (BALL_AT_A_SINGULAR_START, "the equations of motion divide by zero at t = 0 (the mass "
                               "matrix is infinite there"),
])
def test_a_run_that_cannot_start_says_why(tmp_path, capsys, model, said):
    """Both said only "the state is no longer finite; 0 steps"."""
    path = tmp_path / "model.dyn"
    path.write_text(model, encoding="utf-8")
    assert main(["simulate", str(path), "--t-end", "1"]) == EXIT_WRONG
    lines = capsys.readouterr().out.splitlines()
    assert said in lines[0]
    assert lines[1].startswith("time: ")           # no balance of a run that never began
