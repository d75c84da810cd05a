"""A spin about an axis fixed in the parent is a rotation by the integral of its rate: its
results hold no direction-cosine functions, and they agree with the rotate() form."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.errors import ModelError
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


def test_a_prescribed_rate_about_a_fixed_axis_needs_no_direction_cosines():
    """``functions Omega``: the rate has no closed-form integral, the frame keeps unknown
    direction cosines, but its angular velocity is Omega B.z in its own basis too, so the
    slot's equation of motion (and its simulation) holds none."""
    text = SLOT.replace("constants m = 1, k = 4, a = 0.5, Omega",
                        "constants m = 1, k = 4, a = 0.5\nfunctions Omega")
    model = dynsym.parse(text.format(frame="spin(N, Omega*N.z)"))
    assert model.frame("B").steps == (Spin("B", (0, 0, coordinate("Omega"))),)
    eom = derive_eom(model, "kane")
    assert not _direction_cosines(sp.Matrix(eom.forcing)) | _direction_cosines(
        sp.Matrix(eom.mass_matrix))
    run = model.simulate(0.1, functions={"Omega": sp.Integer(2)}, backend="lambdify",
                         method="RK45", samples=5)
    assert run.success


def test_a_simulation_that_needs_unknown_direction_cosines_is_refused_at_the_frame():
    """Before: "cannot generate code: C_E_13, ... declare it as a constant"."""
    text = """constants m = 1, g = 9.81, a = 0.5
coordinates y
functions w1, w2
frame N
frame E = spin(N, w1*E.x + w2*E.y)
point O
point P = O + a*E.x + y*E.y
particle P, mass m
gravity -g*N.z
initial y = 0, y' = 0
"""
    model = dynsym.parse(text)
    with pytest.raises(ModelError) as info:
        model.simulate(0.1, functions={"w1": sp.Integer(1), "w2": sp.Integer(0)},
                       backend="lambdify", method="RK45", samples=5)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.span.line == 5
    assert diagnostic.message.startswith("the motion depends on the orientation of frame E")
    assert "rotate, euler" in diagnostic.hint
