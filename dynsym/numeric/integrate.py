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

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import Diagnostic, ModelError
from .rhs import Rhs

#: The compiled stepper's status codes.
DOPRI_STATUS = {0: "reached the end time", 1: "stopped by an event",
                -1: "the step size became too small", -2: "too many steps",
                -3: "the state is no longer finite"}


@dataclass(frozen=True)
class Event:
    """Stop (``terminal``) or record when ``expr`` crosses zero; ``direction`` +1 only
    upwards, -1 only downwards, 0 both ways. ``label`` is how it was written."""

    expr: object
    label: str
    terminal: bool = False
    direction: int = 0


@dataclass(frozen=True)
class Solution:
    """Output times ``t``, states ``y`` (one row per time), events as ``(index, time,
    state)`` tuples, whether the run ended normally, a message and the counts ``nfev``
    (right-hand side evaluations) and ``steps``."""

    t: np.ndarray
    y: np.ndarray
    events: tuple
    success: bool
    message: str
    nfev: int
    steps: int


@dataclass(frozen=True)
class Settings:
    """Tolerances and limits of an integration."""

    rtol: float = 1e-8
    atol: float = 1e-8
    max_step: float = np.inf
    first_step: float | None = None
    max_steps: int = 10_000_000
    max_events: int = 10_000


def _dopri5(rhs: Rhs, y0, p, t_out, settings: Settings, events) -> Solution:
    module = rhs.functions.module
    if module is None:
        raise ModelError(Diagnostic("the dopri5 method runs compiled code",
                                    hint="use --backend c, or a solve_ivp method such as RK45"))
    ffi, lib = module.ffi, module.lib
    n = len(y0)
    t_out = np.ascontiguousarray(t_out, dtype=float)
    y_out = np.zeros((len(t_out), n))
    atol = np.broadcast_to(np.asarray(settings.atol, dtype=float), (n,)).copy()
    direction = np.array([e.direction for e in events] or [0], dtype=np.intc)
    terminal = np.array([int(e.terminal) for e in events] or [0], dtype=np.intc)
    cap = settings.max_events if events else 1
    event_t, event_y = np.zeros(cap), np.zeros((cap, n))
    event_index, found = np.zeros(cap, dtype=np.intc), ffi.new("int *")
    stats, reached, y_end = np.zeros(4, dtype=np.int64), ffi.new("double *"), np.zeros(n)
    buf = ffi.from_buffer
    status = lib.dynsym_dopri5(
        float(t_out[0]) if len(t_out) else 0.0, float(t_out[-1]),
        buf("double[]", np.ascontiguousarray(y0, dtype=float)),
        buf("double[]", np.ascontiguousarray(p, dtype=float)), settings.rtol,
        buf("double[]", atol), settings.first_step or 0.0, settings.max_step,
        settings.max_steps, buf("double[]", t_out), len(t_out), buf("double[]", y_out),
        buf("int[]", direction), buf("int[]", terminal), cap, buf("double[]", event_t),
        buf("double[]", event_y), buf("int[]", event_index), found, buf("long[]", stats),
        reached, buf("double[]", y_end))
    kept = int(stats[3])
    times, states = t_out[:kept], y_out[:kept]
    if status == 1:     # end on the event itself
        times, states = np.append(times, reached[0]), np.vstack([states, y_end])
    recorded = tuple((int(event_index[i]), float(event_t[i]), event_y[i].copy())
                     for i in range(found[0]))
    return Solution(times, states, recorded, status >= 0, DOPRI_STATUS[status],
                    int(stats[0]), int(stats[1]))


def _event_callbacks(rhs: Rhs, events) -> list:
    callbacks = []
    for i, event in enumerate(events):
        def g(t, y, p, i=i):
            return rhs.functions.events(t, y, p)[i]
        g.terminal, g.direction = event.terminal, event.direction
        callbacks.append(g)
    return callbacks


def _scipy(method: str) -> Callable:
    def run(rhs: Rhs, y0, p, t_out, settings: Settings, events) -> Solution:
        from scipy.integrate import solve_ivp      # (imported only when used: 0.3 s)

        extra = {"first_step": settings.first_step} if settings.first_step else {}
        result = solve_ivp(rhs.functions.rhs, (t_out[0], t_out[-1]), np.asarray(y0, float),
                           method=method, t_eval=t_out, args=(p,), rtol=settings.rtol,
                           atol=settings.atol, max_step=settings.max_step,
                           events=_event_callbacks(rhs, events) or None, **extra)
        recorded = []
        for i, (times, states) in enumerate(zip(result.t_events or (), result.y_events or ())):
            recorded += [(i, float(tt), yy) for tt, yy in zip(times, states)]
        recorded.sort(key=lambda item: item[1])
        times, states = result.t, result.y.T
        if result.status == 1 and recorded:
            times = np.append(times, recorded[-1][1])
            states = np.vstack([states, recorded[-1][2]])
        return Solution(times, states, tuple(recorded), result.status >= 0, result.message,
                        int(result.nfev), len(result.t))
    return run


#: The registry of integration methods.
METHODS = {"dopri5": _dopri5,
           **{name: _scipy(name) for name in ("RK45", "DOP853", "Radau", "BDF", "LSODA",
                                              "RK23")}}


def integrate(rhs: Rhs, y0, p, t_out, method: str = "dopri5", settings: Settings = Settings(),
              events=()) -> Solution:
    """Integrate ``y' = rhs(t, y, p)`` from ``y(t_out[0]) = y0``, with output at the
    increasing times ``t_out``.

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
    return METHODS[method](rhs, y0, p, np.asarray(t_out, dtype=float), settings, tuple(events))
