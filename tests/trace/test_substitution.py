"""The substitution step shows the find's expression as written, without evaluating it."""

from __future__ import annotations

import sympy as sp

import dynsym
from dynsym.dsl.parser import parse_expression
from dynsym.output.printing import latex, text
from dynsym.trace.substitution import shown, substitution_step

MODEL = dynsym.parse("constants m, g\ncoordinates y\nframe N\npoint O\ninstant T: t = 1")


def test_arithmetic_and_calls_are_shown_as_written():
    assert text(shown(MODEL, parse_expression("sqrt(2*work(T, T)/m)"))) == \
        "sqrt(2*work(T, T)/m)"
    assert latex(shown(MODEL, parse_expression("at(motion(y'), T) - 2^10"))) == \
        r"\operatorname{at}\left(\operatorname{motion}\left(\dot{y}\right), T\right) - 2^{10}"
    assert latex(shown(MODEL, parse_expression("dot(g*N.x, N.x)"))) == \
        r"\operatorname{dot}\left(g \hat{\mathbf{x}}_{N}, \hat{\mathbf{x}}_{N}\right)"
    assert latex(shown(MODEL, parse_expression("amplitude_period(T)"))) == \
        r"\operatorname{amplitude\_period}\left(T\right)"


def test_a_long_flat_sum_is_shown_without_recursion():
    many = " + ".join(["m"] * 3000)
    assert text(shown(MODEL, parse_expression(many))).count("m") == 3000


def test_an_unnamed_find_has_its_expression_as_the_quantity():
    g = MODEL.constant("g").symbol
    step = substitution_step(MODEL, parse_expression("2*work(T, T)"), None,
                             ((parse_expression("work(T, T)"), g),), (2 * g,))
    assert step.quantity == step.relation == r"2 \operatorname{work}\left(T, T\right)"
    assert step.terms[0].symbol == r"\operatorname{work}\left(T, T\right)"
    assert step.result == (2 * g,) and sp.simplify(step.result[0] - 2 * g) == 0
