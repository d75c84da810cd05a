"""An answer's nodes to sympy values shaped like its target.

Answers are evaluated by the model's own :class:`~dynsym.expr.evaluate.Evaluator` (so only
declared names exist), then brought to the target's form: a vector written with any
declared frame's unit vectors is expressed in the target's basis; a component list is taken
in that basis; an equation ``lhs = rhs`` becomes ``lhs - rhs`` (``= 0``); an answer in
numbers alone is in the unit the result is shown in (``6`` for ``x [in]`` in a US file is
6 inches; ``6 [in]`` or ``0.5 [ft]`` say so). Finally the target's instant is substituted,
as it was for the reference.

Examples
--------
>>> from dynsym import parse
>>> from dynsym.check import reading, reference
>>> model = parse("coordinates theta\\nframe N\\nframe A = rotate(N, z, theta)\\n"
...               "find w = angvel(A, N) in A")
>>> w = reference.reference(model)["w"]
>>> given(reading.read("theta'*N.z"), w, model)
(0, 0, Derivative(theta(t), t))
"""

from __future__ import annotations

from dataclasses import fields, replace

from ..dsl import nodes as ex
from ..expr.dimensions import is_plain
from ..expr.evaluate import Evaluator
from ..expr.values import Kind
from ..model.model import Model
from ..expr.instant import at_instant
from ..queries.functions import ANSWER_FUNCTIONS
from .reading import Reading
from .reference import Target


class WrongShape(Exception):
    """The answer is not the kind of value asked for (a scalar for a vector, ...)."""


def resolved(node: ex.Node, model: Model) -> ex.Node:
    """``node`` with LaTeX-style subscripted names that the model does not declare
    (``N_x``, also under a rate: ``\\ddot{q_{2}}``) replaced by the declared name without
    the underscore (``Nx``, ``q2''``), and ``e^x`` read as ``exp(x)`` when the model declares
    no ``e``."""
    if isinstance(node, (ex.Name, ex.Primed)):
        if model.kind_of(node.ident) is None and "_" in node.ident:
            joined = node.ident.replace("_", "")
            if model.kind_of(joined) is not None:
                return replace(node, ident=joined)
        return node
    if isinstance(node, ex.BinOp) and node.op == "^" and node.left == ex.Name("e") \
            and model.kind_of("e") is None:
        return ex.Call("exp", (resolved(node.right, model),), span=node.span)
    changes = {}
    for f in fields(node):
        value = getattr(node, f.name)
        if isinstance(value, ex.Node):
            changes[f.name] = resolved(value, model)
        elif isinstance(value, tuple) and value and isinstance(value[0], ex.Node):
            changes[f.name] = tuple(resolved(v, model) for v in value)
    return replace(node, **changes) if changes else node


def _scalars(ev: Evaluator, node: ex.Node, target: Target) -> tuple:
    """The entries of a component list (nested lists for a matrix, row by row)."""
    if target.kind == "matrix":
        rows = [item.items if isinstance(item, ex.Components) else (item,)
                for item in node.items]
        if (len(rows), len(rows[0])) != target.shape or any(len(r) != len(rows[0])
                                                            for r in rows):
            raise WrongShape(f"expected {target.description}")
        return tuple(ev.scalar(e) for row in rows for e in row)
    if target.kind != "vector":
        raise WrongShape(f"a component list was given; expected {target.description}")
    if len(node.items) != 3:
        raise WrongShape(f"{len(node.items)} components were given; expected 3")
    return tuple(ev.scalar(item) for item in node.items)


def _value(ev: Evaluator, node: ex.Node, target: Target) -> tuple:
    if isinstance(node, ex.Components):
        return _scalars(ev, node, target)
    value = ev.evaluate(node)
    if target.kind == "vector":
        if value.kind is not Kind.VECTOR:
            raise WrongShape(f"{value.kind.value} was given; expected {target.description}")
        return ev.model.kinematics.express(value.data, target.frame)
    if value.kind is not Kind.SCALAR:
        raise WrongShape(f"{value.kind.value} was given; expected {target.description}")
    if len(target.values) != 1:       # one entry of a matrix is not the matrix
        raise WrongShape(f"a scalar was given; expected {target.description}")
    return (value.data,)


def given(reading: Reading, target: Target, model: Model) -> tuple:
    """The answer's values, aligned with ``target.values``.

    Raises
    ------
    WrongShape
        The answer is the wrong kind of value (a wrong answer, with this message).
    DynsymError
        The answer uses undeclared names or impossible operations (with its place).
    """
    if reading.is_equation and target.kind != "equation":
        raise WrongShape(f"an equation was given; expected {target.description}")
    ev = Evaluator(model, functions=ANSWER_FUNCTIONS, imaginary=True, answer=True)
    left = _value(ev, resolved(reading.left, model), target)
    if reading.is_equation:
        right = _value(ev, resolved(reading.right, model), target)
        left = tuple(a - b for a, b in zip(left, right))
    if target.scale != 1 and all(is_plain(node) for node in reading.nodes):
        left = tuple(v * target.scale for v in left)     # numbers in the unit shown
    values, known = dict(target.at), model.given_values
    return tuple(at_instant(v, values, known) for v in left)
