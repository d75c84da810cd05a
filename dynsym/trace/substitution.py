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

from ..expr import nodes as ex
from ..expr.evaluate import Evaluator
from ..expr.functions import SCALAR_FUNCTIONS
from ..model.model import Model
from ..output.latex import unit
from ..output.printing import latex
from .steps import Step, Term


class _Call(sp.Function):
    """A DSL call for display: its name upright and whole (``amplitude_period``, not a
    subscript), its arguments in brackets. Subclassed once per name."""

    def _latex(self, printer):
        name = type(self).__name__.replace("_", r"\_")
        args = ", ".join(printer._print(a) for a in self.args)
        return rf"\operatorname{{{name}}}\left({args}\right)"


def _shown_atom(model: Model, node: ex.Node) -> sp.Expr:
    """A number, name, rate or unit vector for display."""
    if isinstance(node, ex.Number):
        return sp.Rational(node.text)
    if isinstance(node, ex.Attr):
        return sp.Symbol(unit(node.axis, node.frame), commutative=False)   # after scalars
    value = Evaluator(model).evaluate(node)
    return value.data if isinstance(value.data, sp.Expr) else sp.Symbol(node.ident)


#: Chain operator -> (its group: a sum or a product, how its right operand enters).
_CHAIN = {"+": (sp.Add, lambda x: x), "-": (sp.Add, lambda x: sp.Mul(-1, x, evaluate=False)),
          "*": (sp.Mul, lambda x: x), "/": (sp.Mul, lambda x: sp.Pow(x, -1, evaluate=False))}


def _chain(model: Model, node: ex.BinOp) -> sp.Expr:
    """A chain ``a + b - c*d ...`` as flat unevaluated sums and products, walked (and
    printed) without deep recursion however long it is."""
    spine = [node]
    while isinstance(spine[-1].left, ex.BinOp) and spine[-1].left.op in ex.CHAIN_OPS:
        spine.append(spine[-1].left)
    group, items = None, [shown(model, spine[-1].left)]
    for link in reversed(spine):
        kind, enter = _CHAIN[link.op]
        if group not in (None, kind):
            items = [group(*items, evaluate=False)]
        group = kind
        items.append(enter(shown(model, link.right)))
    return group(*items, evaluate=False)


def shown(model: Model, node: ex.Node) -> sp.Expr:
    """``node`` as an unevaluated sympy expression, for display only (sympy orders the
    terms of a sum).

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.dsl.parser import parse_expression
    >>> from dynsym.output.printing import text
    >>> model = dynsym.parse("constants m\\nframe N\\ninstant S")
    >>> text(shown(model, parse_expression("2*m/m + at(m, S)")))
    'at(m, S) + 2*m/m'
    """
    if isinstance(node, ex.BinOp) and node.op in ex.CHAIN_OPS:
        return _chain(model, node)
    if isinstance(node, ex.BinOp):
        return sp.Pow(shown(model, node.left), shown(model, node.right), evaluate=False)
    if isinstance(node, ex.Neg):
        return sp.Mul(-1, shown(model, node.operand), evaluate=False)
    if isinstance(node, ex.Components):
        return sp.Tuple(*(shown(model, item) for item in node.items))
    if isinstance(node, ex.Call):
        args = [shown(model, a) for a in node.args]
        if node.func in SCALAR_FUNCTIONS:
            return SCALAR_FUNCTIONS[node.func](*args, evaluate=False)
        return type(node.func, (_Call,), {})(*args)
    return _shown_atom(model, node)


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
