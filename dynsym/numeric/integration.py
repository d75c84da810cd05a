"""Integrators: the compiled Dormand-Prince stepper and scipy's ``solve_ivp`` methods, in
one registry, each returning a :class:`Solution` at the requested output times.

``dopri5`` runs the whole integration in C (the generated right-hand side called
directly, no Python per step); it needs the ``c`` back end. ``RK45``, ``DOP853``,
``Radau``, ``BDF``, ``LSODA`` and ``RK23`` call the right-hand side from
``scipy.integrate.solve_ivp``.

Examples
--------
>>> sorted(METHODS)
['BDF', 'DOP853', 'LSODA', 'RK23', 'RK45', 'Radau', 'dopri5']
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..errors import Diagnostic, ModelError
from .rhs import Rhs
from .stepper import DOPRI_STATUS, Event, Settings, Solution, dopri5

__all__ = ["DOPRI_STATUS", "Event", "METHODS", "Settings", "Solution", "integrate"]


def _dopri5(rhs: Rhs, y0, p, t_out, settings: Settings, events, progress) -> Solution:
    module = rhs.functions.module
    if module is None:
        raise ModelError(Diagnostic("the dopri5 method runs compiled code",
                                    hint="use --backend c, or a solve_ivp method such as RK45"))
    solution = dopri5(module, y0, p, t_out, settings, events, progress)
    n = len(y0)
    return Solution(np.array(solution.t, dtype=float),
                    np.array(solution.y, dtype=float).reshape(-1, n),
                    tuple((i, tt, np.array(yy)) for i, tt, yy in solution.events),
                    solution.success, solution.message, solution.nfev, solution.steps,
                    solution.reached)


def _event_callbacks(rhs: Rhs, events) -> list:
    callbacks = []
    for i, event in enumerate(events):
        def g(t, y, p, i=i):
            return rhs.functions.events(t, y, p)[i]
        g.terminal, g.direction = event.terminal, event.direction
        callbacks.append(g)
    return callbacks


class _NotFinite(Exception):
    """The right-hand side is not finite at ``(t, y)``."""


def _finite(fun: Callable) -> Callable:
    """``fun``, raising :class:`_NotFinite` where its value is not finite: solve_ivp's
    error estimate is then NaN, which no step size passes or fails, and it shrinks its
    step forever (a model with a singularity at its initial state ran without end)."""
    def checked(t, y, p):
        value = fun(t, y, p)
        if not np.isfinite(value).all():
            raise _NotFinite(t)
        return value
    return checked


def _scipy(method: str) -> Callable:
    def run(rhs: Rhs, y0, p, t_out, settings: Settings, events, progress) -> Solution:
        from scipy.integrate import solve_ivp      # (imported only when used: 0.3 s)

        fun = _finite(rhs.functions.rhs)
        if progress is not None:        # observes the times the solver evaluates at
            def fun(t, y, p, f=fun):
                progress(t)
                return f(t, y, p)

        extra = {"first_step": settings.first_step} if settings.first_step else {}

        def solved(times):
            return solve_ivp(fun, (times[0], times[-1]), np.asarray(y0, float),
                             method=method, t_eval=times, args=(p,), rtol=settings.rtol,
                             atol=settings.atol, max_step=settings.max_step,
                             events=_event_callbacks(rhs, events) or None, **extra)
        try:
            result = solved(t_out)
        except _NotFinite as stop:     # the outputs before it, by a run that ends there
            message = f"{DOPRI_STATUS[-3]} (at t = {float(stop.args[0]):.6g})"
            before = t_out[t_out < stop.args[0]]
            try:
                reached = solved(before) if len(before) > 1 else None
            except _NotFinite:
                reached = None
            if reached is None or reached.status < 0:
                return Solution(t_out[:1], np.asarray(y0, float)[None, :], (), False, message,
                                0, None)
            return Solution(reached.t, reached.y.T, (), False, message, int(reached.nfev),
                            None)
        recorded = []
        for i, (times, states) in enumerate(zip(result.t_events or (), result.y_events or ())):
            recorded += [(i, float(tt), yy) for tt, yy in zip(times, states)]
        recorded.sort(key=lambda item: item[1])
        times, states = result.t, result.y.T
        if result.status == 1 and recorded:
            times = np.append(times, recorded[-1][1])
            states = np.vstack([states, recorded[-1][2]])
        # solve_ivp does not count its steps (its ``t`` are the output times): None; its
        # ends are said in the compiled stepper's words, its failures in its own
        message = DOPRI_STATUS[result.status] if result.status >= 0 else result.message
        return Solution(times, states, tuple(recorded), result.status >= 0, message,
                        int(result.nfev), None)
    return run


#: The registry of integration methods.
METHODS = {"dopri5": _dopri5,
           **{name: _scipy(name) for name in ("RK45", "DOP853", "Radau", "BDF", "LSODA",
                                              "RK23")}}


def integrate(rhs: Rhs, y0, p, t_out, method: str = "dopri5", settings: Settings = Settings(),
              events=(), progress: Callable | None = None) -> Solution:
    """Integrate ``y' = rhs(t, y, p)`` from ``y(t_out[0]) = y0``, with output at the
    increasing times ``t_out``; ``progress``, if given, is called with times the
    integration has reached (it only observes: the steps are the same without it).

    Raises
    ------
    ModelError
        For an unknown method, or ``dopri5`` without compiled code.

    Examples
    --------
    >>> import numpy as np, dynsym
    >>> from dynsym.numeric.rhs import make_rhs
    >>> m = dynsym.parse("constants k\\ncoordinates x\\nframe N\\npoint O\\n"
    ...                  "point P = O + x*N.x\\nparticle P, mass 1\\npotential k*x^2/2")
    >>> f = make_rhs(m, backend="lambdify")
    >>> s = integrate(f, [1.0, 0.0], f.parameter_vector({"k": 4.0}), [0.0, np.pi / 2],
    ...               method="RK45")
    >>> round(float(s.y[-1, 0]), 6)                   # x = cos(2 t)
    -1.0
    """
    if method not in METHODS:
        raise ModelError(Diagnostic(f"unknown method '{method}'",
                                    expected="one of " + ", ".join(METHODS)))
    return METHODS[method](rhs, y0, p, np.asarray(t_out, dtype=float), settings, tuple(events),
                           progress)
