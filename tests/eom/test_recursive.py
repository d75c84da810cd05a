"""The symbolic Newton-Euler and composite-rigid-body programs: the pendulum's closed form,
M symmetric and positive definite, tau = M a + h, and Pinocchio's values for the arm."""

import math

import numpy as np
import pytest
import symengine as se

from dynsym.build.urdf import read_urdf
from dynsym.eom import recursive
from dynsym.model.robot import Body, Joint, Robot

from ..robots import ARM3, configuration, pinocchio_model, relative, states


def _values(robot, q, v=None, a=None) -> dict:
    values = {f"q_{n}": x for n, x in zip(robot.coordinates, q)}
    values.update({f"v_{n}": x for n, x in zip(robot.coordinates, v if v is not None else q)})
    values.update({f"a_{n}": x for n, x in zip(robot.coordinates, a if a is not None else q)})
    return values


def test_a_slider_crank_of_point_masses_has_its_closed_form():
    # a rod of mass m, centre l/2 below a hinge on a cart of mass M sliding along x
    cart = Body(3.0, (0.0, 0.0, 0.0), ((0.0,) * 3,) * 3)
    rod = Body(2.0, (0.0, 0.0, -0.5), ((2 / 12, 0, 0), (0, 2 / 12, 0), (0, 0, 0)))
    robot = Robot("cart-pole", "world", (
        Joint("x", "prismatic", -1, "cart", (1.0, 0.0, 0.0), cart),
        Joint("th", "revolute", 0, "pole", (0.0, 1.0, 0.0), rod)))
    q, v = [0.4, 0.7], [0.3, -1.1]
    m, l, g = 2.0, 1.0, 9.81
    c, s = math.cos(q[1]), math.sin(q[1])
    # the pole's centre at (x - l/2 sin th, -l/2 cos th) in (x, z): rotation about +y
    expected_m = [[5.0, -m * l / 2 * c], [-m * l / 2 * c, m * l ** 2 / 3]]
    expected_h = [m * l / 2 * s * v[1] ** 2, m * g * l / 2 * s]
    mass = recursive.mass_matrix(robot).evaluate(_values(robot, q))
    assert np.allclose(np.reshape(mass, (2, 2)), expected_m)
    assert np.allclose(recursive.bias(robot).evaluate(_values(robot, q, v)), expected_h)


def test_programs_agree_with_each_other_and_pinocchio():
    import pinocchio as pin

    data = ARM3.read_bytes()
    model, pdata = pinocchio_model(data)
    robot = read_urdf(data)
    programs = [recursive.mass_matrix(robot), recursive.bias(robot),
                recursive.inverse_dynamics(robot), recursive.mass_and_bias(robot)]
    for q, v, a in states(3, count=5):
        values = _values(robot, q, v, a)
        mass, h, tau, both = (np.array(p.evaluate(values)) for p in programs)
        mass = mass.reshape(3, 3)
        assert np.allclose(mass, mass.T) and np.all(np.linalg.eigvalsh(mass) > 0)
        assert np.allclose(tau, mass @ a + h, rtol=1e-12, atol=1e-12)
        assert np.allclose(both, np.concatenate([mass.ravel(), h]))
        assert relative(tau, pin.rnea(model, pdata, configuration(model, q), v, a)) < 1e-12


def test_assignments_nothing_reads_are_left_out():
    robot = read_urdf(ARM3.read_bytes())
    program = recursive.mass_matrix(robot)
    read = set().union(*(se.sympify(e).free_symbols for e in program.outputs))
    for name, expr in reversed(program.assignments):
        assert name in read
        read |= expr.free_symbols
    assert not any(str(s).startswith("v_") for s in read)       # M does not read rates


def test_a_joint_that_is_not_revolute_or_prismatic_is_refused():
    with pytest.raises(ValueError, match="revolute, prismatic"):
        Joint("j", "planar", -1, "l", (0, 0, 1), Body(1.0, (0, 0, 0), ((0,) * 3,) * 3))
