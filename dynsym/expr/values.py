"""Typed values an expression evaluates to.

The evaluator works on :class:`Value` pairs of a :class:`Kind` and the data: a sympy
expression for a scalar, a :class:`~dynsym.model.vector.Vector` for a vector, a name for a
frame or point, a :class:`Location` for ``point + vector``. In checking mode the data is
``None``: only kinds flow, so a file's queries can be checked without computing anything.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import sympy as sp

from ..model.vector import Vector

#: The scalar functions of the DSL by name (``sin(x)``, ...), as sympy functions.
SCALAR_FUNCTIONS = {
    "sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin,
    "acos": sp.acos, "atan": sp.atan, "exp": sp.exp, "log": sp.log, "abs": sp.Abs,
    "sec": sp.sec, "csc": sp.csc, "cot": sp.cot, "sinh": sp.sinh, "cosh": sp.cosh,
    "tanh": sp.tanh, "sign": sp.sign,
}


class Kind(Enum):
    SCALAR = "a scalar"
    VECTOR = "a vector"
    FRAME = "a frame"
    POINT = "a point"
    BODY = "a body"
    INSTANT = "an instant"
    MATRIX = "a matrix"
    LOCATION = "a point plus a vector"


@dataclass(frozen=True)
class Answer:
    """A value and the steps that produced it (:class:`~dynsym.trace.Step`), as a
    function's implementation returns it: the evaluator keeps the steps with the value."""

    value: object
    steps: tuple = ()


@dataclass(frozen=True)
class Location:
    """``point + offset``: how a new point is placed."""

    point: str
    offset: Vector


@dataclass(frozen=True)
class Value:
    """A typed value, with how the closed-form answers in it were found: their ``steps``
    (:class:`~dynsym.trace.Step`) and ``results``, the calls that gave them with their
    values, ``((call node, value), ...)``."""

    kind: Kind
    data: object = None
    steps: tuple = ()
    results: tuple = ()


def carried(values) -> dict:
    """The steps and results of ``values``, in order and each once: what a value computed
    from them carries on (``Value(kind, data, **carried(operands))``).

    Examples
    --------
    >>> a, b = Value(Kind.SCALAR, 1, ("s1",)), Value(Kind.SCALAR, 2, ("s1", "s2"))
    >>> carried((a, b))
    {'steps': ('s1', 's2'), 'results': ()}
    """
    return {"steps": tuple(dict.fromkeys(s for v in values for s in v.steps)),
            "results": tuple(dict.fromkeys(r for v in values for r in v.results))}


#: (operator, left kind, right kind) -> result kind.
OPERATIONS = {
    ("+", Kind.SCALAR, Kind.SCALAR): Kind.SCALAR,
    ("-", Kind.SCALAR, Kind.SCALAR): Kind.SCALAR,
    ("*", Kind.SCALAR, Kind.SCALAR): Kind.SCALAR,
    ("/", Kind.SCALAR, Kind.SCALAR): Kind.SCALAR,
    ("^", Kind.SCALAR, Kind.SCALAR): Kind.SCALAR,
    ("+", Kind.VECTOR, Kind.VECTOR): Kind.VECTOR,
    ("-", Kind.VECTOR, Kind.VECTOR): Kind.VECTOR,
    ("*", Kind.SCALAR, Kind.VECTOR): Kind.VECTOR,
    ("*", Kind.VECTOR, Kind.SCALAR): Kind.VECTOR,
    ("/", Kind.VECTOR, Kind.SCALAR): Kind.VECTOR,
    ("+", Kind.POINT, Kind.VECTOR): Kind.LOCATION,
    ("-", Kind.POINT, Kind.VECTOR): Kind.LOCATION,
    ("+", Kind.LOCATION, Kind.VECTOR): Kind.LOCATION,
    ("-", Kind.LOCATION, Kind.VECTOR): Kind.LOCATION,
    ("-", Kind.POINT, Kind.POINT): Kind.VECTOR,
    ("+", Kind.MATRIX, Kind.MATRIX): Kind.MATRIX,
    ("-", Kind.MATRIX, Kind.MATRIX): Kind.MATRIX,
    ("*", Kind.SCALAR, Kind.MATRIX): Kind.MATRIX,
    ("*", Kind.MATRIX, Kind.SCALAR): Kind.MATRIX,
    ("/", Kind.MATRIX, Kind.SCALAR): Kind.MATRIX,
}

#: Advice for operations that are not in the table.
OPERATION_HINTS = {
    ("*", Kind.VECTOR, Kind.VECTOR): "use dot(u, v) or cross(u, v) to multiply vectors",
    ("/", Kind.SCALAR, Kind.VECTOR): "a vector cannot be a divisor",
    ("/", Kind.VECTOR, Kind.VECTOR): "a vector cannot be a divisor",
    ("+", Kind.SCALAR, Kind.VECTOR): "a scalar and a vector cannot be added",
    ("+", Kind.VECTOR, Kind.SCALAR): "a scalar and a vector cannot be added",
    ("-", Kind.SCALAR, Kind.VECTOR): "a scalar and a vector cannot be subtracted",
    ("-", Kind.VECTOR, Kind.SCALAR): "a scalar and a vector cannot be subtracted",
    ("+", Kind.POINT, Kind.POINT): "P - Q is the position of P from Q; points do not add",
}
