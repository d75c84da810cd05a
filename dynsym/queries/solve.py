"""Solve for unknowns at an instant: rates, accelerations, angles, constants.

The seed's instant problems (1.6, 1.11b, 1.16, 1.17) ask for unknown rates at one
configuration. Each equation (a vector equation gives its three components) is evaluated
symbolically, the instant's values are substituted, and the unknowns are solved in order
of their derivative order: angles first, then the rates they fix, then the accelerations
the rates fix. Velocity equations are then linear in the rates and acceleration equations
linear in the accelerations, as in the seed. Several roots are filtered by the ``where``
conditions; more than one survivor is an error that lists them.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... coordinates theta
... frame N
... point O
... point P = O + 2*cos(theta)*N.x + 2*sin(theta)*N.y
... instant I: theta = pi/6
... solve theta', theta'' at I: dot(acc(P, N), N.x) = 0, mag(acc(P, N)) = 36 where dot(vel(P, N), N.x) < 0
... ''')
>>> sol = solve(m, m.queries[0], {"I": m.instant("I")})
>>> [str(v) for _, v in sol.values]
['3', '-9*sqrt(3)']
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations

import sympy as sp

from ..budget import OverBudget, cpu_budget
from ..errors import Diagnostic, SolveError, Span
from ..expr.evaluate import RELATIONS, Evaluator
from ..dsl.nodes import unparse
from ..expr.values import Kind
from ..eom import derive_eom
from ..eom.equations import solved_for
from ..model.model import Equation, Instant, Model, Solve
from ..model.symbols import base_of, derivative, freeze, order_of, t
from ..model.vector import Vector
from ..output.printing import text
from ..output.signs import shared_denominators, textbook_signs
from ..expr.instant import at_instant, split_decimals
from ..expr.simplify import is_zero, single_angle_forms, tidy
from .functions import FUNCTIONS


@dataclass(frozen=True)
class Solution:
    """The values a ``solve`` found, in the order of its unknowns."""

    unknowns: tuple
    values: tuple[tuple[sp.Expr, sp.Expr], ...]
    instant: str
    span: Span | None = field(default=None, compare=False, repr=False)


def _fail(span, message: str, hint: str | None = None):
    raise SolveError(Diagnostic(message, span, hint=hint))


def _residuals(model: Model, eq: Equation, values: dict, instants: dict) -> list:
    evaluator = Evaluator(model, instants=instants, functions=FUNCTIONS)
    left, right = evaluator.sides(eq.left, eq.right)
    given = split_decimals(model.given_values)[0]
    if left.kind is not Kind.VECTOR:
        return [at_instant(left.data - right.data, values, given)]
    difference = left.data - right.data
    frames = dict.fromkeys([model.newtonian.name, *(frame for frame, _ in difference.parts)])
    return list(min((tuple(at_instant(c, values, given)
                           for c in model.kinematics.express(difference, frame))
                     for frame in frames), key=_size))


def _size(components) -> int:
    """The operations of a vector equation's components, expanded: its components are
    taken in the frame where they are fewest (the Newtonian frame first, then the frames
    the vectors are written in), so that ``s*R.x = 7*N.x + 5*R.x + 5*R.y`` is solved in
    ``R`` as ``s = 7*cos(phi) + 5, 7*sin(phi) = 5`` rather than as products of ``s`` with
    sines and cosines of ``phi``, which sympy may not solve."""
    return sum(sp.count_ops(sp.expand(c)) for c in components)


def dependent_values(model: Model, exprs, values: dict, unknowns=()) -> dict:
    """The rates and accelerations of the dependent speeds that ``exprs`` hold and neither
    the instant (``values``) gives nor a solve asks for (``unknowns``), as the constraints
    fix them at the instant: the rates by the velocity constraints (where the speeds are
    the coordinates' rates), then the accelerations by the constraint rows (a disc rolling
    in a circle: ``eom(phi)`` holds ``x''`` and ``y''``, which follow from the spin and the
    yaw; a four-bar at rest with its crank given: the other bars' rates are 0). Empty in a
    model without constraints or masses.

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> m = dynsym.parse("coordinates x, y\\nframe N\\npoint O\\n"
    ...                  "point P = O + x*N.x + y*N.y\\nparticle P, mass 1\\n"
    ...                  "constraint y = 2*x")
    >>> x, y = coordinate("x"), coordinate("y")
    >>> dependent_values(m, [derivative(y, 1)], {derivative(x, 1): 3})
    {Derivative(y(t), t): 6, Derivative(y(t), (t, 2)): 2*Derivative(x(t), (t, 2))}
    """
    if not model.constraints or not model.masses:
        return {}
    free = {d for e in exprs for d in sp.sympify(e).atoms(sp.Derivative)
            if d not in values and d not in unknowns}
    if not free:
        return {}
    eom = derive_eom(model)
    given = split_decimals(model.given_values)[0]

    def open_(symbols):
        return [s for s in symbols if s not in values and s not in unknowns]
    fixed: dict = {}
    rates = open_(derivative(base_of(a), 1) for a in eom.dependent_accelerations)
    if rates and not eom.speeds:
        rows = [at_instant(c.residual.diff(t) if c.kind == "configuration" else c.residual,
                           values, given) for c in model.constraints]
        fixed = solved_for(rows, rates)
    accelerations = open_(eom.dependent_accelerations)
    if accelerations:
        rows = [at_instant(at_instant(r, values, given), fixed) for r in eom.constraint_rows()]
        fixed.update(solved_for(rows, accelerations))
    return fixed if free & set(fixed) else {}


def _real_root(difference) -> sp.Expr:
    """``difference`` with its one square root of a quantity of unknown sign written as a
    positive symbol: a real solution (a rate, a coordinate) that holds that root alone
    needs the quantity nonnegative, so ``sqrt(g/(l cos(th0)))`` is positive where it is a
    solution at all. With no such root, or several (two imaginary ones make a real
    product), ``difference`` itself."""
    roots = {p.base for p in difference.atoms(sp.Pow)
             if p.exp in (sp.S.Half, -sp.S.Half) and not p.base.is_nonnegative}
    if len(roots) != 1:
        return difference
    (quantity,) = roots
    root = sp.Dummy("root", positive=True)
    written = difference.xreplace({quantity ** sp.S.Half: root, quantity ** -sp.S.Half: 1 / root})
    return written if written.is_real and not written.has(quantity) else difference


def _arc_cosine(value) -> sp.Expr:
    """sympy's solution ``2*atan(X)`` of an equation in an angle's sine and cosine (by the
    tangent of the half angle), ``X`` nonnegative (its square roots taken real), as the arc cosine of
    its cosine ``(1 - X^2)/(1 + X^2)`` where that is shorter: ``2*atan(X)`` lies in
    ``[0, pi)``, where ``acos(cos(x)) = x`` (``acos(m*g/(4*k*l))``, not
    ``2*atan(sqrt((4*k*l - g*m)/(4*k*l + g*m)))``); its negative likewise."""
    sign, half = (-1, -value) if value.could_extract_minus_sign() else (1, value)
    ratio = half / 2
    if not isinstance(ratio, sp.atan):
        return value
    (x,) = ratio.args
    roots = {r: sp.Dummy(positive=True) for r in x.atoms(sp.Pow) if r.exp in (sp.S.Half, -sp.S.Half)}
    if not x.xreplace(roots).is_nonnegative:       # (a root is real where x is)
        return value
    written = sign * sp.acos(sp.factor(sp.simplify((1 - x**2) / (1 + x**2))))
    return written if sp.count_ops(written) < sp.count_ops(value) else value


#: An inverse sine, cosine or tangent of an argument of known sign ``s``, as its value at
#: 0 and its slope: ``acos(x)`` with ``x > 0`` is ``pi/2 - p`` with ``0 < p < pi/2``.
_INVERSE_TRIG = {sp.asin: (0, 1), sp.atan: (0, 1), sp.acos: (sp.pi / 2, -1)}


def _inverse_trig_sides(difference) -> sp.Expr:
    """``difference`` with each inverse sine, cosine or tangent of an argument of known
    sign written as its value at 0 plus or minus ``p = (pi/2) r/(1 + r)``, ``r > 0``, which
    lies strictly between 0 and ``pi/2``: a real solution has its argument inside the
    domain, not at its ends (as :func:`_real_root` takes a root positive), so
    ``acos(m g/(4 k l))`` is between 0 and ``pi/2`` for positive constants."""
    sides = {}
    for call in difference.atoms(*_INVERSE_TRIG):
        base, slope = _INVERSE_TRIG[call.func]
        sign = 1 if call.args[0].is_positive else -1 if call.args[0].is_negative else 0
        if sign:
            r = sp.Dummy("r", positive=True)
            sides[call] = base + slope * sign * sp.pi / 2 * r / (1 + r)
    return sp.simplify(difference.xreplace(sides)) if sides else difference


def _decide(relation, span, text: str) -> bool:
    verdict = relation
    if verdict not in (sp.true, sp.false):
        difference = sp.simplify(relation.lhs - relation.rhs)
        verdict = relation.func(difference, 0)
        for written in (_real_root(difference), _inverse_trig_sides(difference)):
            if verdict not in (sp.true, sp.false):
                verdict = relation.func(written, 0)
    if verdict not in (sp.true, sp.false):
        _fail(span, f"cannot decide the condition '{text}' for a candidate solution",
              hint="give numeric values, or declare signs of constants (constants a > 0)")
    return bool(verdict)


def solve(model: Model, query: Solve, instants: dict[str, Instant]) -> Solution:
    """Solve ``query`` using the values of its instant (as updated by earlier solves).

    Raises
    ------
    SolveError
        No solution, more than one, or an unknown that the equations do not fix.
    """
    values = dict(instants[query.instant].values)
    clash = [u for u in query.unknowns if u in values]
    if clash:
        _fail(query.span, f"{clash[0]} already has a value in instant {query.instant}")
    residuals = [r for eq in query.equations
                 for r in _residuals(model, eq, values, instants)]
    fixed = dependent_values(model, residuals, values, query.unknowns)
    residuals = [at_instant(r, fixed) for r in residuals] if fixed else residuals
    bundle, back = freeze(sp.Tuple(*residuals, *query.unknowns))
    frozen = list(bundle[:len(residuals)])
    unknowns = list(bundle[len(residuals):])
    order = {u: order_of(orig) for u, orig in zip(unknowns, query.unknowns)}

    branches = [{}]
    for level in sorted(set(order.values())):
        next_branches = []
        for branch in branches:
            equations = [_simplest(e.xreplace(branch)) for e in frozen]
            equations = [e for e in equations if e != 0]
            stage = [e for e in equations
                     if e.free_symbols & set(unknowns)
                     and max(order[u] for u in e.free_symbols & set(unknowns)) == level]
            wanted = sorted({u for e in stage for u in e.free_symbols if u in order
                             and u not in branch}, key=str)
            if not stage:
                next_branches.append(branch)
                continue
            found = _solve_stage(stage, wanted, query.span, back)
            for solution in found:
                merged = {**{u: v.xreplace(solution) for u, v in branch.items()}, **solution}
                next_branches.append(merged)
        branches = next_branches

    complete = []
    for branch in map(_real, branches):
        if branch is None or not all(is_zero(e.xreplace(branch)) for e in frozen):
            continue
        missing = [u for u in unknowns if u not in branch
                   or branch[u].free_symbols & set(unknowns)]
        if missing:
            names = ", ".join(text(back.get(u, u)) for u in missing)
            _fail(query.span, f"the equations do not determine {names}",
                  hint="add equations, or give more values at the instant")
        complete.append(branch)
    if not complete:
        absent = [back.get(u, u) for u in unknowns if not any(e.has(u) for e in frozen)]
        loaded = [u for u in absent if any(u in c.free_symbols for load in model.loads
                                           for _, part in getattr(load, "vector", Vector()).parts
                                           for c in part)]
        _fail(query.span, "the equations have no solution at this instant" + (
            f"; {', '.join(map(text, absent))} "
            f"{'appears' if len(absent) == 1 else 'appear'} in none of them" if absent else ""),
            hint="a load acts on a body (newton(B), euler(B, P)) at its mass centre or at a "
                 "point fixed in the body's frame" if loaded else
                 "solve for unknowns the equations hold" if absent else None)

    decimals = split_decimals(model.given_values)[1]     # put in after simplification
    solutions = [tuple(at_instant(v, {}, decimals) for v in shared_denominators(
        textbook_signs(v, differences=False)
        for v in single_angle_forms(tidy(_arc_cosine(b[u].xreplace(back))) for u in unknowns)))
        for b in complete]                         # (signed as a find's value is)
    evaluator = Evaluator(model, instants=instants, functions=FUNCTIONS)
    for cond in query.conditions:
        condition = f"{unparse(cond.left)} {cond.op} {unparse(cond.right)}"
        kept = []
        for sol in solutions:
            point = dict(values)
            point.update(zip(query.unknowns, sol))
            lhs, rhs = (at_instant(evaluator.scalar(side), point, model.given_values)
                        for side in (cond.left, cond.right))
            if _decide(RELATIONS[cond.op](lhs, rhs), cond.span, condition):
                kept.append(sol)
        solutions = kept
    unique = list(dict.fromkeys(solutions))
    if not unique:
        _fail(query.span, "no solution satisfies the 'where' conditions")
    if len(unique) > 1:
        listing = "; ".join(", ".join(f"{text(u)} = {text(v)}"
                                      for u, v in zip(query.unknowns, s))
                            for s in unique)
        _fail(query.span, f"{len(unique)} solutions: {listing}",
              hint="add a 'where' condition that picks one (e.g. where "
                   f"{_separating(query.unknowns, unique)})")
    return Solution(query.unknowns, tuple(zip(query.unknowns, unique[0])), query.instant,
                    span=query.span)


def _real(solution: dict) -> dict | None:
    """``solution`` with each number sympy left in complex form, such as
    ``I*(log(7) - log(5*I - 2*sqrt(6)))``, written as the real number it is; ``None`` when
    one is not real (the unknowns are: the solution is not one).

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> _real({x: sp.I*(sp.log(7) - sp.log(5*sp.I - 2*sp.sqrt(6))), y: sp.Integer(2)})
    {x: pi - atan(5*sqrt(6)/12), y: 2}
    >>> _real({x: 1 + sp.I}) is None
    True
    """
    real = {}
    for unknown, value in solution.items():
        if value.is_number and value.has(sp.I):
            number = complex(value.evalf(30))
            if abs(number.imag) > 1e-12 * max(1.0, abs(number.real)):
                return None
            value = sp.simplify(sp.expand_complex(value))
            if value.has(sp.I):
                value = sp.re(value)
        real[unknown] = value
    return real


#: CPU seconds to decide a condition that may separate two roots of a quadratic.
SEPARATING_SECONDS = 2.0


def _root_separating(unknown, values) -> str | None:
    """For two symbolic ``values`` ``m + w`` and ``m - w`` of ``unknown`` (a quadratic's
    roots, ``w`` a square root), the condition ``d u > n``, ``m = n/d``, that keeps one
    of them whatever the constants' signs (``d u - n`` is ``d w`` at one and ``-d w`` at
    the other), and ``<`` the other; ``None`` unless it decides both within
    :data:`SEPARATING_SECONDS`.

    Examples
    --------
    >>> a, b, c, x = sp.symbols("a b c x", real=True)
    >>> root = sp.sqrt(b**2 - 4*a*c)
    >>> _root_separating(x, [(-b + root)/(2*a), (-b - root)/(2*a)])
    '2*a*x > -b, or < for the other'
    """
    if len(values) != 2 or any(v.is_number for v in values):
        return None
    numerator, denominator = sp.fraction(sp.cancel((values[0] + values[1]) / 2))
    try:
        with cpu_budget(SEPARATING_SECONDS):
            kept = [_decide(RELATIONS[">"](denominator * v, numerator), None, "")
                    for v in values]
    except (SolveError, OverBudget):
        return None
    if kept.count(True) != 1:
        return None
    relation = ">" if kept[0] else "<"
    other = "<" if kept[0] else ">"
    return f"{text(denominator * unknown)} {relation} {text(numerator)}, or {other} for the other"


def _separating(unknowns, solutions) -> str:
    """A condition that keeps one of several numeric ``solutions`` (its first unknown
    whose values are real numbers that differ: the one of its sign, or the smallest, below
    the midpoint to its next), or of two roots of a quadratic (:func:`_root_separating`);
    else the pattern ``u > 0, or != 0``."""
    for i, unknown in enumerate(unknowns):
        separating = _root_separating(unknown, [s[i] for s in solutions])
        if separating:
            return separating
        values = [complex(s[i]) if s[i].is_number else None for s in solutions]
        if None in values or any(v.imag for v in values) or len(set(values)) < 2:
            continue
        reals = sorted(v.real for v in values)
        for relation, kept in ((">", [v for v in reals if v > 0]), ("<", [v for v in reals if v < 0])):
            if len(kept) == 1:
                return f"{text(unknown)} {relation} 0"
        middle, digits = (reals[0] + reals[1]) / 2, 2
        while not reals[0] < float(f"{middle:.{digits}g}") < reals[1]:
            digits += 1
        return f"{text(unknown)} < {middle:.{digits}g}"
    return f"{text(unknowns[0])} > 0, or != 0"


#: CPU seconds sympy may spend on one stage of a solve (the seed's take under 2).
SOLVE_SECONDS = 20.0


def _solve_stage(equations, unknowns, span, back: dict) -> list[dict]:
    """Solve one stage; when there are more equations than unknowns and sympy finds no
    common solution, solve square subsets (the rest is checked afterwards). ``back``
    maps the frozen unknowns to the file's."""
    try:
        with cpu_budget(SOLVE_SECONDS):
            found = sp.solve(equations, unknowns, dict=True)
            if found or len(equations) <= len(unknowns):
                return found
            for subset in combinations(equations, len(unknowns)):
                found = sp.solve(list(subset), unknowns, dict=True)
                if found:
                    return found
            return []
    except (NotImplementedError, ValueError) as exc:
        _fail(span, f"sympy cannot solve these equations: {exc}")
    except OverBudget as exc:
        names = ", ".join(text(back.get(u, u)) for u in unknowns)
        _fail(span, f"no closed form for {names} was found within {exc.seconds:g} CPU "
                    "seconds", hint="equations mixing the unknowns in sines and cosines "
                    "may have none: give one of them a value at the instant, or solve for "
                    "fewer unknowns")


def _simplest(expr) -> sp.Expr:
    """An equation's residual, expanded and trig-simplified (so that identities such as
    sin^2 + cos^2 = 1 cannot hide a solution)."""
    expanded = sp.expand(expr)
    if expanded == 0 or not expanded.has(sp.sin, sp.cos, sp.tan):
        return expanded
    return sp.expand(tidy(expanded))
