"""The live preview: how an answer was read, or where it stops making sense."""

from __future__ import annotations

import dynsym
import pytest

from dynsym.check.sandbox import Budget
from dynsym.serve.preview import Preview, preview, read_back

MODEL = dynsym.parse("constants l, g > 0\ncoordinates theta\nframe N\n"
                     "frame B = rotate(N, z, theta)\npoint O\n")


@pytest.mark.parametrize("text, latex", [
    ("l*theta'", r"l \dot{\theta}"),
    ("-3*B.x", r"- 3 \hat{\mathbf{x}}_{B}"),
    ("[l, -g, 0]", r"\left( l, \  - g, \  0\right)"),
    (r"\frac{g}{l} \sin(\theta)", r"\frac{g \sin{\left(\theta \right)}}{l}"),
    ("theta'' + g/l*sin(theta) = 0",
     r"\frac{g \sin{\left(\theta \right)}}{l} + \ddot{\theta} = 0"),   # sympy's order
    ("theta_dot", None),
])
def test_the_preview_is_the_answer_as_read(text, latex):
    shown = read_back(MODEL, text)
    assert shown.latex == latex
    if latex is None:
        assert shown.error == "unknown name 'theta_dot'" and shown.column == 1


def test_errors_carry_their_column_and_nothing_is_executed():
    assert read_back(MODEL, "l + (g") == Preview(
        error="'(' is never closed; expected a matching ')'", column=5)
    hostile = read_back(MODEL, "__import__('os').system('true')")
    assert hostile.latex is None and hostile.column is not None
    assert read_back(MODEL, "l = g = 0").column == 7


def test_the_preview_in_a_limited_child_is_the_same_and_its_limits_are_errors():
    for text in ("l*theta'", "l + (g", "(" * 150 + "l" + ")" * 150):
        assert preview(MODEL, text) == read_back(MODEL, text)
    assert "nested deeper than 100" in read_back(MODEL, "(" * 150 + "l" + ")" * 150).error
    assert "time limit" in preview(MODEL, "l", budget=Budget(seconds=1e-6)).error
