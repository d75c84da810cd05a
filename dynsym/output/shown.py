"""A DSL expression shown as written: unevaluated sympy objects that print like the
source, with DSL calls upright and whole (``work(S1, S2)``, ``angular_momentum(O)``), rates
in dot notation and unit vectors as hats.

Examples
--------
>>> from dynsym.dsl.parser import parse_expression
>>> from dynsym.output.printing import latex
>>> print(latex(shown(None, parse_expression("amplitude_period(S)"))))
\\operatorname{amplitude\\_period}\\left(S\\right)
>>> print(latex(shown(None, parse_expression("integrate(x^2, x, 0, l)"))))
\\int\\limits_{0}^{l} x^{2}\\, dx
>>> print(latex(shown(None, parse_expression("limit(sin(x)/x, x, 0)"))))
\\lim_{x \\to 0^+}\\left(\\frac{\\sin{\\left(x \\right)}}{x}\\right)
"""

from __future__ import annotations

import sympy as sp

from ..dsl import nodes as ex
from ..expr.evaluate import BUILTIN_VALUES, Evaluator
from ..expr.values import SCALAR_FUNCTIONS
from ..model.model import Model
from ..model.symbols import coordinate, derivative
from .latex import unit


class _Call(sp.Function):
    """A DSL call for display: its name upright and whole (``amplitude_period``, not a
    subscript), its arguments in brackets. Subclassed once per name."""

    def _latex(self, printer):
        name = type(self).__name__.replace("_", r"\_")
        args = ", ".join(printer._print(a) for a in self.args)
        return rf"\operatorname{{{name}}}\left({args}\right)"


def _calculus(func: str, args: list) -> sp.Expr | None:
    """``integrate(f, x, a, b)`` as the integral sign, ``diff(f, x[, n])`` as the
    derivative, ``limit(f, x, a)`` as the limit from above that it takes (sympy's
    default; tending to infinity for ``oo``), unevaluated, as written; ``None`` for other
    calls, or for arguments these calls refuse (the variable not a name, an order not a
    positive whole number)."""
    if len(args) < 2 or not isinstance(args[1], sp.Symbol):
        return None
    if func == "integrate" and len(args) == 4:
        return sp.Integral(args[0], (args[1], args[2], args[3]))
    if func == "limit" and len(args) == 3:
        return sp.Limit(args[0], args[1], args[2])
    order = args[2] if len(args) == 3 else sp.Integer(1)
    if func == "diff" and len(args) <= 3 and order.is_Integer and order > 0:
        return sp.Derivative(args[0], (args[1], order), evaluate=False)
    return None


def _shown_atom(model: Model | None, node: ex.Node) -> sp.Expr:
    """A number, name, rate or unit vector for display: a name by its value in ``model``
    (a coordinate as its function of time), or by itself without a model."""
    if isinstance(node, ex.Number):
        return sp.Rational(node.text)
    if isinstance(node, ex.Attr):
        return sp.Symbol(unit(node.axis, node.frame), commutative=False)   # after scalars
    if model is None:
        if isinstance(node, ex.Primed):
            return derivative(coordinate(node.ident), node.order)
        if isinstance(node, ex.Name):      # t, pi and oo as a model reads them
            return BUILTIN_VALUES.get(node.ident) or sp.Symbol(node.ident)
        raise TypeError(f"no display for {type(node).__name__}")
    value = Evaluator(model).evaluate(node)
    return value.data if isinstance(value.data, sp.Expr) else sp.Symbol(node.ident)


#: Chain operator -> (its group: a sum or a product, how its right operand enters).
_CHAIN = {"+": (sp.Add, lambda x: x), "-": (sp.Add, lambda x: sp.Mul(-1, x, evaluate=False)),
          "*": (sp.Mul, lambda x: x), "/": (sp.Mul, lambda x: sp.Pow(x, -1, evaluate=False))}


def _chain(model: Model | None, node: ex.BinOp) -> sp.Expr:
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


def shown(model: Model | None, node: ex.Node) -> sp.Expr:
    """``node`` as an unevaluated sympy expression, for display only (sympy orders the
    terms of a sum); without a model, names stand for themselves and primes for rates.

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
        operand = shown(model, node.operand)
        if isinstance(node.operand, ex.Number) or (isinstance(operand, sp.Mul)
                                                   and operand.args[0].is_Number):
            # -3 and -36*N.y as written, not (-1) 3
            return sp.Mul(-operand.args[0], *operand.args[1:], evaluate=False) \
                if isinstance(operand, sp.Mul) else -operand
        return sp.Mul(-1, operand, evaluate=False)
    if isinstance(node, ex.Components):
        return sp.Tuple(*(shown(model, item) for item in node.items))
    if isinstance(node, ex.Call):
        args = [shown(model, a) for a in node.args]
        if node.func in SCALAR_FUNCTIONS:
            return SCALAR_FUNCTIONS[node.func](*args, evaluate=False)
        calculus = _calculus(node.func, args)
        return calculus if calculus is not None else type(node.func, (_Call,), {})(*args)
    return _shown_atom(model, node)
