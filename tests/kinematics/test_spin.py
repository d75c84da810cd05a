"""A spin about an axis fixed in the parent is a rotation by the integral of its rate: its
results hold no direction-cosine functions, and they agree with the rotate() form."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.model.orientation import AxisRotation, Spin
from dynsym.model.symbols import coordinate
from dynsym.cli import main
from dynsym.eom import derive_eom

from ..kinetics.helpers import same

SLOT = """
constants m = 1, k = 4, a = 0.5, Omega
coordinates y
frame N
frame B = {frame}
point O
point P = O + a*B.x + y*B.y
particle P, mass m
spring P, O: k
eom kane
initial y = 0.1, y' = 0
"""


def _model(frame):
    return dynsym.parse(SLOT.format(frame=frame))


def _direction_cosines(expr) -> set:
    return {f for f in sp.sympify(expr).atoms(sp.Function) if str(f.func).startswith("C_")}


@pytest.mark.parametrize("omega", ["Omega*N.z", "Omega*B.z", "-Omega*(-N.z)"])
def test_a_spin_about_a_fixed_axis_is_that_rotation(omega):
    spun, rotated = _model(f"spin(N, {omega})"), _model("rotate(N, z, Omega*t)")
    (step,) = spun.frame("B").steps
    assert isinstance(step, AxisRotation)
    ks, kr = spun.kinematics, rotated.kinematics
    for mine, theirs in zip(ks.express(ks.acc("P", "N"), "N"), kr.express(kr.acc("P", "N"), "N")):
        assert not _direction_cosines(mine)
        assert same(mine, theirs, low=-1.7, high=1.7)


def test_the_printed_equations_of_motion_hold_no_direction_cosines(tmp_path, capsys):
    """Before: eom_1 held C_B_13, C_B_23, C_B_33 and C_B_33'; simulate asked for them."""
    path = tmp_path / "slot.dyn"
    path.write_text(SLOT.format(frame="spin(N, Omega*N.z)") + "find vel(P, N) in N\n")
    assert main(["derive", str(path)]) == 0
    out = capsys.readouterr().out
    assert "C_B" not in out and "sin(Omega*t)" in out
    eom = derive_eom(dynsym.load(path), "kane")
    y, (m, k, Omega) = coordinate("y"), sp.symbols("m k Omega", real=True)
    assert same(eom.forcing[0], (m * Omega ** 2 - k) * y, low=-1.7, high=1.7)


def test_a_rate_that_is_a_coordinate_rate_turns_by_the_coordinate():
    model = dynsym.parse("coordinates q\nframe N\nframe B = spin(N, 2*q'*N.x)")
    (step,) = model.frame("B").steps
    assert step == AxisRotation((1, 0, 0), 2 * coordinate("q"))


def test_a_spin_whose_axis_turns_keeps_its_direction_cosines():
    model = dynsym.parse("functions w1, w2\nframe N\nframe E = spin(N, w1*E.x + w2*E.y)")
    assert isinstance(model.frame("E").steps[0], Spin)
    assert model.frame("E").steps[0].omega == (coordinate("w1"), coordinate("w2"), 0)
