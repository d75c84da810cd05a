"""The compiled robot dynamics against Pinocchio: M, h, inverse and forward dynamics of
Panda (7 joints), UR5 (6) and the double pendulum of example-robot-data and of a 3-joint
arm with rpy origins, a fixed weld and a prismatic joint, at 100 random signed states each,
to 1e-9 relative."""

import subprocess

import numpy as np
import pytest

from dynsym.cli import main
from dynsym.build.urdf import read_urdf
from dynsym.numeric.compiled import compiler
from dynsym.numeric.robot import RobotFunctions

from ..robots import ARM3, configuration, example_urdf, pinocchio_model, relative, states

pytestmark = pytest.mark.skipif(compiler() is None, reason="no C compiler: the robots' "
                                                          "compiled dynamics are NOT checked")
TOLERANCE = 1e-9


def _text(name: str) -> bytes:
    return ARM3.read_bytes() if name == "arm3" else example_urdf(name)


@pytest.mark.parametrize("name", ["panda", "ur5", "double_pendulum", "arm3"])
def test_dynamics_agree_with_pinocchio(name):
    import pinocchio as pin

    data = _text(name)
    model, pdata = pinocchio_model(data)
    robot = read_urdf(data, name)
    assert robot.dof == model.nv == {"panda": 7, "ur5": 6, "double_pendulum": 2,
                                     "arm3": 3}[name]
    f = RobotFunctions.of(robot)
    worst = dict.fromkeys(["M", "h", "tau", "a"], 0.0)
    for q, v, a in states(robot.dof):
        qp = configuration(model, q)
        mass = pin.crba(model, pdata, qp)
        mass = np.triu(mass) + np.triu(mass, 1).T
        for key, ours, theirs in (
                ("M", f.mass_matrix(q), mass),
                ("h", f.bias(q, v), pin.rnea(model, pdata, qp, v, np.zeros(robot.dof))),
                ("tau", f.inverse_dynamics(q, v, a), pin.rnea(model, pdata, qp, v, a)),
                ("a", f.forward_dynamics(q, v, a), pin.aba(model, pdata, qp, v, a))):
            worst[key] = max(worst[key], relative(ours, theirs))
    assert max(worst.values()) < TOLERANCE, worst


def test_wrong_sizes_are_refused_not_read_past():
    f = RobotFunctions.of(read_urdf(ARM3.read_bytes()))
    with pytest.raises(ValueError, match="arrays of 3 values"):
        f.bias(np.zeros(3), np.zeros(2))
    assert f.mass_matrix([0.0, 0.0, 0.0]).shape == (3, 3)      # lists are converted


def test_generated_c_compiles_cleanly(tmp_path, capsys):
    out = tmp_path / "arm3.c"
    assert main(["code", str(ARM3), "--lang", "c", "-o", str(out)]) == 0
    text = out.read_text()
    for function in ("mass_matrix", "bias", "inverse_dynamics", "forward_dynamics"):
        assert f"void {function}(" in text
    subprocess.run([*compiler(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-c", str(out),
                    "-o", str(tmp_path / "arm3.o")], check=True)


def _random_chain(rng, joints: int) -> bytes:
    """A URDF chain of random joints (revolute, continuous, prismatic; one weld), random
    origins with rpy, axes and inertials with their own origin and rpy."""
    def numbers(k, scale=1.0):
        return " ".join(f"{x:.6f}" for x in rng.uniform(-scale, scale, k))

    def inertial():
        sigma = rng.uniform(0.01, 1, 3)         # second moments: a body's principal moments
        moments = np.array([sigma[1] + sigma[2], sigma[0] + sigma[2], sigma[0] + sigma[1]])
        turn, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        tensor = turn @ np.diag(moments) @ turn.T
        return (f'<inertial><origin xyz="{numbers(3, 0.2)}" rpy="{numbers(3, 3)}"/>'
                f'<mass value="{rng.uniform(0.2, 3):.4f}"/><inertia ixx="{tensor[0, 0]:.9f}" '
                f'iyy="{tensor[1, 1]:.9f}" izz="{tensor[2, 2]:.9f}" ixy="{tensor[0, 1]:.9f}" '
                f'ixz="{tensor[0, 2]:.9f}" iyz="{tensor[1, 2]:.9f}"/></inertial>')
    links = ['<link name="l0"/>'] + [f'<link name="l{i}">{inertial()}</link>'
                                     for i in range(1, joints + 2)]
    kinds = list(rng.choice(["revolute", "continuous", "prismatic"], joints))
    kinds.insert(int(rng.integers(0, joints + 1)), "fixed")
    out = []
    for i, kind in enumerate(kinds, start=1):
        axis = "" if kind == "fixed" else f'<axis xyz="{numbers(3)}"/>'
        limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>' if kind in (
            "revolute", "prismatic") else ""
        out.append(f'<joint name="j{i}" type="{kind}"><parent link="l{i - 1}"/>'
                   f'<child link="l{i}"/><origin xyz="{numbers(3, 0.4)}" '
                   f'rpy="{numbers(3, 3)}"/>{axis}{limit}</joint>')
    return f'<robot name="random">{"".join(links + out)}</robot>'.encode()


@pytest.mark.parametrize("seed", range(4))
def test_random_chains_agree_with_pinocchio(seed):
    import pinocchio as pin

    rng = np.random.default_rng(seed)
    data = _random_chain(rng, 2 + seed % 3)
    model, pdata = pinocchio_model(data)
    f = RobotFunctions.of(read_urdf(data))
    for q, v, a in states(model.nv, count=20, seed=seed):
        qp = configuration(model, q)
        assert relative(f.forward_dynamics(q, v, a), pin.aba(model, pdata, qp, v, a)) < 1e-9
        assert relative(f.inverse_dynamics(q, v, a), pin.rnea(model, pdata, qp, v, a)) < 1e-9
