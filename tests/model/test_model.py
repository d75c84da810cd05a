"""The frozen model: building by copying, lookups, the frame and point trees."""

from __future__ import annotations

import dataclasses

import pytest
import sympy as sp

from dynsym.model.model import (Constant, Coordinate, Find, Frame, GivenFunction, Instant,
                                Model, NamedVector, Point)
from dynsym.model.orientation import AxisRotation, Spin
from dynsym.model.symbols import coordinate, derivative, t
from dynsym.model.vector import Vector
from dynsym.dsl.nodes import Name

theta = coordinate("theta")


def _model() -> Model:
    m = Model().add(Constant("l", sp.Symbol("l", real=True), sp.Integer(2)))
    m = m.add(Coordinate("theta", theta)).add(GivenFunction("u", coordinate("u")))
    m = m.add(Frame("N", kind="newtonian")).add(Point("O"))
    m = m.add(Point("Q", "O", Vector.unit("N", "x")))
    m = m.add(Frame("A", "N", (AxisRotation((0, 0, 1), theta),), origin="Q"))
    m = m.add(Frame("B", "A", (AxisRotation((1, 0, 0), theta),)))
    m = m.add(Point("P", "Q", Vector.unit("A", "y")))
    m = m.add(NamedVector("v", Vector.unit("B", "z")))
    return m.add(Instant("I", ((theta, 0),)))


def test_add_returns_a_new_model_and_leaves_the_old_one_alone():
    m0 = Model().add(Frame("N"))
    m1 = m0.add(Point("O"))
    assert m0.points == () and [p.name for p in m1.points] == ["O"]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m1.points = ()


def test_the_lookup_tables_moved_by_add_stay_right_for_every_model():
    """``add`` hands its tables on to the new model; the old model, and a second model
    added to it, rebuild their own: each sees exactly its own names and values."""
    m0 = Model().add(Constant("a", sp.Symbol("a"), sp.Integer(1)))
    assert m0.kind_of("a") == "constant" and m0.given_values == {sp.Symbol("a"): 1}
    m1 = m0.add(Constant("b", sp.Symbol("b"), sp.Integer(2)))
    m2 = m0.add(Frame("N"))
    assert (m1.kind_of("b"), m1.kind_of("N"), m2.kind_of("b"), m2.kind_of("N")) == (
        "constant", None, None, "frame")
    assert m0.kind_of("b") is None and m0.given_values == {sp.Symbol("a"): 1}
    assert m1.given_values == {sp.Symbol("a"): 1, sp.Symbol("b"): 2}
    assert m2.given_values == {sp.Symbol("a"): 1}
    m3 = m1.add(Instant("I", ((theta, 0),))).add(Instant("I", ((theta, 1),)))
    assert m3.instant("I").values == ((theta, 1),)
    assert m3._index == dataclasses.replace(m3)._index    # as rebuilt from the elements


def test_add_refuses_a_name_used_by_another_element():
    m = Model().add(Frame("N"))
    with pytest.raises(ValueError, match="already declared as a frame"):
        m.add(Point("N"))


def test_adding_an_instant_again_replaces_it():
    m = Model().add(Instant("I", ((theta, 0),)))
    m = m.add(Instant("I", ((theta, 1),)))
    assert len(m.instants) == 1
    assert m.instant("I").values == ((theta, 1),)


def test_lookups_by_kind():
    m = _model()
    assert [m.kind_of(n) for n in ("l", "theta", "u", "N", "O", "v", "I", "nope")] == [
        "constant", "coordinate", "function", "frame", "point", "vector", "instant", None]
    assert m.frame("A").parent == "N"
    assert m.point("P").parent == "Q"
    assert m.constant("l").value == 2
    assert m.vector("v").value == Vector.unit("B", "z")
    assert m.time_function("theta") == theta
    assert m.time_function("u") == coordinate("u")
    with pytest.raises(KeyError):
        m.frame("O")                 # a point, not a frame
    with pytest.raises(KeyError):
        m.time_function("l")
    with pytest.raises(KeyError):
        m.point("nope")


def test_newtonian_frame_and_origin_are_the_first_declared():
    m = _model()
    assert m.newtonian.name == "N"
    assert m.origin.name == "O"
    with pytest.raises(LookupError):
        Model().newtonian
    with pytest.raises(LookupError):
        Model().origin


def test_origin_of_a_frame_is_inherited_from_its_parents():
    m = _model()
    assert m.origin_of("N") == "O"
    assert m.origin_of("A") == "Q"
    assert m.origin_of("B") == "Q"


def test_ancestor_chains():
    m = _model()
    assert m.ancestors("B") == ("B", "A", "N")
    assert m.ancestors("N") == ("N",)
    assert m.point_ancestors("P") == ("P", "Q", "O")
    assert m.point_ancestors("O") == ("O",)


def test_frame_axis_aliases():
    f = Frame("S", "N", aliases=(("r", "x"), ("phi", "y"), ("theta", "z")))
    assert [f.axis(n) for n in ("x", "y", "z", "r", "phi", "theta", "w")] == [
        "x", "y", "z", "x", "y", "z", None]


def test_given_values_and_derivative_rules():
    m = _model()
    assert m.given_values == {sp.Symbol("l", real=True): 2}
    assert m.derivative_rules == {}
    spun = m.add(Frame("E", "N", (Spin("E", (0, 0, sp.Symbol("w"))),)))
    assert len(spun.derivative_rules) == 9
    c11 = sp.Function("C_E_11", real=True)(t)
    assert sp.Derivative(c11, t) in spun.derivative_rules


def test_kinematics_engine_is_cached_per_model():
    m = _model()
    assert m.kinematics is m.kinematics
    assert m.add(Point("R", "O", Vector())).kinematics is not m.kinematics


def test_instant_merge_lets_the_other_win():
    first = Instant("I", ((theta, 0), (derivative(theta, 1), 1)))
    merged = first.merged(Instant(None, ((derivative(theta, 1), 5), (t, 2))))
    assert merged.name == "I"
    assert dict(merged.values) == {theta: 0, derivative(theta, 1): 5, t: 2}


def test_ask_appends_queries_in_order():
    m = _model()
    m = m.ask(Find(1, Name("l"))).ask(Find(2, Name("theta"), name="th"))
    assert [q.index for q in m.queries] == [1, 2]
    assert m.queries[1].name == "th"
    assert m.queries[0].values == Instant(None)


def test_equality_ignores_spans():
    from dynsym.errors import Source, Span
    span = Span(Source("f", "x"), 1, 1, 1, 2)
    assert Frame("N", span=span) == Frame("N")
    assert Point("O", span=span) == Point("O")
