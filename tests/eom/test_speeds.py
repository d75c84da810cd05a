"""Generalized speeds declared on frames: kinematic equations and the equations of motion
in terms of the speeds agree with the same system written with coordinate rates."""

import random

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.errors import ModelError
from dynsym.model.symbols import coordinate, derivative, freeze

from ..models import HEAVY_TOP

CHAIN = """
constants m, l, I1, I2, I3, g, k
coordinates a1, b1, c1, a2, b2, c2
frame N
frame B1 = euler(N, xyz, a1, b1, c1){s1}
frame B2 = euler(B1, zxz, a2, b2, c2){s2}
point J0
point G1 = J0 + l/2*B1.z
point J1 = J0 + l*B1.z
point G2 = J1 + l/2*B2.z
body one: frame B1, center G1, mass m, inertia I1, I2, I3
body two: frame B2, center G2, mass m, inertia I1, I2, I3, I1/10, I2/20, I3/30
gravity -g*N.z
spring G2, J0: k, l
torque B2, B1: sin(t)*B2.x
"""


def _numbers(expr, values):
    frozen, _ = freeze(expr)
    return complex(frozen.evalf(subs={s: values[s.name] for s in frozen.free_symbols})).real


def _solve(eom, values):
    (M, f), _ = freeze(sp.Tuple(eom.mass_matrix, eom.forcing))
    subs = lambda e: e.xreplace({s: values[s.name] for s in e.free_symbols})
    return np.linalg.solve(np.array(subs(M).evalf().tolist(), dtype=float),
                           np.array(subs(f).evalf().tolist(), dtype=float)).ravel()


def test_kinematic_equations_of_the_xyz_sequence():
    m = dynsym.parse("coordinates a, b, c\nframe N\nframe B = euler(N, xyz, a, b, c) "
                     "speeds w1, w2, w3")
    a, b, c = (coordinate(n) for n in "abc")
    w1, w2, w3 = (coordinate(n) for n in ("w1", "w2", "w3"))
    rates = m.kinematic_equations
    expected = {derivative(a, 1): (w1 * sp.cos(c) - w2 * sp.sin(c)) / sp.cos(b),
                derivative(b, 1): w1 * sp.sin(c) + w2 * sp.cos(c),
                derivative(c, 1): w3 - sp.tan(b) * (w1 * sp.cos(c) - w2 * sp.sin(c))}
    for rate, value in expected.items():
        assert sp.simplify(rates[rate] - value) == 0
    w = m.kinematics.express(m.kinematics.angvel("B", "N"), "B")
    assert w == (w1, w2, w3)


@pytest.mark.parametrize("method", ["kane", "newton"])
def test_speeds_agree_with_coordinate_rates(method):
    """w' from the equations in the speeds equals (Y q')' from those in the rates."""
    with_speeds = dynsym.parse(CHAIN.format(s1=" speeds u1, u2, u3", s2=" speeds v1, v2, v3"))
    plain = dynsym.parse(CHAIN.format(s1="", s2=""))
    rng = random.Random(7)
    values = {n: rng.uniform(0.3, 1.2) for n in ("m", "l", "I1", "I2", "I3", "g", "k", "t")}
    angles = ("a1", "b1", "c1", "a2", "b2", "c2")
    values.update({q: rng.uniform(0.2, 1.0) for q in angles})
    values.update({q + "'": rng.uniform(-1, 1) for q in angles})
    # the speeds at this state: absolute angular velocities in each body's basis
    k = plain.kinematics
    speeds = []
    for frame in ("B1", "B2"):
        speeds += [_numbers(c, values) for c in k.express(k.angvel(frame, "N"), frame)]
    for name, value in zip(("u1", "u2", "u3", "v1", "v2", "v3"), speeds):
        values[name] = value
    rates_eom = derive_eom(plain, method)
    accelerations = _solve(rates_eom, values)
    values.update({q + "''": acc for q, acc in zip(angles, accelerations)})
    expected = []
    for frame in ("B1", "B2"):
        expected += [_numbers(c, values) for c in k.express(k.angacc(frame, "N"), frame)]
    speeds_eom = derive_eom(with_speeds, method)
    assert speeds_eom.to_dict()["speeds"] == ["u1(t)", "u2(t)", "u3(t)", "v1(t)", "v2(t)",
                                              "v3(t)"]
    got = _solve(speeds_eom, values)
    assert np.allclose(got, expected, rtol=1e-9, atol=1e-9)


def test_euler_equations_of_a_heavy_top_in_body_axes():
    m = dynsym.parse(HEAVY_TOP)
    eom = derive_eom(m).simplified()
    I1, I2, I3, l, mass = sp.symbols("I1 I2 I3 l m", real=True)
    assert eom.mass_matrix == sp.diag(I1 + mass * l**2, I2 + mass * l**2, I3)
    w1, w2, w3 = (coordinate(n) for n in ("w1", "w2", "w3"))
    assert sp.simplify(eom.forcing[2] - (I1 - I2) * w1 * w2) == 0


def test_lagrange_refuses_speeds():
    m = dynsym.parse("constants m\ncoordinates a, b, c\nframe N\n"
                     "frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3\npoint O\n"
                     "body top: frame B, center O, mass m, inertia 1, 2, 3")
    with pytest.raises(ModelError, match="Lagrange"):
        derive_eom(m, "lagrange")


def test_wrong_number_of_speeds_is_an_error():
    with pytest.raises(ModelError, match="3 coordinate rates but 2 speeds"):
        dynsym.parse("coordinates a, b, c\nframe N\nframe B = euler(N, xyz, a, b, c) "
                     "speeds w1, w2")
