"""The initial state of a simulation: the ``initial`` line and ``--init`` values, the
dependent coordinates and rates solved from the constraints, and a state that breaks them
refused.

Coordinates left out are solved first, from the configuration constraints (``C1``) with
the given coordinates, by a least-squares search from several starting points: one
position is taken, several are listed for the user to choose, none or one the constraints
do not fix is refused.

The constraints' residuals ``C1, C1', C2, ...`` (:attr:`OdeSystem.constraint_errors
<dynsym.numeric.system.OdeSystem.constraint_errors>`) are linear in the speeds at
velocity level (``C1'`` of a configuration constraint, ``C2`` of a motion constraint) and
free of them at configuration level (``C1``). With the coordinates given, the speeds not
given are the unknowns of ``A u + b = 0`` (``A`` and ``b`` read off the residuals,
evaluated at ``t = 0``); each must be fixed by it, and the state then satisfies every
constraint, or it is refused with the size of the violation.

Examples
--------
>>> import dynsym
>>> from dynsym.eom import derive_eom
>>> from dynsym.numeric.system import OdeSystem
>>> sleigh = dynsym.parse('''
... constants m = 1, I = 0.5, b = 0.3
... coordinates x, y, theta
... frame N
... frame B = rotate(N, z, theta)
... point O
... point C = O + x*N.x + y*N.y
... point G = C + b*B.x
... body sled: frame B, center G, mass m, inertia I, I, I
... constraint dot(vel(C, N), B.y) = 0
... initial x = 0, y = 0, theta = pi/4, x' = 2, theta' = 1
... ''')
>>> system = OdeSystem.of(sleigh, derive_eom(sleigh))
>>> [round(v, 12) for v in initial_state(system, {}, system.defaults)]   # y' = x' tan(theta)
[0.0, 0.0, 0.785398163397, 2.0, 2.0, 1.0]
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..eom.closure import solve_closure
from ..errors import Diagnostic, ModelError, incomplete
from ..model.model import Model
from ..model.symbols import order_of, t
from .motion import violations


def _state_name(target) -> str:
    base = target.expr if order_of(target) else target
    return str(base.func) + "'" * order_of(target)


def initial_values(model: Model) -> dict:
    """The values of the model's ``initial`` line by state name (``"q"``, ``"q'"``, a
    speed ``"w"``)."""
    return {_state_name(k): v for k, v in (model.initial.values if model.initial else ())}


def _number(value, parameters: dict, what: str) -> float:
    """``value`` (a number or a sympy expression in the constants) as a float."""
    expr = sp.sympify(value)
    expr = sp.sympify(expr.xreplace({s: parameters[s.name] for s in expr.free_symbols
                                     if s.name in parameters}))    # (a bare x0: a float)
    if not expr.is_number:
        raise ModelError(Diagnostic(f"the value of {what} is not a number: {expr}",
                                    hint="give the constants it uses with --set"))
    return float(expr)


def _solve(matrix: list, rhs: list) -> tuple:
    """``(x, free)``: a solution of ``matrix x = rhs`` by Gaussian elimination with partial
    pivoting (rows beyond the rank are left to the caller's check), and the columns it
    does not determine."""
    rows = [list(r) + [b] for r, b in zip(matrix, rhs)]
    width = len(matrix[0]) if matrix else 0
    scale = max((abs(a) for r in matrix for a in r), default=0.0)
    pivots, free, top = [], [], 0
    for column in range(width):
        best = max(range(top, len(rows)), key=lambda i: abs(rows[i][column]), default=None)
        if best is None or abs(rows[best][column]) <= 1e-12 * scale:
            free.append(column)
            continue
        rows[top], rows[best] = rows[best], rows[top]
        for i in range(top + 1, len(rows)):
            factor = rows[i][column] / rows[top][column]
            rows[i] = [a - factor * b for a, b in zip(rows[i], rows[top])]
        pivots.append((top, column))
        top += 1
    x = [0.0] * width
    for row, column in reversed(pivots):
        known = sum(rows[row][j] * x[j] for j in range(column + 1, width))
        x[column] = (rows[row][width] - known) / rows[row][column]
    return x, free


def _residuals(system, parameters: list):
    """``r(y)``: the constraint residuals at ``t = 0`` and the state ``y`` (floats)."""
    function = sp.lambdify([system.state, system.parameters, t],
                           list(system.constraint_errors), modules="math")
    return lambda y: [float(v) for v in function(y, parameters, 0.0)]


def _constraint_text(model: Model, name: str) -> str:
    """``C2`` as derive names its constraint (``constraint 2``), where it is stated and,
    for a rate's, at which level."""
    number = int(name.strip("C'"))
    constraint = model.constraints[number - 1]
    where = f" (line {constraint.span.line})" if constraint.span else ""
    level = " at velocity level" if name.endswith("'") or constraint.kind == "motion" else ""
    return f"constraint {number}{where}{level}"


def _span_of(model: Model, name: str):
    """Where the initial value of the state variable ``name`` belongs: the ``initial``
    line, or without one the coordinate's or speed's declaration."""
    if model.initial is not None:
        return model.initial.span
    declared = {c.name: c.span for c in (*model.coordinates, *model.speeds)}
    return declared.get(name.rstrip("'"))


def initial_problems(system, overrides: dict | None) -> list[Diagnostic]:
    """The state variables of ``system`` without an initial value (with constraints, only
    the coordinates: speeds left out are solved from them), or unknown names; at the
    ``initial`` line, or without one at the coordinates' and speeds' declarations."""
    model, names = system.model, system.state_names
    values = {**initial_values(model), **(overrides or {})}
    # with constraints, speeds left out are solved; with configuration constraints,
    # coordinates too (initial_state says when they do not fix them)
    solved = names[system.n_coordinates:] if system.constraint_names else ()
    if _configuration_rows(system):
        solved = names
    needed = dict.fromkeys(solved)
    spans = {name: _span_of(model, name) for name in names}
    return incomplete({**needed, **values}, names, "state variables",
                      "the initial state lacks {}",
                      "add them to the initial line or give them, e.g. --init {}=0", spans)


def initial_state(system, overrides: dict | None, parameters: dict) -> list:
    """``y(0)`` of ``system`` (an :class:`~dynsym.numeric.system.OdeSystem`): its model's
    ``initial`` line with ``overrides`` (name to value, e.g. ``{"theta": 0.1,
    "theta'": 0}``) over it; speeds left out are solved from the constraints.

    Raises
    ------
    ModelError
        Naming an unknown name, the coordinates or undetermined speeds without a value,
        or the constraint the state breaks and by how much (at the ``initial`` line).
    """
    model, names = system.model, system.state_names
    values = {**initial_values(model), **(overrides or {})}
    n, residual_names = system.n_coordinates, system.constraint_names
    problems = initial_problems(system, overrides)
    if problems:
        raise ModelError(problems)
    y = [_number(values[name], parameters, name) if name in values else 0.0 for name in names]
    residuals = _residuals(system, [float(parameters.get(k, "nan")) for k in
                                    system.parameter_names]) if residual_names else (lambda y: [])
    lacking = [i for i in range(n) if names[i] not in values]
    if lacking:
        y = _solved_coordinates(system, residuals, y, lacking)
    unknown = [i for i in range(n, len(names)) if names[i] not in values]
    if unknown:
        base = residuals(y)
        columns = [[a - b for a, b in zip(residuals(_unit(y, i)), base)] for i in unknown]
        x, free = _solve([list(row) for row in zip(*columns)], [-b for b in base])
        if free:
            lacking = [names[unknown[j]] for j in free]
            # any of the rates left out may be given, not only those the pivots left free
            raise ModelError(Diagnostic(
                "the initial state lacks " + ", ".join(lacking),
                model.initial.span if model.initial else None,
                hint=f"the constraints fix {len(unknown) - len(lacking)} of the "
                     f"{len(unknown)} rates left out "
                     f"({', '.join(names[i] for i in unknown)}): give {len(lacking)} of "
                     "them, on the initial line or e.g. "
                     + " ".join(f"--init {name}=0" for name in lacking)))
        for i, value in zip(unknown, x):
            y[i] = value
    broken = violations(residual_names, residuals(y), y)
    if broken:
        name, size = max(broken, key=lambda item: abs(item[1]))
        rates = _involved(residuals, y, n, residual_names.index(name), names)
        raise ModelError(Diagnostic(
            f"the initial state{_given(overrides)} breaks {_constraint_text(model, name)}: "
            f"its residual is {size:.3g}, not 0", model.initial.span if model.initial else None,
            hint="give coordinates and rates that satisfy it, or leave out one of its rates "
                 f"({', '.join(rates)}) to have it solved from the others"
            if rates else "give coordinates that satisfy it"))
    return y


def _configuration_rows(system) -> list[int]:
    """Indices, among the residuals, of those at configuration level (``C1``, not
    ``C1'``)."""
    model = system.model
    return [i for i, name in enumerate(system.constraint_names)
            if not name.endswith("'")
            and model.constraints[int(name[1:]) - 1].kind == "configuration"]


def _solved_coordinates(system, residuals, y: list, lacking: list[int]) -> list:
    """``y`` with the coordinates ``lacking`` (indices) solved from the configuration
    constraints, the others as given, by :func:`~dynsym.eom.closure.solve_closure`
    (from 0 and seeded starts; refused with none, several or an unfixed root)."""
    rows = _configuration_rows(system)
    names = [system.state_names[i] for i in lacking]
    span = _span_of(system.model, names[0])
    if len(rows) < len(lacking):
        raise ModelError(Diagnostic(
            "the initial state lacks " + ", ".join(names), span,
            hint=f"{len(rows)} configuration constraint"
                 f"{'s fix' if len(rows) != 1 else ' fixes'} at most {len(rows)} "
                 f"coordinate{'s' if len(rows) != 1 else ''}: give the others, e.g. "
                 f"--init {names[0]}=0"))

    def g(x):
        trial = list(y)
        for i, v in zip(lacking, x):
            trial[i] = float(v)
        values = residuals(trial)
        return np.array([values[r].real for r in rows])

    root = solve_closure(g, np.zeros(len(lacking)), names, "the initial state lacks",
                         lambda pairs: " ".join(f"--init {n}={v:.12g}" for n, v in pairs),
                         scale=max([1.0] + [abs(v) for v in y]), span=span)
    for i, v in zip(lacking, root):
        y[i] = float(v)
    return y


def _given(overrides) -> str:
    """`` (given x, y over the initial line)`` when values were given over it."""
    return f" (given {', '.join(overrides)} over the initial line)" if overrides else ""


def _involved(residuals, y: list, n: int, row: int, names) -> list:
    """The names of the speeds that the residual ``row`` depends on at the coordinates of
    ``y`` (it is linear in them)."""
    still = y[:n] + [0.0] * (len(y) - n)
    base = residuals(still)[row]
    return [names[i] for i in range(n, len(y)) if residuals(_unit(still, i))[row] != base]


def _unit(y: list, i: int) -> list:
    """``y`` with its entry ``i`` set to 1 (the other unknowns stay 0)."""
    return [1.0 if j == i else v for j, v in enumerate(y)]
