"""``dynsym eigenvalues FILE INSTANT [--sweep NAME=START:STOP:COUNT] [--plot PNG]``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from dynsym.cli import EXIT_INPUT, EXIT_OK, main
from dynsym.linear.command import Grid

from tests.eom.linear_models import (FOUR_BAR, PROBLEMS, cart_pole, four_bar_modes,
                                     hand_cart_pole)
from tests.models import pendulum

DISC = str(PROBLEMS / "rolling_disc.dyn")


def test_grid_parse():
    assert Grid.parse("v=0:10:101") == Grid("v", 0.0, 10.0, 101)
    assert list(Grid.parse("v = 1:2:3").values) == [1.0, 1.5, 2.0]
    for bad in ("v", "v=0:1", "=0:1:2", "v=a:1:2"):
        with pytest.raises(ValueError):
            Grid.parse(bad)


def test_sweep_text_and_plot(tmp_path, capsys):
    png = tmp_path / "disc.png"
    assert main(["eigenvalues", DISC, "upright", "--sweep", "v=0:3:4", "--plot",
                 str(png)]) == EXIT_OK
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "eigenvalues in the states phi, phi', psi'"
    assert out[-2] == "v = 1.27867119: a real eigenvalue crosses zero; none unstable above"
    assert png.stat().st_size > 10_000


def test_sweep_json_to_file(tmp_path):
    report = tmp_path / "out.json"
    assert main(["eigenvalues", DISC, "upright", "--sweep", "v=1:2:3", "--format", "json",
                 "-o", str(report)]) == EXIT_OK
    data = json.loads(report.read_text())
    assert data["values"] == [1.0, 1.5, 2.0] and len(data["eigenvalues"][0]) == 3


def test_one_instant(tmp_path, capsys):
    problem = tmp_path / "disc.dyn"
    problem.write_text(open(DISC).read() + "instant fast: phi = 0, theta = 0, psi = 0, x = 0, "
                       "y = 0, phi' = 0, psi' = 0, theta' = 4, v = 2\n")
    assert main(["eigenvalues", str(problem), "fast", "--format", "json"]) == EXIT_OK
    data = json.loads(capsys.readouterr().out)
    assert data["states"] == ["phi", "phi'", "psi'"] and data["status"] == "neutral"


def test_bad_inputs(tmp_path, capsys):
    assert main(["eigenvalues", DISC, "upright"]) == EXIT_INPUT        # v has no value
    assert "no numeric value" in capsys.readouterr().err
    assert main(["eigenvalues", DISC, "upright", "--sweep", "w=0:1:3"]) == EXIT_INPUT
    assert "'w' is not a constant" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["eigenvalues", DISC, "upright", "--sweep", "v=0:1"])
    assert "NAME=START:STOP:COUNT" in capsys.readouterr().err
    assert main(["eigenvalues", str(tmp_path / "none.dyn"), "upright"]) == EXIT_INPUT


PENDULUM = """\
constants m, g, l > 0
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x
particle P, mass m
gravity -g*N.x
instant up: theta = pi, theta' = 0
find eigenvalues(up)
"""


def test_symbolic_constants_are_named_for_set_and_agree_with_find(tmp_path, capsys):
    import sympy as sp

    import dynsym

    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM, encoding="utf-8")
    assert main(["eigenvalues", str(problem), "up"]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert "pendulum.dyn:1:11: error: these constants have no numeric value at the " \
           "operating point: m, g, l" in err
    assert "--set m=1" in err and "Traceback" not in err
    values = {"m": 0.7, "g": 9.81, "l": 2.5}
    assert main(["eigenvalues", str(problem), "up", "--format", "json",
                 *[f"--set={k}={v}" for k, v in values.items()]]) == EXIT_OK
    numeric = sorted((re, im) for re, im in json.loads(capsys.readouterr().out)["eigenvalues"])
    model = dynsym.load(problem)
    found = dynsym.derive(model)[1]                  # find eigenvalues(up), in symbols
    symbols = {model.constant(k).symbol: v for k, v in values.items()}
    expected = sorted((z.real, z.imag) for z in (complex(sp.sympify(e).xreplace(symbols))
                                                 for (e,) in found.matrix))
    assert [x for z in numeric for x in z] == pytest.approx([x for z in expected for x in z],
                                                            rel=1e-10, abs=1e-12)
    assert main(["eigenvalues", str(problem), "up", "--set", "F=1"]) == EXIT_INPUT
    assert "--set F: not a constant" in capsys.readouterr().err


def test_every_problem_of_the_instant_is_printed_at_its_line(tmp_path, capsys):
    """The constants without values at their declarations, one problem per line, and the
    coordinates the instant leaves out at the instant's line, in one run."""
    problem = tmp_path / "bare.dyn"
    problem.write_text(PENDULUM.replace("constants m, g, l > 0", "constants m, g\nconstants l")
                       .replace("instant up: theta = pi, theta' = 0", "instant up: theta' = 0"),
                       encoding="utf-8")
    assert main(["eigenvalues", str(problem), "up"]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert "bare.dyn:1:11: error: these constants have no numeric value at the operating " \
           "point: m, g" in err
    assert "bare.dyn:2:11: error: these constants have no numeric value at the operating " \
           "point: l" in err
    assert "bare.dyn:10:9: error: the operating point leaves out 1 coordinate(s) (theta)" \
           in err
    assert "Traceback" not in err


def _cart_pole_file(tmp_path):
    path = tmp_path / "cart_pole.dyn"
    path.write_text(cart_pole("M = 1, m = 0.1, l = 0.5, g"))
    return str(path)


def test_linearize_json_gives_a_and_b(tmp_path, capsys):
    path = _cart_pole_file(tmp_path)
    assert main(["linearize", path, "upright", "--set", "g=9.81", "--format", "json"]) \
        == EXIT_OK
    data = json.loads(capsys.readouterr().out)
    A, B = hand_cart_pole(1, 0.1, 0.5, 9.81)
    assert data["states"] == ["x", "theta", "x'", "theta'"] and data["inputs"] == ["F"]
    np.testing.assert_allclose(data["A"], A, atol=1e-12)
    np.testing.assert_allclose(data["B"], B, atol=1e-12)
    assert max(re for re, _ in data["eigenvalues"]) == pytest.approx(np.sqrt(A[3, 1]))


def test_linearize_text(tmp_path, capsys):
    path = _cart_pole_file(tmp_path)
    assert main(["linearize", path, "upright", "--set", "g=9.81"]) == EXIT_OK
    lines = capsys.readouterr().out.splitlines()
    assert lines[:3] == ["linearized at upright: z' = A z + B r",
                         "states z: x, theta, x', theta'", "inputs r: F"]
    assert lines[3].split()[-4:] == ["x", "theta", "x'", "theta'"]
    assert [float(v) for v in lines[-3].split()] == pytest.approx([0.9756097561])


def test_linearize_names_its_vectors_by_letters_the_model_leaves_free(tmp_path, capsys):
    """trial9b: a ball and beam's coordinate r stood in "states z: r, theta, ..." beside
    "inputs r: T"; a model that calls something z takes x for the states."""
    path = tmp_path / "renamed.dyn"
    text = cart_pole("M = 1, m = 0.1, l = 0.5, g = 9.81")
    for old, new in (("x, theta", "r, z"), ("z, theta)", "z, z)"), ("O + x", "O + r"),
                     ("x = 0, theta = 0", "r = 0, z = 0")):
        text = text.replace(old, new)
    path.write_text(text)
    assert main(["linearize", str(path), "upright"]) == EXIT_OK
    lines = capsys.readouterr().out.splitlines()
    assert lines[:3] == ["linearized at upright: x' = A x + B u",
                         "states x: r, z, r', z'", "inputs u: F"]


def test_linearize_names_what_is_missing(tmp_path, capsys):
    path = _cart_pole_file(tmp_path)
    assert main(["linearize", path, "upright"]) == EXIT_INPUT        # g has no value
    assert "cart_pole.dyn:1:" in capsys.readouterr().err
    assert main(["linearize", path, "sideways", "--set", "g=1"]) == EXIT_INPUT
    assert "no instant named 'sideways'; expected one of upright" in capsys.readouterr().err


def test_an_instant_of_time_alone_with_a_solved_reaction_names_the_coordinate_left_out(
        tmp_path, capsys):
    """``instant I: t = 0`` and ``solve Nb at I`` (a value holding r' and r''): the time
    reached into r'(t) (a traceback, "can't calculate derivative wrt 0")."""
    path = tmp_path / "bead.dyn"
    path.write_text("constants m = 1, Omega = 1, g = 9.81, Nb\ncoordinates r\nframe N\n"
                    "frame B = rotate(N, z, Omega*t)\npoint O\npoint P = O + r*B.x\n"
                    "particle P, mass m\ngravity -g*N.y\nforce P: Nb*B.y\neom lagrange\n"
                    "instant I: t = 0\nsolve Nb at I: dot(newton(P), B.y) = 0\n")
    assert main(["linearize", str(path), "I"]) == EXIT_INPUT
    assert "bead.dyn:11:9: error: the operating point leaves out 1 coordinate(s) (r)" \
        in capsys.readouterr().err


#: A pendulum held horizontal: no equilibrium there (gravity's moment is unbalanced), and
#: its linearization A = [[0, 1], [0, 0]] leaves no state that another depends on.
HORIZONTAL = pendulum("m = 1, l = 1, g = 9.81", "instant level: theta = 0, theta' = 0\n"
                      "instant down: theta = -pi/2, theta' = 0\n")


def test_an_instant_off_equilibrium_is_said_so_and_no_states_is_not_stable(tmp_path, capsys):
    path = tmp_path / "horizontal.dyn"
    path.write_text(HORIZONTAL, encoding="utf-8")
    assert main(["eigenvalues", str(path), "level"]) == EXIT_OK
    text = capsys.readouterr().out
    assert "\nneutral\n" in text and "stable" not in text.replace("neutral", "")
    assert "level is not an equilibrium or a steady motion" in text
    assert main(["eigenvalues", str(path), "level", "--format", "json"]) == EXIT_OK
    report = json.loads(capsys.readouterr().out)
    assert report["status"] == "neutral" and report["unbalanced"] == pytest.approx(9.81)
    assert main(["linearize", str(path), "level"]) == EXIT_OK
    assert "drifts from it" in capsys.readouterr().out
    # hanging down it is one: no note, an undamped oscillation at sqrt(g/l)
    assert main(["eigenvalues", str(path), "down", "--format", "json"]) == EXIT_OK
    report = json.loads(capsys.readouterr().out)
    assert report["unbalanced"] == 0 and report["status"] == "neutral"
    assert [abs(complex(*z)) for z in report["eigenvalues"]] == pytest.approx([9.81**0.5] * 2)


def test_values_against_a_declared_sign_are_refused(tmp_path, capsys):
    """l > 0: --set l=-2 and a sweep through l <= 0 are refused at l's declaration (they
    were used, with results derived for l > 0)."""
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM, encoding="utf-8")
    given = ["--set", "m=1", "--set", "g=9.81"]
    assert main(["eigenvalues", str(problem), "up", *given, "--set", "l=-2"]) == EXIT_INPUT
    assert "pendulum.dyn:1:17: error: --set l: l is declared > 0 but is given -2" \
        in capsys.readouterr().err
    assert main(["eigenvalues", str(problem), "up", *given, "--sweep", "l=-1:1:3"]) \
        == EXIT_INPUT
    assert "--sweep l: l is declared > 0 but the range reaches -1" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["linearize", "eigenvalues"])
def test_the_assembly_modes_of_a_four_bar_are_listed_to_choose_one(command, tmp_path,
                                                                    capsys):
    """The crank given, the loop closes in two modes: both are listed at the instant's
    line (none taken), and the hint's values, written into the instant, are the mode
    computed from the circles and linearize there."""
    path = tmp_path / "four_bar.dyn"
    path.write_text(FOUR_BAR, encoding="utf-8")
    assert main([command, str(path), "S"]) == EXIT_INPUT
    err = capsys.readouterr().err
    (q2, q3), (p2, p3) = four_bar_modes()
    assert (f"four_bar.dyn:16:9: error: the operating point leaves out q2, q3: the "
            f"configuration constraints allow q2 = {q2:.6g}, q3 = {q3:.6g} or "
            f"q2 = {p2:.6g}, q3 = {p3:.6g}\n") in err and "Traceback" not in err
    choice = err.split("hint: choose one: ")[1].split(" at the instant")[0]
    given = dict(pair.split(" = ") for pair in choice.split(", "))
    assert [float(given["q2"]), float(given["q3"])] == pytest.approx([q2, q3], abs=1e-11)
    path.write_text(FOUR_BAR.replace("q1 = pi/2,", f"q1 = pi/2, {choice},"), encoding="utf-8")
    assert main([command, str(path), "S", "--format", "json"]) == EXIT_OK
    assert json.loads(capsys.readouterr().out)["states"] == ["q1", "q1'"]


def test_the_files_solves_at_the_instant_are_applied(tmp_path, capsys):
    """``dynsym eigenvalues`` about a steady motion whose rate the file solves there: it
    asked for ``--set w=1`` ('these constants have no numeric value'); the cone's small
    oscillations are at w sqrt(1 + 3 cos^2(th0)), w^2 = g/(l cos(th0))."""
    from tests.queries.test_solve import CONE
    problem = tmp_path / "cone.dyn"
    problem.write_text(CONE)
    assert main(["eigenvalues", str(problem), "steady", "--format", "json"]) == EXIT_OK
    data = json.loads(capsys.readouterr().out)
    nutation = np.sqrt(9.81 / np.cos(0.6) * (1 + 3 * np.cos(0.6)**2))
    assert sorted(im for _, im in data["eigenvalues"] if abs(im) > 1e-9) == \
        pytest.approx([-nutation, nutation])


def test_the_json_writes_no_negative_zero(capsys):
    """The disc's eigenvalues in JSON had -0.0 parts (a zero eigenvalue's real part, the
    sweep's at v = 0), which read as a sign; every number is written as JSON's 0.0."""
    assert main(["linearize", DISC, "upright", "--set", "v=2", "--format", "json"]) == EXIT_OK
    assert main(["eigenvalues", DISC, "upright", "--sweep", "v=0:3:4", "--format",
                 "json"]) == EXIT_OK
    assert main(["eigenvalues", DISC, "upright", "--set", "v=2", "--format", "json"]) == EXIT_OK
    out = capsys.readouterr().out
    assert "-0.0," not in out and "-0.0\n" not in out and out.count("0.0") > 3
