"""Answers judged by dimension before any comparison, in problems with units."""

from __future__ import annotations

import pytest

import dynsym
from dynsym.check.answers import parse_answers
from dynsym.check.checker import check
from dynsym.check.dimensions import dimension_feedback
from dynsym.check.reading import read
from dynsym.check.reference import reference

MODEL = """constants m [kg], l [m], g [m/s^2], k [N*m]
coordinates theta
frame N
frame B = rotate(N, z, theta)
point O
point P = O + l*B.x
particle P, mass m
gravity -g*N.y
torsion_spring B, N: k, theta
eom lagrange
find a = dot(acc(P, N), B.y)
find v = vel(P, N) in N
find M = dot(moment(O), N.z)
find E = kinetic_energy()
"""


@pytest.fixture(scope="module")
def ref():
    return reference(dynsym.parse(MODEL))


@pytest.mark.parametrize("name, answer, message", [
    ("a", "l*theta'", "your answer has the dimension of a velocity; an acceleration is asked "
                      "(the problem gives it in [m/s^2]; an answer in any unit of that "
                      "dimension is converted)"),
    ("a", "l*theta'' + g*theta'", "the term g*theta' has the dimension of m/s^3, the others "
                                  "of an acceleration"),
    ("M", "-m*g*l*cos(theta) - k*theta*l", "the term k*theta*l has the dimension of kg*m^3/s^2"),
    ("M", "-m*g*cos(theta) - k*theta", "the term -m*g*cos(theta) has the dimension of a "
                                       "force, the others of a moment or an energy"),
    ("E", "m*l*theta'^2/2", "your answer has the dimension of a force; a moment or an "
                            "energy is asked (the problem gives it in [N*m]"),
    ("v", "[-l*sin(theta)*theta', l*cos(theta)*theta'', 0]",
     "the component l*cos(theta)*theta'' has the dimension of an acceleration"),
    ("v", "l*theta'*N.x + l*N.y", "the term l*N.y has the dimension of a length, the others "
                                  "of a velocity"),
    ("eom_1", "m*l^2*theta'' + m*g*l*cos(theta) = -k*l", "the two sides have different "
                                                        "dimensions"),
    ("eom_1", "m*l^2*theta'' + m*g*cos(theta) + k*theta = 0", "the term m*g*cos(theta) has "
                                                              "the dimension of a force"),
])
def test_a_wrong_dimension_is_the_feedback(ref, name, answer, message):
    feedback = dimension_feedback(read(answer), ref[name], ref.model)
    assert feedback is not None and message in feedback


@pytest.mark.parametrize("name, answer", [
    ("a", "l*theta''"), ("M", "-m*g*l*cos(theta) - k*theta"), ("E", "m*l^2*theta'^2/2"),
    ("v", "[-l*sin(theta)*theta', l*cos(theta)*theta', 0]"),
    ("eom_1", "l*theta'' + g*cos(theta) + k*theta/(m*l) = 0"),   # scaled: still consistent
    ("a", "2 [m]*theta''"),                                       # a number with a unit
])
def test_an_answer_of_the_right_dimension_passes_on(ref, name, answer):
    assert dimension_feedback(read(answer), ref[name], ref.model) is None


def test_the_checker_says_it_before_comparing(ref):
    sheet = parse_answers('[answers]\na = "l*theta\'"\nE = "m*l^2*theta\'^2/2"\n'
                          'M = "m*g*l*cos(theta) - k*theta"')
    verdicts = {v.name: v for v in check(ref, sheet).results}
    assert verdicts["a"].method == "dimension" and not verdicts["a"].correct
    assert "an acceleration is asked (the problem gives it in [m/s^2]" in verdicts["a"].feedback
    assert verdicts["E"].correct
    assert verdicts["M"].method != "dimension" and "sign" in verdicts["M"].feedback


def test_a_problem_without_units_is_judged_as_before():
    plain = reference(dynsym.parse(MODEL.replace(" [kg]", "").replace(" [m]", "")
                                   .replace(" [m/s^2]", "").replace(" [N*m]", "")))
    assert not plain.model.uses_units
    assert dimension_feedback(read("l*theta'"), plain["a"], plain.model) is None


def test_us_units_are_named_in_the_feedback():
    us = reference(dynsym.parse("units US\n" + MODEL.replace("[kg]", "[slug]")
                                .replace("[m]", "[ft]").replace("[m/s^2]", "[ft/s^2]")
                                .replace("[N*m]", "[lbf*ft]")))
    assert dimension_feedback(read("l*theta'"), us["a"], us.model) == (
        "your answer has the dimension of a velocity; an acceleration is asked (the problem "
        "gives it in [ft/s^2]; an answer in any unit of that dimension is converted)")


#: A US file with a coordinate in inches: ``find x`` and ``find xs = x at S`` are shown in
#: inches, every other length in feet.
INCHES = """\
units US
constants l [ft]
coordinates x [in], theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + x*N.x + l*A.x
instant S: x = 6 [in], theta = 0
find r = dot(P - O, N.x)
find x
find xs = x at S
"""


@pytest.fixture(scope="module")
def inches():
    return reference(dynsym.parse(INCHES))


@pytest.mark.parametrize("name, answer, unit", [
    ("r", "3 [in/s]", "[ft]"), ("r", "x'", "[ft]"), ("2", "x*theta'", "[in]"),
    ("2", "2 [in/s]", "[in]")])
def test_a_wrong_dimension_names_the_problems_unit_not_the_answers(inches, name, answer, unit):
    """An answer in inches was told 'a velocity (ft/s); a length (ft) is asked', as if its
    unit were feet, and of the result shown in inches that a length in feet is asked."""
    feedback = dimension_feedback(read(answer), inches[name], inches.model)
    assert feedback == (f"your answer has the dimension of a velocity; a length is asked (the "
                        f"problem gives it in {unit}; an answer in any unit of that dimension "
                        "is converted)")


def test_a_wrong_term_is_named_by_its_dimension_alone(inches):
    assert dimension_feedback(read("x + 2 [in/s]"), inches["r"], inches.model) == (
        "the term 2 [in/s] has the dimension of a velocity, the others of a length")


@pytest.mark.parametrize("answer, correct", [
    ("6", True), ("6 [in]", True), ("0.5 [ft]", True), ("1/2 [ft]", True), ("0.5", False),
    ("72", False)])
def test_a_number_alone_is_in_the_unit_the_result_is_shown_in(inches, answer, correct):
    """``xs`` prints as ``6 [in]``: the answer ``6`` was wrong ("12 times the expected
    result") and ``0.5`` right, read in feet."""
    sheet = parse_answers(f'[answers]\nxs = "{answer}"')
    (verdict,) = [v for v in check(inches, sheet, isolate=False).results if v.name == "xs"]
    assert verdict.correct == correct, verdict.feedback


def test_lengths_in_any_unit_are_converted(inches):
    sheet = parse_answers('[answers]\nr = "x + l*cos(theta)"\n2 = "x"\n')
    verdicts = {v.name: v for v in check(inches, sheet, isolate=False).results}
    assert verdicts["r"].correct and verdicts["2"].correct


def test_no_judgment_where_the_results_numbers_absorbed_units():
    """At theta' = 60 the velocity prints as 60*l, a length: its numbers carry units, so
    an answer's may too."""
    valued = reference(dynsym.parse(MODEL + "instant I: theta = 0, theta' = 60\n"
                                    "find vI = dot(vel(P, N), N.y) at I\n"))
    assert dimension_feedback(read("60*l"), valued["vI"], valued.model) is None
    assert dimension_feedback(read("l*m"), valued["vI"], valued.model) is None
    assert dimension_feedback(read("l*m"), valued["a"], valued.model) is not None


def test_a_correct_answer_is_never_refused_for_its_form(ref):
    """An answer equal to the result is correct even where its form fails the check."""
    sheet = parse_answers('[answers]\nE = "m*l^2*theta\'^2/2 + 0*sin(l)"')
    (verdict,) = [v for v in check(ref, sheet).results if v.name == "E"]
    assert verdict.correct
