"""The reference results answers are checked against, derived once per problem.

Every ``find`` is a target, by its name or its 1-based position; every row of the equations
of motion is a target ``eom_1``, ``eom_2``, ... (in the order they are printed, constraint rows
last; Lagrange's multipliers ``lambda_1``, ... are names an answer may use); every value a
``solve`` (or an ``impact``) finds is a target named by its unknown as printed (``My``,
``x'``; ``My_at_resting`` when the unknown was solved before at another instant), one an
answer may give but that counts only where the instructor requires it. A target knows its
kind (scalar, piecewise scalar, vector, equation or matrix), its exact values, the basis of a
vector, and the instant an answer must be evaluated at.

Examples
--------
>>> import dynsym
>>> text = ("constants m, k\\ncoordinates x\\nframe N\\npoint O\\npoint P = O + x*N.x\\n"
...         "particle P, mass m\\nspring P, O: k\\neom lagrange\\nfind vel(P, N) in N")
>>> ref = reference(dynsym.parse(text))
>>> [(t.name, t.kind) for t in ref.targets]
[('1', 'vector'), ('eom_1', 'equation')]
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import sympy as sp

from ..model.model import Constant, Model
from ..output.printing import text
from ..eom.equations import solved_for
from ..queries.derive import derive
from ..expr.instant import at_instant
from ..queries.results import FindResult, Results
from ..trace.eom import row_terms
from ..units.registry import dimension_of_unit
from .equivalence import same

#: Queries whose value is an equation ``value = 0`` (checked up to a nonzero factor).
EQUATION_QUERIES = frozenset({"eom"})

#: Queries whose entries are a set of values in no order an answer can know (checked in
#: any order): the eigenvalues come in whatever order the algebra gives them.
UNORDERED_QUERIES = frozenset({"eigenvalues", "natural_frequencies", "principal_moments"})


@dataclass(frozen=True)
class Term:
    """A labelled part of a vector result (transport, Coriolis, ...) in the target's basis."""

    name: str
    formula: str
    components: tuple


@dataclass(frozen=True)
class Target:
    """One result an answer may name."""

    name: str
    kind: str                    # "scalar", "piecewise", "vector", "equation" or "matrix"
    values: tuple                # 1 value (scalar, equation: value = 0), 3 components, entries
    query: str = ""
    via: str | None = None       # a find's moving frame, ``vel(P, N) via B from Q``'s B
    via_origin: str | None = None    # ... and its origin Q, as written
    frame: str | None = None     # the basis of a vector
    shape: tuple = ()            # rows, columns of a matrix
    at: tuple = ()               # (target, value) pairs an answer is evaluated at
    terms: tuple[Term, ...] = ()
    dimension: object = None     # the result's dimension, in a problem with units
    unit: str | None = None      # ... the unit it is shown in ("ft/s"; "in" for x [in])
    scale: object = 1            # ... and that unit's factor to the system's (1/12)
    unordered: bool = False      # a matrix whose entries may be given in any order
    constraints: tuple = ()      # an equation's: the constraint rows (= 0, accelerations)
    dependent: tuple = ()        # ... and the dependent accelerations they fix
    rates: tuple = ()            # (dependent speed, value): what the constraints fix it to
    optional: bool = False       # counted only where required (a solve's value, a row
    #                              of the equations of motion a find asks for already)

    def eliminated(self, expr) -> sp.Expr:
        """``expr`` with the dependent accelerations the constraint rows fix put in, then
        the dependent speeds the constraints fix (:attr:`rates`): an equation of motion of
        a constrained model holds them (a disc rolling in a cylinder, ``-r phi'' + 2 (R -
        r) theta'' + 2 g sin(theta)``), a textbook's is written without (``3 (R - r)
        theta'' + 2 g sin(theta)``); so may any result with rates (a wheel's spin
        ``phi'``, written ``-x'/R``)."""
        return sp.sympify(expr).xreplace(self._dependent_values).xreplace(dict(self.rates))

    @functools.cached_property
    def manifold_row(self):
        """The (equation) target's row with the dependent accelerations and speeds the
        constraints fix put in (:meth:`eliminated`), once per target; ``None`` where the
        model fixes none, or where that row is zero by its value: a constraint row itself
        (a crank's, with its dependent speeds put in, is a sum of sines that cancel), which
        any combination of the constraints, by any factor, would match."""
        if not (self.dependent or self.rates):
            return None
        row = self.eliminated(self.values[0])
        return None if same(row, 0).equal else row

    @functools.cached_property
    def _dependent_values(self) -> dict:
        return solved_for(self.constraints, self.dependent)

    @property
    def description(self) -> str:
        """What kind of answer is expected, in words."""
        if self.kind == "vector":
            return f"a vector (in {self.frame}'s basis, or with unit vectors)"
        if self.kind == "matrix":
            return f"a {self.shape[0]}x{self.shape[1]} matrix [[...], ...]"
        if self.kind == "piecewise":
            return "a scalar (a piecewise one is cases(a if x < 0, b otherwise))"
        return "an equation" if self.kind == "equation" else "a scalar"


def _find_target(find: FindResult) -> Target:
    unit, scale = find.declared or (find.unit, 1)
    common = dict(name=find.label, query=find.query, via=find.via, via_origin=find.via_origin,
                  at=find.at, unit=unit, scale=scale,
                  dimension=None if find.unit is None else dimension_of_unit(find.unit))
    if find.is_vector:
        terms = tuple(Term(t.name, t.formula, t.components) for t in find.terms)
        if not terms and find.derivation is not None and find.derivation.steps:
            # the last step's labelled terms add up to the result (trace.kinematics); a
            # single nonzero term is the whole result and names nothing
            last = [t for t in find.derivation.steps[-1].terms if t.formula]
            if sum(not t.is_zero for t in last) > 1:
                terms = tuple(Term(t.kind, t.formula, t.value) for t in last)
        return Target(kind="vector", values=find.components, frame=find.frame, terms=terms,
                      **common)
    func = find.query.split("(", 1)[0]
    if find.matrix is not None:
        shape = (len(find.matrix), len(find.matrix[0]) if find.matrix else 0)
        return Target(kind="matrix", values=tuple(e for row in find.matrix for e in row),
                      shape=shape, unordered=func in UNORDERED_QUERIES, **common)
    value = sp.piecewise_fold(sp.sympify(find.value))
    kind = "equation" if func in EQUATION_QUERIES else \
        "piecewise" if isinstance(value, sp.Piecewise) else "scalar"
    return Target(kind=kind, values=(value,), **common)


@dataclass(frozen=True, eq=False)
class Reference:
    """A problem's model and its targets, in file order (then the equations of motion)."""

    model: Model
    targets: tuple[Target, ...]

    def __getitem__(self, name: str) -> Target:
        for target in self.targets:
            if target.name == name:
                return target
        raise KeyError(name)

    def __contains__(self, name: str) -> bool:
        return any(t.name == name for t in self.targets)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(t.name for t in self.targets)

    @property
    def counted(self) -> tuple[str, ...]:
        """The targets that count by default: all but the optional ones (solves' values,
        the rows of the equations of motion that a find ``eom(q)`` asks for already)."""
        return tuple(t.name for t in self.targets if not t.optional)


def reference(model: Model, results: Results | None = None) -> Reference:
    """The targets of ``model``: its finds (derived now, with their derivations, unless
    ``results`` are given) and the rows of its equations of motion. A vector's labelled
    terms (named in feedback) are those of its ``via`` decomposition, else of the last
    step of its derivation; an equation of motion's are its terms by physical origin
    (:func:`dynsym.trace.eom.row_terms`)."""
    results = derive(model, explain=True) if results is None else results
    targets = [_find_target(f) for f in results.finds]
    targets += _solve_targets(model, results.solutions, {t.name for t in targets})
    eom, given = results.eom, model.given_values    # as the finds are: values put in
    dependent = eom.dependent_accelerations if eom is not None else ()
    constraints = eom.constraint_rows() if dependent else ()
    fixed = fixed_speeds(model)
    targets = [_with_constraints(t, dependent, constraints, given, fixed) for t in targets]
    if eom is not None:
        # a row a find asks for already (``find EOM = eom(phi)``, the file's eom line
        # choosing its method) is optional: one equation is not scored twice
        asked = {f.query for f in results.finds if not f.instant and not f.inline}
        rows = eom.rows()
        origins = (row_terms(results.eom_derivation) if results.eom_derivation is not None
                   else [[] for _ in rows])
        units = results.eom_units or (None,) * len(rows)
        for i, (row, terms, unit, of) in enumerate(zip(rows, origins, units, eom.labels),
                                                   start=1):
            named = tuple(Term(label, "", (at_instant(value, {}, given),))
                          for label, value in terms)
            targets.append(_with_constraints(
                Target(f"eom_{i}", "equation", (at_instant(row, {}, given),),
                       query=f"equation of motion {i} ({of})", terms=named, unit=unit,
                       dimension=unit and dimension_of_unit(unit),
                       optional=f"eom({of})" in asked),
                dependent, constraints, given, fixed))
        model = _with_multipliers(model, eom.multipliers)
    return Reference(model, tuple(targets))


def _solve_targets(model: Model, solutions, taken: set) -> list[Target]:
    """A scalar target for each value of ``solutions`` (:class:`SolveResult`), named by
    its unknown as printed, with ``_at_`` and its instant's name where that name is
    ``taken``; optional; evaluated at the solve's instant with the values solved there
    before it."""
    targets: list[Target] = []
    known: dict = {}                          # instant -> its values so far
    for solution in solutions:
        at = known.setdefault(solution.instant, dict(model.instant(solution.instant).values))
        for (unknown, value), (_, _, unit), factor in zip(solution.values,
                                                          solution.unit_values,
                                                          solution.scales):
            name = text(unknown)
            if name in taken:
                name = f"{name}_at_{solution.instant}"
            taken.add(name)
            value = sp.piecewise_fold(sp.sympify(value))
            targets.append(Target(
                name, "piecewise" if isinstance(value, sp.Piecewise) else "scalar", (value,),
                query=f"{solution.kind} {text(unknown)} at {solution.instant}",
                at=tuple(at.items()), unit=unit, scale=factor, optional=True,
                dimension=None if unit is None else dimension_of_unit(unit)))
        at.update(solution.values)
    return targets


def _with_constraints(target: Target, dependent: tuple, constraints: tuple,
                      given: dict, fixed: dict) -> Target:
    """``target`` with the dependent speeds the constraints fix (``fixed``, those its
    instant does not give) and, an equation, with the constraint rows of the equations of
    motion (at the target's instant) and the dependent accelerations they fix
    (:attr:`~dynsym.eom.equations.EquationsOfMotion.dependent_accelerations`: none where
    every speed has a row, as Lagrange's equations with multipliers)."""
    at = dict(target.at)
    rates = tuple((u, at_instant(value, at, given)) for u, value in fixed.items()
                  if u not in at)
    if target.kind == "piecewise":
        return target
    if target.kind != "equation" or not dependent:
        return replace(target, rates=rates)
    return replace(target, constraints=tuple(at_instant(row, at, given) for row in constraints),
                   dependent=tuple(a for a in dependent if a not in at), rates=rates)


#: The most operations the constraints' velocity form may hold for :func:`fixed_speeds` to
#: solve it (a rolling wheel's 6, a ball in a bowl's 512; the Whipple bicycle's 7059 took
#: sympy more than 10 minutes, in every check of it).
FIXED_SPEEDS_OPS = 1000


def fixed_speeds(model: Model) -> dict:
    """``{dependent speed: value}``: the speeds the constraints fix in velocity form, solved
    in the others, the dependent ones chosen as the equations of motion choose them
    (:func:`~dynsym.eom.constraints.dependent_speeds`): a wheel rolling on level ground,
    ``phi' = -x'/R``. Empty without constraints, where they do not fix them, or where
    they are longer than :data:`FIXED_SPEEDS_OPS` (answers are then compared with the
    dependent speeds as written).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("constants R > 0\\ncoordinates x, phi\\nframe N\\n"
    ...                  "frame D = rotate(N, z, phi)\\npoint O\\npoint G = O + x*N.x + R*N.y\\n"
    ...                  "point C = G - R*N.y\\nbody wheel: frame D, center G, mass 1, "
    ...                  "inertia disc(R)\\nrolls wheel on N at C\\n")
    >>> fixed_speeds(m)
    {Derivative(phi(t), t): -Derivative(x(t), t)/R}
    """
    if not model.constraints:
        return {}
    from ..eom.constraints import dependent_speeds, velocity_form
    from ..eom.state import State
    state = State.of(model)
    A, b = velocity_form(model, state)
    dependent = dependent_speeds(state, A)[1]
    speeds = state.algebra.Matrix(list(state.us))
    rows, us = state.back_matrix(A * speeds + b), state.back_matrix(speeds)
    if sum(sp.count_ops(row) for row in rows) > FIXED_SPEEDS_OPS:
        return {}
    return solved_for(list(rows), [us[i] for i in dependent])


def _with_multipliers(model: Model, multipliers) -> Model:
    """``model`` with the multipliers of its equations declared, so that answers name them
    (``lambda_1``) as the printed equations do."""
    for symbol in multipliers:
        if model.kind_of(str(symbol)) is None:
            model = model.add(Constant(str(symbol), symbol))
    return model


__all__ = ["EQUATION_QUERIES", "Reference", "Target", "Term", "reference"]
