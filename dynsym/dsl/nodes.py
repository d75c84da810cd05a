"""Expression trees: what an expression says, before it is evaluated against a model.

The DSL parser turns expression text into these frozen nodes; :mod:`dynsym.expr.evaluate`
turns a node into a sympy scalar or a :class:`~dynsym.kinematics.vector.Vector` using a
model. Queries (``find``) keep their node so they can be evaluated later, printed back
(:func:`unparse`) and, for homework checking, compared. Every node carries the
:class:`~dynsym.errors.Span` it came from, so errors point at the right column.

Examples
--------
>>> n = Call("vel", (Name("P"), Name("N")))
>>> unparse(n)
'vel(P, N)'
>>> unparse(BinOp("*", Number("2"), BinOp("+", Name("a"), Name("b"))))
'2*(a + b)'
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import Span


@dataclass(frozen=True)
class Node:
    """Base of all expression nodes."""

    span: Span | None = field(default=None, kw_only=True, compare=False, repr=False)


@dataclass(frozen=True)
class Number(Node):
    """A numeric literal, kept as its text (``"2"``, ``"0.5"``, ``"1e-3"``)."""

    text: str


@dataclass(frozen=True)
class Imaginary(Node):
    """An imaginary literal, ``2.5j``, kept as the text of its real factor (``"2.5"``):
    how results print the imaginary unit (``1j``), read back in answers."""

    text: str


@dataclass(frozen=True)
class Name(Node):
    """A bare identifier: a constant, coordinate, frame, point, vector, ``t`` or ``pi``."""

    ident: str


@dataclass(frozen=True)
class Primed(Node):
    """A time derivative written with primes: ``theta''`` has ``order == 2``."""

    ident: str
    order: int


@dataclass(frozen=True)
class Attr(Node):
    """A frame's unit vector, ``A.x``."""

    frame: str
    axis: str


@dataclass(frozen=True)
class Call(Node):
    """A function application, ``vel(P, N)`` or ``sin(theta)``."""

    func: str
    args: tuple[Node, ...]


@dataclass(frozen=True)
class BinOp(Node):
    """``left op right`` with ``op`` one of ``+ - * / ^``."""

    op: str
    left: Node
    right: Node


@dataclass(frozen=True)
class Neg(Node):
    """Unary minus."""

    operand: Node


@dataclass(frozen=True)
class Components(Node):
    """A component list ``[c1, c2, c3]`` (in a basis the context supplies)."""

    items: tuple[Node, ...]


@dataclass(frozen=True)
class Condition(Node):
    """A condition: the comparison ``left op right`` with ``op`` one of
    ``< <= > >= == !=``, or two conditions joined by ``op`` ``and`` or ``or``."""

    op: str
    left: Node
    right: Node

    @property
    def is_logic(self) -> bool:
        return self.op in ("and", "or")


@dataclass(frozen=True)
class Case(Node):
    """One branch of a piecewise value: ``value if condition`` (``condition`` ``None``:
    ``value otherwise``)."""

    value: Node
    condition: Node | None = None


@dataclass(frozen=True)
class Cases(Node):
    """A piecewise value ``cases(a if c1, b if c2, d otherwise)``: the first branch whose
    condition holds."""

    branches: tuple[Case, ...]


@dataclass(frozen=True)
class Unit(Node):
    """A unit in brackets, ``[m/s^2]``: ``text`` as written canonically, ``names`` the
    unit names with their places (checked against pint's registry when the file is
    built)."""

    text: str
    names: tuple[Name, ...] = ()


@dataclass(frozen=True)
class Quantity(Node):
    """A number with a unit, ``32.2 [ft/s^2]``: evaluated in SI."""

    number: Number
    unit: Unit


_PRECEDENCE = {"or": -2, "and": -1, "+": 1, "-": 1, "*": 2, "/": 2, "neg": 3, "^": 4}

#: Left-associative operators: a chain of them is flat, walked without recursion.
CHAIN_OPS = frozenset("+-*/")


def unparse(node: Node) -> str:
    """Print a node back as canonical DSL text (minimal parentheses, ``", "`` separators).

    Examples
    --------
    >>> unparse(Neg(BinOp("^", Name("x"), Number("2"))))
    '-x^2'
    >>> unparse(BinOp("-", Name("a"), BinOp("-", Name("b"), Name("c"))))
    'a - (b - c)'
    """
    return _unparse(node, 0)


def _unparse(node: Node, context: int) -> str:
    if isinstance(node, Number):
        return node.text
    if isinstance(node, Imaginary):
        return node.text + "j"
    if isinstance(node, Name):
        return node.ident
    if isinstance(node, Quantity):
        return f"{node.number.text} [{node.unit.text}]"
    if isinstance(node, Primed):
        return node.ident + "'" * node.order
    if isinstance(node, Attr):
        return f"{node.frame}.{node.axis}"
    if isinstance(node, Call):
        return f"{node.func}({', '.join(_unparse(a, 0) for a in node.args)})"
    if isinstance(node, Components):
        return f"[{', '.join(_unparse(a, 0) for a in node.items)}]"
    if isinstance(node, Cases):
        return f"cases({', '.join(_unparse(b, 0) for b in node.branches)})"
    if isinstance(node, Case):
        if node.condition is None:
            return f"{_unparse(node.value, 0)} otherwise"
        return f"{_unparse(node.value, 0)} if {_unparse(node.condition, _PRECEDENCE['or'])}"
    if isinstance(node, Condition) and not node.is_logic:
        return f"{_unparse(node.left, 0)} {node.op} {_unparse(node.right, 0)}"
    if isinstance(node, Condition):
        prec = _PRECEDENCE[node.op]
        text = f"{_unparse(node.left, prec)} {node.op} {_unparse(node.right, prec + 1)}"
        return f"({text})" if context > prec else text
    if isinstance(node, Neg):
        text = "-" + _unparse(node.operand, _PRECEDENCE["neg"])
        return f"({text})" if context > _PRECEDENCE["neg"] else text
    if isinstance(node, BinOp) and node.op in CHAIN_OPS:
        spine = [node]
        while isinstance(spine[-1].left, BinOp) and spine[-1].left.op in CHAIN_OPS:
            spine.append(spine[-1].left)
        bottom = spine[-1]
        text = _unparse(bottom.left, _PRECEDENCE[bottom.op])
        inner = None                      # precedence of the text built so far, if a chain
        for step in reversed(spine):
            prec = _PRECEDENCE[step.op]
            if inner is not None and inner < prec:
                text = f"({text})"
            sep = f" {step.op} " if prec == 1 else step.op
            text = f"{text}{sep}{_unparse(step.right, prec + 1)}"
            inner = prec
        return f"({text})" if context > inner else text
    if isinstance(node, BinOp):           # "^", right associative
        prec = _PRECEDENCE["^"]
        text = f"{_unparse(node.left, prec + 1)}^{_unparse(node.right, prec)}"
        return f"({text})" if context > prec else text
    raise TypeError(f"not an expression node: {node!r}")


#: The nodes directly below a node of each type, in text order.
_CHILDREN = {
    Call: lambda n: n.args,
    Components: lambda n: n.items,
    BinOp: lambda n: (n.left, n.right),
    Neg: lambda n: (n.operand,),
    Cases: lambda n: n.branches,
    Case: lambda n: (n.value,) if n.condition is None else (n.value, n.condition),
    Condition: lambda n: (n.left, n.right),
}


def children(node: Node) -> tuple[Node, ...]:
    """The nodes directly below ``node``, in text order.

    Examples
    --------
    >>> children(BinOp("+", Name("a"), Name("b")))
    (Name(ident='a'), Name(ident='b'))
    """
    below = _CHILDREN.get(type(node))
    return tuple(below(node)) if below is not None else ()


def walk(node: Node):
    """Yield ``node`` and all nodes below it, parents first."""
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(reversed(children(current)))
