"""The operating point of a constrained model, completed from an instant's values.

An instant gives some coordinates and rates; the constraints give the rest:

* a coordinate no equation depends on (an azimuth about the vertical) may be left out:
  its value changes nothing, and 0 is taken;
* the other coordinates it leaves out are the *dependent* ones, one per configuration
  constraint, solved from them (a loop closure: a four-bar's coupler and rocker angles)
  by :func:`~dynsym.eom.closure.solve_closure`: one root is taken, several (the
  four-bar's two assembly modes) are listed to choose one at the instant;
* the speeds it leaves out are dependent where the velocity constraints need them (the
  last ones that make a nonsingular block of ``A``), and zero otherwise;
* accelerations are zero unless given, the dependent ones following from ``A a + rest = 0``;
* the multipliers ``lambda`` (the constraint forces) from ``E = A^T lambda`` in the
  dependent rows.

The numbers are floats: every constant must have a value (from the model or the instant).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants l = 2
... coordinates x, y
... frame N
... point O
... point P = O + x*N.x + y*N.y
... particle P, mass 1
... constraint y = l*sin(x)
... instant S: x = 1.2, x' = 0.5
... ''')
>>> from dynsym.eom.system import ConstrainedSystem
>>> point = operating_point(ConstrainedSystem.of(m), m, dict(m.instant("S").values))
>>> round(float(point.q[1]), 6), point.dependent_coordinates      # 2 sin(1.2)
(1.864078, (1,))
>>> round(float(point.u[1]), 6), point.dependent_speeds            # 2 cos(1.2) 0.5
(0.362358, (1,))
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import combinations

import numpy as np
import sympy as sp

from .closure import solve_closure
from ..errors import Diagnostic, ModelError, Span, incomplete
from ..model.model import Model
from ..model.symbols import base_of, derivative, freeze, order_of, t
from .system import ConstrainedSystem

#: A block of a constraint Jacobian is singular below this reciprocal condition number.
SINGULAR = 1e-10


@dataclass(frozen=True, eq=False)
class OperatingPoint:
    """A complete state ``(q, u, a)`` with the constraint forces, and the pieces there.

    ``dependent_coordinates`` and ``dependent_speeds`` are indices into the state's
    coordinates and speeds; ``steady_residual`` is ``|E_i - A_i^T lambda|``, zero when the
    point is an equilibrium or a steady motion; ``parameters`` are the constants' values
    and ``time`` is t.
    """

    q: np.ndarray
    u: np.ndarray
    a: np.ndarray
    multipliers: np.ndarray
    pieces: dict
    dependent_coordinates: tuple
    dependent_speeds: tuple
    steady_residual: float
    parameters: np.ndarray
    time: float

    def advanced(self, system: ConstrainedSystem, step: float) -> "OperatingPoint":
        """The point ``step`` later along the reference motion (the independent rates and
        accelerations held), with its pieces, the same dependent sets, and the dependent
        accelerations and the multipliers there (a disc rolling in a circle: its contact's
        acceleration and the constraint forces, in the ground's axes, turn with it)."""
        q = self.q + step * (self.pieces["K_u"] @ self.u)    # q' = W(q) u, linear in u
        u = self.u + step * self.a
        time = self.time + step

        def pieces(a, multipliers):
            return system.evaluate(q, u, a, multipliers, self.parameters, time)
        at_u = pieces(np.zeros(len(u)), self.multipliers)
        a, _ = _solve_dependent(at_u["A"], at_u["rest"][:, 0],
                                {i: self.a[i] for i in self.independent_speeds}, len(u),
                                "accelerations", self.dependent_speeds)
        multipliers = _multipliers(pieces(a, self.multipliers), self.dependent_speeds)
        return replace(self, q=q, u=u, a=a, pieces=pieces(a, multipliers), time=time,
                       multipliers=multipliers)

    @property
    def independent_coordinates(self) -> tuple:
        return _complement(len(self.q), self.dependent_coordinates)

    @property
    def independent_speeds(self) -> tuple:
        return _complement(len(self.u), self.dependent_speeds)


def _complement(n: int, indices) -> tuple:
    return tuple(i for i in range(n) if i not in indices)


def _frozen_valued(value, substitutions: dict) -> tuple[sp.Expr, dict]:
    """``value`` with its rates frozen first (an instant's ``t = 0`` cannot reach into
    ``r'(t)``), then the ``substitutions`` (constants and ``t``) made; and the map back."""
    frozen, back = freeze(value)
    return frozen.xreplace(substitutions), back


def _valued(value, substitutions: dict) -> sp.Expr:
    """``value`` with the ``substitutions`` made, its rates keeping their ``t``."""
    valued, back = _frozen_valued(value, substitutions)
    return valued.xreplace(back)


def _number(value, substitutions: dict, what: str) -> float:
    number = _frozen_valued(value, substitutions)[0].evalf()
    if number.free_symbols or not number.is_number:
        names = ", ".join(sorted(str(s) for s in number.free_symbols)) or str(number)
        raise ModelError(Diagnostic(f"{what} has no numeric value at the operating point",
                                    expected="values for " + names,
                                    hint="give the constants values, in the model or at "
                                         "the instant"))
    if not number.is_real:
        raise ModelError(Diagnostic(f"{what} is not real at the operating point: {number}"))
    return float(number)


def _is_unvalued(constant, substitutions: dict) -> bool:
    return not _valued(substitutions.get(constant, constant), substitutions).is_number


def _constant_problems(model: Model, parameters, unvalued: set) -> list[Diagnostic]:
    """The ``unvalued`` constants (without a number) among ``parameters``, all of them,
    each at the line that declares it (``find eigenvalues(S)`` gives the eigenvalues in
    symbols but in a model with constraints, whose linearization is numeric; the numeric
    study needs numbers)."""
    valued = {str(p): p for p in parameters if p not in unvalued}
    symbolic = ("; with constraints the linearization is numeric" if model.constraints
                else "; a line find eigenvalues(S) gives them in symbols")
    return incomplete(valued, [str(p) for p in parameters], "constants",
                      "these constants have no numeric value at the operating point: {}",
                      "give them values, in the model or at the instant (or with "
                      "--set {}=1 on dynsym eigenvalues and linearize)" + symbolic,
                      {c.name: c.span for c in model.constants})


def located(error: ModelError, at) -> list[Diagnostic]:
    """``error``'s problems, those without a place put at ``at`` (the instant's line)."""
    return [d if d.span is not None else replace(d, span=at) for d in error.diagnostics]


def _coordinate_problems(system: ConstrainedSystem, given, at) -> list[Diagnostic]:
    """The coordinates the instant leaves out (not among the indices ``given``, those it
    names, with a number or without), unless they are as many as the configuration
    constraints fix (the dependent ones, solved from them)."""
    names, h = [str(c.func) for c in system.state.coordinates], system.holonomic
    missing = [name for i, name in enumerate(names) if i not in given]
    if not missing or len(missing) == h:
        return []
    return [Diagnostic(
        f"the operating point leaves out {len(missing)} coordinate(s) "
        f"({', '.join(missing)})" + (f" but the configuration constraints fix {h}" if h
                                     else ""), at,
        hint=f"give every coordinate but {h} (the dependent ones, solved from the "
             "constraints)" if h else "give every coordinate")]


def operating_point(system: ConstrainedSystem, model: Model, values: dict,
                    at: Span | None = None) -> OperatingPoint:
    """Complete the instant's ``values`` (model objects to expressions) into a state.

    Raises
    ------
    ModelError
        With every problem found before the state is solved (the constants without a
        value, at their declarations; the values without a number and a number of
        coordinates left out other than the configuration constraints fix, at ``at``, the
        instant's line), or the first one after: Newton's method does not converge, or
        the given rates violate the constraints (at ``at`` too).
    """
    try:
        return _operating_point(system, model, values, at)
    except ModelError as error:
        raise ModelError(located(error, at)) from None


def _operating_point(system: ConstrainedSystem, model: Model, values: dict,
                     at: Span | None) -> OperatingPoint:
    state = system.state
    substitutions = {**dict.fromkeys(model.input_symbols, sp.Integer(0)), **model.given_values,
                     **{k: v for k, v in values.items() if isinstance(k, sp.Symbol)}}
    substitutions = {k: _valued(v, substitutions) for k, v in substitutions.items()}
    # a constant no piece holds needs a value still where the instant's values hold it
    # (a rolling disc's theta' = v/r: v is told at its declaration, not the rate)
    held = set().union(*(sp.sympify(v).free_symbols for v in values.values()))
    unvalued = {p for p in system.parameters
                if (p not in system.unused or p in held) and _is_unvalued(p, substitutions)}
    problems = _constant_problems(model, system.parameters, unvalued)

    def given(keys, what):
        """The numbers of ``keys`` given at the instant; the problems of those without
        one noted (unless only constants reported already are lacking)."""
        numbers = {}
        for i, k in enumerate(keys):
            if k in values:
                name = str(base_of(k).func) + "'" * order_of(k) if k != t else "t"
                try:
                    numbers[i] = _number(values[k], substitutions, f"{what} {name}")
                except ModelError as error:
                    lacking = _valued(values[k], substitutions).free_symbols
                    if not lacking or not lacking <= unvalued:
                        problems.extend(located(error, at))
        return numbers

    time = given([t], "t").get(0, 0.0)
    coordinates = given(state.coordinates, "coordinate")
    coordinates.update({i: 0.0 for i in system.ignorable if i not in coordinates})
    speeds = given(state.speeds, "rate")
    accelerations = given([derivative(x, 1) for x in state.speeds], "acceleration")
    named = {i for i, k in enumerate(state.coordinates) if k in values}
    problems += _coordinate_problems(system, coordinates.keys() | named, at)
    if problems:
        raise ModelError(problems)
    parameters = np.array([0.0 if p in system.unused else       # no piece holds it
                           _number(substitutions.get(p, p), substitutions, f"constant {p}")
                           for p in system.parameters])
    n = len(state.u)
    zero_m = np.zeros(system.shape[2])

    def pieces(q, u, a, lam=zero_m):
        return system.evaluate(q, u, a, lam, parameters, time)

    q, dep_q = _coordinates(system, lambda q: system.closure(q, parameters, time),
                            coordinates, [str(c.func) for c in state.coordinates])
    at_q = pieces(q, np.zeros(n), np.zeros(n))
    u, dep_u = _solve_dependent(at_q["A"], at_q["b"][:, 0], speeds, n, "rates")
    at_u = pieces(q, u, np.zeros(n))
    a, _ = _solve_dependent(at_q["A"], at_u["rest"][:, 0], accelerations, n,
                            "accelerations", dep_u)
    at_a = pieces(q, u, a)
    lam = _multipliers(at_a, dep_u)
    final = pieces(q, u, a, lam)
    independent = _complement(n, dep_u)
    steady = final["E"][independent, 0] - final["A"][:, independent].T @ lam
    return OperatingPoint(q, u, a, lam, final, dep_q, dep_u,
                          float(np.linalg.norm(steady)) if steady.size else 0.0,
                          parameters, time)


def _coordinates(system, closure, given: dict, names):
    """The coordinates, the missing ones (as many as the configuration constraints)
    solved from ``g(q) = 0`` by :func:`~dynsym.eom.closure.solve_closure`; ``closure(q)``
    is ``(g, G)`` there."""
    n = len(names)
    h = system.holonomic
    missing = [i for i in range(n) if i not in given]
    q = np.array([given.get(i, 0.0) for i in range(n)])
    if not missing:
        g, G = closure(q)
        if h and np.abs(g).max() > 1e-9:
            raise ModelError(Diagnostic("the given coordinates violate the configuration "
                                        f"constraints (residual {np.abs(g).max():.3g})",
                                        hint="leave out the dependent coordinates"))
        return q, _dependent_columns(G, range(n), "coordinates") if h else ()

    def jacobian(x):
        return closure(_with(q, missing, x))[1][:, missing]

    root = solve_closure(lambda x: closure(_with(q, missing, x))[0], np.zeros(len(missing)),
                         [names[i] for i in missing], "the operating point leaves out",
                         lambda pairs: ", ".join(f"{n} = {v:.12g}" for n, v in pairs)
                         + " at the instant",
                         scale=max([1.0] + [abs(v) for v in given.values()]),
                         jacobian=jacobian)
    return _with(q, missing, root), tuple(missing)


def _with(q, indices, values):
    """``q`` with its entries ``indices`` set to ``values`` (a copy)."""
    q = np.array(q, dtype=float)
    q[list(indices)] = values
    return q


def _dependent_columns(matrix, candidates, what) -> tuple:
    """The last candidate columns that make a nonsingular block."""
    rows = matrix.shape[0]
    for chosen in combinations(sorted(candidates, reverse=True), rows):
        block = matrix[:, sorted(chosen)]
        if 1 / np.linalg.cond(block) > SINGULAR:
            return tuple(sorted(chosen))
    raise ModelError(Diagnostic(f"the constraints cannot be solved for any of the "
                                f"{what} left free", hint=f"leave out other {what}"))


def _solve_dependent(A, offset, given: dict, n: int, what: str, dependent=None):
    """``x`` with ``A x + offset = 0``: given entries kept, the dependent ones solved, the
    others zero; the dependent columns are chosen among the missing ones."""
    x = np.array([given.get(i, 0.0) for i in range(n)])
    if A.shape[0] == 0:
        return x, ()
    if dependent is None:
        missing = [i for i in range(n) if i not in given]
        pool = missing if len(missing) >= A.shape[0] else range(n)
        dependent = _dependent_columns(A, pool, what)
    if any(i in given for i in dependent):
        violation = np.abs(A @ x + offset).max()
        if violation > 1e-9:
            raise ModelError(Diagnostic(f"the given {what} violate the constraints "
                                        f"(residual {violation:.3g})",
                                        hint=f"leave out the dependent {what}"))
        return x, tuple(dependent)
    dep = list(dependent)
    x[dep] = 0.0
    x[dep] = np.linalg.solve(A[:, dep], -(A @ x + offset))
    return x, tuple(dependent)


def _multipliers(pieces: dict, dependent) -> np.ndarray:
    """``lambda`` from the dependent rows of ``E = A^T lambda``."""
    if not dependent:
        return np.zeros(0)
    dep = list(dependent)
    return np.linalg.solve(pieces["A"][:, dep].T, pieces["E"][dep, 0])
