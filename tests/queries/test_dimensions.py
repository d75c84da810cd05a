"""Derived results with their units: finds, equations of motion, states, parameters."""

from __future__ import annotations

import json

import pytest

import dynsym
from dynsym.eom import derive_eom
from dynsym.errors import ModelError
from dynsym.model.kinetics import Force
from dynsym.model.vector import Vector
from dynsym.output.formats import FORMATS
from dynsym.queries.dimensions import eom_units, parameter_units, state_units

MODEL = """constants m [kg], l [m], g = 9.81 [m/s^2], c [N*s/m]
coordinates x [m], theta
frame N
frame B = rotate(N, z, theta)
point O
point A = O + x*N.x
point P = A - l*B.y
particle A, mass m
particle P, mass m
damper O, A: c
gravity -g*N.y
eom kane
find v = vel(P, N) in N
find T = kinetic_energy()
find w = theta'
find r = x/l
"""


@pytest.fixture(scope="module")
def results():
    return dynsym.derive(dynsym.parse(MODEL))


def test_each_result_knows_its_unit(results):
    assert [f.unit for f in results.finds] == ["m/s", "N*m", "1/s", "1"]
    assert results.eom_units == ("N", "N*m")


def test_derive_prints_them(results):
    text = FORMATS["text"](results)
    assert "[1] v = vel(P, N) in N [m/s]" in text and "[2] T = kinetic_energy() [N*m]" in text
    assert "[eom] kane: M q'' = f, q = (x, theta), in N, N*m\n    eom_1 (x): " in text
    latex = FORMATS["latex"](results)
    assert r"\;[\mathrm{m/s}]" in latex and r"\;[\mathrm{N\,m}]" in latex
    data = json.loads(FORMATS["json"](results))
    assert [f["unit"] for f in data["finds"]] == ["m/s", "N*m", "1/s", "1"]
    assert data["eom"]["units"] == ["N", "N*m"]


def test_a_file_without_units_prints_as_before():
    plain = dynsym.derive(dynsym.parse("coordinates x\nframe N\npoint O\n"
                                       "point P = O + x*N.x\nfind vel(P, N) in N"))
    assert plain.finds[0].unit is None
    assert FORMATS["text"](plain).splitlines()[0] == "[1] vel(P, N) in N"
    assert "unit" not in plain.to_dict()["finds"][0]


def test_a_row_whose_terms_disagree_is_reported_at_the_eom_line():
    model = dynsym.parse(MODEL)
    bad = Force("A", Vector.unit("N", "x") * model.constant("m").symbol)   # a mass as a force
    with pytest.raises(ModelError) as caught:
        eom_units(model.add(bad), derive_eom(model.add(bad), "kane"))
    (diagnostic,) = caught.value.diagnostics
    assert diagnostic.span.line == 12
    assert diagnostic.message.startswith("eom_1 (x): the term m has the dimension of a mass")


def test_state_and_parameter_units_are_in_the_system():
    model = dynsym.parse("units US\n" + MODEL)
    assert state_units(model, ("x", "theta", "x'", "theta'")) == ("ft", "rad", "ft/s", "rad/s")
    assert parameter_units(model, ("m", "l", "g", "c")) == ("slug", "ft", "ft/s^2", "lbf*s/ft")
