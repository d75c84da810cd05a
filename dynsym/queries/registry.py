"""The shape of the DSL's function table: one entry per function, with its overloads.

An entry lists the argument kinds each overload accepts and the kind of its result, so
that the same table serves type checking (errors at build time, with columns) and
evaluation (:class:`~dynsym.expr.evaluate.Evaluator` calls ``impl``). Each module of
adapters fills its own table with :func:`registrar`; :mod:`dynsym.queries.functions`
joins them.

Examples
--------
>>> from dynsym.expr.values import Kind
>>> table = {}
>>> register = registrar(table)
>>> @register("double", [((Kind.SCALAR,), Kind.SCALAR)], "double(x): 2 x", "scalar")
... def _double(k, args):
...     return 2 * args[0]
>>> table["double"].impl(None, [3]), table["double"].group
(6, 'scalar')
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from ..expr.evaluate import CallError
from ..expr.values import Kind


@dataclass(frozen=True)
class Function:
    """One function of the DSL: its overloads ``((argument kinds, result kind), ...)``,
    its implementation ``impl(kinematics, argument values)``, its one-line ``doc`` and
    the ``group`` it is listed under."""

    name: str
    signatures: tuple[tuple[tuple[Kind, ...], Kind], ...]
    impl: Callable
    doc: str
    group: str


def registrar(table: dict) -> Callable:
    """A decorator factory ``register(name, signatures, doc, group)`` that enters the
    decorated implementation in ``table``."""
    def register(name, signatures, doc, group):
        def decorate(impl):
            table[name] = Function(name, tuple(signatures), impl, doc, group)
            return impl
        return decorate
    return register


def count_argument(value, what: str = "the order of a derivative") -> int:
    """A whole-number argument from 1 to 10 (the order of a derivative, a harmonic's or a
    frequency's index: ``what``, named in the error), else a
    :class:`~dynsym.expr.evaluate.CallError`.

    Examples
    --------
    >>> count_argument(sp.Integer(2))
    2
    >>> count_argument(sp.Integer(0), "the index k of frequency(S, k)")
    Traceback (most recent call last):
    ...
    dynsym.expr.evaluate.CallError: the index k of frequency(S, k) must be a whole number from 1 to 10
    """
    if not (isinstance(value, sp.Integer) and 1 <= value <= 10):
        raise CallError(f"{what} must be a whole number from 1 to 10")
    return int(value)
