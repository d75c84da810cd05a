"""Derived results with their units: finds, equations of motion, states, parameters."""

from __future__ import annotations

import json

import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.errors import ModelError
from dynsym.model.kinetics import Force
from dynsym.model.vector import Vector
from dynsym.output.formats import FORMATS
from dynsym.output.printing import text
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


SOLVES = """units US
constants m [slug], l = 3 [ft], e = 1/2
coordinates x [in], y [ft], theta
frame N
frame B = rotate(N, z, theta)
point O
point P = O + x*N.x
point Q = O + y*N.x
point R = O + l*B.x
particle P, mass m
particle Q, mass m
particle R, mass m
instant S: theta = 0, y = 0, x' = 24, y' = 0
solve x at S: x + l = 4 [ft]
solve theta' at S: theta' = 30 [rpm]
impact hit at S: P, Q, restitution e, along N.x
"""


def test_every_solve_and_impact_value_has_its_unit_in_each_format():
    """A solve's values and an impact's state print their units as finds do: read back
    from the text, the JSON and the LaTeX (in US units: x was declared in inches)."""
    model = dynsym.parse(SOLVES)
    results, e = dynsym.derive(model), model.constant("e").symbol
    solved, turned, hit = results.solutions
    assert solved.values[0][1] == 1                          # x + 3 ft = 4 ft, in the system
    assert solved.unit_values == ((solved.values[0][0], 12, "in"),)   # shown as declared
    assert turned.units == ("1/s",) and turned.values[0][1] == sp.pi
    units = dict((text(k), u) for k, _, u in hit.unit_values)
    assert units["x'"] == units["y'"] == "ft/s" and (units["x"], units["y"]) == ("in", "ft")
    assert dict((text(k), v) for k, v in hit.values)["y'"] == 1 + e    # x' = 24 in/s = 2 ft/s
    lines = FORMATS["text"](results).splitlines()
    assert lines[:2] == ["[solve] at S", "    x = 12 [in]"]
    assert "    theta' = pi [1/s]   (≈ 3.14159)" in lines      # the unit after the value
    data = json.loads(FORMATS["json"](results))
    read = [(v["unknown"], v["unit"]) for s in data["solutions"] for v in s["values"]]
    assert read[:2] == [("x", "in"), ("theta'", "1/s")] and ("y'", "ft/s") in read
    assert data["solutions"][0]["values"][0]["value"] == "12"
    latex = FORMATS["latex"](results)
    assert r"\text{solved at S}: x = 12\;[\mathrm{in}]" in latex
    assert r"\dot{y} = e + 1\;[\mathrm{ft/s}]" in latex


def test_a_solve_without_units_prints_as_before():
    results = dynsym.derive(dynsym.parse("coordinates x\nframe N\ninstant S: x' = 1\n"
                                         "solve x at S: 2*x = 1"))
    assert results.solutions[0].units == ()
    assert FORMATS["text"](results) == "[solve] at S\n    x = 1/2   (≈ 0.5)"
    assert "unit" not in results.to_dict()["solutions"][0]["values"][0]
    assert r"\;[" not in FORMATS["latex"](results)


def test_a_bare_name_is_shown_in_its_declared_unit_a_compound_result_in_the_system():
    """x [in] in a US file: a find or solve of x alone prints inches, its value converted
    (the model's own number stays in feet, what answers are checked against); x' and
    2*x, whose unit the file does not declare, stay in the system's (ft/s, ft)."""
    model = dynsym.parse("units US\nconstants h [in] = 3, g [ft/s^2]\ncoordinates x [in], "
                         "theta [deg]\nframe N\ninstant S: x = 6 [in], theta = 30 [deg], "
                         "x' = 12\nfind x at S\nfind 2*x at S\nfind x' at S\nfind h\n"
                         "find theta at S\nfind g")
    results = dynsym.derive(model)
    assert [f.value for f in results.finds[:4]] == [sp.Rational(1, 2), 1, 1, sp.Rational(1, 4)]
    shown = [(f.shown().value, f.shown().unit) for f in results.finds]
    assert shown == [(6, "in"), (1, "ft"), (1, "ft/s"), (3, "in"), (30, "deg"),
                     (results.finds[5].value, "ft/s^2")]
    lines = FORMATS["text"](results).splitlines()
    assert lines[:2] == ["[1] x at S [in]", "    = 6"] and "[2] 2*x at S [ft]" in lines
    assert "[5] theta at S [deg]" in lines and "[4] h [in]" in lines
    data = json.loads(FORMATS["json"](results))
    assert [(f["value"], f["unit"]) for f in data["finds"][:5]] == [
        ("6", "in"), ("1", "ft"), ("1", "ft/s"), ("3", "in"), ("30", "deg")]
    latex = FORMATS["latex"](results)
    assert r"x = 6\;[\mathrm{in}]" in latex and r"h = 3\;[\mathrm{in}]" in latex
    assert str(results.finds[0]) == "x = 6"


def test_a_bare_name_without_a_number_is_shown_as_itself_in_its_declared_unit():
    """``find x`` of ``x [in]`` with no instant printed ``12*x [in]`` (the feet the model
    holds, times 12): read with x in inches, twelve times too much."""
    model = dynsym.parse("units US\nconstants h [in]\ncoordinates x [in]\nframe N\n"
                         "find x\nfind h\nfind 2*x")
    results = dynsym.derive(model)
    x = model.coordinates[0].function
    assert [(f.shown().value, f.shown().unit) for f in results.finds] == [
        (x, "in"), (sp.Symbol("h", real=True), "in"), (2 * x, "ft")]
    lines = FORMATS["text"](results).splitlines()
    assert lines[:2] == ["[1] x [in]", "    = x"]
