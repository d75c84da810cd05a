"""Evaluate expression nodes against a model, or only check their kinds.

Names resolve to the model's constants (real symbols), coordinates and prescribed
functions (functions of ``t``; primes are time derivatives), frames, points and named
vectors; ``t`` is time and ``pi`` is pi. Nothing is ever passed to ``eval``, ``sympify``
or ``parse_expr``: numbers are built from their digits, everything else from the model.
Calls go to the table of functions the evaluator is given (the DSL's is
:data:`dynsym.queries.functions.FUNCTIONS`); without one, only names, numbers and
operators evaluate.

Examples
--------
>>> import dynsym
>>> from dynsym.dsl.parser import parse_expression
>>> m = dynsym.parse("constants l\\ncoordinates theta\\nframe N\\npoint O")
>>> Evaluator(m).scalar(parse_expression("l*theta^2 + theta''"))
l*theta(t)**2 + Derivative(theta(t), (t, 2))
>>> Evaluator(m, compute=False).evaluate(parse_expression("l*N.x")).kind
<Kind.VECTOR: 'a vector'>
"""

from __future__ import annotations

import difflib

import sympy as sp

from ..errors import Diagnostic, LimitError, ModelError
from ..limits import DEFAULT_LIMITS, Limits, power_too_large
from ..model.model import Model
from ..model.symbols import derivative, t
from ..model.vector import AXES, Vector
from ..dsl import nodes as ex
from .values import OPERATION_HINTS, OPERATIONS, Answer, Kind, Location, Value, carried


class CallError(ValueError):
    """Raised by a function's implementation; the evaluator adds the call's location and
    raises ``kind`` (a :class:`~dynsym.errors.DynsymError` subclass)."""

    def __init__(self, message: str, kind=ModelError):
        super().__init__(message)
        self.kind = kind

#: The comparisons of a condition.
RELATIONS = {"<": sp.Lt, "<=": sp.Le, ">": sp.Gt, ">=": sp.Ge, "==": sp.Eq, "!=": sp.Ne}

BUILTIN_NAMES = {"t": "time", "pi": "the number pi", "oo": "infinity"}
#: Their values.
BUILTIN_VALUES = {"t": t, "pi": sp.pi, "oo": sp.oo}

#: The imaginary unit's name in answers, as sympy writes it: not reserved, so a problem may
#: still call a constant (an inertia) ``I``, which then wins. Results print the imaginary
#: unit as ``1j`` (an :class:`~dynsym.dsl.nodes.Imaginary` literal), never ambiguous.
IMAGINARY_UNIT = "I"


def _stem_and_index(name: str) -> tuple[str, str]:
    """A name's stem and its index (trailing digits, after an underscore or not):
    ``theta_0`` and ``th0`` are ``theta``/``th`` with the index ``0``."""
    stem = name.rstrip("0123456789")
    return stem.rstrip("_"), name[len(stem):]


def _one_begins_other(a: str, b: str) -> bool:
    return bool(a and b) and (a.startswith(b) or b.startswith(a))


def closest_name(name: str, known: list[str]) -> str | None:
    """The known name closest to ``name`` (:func:`difflib.get_close_matches`); for an
    indexed name, the known one of the same index whose stem begins the other's (a
    constant ``th0`` for ``theta_0``, not the coordinate ``theta``), where there is one.

    Examples
    --------
    >>> closest_name("theta_0", ["theta", "th0", "l"]), closest_name("lenght", ["length"])
    ('th0', 'length')
    """
    stem, index = _stem_and_index(name)
    if index and stem:
        alike = [k for k in known if _stem_and_index(k)[1] == index
                 and _one_begins_other(stem, _stem_and_index(k)[0])]
        if alike:
            return max(alike, key=lambda k: len(_stem_and_index(k)[0]))
    close = difflib.get_close_matches(name, known, n=1)
    return close[0] if close else None


class Evaluator:
    """Evaluates nodes against ``model``.

    Parameters
    ----------
    model : Model
    compute : bool
        ``False`` checks names and kinds only (data of every value is ``None``).
    local_frames : tuple of str
        Frames being defined whose unit vectors may already be used (``spin``).
    limits : Limits
    declared_later : dict, optional
        Names declared further down the file (for the "declared later" hint).
    instants : dict, optional
        The current value of each named instant (``solve`` statements extend them).
    functions : mapping, optional
        The functions calls may name: name -> entry with ``signatures`` (overloads
        ``(argument kinds, result kind)``), ``impl(kinematics, args)`` and ``doc``. The
        DSL's table is :data:`dynsym.queries.functions.FUNCTIONS`; by default none.
    imaginary : bool
        Read imaginary literals (``2.5j``, as results print them) and the undeclared name
        :data:`IMAGINARY_UNIT` as imaginary (answers, which may be printed complex
        results); in a problem file a literal is refused and ``I`` stays an unknown name
        (a typo for ``I1``).
    answer : bool
        The expression is a student's answer, who declares nothing: an unknown name is
        hinted with the problem's constants and coordinates, not told to be declared.
    unknown_hint : str, optional
        The hint for an unknown name not close to a known one, in place of "declare it
        first": for an expression typed outside the file (a command line's event), what
        it may name.
    extra_names : mapping, optional
        Scalars named beyond the model's declarations (a name to its sympy value), looked
        up after them: an event's multipliers ``lambda_1, ...``, which the equations of
        motion make.
    """

    def __init__(self, model: Model, *, compute: bool = True, local_frames=(),
                 limits: Limits = DEFAULT_LIMITS, declared_later=None, instants=None,
                 functions=None, imaginary: bool = False, answer: bool = False,
                 unknown_hint: str | None = None, extra_names=None):
        self.model = model
        self.extra_names = extra_names or {}
        self.unknown_hint = unknown_hint
        self.imaginary = imaginary
        self.answer = answer
        self.functions = functions or {}
        self.instants = instants or {}
        self.compute = compute
        self.local_frames = tuple(local_frames)
        self.limits = limits
        self.declared_later = declared_later or {}

    # ---- helpers ----------------------------------------------------------------------
    def fail(self, node: ex.Node, message: str, expected: str | None = None,
             hint: str | None = None):
        raise ModelError(Diagnostic(message, node.span, expected=expected, hint=hint))

    def value(self, kind: Kind, compute, operands=()):
        """A value of ``kind`` computed (unless only checking) from ``operands``."""
        return Value(kind, compute() if self.compute else None, **carried(operands))

    def expect(self, node: ex.Node, kind: Kind, what: str = "") -> Value:
        self._check_declared(node, {kind})
        result = self.evaluate(node)
        if result.kind is not kind:
            self.fail(node, f"{what or 'this'} is {result.kind.value}", expected=kind.value)
        return result

    def scalar(self, node: ex.Node) -> sp.Expr:
        """Evaluate a node that must be a scalar; return the sympy expression."""
        return self.expect(node, Kind.SCALAR).data

    def vector(self, node: ex.Node) -> Vector:
        """Evaluate a node that must be a vector."""
        return self.expect(node, Kind.VECTOR).data

    def sides(self, left: ex.Node, right: ex.Node) -> tuple[Value, Value]:
        """Both sides of an equation; a literal ``0`` opposite a vector is the zero vector
        (``newton(P) = 0``)."""
        values = [self.evaluate(left), self.evaluate(right)]
        for i, node in enumerate((left, right)):
            other = values[1 - i]
            if other.kind is Kind.VECTOR and isinstance(node, ex.Number) \
                    and sp.Rational(node.text) == 0:
                values[i] = self.value(Kind.VECTOR, Vector)
        return values[0], values[1]

    # ---- dispatch -------------------------------------------------------------------
    def evaluate(self, node: ex.Node) -> Value:
        """The value of ``node``: a :class:`Value` of some :class:`Kind`."""
        method = getattr(self, "_eval_" + type(node).__name__.lower())
        return method(node)

    def _eval_number(self, node: ex.Number) -> Value:
        return Value(Kind.SCALAR, sp.Rational(node.text) if self.compute else None)

    def _eval_imaginary(self, node: ex.Imaginary) -> Value:
        if not self.imaginary:
            self.fail(node, f"an imaginary number ({ex.unparse(node)}) is read in answers only",
                      hint="a problem's values are real")
        return Value(Kind.SCALAR, sp.Rational(node.text) * sp.I if self.compute else None)

    def _eval_quantity(self, node: ex.Quantity) -> Value:
        """A number with a unit, in the model's system: ``32.2 [ft/s^2]`` is ``9.81456``
        in SI."""
        from ..units.registry import factor     # (a number with a unit: units given)
        if not self.compute:
            return Value(Kind.SCALAR)
        system = self.model.unit_system or "SI"
        return Value(Kind.SCALAR, sp.Rational(node.number.text) * factor(node.unit.text, system))

    def _eval_name(self, node: ex.Name) -> Value:
        name = node.ident
        kind = self.model.kind_of(name)
        if kind == "constant":
            return Value(Kind.SCALAR, self.model.constant(name).symbol)
        if kind in ("coordinate", "function", "speed"):
            return Value(Kind.SCALAR, self.model.time_function(name))
        if kind == "frame":
            return Value(Kind.FRAME, name)
        if kind == "point":
            return Value(Kind.POINT, name)
        if kind == "body":
            return Value(Kind.BODY, name)
        if kind == "vector":
            return Value(Kind.VECTOR, self.model.vector(name).value)
        if name in BUILTIN_VALUES:
            return Value(Kind.SCALAR, BUILTIN_VALUES[name])
        if kind == "instant":
            current = self.instants.get(name) or self.model.instant(name)
            return Value(Kind.INSTANT, dict(current.values))
        if kind is None and name in self.extra_names:
            return Value(Kind.SCALAR, self.extra_names[name])
        if self.imaginary and name == IMAGINARY_UNIT:     # nothing declared by that name
            return Value(Kind.SCALAR, sp.I)
        if name in self.functions:
            self.fail(node, f"'{name}' is a function", hint=f"call it: {name}(...)")
        self.fail(node, f"unknown name '{name}'", hint=self._suggest(name))

    def _suggest(self, name: str) -> str | None:
        later = self.declared_later.get(name)
        if later is not None:
            return (f"'{name}' is declared on line {later.line}, after this use; move its "
                    "declaration up")
        close = closest_name(name, list(self.model._index) + list(BUILTIN_NAMES))
        if close:
            return f"did you mean '{close}'?"
        if self.answer:
            names = [c.name for c in (*self.model.constants, *self.model.coordinates)]
            return ("the problem's constants and coordinates are " + ", ".join(names)
                    + " (a rate is x', a time derivative dt(f))") if names else None
        return self.unknown_hint or ("declare it first (constants, coordinates, functions, "
                                     "frame, point, vector)")

    def _check_declared(self, node: ex.Node, kinds: set) -> None:
        """An undeclared name where only a frame (or a point) fits gets a precise message."""
        if not isinstance(node, ex.Name) or self.model.kind_of(node.ident) is not None:
            return
        collections = {"frame": self.model.frames, "point": self.model.points,
                       "body": [b for b in self.model.masses if hasattr(b, "frame")]}
        for kind, word in ((Kind.FRAME, "frame"), (Kind.POINT, "point"), (Kind.BODY, "body")):
            if kinds == {kind}:
                declared = [e.name for e in collections[word]]
                self.fail(node, f"unknown {word} '{node.ident}'",
                          expected=f"a declared {word}: " + (", ".join(declared) or "none yet"),
                          hint=self._suggest(node.ident))

    def _eval_primed(self, node: ex.Primed) -> Value:
        kind = self.model.kind_of(node.ident)
        if kind in ("coordinate", "function", "speed"):
            return Value(Kind.SCALAR,
                         derivative(self.model.time_function(node.ident), node.order))
        if kind == "constant":
            self.fail(node, f"'{node.ident}' is a constant; it has no time derivative",
                      hint="declare it under 'coordinates' or 'functions' if it varies")
        if kind is None:
            self.fail(node, f"unknown name '{node.ident}'", hint=self._suggest(node.ident))
        self.fail(node, f"'{node.ident}' is a {kind}; only coordinates and functions of "
                        "time take primes")

    def _eval_attr(self, node: ex.Attr) -> Value:
        if node.frame in self.local_frames:
            axis = node.axis if node.axis in AXES else None
        elif self.model.kind_of(node.frame) == "frame":
            axis = self.model.frame(node.frame).axis(node.axis)
        else:
            if self.model.kind_of(node.frame) is None:
                self.fail(node, f"unknown frame '{node.frame}'",
                          hint=self._suggest(node.frame))
            self.fail(node, f"'{node.frame}' is a {self.model.kind_of(node.frame)}, "
                            "not a frame", expected="a frame's unit vector such as N.x")
        if axis is None:
            names = "x, y, z"
            if node.frame not in self.local_frames:
                extra = [a for a, _ in self.model.frame(node.frame).aliases]
                names += "".join(f", {a}" for a in extra)
            self.fail(node, f"frame {node.frame} has no axis '{node.axis}'",
                      expected=f"one of {names}")
        return Value(Kind.VECTOR, Vector.unit(node.frame, axis))

    def _eval_components(self, node: ex.Components) -> Value:
        self.fail(node, "a component list needs a basis",
                  hint="write the vector with unit vectors, e.g. 3*N.x + 4*N.y")

    def _eval_neg(self, node: ex.Neg) -> Value:
        operand = self.evaluate(node.operand)
        if operand.kind not in (Kind.SCALAR, Kind.VECTOR, Kind.MATRIX):
            self.fail(node, f"cannot negate {operand.kind.value}")
        return self.value(operand.kind, lambda: -operand.data, (operand,))

    def _eval_cases(self, node: ex.Cases) -> Value:
        branches = [(self.expect(b.value, Kind.SCALAR, "a value of cases(...)").data,
                     sp.true if b.condition is None else self.condition(b.condition))
                    for b in node.branches]
        return self.value(Kind.SCALAR, lambda: sp.Piecewise(*branches))

    def condition(self, node: ex.Node):
        """A condition (``x < 0``, ``a == b and c > 0``) as a sympy boolean (``None``
        when only kinds are checked)."""
        if not isinstance(node, ex.Condition):
            self.fail(node, "a condition is a comparison", expected="a < b, a == b, ...")
        if node.is_logic:
            left, right = self.condition(node.left), self.condition(node.right)
            join = sp.And if node.op == "and" else sp.Or
            return join(left, right) if self.compute else None
        left = self.expect(node.left, Kind.SCALAR, "a side of a comparison").data
        right = self.expect(node.right, Kind.SCALAR, "a side of a comparison").data
        if not self.compute:
            return None
        try:
            return RELATIONS[node.op](left, right)
        except TypeError:
            self.fail(node, f"cannot compare {node.op!r} here: a side is not real")

    def _eval_binop(self, node: ex.BinOp) -> Value:
        # Walk the left spine of a chain a + b - c * d ... without recursion: long flat
        # sums are legal and must not exhaust the stack.
        spine = [node]
        while spine[-1].op in ex.CHAIN_OPS and isinstance(spine[-1].left, ex.BinOp) \
                and spine[-1].left.op in ex.CHAIN_OPS:
            spine.append(spine[-1].left)
        acc = self.evaluate(spine[-1].left)
        for step in reversed(spine):
            acc = self._combine(step, acc, self.evaluate(step.right))
        return acc

    def _combine(self, node: ex.BinOp, left: Value, right: Value) -> Value:
        key = (node.op, left.kind, right.kind)
        result = OPERATIONS.get(key)
        if result is None:
            self.fail(node, f"cannot apply '{node.op}' to {left.kind.value} and "
                            f"{right.kind.value}", hint=OPERATION_HINTS.get(key))
        if not self.compute:
            return Value(result)
        if node.op == "^":
            self._check_power(node, left.data, right.data)
        if node.op == "/" and right.data == 0:
            self.fail(node.right, "division by zero")
        return Value(result, self._apply(node.op, left, right), **carried((left, right)))

    def _apply(self, op: str, left: Value, right: Value):
        a, b = left.data, right.data
        if left.kind is Kind.POINT and right.kind is Kind.POINT:
            return self.model.kinematics.pos(a, b)
        if left.kind is Kind.POINT:
            a = Location(a, Vector())
        if isinstance(a, Location):
            return Location(a.point, a.offset + (b if op == "+" else -b))
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        if op == "/":
            return a / b
        return sp.Pow(a, b)

    def _check_power(self, node: ex.BinOp, base, exponent) -> None:
        given = self.model.given_values      # a constant's value counts as a number here
        exponent = sp.sympify(exponent).xreplace(given)
        problem = power_too_large(sp.sympify(base).xreplace(given), exponent, self.limits)
        if problem:
            where = node.right if isinstance(exponent, sp.Integer) and \
                abs(exponent) > self.limits.max_exponent else node
            raise LimitError(Diagnostic(problem, where.span))

    def _eval_call(self, node: ex.Call) -> Value:
        entry = self.functions.get(node.func)
        if entry is None:
            close = difflib.get_close_matches(node.func, self.functions, n=1)
            self.fail(node, f"unknown function '{node.func}'",
                      hint=f"did you mean '{close[0]}'?" if close else None)
        for position, arg in enumerate(node.args):
            self._check_declared(arg, {params[position] for params, _ in entry.signatures
                                       if len(params) == len(node.args)})
        args = [self.evaluate(a) for a in node.args]
        kinds = tuple(a.kind for a in args)
        for params, result in entry.signatures:
            if params == kinds:
                break
        else:
            wanted = " or ".join(
                f"{node.func}({', '.join(p.value for p in params)})"
                for params, _ in entry.signatures)
            got = ", ".join(k.value for k in kinds) or "no arguments"
            self.fail(node, f"{node.func} cannot take ({got})", expected=wanted,
                      hint=entry.doc)
        if not self.compute:
            return Value(result)
        try:
            data = entry.impl(self.model.kinematics, [a.data for a in args])
            if isinstance(data, Answer):
                found = Value(result, data.value, data.steps, ((node, data.value),))
                return Value(result, data.value, **carried((*args, found)))
            return Value(result, data, **carried(args))
        except CallError as exc:
            raise exc.kind(Diagnostic(str(exc), node.span)) from None
        except ZeroDivisionError:
            self.fail(node, f"{node.func}(...) is undefined here: it divides by zero",
                      hint="a zero vector has no direction")
