"""Dimensions of expression nodes: every mismatch found, each at its place.

The dimension of a node follows from its parts as the arithmetic says: a product's is the
product of its factors', a power's needs a number exponent; the terms of a sum must agree
(the odd ones out are reported, against the dimension asked for or else that of most
terms); ``sin``, ``exp``, ``log`` and the like take numbers (angles in radians); a query
(``vel``, ``kinetic_energy``, ...) has the dimension of what it computes. Names get theirs
from ``lookup``; ``None`` is an unknown dimension (an undeclared unit, a function without
a rule), which agrees with anything. Dimensions are :class:`~dynsym.units.registry.Exponents`.

Examples
--------
>>> from dynsym.dsl.parser import parse_expression
>>> from dynsym.units.registry import FORCE, LENGTH, MASS, MOMENT, TIME
>>> table = {"m": MASS, "k": FORCE / LENGTH, "x": LENGTH, "l": LENGTH}
>>> dims = Dimensions(table.get)
>>> dims.of(parse_expression("m*x'' + k*x")) == FORCE
True
>>> dims.of(parse_expression("m*x'' + k*x*l + k*l^2")) == MOMENT
True
>>> print(dims.errors[0].message)
the term m*x'' has the dimension of a force (N), the others of a moment or an energy (N*m)
"""

from __future__ import annotations

from collections import Counter
from fractions import Fraction
from typing import Callable

from ..errors import Diagnostic
from ..units.registry import (FORCE, LENGTH, MASS, MOMENT, NUMBER, TIME, dimension_of_unit,
                              dimension_text, unit_text)
from ..dsl import nodes as ex

#: Functions of numbers (angles in radians): their argument must be a number.
OF_NUMBERS = frozenset({"sin", "cos", "tan", "sec", "csc", "cot", "sinh", "cosh", "tanh",
                        "exp", "log", "asin", "acos", "atan", "elliptic_k"})
#: Functions whose value is a number whatever the dimension of their arguments.
NUMBER_VALUED = frozenset({"sign", "unit", "tangent", "normal", "binormal", "unit_step"})

#: The dimension of each query's value (its arguments name points, frames and bodies).
QUERIES = {
    "pos": LENGTH, "vel": LENGTH / TIME, "acc": LENGTH / TIME ** 2, "speed": LENGTH / TIME,
    "tangential_acc": LENGTH / TIME ** 2, "angvel": NUMBER / TIME,
    "angacc": NUMBER / TIME ** 2, "curvature": NUMBER / LENGTH,
    "radius_of_curvature": LENGTH, "torsion": NUMBER / LENGTH, "ic": LENGTH, "rim": LENGTH,
    "kinetic_energy": MOMENT, "potential_energy": MOMENT, "energy": MOMENT, "work": MOMENT,
    "dissipation": MOMENT / TIME,
    "momentum": MASS * LENGTH / TIME, "angular_momentum": MOMENT * TIME,
    "relative_angular_momentum": MOMENT * TIME, "force": FORCE, "moment": MOMENT,
    "newton": FORCE, "euler": MOMENT, "inertia": MASS * LENGTH ** 2,
    "principal_moments": MASS * LENGTH ** 2, "principal_axes": NUMBER,
    "mass_centre": LENGTH, "period": TIME, "amplitude_period": TIME,
    "natural_frequencies": NUMBER / TIME, "frequency": NUMBER / TIME,
    "eigenvalues": NUMBER / TIME,
}

#: Functions whose value has the dimension of their first argument.
SAME_AS_FIRST = frozenset({"at", "linearize", "motion", "limit", "replace"})

Lookup = Callable[[str], object]


def model_lookup(model) -> Lookup:
    """The dimensions of a model's names: a constant, coordinate or function has its
    unit's (a number without one), a speed is a rate, a point's name its position."""
    def lookup(name: str):
        kind = model.kind_of(name)
        if kind in ("constant", "coordinate", "function"):
            unit = model.unit_of(name)
            return NUMBER if unit is None else dimension_of_unit(unit)
        if kind == "speed":
            return NUMBER / TIME
        return LENGTH if kind == "point" else None
    return lookup


class Dimensions:
    """The dimensions of nodes under a name table; ``errors`` collects every mismatch.

    Parameters
    ----------
    lookup : callable
        A name's dimension, or ``None`` when it has none known.
    system : str
        The system of units messages name units in (``"SI"``, ``"US"``).
    describe : callable, optional
        A dimension in the messages' words, given the dimension and ``system``
        (default :func:`~dynsym.units.registry.dimension_text`: ``"a force (N)"``).
    """

    def __init__(self, lookup: Lookup, system: str = "SI", describe=dimension_text):
        self.lookup = lookup
        self.system = system
        self.describe = describe
        self.errors: list[Diagnostic] = []

    def _describe(self, dimension) -> str:
        return self.describe(dimension, self.system)

    def _error(self, node: ex.Node, message: str, expected: str | None = None,
               hint: str | None = None) -> None:
        self.errors.append(Diagnostic(message, node.span, expected=expected, hint=hint))

    # ---- checks the builder asks for -----------------------------------------------------
    def expect(self, node: ex.Node, expected, role: str, hint: str | None = None):
        """Report ``node`` unless its dimension is ``expected`` (``role`` says what needs
        it: "a spring's stiffness"); return the dimension found. A literal 0 has every
        dimension."""
        if _is_zero(node):
            return expected
        found = self.of(node, expected)
        if found is not None and found != expected:
            self._error(node, f"{ex.unparse(node)} has the dimension of {self._describe(found)}",
                        expected=f"{self._describe(expected)} for {role}", hint=hint)
        return found

    def agree(self, left: ex.Node, right: ex.Node, where: ex.Node | None = None):
        """Report the right side of an equation or comparison unless it has the left's
        dimension; return the common dimension."""
        first, second = self.of(left), self.of(right, None)
        if first is not None and second is not None and first != second \
                and not _is_zero(left) and not _is_zero(right):
            self._error(where or right, f"the two sides have different dimensions: "
                                        f"{self._describe(first)} and {self._describe(second)}")
        return first if first is not None else second

    # ---- the dimension of a node ---------------------------------------------------------
    def of(self, node: ex.Node, expected=None):
        """The dimension of ``node`` (``None`` if unknown); mismatches inside it are added
        to :attr:`errors`. ``expected`` decides which terms of a sum are the odd ones."""
        if isinstance(node, (ex.Number, ex.Imaginary)):
            return NUMBER
        if isinstance(node, ex.Quantity):
            return dimension_of_unit(node.unit.text)
        if isinstance(node, ex.Name):
            return self._name(node.ident)
        if isinstance(node, ex.Primed):
            base = self._name(node.ident)
            return None if base is None else base / TIME ** node.order
        if isinstance(node, ex.Attr):
            return NUMBER
        if isinstance(node, ex.Neg):
            return self.of(node.operand, expected)
        if isinstance(node, ex.BinOp) and node.op in "+-":
            return self._sum(_terms(node), expected, "term")
        if isinstance(node, ex.BinOp) and node.op in "*/":
            return self._product(node)
        if isinstance(node, ex.BinOp):
            return self._power(node)
        if isinstance(node, ex.Components):
            return self._sum(node.items, expected, "component")
        if isinstance(node, ex.Cases):
            values = []
            for branch in node.branches:
                if branch.condition is not None:
                    self.of(branch.condition)
                values.append(branch.value)
            return self._sum(values, expected, "value")
        if isinstance(node, ex.Condition):
            if node.is_logic:
                self.of(node.left), self.of(node.right)
            else:
                self.agree(node.left, node.right, node)
            return NUMBER
        if isinstance(node, ex.Call):
            return self._call(node)
        return None

    def _name(self, name: str):
        if name == "t":
            return TIME
        if name == "pi":
            return NUMBER
        if name == "oo":                   # infinity, of whatever it bounds
            return None
        return self.lookup(name)

    def _sum(self, terms, expected, word: str):
        dims = [self.of(term, expected) for term in terms]
        known = [d for d, term in zip(dims, terms) if d is not None and not _is_zero(term)]
        if not known:
            return None
        counts = Counter(known)
        reference = expected if expected in counts else max(counts, key=counts.get)
        for term, d in zip(terms, dims):
            if d is not None and d != reference and not _is_zero(term):
                self._error(term, f"the {word} {ex.unparse(term)} has the dimension of "
                                  f"{self._describe(d)}, the others of "
                                  f"{self._describe(reference)}",
                            hint=self._unit_hint(term, d, reference))
        return reference

    def _unit_hint(self, term: ex.Node, found, reference) -> str | None:
        """Where the one name of ``term`` (of dimension ``found``) without a unit (a number)
        would give it the ``reference`` dimension: ``... where it is declared, x [m]``."""
        missing = reference / found
        unitless = sorted({n.ident for n in ex.walk(term) if isinstance(n, ex.Name)
                           and n.ident not in ("t", "pi", "oo")
                           and self.lookup(n.ident) == NUMBER})
        if len(unitless) != 1 or missing == NUMBER:
            return None
        name = unitless[0]
        mended = Dimensions(lambda n: missing if n == name else self.lookup(n), self.system)
        if mended.of(term) != reference:                   # x^2, sin(x): no one unit
            return None
        return (f"{name} has no unit (it is a number): give it one where it is declared, "
                f"{name} [{unit_text(missing, self.system)}]")

    def _product(self, node: ex.BinOp):
        factors = []                       # (operator, node): a*b/c*d as a flat chain
        while isinstance(node, ex.BinOp) and node.op in "*/":
            factors.append((node.op, node.right))
            node = node.left
        factors.append(("*", node))
        result = NUMBER
        for op, factor in reversed(factors):
            d = self.of(factor)
            if d is None:
                result = None
            elif result is not None:
                result = result * d if op == "*" else result / d
        return result

    def _power(self, node: ex.BinOp):
        base = self.of(node.left)
        exponent = self.of(node.right)
        if exponent is not None and exponent != NUMBER:
            self._error(node.right, f"the exponent {ex.unparse(node.right)} has the dimension "
                                    f"of {self._describe(exponent)}", expected="a number")
            return None
        if base is None or base == NUMBER:
            return base
        power = _number(node.right)
        if power is None:
            self._error(node.right, f"{ex.unparse(node.left)} has the dimension of "
                                    f"{self._describe(base)}: its power needs a number exponent")
            return None
        return base ** (int(power) if power.denominator == 1 else float(power))

    def _call(self, node: ex.Call):
        func, args = node.func, node.args
        if func in QUERIES:
            return QUERIES[func]
        if func in OF_NUMBERS:
            for arg in args:
                self.expect(arg, NUMBER, f"the argument of {func}",
                            hint="an angle is a number of radians; divide a length by a "
                                 "length")
            return NUMBER
        if func in NUMBER_VALUED:
            for arg in args:
                self.of(arg)
            return NUMBER
        if func in ("abs", "mag") and args:
            return self.of(args[0])
        if func == "sqrt" and args:
            d = self.of(args[0])
            return None if d is None else d ** 0.5
        if func == "atan2" and len(args) == 2:
            self.agree(args[0], args[1])
            return NUMBER
        if func in ("dot", "cross") and len(args) == 2:
            first, second = self.of(args[0]), self.of(args[1])
            return None if first is None or second is None else first * second
        if func in SAME_AS_FIRST and args:
            for arg in args[1:]:
                self.of(arg)
            return self.of(args[0])
        if func == "eom" and len(args) == 1 and isinstance(args[0], ex.Name):
            coordinate = self._name(args[0].ident)
            return None if coordinate is None else MOMENT / coordinate
        if func in ("diff", "integrate") and len(args) >= 2:
            value, variable = self.of(args[0]), self.of(args[1])
            if value is None or variable is None:
                return None
            if func == "integrate":
                return value * variable
            order = _number(args[2]) if len(args) > 2 else 1
            return None if order is None else value / variable ** int(order)
        if func == "dt" and args:
            d = self.of(args[0])
            order = _number(args[-1]) if len(args) > 1 else 1
            return None if d is None or order is None else d / TIME ** int(order)
        for arg in args:
            self.of(arg)
        return None


def _terms(node: ex.Node) -> list[ex.Node]:
    """The terms of a chain ``a + b - c`` (signs dropped: they do not change dimensions)."""
    terms = []
    while isinstance(node, ex.BinOp) and node.op in "+-":
        terms.append(node.right)
        node = node.left
    terms.append(node)
    return terms[::-1]


def is_plain(node: ex.Node) -> bool:
    """True for a value written with numbers (and unit vectors) only: ``3``, ``-1/2``,
    ``2*pi``, ``3*N.x + 4*N.y``.

    Examples
    --------
    >>> from dynsym.dsl.parser import parse_expression
    >>> is_plain(parse_expression("-sqrt(2)*pi/4*N.x")), is_plain(parse_expression("2*l"))
    (True, False)
    """
    return all(isinstance(n, (ex.Number, ex.Neg, ex.BinOp, ex.Attr)) or isinstance(n, ex.Name)
               and n.ident == "pi" or isinstance(n, ex.Call) and n.func == "sqrt"
               for n in ex.walk(node))


def _is_zero(node: ex.Node) -> bool:
    """A literal 0 has every dimension (``x' = 0``, ``newton(P) = 0``)."""
    return isinstance(node, ex.Number) and Fraction(node.text) == 0


def _number(node: ex.Node) -> Fraction | None:
    """The value of an exponent written with numbers only (``2``, ``-1``, ``1/2``)."""
    if isinstance(node, ex.Number):
        return Fraction(node.text)
    if isinstance(node, ex.Neg):
        value = _number(node.operand)
        return None if value is None else -value
    if isinstance(node, ex.BinOp) and node.op in "/*+-":
        left, right = _number(node.left), _number(node.right)
        if left is None or right is None or node.op == "/" and right == 0:
            return None
        return {"/": lambda: left / right, "*": lambda: left * right,
                "+": lambda: left + right, "-": lambda: left - right}[node.op]()
    return None
