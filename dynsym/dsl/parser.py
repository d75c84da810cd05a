"""DSL text to syntax tree.

The text is split into logical lines (a statement per line; a line continues while a
bracket is open or after a trailing backslash), each parsed with the lark grammar in
``grammar.lark``. Every syntax error of the file is collected and reported together, each
with file, line, column, a caret and what was expected. The same expression grammar parses
students' answers (:func:`parse_expression`); both are bounded by :class:`Limits`.

Examples
--------
>>> stmts = parse("frame N\\nfind angvel(N, N) in N")
>>> [type(s).__name__ for s in stmts]
['FrameDecl', 'FindStmt']
>>> from dynsym.dsl.nodes import unparse
>>> unparse(parse_expression("l*sin(theta)^2 + theta''"))
"l*sin(theta)^2 + theta''"
"""

from __future__ import annotations

import difflib
import functools
import re
from dataclasses import dataclass
from pathlib import Path

from lark import Lark, Token, Transformer_NonRecursive, Tree, v_args
from lark.exceptions import (UnexpectedCharacters, UnexpectedInput, UnexpectedToken,
                             VisitError)

from ..errors import (Diagnostic, DslSyntaxError, DynsymError, ErrorCollector, LimitError,
                      Source, Span)
from ..limits import DEFAULT_LIMITS, Limits
from . import nodes as ex
from . import syntax as sx
from .statements import FORMS

KEYWORDS = tuple(FORMS)


@functools.cache
def _lark() -> Lark:
    return Lark.open(str(Path(__file__).with_name("grammar.lark")), parser="lalr",
                     start=["statement", "expr"], propagate_positions=True,
                     maybe_placeholders=True, cache=True)


_TERMINAL_NAMES = {
    "NAME": "a name", "PRIMED_NAME": "a derivative such as theta'", "NUMBER": "a number",
    "RELOP": "a relation ('=', '<', '>', '<=', '>=', '==', '!=')", "POW": "'^'", "SIGN": "'> 0'",
    "$END": "end of line",
}


_CLAUSE_WORDS = {"'in'", "'at'", "'via'", "'from'", "'where'", "'origin'", "'speeds'"}


def _describe_terminals(names, expression_only: bool = False) -> str | None:
    parser = _lark()
    words = set()
    for name in names:
        if name in _TERMINAL_NAMES:
            words.add(_TERMINAL_NAMES[name])
            continue
        try:
            pattern = parser.get_terminal(name).pattern
        except KeyError:
            words.add(name)
            continue
        words.add(repr(pattern.value) if pattern.type == "str" else name)
    if expression_only:              # a bare expression (an answer) has no clauses
        words -= _CLAUSE_WORDS
    keywords = {repr(k) for k in KEYWORDS}
    if keywords <= words:
        words -= keywords
        words.add("a statement (" + ", ".join(KEYWORDS) + ")")
    ordered = sorted(words)
    if not ordered:               # lark names nothing (a comparison where none may be)
        return None
    return ordered[0] if len(ordered) == 1 else "one of " + ", ".join(ordered)


# ---- logical lines ---------------------------------------------------------------------

@dataclass(frozen=True)
class _Chunk:
    """One logical line: a statement's text and where it starts."""

    text: str          # the statement's text, starting at column 1 of its first line
    line: int          # 1-based line of its first character
    unclosed: tuple[int, int, str] | None = None   # (line, column, bracket) never closed


def _split(source: Source, limits: Limits, errors: ErrorCollector) -> list[_Chunk]:
    """Cut the text into statements: newline ends one unless a bracket is open.

    A line that starts with a statement keyword while a bracket is open ends the previous
    statement, whose unclosed bracket is then reported where it was opened.
    """
    chunks: list[_Chunk] = []
    current: list[str] = []
    start = 1
    opened: list[tuple[int, int, str]] = []      # positions of the open brackets

    def close_chunk():
        chunks.append(_Chunk("\n".join(current), start, opened[-1] if opened else None))

    for number, line in enumerate(source.text.split("\n"), start=1):
        first_word = re.match(r"\s*([A-Za-z_]\w*)", line)
        if opened and first_word and first_word.group(1) in KEYWORDS:
            close_chunk()
            current, opened = [], []
        if not current:
            start = number
        current.append(line)
        code = line.split("#", 1)[0]
        for column, char in enumerate(code, start=1):
            if char in "([":
                opened.append((number, column, char))
                if len(opened) > limits.max_depth:
                    errors.add(Diagnostic(f"brackets nested deeper than {limits.max_depth}",
                                          Span(source, number, column, number, column + 1)))
                    return []
            elif char in ")]" and opened:
                opened.pop()
        if not opened and not code.rstrip().endswith("\\"):
            close_chunk()
            current = []
    if current:
        close_chunk()
    return [c for c in chunks
            if any(part.split("#", 1)[0].strip() for part in c.text.split("\n"))]


# ---- lark tree to nodes --------------------------------------------------------------------

def pair_rule(node_type: type, op: str):
    """A transformer callback building ``node_type(op, left, right)`` from a rule's first
    and last children (a ``pow`` has the operator token between its operands): a
    :class:`~dynsym.dsl.nodes.BinOp` or a :class:`~dynsym.dsl.nodes.Condition`."""
    @v_args(meta=True)
    def method(self, meta, children):
        return node_type(op, children[0], children[-1], span=self.span(meta))
    return method


def _present(values) -> tuple:
    """The optional values that were given (absent ones are ``None`` placeholders)."""
    return tuple(v for v in values if v is not None)


def _sign_kind(sign) -> str | None:
    """``"positive"`` for ``> 0``, ``"nonnegative"`` for ``>= 0``."""
    return None if sign is None else ("nonnegative" if ">=" in sign else "positive")


def _body_item_rule(key: str | None):
    """A transformer callback for one ``key value`` item of a body declaration."""
    def method(self, children):
        return (key, children[0])
    return method


class ExpressionRules:
    """The transformer callbacks that the DSL's and the LaTeX answers' grammars share:
    arithmetic, signs, component lists and the ``and``/``or`` of conditions (the class
    using them gives ``span(meta)``)."""

    add, sub, mul, div, pow = (pair_rule(ex.BinOp, o) for o in "+-*/^")
    both, either = pair_rule(ex.Condition, "and"), pair_rule(ex.Condition, "or")

    @v_args(meta=True)
    def components(self, meta, children):
        return ex.Components(tuple(children), span=self.span(meta))

    @v_args(meta=True)
    def neg(self, meta, children):
        return ex.Neg(children[0], span=self.span(meta))

    def pos(self, children):
        return children[0]


class _ToNodes(ExpressionRules, Transformer_NonRecursive):
    """Turn a lark tree into :mod:`syntax` / :mod:`nodes` values with file spans."""

    def __init__(self, source: Source, line_offset: int, limits: Limits):
        super().__init__(visit_tokens=False)
        self.source = source
        self.offset = line_offset
        self.limits = limits

    def span(self, item) -> Span | None:
        if isinstance(item, Token):
            return Span(self.source, item.line + self.offset, item.column,
                        item.end_line + self.offset, item.end_column)
        meta = item
        if getattr(meta, "empty", True):
            return None
        return Span(self.source, meta.line + self.offset, meta.column,
                    meta.end_line + self.offset, meta.end_column)

    def ident(self, token: Token | None) -> sx.Ident | None:
        return None if token is None else sx.Ident(str(token), self.span(token))

    def target(self, token) -> ex.Node:
        if isinstance(token, Token):
            if token.type == "PRIMED_NAME":
                name = str(token).rstrip("'")
                return ex.Primed(name, len(token) - len(name), span=self.span(token))
            return ex.Name(str(token), span=self.span(token))
        return token

    # expressions
    @v_args(meta=True)
    def number(self, meta, children):
        return self._number(children[0])

    @v_args(meta=True)
    def imaginary(self, meta, children):
        number = self._number(Token.new_borrow_pos("NUMBER", str(children[0])[:-1], children[0]))
        return ex.Imaginary(number.text, span=self.span(meta))

    def _number(self, token: Token) -> ex.Number:
        """A number node, refused beyond the digit and exponent limits."""
        text = str(token)
        mantissa, _, exponent = text.lower().partition("e")
        digits = len(mantissa.replace(".", "").lstrip("0"))
        if digits > self.limits.max_integer_digits:
            raise LimitError(Diagnostic(
                f"number has {digits} digits, more than the limit of "
                f"{self.limits.max_integer_digits}", self.span(token)))
        if exponent and abs(int(exponent)) > self.limits.max_decimal_exponent:
            raise LimitError(Diagnostic(
                f"number's exponent {exponent} is beyond the limit of "
                f"+-{self.limits.max_decimal_exponent}", self.span(token)))
        return ex.Number(text, span=self.span(token))

    @v_args(meta=True)
    def quantity(self, meta, children):
        return ex.Quantity(self._number(children[0]), children[1], span=self.span(meta))

    # units: the text in brackets, canonical, with every name checked against pint
    @v_args(meta=True)
    def unit(self, meta, children):
        (inner,) = children
        return ex.Unit(inner.text, inner.names, span=self.span(meta))

    def unit_name(self, children):
        (token,) = children
        name = ex.Name(str(token), span=self.span(token))
        from ..units.registry import is_unit, suggest     # (loaded by the first unit read)
        if not is_unit(name.ident):
            raise DslSyntaxError(Diagnostic(f"unknown unit '{name.ident}'", name.span,
                                            expected="a unit such as m, kg, s, N, ft, lbf, "
                                                     "slug, rad, deg",
                                            hint=suggest(name.ident)))
        return ex.Unit(name.ident, (name,))

    def unit_one(self, children):
        (token,) = children
        if str(token) != "1":
            raise DslSyntaxError(Diagnostic(f"a unit has no number {token}", self.span(token),
                                            expected="unit names, or 1 as in 1/s",
                                            hint="put the number before the brackets"))
        return ex.Unit("1")

    def unit_group(self, children):
        inner = children[0]
        return ex.Unit(f"({inner.text})" if _compound(inner) else inner.text, inner.names)

    def unit_mul(self, children):
        left, right = children
        return ex.Unit(f"{left.text}*{right.text}", left.names + right.names)

    def unit_div(self, children):
        left, right = children
        return ex.Unit(f"{left.text}/{right.text}", left.names + right.names)

    def unit_pow(self, children):
        base, _, exponent = children
        return ex.Unit(f"{base.text}^{exponent}", base.names)

    def unit_exponent(self, children):
        return str(children[0])

    def unit_negative_exponent(self, children):
        return "-" + str(children[0])

    @v_args(meta=True)
    def name(self, meta, children):
        return ex.Name(str(children[0]), span=self.span(meta))

    @v_args(meta=True)
    def primed(self, meta, children):
        return self.target(children[0])

    @v_args(meta=True)
    def attr(self, meta, children):
        return ex.Attr(str(children[0]), str(children[1]), span=self.span(meta))

    @v_args(meta=True)
    def call(self, meta, children):
        args = tuple(c for c in children[1:] if c is not None)
        return ex.Call(str(children[0]), args, span=self.span(meta))

    @v_args(meta=True)
    def cases(self, meta, children):
        return ex.Cases(children[0], span=self.span(meta))

    @v_args(meta=True)
    def cases_body(self, meta, children):
        *branches, otherwise = children
        if otherwise is None:
            return tuple(branches)
        return (*branches, ex.Case(otherwise, span=otherwise.span))

    @v_args(meta=True)
    def case(self, meta, children):
        return ex.Case(children[0], children[1], span=self.span(meta))

    @v_args(meta=True)
    def compare(self, meta, children):
        left, op, right = children
        if str(op) == "=":
            raise DslSyntaxError(Diagnostic("a condition compares with '==', not '='",
                                            self.span(op), hint="write a == b"))
        return ex.Condition(str(op), left, right, span=self.span(meta))

    # statements
    @v_args(meta=True)
    def constant(self, meta, children):
        name, unit, sign, value = children
        return sx.ConstantItem(self.ident(name), _sign_kind(sign), value, unit)

    def coordinate(self, children):
        name, unit, sign = children
        return self.ident(name), _sign_kind(sign), unit

    def function(self, children):
        name, unit = children
        return self.ident(name), None, unit

    @v_args(meta=True)
    def constants_decl(self, meta, children):
        return sx.ConstantsDecl(tuple(children), span=self.span(meta))

    @v_args(meta=True)
    def inputs_decl(self, meta, children):
        return sx.InputsDecl(tuple(children), span=self.span(meta))

    @v_args(meta=True)
    def coordinates_decl(self, meta, children):
        return sx.CoordinatesDecl(tuple(name for name, _, _ in children),
                                  tuple(sign for _, sign, _ in children),
                                  tuple(unit for _, _, unit in children), span=self.span(meta))

    @v_args(meta=True)
    def functions_decl(self, meta, children):
        return sx.FunctionsDecl(tuple(name for name, _, _ in children),
                                tuple(unit for _, _, unit in children), span=self.span(meta))

    @v_args(meta=True)
    def frame_decl(self, meta, children):
        name, definition, origin, speeds = children
        return sx.FrameDecl(self.ident(name), definition, self.ident(origin),
                            tuple(speeds or ()), span=self.span(meta))

    def speeds_clause(self, children):
        return [self.ident(c) for c in children]

    @v_args(meta=True)
    def point_decl(self, meta, children):
        name, definition = children
        return sx.PointDecl(self.ident(name), definition, span=self.span(meta))

    @v_args(meta=True)
    def vector_decl(self, meta, children):
        name, definition = children
        return sx.VectorDecl(self.ident(name), definition, span=self.span(meta))

    @v_args(meta=True)
    def assignment(self, meta, children):
        target, value = children
        return sx.Assignment(self.target(target), value, span=self.span(meta))

    @v_args(meta=True)
    def instant_decl(self, meta, children):
        name, *assignments = children
        return sx.InstantDecl(self.ident(name), tuple(a for a in assignments if a is not None),
                              span=self.span(meta))

    @v_args(meta=True)
    def in_clause(self, meta, children):
        return ("in", self.ident(children[0]), self.span(meta))

    @v_args(meta=True)
    def via_clause(self, meta, children):
        return ("via", self.ident(children[0]), self.ident(children[1]), self.span(meta))

    @v_args(meta=True)
    def at_clause(self, meta, children):
        return ("at", tuple(children), self.span(meta))

    def instant_ref(self, children):
        return sx.InstantRef(self.ident(children[0]))

    @v_args(meta=True)
    def find_stmt(self, meta, children):
        name, expr, *clauses = children
        found = {}
        for clause in clauses:
            if clause[0] in found:
                hint = ("join the values with commas: at theta = 0, theta' = 1"
                        if clause[0] == "at" else None)
                raise DslSyntaxError(Diagnostic(
                    f"a find takes one '{clause[0]}' clause", clause[-1], hint=hint))
            found[clause[0]] = clause
        in_clause, via_clause, at_clause = (found.get(k) for k in ("in", "via", "at"))
        return sx.FindStmt(
            self.ident(name), expr,
            in_clause[1] if in_clause else None,
            via_clause[1] if via_clause else None,
            via_clause[2] if via_clause else None,
            at_clause[1] if at_clause else (),
            span=self.span(meta))

    # masses, loads, constraints
    @v_args(meta=True)
    def particle_decl(self, meta, children):
        point, mass = children
        return sx.ParticleDecl(self.ident(point), mass, span=self.span(meta))

    @v_args(meta=True)
    def body_decl(self, meta, children):
        name, *items = children
        return sx.BodyDecl(self.ident(name), tuple(items), span=self.span(meta))

    body_frame, body_center, body_mass, body_inertia, body_more = (
        _body_item_rule(k) for k in ("frame", "center", "mass", "inertia", None))

    @v_args(meta=True)
    def gravity_decl(self, meta, children):
        return sx.GravityDecl(children[0], span=self.span(meta))

    @v_args(meta=True)
    def force_decl(self, meta, children):
        target, reaction, vector = children
        return sx.LoadDecl("force", self.ident(target), self.ident(reaction), vector,
                           span=self.span(meta))

    @v_args(meta=True)
    def torque_decl(self, meta, children):
        target, reaction, vector = children
        return sx.LoadDecl("torque", self.ident(target), self.ident(reaction), vector,
                           span=self.span(meta))

    @v_args(meta=True)
    def spring_decl(self, meta, children):
        a, b, *values = children
        return sx.ElementDecl("spring", self.ident(a), self.ident(b), _present(values),
                              span=self.span(meta))

    @v_args(meta=True)
    def damper_decl(self, meta, children):
        a, b, *values = children
        return sx.ElementDecl("damper", self.ident(a), self.ident(b), _present(values),
                              span=self.span(meta))

    @v_args(meta=True)
    def torsion_spring_decl(self, meta, children):
        a, b, *values = children
        return sx.ElementDecl("torsion_spring", self.ident(a), self.ident(b), _present(values),
                              span=self.span(meta))

    @v_args(meta=True)
    def drag_decl(self, meta, children):
        point, *values = children
        return sx.ElementDecl("drag", self.ident(point), None, _present(values),
                              span=self.span(meta))

    @v_args(meta=True)
    def potential_decl(self, meta, children):
        return sx.PotentialDecl(children[0], span=self.span(meta))

    @v_args(meta=True)
    def constraint_decl(self, meta, children):
        return sx.ConstraintDecl(tuple(children), span=self.span(meta))

    @v_args(meta=True)
    def rolls_decl(self, meta, children):
        wheel, ground, contact = (self.ident(c) for c in children)
        return sx.RollsDecl(wheel, ground, contact, span=self.span(meta))

    @v_args(meta=True)
    def initial_decl(self, meta, children):
        return sx.InitialDecl(tuple(children), span=self.span(meta))

    @v_args(meta=True)
    def impact_decl(self, meta, children):
        name, before, first, second, restitution, normal = children
        return sx.ImpactDecl(*(self.ident(i) for i in (name, before, first, second)),
                             restitution, normal, span=self.span(meta))

    @v_args(meta=True)
    def check_decl(self, meta, children):
        return sx.CheckDecl(self.ident(children[0]), children[1], span=self.span(meta))

    @v_args(meta=True)
    def units_decl(self, meta, children):
        return sx.UnitsDecl(self.ident(children[0]), span=self.span(meta))

    @v_args(meta=True)
    def eom_decl(self, meta, children):
        return sx.EomDecl(self.ident(children[0]), span=self.span(meta))

    @v_args(meta=True)
    def relation(self, meta, children):
        left, op, right = children
        return sx.Relation(str(op), left, right, span=self.span(meta))

    def where_clause(self, children):
        return ("where", tuple(children))

    @v_args(meta=True)
    def solve_stmt(self, meta, children):
        *rest, where = children
        relations = [c for c in rest if isinstance(c, sx.Relation)]
        heads = [c for c in rest if not isinstance(c, sx.Relation)]
        *unknowns, instant = heads
        return sx.SolveStmt(tuple(self.target(u) for u in unknowns), self.ident(instant),
                            tuple(relations), where[1] if where else (),
                            span=self.span(meta))


def _compound(unit: ex.Unit) -> bool:
    """True when the unit's text needs brackets as an operand (``m/s`` in ``(m/s)^2``)."""
    return any(c in unit.text for c in "*/^")


_CHAINS = {"add", "sub", "mul", "div", "unit_mul", "unit_div"}


def _check_depth(tree: Tree, source: Source, line: int, limits: Limits) -> None:
    """Refuse expressions nested deeper than the limit. A left-associative chain
    ``a + b + c + ...`` is flat: only right operands, arguments, signs and powers nest."""
    stack = [(tree, 0)]
    while stack:
        node, level = stack.pop()
        if level > limits.max_depth:
            meta = node.meta
            raise LimitError(Diagnostic(
                f"expression nested deeper than {limits.max_depth}",
                Span(source, meta.line + line - 1, meta.column, meta.line + line - 1,
                     meta.column + 1) if not meta.empty else Span(source, line, 1, line, 2)))
        children = [c for c in node.children if isinstance(c, Tree)]
        for index, child in enumerate(children):
            flat = node.data in _CHAINS and index == 0
            stack.append((child, level if flat else level + 1))


def _parse_chunk(chunk: _Chunk, start: str, source: Source, limits: Limits):
    text, line = chunk.text, chunk.line
    if len(text) > limits.max_statement_chars:
        raise LimitError(Diagnostic(
            f"statement is {len(text)} characters long, more than the limit of "
            f"{limits.max_statement_chars}", Span(source, line, 1, line, 2)))
    try:
        tree = _lark().parse(text, start=start)
    except UnexpectedInput as exc:
        raise DslSyntaxError(_syntax_diagnostic(exc, chunk, source, start == "expr")) from None
    _check_depth(tree, source, line, limits)
    try:
        return _ToNodes(source, line - 1, limits).transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, DynsymError):
            raise exc.orig_exc from None
        raise


def _end_of(chunk: _Chunk, source: Source) -> Span:
    """Just after the last character of code in the chunk."""
    lines = chunk.text.split("\n")
    for offset in range(len(lines) - 1, -1, -1):
        code = lines[offset].split("#", 1)[0].rstrip().rstrip("\\").rstrip()
        if code:
            row = chunk.line + offset
            return Span(source, row, len(code) + 1, row, len(code) + 2)
    return Span(source, chunk.line, 1, chunk.line, 2)


def _syntax_diagnostic(exc: UnexpectedInput, chunk: _Chunk, source: Source,
                       expression_only: bool) -> Diagnostic:
    text, line = chunk.text, chunk.line

    def describe(names):
        return _describe_terminals(names, expression_only)

    if isinstance(exc, UnexpectedCharacters):
        row, col = exc.line + line - 1, exc.column
        char = text[exc.pos_in_stream] if exc.pos_in_stream < len(text) else ""
        hint = None
        if char.isalpha() and not char.isascii():
            hint = "names use ASCII letters, digits and _ (write theta, not θ)"
        return Diagnostic(f"unexpected character {char!r}", Span(source, row, col, row, col + 1),
                          expected=describe(exc.allowed), hint=hint)
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        token = exc.token
        span = Span(source, token.line + line - 1, token.column,
                    token.end_line + line - 1, token.end_column)
        expected = set(exc.accepts or exc.expected)
        if token.type == "NAME" and {"FIND", "FRAME"} <= expected:
            close = difflib.get_close_matches(str(token), KEYWORDS, n=1)
            return Diagnostic(f"unknown statement '{token}'", span,
                              expected=describe(expected),
                              hint=f"did you mean '{close[0]}'?" if close else None)
        hint = None
        if token.type in ("NAME", "NUMBER", "PRIMED_NAME", "LPAR") and "STAR" in expected:
            hint = "an operator is missing here: write a*b for a product"
        elif token.type == "RELOP" and "RELOP" not in expected:
            hint = ("a comparison belongs in a condition: cases(a if x < 0, b otherwise), "
                    "a solve's where; an event (--stop-when) is an expression that crosses "
                    "zero, x - 1 for x = 1")
        elif token.type == "COMMA" and "RPAR" in expected:
            hint = ("parentheses group one expression: write a vector with unit vectors "
                    "(3*N.x + 4*N.y), or in an answer as its components in brackets, "
                    "[a, b, c]")
        return Diagnostic(f"unexpected '{token}'", span, expected=describe(expected),
                          hint=hint or _form_of(text, expression_only))
    if chunk.unclosed is not None:
        row, col, bracket = chunk.unclosed
        closer = ")" if bracket == "(" else "]"
        return Diagnostic(f"'{bracket}' is never closed", Span(source, row, col, row, col + 1),
                          expected=f"a matching '{closer}'")
    expected = getattr(exc, "expected", None) or getattr(exc, "accepts", None) or ()
    return Diagnostic("unexpected end of statement", _end_of(chunk, source),
                      expected=describe(expected) if expected else None,
                      hint=_form_of(text, expression_only))


def _form_of(text: str, expression_only: bool) -> str | None:
    """The form of the statement ``text`` starts with (:data:`statements.FORMS`), as a
    hint; ``None`` for an expression or an unknown keyword."""
    words = [] if expression_only else text.split(None, 1)
    form = FORMS.get(words[0]) if words else None
    return f"the statement's form: {form}" if form else None


def parse(text: str, name: str = "<string>", limits: Limits = DEFAULT_LIMITS
          ) -> tuple[sx.Statement, ...]:
    """Parse DSL text into statements, reporting every syntax error of the text at once.

    Parameters
    ----------
    text : str
        The DSL source.
    name : str
        The file name used in error messages.
    limits : Limits
        Bounds on size and nesting.

    Returns
    -------
    tuple of Statement

    Raises
    ------
    DslSyntaxError
        With one diagnostic per bad statement.

    Examples
    --------
    >>> parse("frame N\\nfrme A")
    Traceback (most recent call last):
    ...
    dynsym.errors.DslSyntaxError: <string>:2:1: error: unknown statement 'frme'; ...
    """
    parsed = parse_recovering(text, name, limits)
    if parsed.errors:
        raise parsed.error_class(parsed.errors)
    return parsed.statements


@dataclass(frozen=True)
class Parsed:
    """What parsing recovered: the good statements, the syntax errors, and the names the
    bad statements seem to declare (so that their uses are not reported again)."""

    statements: tuple[sx.Statement, ...]
    errors: tuple
    suspect_names: frozenset
    error_class: type = DslSyntaxError      # LimitError when only limits were exceeded


_DECLARING = ("constants", "inputs", "coordinates", "functions", "frame", "point", "vector",
              "instant", "body")
#: The statements that declare a list of names (the others declare the first name alone).
_LISTING = ("constants", "inputs", "coordinates", "functions")
_NAME = re.compile(r"\s*([A-Za-z_]\w*)")


def _declared_names(text: str) -> set[str]:
    """The names a statement that failed to parse declares: each item's of a list
    (``constants m = 2 [kgg], F = 3 [N*m]``: m and F, brackets and values skipped), else
    the first (``frame B = rotate(N, z, q``: B).

    Examples
    --------
    >>> sorted(_declared_names("constants m = 2 [kgg], F = f(1, 2), k > 0"))
    ['F', 'k', 'm']
    >>> sorted(_declared_names("instant S: x = (1, y = 2"))
    ['S']
    """
    keyword, rest = (text.split(None, 1) + [""])[:2]
    if keyword not in _DECLARING:
        return set()
    items, depth, start = [], 0, 0
    for i, char in enumerate(rest):
        depth += (char in "([{") - (char in ")]}")
        if char == "," and depth == 0:
            items.append(rest[start:i])
            start = i + 1
    items.append(rest[start:])
    named = (_NAME.match(item) for item in (items if keyword in _LISTING else items[:1]))
    return {match.group(1) for match in named if match}


def parse_recovering(text: str, name: str = "<string>", limits: Limits = DEFAULT_LIMITS
                     ) -> Parsed:
    """Parse what can be parsed; collect the errors of the rest."""
    source = Source(name, text)
    errors = ErrorCollector()
    if len(text) > limits.max_source_chars:
        raise LimitError(Diagnostic(f"input is {len(text)} characters long, more than the "
                                    f"limit of {limits.max_source_chars}",
                                    Span(source, 1, 1, 1, 2)))
    statements, suspects = [], set()
    for chunk in _split(source, limits, errors):
        try:
            statements.append(_parse_chunk(chunk, "statement", source, limits))
        except (DslSyntaxError, LimitError) as exc:
            errors.extend(exc)
            suspects |= _declared_names(chunk.text)
    try:
        errors.raise_if_any(DslSyntaxError)
    except DynsymError as exc:
        return Parsed(tuple(statements), exc.diagnostics, frozenset(suspects), type(exc))
    return Parsed(tuple(statements), (), frozenset(suspects))


def parse_expression(text: str, name: str = "<expression>", limits: Limits = DEFAULT_LIMITS
                     ) -> ex.Node:
    """Parse one expression (a student's answer, a query typed in a notebook).

    Examples
    --------
    >>> parse_expression("cross(A.x, v)")
    Call(func='cross', args=(Attr(frame='A', axis='x'), Name(ident='v')))
    """
    source = Source(name, text)
    if len(text) > limits.max_source_chars or len(text) > limits.max_statement_chars:
        raise LimitError(Diagnostic(f"expression is {len(text)} characters long, more than "
                                    f"the limit of {limits.max_statement_chars}"))
    errors = ErrorCollector()
    chunks = _split(source, limits, errors)     # bracket-depth check
    errors.raise_if_any(LimitError)
    unclosed = next((c.unclosed for c in chunks if c.unclosed), None)
    return _parse_chunk(_Chunk(text, 1, unclosed), "expr", source, limits)
