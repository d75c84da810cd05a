"""The state of a model as plain symbols, and time derivatives by the chain rule.

Equations of motion are derived on frozen symbols: each coordinate ``q(t)`` becomes ``q``,
its rate ``q'`` becomes ``u`` and its acceleration ``q''`` becomes ``a``. A time derivative
is then ``dg/dt = sum(dg/dq u + dg/du a) + dg/dt|explicit``, which is fast and keeps the
expressions in the model's own terms (prescribed functions of time stay functions of t).

Examples
--------
>>> import sympy as sp, dynsym
>>> m = dynsym.parse("coordinates x\\nframe N")
>>> s = State.of(m)
>>> x, = m.generalized_coordinates
>>> s.thaw(s.dt(s.freeze(sp.sin(x))))
cos(x(t))*Derivative(x(t), t)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..model.model import Model
from ..model.symbols import derivative, t


@dataclass(frozen=True)
class State:
    """Frozen symbols ``q``, ``u = q'``, ``a = q''`` for a model's coordinates."""

    coordinates: tuple
    q: tuple
    u: tuple
    a: tuple
    rules: tuple = ()              # known derivatives of auxiliary functions of time

    @staticmethod
    def of(model: Model) -> "State":
        coords = model.generalized_coordinates
        names = [str(c.func) for c in coords]
        return State(
            coords,
            tuple(sp.Dummy(n, real=True) for n in names),
            tuple(sp.Dummy(n + "'", real=True) for n in names),
            tuple(sp.Dummy(n + "''", real=True) for n in names),
            tuple(model.derivative_rules.items()))

    @property
    def _forward(self) -> dict:
        table = {}
        for c, q, u, a in zip(self.coordinates, self.q, self.u, self.a):
            table[derivative(c, 2)] = a
            table[derivative(c, 1)] = u
            table[c] = q
        return table

    def freeze(self, expr) -> sp.Expr:
        """``q(t), q', q''`` to ``q, u, a`` (whole derivatives are matched first)."""
        return sp.sympify(expr).xreplace(self._forward)

    def thaw(self, expr) -> sp.Expr:
        """Back to functions of time."""
        return sp.sympify(expr).xreplace({v: k for k, v in self._forward.items()})

    def dt(self, expr, accelerations: bool = True) -> sp.Expr:
        """Total time derivative of a frozen expression (``a`` may not occur in it).

        With ``accelerations=False`` the terms in ``a`` are left out: for ``v`` linear in
        the rates this is the part of ``v'`` that the accelerations do not multiply.
        """
        expr = sp.sympify(expr)
        total = sp.diff(expr, t)
        if self.rules:
            total = self.freeze(total.xreplace(dict(self.rules)))
        symbols = expr.free_symbols
        for q, u, a in zip(self.q, self.u, self.a):
            if q in symbols:
                total += sp.diff(expr, q) * u
            if accelerations and u in symbols:
                total += sp.diff(expr, u) * a
        return total

    def dt_rest(self, expr) -> sp.Expr:
        """``dt(expr)`` without its acceleration terms."""
        return self.dt(expr, accelerations=False)

    def jacobian(self, components, wrt) -> sp.Matrix:
        """``d components / d wrt`` as a matrix (rows: components)."""
        return sp.Matrix(list(components)).jacobian(list(wrt))
