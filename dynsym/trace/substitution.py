"""The last step of an answer computed from closed-form results: the find's expression as
written, the value of each closed-form call in it, and the value they give.

The expression is shown as sympy would print it, without evaluating anything: arithmetic
and the scalar functions as written, every other call (``work(S1, S2)``, ``at(f, S)``) as a
function of its arguments, so a worked solution reads ``v = sqrt(2 work(S1, S2)/m)``, then
``work(S1, S2) = ...``, then the value.

Examples
--------
>>> import dynsym
>>> from dynsym.dsl.parser import parse_expression
>>> model = dynsym.parse("constants m, W\\nframe N\\ninstant A\\ninstant B")
>>> m, W = model.constant("m").symbol, model.constant("W").symbol
>>> step = substitution_step(model, parse_expression("sqrt(2*work(A, B)/m)"), "v",
...                          ((parse_expression("work(A, B)"), W),), (sp.sqrt(2*W/m),))
>>> print(step.relation)
\\sqrt{\\frac{2 \\operatorname{work}\\left(A, B\\right)}{m}}
>>> step.terms[0].formula, step.terms[0].value, step.result
('work(A, B)', (W,), (sqrt(2)*sqrt(W/m),))
"""

from __future__ import annotations

import sympy as sp

from ..dsl import nodes as ex
from ..model.model import Model
from ..output.printing import latex
from ..output.shown import shown
from .steps import Step, Term


def substitution_step(model: Model, expr: ex.Node, name: str | None, results: tuple,
                      result: tuple, setting: str = "") -> Step:
    """The step that puts the closed-form ``results`` (``((call node, value), ...)``) into
    the find's expression ``expr`` (named ``name``, if it is) to give ``result``."""
    relation = latex(shown(model, expr))
    terms = tuple(Term("found above", latex(shown(model, call)), (value,), ex.unparse(call))
                  for call, value in results)
    quantity = latex(sp.Symbol(name)) if name else relation
    return Step(f"the closed-form results in {ex.unparse(expr)}", quantity, terms, result,
                setting, relation)
