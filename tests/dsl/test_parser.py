"""The DSL parser: statements, logical lines, limits, spans, and the expression grammar."""

from __future__ import annotations

import itertools
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dynsym.dsl import syntax as sx
from dynsym.dsl.parser import parse, parse_expression, parse_recovering
from dynsym.errors import DslSyntaxError, DynsymError, LimitError
from dynsym.dsl import nodes as ex
from dynsym.dsl.nodes import unparse
from dynsym.limits import Limits

N, P = ex.Name("N"), ex.Name("P")


def only(text):
    (statement,) = parse(text)
    return statement


# ---- statements -------------------------------------------------------------------------

def test_constants_with_signs_and_values():
    st_ = only("constants a > 0, b >= 0, c = 3, d, e>0 = 2*a")
    assert isinstance(st_, sx.ConstantsDecl)
    assert [(i.name.text, i.sign) for i in st_.items] == [
        ("a", "positive"), ("b", "nonnegative"), ("c", None), ("d", None), ("e", "positive")]
    assert st_.items[2].value == ex.Number("3")
    assert st_.items[4].value == ex.BinOp("*", ex.Number("2"), ex.Name("a"))
    assert st_.items[0].value is None


def test_coordinates_and_functions():
    assert [i.text for i in only("coordinates theta, phi,x").names] == ["theta", "phi", "x"]
    assert isinstance(only("functions w"), sx.FunctionsDecl)


def test_frame_declarations():
    assert only("frame N") == sx.FrameDecl(sx.Ident("N"), None, None)
    f = only("frame A = rotate(N, z, theta) origin Q")
    assert f.definition == ex.Call("rotate", (N, ex.Name("z"), ex.Name("theta")))
    assert f.origin.text == "Q"


def test_point_and_vector_declarations():
    assert only("point O") == sx.PointDecl(sx.Ident("O"), None)
    p = only("point P = O + a*N.x")
    assert p.definition == ex.BinOp("+", ex.Name("O"),
                                    ex.BinOp("*", ex.Name("a"), ex.Attr("N", "x")))
    v = only("vector e = A.x")
    assert v == sx.VectorDecl(sx.Ident("e"), ex.Attr("A", "x"))


def test_instant_declarations():
    i = only("instant I: t = 1, theta' = 2, theta = pi/6")
    assert [a.target for a in i.assignments] == [
        ex.Name("t"), ex.Primed("theta", 1), ex.Name("theta")]
    assert only("instant J").assignments == ()


def test_solve_statement():
    s = only("solve x, y' at I: x = 1, vel(P, N) = 2*N.x where x > 0, y' <= 3")
    assert s.unknowns == (ex.Name("x"), ex.Primed("y", 1))
    assert s.instant.text == "I"
    assert [e.op for e in s.equations] == ["=", "="]
    assert [c.op for c in s.conditions] == [">", "<="]
    assert only("solve x at I: x = 1").conditions == ()


def test_find_with_name_and_clauses():
    f = only("find w = angvel(A, N) in N")
    assert f.name.text == "w" and f.frame.text == "N"
    assert f.expr == ex.Call("angvel", (ex.Name("A"), N))
    f = only("find vel(P, N) via B from Q at I, x = 1, x' = 2")
    assert f.name is None and f.frame is None
    assert (f.via.text, f.via_origin.text) == ("B", "Q")
    assert isinstance(f.at[0], sx.InstantRef) and f.at[0].name.text == "I"
    assert [a.target for a in f.at[1:]] == [ex.Name("x"), ex.Primed("x", 1)]


CLAUSES = ["in A", "via B from Q", "at I, x = 1"]


@pytest.mark.parametrize("order", list(itertools.permutations(CLAUSES)))
def test_find_clauses_may_come_in_any_order(order):
    f = only("find vel(P, N) " + " ".join(order))
    reference = only("find vel(P, N) in A via B from Q at I, x = 1")
    assert f == reference
    assert f.frame.text == "A" and f.via.text == "B" and f.via_origin.text == "Q"
    assert len(f.at) == 2


def test_a_repeated_find_clause_is_a_syntax_error():
    with pytest.raises(DslSyntaxError, match="one 'in' clause"):
        parse("find angvel(A, N) in N in A")


def test_statements_keep_file_order():
    kinds = [type(s).__name__ for s in parse(
        "constants a\ncoordinates q\nfunctions u\nframe N\npoint O\nvector v = N.x\n"
        "instant I\nfind q\nsolve q at I: q = 1")]
    assert kinds == ["ConstantsDecl", "CoordinatesDecl", "FunctionsDecl", "FrameDecl",
                     "PointDecl", "VectorDecl", "InstantDecl", "FindStmt", "SolveStmt"]


# ---- logical lines, comments, spans ---------------------------------------------------------

def test_comments_and_blank_lines_are_ignored():
    text = "# heading\n\nframe N   # the ground\n   # indented comment\n\n" \
           "frame A = rotate(N, z, t)  # a ( in a comment does not open a bracket\nfind 1\n"
    assert [type(s).__name__ for s in parse(text)] == ["FrameDecl", "FrameDecl", "FindStmt"]


def test_an_open_bracket_continues_the_statement():
    statements = parse("find vel(P,\n    N) in A\nframe N")
    assert len(statements) == 2
    assert statements[0].expr == ex.Call("vel", (P, N))
    assert statements[0].frame.text == "A"


def test_a_trailing_backslash_continues_the_statement():
    statements = parse("find vel(P, N) \\\n   in A\nframe N")
    assert len(statements) == 2
    assert statements[0].frame.text == "A"


def test_a_backslash_continuation_with_crlf_line_endings():
    statements = parse("frame N\r\nfind 1 + \\\r\n 2\r\n")
    assert statements[1].expr == ex.BinOp("+", ex.Number("1"), ex.Number("2"))


def test_a_trailing_backslash_before_a_comment_continues_the_statement():
    statements = parse("find vel(P, N) \\  # continued\n   in A")
    assert statements[0].frame.text == "A"


def test_spans_point_into_the_file_across_continuation_lines():
    find = parse("frame N\n\nfind vel(P,\n   N) in A")[1]
    assert (find.span.line, find.span.column) == (3, 1)
    n_node = find.expr.args[1]
    assert (n_node.span.line, n_node.span.column) == (4, 4)
    assert (find.frame.span.line, find.frame.span.column) == (4, 10)


def test_a_syntax_error_on_a_continuation_line_is_located_on_that_line():
    with pytest.raises(DslSyntaxError) as info:
        parse("frame N\nfind vel(P,\n  N $) in A", name="f.dyn")
    (d,) = info.value.diagnostics
    assert (d.span.line, d.span.column) == (3, 5)
    assert "f.dyn:3:5" in str(info.value)


def test_every_bad_statement_is_reported_at_once():
    parsed = parse_recovering("frme N\nframe A\nfind 1 +\nfind 2")
    assert len(parsed.statements) == 2
    assert [d.span.line for d in parsed.errors] == [1, 3]
    with pytest.raises(DslSyntaxError) as info:
        parse("frme N\nframe A\nfind 1 +\nfind 2")
    assert len(info.value.diagnostics) == 2
    assert "did you mean 'frame'?" in str(info.value)


def test_an_unclosed_bracket_does_not_swallow_the_next_statement():
    parsed = parse_recovering("frame N\nfind vel(P,\nframe A = rotate(N, z, t)")
    assert [type(s).__name__ for s in parsed.statements] == ["FrameDecl", "FrameDecl"]
    assert [d.span.line for d in parsed.errors] == [2]


def test_syntax_errors_are_value_errors():
    with pytest.raises(ValueError):
        parse("find )")


# ---- the expression grammar ----------------------------------------------------------------

@pytest.mark.parametrize("text, node", [
    ("a + b*c", ex.BinOp("+", ex.Name("a"), ex.BinOp("*", ex.Name("b"), ex.Name("c")))),
    ("a - b - c", ex.BinOp("-", ex.BinOp("-", ex.Name("a"), ex.Name("b")), ex.Name("c"))),
    ("a/b/c", ex.BinOp("/", ex.BinOp("/", ex.Name("a"), ex.Name("b")), ex.Name("c"))),
    ("a^b^c", ex.BinOp("^", ex.Name("a"), ex.BinOp("^", ex.Name("b"), ex.Name("c")))),
    ("a**2", ex.BinOp("^", ex.Name("a"), ex.Number("2"))),
    ("-a^2", ex.Neg(ex.BinOp("^", ex.Name("a"), ex.Number("2")))),
    ("a^-2", ex.BinOp("^", ex.Name("a"), ex.Neg(ex.Number("2")))),
    ("+a", ex.Name("a")),
    ("-a*b", ex.BinOp("*", ex.Neg(ex.Name("a")), ex.Name("b"))),
    ("(a + b)*c", ex.BinOp("*", ex.BinOp("+", ex.Name("a"), ex.Name("b")), ex.Name("c"))),
    ("theta''' + x'", ex.BinOp("+", ex.Primed("theta", 3), ex.Primed("x", 1))),
    ("A.x", ex.Attr("A", "x")),
    ("S.phi", ex.Attr("S", "phi")),
    ("f()", ex.Call("f", ())),
    ("cross(A.x, v)", ex.Call("cross", (ex.Attr("A", "x"), ex.Name("v")))),
    ("[1, 2, a]", ex.Components((ex.Number("1"), ex.Number("2"), ex.Name("a")))),
    ("1. + .5", ex.BinOp("+", ex.Number("1."), ex.Number(".5"))),
    ("1e-3*2E+4", ex.BinOp("*", ex.Number("1e-3"), ex.Number("2E+4"))),
])
def test_parse_expression(text, node):
    assert parse_expression(text) == node


def test_parse_expression_rejects_trailing_text_and_statements():
    with pytest.raises(DslSyntaxError):
        parse_expression("a b")
    with pytest.raises(DslSyntaxError) as info:
        parse_expression("2x")
    assert (info.value.diagnostics[0].span.column) == 2
    with pytest.raises(DslSyntaxError):
        parse_expression("frame N")
    with pytest.raises(DslSyntaxError):
        parse_expression("")


@pytest.mark.parametrize("text", ["theta < 1", "x == 1"])
def test_a_comparison_outside_a_condition_says_where_comparisons_belong(text):
    """(the message ended "expected one of " with nothing after it)"""
    with pytest.raises(DslSyntaxError) as info:
        parse_expression(text, "--stop-when")
    (problem,) = info.value.diagnostics
    assert problem.expected is None and "one of" not in str(info.value)
    assert problem.hint.startswith("a comparison belongs in a condition: cases(")


def test_node_spans_of_an_expression():
    node = parse_expression("a + sin(b)")
    assert (node.span.column, node.span.end_column) == (1, 11)
    assert (node.right.span.column, node.right.span.end_column) == (5, 11)


# ---- limits -----------------------------------------------------------------------------------

def test_power_towers_are_parsed_but_never_computed():
    # the parser only builds the tree; the exponent bound is applied when evaluating
    node = parse_expression("9^9^9^9")
    assert node == ex.BinOp("^", ex.Number("9"), ex.BinOp(
        "^", ex.Number("9"), ex.BinOp("^", ex.Number("9"), ex.Number("9"))))


def test_power_tower_is_refused_fast_with_a_limit_error():
    import dynsym
    from dynsym.expr.evaluate import Evaluator
    model = dynsym.parse("frame N")
    start = time.process_time()
    with pytest.raises(LimitError, match="exponent 387420489 is larger than the limit of 1000"):
        Evaluator(model).scalar(parse_expression("9^9^9^9"))
    with pytest.raises(DynsymError, match="larger than the limit"):
        dynsym.derive(dynsym.parse("frame N\nfind 9^9^9^9"))
    with pytest.raises(DynsymError, match="larger than the limit"):
        dynsym.parse("constants c = 9^9^9^9\nframe N")
    assert time.process_time() - start < 2


def test_power_tower_in_a_file_raises_limit_error():
    import dynsym
    with pytest.raises(LimitError):
        dynsym.parse("constants c = 9^9^9^9\nframe N")


def test_max_exponent_is_configurable():
    import dynsym
    from dynsym.expr.evaluate import Evaluator
    model = dynsym.parse("frame N")
    strict = Evaluator(model, limits=Limits(max_exponent=10))
    assert strict.scalar(parse_expression("2^10")) == 1024
    with pytest.raises(LimitError):
        strict.scalar(parse_expression("2^11"))
    with pytest.raises(LimitError, match="digits"):
        Evaluator(model).scalar(parse_expression("(10^100)^1000"))


def test_huge_integer_literal_is_a_limit_error():
    with pytest.raises(LimitError, match="101 digits"):
        parse_expression("1" * 101)


def test_huge_integer_literal_in_a_file_is_reported():
    with pytest.raises(DynsymError, match="digits"):
        parse("frame N\nfind " + "1" * 101)


def test_integer_literal_at_the_digit_limit_is_accepted():
    assert parse_expression("1" * 100) == ex.Number("1" * 100)
    assert parse_expression("0" * 150 + "7") == ex.Number("0" * 150 + "7")   # leading zeros


def test_exponent_notation_cannot_bypass_the_digit_limit():
    import dynsym
    from dynsym.expr.evaluate import Evaluator
    model = dynsym.parse("frame N")
    with pytest.raises(LimitError):
        Evaluator(model).scalar(parse_expression("1e5000"))


def test_statement_too_long():
    long = "find " + "x+" * 10_000 + "x"
    with pytest.raises(DynsymError, match="characters long, more than the limit of 20000"):
        parse(long)
    with pytest.raises(LimitError):
        parse_expression("x+" * 10_000 + "x")
    with pytest.raises(DynsymError, match="limit of 50"):
        parse("find " + "x+" * 30, limits=Limits(max_statement_chars=50))


def test_statement_too_long_is_a_limit_error():
    with pytest.raises(LimitError):
        parse("find " + "x+" * 10_000 + "x")


def test_whole_source_too_long():
    with pytest.raises(LimitError, match="input is"):
        parse("frame N\n" * 10, limits=Limits(max_source_chars=20))
    with pytest.raises(LimitError):
        parse_expression("x" * 30, limits=Limits(max_source_chars=20))


def test_bracket_depth_limit():
    assert parse_expression("(" * 100 + "x" + ")" * 100) == ex.Name("x")
    with pytest.raises(LimitError, match="brackets nested deeper than 100"):
        parse_expression("(" * 101 + "x" + ")" * 101)
    with pytest.raises(LimitError, match="deeper than 3"):
        parse_expression("f(g(h(k(x))))", limits=Limits(max_depth=3))
    with pytest.raises(DynsymError, match="brackets nested deeper"):
        parse("find " + "[" * 101 + "x" + "]" * 101)


def test_deep_unary_and_power_chains_are_refused_without_recursion_errors():
    start = time.process_time()
    for text in ("-" * 5000 + "x", "^".join(["x"] * 5000)):
        with pytest.raises(LimitError, match="nested deeper"):
            parse_expression(text)
    assert time.process_time() - start < 5


def test_max_depth_bounds_unary_signs():
    with pytest.raises(LimitError):
        parse_expression("-" * 14 + "x", limits=Limits(max_depth=5))


def test_a_long_flat_sum_is_not_deep_nesting():
    node = parse_expression("x" + " + x" * 400)
    assert isinstance(node, ex.BinOp)


# ---- round trip --------------------------------------------------------------------------------

NAMES = st.sampled_from(["a", "b", "theta", "x_1", "omega", "N", "t", "pi"])


def _atoms():
    return st.one_of(
        NAMES,
        st.sampled_from(["0", "2", "10", "0.5", "3.", ".25", "1e-3", "2E+4"]),
        st.tuples(NAMES, st.integers(1, 3)).map(lambda p: p[0] + "'" * p[1]),
        st.tuples(st.sampled_from(["A", "N"]), st.sampled_from(["x", "y", "z", "r"]))
        .map(".".join))


def _expression_strings():
    def extend(inner):
        space = st.sampled_from(["", " ", "  "])
        return st.one_of(
            st.tuples(inner, st.sampled_from(["+", "-", "*", "/", "^", "**"]), inner, space)
            .map(lambda p: f"{p[0]}{p[3]}{p[1]}{p[3]}{p[2]}"),
            inner.map(lambda e: f"-{e}"),
            inner.map(lambda e: f"+{e}"),
            inner.map(lambda e: f"({e})"),
            st.tuples(st.sampled_from(["sin", "vel", "f"]), st.lists(inner, max_size=3))
            .map(lambda p: f"{p[0]}({', '.join(p[1])})"),
            st.lists(inner, min_size=1, max_size=3).map(lambda xs: f"[{', '.join(xs)}]"),
            st.tuples(inner, inner, st.sampled_from(["<", "<=", ">", ">=", "==", "!="]),
                      inner, st.sampled_from(["", " and x > 0", " or (x < 1 and y != 2)"]))
            .map(lambda p: f"cases({p[0]} if {p[1]} {p[2]} {p[3]}{p[4]}, {p[0]} otherwise)"))
    return st.recursive(_atoms(), extend, max_leaves=12)


@settings(max_examples=50, deadline=None)
@given(text=_expression_strings())
def test_unparse_round_trip(text):
    node = parse_expression(text)
    canonical = unparse(node)
    assert parse_expression(canonical) == node
    assert unparse(parse_expression(canonical)) == canonical


# ---- piecewise values -------------------------------------------------------------------

def test_cases_reads_like_the_math():
    node = parse_expression("cases(a if x < 0, b if x == 0 and y != 1, c otherwise)")
    assert isinstance(node, ex.Cases)
    first, second, last = node.branches
    assert first == ex.Case(ex.Name("a"), ex.Condition("<", ex.Name("x"), ex.Number("0")))
    assert second.condition.op == "and" and second.condition.right.op == "!="
    assert last == ex.Case(ex.Name("c")) and last.condition is None


def test_and_binds_tighter_than_or_and_brackets_group_conditions():
    loose = parse_expression("cases(1 if a < 1 or b < 1 and c < 1)").branches[0].condition
    assert loose.op == "or" and loose.right.op == "and"
    grouped = parse_expression("cases(1 if (a < 1 or b < 1) and c < 1)").branches[0].condition
    assert grouped.op == "and" and grouped.left.op == "or"
    assert unparse(parse_expression("cases(1 if (a < 1 or b < 1) and c < 1)")) == \
        "cases(1 if (a < 1 or b < 1) and c < 1)"


def test_a_single_equals_sign_in_a_condition_is_a_located_error():
    with pytest.raises(DslSyntaxError) as info:
        parse_expression("cases(1 if x = 0, 2 otherwise)")
    assert info.value.diagnostics[0].span.column == 14
    assert "'=='" in info.value.diagnostics[0].message


def test_otherwise_comes_last():
    with pytest.raises(DslSyntaxError):
        parse_expression("cases(1 otherwise, 2 if x < 0)")


def test_the_words_of_cases_are_still_names_elsewhere():
    assert parse_expression("otherwise + iff") == ex.BinOp("+", ex.Name("otherwise"),
                                                          ex.Name("iff"))


# ---- units ------------------------------------------------------------------------------

@pytest.mark.parametrize("text, unit", [
    ("[m/s^2]", "m/s^2"), ("[N*m]", "N*m"), ("[(lbf*s)/ft]", "(lbf*s)/ft"),
    ("[1/s]", "1/s"), ("[kg*m^2]", "kg*m^2"), ("[m^-1]", "m^-1"), ("[N/(m*s)^2]", "N/(m*s)^2"),
    ("[in]", "in"),
])
def test_units_are_read_in_brackets(text, unit):
    (decl,) = parse(f"constants k {text}")
    assert decl.items[0].unit.text == unit
    assert parse(f"constants k [{unit}]")[0].items[0].unit.text == unit     # reads back


def test_numbers_with_units_print_back():
    node = parse_expression("32.2 [ft/s^2]*t^2/2 + 2 [m]")
    assert isinstance(node.left.left.left, ex.Quantity)
    assert ex.unparse(node) == "32.2 [ft/s^2]*t^2/2 + 2 [m]"
    assert ex.unparse(parse_expression(ex.unparse(node))) == ex.unparse(node)


def test_coordinates_and_functions_take_units_before_their_sign():
    coords, funcs = parse("coordinates r [m] > 0, theta\nfunctions Omega [rad/s]")
    assert [u and u.text for u in coords.units] == ["m", None]
    assert coords.signs == ("positive", None) and funcs.units[0].text == "rad/s"


def test_a_units_statement():
    (st,) = parse("units US")
    assert st.system.text == "US"
