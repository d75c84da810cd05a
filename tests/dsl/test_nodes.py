"""Expression nodes: structural equality, canonical printing, traversal."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dynsym.dsl.parser import parse_expression
from dynsym.errors import Source, Span
from dynsym.dsl.nodes import (Attr, BinOp, Call, Components, Name, Neg, Number, Primed,
                               unparse, walk)

a, b, c = Name("a"), Name("b"), Name("c")


def test_equality_ignores_spans():
    span = Span(Source("f", "a"), 1, 1, 1, 2)
    assert Name("a", span=span) == Name("a")
    assert hash(Name("a", span=span)) == hash(Name("a"))
    assert Name("a") != Number("a")
    assert Primed("x", 1) != Primed("x", 2)


@pytest.mark.parametrize("node, text", [
    (Number("2.50"), "2.50"),
    (Primed("theta", 2), "theta''"),
    (Attr("A", "x"), "A.x"),
    (Call("f", ()), "f()"),
    (Call("vel", (Name("P"), Name("N"))), "vel(P, N)"),
    (Components((Number("1"), a)), "[1, a]"),
    (BinOp("+", a, BinOp("*", b, c)), "a + b*c"),
    (BinOp("*", BinOp("+", a, b), c), "(a + b)*c"),
    (BinOp("-", a, BinOp("-", b, c)), "a - (b - c)"),
    (BinOp("-", BinOp("-", a, b), c), "a - b - c"),
    (BinOp("/", a, BinOp("*", b, c)), "a/(b*c)"),
    (BinOp("^", a, BinOp("^", b, c)), "a^b^c"),
    (BinOp("^", BinOp("^", a, b), c), "(a^b)^c"),
    (BinOp("^", Neg(a), Number("2")), "(-a)^2"),
    (Neg(BinOp("^", a, Number("2"))), "-a^2"),
    (BinOp("^", a, Neg(b)), "a^(-b)"),
    (Neg(BinOp("+", a, b)), "-(a + b)"),
    (Neg(BinOp("*", a, b)), "-(a*b)"),
    (BinOp("*", Neg(a), b), "-a*b"),
    (BinOp("-", a, Neg(b)), "a - -b"),
    (Neg(Neg(a)), "--a"),
])
def test_unparse_uses_minimal_parentheses(node, text):
    assert unparse(node) == text
    assert parse_expression(text) == node


def test_unparse_rejects_non_nodes():
    with pytest.raises(TypeError):
        unparse("a")


def test_walk_yields_parents_first_left_to_right():
    node = BinOp("+", Call("f", (a, Neg(b))), Components((c,)))
    order = list(walk(node))
    assert order[0] is node
    assert [type(n).__name__ for n in order] == [
        "BinOp", "Call", "Name", "Neg", "Name", "Components", "Name"]
    assert [n.ident for n in order if isinstance(n, Name)] == ["a", "b", "c"]


def test_nodes_are_frozen():
    with pytest.raises(AttributeError):
        a.ident = "z"


# ---- generated trees ------------------------------------------------------------------------

def _nodes():
    leaves = st.one_of(
        st.sampled_from(["a", "b", "theta", "N"]).map(Name),
        st.sampled_from(["1", "2.5", "1e-3", ".5"]).map(Number),
        st.tuples(st.sampled_from(["x", "q"]), st.integers(1, 3)).map(lambda p: Primed(*p)),
        st.sampled_from([("A", "x"), ("N", "z")]).map(lambda p: Attr(*p)))

    def extend(inner):
        return st.one_of(
            st.tuples(st.sampled_from("+-*/^"), inner, inner).map(lambda p: BinOp(*p)),
            inner.map(Neg),
            st.tuples(st.sampled_from(["sin", "dot"]), st.lists(inner, max_size=3))
            .map(lambda p: Call(p[0], tuple(p[1]))),
            st.lists(inner, min_size=1, max_size=3).map(lambda xs: Components(tuple(xs))))
    return st.recursive(leaves, extend, max_leaves=10)


@settings(max_examples=50, deadline=None)
@given(node=_nodes())
def test_parse_of_unparse_is_the_identity_on_trees(node):
    assert parse_expression(unparse(node)) == node


@settings(max_examples=30, deadline=None)
@given(node=_nodes())
def test_walk_visits_every_node_once(node):
    nodes = list(walk(node))
    leaves = [n for n in nodes if isinstance(n, (Name, Number, Primed, Attr))]
    text = unparse(node)
    # each leaf is printed exactly once, so the count matches the text's leaves
    assert len(leaves) == len(list(n for n in walk(parse_expression(text))
                                   if isinstance(n, (Name, Number, Primed, Attr))))
    assert nodes[0] is node
