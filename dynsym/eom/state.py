"""The state of a model as plain symbols, and the algebra equations of motion are built in.

Equations of motion are derived on frozen symbols: each coordinate ``q(t)`` becomes the
symbol ``q``, its rate ``q'`` becomes ``q'`` and its acceleration ``q''`` becomes ``q''``
(names no DSL identifier can take). A time derivative is then
``dg/dt = sum(dg/dq q' + dg/dq' q'') + dg/dt|explicit`` by the chain rule, which is fast and
keeps prescribed functions of time as functions of t.

The arithmetic runs in symengine (a C++ core with sympy-compatible objects) whenever every
function in the model is one symengine differentiates exactly (sin, cos, exp, ...); sympy
is the fallback (symengine treats the derivative of, e.g., Heaviside as zero). Results are
converted back to the model's sympy objects.

Examples
--------
>>> import sympy as sp, dynsym
>>> m = dynsym.parse("coordinates x\\nframe N")
>>> s = State.of(m)
>>> x, = m.generalized_coordinates
>>> s.back(s.dt_rest(s.convert(sp.sin(x))))
cos(x(t))*Derivative(x(t), t)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import sympy as sp
import symengine as se

from ..model.model import Model
from ..model.symbols import derivative, is_time_function, t

#: Functions whose derivatives symengine computes exactly.
SYMENGINE_SAFE = (sp.sin, sp.cos, sp.tan, sp.cot, sp.sec, sp.csc, sp.exp, sp.log, sp.asin,
                  sp.acos, sp.atan, sp.atan2, sp.sinh, sp.cosh, sp.tanh)


class _Sympy:
    """The sympy side of the algebra (the fallback)."""

    Matrix = staticmethod(sp.Matrix)
    zeros = staticmethod(sp.zeros)
    sympify = staticmethod(sp.sympify)

    @staticmethod
    def jacobian(matrix, symbols):
        return matrix.jacobian(list(symbols))

    @staticmethod
    def vstack(top, bottom):
        return sp.Matrix.vstack(top, bottom)

    @staticmethod
    def hstack(left, right):
        return sp.Matrix.hstack(left, right)


class _Symengine:
    """The symengine side of the algebra."""

    Matrix = staticmethod(se.Matrix)
    zeros = staticmethod(se.zeros)
    sympify = staticmethod(se.sympify)

    @staticmethod
    def jacobian(matrix, symbols):
        return matrix.jacobian(se.Matrix(list(symbols)))

    @staticmethod
    def vstack(top, bottom):
        return top.col_join(bottom)

    @staticmethod
    def hstack(left, right):
        return left.row_join(right)


class NeedsSympy(Exception):
    """An expression has a function symengine does not differentiate exactly."""


def _check_safe(expr) -> None:
    for func in expr.atoms(sp.Function):
        if not (is_time_function(func) or isinstance(func, SYMENGINE_SAFE)):
            raise NeedsSympy(type(func).__name__)


def _symengine_safe(model: Model) -> bool:
    """True when every function applied anywhere in the model is in SYMENGINE_SAFE."""
    exprs = [c.value for c in model.constants if c.value is not None]
    for frame in model.frames:
        for step in frame.steps:
            exprs.extend(sp.sympify(v) for v in vars(step).values()
                         if isinstance(v, (sp.Basic, tuple)))
    for point in model.points:
        exprs.extend(c for _, comps in point.offset.parts for c in comps)
    for load in model.loads:
        for value in vars(load).values():
            if isinstance(value, sp.Basic):
                exprs.append(value)
            elif hasattr(value, "parts"):
                exprs.extend(c for _, comps in value.parts for c in comps)
    exprs.extend(c.residual for c in model.constraints)
    exprs.extend(m.mass for m in model.masses)
    for expr in exprs:
        for func in sp.sympify(expr).atoms(sp.Function):
            if not (is_time_function(func) or isinstance(func, SYMENGINE_SAFE)):
                return False
    return True


@dataclass(frozen=True)
class State:
    """Frozen symbols ``q``, ``u = q'``, ``a = q''`` for a model's coordinates, and the
    algebra (symengine or sympy) the equations are built in."""

    coordinates: tuple
    q: tuple
    u: tuple
    a: tuple
    rules: tuple = ()              # known derivatives of auxiliary functions of time
    names: tuple = field(default=(), repr=False)   # (plain name, model object) pairs
    fast: bool = True

    @staticmethod
    def of(model: Model, fast: bool | None = None) -> "State":
        coords = model.generalized_coordinates
        names = [str(c.func) for c in coords]
        q = tuple(sp.Symbol(n, real=True) for n in names)
        u = tuple(sp.Symbol(n + "'", real=True) for n in names)
        a = tuple(sp.Symbol(n + "''", real=True) for n in names)
        table = [(n, c) for n, c in zip(names, coords)]
        table += [(n + "'", derivative(c, 1)) for n, c in zip(names, coords)]
        table += [(n + "''", derivative(c, 2)) for n, c in zip(names, coords)]
        table += [(c.name, c.symbol) for c in model.constants]
        table += [(f.name, f.function) for f in model.functions]
        table += [(str(f.func), f) for f in model.derivative_rules if is_time_function(f)]
        table.append(("t", t))
        if fast is None:
            fast = _symengine_safe(model)
        return State(coords, q, u, a, tuple(model.derivative_rules.items()), tuple(table),
                     fast)

    # ---- the algebra ------------------------------------------------------------------
    @property
    def algebra(self):
        return _Symengine if self.fast else _Sympy

    @functools.cached_property
    def _symbols(self):
        """``(q, u, a, t)`` in the algebra's own objects."""
        convert = self.algebra.sympify
        return (tuple(convert(x) for x in self.q), tuple(convert(x) for x in self.u),
                tuple(convert(x) for x in self.a), convert(t))

    @property
    def qs(self):
        return self._symbols[0]

    @property
    def us(self):
        return self._symbols[1]

    @property
    def accs(self):
        return self._symbols[2]

    @functools.cached_property
    def _forward(self) -> dict:
        table = {}
        for c, q, u, a in zip(self.coordinates, self.q, self.u, self.a):
            table[derivative(c, 2)] = a
            table[derivative(c, 1)] = u
            table[c] = q
        return table

    @functools.cached_property
    def _backward(self) -> dict:
        """Plain sympy objects (as conversion back from symengine produces them) to the
        model's: names carry no assumptions there."""
        plain_t = sp.Symbol("t")
        table = {}
        for name, obj in self.names:
            if is_time_function(obj):
                table[sp.Function(name)(plain_t)] = obj
            elif isinstance(obj, sp.Derivative):
                continue            # rebuilt from the function and t
            else:
                table[sp.Symbol(name)] = obj
        return table

    # ---- sympy <-> algebra --------------------------------------------------------------
    def freeze(self, expr) -> sp.Expr:
        """``q(t), q', q''`` to ``q, q', q''`` symbols (whole derivatives matched first)."""
        return sp.sympify(expr).xreplace(self._forward)

    def thaw(self, expr) -> sp.Expr:
        """Back to functions of time (from frozen sympy)."""
        return sp.sympify(expr).xreplace({v: k for k, v in self._forward.items()})

    def convert(self, expr):
        """A model expression, frozen, in the algebra.

        Raises
        ------
        NeedsSympy
            In the symengine algebra, for a function it does not differentiate exactly
            (the derivation is then redone in sympy).
        """
        frozen = self.freeze(expr)
        if self.fast:
            _check_safe(frozen)
        return self.algebra.sympify(frozen)

    def vector(self, components):
        """A column of model expressions, frozen, in the algebra."""
        return self.algebra.Matrix([self.convert(c) for c in components])

    def back(self, expr) -> sp.Expr:
        """An algebra expression as the model's sympy, thawed to functions of time."""
        if not self.fast:
            return self.thaw(expr)
        plain = sp.sympify(expr)
        thawed = plain.xreplace(self._backward)
        return thawed.xreplace(self._forward_plain)

    @functools.cached_property
    def _forward_plain(self) -> dict:
        """Frozen plain symbols (after conversion back) to functions of time."""
        table = {}
        for c, q, u, a in zip(self.coordinates, self.q, self.u, self.a):
            table[sp.Symbol(a.name)] = derivative(c, 2)
            table[sp.Symbol(u.name)] = derivative(c, 1)
            table[sp.Symbol(q.name)] = c
        return table

    def back_matrix(self, matrix) -> sp.ImmutableMatrix:
        rows = [[self.back(e) for e in row] for row in matrix.tolist()]
        return sp.ImmutableMatrix(rows)

    # ---- calculus in the algebra ----------------------------------------------------------
    def dt(self, expr, accelerations: bool = True):
        """Total time derivative (``a`` may not occur in ``expr``). With
        ``accelerations=False`` the terms in ``a`` are left out: for ``v`` linear in the
        rates this is the part of ``v'`` that the accelerations do not multiply."""
        q, u, a, time = self._symbols
        total = expr.diff(time)
        if self.rules:
            total = self.convert(self.back(total).xreplace(dict(self.rules)))
        symbols = expr.free_symbols
        for qi, ui, ai in zip(q, u, a):
            if qi in symbols:
                total += expr.diff(qi) * ui
            if accelerations and ui in symbols:
                total += expr.diff(ui) * ai
        return total

    def dt_rest(self, expr):
        """``dt(expr)`` without its acceleration terms."""
        return self.dt(expr, accelerations=False)

    def jacobian(self, matrix, symbols):
        return self.algebra.jacobian(matrix, symbols)

    def zeros(self, rows: int, cols: int = 1):
        return self.algebra.zeros(rows, cols)
