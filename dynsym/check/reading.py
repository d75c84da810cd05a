"""One answer's text to expression nodes: an expression, a component list or an equation.

The text is parsed by dynsym's own grammars only: the DSL's expression grammar
(:func:`dynsym.dsl.parser.parse_expression`), or the LaTeX grammar (:mod:`.latex`) when the
text contains a backslash or a brace. An equation ``lhs = rhs`` is split at its one ``=``
and each side parsed on its own. Errors are reported at their place in the answers file.

Examples
--------
>>> from dynsym.dsl.nodes import unparse
>>> r = read("m*l^2*theta'' + m*g*l*sin(theta) = 0")
>>> unparse(r.left), unparse(r.right), r.syntax
("m*l^2*theta'' + m*g*l*sin(theta)", '0', 'dsl')
>>> read(r"\\frac{a}{2} \\dot{x}").syntax
'latex'
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from ..dsl.parser import parse_expression
from ..errors import Diagnostic, DslSyntaxError, DynsymError, LimitError, Source, Span
from ..dsl import nodes as ex
from ..limits import DEFAULT_LIMITS, Limits
from .answers import Answer
from .latex import parse_latex

#: Answer syntaxes: how to tell one from the text, and its parser.
SYNTAXES = {
    "latex": (lambda text: "\\" in text or "{" in text, parse_latex),
    "dsl": (lambda text: True, parse_expression),
}

_EQUALS = re.compile(r"(?<![<>=!])=(?!=)")
#: A LaTeX cases environment, whose conditions may say ``x = 0``.
_CASES = re.compile(r"\\begin\s*\{\s*cases\s*\}.*?(\\end\s*\{\s*cases\s*\}|$)", re.S)


def equals_signs(body: str) -> list[int]:
    """Where the equation's ``=`` may be: every single ``=`` outside LaTeX cases.

    Examples
    --------
    >>> equals_signs(r"y = \\begin{cases} 1 & x = 0 \\\\ 2 & \\text{otherwise} \\end{cases}")
    [2]
    """
    inside = [m.span() for m in _CASES.finditer(body)]
    return [m.start() for m in _EQUALS.finditer(body)
            if not any(start <= m.start() < end for start, end in inside)]


@dataclass(frozen=True)
class Reading:
    """An answer parsed: ``left`` alone, or the equation ``left = right``."""

    left: ex.Node
    right: ex.Node | None = None
    syntax: str = "dsl"

    @property
    def is_equation(self) -> bool:
        return self.right is not None

    @property
    def nodes(self) -> tuple[ex.Node, ...]:
        return (self.left,) if self.right is None else (self.left, self.right)


def relocated(error: DynsymError, answer: Answer) -> DynsymError:
    """The same error with its places moved from the answer's text into the answers file,
    each message saying which answer it is about."""
    moved = []
    for d in error.diagnostics:
        span = d.span
        if span is not None and answer.source is not None:
            span = answer.span(span.line, span.column,
                               span.end_column if span.end_line == span.line else None)
        elif answer.source is not None:
            span = answer.span()
        moved.append(replace(d, span=span, message=f"answer '{answer.name}': {d.message}"))
    return type(error)(moved)


#: Operators whose left-associative chains (``a + b + c + ...``) count as one level.
_CHAINS = {"+", "-", "*", "/"}
#: The most nodes on one path of an answer's tree, chains counted in full: a sum or
#: product of more terms is refused (it is evaluated by recursion).
MAX_HEIGHT = 500


def depth(node: ex.Node, flat_chains: bool = True) -> int:
    """Nesting depth of a node tree (without recursion). A chain ``a + b - c + ...`` is
    flat, as the DSL's parser counts (only right operands, arguments, signs and powers
    nest) unless ``flat_chains`` is false.

    Examples
    --------
    >>> long_sum = read(" + ".join(f"a{i}" for i in range(120))).left
    >>> depth(long_sum), depth(long_sum, flat_chains=False)
    (2, 120)
    >>> depth(read("a + (b + (c + d))").left)
    4
    """
    deepest, stack = 0, [(node, 1)]
    while stack:
        current, level = stack.pop()
        deepest = max(deepest, level)
        flat = flat_chains and isinstance(current, ex.BinOp) and current.op in _CHAINS
        stack.extend((child, level if flat and index == 0 else level + 1)
                     for index, child in enumerate(ex.children(current)))
    return deepest


def _parse_side(text: str, syntax: str, limits: Limits) -> ex.Node:
    node = SYNTAXES[syntax][1](text, "<answer>", limits)
    if depth(node) > limits.max_depth:
        raise LimitError(Diagnostic(f"expression nested deeper than {limits.max_depth}"))
    if depth(node, flat_chains=False) > MAX_HEIGHT:
        raise LimitError(Diagnostic(f"a sum or product of more than {MAX_HEIGHT} terms",
                                    hint="collect terms, or factor the expression"))
    return node


def read(text: str | Answer, limits: Limits = DEFAULT_LIMITS) -> Reading:
    """Parse one answer.

    Parameters
    ----------
    text : str or Answer
        The answer; an :class:`Answer` also says where it is in its file.
    limits : Limits

    Raises
    ------
    DslSyntaxError, LimitError
        Located in the answers file when ``text`` is an :class:`Answer`.

    Examples
    --------
    >>> read("a = b = c")
    Traceback (most recent call last):
    ...
    dynsym.errors.DslSyntaxError: <answers>:1:7: error: answer 'answer': an answer has at most one '='; ...
    """
    answer = text if isinstance(text, Answer) else Answer("answer", text, 1, 1,
                                                          Source("<answers>", text))
    body = answer.text
    syntax = next(name for name, (detect, _) in SYNTAXES.items() if detect(body))

    def error(message: str, index: int, expected: str):
        line = body.count("\n", 0, index) + 1
        column = index - (body.rfind("\n", 0, index) + 1) + 1
        return relocated(DslSyntaxError(Diagnostic(
            message, Span(answer.source, line, column, line, column + 1),
            expected=expected)), answer)

    cuts = equals_signs(body)
    if len(cuts) > 1:
        raise error("an answer has at most one '='", cuts[1],
                    "an expression, or an equation lhs = rhs")
    pieces = [(body, 0)] if not cuts else [(body[:cuts[0]], 0),
                                           (body[cuts[0] + 1:], cuts[0] + 1)]
    sides = []
    for piece, offset in pieces:
        if not piece.strip():
            raise error("this side of the equation is empty", offset, "an expression")
        # padded with what comes before, blanked: the nodes' lines and columns are those
        # of the whole answer
        padding = re.sub(r"[^\n]", " ", body[:offset])
        try:
            sides.append(_parse_side(padding + piece, syntax, limits))
        except DynsymError as exc:
            raise relocated(exc, answer) from None
    return Reading(sides[0], sides[1] if len(sides) > 1 else None, syntax)
