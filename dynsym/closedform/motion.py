"""The motion in closed form: integrate the equations of motion from the initial state.

The equations of motion (by the model's method) are solved for the accelerations and
integrated from the ``initial`` values at ``t = 0`` (the seed's direct integration,
2.1-2.13): first each coordinate whose force depends on time and its velocity alone, by
quadratures (:mod:`.direct`), then the rest jointly by sympy's ``dsolve``. With a small
parameter ``eps`` the motion is found as a regular perturbation series
``q = q0 + eps q1 + ... + eps^n qn``: the equations are expanded in ``eps`` and solved
order by order, each order linear in its unknowns and forced by the lower ones (the
seed's first-order Coriolis solution, 1.82-1.85).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m, g
... coordinates y
... frame N
... point O
... point P = O + y*N.y
... particle P, mass m
... gravity -g*N.y
... initial y = 0, y' = 10
... ''')
>>> solution = motion(m)
>>> solution[m.generalized_coordinates[0]]
-g*t**2/2 + 10*t
"""

from __future__ import annotations

import math

import sympy as sp

from ..eom import derive_eom
from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..model.symbols import derivative, t
from ..eom.state import State
from ..output.printing import latex, text
from .answer import NoClosedForm, step
from .direct import separate, starting_state, substitute


#: Where to go when there is no closed form.
NUMERIC_ROUTE = "integrate numerically: dynsym simulate FILE, or model.simulate(...)"


def _fail(message: str, hint: str | None = None, kind=ModelError):
    raise kind(Diagnostic(message, hint=hint))


def _initial_values(model: Model) -> dict:
    if model.initial is None:
        _fail("the motion needs initial values", hint="add: initial q = ..., q' = ...")
    values = dict(model.initial.values)
    missing = [f"{c.func}" + p for c in model.generalized_coordinates for p, d in
               (("", c), ("'", derivative(c, 1))) if d not in values]
    if missing:
        _fail("the initial state lacks " + ", ".join(missing),
              hint="give every coordinate and rate at t = 0")
    return values


def _dsolve(equations, unknowns, ics):
    try:
        solved = sp.dsolve(equations, unknowns, ics=ics)
    except (NotImplementedError, ValueError, TypeError) as exc:
        reason = f" ({exc})" if str(exc) else ""
        _fail(f"sympy finds no closed form for the motion{reason}",
              hint=NUMERIC_ROUTE, kind=NoClosedForm)
    solved = solved if isinstance(solved, list) else [solved]
    result = {eq.lhs: eq.rhs for eq in solved}
    if any(r.has(sp.Integral) for r in result.values()):
        _fail("sympy leaves an unevaluated integral in the motion",
              hint=NUMERIC_ROUTE, kind=NoClosedForm)
    return result


def _ics(functions, values, coordinates, scale=1):
    ics = {}
    for f, c in zip(functions, coordinates):
        ics[f.subs(t, 0)] = values[c] * scale
        ics[f.diff(t).subs(t, 0)] = values[derivative(c, 1)] * scale
    return ics


def motion(model: Model, small: sp.Symbol | None = None, order: int = 1) -> dict:
    """``{q(t): q as a function of t}`` for every coordinate, from the initial state.

    Parameters
    ----------
    model : Model
        With equations of motion (masses) and an ``initial`` statement.
    small : sympy.Symbol, optional
        A small constant: the motion is then a perturbation series in it.
    order : int
        The highest power of ``small`` kept.

    Raises
    ------
    ModelError
        Missing initial values.
    NoClosedForm
        When sympy cannot integrate the equations.
    """
    if model.kinematic_equations:
        _fail("the closed-form motion is not available with declared speeds",
              hint="drop the frames' 'speeds' for motion(...)")
    values = _initial_values(model)
    coords = model.generalized_coordinates
    accelerations = derive_eom(model).accelerations()
    if small is None:
        found, _ = separate(accelerations, coords, values)
        rest = [(c, substitute(a, found)) for c, a in zip(coords, accelerations)
                if c not in found]
        if rest:
            equations = [sp.Eq(derivative(c, 2), a) for c, a in rest]
            unknowns = [c for c, _ in rest]
            found.update(_dsolve(equations, unknowns, _ics(unknowns, values, unknowns)))
        return {c: found[c] for c in coords}
    state = State.of(model)
    frozen = [state.freeze(a) for a in accelerations]
    eps = sp.Dummy("eps")
    series = {c: [sp.Function(f"{c.func}_{k}", real=True)(t) for k in range(order + 1)]
              for c in coords}
    expansion = {}
    for c, q, u in zip(coords, state.q, state.u):
        expansion[q] = sum(eps ** k * f for k, f in enumerate(series[c]))
        expansion[u] = sum(eps ** k * f.diff(t) for k, f in enumerate(series[c]))
    expansion[small] = eps
    expanded = [a.xreplace(expansion) for a in frozen]
    known: dict = {}
    for k in range(order + 1):
        coefficient = [sp.diff(a, eps, k).subs(eps, 0) / math.factorial(k) for a in expanded]
        unknowns = [series[c][k] for c in coords]
        equations = [sp.Eq(f.diff(t, 2), sp.expand(rhs.subs(known).doit()))
                     for f, rhs in zip(unknowns, coefficient)]
        ics = _ics(unknowns, values, coords, scale=1 if k == 0 else 0)
        known.update(_dsolve(equations, unknowns, ics))
    return {c: sp.expand(sum(small ** k * known[f] for k, f in enumerate(series[c])))
            for c in coords}


def along(model: Model, expr, solution: dict) -> sp.Expr:
    """``expr`` (in coordinates, rates and t) evaluated along ``solution``."""
    return substitute(expr, solution)


def motion_steps(model: Model, solution: dict, small: sp.Symbol | None = None,
                 order: int = 1) -> tuple:
    """The steps of :func:`motion`: each acceleration from the equations of motion, then
    each coordinate integrated from the initial state.

    Examples
    --------
    >>> import dynsym
    >>> model = dynsym.parse("constants g\\ncoordinates x\\nframe N\\npoint O\\n"
    ...                      "point P = O + x*N.x\\nparticle P, mass 1\\ngravity g*N.x\\n"
    ...                      "initial x = 0, x' = 0")
    >>> steps = motion_steps(model, motion(model))
    >>> for step in steps:
    ...     print(step.principle)
    Newton's second law solved for the acceleration of x
    integrated from the initial state
    >>> steps[-1].result
    (g*t**2/2,)
    """
    coords = model.generalized_coordinates
    accelerations = derive_eom(model).accelerations()
    values = dict(model.initial.values)
    how = ("integrated from the initial state" if small is None else
           f"integrated from the initial state as a series in {small} to order {order}")
    return (tuple(step(f"Newton's second law solved for the acceleration of {text(c)}",
                       latex(derivative(c, 2)), a) for c, a in zip(coords, accelerations))
            + tuple(step(how, latex(c), solution[c],
                         setting=f"from {starting_state(c, values)}") for c in coords))
