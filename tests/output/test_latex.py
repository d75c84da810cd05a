"""Long values broken across lines inside the page: every line within its room by the
width estimate, and the lines, joined again, read back by the LaTeX answer reader equal to
the value at random signed states."""

from __future__ import annotations

import sympy as sp

import dynsym
from dynsym.check.latex import parse_latex
from dynsym.expr.evaluate import Evaluator
from dynsym.model.symbols import derivative
from dynsym.output.latex import LINE_WIDTH, equation_rows, room, sum_lines, vector, vector_lines
from dynsym.output.printing import latex
from dynsym.output.texwidth import width
from dynsym.queries.functions import FUNCTIONS

from . import printed

MODEL = dynsym.parse("constants a, b, c, m\ncoordinates x, y")


def _symbols():
    a, b, c, m = (k.symbol for k in MODEL.constants)
    return (a, b, c, m), MODEL.generalized_coordinates


def _long_sum(n: int, shift: int = 0) -> sp.Expr:
    (a, b, c, _), (q1, q2) = _symbols()
    return sum((k * a - b) * sp.cos(q1 - (k + shift) * q2) * derivative(q1, 1) ** 2
               + c * sp.sin(k * q2) * derivative(q2, 2) for k in range(1, n + 1))


#: A robot's kind of term: products of long sums inside products, and a long plain sum.
VALUES = {"sum": _long_sum(12),
          "product of sums": _symbols()[0][3] * _long_sum(6) * (_long_sum(5, 3) + 1) / 5,
          "nested": -_symbols()[0][3] * (_symbols()[0][0] * _long_sum(7) + _long_sum(6, 1))
                    * _long_sum(6, 2) + _long_sum(4),
          # a robot's centre of mass squared (it ran 30 em past the page, unbroken)
          "power of a sum": _symbols()[0][3] * _long_sum(5) ** 2 + _long_sum(3, 1) ** 3,
          "a power alone": _long_sum(6, 2) ** 2,
          # a spring's length over a free body's six coordinates: a root wider than a line
          # (it ran off the page, repeated in every generalized force)
          "root of a sum": _symbols()[0][3] * _long_sum(2) / sp.sqrt(_symbols()[0][0] ** 2
                                                                     + _long_sum(7, 1)),
          "denominator": _long_sum(3) / (_long_sum(7, 2) + 1)}


def _read(lines: list[str]) -> sp.Expr:
    """Lines joined as a reader would (brackets left open at the breaks closed), read by
    the LaTeX answer reader."""
    text = lines[0]
    for line in lines[1:]:
        text = printed.joined(text, line)
    return Evaluator(MODEL, functions=FUNCTIONS).scalar(parse_latex(text))


def test_long_values_break_into_lines_within_the_room_that_read_back_equal():
    for name, value in VALUES.items():
        lines = sum_lines(value, LINE_WIDTH)
        assert len(lines) > 3, name
        assert max(map(width, lines)) <= LINE_WIDTH, name
        assert printed.agree(_read(lines), value, printed.states(MODEL)), name


def test_a_broken_product_continues_with_a_times_sign():
    lines = sum_lines(VALUES["product of sums"], 20.0)
    assert any(line.startswith(r"\times") for line in lines)
    assert printed.agree(_read(lines), VALUES["product of sums"], printed.states(MODEL))


def test_values_that_fit_stay_on_one_line_as_sympy_prints_them():
    (a, b, _, m), (q1, _) = _symbols()
    value = m * (a + b) * sp.cos(q1)
    assert sum_lines(value) == [latex(value)]
    assert vector_lines((value, 0, -a), "A") == [vector((value, 0, -a), "A")]


def test_a_long_vector_component_breaks_inside_its_brackets():
    value = VALUES["sum"]
    lines = vector_lines((value, 1, 0), "A")
    assert lines[0].startswith(r"\left(") and lines[-2].endswith(r"\right)\,\hat{\mathbf{x}}_{A}")
    assert max(map(width, lines)) <= LINE_WIDTH


def test_a_wide_label_gets_a_row_of_its_own_and_its_room():
    assert equation_rows(["x"], ["a"]) == ["x &= a"]
    wide = r"\operatorname{principal\_moments}\left(\mathrm{cube}, O\right)"
    assert equation_rows([wide], ["a", "+ b"]) == [f"&{wide}", r"&\quad = a", r"&\quad + b"]
    assert equation_rows([wide], ["a"], label_width=30.0) == [f"{wide} &= a"]
    assert room(width(wide)) < room(1.0) == LINE_WIDTH


def test_a_value_too_wide_for_any_break_names_its_widest_sums():
    """The dumbbell satellite's libration frequency (trial9b), the root of a fraction over
    a six-term sum of roots, set on one line 216 pt past the page: its widest sum is named
    ``X_1`` until the value fits, the sum set beneath, broken between its terms; the value
    with the sum put back is the given one."""
    from dynsym.output.latex import named_parts

    R, l, mu = sp.symbols("R l mu", positive=True)
    plus, minus = sp.sqrt(4*R**2 + 4*R*l + l**2), sp.sqrt(4*R**2 - 4*R*l + l**2)
    inner = (4*R**2*plus - 4*R**2*minus + 4*R*l*minus + 4*R*l*plus - l**2*minus
             + l**2*plus)
    value = 2*sp.sqrt(2*R*mu*inner / (l*(16*R**4 - 8*R**2*l**2 + l**4)**sp.Rational(3, 2)))
    assert max(map(width, sum_lines(value))) > LINE_WIDTH        # no break makes it fit
    named, lines, parts = named_parts(value)
    assert [str(name) for name, _ in parts] == ["X_1"] and parts[0][1] == inner
    assert max(map(width, sum_lines(named))) <= LINE_WIDTH and lines == sum_lines(named)
    assert all(width(line) <= LINE_WIDTH for line in sum_lines(parts[0][1]))
    assert named.xreplace(dict(parts)) == value
    assert named_parts(sp.sqrt(R + l)) == (sp.sqrt(R + l), sum_lines(sp.sqrt(R + l)), [])
