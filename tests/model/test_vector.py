"""Vector algebra: parts per frame, immutable, structural zero pruning."""

from __future__ import annotations

import random

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from dynsym.model.vector import AXES, Vector

a, b, c = sp.symbols("a b c", real=True)
SETTINGS = settings(max_examples=40, deadline=None)


def test_unit_vectors_have_one_nonzero_component():
    for axis in AXES:
        v = Vector.unit("A", axis)
        assert v.parts == (("A", tuple(sp.Integer(1 if x == axis else 0) for x in AXES)),)
        assert v.frames == ("A",)


def test_from_components_sympifies_and_prunes():
    v = Vector.from_components("A", [1, "0", a])
    assert v.parts == (("A", (sp.Integer(1), sp.Integer(0), a)),)
    assert Vector.from_components("A", [0, 0, 0]).parts == ()
    with pytest.raises(ValueError):
        Vector.from_components("A", [1, 2])


def test_addition_merges_parts_of_the_same_frame_and_keeps_others():
    v = a * Vector.unit("A", "y") + Vector.unit("B", "z") + b * Vector.unit("A", "x")
    assert dict(v.parts) == {"A": (b, a, 0), "B": (0, 0, 1)}
    assert v.frames == ("A", "B")


def test_subtraction_to_zero_prunes_everything():
    v = a * Vector.unit("A", "y") + Vector.unit("B", "z")
    difference = v - v
    assert difference.is_zero
    assert difference.parts == ()
    assert difference == Vector()


def test_scaling_and_division():
    v = Vector.from_components("A", [a, 2, 0])
    assert (3 * v).parts == (("A", (3 * a, 6, 0)),)
    assert (v * 3) == (3 * v)
    assert (v / 2).parts == (("A", (a / 2, 1, 0)),)
    assert (v * 0).parts == ()
    assert (-v).parts == (("A", (-a, -2, 0)),)


def test_vector_times_vector_and_vector_plus_scalar_are_type_errors():
    v = Vector.unit("A", "x")
    with pytest.raises(TypeError):
        v * v
    with pytest.raises(TypeError):
        v + 1
    with pytest.raises(TypeError):
        v - 1


def test_vectors_are_immutable():
    v = Vector.unit("A", "x")
    with pytest.raises(AttributeError):
        v.parts = ()
    w = v + Vector.unit("A", "y")
    assert v.parts == (("A", (1, 0, 0)),)     # the operand is unchanged
    assert w.parts == (("A", (1, 1, 0)),)


def test_is_zero_is_structural():
    assert Vector().is_zero
    v = Vector((("A", (sp.Integer(0), sp.Integer(0), sp.Integer(0))),))
    assert v.is_zero
    # sin^2 + cos^2 - 1 is zero only after simplification: not structurally zero
    w = Vector.from_components("A", [sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1, 0, 0])
    assert not w.is_zero


def test_applyfunc_free_symbols_and_atoms():
    v = Vector.from_components("A", [a, sp.sin(b), 0]) + Vector.unit("B", "x") * c
    substituted = v.applyfunc(lambda e: e.subs(a, 0))
    assert dict(substituted.parts) == {"A": (0, sp.sin(b), 0), "B": (c, 0, 0)}
    assert v.free_symbols() == {a, b, c}
    assert v.atoms(sp.sin) == {sp.sin(b)}
    # a substitution that zeroes a whole part drops it
    assert v.applyfunc(lambda e: e.subs(c, 0)).frames == ("A",)


components = st.tuples(*(st.integers(-5, 5),) * 3)


@SETTINGS
@given(u=components, v=components, w=components, k=st.integers(-4, 4))
def test_vector_space_laws_in_one_frame(u, v, w, k):
    U, V, W = (Vector.from_components("A", x) for x in (u, v, w))
    assert U + V == V + U
    assert (U + V) + W == U + (V + W)
    assert dict((k * (U + V)).parts) == dict((k * U + k * V).parts)
    assert (U - U).is_zero
    assert dict((U + V).parts).get("A", (0, 0, 0)) == tuple(x + y for x, y in zip(u, v))


@SETTINGS
@given(u=components, v=components)
def test_parts_in_different_frames_are_kept_apart(u, v):
    U, V = Vector.from_components("A", u), Vector.from_components("B", v)
    total = U + V
    assert dict(total.parts).get("A", (0, 0, 0)) == u
    assert dict(total.parts).get("B", (0, 0, 0)) == v
    assert (total - V) == U


def test_a_sum_of_many_is_the_vectors_added_one_by_one():
    """``Vector.sum`` (one sympy sum per component) is the vectors added in turn, part
    for part, at random signed multiples of names in three frames, including parts that
    cancel (pruned) and come back."""
    rng = random.Random(6)
    names = sp.symbols("m1 m2 m10 g l")
    for _ in range(60):
        vectors = [Vector.unit(rng.choice("NAB"), rng.choice(AXES))
                   * rng.choice((-2, -1, 1, sp.Rational(1, 2))) * rng.choice(names)
                   for _ in range(rng.randint(0, 8))]
        one_by_one = Vector()
        for v in vectors:
            one_by_one = one_by_one + v
        found = Vector.sum(vectors)
        assert dict(found.parts) == dict(one_by_one.parts), vectors
        assert found == one_by_one
    x = Vector.unit("N", "x") * a
    assert Vector.sum([x, -x]).parts == () and Vector.sum([]) == Vector()
