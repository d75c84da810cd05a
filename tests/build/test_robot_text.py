"""The DSL file of a robot derives, by Kane's method from the file alone, the motion
Pinocchio gives: the 3-joint arm (rpy origins, a weld, a prismatic joint, damping) and the
double pendulum of example-robot-data, at 100 random signed states, to 1e-9 relative."""

import numpy as np
import pytest

import dynsym
from dynsym.build.robot_text import angle, combination, number
from dynsym.numeric.rhs import make_rhs

from ..robots import ARM3, configuration, example_urdf, pinocchio_model, relative, states


def test_numbers_and_angles_are_written_short_and_exact():
    assert number(0.4000000000000001) == "0.4" and number(2.0) == "2"
    assert number(2.6279e-13) == "2.6279e-13" and number(-0.5) == "0.5"
    assert angle(1.5707963267948966) == "pi/2" and angle(-3 * np.pi / 4) == "-3*pi/4"
    assert angle(1.57079632679) == "1.57079632679"      # not pi/2 to 1e-12
    assert combination([(1.0, "A.x"), (-0.25, "A.y"), (0.0, "A.z")]) == "A.x - 0.25*A.y"


@pytest.mark.parametrize("name", ["arm3", "double_pendulum"])
def test_the_converted_file_moves_as_pinocchio_says(name, tmp_path):
    import pinocchio as pin

    data = ARM3.read_bytes() if name == "arm3" else example_urdf(name)
    path = tmp_path / f"{name}.urdf"
    path.write_bytes(data)
    model, pdata = pinocchio_model(data)
    rhs = make_rhs(dynsym.load(path), backend="lambdify")
    damping = {p: v for p, v in rhs.system.defaults.items() if p.startswith("d_")}
    assert damping
    d = np.array([damping.get(f"d_{q}", 0.0) for q in rhs.state_names[:model.nv]])
    p = rhs.parameter_vector()
    worst = 0.0
    for q, v, _ in states(model.nv):
        ours = rhs(0.0, np.concatenate([q, v]), p)[model.nv:]
        worst = max(worst, relative(ours, pin.aba(model, pdata, configuration(model, q), v,
                                                  -d * v)))
    assert worst < 1e-9


def test_joint_torques_drive_the_simulation_as_the_recursive_dynamics_say(tmp_path):
    from scipy.integrate import solve_ivp

    from dynsym.build.robot_text import joint_torques, robot_dsl
    from dynsym.build.urdf import read_urdf
    from dynsym.numeric.robot import RobotFunctions
    from dynsym.numeric.simulation import simulate

    robot = read_urdf(example_urdf("double_pendulum"))
    torques = joint_torques(robot, ["joint1=-0.2*(joint1 - 1) - 0.01*joint1'",
                                    "joint2 = 0.02*sin(3*t)"])
    text = robot_dsl(robot, "double_pendulum.urdf", torques)
    trajectory = simulate(dynsym.parse(text), 1.0, initial={"joint2": 0.3}, samples=3,
                          rtol=1e-10, atol=1e-10)
    f = RobotFunctions.of(robot)
    damping = np.array([j.damping for j in robot.joints])

    def rates(t, y):
        q, v = y[:2], y[2:]
        tau = np.array([-0.2 * (q[0] - 1) - 0.01 * v[0], 0.02 * np.sin(3 * t)]) - damping * v
        return np.concatenate([v, f.forward_dynamics(q, v, tau)])
    reference = solve_ivp(rates, (0, 1), [0, 0.3, 0, 0], rtol=1e-11, atol=1e-11)
    assert np.allclose(trajectory.y[-1], reference.y[:, -1], atol=1e-7)
    assert np.abs(trajectory.y[-1] - [0, 0.3, 0, 0]).max() > 0.1      # it moved


def test_a_converted_robot_starts_at_rest_in_the_zero_configuration(tmp_path):
    """A URDF has no initial state: ``dynsym simulate ROBOT.urdf --init q=0.3`` and
    ``dynsym code ROBOT.urdf --lang python`` asked for every other coordinate and rate
    (at a line of the converted text the user never saw), where ``--recursive`` takes
    them as 0. The converted file starts at rest at q = 0."""
    from dynsym.codegen import Program
    urdf = tmp_path / "double_pendulum.urdf"
    urdf.write_bytes(example_urdf("double_pendulum"))
    model = dynsym.load(urdf)
    assert Program.of(model).initial == (0.0, 0.0, 0.0, 0.0)
    run = model.simulate(0.5, initial={"joint1": 0.3}, samples=3)
    assert run.y[0].tolist() == [0.3, 0.0, 0.0, 0.0] and run.success
