"""A robot simulated from its recursive dynamics: the compiled stepper over the generated
forward dynamics with torque expressions and damping agrees with solve_ivp over the
Python callable, and the command runs a URDF with --recursive."""

import csv

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from dynsym.cli import main
from dynsym.build.urdf import read_urdf
from dynsym.errors import DynsymError
from dynsym.numeric.compiled import compiler
from dynsym.numeric.robot import RobotFunctions
from dynsym.numeric.robot_motion import simulate_robot, torque_expressions
from dynsym.numeric.stepper import Settings

from ..robots import ARM3

pytestmark = pytest.mark.skipif(compiler() is None, reason="no C compiler: the robots' "
                                                          "recursive motion is NOT run")
TORQUES = ["shoulder=-2*(shoulder - 1) - shoulder'", "slide = 0.5*sin(3*t) - 10*slide"]


def test_the_motion_agrees_with_solve_ivp_over_the_callable():
    robot = read_urdf(ARM3.read_bytes())
    start = {"elbow_1": 0.3, "slide": 0.05}
    run = simulate_robot(robot, torque_expressions(robot, TORQUES), start, 1.0, samples=3,
                         settings=Settings(rtol=1e-11, atol=1e-11))
    f, d = RobotFunctions.of(robot), np.array([j.damping for j in robot.joints])

    def rates(t, y):
        q, v = y[:3], y[3:]
        tau = np.array([-2 * (q[0] - 1) - v[0], 0, 0.5 * np.sin(3 * t) - 10 * q[2]]) - d * v
        return np.concatenate([v, f.forward_dynamics(q, v, tau)])
    reference = solve_ivp(rates, (0, 1), [0, 0.3, 0.05, 0, 0, 0], rtol=1e-12, atol=1e-12)
    assert run.success and np.allclose(run.y[-1], reference.y[:, -1], atol=1e-8)


def test_torques_and_initial_values_of_no_joint_are_refused():
    robot = read_urdf(ARM3.read_bytes())
    with pytest.raises(DynsymError, match="not JOINT=EXPR"):
        torque_expressions(robot, ["wrist=1"])
    with pytest.raises(DynsymError, match="not a joint"):
        simulate_robot(robot, {}, {"wrist": 1.0}, 1.0)


def test_the_command_simulates_a_urdf_recursively(tmp_path, capsys):
    out = tmp_path / "arm3.csv"
    assert main(["simulate", str(ARM3), "--recursive", "--t-end", "0.5", "--samples", "6",
                 "--init", "elbow_1=0.3", *[f"--torque={t}" for t in TORQUES],
                 "--out", str(out)]) == 0
    rows = list(csv.reader(open(out)))
    assert rows[0][:4] == ["t", "shoulder", "elbow_1", "slide"] and len(rows) == 7
    assert "reached the end time" in capsys.readouterr().out
    assert main(["simulate", str(ARM3), "--recursive", "--set", "g=1"]) == 2
