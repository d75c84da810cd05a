"""The language-neutral content of a generated simulator."""

from __future__ import annotations

import pytest

import dynsym
from dynsym.codegen import Program
from dynsym.errors import ModelError

from .helpers import DOUBLE_PENDULUM


def test_values_come_from_the_model_and_the_overrides():
    model = dynsym.parse(DOUBLE_PENDULUM)
    program = Program.of(model, {"c": 0.2, "m2": 0.25}, {"q2'": 1.5}, t_end=3.0)
    assert program.system.parameter_names == ("m1", "m2", "l1", "l2", "g", "c")
    assert program.parameters == (1.0, 0.25, 1.0, 0.7, 9.81, 0.2)
    assert program.system.state_names == ("q1", "q2", "q1'", "q2'")
    assert program.initial == (1.0, 0.5, 0.0, 1.5)
    assert "Parameters p = [m1, m2, l1, l2, g, c]" in program.header[2]


def test_a_parameter_without_a_value_is_named():
    with pytest.raises(ModelError) as info:
        Program.of(dynsym.parse(DOUBLE_PENDULUM))
    assert "the parameters c have no values" in info.value.diagnostics[0].message


def test_an_initial_state_without_a_value_is_named():
    model = dynsym.parse(DOUBLE_PENDULUM.replace(", q2' = 0", ""))
    with pytest.raises(ModelError) as info:
        Program.of(model, {"c": 0.1})
    assert "q2'" in info.value.diagnostics[0].message


def test_the_header_documents_units():
    model = dynsym.parse("units US\nconstants m = 1 [slug], k = 3 [lbf/in], e = 0.5\n"
                         "coordinates x [in], theta\nframe N\nframe B = rotate(N, z, theta)\n"
                         "point O\npoint P = O + x*N.x\nparticle P, mass m\n"
                         "spring O, P: e*k\ninitial x = 1, theta = 0, x' = 0, theta' = 0")
    header = Program.of(model).header
    assert header[1].startswith("State y = [x [ft], theta [rad], x' [ft/s], theta' [rad/s]]")
    assert header[2] == "Parameters p = [m [slug], k [lbf/ft], e [1]] = [1.0, 36.0, 0.5]."


def test_a_header_without_units_is_as_before():
    header = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 1}).header
    assert header[1].startswith("State y = [q1, q2, q1', q2']")
