"""The compiled Dormand-Prince stepper called through cffi, without numpy: the settings and
events of an integration, its solution as lists, the output times and runs in chunks.

This is what a cached ``dynsym simulate`` runs (numpy alone takes longer to import than
the whole integration of a small model); :mod:`dynsym.numeric.integration` wraps it in numpy
arrays.

Examples
--------
>>> output_times(1.0, 5)
[0.0, 0.25, 0.5, 0.75, 1.0]
>>> chunk_bounds(1001, 4)
[0, 250, 500, 750, 1000]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

#: The compiled stepper's status codes.
DOPRI_STATUS = {0: "reached the end time", 1: "stopped by an event",
                -1: "the step size became too small", -2: "too many steps",
                -3: "the state is no longer finite"}
#: Chunks of a run reported to a progress callback.
PROGRESS_CHUNKS = 50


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
    (right-hand side evaluations) and ``steps``. (Lists from :func:`dopri5`, numpy arrays
    from :func:`dynsym.numeric.integration.integrate`.)"""

    t: object
    y: object
    events: tuple
    success: bool
    message: str
    nfev: int
    steps: int


def _tolerances(atol, n: int) -> list:
    """``atol`` (a number or one per state variable) as a list of ``n`` floats."""
    return [float(a) for a in atol] if hasattr(atol, "__len__") else [float(atol)] * n


def dopri5(module, y0, p, t_out, settings: Settings = Settings(), events=()) -> Solution:
    """Integrate in C with the stepper of the cffi ``module`` (a compiled right-hand
    side); ``t_out`` are the increasing output times, the first the initial time.

    ``events`` are :class:`Event` values (their expressions are already in ``module``).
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
        event_index, found, stats, reached, y_end)
    kept = stats[3]
    times = [float(x) for x in t_out[:kept]]
    states = [ffi.unpack(y_out + i * n, n) for i in range(kept)]
    if status == 1:     # end on the event itself
        times.append(reached[0])
        states.append(ffi.unpack(y_end, n))
    recorded = tuple((event_index[i], event_t[i], ffi.unpack(event_y + i * n, n))
                     for i in range(found[0]))
    return Solution(times, states, recorded, status >= 0, DOPRI_STATUS[status], stats[0],
                    stats[1])


def output_times(t_end: float, samples: int) -> list:
    """``samples`` (at least 2) equally spaced times from 0 to ``t_end``."""
    count = max(int(samples), 2)
    return [t_end * i / (count - 1) for i in range(count)]


def chunk_bounds(count: int, chunks: int = PROGRESS_CHUNKS) -> list:
    """Indices cutting ``count`` output times into at most ``chunks`` runs (each run
    starts where the last ended)."""
    pieces = min(chunks, count - 1)
    return [i * (count - 1) // pieces for i in range(pieces + 1)]


def in_chunks(run, y0, times, progress=None) -> list:
    """The solutions of ``run(y0, times)``: one, or with ``progress`` (called with the
    fraction done) one per chunk, each run anew from the last state, until one fails or
    stops early. The chunks after the first leave out their first time."""
    if progress is None:
        return [run(y0, times)]
    pieces, start = [], 0
    for stop in chunk_bounds(len(times))[1:]:
        piece = run(y0, times[start:stop + 1])
        pieces.append(piece if not pieces else replace(piece, t=piece.t[1:], y=piece.y[1:]))
        progress(float(piece.t[-1]) / times[-1])
        if not piece.success or piece.t[-1] < times[stop]:      # failed or stopped
            break
        y0, start = piece.y[-1], stop
    return pieces


def joined(pieces, labels) -> Solution:
    """The solutions of :func:`in_chunks` as one, in lists; each event ``(index, time,
    state)`` becomes ``(labels[index], time, state)``."""
    last = pieces[-1]
    return Solution([float(x) for piece in pieces for x in piece.t],
                    [list(row) for piece in pieces for row in piece.y],
                    tuple((labels[i], float(when), state) for piece in pieces
                          for i, when, state in piece.events),
                    last.success, last.message, sum(piece.nfev for piece in pieces),
                    sum(piece.steps for piece in pieces))
