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
    ("a", "l*theta'", "your answer has the dimension of a velocity (m/s); an acceleration "
                      "(m/s^2) is asked"),
    ("a", "l*theta'' + g*theta'", "the term g*theta' has the dimension of m/s^3, the others "
                                  "of an acceleration (m/s^2)"),
    ("M", "-m*g*l*cos(theta) - k*theta*l", "the term k*theta*l has the dimension of kg*m^3/s^2"),
    ("M", "-m*g*cos(theta) - k*theta", "the term -m*g*cos(theta) has the dimension of a "
                                       "force (N), the others of a moment or an energy (N*m)"),
    ("E", "m*l*theta'^2/2", "your answer has the dimension of a force (N); a moment or an "
                            "energy (N*m) is asked"),
    ("v", "[-l*sin(theta)*theta', l*cos(theta)*theta'', 0]",
     "the component l*cos(theta)*theta'' has the dimension of an acceleration"),
    ("v", "l*theta'*N.x + l*N.y", "the term l*N.y has the dimension of a length (m)"),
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
    assert "an acceleration (m/s^2) is asked" in verdicts["a"].feedback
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
        "your answer has the dimension of a velocity (ft/s); an acceleration (ft/s^2) is asked")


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
