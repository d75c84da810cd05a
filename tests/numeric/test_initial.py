"""Initial states and constraints: dependent rates solved from the given ones, a state
that breaks a constraint refused at the initial line with the violation's size, speeds
given by name on the initial line and with --init."""

import math

import numpy as np
import pytest

import dynsym
from dynsym.cli import EXIT_INPUT, EXIT_OK, main
from dynsym.errors import ModelError
from dynsym.numeric import simulate

from ..models import CARTESIAN_PENDULUM, chaplygin_sleigh
from .conftest import TOP

#: The Chaplygin sleigh: a knife edge at C (no velocity across the blade B.y), the mass
#: centre G a distance b ahead of it.
SLEIGH = chaplygin_sleigh("m = 1, I = 0.5, b = 0.3")


def sleigh(initial: str):
    return dynsym.parse(SLEIGH + initial + "\n")


def test_a_sideways_speed_is_refused_at_the_initial_line(tmp_path, capsys):
    path = tmp_path / "sleigh.dyn"
    path.write_text(SLEIGH + "initial x = 0, y = 0, theta = 0, x' = 1, y' = 0.7, "
                             "theta' = 0.5\n", encoding="utf-8")
    assert main(["simulate", str(path)]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert f"{path}:10:1: error: the initial state breaks constraint 1 (line 9)" in err
    assert "its residual is 0.7, not 0" in err and "leave out one of its rates (y')" in err
    assert "Traceback" not in err


def test_the_dependent_rate_is_solved_from_the_others():
    theta0 = -0.7
    tr = simulate(sleigh(f"initial x = 0.1, y = -2, theta = {theta0}, x' = -1.5, "
                         "theta' = 0.8"), 3.0, rtol=1e-10, atol=1e-10)
    # no speed across the blade: -sin(theta) x' + cos(theta) y' = 0
    assert tr["y'"][0] == pytest.approx(-1.5 * math.tan(theta0), rel=1e-14)
    assert tr.constraint_error < 1e-8 and tr.balance == "energy" and tr.balance_error < 1e-8


def test_rates_the_constraints_leave_open_are_asked_for():
    """The hint says how many of the rates left out the constraints fix and which they
    are: any of them may be given (it said the constraints "do not fix" x', which they do
    given y')."""
    with pytest.raises(ModelError, match=r"the initial state lacks x'\n(.|\n)*hint: the "
                       r"constraints fix 1 of the 2 rates left out \(x', y'\): give 1 of "
                       r"them, on the initial line or e\.g\. --init x'=0"):
        simulate(sleigh("initial x = 0, y = 0, theta = 0, theta' = 1"), 1.0)


def test_configuration_constraints_check_positions_and_solve_rates():
    model = dynsym.parse(CARTESIAN_PENDULUM + "initial x = 0.6, y = -0.8, x' = 0.4\n")
    tr = simulate(model, 1.0, {"m": 1, "g": 9.81, "l": 1}, samples=3)
    assert tr["y'"][0] == pytest.approx(-0.6 * 0.4 / -0.8, rel=1e-14)   # x x' + y y' = 0
    with pytest.raises(ModelError, match=r"state \(given x, y over the initial line\) breaks "
                                         r"constraint 1 \(line \d+\): its "
                                         r"residual is -0\.28"):
        simulate(model, 1.0, {"m": 1, "g": 9.81, "l": 1}, {"x": 0.6, "y": -0.6})


def test_speeds_are_given_on_the_initial_line():
    model = dynsym.parse(TOP + "initial a = 0, b = 0, c = 0, w1 = 0.1, w2 = 0, w3 = 2\n")
    tr = simulate(model, 1.0, samples=3)
    assert tr.names[3:] == ("w1", "w2", "w3")
    assert np.array_equal(tr.y[0], [0, 0, 0, 0.1, 0, 2])


def test_a_cached_run_checks_the_initial_state_too(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "sleigh.dyn"
    path.write_text(SLEIGH + "initial x = 0, y = 0, theta = 0, x' = 1, y' = 0, theta' = 1\n",
                    encoding="utf-8")
    assert main(["simulate", str(path), "--t-end", "1"]) == EXIT_OK
    assert main(["simulate", str(path), "--t-end", "1", "--init", "y'=0.7"]) == EXIT_INPUT
    assert "its residual is 0.7, not 0" in capsys.readouterr().err


#: A bead on the wire y = x^2 (its height fixed by its abscissa), under gravity.
WIRE = CARTESIAN_PENDULUM.replace("constraint x^2 + y^2 = l^2", "constraint y = x^2")


def test_a_coordinate_the_configuration_constraints_fix_is_solved():
    tr = simulate(dynsym.parse(WIRE + "initial x = -0.7, x' = 1.2\n"), 1.0,
                  {"m": 1, "g": 9.81, "l": 1}, samples=3)
    assert tr["y"][0] == pytest.approx(0.49, rel=1e-12)
    assert tr["y'"][0] == pytest.approx(2 * -0.7 * 1.2, rel=1e-10)          # y' = 2 x x'
    assert tr.constraint_error < 1e-8


def test_several_positions_the_constraints_allow_are_listed_to_choose_from():
    model = dynsym.parse(CARTESIAN_PENDULUM + "initial x = 0.6, x' = 0.4\n")
    with pytest.raises(ModelError, match=r"the initial state lacks y: the configuration "
                                         r"constraints allow y = -0\.8 or y = 0\.8"
                                         r"(.|\n)*--init y=-0\.8"):
        simulate(model, 1.0, {"m": 1, "g": 9.81, "l": 1})


def test_coordinates_the_constraints_cannot_fix_are_asked_for():
    model = dynsym.parse(CARTESIAN_PENDULUM + "initial x' = 0.4\n")
    with pytest.raises(ModelError, match=r"lacks x, y(.|\n)*1 configuration constraint "
                                         r"fixes at most 1 coordinate"):
        simulate(model, 1.0, {"m": 1, "g": 9.81, "l": 1})
    beyond = dynsym.parse(CARTESIAN_PENDULUM + "initial x = 3, x' = 0.4\n")
    with pytest.raises(ModelError, match="no value satisfies the configuration constraints"):
        simulate(beyond, 1.0, {"m": 1, "g": 9.81, "l": 1})
