import pytest

from dynsym.check.answers import parse_answers
from dynsym.check.reading import depth, read
from dynsym.dsl.parser import parse_expression
from dynsym.errors import DslSyntaxError, LimitError


def test_an_equation_is_split_at_its_equals_sign():
    reading = read("m*x'' + k*x = F")
    assert reading.is_equation
    assert reading.left == parse_expression("m*x'' + k*x")
    assert reading.right == parse_expression("F")


def test_latex_is_recognised_by_its_backslashes_and_braces():
    assert read(r"\frac{1}{2} m v^{2}").syntax == "latex"
    assert read("m*v^2/2").syntax == "dsl"
    assert read(r"\ddot{x} = -\omega^{2} x").is_equation


def test_errors_point_into_the_answers_file():
    sheet = parse_answers('[answers]\n\nv = "a + b = c + * d"\n', "hw.toml")
    with pytest.raises(DslSyntaxError) as info:
        read(sheet.answers[0])
    d = info.value.diagnostics[0]
    assert (d.span.source.name, d.span.line, d.span.column) == ("hw.toml", 3, 18)
    assert "answer 'v'" in d.message
    assert 'v = "a + b = c + * d"' in info.value.render()


def test_a_vector_written_as_a_tuple_is_told_to_use_brackets():
    sheet = parse_answers('[answers]\nH = "(a, 2*b, 0)"\n', "hw.toml")
    with pytest.raises(DslSyntaxError) as info:
        read(sheet.answers[0])
    d = info.value.diagnostics[0]
    assert (d.span.line, d.span.column) == (2, 8)
    assert "[a, b, c]" in d.hint


@pytest.mark.parametrize("text", ["a = b = c", "= 1", "1 ="])
def test_malformed_equations(text):
    with pytest.raises(DslSyntaxError):
        read(text)


def test_deep_latex_is_refused():
    with pytest.raises(LimitError):
        read(r"\sqrt{" * 150 + "x" + "}" * 150)
    assert depth(parse_expression("sin(cos(x))")) == 3


def test_multi_line_answers_are_located_line_by_line():
    sheet = parse_answers('[answers]\nv = """a + b =\n  c + * d"""\n', "hw.toml")
    with pytest.raises(DslSyntaxError) as info:
        read(sheet.answers[0])
    d = info.value.diagnostics[0]
    assert (d.span.line, d.span.column) == (3, 7)


def test_equals_signs_of_conditions_do_not_split_an_answer():
    reading = read(r"y = \begin{cases} 1 & x = 0 \\ 2 & \text{otherwise} \end{cases}")
    assert reading.is_equation and reading.left == parse_expression("y")
    assert reading.right == parse_expression("cases(1 if x == 0, 2 otherwise)")
    assert not read("cases(1 if x == 0, 2 if x != 1, 3 if x >= 1, 4 otherwise)").is_equation


def test_cases_count_towards_the_depth():
    assert depth(parse_expression("cases(a if x < 0, b otherwise)")) == 4
    nested = "a"
    for _ in range(60):
        nested = f"cases({nested} if x < 0)"
    with pytest.raises(LimitError):
        read(nested)


def test_a_long_flat_sum_is_not_too_deep():
    # 120 terms once counted as 120 levels of nesting
    long_sum = " + ".join(f"{i}*a*sin(theta)" for i in range(1, 121))
    assert depth(read(long_sum).left) == 4        # sum, product, sin, theta


def test_a_sum_of_more_terms_than_can_be_evaluated_is_refused():
    with pytest.raises(LimitError, match="a sum or product of more than 500 terms"):
        read(" + ".join(["a"] * 2500))
