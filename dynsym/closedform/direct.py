"""Direct integration of Newton's second law, one coordinate at a time (seed 2.1-2.13).

The seed integrates ``m x'' = F`` by quadratures when the force depends on the time or on
the velocity alone (its cases I-III): ``v' = F(t, v)/m`` is a first-order equation in the
velocity, and the position follows by one more quadrature, ``x = x0 + Integral(v, t)``.
Equations that couple the coordinates often become such equations once the coordinates
already found are substituted (a shallow trajectory's ``y'' = -K x' y' - g`` after
``x'(t)``), so the coordinates are taken in the order in which they separate; what does
not separate is left to a joint ``dsolve``.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> x = coordinate("x")
>>> K, u = sp.symbols("K u", positive=True)
>>> found, steps = separate([-K * derivative(x, 1)**2], [x], {x: 0, derivative(x, 1): u})
>>> sp.simplify(found[x] - sp.log(K*u*t + 1)/K)
0
>>> steps[0].principle
'direct integration: the force depends on t and the velocity'
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.symbols import base_of, derivative, t, time_functions
from ..output.printing import latex, text
from .answer import NoClosedForm, step, term


def substitute(expr, known: dict):
    """``expr`` (in coordinates, rates and ``t``) with each coordinate of ``known``
    replaced by its function of time, and its rates by the derivatives."""
    mapping = {}
    for q, value in known.items():
        for n in range(3, 0, -1):
            mapping[derivative(q, n)] = value.diff(t, n)
        mapping[q] = value
    return sp.sympify(expr).xreplace(mapping)


def _velocity(acceleration, q, values):
    """Solve ``v' = a(t, v)``, ``v(0) = v0`` (the rate of ``q`` written as ``v``)."""
    v = sp.Function("v", real=True)(t)
    rate = acceleration.xreplace({derivative(q, 1): v})
    solved = sp.dsolve(sp.Eq(v.diff(t), rate), v, ics={v.subs(t, 0): values[derivative(q, 1)]})
    if isinstance(solved, list):
        return None
    return solved.rhs


def _position(velocity, q, values):
    tau = sp.Dummy("tau")
    integral = sp.integrate(velocity.subs(t, tau), (tau, 0, t))
    if integral.has(sp.Integral):
        return None
    return values[q] + integral


def separate(accelerations, coordinates, values: dict) -> tuple[dict, tuple]:
    """The coordinates whose acceleration separates, integrated by quadratures.

    Parameters
    ----------
    accelerations : sequence of sympy expressions
        ``q''`` of each coordinate, in coordinates, rates and ``t``.
    coordinates : sequence
        The coordinates ``q(t)``.
    values : dict
        Initial values of every coordinate and rate (at ``t = 0``).

    Returns
    -------
    found : dict
        ``{q: q(t)}`` for each coordinate that separated (perhaps none).
    steps : tuple of dynsym.trace.Step
        One per coordinate found: its acceleration and velocity, then its position.
    """
    found: dict = {}
    steps = []
    pending = dict(zip(coordinates, accelerations))
    progress = True
    while pending and progress:
        progress = False
        for q, acceleration in list(pending.items()):
            a = substitute(acceleration, found)
            rest = a.xreplace({derivative(q, 1): sp.Dummy()})
            if any(base_of(f) in pending for f in time_functions(rest)):
                continue                    # other unknown coordinates, or its position
            try:
                velocity = _velocity(a, q, values)
            except (NotImplementedError, ValueError):
                continue
            position = _position(velocity, q, values) if velocity is not None else None
            if position is None:
                continue
            found[q] = position
            steps.append(step("direct integration: the force depends on t and the velocity",
                              latex(q), position,
                              (term("acceleration", latex(derivative(q, 2)), a,
                                    text(derivative(q, 2))),
                               term("velocity", latex(derivative(q, 1)), velocity,
                                    text(derivative(q, 1)))),
                              rf"{latex(values[q])} + \int_0^t {latex(derivative(q, 1))}\,dt",
                              f"from {starting_state(q, values)}"))
            del pending[q]
            progress = True
    return found, tuple(steps)


def starting_state(q, values: dict) -> str:
    """``x = 0, x' = u at t = 0``: where the integration starts."""
    return ", ".join(f"{text(d)} = {text(values[d])}" for d in (q, derivative(q, 1))) \
        + " at t = 0"


def terminal_velocity(velocity) -> sp.Expr:
    """The limit of a velocity ``v(t)`` as ``t`` grows without bound.

    Examples
    --------
    >>> m, g, C = sp.symbols("m g C", positive=True)
    >>> terminal_velocity(-m*g/C + (3 + m*g/C)*sp.exp(-C*t/m))
    -g*m/C
    """
    return sp.limit(velocity, t, sp.oo)


def rate_from_position(acceleration, q, state: dict) -> sp.Expr:
    """``q'(q)`` when ``q'' = a(q)`` (the seed's case IV, 2.12): ``q'^2/2 - q'(S)^2/2 =
    Integral_{q(S)}^{q} a dq``, the non-negative root.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate
    >>> y = coordinate("y")
    >>> g = sp.Symbol("g", positive=True)
    >>> rate_from_position(g, y, {y: 0, derivative(y, 1): 0})
    sqrt(2)*sqrt(g)*sqrt(y(t))
    """
    if q not in state:
        raise ValueError("the state gives the coordinate")
    x = sp.Dummy("x", real=True)
    a = sp.sympify(acceleration).xreplace({q: x})
    if time_functions(a) or a.has(t):
        raise ModelError(Diagnostic("the acceleration must depend on the position alone",
                                    hint="integrate the motion instead"))
    v0 = state.get(derivative(q, 1), 0)
    work = sp.integrate(a, (x, state[q], q))
    if work.has(sp.Integral):
        raise NoClosedForm(Diagnostic("sympy finds no closed form for the integral of the "
                                      "acceleration", hint="integrate the motion numerically"))
    return sp.sqrt(sp.expand(v0**2 + 2 * work))
