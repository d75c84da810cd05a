"""The compiled Dormand-Prince stepper called through cffi, without numpy: the settings and
events of an integration, its solution as lists, the output times, and progress reports
that observe a run without changing it.

This is what a cached ``dynsym simulate`` runs (numpy alone takes longer to import than
the whole integration of a small model); :mod:`dynsym.numeric.integration` wraps it in numpy
arrays.

Examples
--------
>>> output_times(1.0, 5)
[0.0, 0.25, 0.5, 0.75, 1.0]
>>> seen = []
>>> watch = reporter(seen.append, 4.0)
>>> watch(1.0); watch(4.0); seen
[0.25, 1.0]
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: The compiled stepper's status codes.
DOPRI_STATUS = {0: "reached the end time", 1: "stopped by an event",
                -1: "the step size became too small", -2: "too many steps",
                -3: "the state is no longer finite"}
#: How many times a run reports its progress.
PROGRESS_REPORTS = 50


@dataclass(frozen=True)
class Event:
    """Stop (``terminal``) or record when ``expr`` crosses zero; ``direction`` +1 only
    upwards, -1 only downwards, 0 both ways. ``label`` is how it was written."""

    expr: object
    label: str
    terminal: bool = False
    direction: int = 0


@dataclass(frozen=True)
class Settings:
    """Tolerances and limits of an integration."""

    rtol: float = 1e-8
    atol: float = 1e-8
    max_step: float = math.inf
    first_step: float | None = None
    max_steps: int = 10_000_000
    max_events: int = 10_000


@dataclass(frozen=True)
class Solution:
    """Output times ``t``, states ``y`` (one row per time), events as ``(index, time,
    state)`` tuples, whether the run ended normally, a message and the counts ``nfev``
    (right-hand side evaluations) and ``steps`` (``None`` where the integrator does not
    count them: scipy's ``solve_ivp``), and the time the integration ``reached`` (past
    the last output time where it failed between two; ``None`` where not known). (Lists
    from :func:`dopri5`, numpy arrays from :func:`dynsym.numeric.integration.integrate`.)"""

    t: object
    y: object
    events: tuple
    success: bool
    message: str
    nfev: int
    steps: int | None
    reached: float | None = None


def _tolerances(atol, n: int) -> list:
    """``atol`` (a number or one per state variable) as a list of ``n`` floats."""
    return [float(a) for a in atol] if hasattr(atol, "__len__") else [float(atol)] * n


def dopri5(module, y0, p, t_out, settings: Settings = Settings(), events=(),
           progress=None, flat: bool = False) -> Solution:
    """Integrate in C with the stepper of the cffi ``module`` (a compiled right-hand
    side); ``t_out`` are the increasing output times, the first the initial time. With
    ``flat``, the solution's ``y`` is one list, the states row after row (what the
    compiled outputs read: no list per time).

    ``events`` are :class:`Event` values (their expressions are already in ``module``).
    ``progress`` (optional) is called with the time reached, about
    :data:`PROGRESS_REPORTS` times, from inside the one run: it takes no part in the
    integration, so the steps and results are the same with it or without it.
    """
    ffi, lib = module.ffi, module.lib
    n, m = len(y0), len(t_out)
    cap = settings.max_events if events else 1
    y_out, y_end = ffi.new("double[]", max(m, 1) * n), ffi.new("double[]", n)
    event_t, event_y = ffi.new("double[]", cap), ffi.new("double[]", cap * n)
    event_index, found = ffi.new("int[]", cap), ffi.new("int *")
    stats, reached = ffi.new("long[]", 4), ffi.new("double *")
    status = lib.dynsym_dopri5(
        float(t_out[0]) if m else 0.0, float(t_out[-1]), ffi.new("double[]", list(y0)),
        ffi.new("double[]", list(p)), settings.rtol,
        ffi.new("double[]", _tolerances(settings.atol, n)), settings.first_step or 0.0,
        settings.max_step, settings.max_steps, ffi.new("double[]", list(t_out)), m, y_out,
        ffi.new("int[]", [e.direction for e in events] or [0]),
        ffi.new("int[]", [int(e.terminal) for e in events] or [0]), cap, event_t, event_y,
        event_index, found, stats, reached, y_end,
        ffi.callback("void(double)", progress) if progress else ffi.NULL, PROGRESS_REPORTS)
    kept = stats[3]
    times = [float(x) for x in t_out[:kept]]
    states = ffi.unpack(y_out, kept * n) if flat else [ffi.unpack(y_out + i * n, n)
                                                         for i in range(kept)]
    if status == 1:     # end on the event itself
        times.append(reached[0])
        end = ffi.unpack(y_end, n)
        states += end if flat else [end]
    recorded = tuple((event_index[i], event_t[i], ffi.unpack(event_y + i * n, n))
                     for i in range(found[0]))
    return Solution(times, states, recorded, status >= 0, DOPRI_STATUS[status], stats[0],
                    stats[1], reached[0])


def output_times(t_end: float, samples: int) -> list:
    """``samples`` (at least 2) equally spaced times from 0 to ``t_end``."""
    count = max(int(samples), 2)
    return [t_end * i / (count - 1) for i in range(count)]


def reporter(progress, t_end: float):
    """A callback of the time reached that calls ``progress`` with the fraction done of
    ``t_end``, each time it has grown by ``1 / PROGRESS_REPORTS`` and once at 1, never
    backwards (``None`` without ``progress``)."""
    if progress is None:
        return None
    shown = [-1]

    def report(t: float) -> None:
        fraction = min(max(float(t) / t_end, 0.0), 1.0) if t_end > 0 else 1.0
        share = int(fraction * PROGRESS_REPORTS)
        if share > shown[0]:
            shown[0] = share
            progress(fraction)
    return report


def labelled(solution: Solution, labels) -> Solution:
    """``solution`` in lists, each event ``(index, time, state)`` as ``(labels[index],
    time, state)``."""
    return Solution([float(x) for x in solution.t], [list(row) for row in solution.y],
                    tuple((labels[i], float(when), state) for i, when, state in solution.events),
                    solution.success, solution.message, solution.nfev, solution.steps,
                    solution.reached)
