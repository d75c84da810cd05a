"""Answer a model's queries: evaluate every ``find`` and ``solve`` in file order.

A ``find`` is evaluated symbolically, expressed in its frame's basis, evaluated at its
instant (values of the named instant, as extended by earlier ``solve`` statements, then the
inline ``at`` values, then the constants' given values) and simplified; a decimal given
value (``g = 9.81``) is put in after simplification. A ``solve`` adds its
solution to its instant for the statements after it. (:func:`dynsym.queries.derive.derive`
imports this module only for a model that asks something: the solver and what it
brings are not needed to derive the equations of motion alone.)

Examples
--------
>>> import dynsym
>>> m = dynsym.parse("constants r\\ncoordinates q\\nframe N\\nframe A = rotate(N, z, q)\\n"
...                  "point O\\npoint P = O + r*A.x\\nfind vel(P, N) in N at q = 0, q' = 2\\n")
>>> answered(m, m.queries, {}, ErrorCollector())[0].components
(0, 2*r, 0)
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from .. import trace
from ..closedform.impact import Impact, impact_instant
from ..errors import Diagnostic, DynsymError, ErrorCollector, KinematicsError, LimitError
from ..expr.evaluate import Evaluator
from ..expr.values import Kind, Value
from ..expr.radicals import root_forms
from ..dsl.nodes import Name, unparse
from ..kinematics import moving_frame
from ..model.model import Find, Instant, Model, Solve
from ..trace.substitution import substitution_step
from ..expr.instant import PowerTooLarge, at_instant, split_decimals
from .dimensions import declared, value_units
from .functions import FUNCTIONS
from .results import FindResult, SolveResult, TermResult
from ..output.signs import textbook_signs
from ..expr.simplify import single_angle_forms, tidy
from .solve import dependent_values, solve


_UNDEFINED = (sp.zoo, sp.nan, sp.oo, -sp.oo)


def _undefined(expr) -> bool:
    return any(expr.has(u) for u in _UNDEFINED)


class _Finisher:
    """Evaluate an expression at a find's instant, then simplify (the signs of its sums as
    :func:`~dynsym.output.signs.textbook_signs` writes them where that adds no minus sign to
    a product: ``(a - l*alpha'^2)*cos(alpha)``, ``(l - y)^2``). A constant whose given
    value is a decimal (``g = 9.81``) is put in after simplification, so that its value does
    not scale every coefficient: ``L*m*(... + 29.43*sin(theta))/6`` rather than ``L*m*(...
    + 2943*sin(theta))/600`` (the others before, as they may simplify the expression)."""

    def __init__(self, model: Model, values: dict, simplify: bool):
        self.model, self.values, self.simplify = model, values, simplify
        self.early, self.late = split_decimals(model.given_values) if simplify else \
            (model.given_values, {})

    def __call__(self, expr, span):
        return self.group([expr], span)[0]

    def group(self, exprs, span) -> tuple:
        """Results read together (a vector's components, a matrix's entries), each as
        :meth:`__call__` gives it, with one convention for their angles
        (:func:`~dynsym.expr.simplify.single_angle_forms`: ``sin(2*theta)`` is
        ``2*sin(theta)*cos(theta)`` next to a ``cos(theta)^2``)."""
        exprs = list(exprs)
        try:
            results = [at_instant(e, self.values, self.early) for e in exprs]
            if self.simplify:
                results = single_angle_forms(tidy(r) for r in results)
            results = [at_instant(r, {}, self.late) for r in results]
            if self.simplify:
                results = [textbook_signs(r, differences=False) for r in results]
        except PowerTooLarge as exc:
            raise LimitError(Diagnostic(str(exc), span)) from None
        return tuple(self._defined(r, e, span) for r, e in zip(results, exprs))

    def _defined(self, result, expr, span):
        """``result``, or ``expr`` put in at the instant after simplification where the
        result is undefined there (a 0/0 that cancels); an error where that is too."""
        if _undefined(result):           # e.g. 0/0 that cancels before substitution
            result = at_instant(tidy(expr), self.values, self.model.given_values)
        if _undefined(result):
            raise KinematicsError(Diagnostic(
                "the result is undefined at this instant (a division by zero)", span,
                hint="a rotation rate or a speed may be zero here"))
        return result


def _decomposition(model: Model, find: Find):
    """The labelled terms of ``find vel/acc(P, A) via B [from Q]``."""
    ev = Evaluator(model, functions=FUNCTIONS)
    point, frame = (ev.evaluate(arg).data for arg in find.expr.args)
    origin = find.via_origin or model.origin_of(find.via)
    split = (moving_frame.velocity_terms if find.expr.func == "vel"
             else moving_frame.acceleration_terms)
    return split(model.kinematics, point, frame, find.via, origin)


def _closed_form_steps(model: Model, find: Find, evaluated: Value, result: tuple,
                       setting: str = "") -> tuple:
    """The steps of the closed-form answers in ``find``, ending, when the find does more
    than call one closed-form function, with the substitution of their results."""
    if [call for call, _ in evaluated.results] in ([], [find.expr]):
        return evaluated.steps
    return evaluated.steps + (substitution_step(model, find.expr, find.name,
                                                evaluated.results, result, setting),)


def evaluate_find(model: Model, find: Find, instants: dict[str, Instant],
                  simplify: bool = True, explain: bool = False) -> FindResult:
    """The result of one ``find`` at its instant (with its derivation if ``explain``)."""
    values = dict(instants[find.instant].values) if find.instant else {}
    values.update(find.values.values)
    k = model.kinematics
    parts = _decomposition(model, find) if find.via else None
    evaluated = (Value(Kind.VECTOR, moving_frame.total(parts)) if parts is not None else
                 Evaluator(model, instants=instants, functions=FUNCTIONS).evaluate(find.expr))
    value = evaluated.data
    if values:                       # the dependent rates the constraints fix there
        values.update(dependent_values(model, _entries(value, model, find), values))
    finish = _Finisher(model, values, simplify)
    terms = ()
    if parts is not None:
        basis = find.frame or model.newtonian.name
        terms = tuple(TermResult(p.name, p.formula, p.latex,
                                 finish.group(k.express(p.value, basis), find.span),
                                 basis)
                      for p in parts)
    common = dict(index=find.index, query=unparse(find.expr), name=find.name,
                  terms=terms, at=tuple(values.items()), instant=find.instant,
                  inline=find.values.values, unit=find.unit, span=find.span,
                  inline_units=tuple(zip(*_shown_units(model, find.values.values))),
                  via=find.via, via_origin=find.via_origin,
                  declared=declared(model, find.expr.ident) if isinstance(find.expr, Name) else ())
    if isinstance(value, sp.MatrixBase):
        entries = root_forms(finish.group((e for row in value.tolist() for e in row), find.span))
        rows = tuple(entries[i:i + value.cols] for i in range(0, len(entries), value.cols))
        steps = _closed_form_steps(model, find, evaluated, (sp.ImmutableMatrix(rows),))
        return FindResult(matrix=rows, steps=steps, **common)
    if isinstance(value, sp.Basic):
        value = finish(value, find.span)
        return FindResult(value=value, steps=_closed_form_steps(model, find, evaluated, (value,)),
                          **common)
    basis = find.frame or model.newtonian.name
    components = root_forms(finish.group(k.express(value, basis), find.span))
    derivation = (trace.explain(model, find, lambda c: finish(c, find.span), components)
                  if explain else None)
    steps = _closed_form_steps(model, find, evaluated, components, f"components in {basis}")
    return FindResult(frame=basis, components=components, derivation=derivation, steps=steps,
                      **common)


def _entries(value, model: Model, find: Find) -> list:
    """The scalars of a find's value: itself, a matrix's entries or a vector's components
    (and the labelled terms' of a decomposition)."""
    if isinstance(value, sp.MatrixBase):
        return list(value)
    if isinstance(value, sp.Basic):
        return [value]
    return list(model.kinematics.express(value, find.frame or model.newtonian.name))


def _solved(model: Model, instant: str, values: tuple, **given) -> SolveResult:
    """The result of a ``solve`` or an impact, each value with its unit (a bare constant
    or coordinate's the one it was declared in, see :meth:`FindResult.shown`)."""
    units, factors = _shown_units(model, values)
    return SolveResult(instant, values, units=units, factors=factors, **given)


def _shown_units(model: Model, values) -> tuple[tuple, tuple]:
    """``(units, factors)`` of the values given to targets, as they are shown: each in
    its system's unit, a bare constant or coordinate's in the one it was declared in
    (``factors`` convert from that unit to the system's); ``((), ())`` without units."""
    units = value_units(model, (target for target, _ in values))
    shown = [declared(model, _name(target)) for target, _ in values] if units else []
    return (tuple(d[0] if d else u for d, u in zip(shown, units)),
            tuple(d[1] if d else 1 for d in shown))


def _name(target) -> str | None:
    """The name of a constant's symbol or a coordinate's function of time, else None."""
    if isinstance(target, sp.Symbol):
        return target.name
    if isinstance(target, sp.core.function.AppliedUndef):
        return target.func.__name__
    return None


def _settled(instant: Instant, solved) -> Instant:
    """``instant`` with a solve's ``solved`` values added and put into the values that
    hold them (``phi' = Omega`` at a steady precession whose ``Omega`` is solved there)."""
    found = dict(solved)
    values = tuple((k, at_instant(v, found)) for k, v in instant.values)
    return replace(instant, values=values).merged(Instant(None, solved))


def instant_with_solves(model: Model, name: str) -> Instant:
    """The instant ``name`` as the statements after the file's last ``solve`` at it see
    it: the solutions of the solves at it, in file order, added (what ``dynsym
    eigenvalues`` linearizes about).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse('''
    ... constants m = 1, g = 10, l = 1, w
    ... coordinates theta, phi
    ... frame N
    ... frame A = rotate(N, z, phi)
    ... frame B = rotate(A, y, theta)
    ... point O
    ... point P = O - l*B.z
    ... particle P, mass m
    ... gravity -g*N.z
    ... eom kane
    ... instant cone: theta = pi/3, phi' = w, theta' = 0, theta'' = 0
    ... solve w at cone: eom(theta) = 0 where w > 0
    ... ''')
    >>> [str(v) for k, v in instant_with_solves(m, "cone").values if str(k) != "theta(t)"]
    ['2*sqrt(5)', '0', '0', '2*sqrt(5)']
    """
    instants = {i.name: i for i in model.instants}
    errors = ErrorCollector()
    answered(model, [query for query in model.queries
                      if isinstance(query, Solve) and query.instant == name], instants, errors)
    errors.raise_if_any(DynsymError)
    return instants[name]


def _answer(model: Model, query, instants: dict, simplify: bool, explain: bool):
    """The result of one query; an impact or a solve also settles its instant's values
    in ``instants`` for the queries after it."""
    if isinstance(query, Impact):
        instants[query.name], steps = impact_instant(model, query, instants)
        return _solved(model, query.name, instants[query.name].values, span=query.span,
                       steps=steps, kind="impact")
    if isinstance(query, Solve):
        solution = solve(model, query, instants)
        instants[query.instant] = _settled(instants[query.instant], solution.values)
        return _solved(model, query.instant, solution.values, span=query.span)
    return evaluate_find(model, query, instants, simplify, explain)


def answered(model: Model, queries, instants: dict, errors: ErrorCollector,
             simplify: bool = True, explain: bool = False) -> list:
    """The results of ``queries`` in order (:func:`_answer`), each problem collected in
    ``errors`` at its statement; the queries at an instant whose solve failed are
    skipped (``instants``: the model's by name, each settled by the solves at it).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("frame N\\nframe A = rotate(N, z, 2*t)\\nfind angvel(A, N) in A\\n")
    >>> [r.components for r in answered(m, m.queries, {}, ErrorCollector())]
    [(0, 0, 2)]
    """
    failed: set[str] = set()
    items = []
    for query in queries:
        if getattr(query, "instant", None) in failed:
            continue
        try:
            items.append(_answer(model, query, instants, simplify, explain))
        except DynsymError as exc:
            errors.extend(exc, at=query.span)
            if isinstance(query, Solve):
                failed.add(query.instant)
    return items


