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
from sympy.core.function import AppliedUndef
from sympy.core.sorting import default_sort_key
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
    eye = staticmethod(sp.eye)
    sympify = staticmethod(sp.sympify)
    cos, sin = staticmethod(sp.cos), staticmethod(sp.sin)

    @staticmethod
    def jacobian(matrix, symbols):
        return matrix.jacobian(list(symbols))

    @staticmethod
    def count_ops(matrix) -> int:
        return sum(sp.count_ops(e) for e in matrix)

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
    eye = staticmethod(se.eye)
    sympify = staticmethod(se.sympify)
    cos, sin = staticmethod(se.cos), staticmethod(se.sin)

    @staticmethod
    def jacobian(matrix, symbols):
        return matrix.jacobian(se.Matrix(list(symbols)))

    @staticmethod
    def count_ops(matrix) -> int:
        return se.count_ops(*matrix)

    @staticmethod
    def vstack(top, bottom):
        return top.col_join(bottom)

    @staticmethod
    def hstack(left, right):
        return left.row_join(right)


def _speed_name(speed) -> str:
    """``q'`` for a coordinate's rate, ``w`` for a speed function."""
    return f"{speed.expr.func}'" if isinstance(speed, sp.Derivative) else str(speed.func)


def _forward_table(coordinates, speeds, q, u, a) -> dict:
    """Model objects to frozen symbols: accelerations, speeds, coordinates."""
    table = {}
    for x, ui, ai in zip(speeds, u, a):
        table[derivative(x, 1)] = ai
        table[x] = ui
    for c, qi in zip(coordinates, q):
        table[c] = qi
    return table


#: symengine's functions (by class name) that sympy rebuilds from converted arguments.
_SYMPY_FUNCTIONS = {f.__name__: f for f in SYMENGINE_SAFE if f is not sp.exp}


def _to_model(expr, symbols: dict, memo: dict, plain_to_model: dict, then=None):
    """The symengine ``expr`` as sympy with the symbols named in ``symbols`` replaced by
    their values: sums, products, powers and the functions of :data:`_SYMPY_FUNCTIONS`
    rebuilt from their converted arguments (memoized in ``memo``), anything else converted
    by symengine and substituted by ``plain_to_model``, then by the table ``then`` (a
    derivative of a prescribed function is replaced whole: the function inside it first
    would leave the derivative of its value unevaluated)."""
    done = memo.get(expr)
    if done is not None:
        return done
    if isinstance(expr, se.Symbol) and expr.name in symbols:
        done = symbols[expr.name]
    elif expr.is_Add or expr.is_Mul or expr.is_Pow or (
            expr.is_Function and type(expr).__name__ in _SYMPY_FUNCTIONS):
        func = (sp.Add if expr.is_Add else sp.Mul if expr.is_Mul else sp.Pow if expr.is_Pow
                else _SYMPY_FUNCTIONS[type(expr).__name__])
        args = [_to_model(a, symbols, memo, plain_to_model, then) for a in expr.args]
        done = _sine_or_cosine(func, args[0]) if func in (sp.sin, sp.cos) \
            and _plain_angle(args[0]) else func(*args)
    else:
        done = sp.sympify(expr).xreplace(plain_to_model)
        if then:
            done = done.xreplace(then)
    memo[expr] = done
    return done


def _plain_angle(arg) -> bool:
    """True for an angle that is an integer combination of functions of time or symbols
    (``q1 - q2``, ``2*theta``): nothing of sympy's evaluation of its sine and cosine (pi's
    multiples, inverse functions, numbers) applies to it but the sign."""
    for term in sp.Add.make_args(arg):
        c, f = term.as_coeff_Mul()
        if not (c.is_Integer and isinstance(f, (sp.Symbol, AppliedUndef))):
            return False
    return True


def _sine_or_cosine(func, angle):
    """``func(angle)`` for a plain angle (:func:`_plain_angle`) as sympy evaluates it, its
    sign taken out (``cos(-x) = cos(x)``, ``sin(-x) = -sin(x)``), without the evaluation's
    cost: a pendulum's hundreds of ``cos(qi - qj)`` took half of converting its equations.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> _sine_or_cosine(sp.sin, b - a), _sine_or_cosine(sp.cos, b - a)
    (-sin(a - b), cos(a - b))
    """
    if _turned(angle):
        turned = func(-angle, evaluate=False)
        return turned if func is sp.cos else -turned
    return func(angle, evaluate=False)


@functools.lru_cache(maxsize=4096)
def _turned(angle) -> bool:
    """sympy's ``angle.could_extract_minus_sign()`` of a plain angle (:func:`_plain_angle`),
    once per angle (a sine and a cosine, the mass matrix and the forcing share their
    angles). A difference of two names (a pendulum's hundreds of ``qi - qj``) is read as
    sympy's tie-break decides it, without the sort keys of the two sums it compares (0.2
    ms an angle): the one whose term of the name first in sympy's order is negative turns.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> _turned(a - b), _turned(b - a), _turned(-a - b), _turned(2*a - b)
    (False, True, True, False)
    """
    terms = sp.Add.make_args(angle)
    if len(terms) == 2:
        (a, x), (b, y) = (term.as_coeff_Mul() for term in terms)
        if a * b == -1 and abs(a) == 1:
            return bool((a if default_sort_key(x) < default_sort_key(y) else b) < 0)
    return angle.could_extract_minus_sign()


class NeedsSympy(Exception):
    """An expression has a function symengine does not differentiate exactly."""


def with_fallback(run):
    """``run(fast)`` in symengine where the model allows (``fast=None``: decided by the
    model), again in sympy (``fast=False``) when a function needs it."""
    try:
        return run(None)
    except NeedsSympy:
        return run(False)


def _check_safe(expr) -> None:
    for func in expr.atoms(sp.Function):
        if not (is_time_function(func) or isinstance(func, SYMENGINE_SAFE)):
            raise NeedsSympy(type(func).__name__)


def differentiates_exactly(expr) -> bool:
    """True when symengine differentiates every function in the (sympy) ``expr`` exactly:
    a spring's length ``Abs(r)`` it leaves as an unevaluated derivative."""
    try:
        _check_safe(expr)
    except NeedsSympy:
        return False
    return True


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
    """Frozen symbols for a model's coordinates ``q``, generalized speeds ``u`` and their
    rates ``a = u'``, and the algebra (symengine or sympy) the equations are built in.

    The speeds are the coordinates' rates ``q'``, except where a frame declares speeds
    (``frame B = euler(...) speeds w1, w2, w3``): those replace the rates of its angles,
    which then follow from the kinematic equations ``q' = W(q) w``.
    """

    coordinates: tuple
    speeds: tuple                  # Derivative(q(t), t) or a speed function w(t)
    q: tuple
    u: tuple
    a: tuple
    rates: tuple                   # q' in terms of the frozen q and u
    rules: tuple = ()              # known derivatives of auxiliary functions of time
    names: tuple = field(default=(), repr=False)   # (plain name, model object) pairs
    fast: bool = True

    @staticmethod
    def of(model: Model, fast: bool | None = None) -> "State":
        coords = model.generalized_coordinates
        kinematics = model.kinematic_equations
        speeds, seen = [], set()
        for c in coords:
            rate = derivative(c, 1)
            if rate not in kinematics:
                speeds.append(rate)
                continue
            frame = next(f for f in model.frames if rate in dict(f.kinematics))
            if frame.name not in seen:
                seen.add(frame.name)
                speeds.extend(s.function for s in model.speeds if s.frame == frame.name)
        names = [str(c.func) for c in coords]
        u_names = [_speed_name(x) for x in speeds]
        q = tuple(sp.Symbol(n, real=True) for n in names)
        u = tuple(sp.Symbol(n, real=True) for n in u_names)
        a = tuple(sp.Symbol(n + "'", real=True) for n in u_names)
        table = [(n, c) for n, c in zip(names, coords)]
        table += [(n, x) for n, x in zip(u_names, speeds)]
        table += [(n + "'", derivative(x, 1)) for n, x in zip(u_names, speeds)]
        table += [(c.name, c.symbol) for c in model.constants]
        table += [(f.name, f.function) for f in model.functions]
        table += [(str(f.func), f) for f in model.derivative_rules if is_time_function(f)]
        table.append(("t", t))
        if fast is None:
            fast = _symengine_safe(model)
        forward = _forward_table(coords, speeds, q, u, a)
        rates = tuple(sp.sympify(kinematics.get(derivative(c, 1), derivative(c, 1)))
                      .xreplace(forward) for c in coords)
        return State(coords, tuple(speeds), q, u, a, rates,
                     tuple(model.derivative_rules.items()), tuple(table), fast)

    @property
    def has_speeds(self) -> bool:
        """True when some speeds are not coordinate rates."""
        return any(not isinstance(x, sp.Derivative) for x in self.speeds)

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
        return _forward_table(self.coordinates, self.speeds, self.q, self.u, self.a)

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
        """Coordinates, speeds and their rates to symbols (whole derivatives matched
        first); the rates of angles governed by speeds are replaced by their kinematic
        equations first."""
        expr = sp.sympify(expr)
        if self.has_speeds:
            expr = expr.xreplace(self._governed)
        return expr.xreplace(self._forward)

    @functools.cached_property
    def _governed(self) -> dict:
        return {derivative(c, 1): self.thaw(rate) for c, rate in zip(self.coordinates, self.rates)
                if derivative(c, 1) not in self.speeds}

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

    def back(self, expr, _memo: dict | None = None) -> sp.Expr:
        """An algebra expression as the model's sympy, thawed to functions of time.

        From symengine the tree is rebuilt node by node, each symbol straight to its model
        object (no second pass substituting them) and each subtree converted once
        (``_memo``, shared by the entries of one matrix)."""
        if not self.fast:
            return self.thaw(expr)
        return _to_model(expr, self._symbol_to_model, {} if _memo is None else _memo,
                         self._plain_to_model)

    @functools.cached_property
    def _plain_to_model(self) -> dict:
        """Plain sympy objects, as conversion back from symengine makes them (names
        without assumptions), to the model's: frozen state symbols to functions of time,
        constants, time and prescribed functions to themselves."""
        table = dict(self._backward)
        table.update({sp.Symbol(frozen.name): thawed for thawed, frozen in self._forward.items()})
        return table

    @functools.cached_property
    def _symbol_to_model(self) -> dict:
        """:attr:`_plain_to_model`'s symbols by name (as symengine names them)."""
        return {k.name: v for k, v in self._plain_to_model.items() if isinstance(k, sp.Symbol)}

    def back_matrix(self, matrix) -> sp.ImmutableMatrix:
        memo: dict = {}
        rows = [[self.back(e, memo) for e in row] for row in matrix.tolist()]
        return sp.ImmutableMatrix(rows)

    def back_matrix_with(self, matrix, table: dict) -> sp.ImmutableMatrix:
        """:meth:`back_matrix` with the model objects of ``table`` (functions of time,
        rates, constants) replaced by their values: from symengine each symbol straight to
        its value, one conversion where thawing and then ``xreplace`` rebuild the tree
        twice (the 48-link pendulum's system for simulation: 2.5 CPU s to 0.64)."""
        if not self.fast:
            return self.back_matrix(matrix).xreplace(table)
        symbols = {name: sp.sympify(v).xreplace(table)
                   for name, v in self._symbol_to_model.items()}
        memo: dict = {}
        return sp.ImmutableMatrix([[_to_model(e, symbols, memo, self._plain_to_model, table)
                                    for e in row] for row in matrix.tolist()])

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
        for qi, rate in zip(q, self._rates):
            if qi in symbols:
                total += expr.diff(qi) * rate
        if accelerations:
            for ui, ai in zip(u, a):
                if ui in symbols:
                    total += expr.diff(ui) * ai
        return total

    @functools.cached_property
    def _rates(self):
        """``q'`` of each coordinate in the algebra's objects."""
        return tuple(self.algebra.sympify(r) for r in self.rates)

    def dt_rest(self, expr):
        """``dt(expr)`` without its acceleration terms."""
        return self.dt(expr, accelerations=False)

    def jacobian(self, matrix, symbols):
        return self.algebra.jacobian(matrix, symbols)

    def zeros(self, rows: int, cols: int = 1):
        return self.algebra.zeros(rows, cols)
