"""LaTeX answers, parsed by our own lark grammar (``latex.lark``) into expression nodes.

The nodes are the DSL's (:mod:`dynsym.dsl.nodes`), so a LaTeX answer is evaluated, bounded
and compared exactly like one in the DSL's syntax. Supported: ``\\dot{x}``, ``\\ddot{x}``,
``\\frac{}{}``, ``\\sqrt{}``, ``\\sin`` and the other functions (also ``\\sin^{2}``),
``\\operatorname{atan}`` (``asin``, ``acos``, ``sign``, ``sgn``, ``abs``; ``\\operatorname{K}``
the elliptic integral ``elliptic_k``, ``\\operatorname{H}`` the unit step), ``\\sin^{-1}``
(``\\cos``, ``\\tan``: the inverse function), ``\\operatorname{atan}_{2}{\\left(y, x \\right)}``
(as sympy prints it; ``\\operatorname{atan2}(y, x)``), ``\\max(a, b, ...)``, ``\\min``,
``\\dfrac``, ``\\tfrac``, ``\\lvert x \\rvert``, numbers in scientific
notation (``7.27e-5``, as dynsym prints them), ``\\cdot``, ``\\times``, ``^{}``,
``\\left( \\right)``, ``\\left| \\right|`` (the absolute value, as results print it),
greek letters as names, subscripts (``\\theta_{I}``, ``N_{x}``), ``\\mathrm{name}``, unit vectors ``\\hat{\\mathbf{x}}_{A}``,
component lists ``\\left[a, b, c\\right]``, matrices ``\\left[\\begin{matrix} a \\\\ b
\\end{matrix}\\right]`` (as results print them; ``bmatrix`` too), piecewise values
``\\begin{cases} a & x < 0 \\\\ b & \\text{otherwise} \\end{cases}`` (conditions with ``<``,
``>``, ``\\leq``, ``\\geq``, ``=``, ``\\neq``, joined by ``\\wedge``, ``\\vee`` or
``\\text{and}``, ``\\text{or}``; sympy's ``\\text{for}`` may precede them); juxtaposition
multiplies.

Examples
--------
>>> from dynsym.dsl.nodes import unparse
>>> unparse(parse_latex(r"m l^{2} \\ddot{\\theta} + \\frac{g}{l}\\sin{\\left(\\theta \\right)}"))
"m*l^2*theta'' + g/l*sin(theta)"
>>> unparse(parse_latex(r"- \\omega \\hat{\\mathbf{x}}_{A}"))
'-omega*A.x'
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

from lark import Lark, Token, Transformer_NonRecursive, Tree, v_args
from lark.exceptions import UnexpectedInput, VisitError

from ..dsl.parser import ExpressionRules, parse_expression
from ..errors import Diagnostic, DslSyntaxError, DynsymError, LimitError, Source, Span
from ..dsl import nodes as ex
from ..limits import DEFAULT_LIMITS, Limits

#: LaTeX function macros (and ``\operatorname`` names) and the DSL function each one is.
FUNCTIONS = {"arcsin": "asin", "arccos": "acos", "arctan": "atan", "ln": "log",
             "sgn": "sign", "K": "elliptic_k", "H": "unit_step", "Heaviside": "unit_step"}

#: The inverse of each function ``\sin^{-1}`` names.
INVERSES = {"sin": "asin", "cos": "acos", "tan": "atan"}

#: LaTeX comparisons and the DSL comparison each one is.
RELATIONS = {"=": "==", "\\le": "<=", "\\leq": "<=", "\\ge": ">=", "\\geq": ">=",
             "\\ne": "!=", "\\neq": "!=", "\\lt": "<", "\\gt": ">"}

_DOTS = {"\\dot": 1, "\\ddot": 2, "\\dddot": 3}


@functools.cache
def _lark() -> Lark:
    return Lark.open(str(Path(__file__).with_name("latex.lark")), parser="lalr",
                     propagate_positions=True, cache=True)


class _ToNodes(ExpressionRules, Transformer_NonRecursive):
    """A LaTeX parse tree to :mod:`dynsym.dsl.nodes`, with spans in ``source``."""

    def __init__(self, source: Source, limits: Limits):
        super().__init__()
        self.source, self.limits = source, limits

    def span(self, meta) -> Span | None:
        if getattr(meta, "empty", True):
            return None
        return Span(self.source, meta.line, meta.column, meta.end_line, meta.end_column)

    def fail(self, meta, message: str, hint: str | None = None):
        raise DslSyntaxError(Diagnostic(message, self.span(meta), hint=hint))

    @v_args(meta=True)
    def number(self, meta, children):
        # the DSL's own rules for literals (digits, exponent) apply unchanged
        node = parse_expression(str(children[0]), limits=self.limits)
        return ex.Number(node.text, span=self.span(meta))

    @v_args(meta=True)
    def name(self, meta, children):
        return ex.Name(str(children[0]), span=self.span(meta))

    @v_args(meta=True)
    def greek(self, meta, children):
        return ex.Name(str(children[0]).lstrip("\\"), span=self.span(meta))

    @v_args(meta=True)
    def word(self, meta, children):
        word = str(children[-1])           # \mathrm{i}: the imaginary unit, as printed
        if word == "i":                    # (never a constant I of the problem)
            return ex.Imaginary("1", span=self.span(meta))
        return ex.Name(word, span=self.span(meta))

    def subscript(self, children):
        return str(children[-1]).lstrip("\\")

    @v_args(meta=True)
    def subscripted(self, meta, children):
        base, sub = children
        return ex.Name(f"{base.ident}_{sub}", span=self.span(meta))

    @v_args(meta=True)
    def group(self, meta, children):
        return children[0]

    @v_args(meta=True)
    def primes(self, meta, children):
        base, primes = children
        if not isinstance(base, ex.Name):
            self.fail(meta, "only a name takes primes", hint="write theta' or \\dot{\\theta}")
        return ex.Primed(base.ident, len(primes), span=self.span(meta))

    @v_args(meta=True)
    def dot(self, meta, children):
        mark, base = children
        order = _DOTS[str(mark)]
        if isinstance(base, ex.Primed):
            return ex.Primed(base.ident, base.order + order, span=self.span(meta))
        if not isinstance(base, ex.Name):
            self.fail(meta, f"{mark} applies to a name", hint="write \\dot{\\theta}")
        return ex.Primed(base.ident, order, span=self.span(meta))

    @v_args(meta=True)
    def unit(self, meta, children):
        axis, frame = children
        return ex.Attr(str(frame), str(axis), span=self.span(meta))

    @v_args(meta=True)
    def call(self, meta, children):
        func, argument = children
        name = re.sub(r"^\\(operatorname\s*\{\s*)?|\s*\}$", "", str(func))
        return ex.Call(FUNCTIONS.get(name, name), (argument,), span=self.span(meta))

    @v_args(meta=True)
    def call_pow(self, meta, children):
        """``\\sin^{2} x`` is ``sin(x)^2``; ``\\sin^{-1} x`` is ``asin(x)``, as a reader of
        mathematics takes it (not ``1/sin(x)``)."""
        func, exponent, argument = children
        call = self.call(meta, [func, argument])
        if ex.unparse(exponent) != "-1":
            return ex.BinOp("^", call, exponent, span=self.span(meta))
        if call.func not in INVERSES:
            self.fail(meta, f"{func}^{{-1}} is read as the inverse function, which answers "
                            "do not have", hint=f"for the reciprocal write 1/{func}(x)")
        return ex.Call(INVERSES[call.func], call.args, span=self.span(meta))

    @v_args(meta=True)
    def atan2(self, meta, children):
        arguments = tuple(children[-1].children)
        if len(arguments) != 2:
            self.fail(meta, f"atan2 takes 2 arguments (y, x), not {len(arguments)}")
        return ex.Call("atan2", arguments, span=self.span(meta))

    @v_args(meta=True)
    def extremum(self, meta, children):
        """``\\max(a, b)`` as ``(a + b + abs(a - b))/2``, ``\\min`` with ``-`` (the DSL has
        no max or min); ``\\max(a, b, c)`` as ``max(max(a, b), c)``."""
        func, (first, *others) = str(children[0]), children[-1].children
        span = self.span(meta)
        for other in others:
            spread = ex.Call("abs", (ex.BinOp("-", first, other, span=span),), span=span)
            total = ex.BinOp("+" if func.endswith("max") else "-",
                             ex.BinOp("+", first, other, span=span), spread, span=span)
            first = ex.BinOp("/", total, ex.Number("2", span=span), span=span)
        return first

    @v_args(meta=True)
    def frac(self, meta, children):
        return ex.BinOp("/", children[-2], children[-1], span=self.span(meta))

    @v_args(meta=True)
    def matrix(self, meta, children):
        rows = tuple(ex.Components(tuple(row.children), span=self.span(row.meta))
                     for row in children if isinstance(row, Tree))
        return ex.Components(rows, span=self.span(meta))

    @v_args(meta=True)
    def abs(self, meta, children):
        (value,) = (c for c in children if not isinstance(c, Token))
        return ex.Call("abs", (value,), span=self.span(meta))

    @v_args(meta=True)
    def sqrt(self, meta, children):
        return ex.Call("sqrt", (children[0],), span=self.span(meta))

    @v_args(meta=True)
    def root(self, meta, children):
        degree, radicand = children
        inverse = ex.BinOp("/", ex.Number("1"), degree, span=self.span(meta))
        return ex.BinOp("^", radicand, inverse, span=self.span(meta))

    @v_args(meta=True)
    def cases(self, meta, children):
        return ex.Cases(tuple(c for c in children if isinstance(c, ex.Case)),
                        span=self.span(meta))

    @v_args(meta=True)
    def case(self, meta, children):
        return ex.Case(children[0], children[-1], span=self.span(meta))

    @v_args(meta=True)
    def otherwise(self, meta, children):
        return ex.Case(children[0], span=self.span(meta))

    @v_args(meta=True)
    def compare(self, meta, children):
        left, op, right = children
        return ex.Condition(RELATIONS.get(str(op), str(op)), left, right,
                            span=self.span(meta))


def _syntax_error(exc: UnexpectedInput, source: Source) -> DslSyntaxError:
    token = getattr(exc, "token", None)
    at_end = isinstance(token, Token) and token.type == "$END"
    line, column = (exc.line, exc.column) if not at_end and exc.line > 0 else (1, 1)
    if at_end:
        column = len(source.text.rstrip()) + 1
    # the text as typed: repr() doubled each backslash ('\\\\' for a typed \\)
    typed = str(token) if token is not None else \
        source.text[exc.pos_in_stream:exc.pos_in_stream + 1]
    what = "end of the answer" if at_end else f"'{typed}'"
    doubled = "" if at_end or typed != "\\\\" else (
        "; \\\\ breaks a matrix's rows: in a TOML '...' string a command's backslash is "
        "written once (\\frac), twice only in \"...\"")
    return DslSyntaxError(Diagnostic(
        f"unexpected {what} (in LaTeX)", Span(source, line, column, line, column + 1),
        hint="LaTeX answers use \\frac{a}{b}, \\sqrt{x}, \\sin(x), \\dot{x}, x^{2}, "
             "\\cdot; a name of several letters is \\mathrm{name}" + doubled))


def parse_latex(text: str, name: str = "<answer>", limits: Limits = DEFAULT_LIMITS
                ) -> ex.Node:
    """Parse a LaTeX answer into expression nodes.

    Raises
    ------
    DslSyntaxError
        With line and column (of ``text``) where it stops following the grammar.
    LimitError
        Too long, or a number beyond the literal limits.

    Examples
    --------
    >>> parse_latex(r"\\frac{1}{")
    Traceback (most recent call last):
    ...
    dynsym.errors.DslSyntaxError: <answer>:1:10: error: unexpected end of the answer (in LaTeX)
    ...
    """
    source = Source(name, text)
    if len(text) > limits.max_statement_chars:
        raise LimitError(Diagnostic(f"the answer is {len(text)} characters long, more than "
                                    f"the limit of {limits.max_statement_chars}"))
    try:
        tree = _lark().parse(text)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, source) from None
    try:
        return _ToNodes(source, limits).transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, DynsymError):
            raise exc.orig_exc from None
        raise
