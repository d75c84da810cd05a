"""Code back ends: from an :class:`~dynsym.numeric.system.OdeSystem` to numeric functions
``f(t, y, p)`` (and the event functions ``g(t, y, p)``).

``BACKENDS`` maps a name to a builder; ``c`` (generated C compiled through cffi, with the
compiled Dormand-Prince stepper) is the default when a compiler is present, ``lambdify``
(numpy, with CSE; the mass matrix solved by ``numpy.linalg.solve``) always works.

Examples
--------
>>> sorted(BACKENDS)
['c', 'lambdify']
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import sympy as sp

from ..model.symbols import t
from .codegen import DECLARATIONS, model_source, stepper_source
from .compiled import build, have_compiler
from .system import OdeSystem


@dataclass(frozen=True)
class Functions:
    """What a back end makes: ``rhs(t, y, p)``, ``events(t, y, p)`` (a vector),
    ``outputs(times, states, p)`` (one row of outputs per time), and for compiled back
    ends the compiled :class:`~dynsym.numeric.compiled.Library` ``module`` (its stepper)
    and whether it came from the cache."""

    rhs: Callable
    events: Callable
    outputs: Callable
    module: object = None
    cache_hit: bool = False


def _lambdify_functions(system: OdeSystem, events, outputs) -> Functions:
    n = system.n_coordinates
    args = (t, list(system.state), list(system.parameters))
    # one state at a time: the math module's scalar functions beat numpy's
    parts = sp.lambdify(args, (list(system.rates), system.mass_matrix.tolist(),
                               list(system.forcing)), modules="math", cse=True)
    solved = list(system.solved)                   # what events and outputs read
    event_values = sp.lambdify(args + (solved,), list(events), modules="math", cse=True)
    output_values = sp.lambdify(args + (solved,), list(outputs), modules="numpy", cse=True)

    def reads(exprs) -> bool:
        return bool(set().union(*(sp.sympify(e).free_symbols for e in exprs)) & set(solved))
    outputs_read_solution, events_read_solution = reads(outputs), reads(events)

    def solution(time, y, p):
        """The rates and the solution of ``M x = f`` (the speeds' rates, multipliers)."""
        try:
            rates, mass, forcing = parts(time, y, p)
        except (ValueError, ArithmeticError):     # math.sqrt(-1): no longer finite
            return np.full(n, np.nan), np.full(len(solved), np.nan)
        x = np.linalg.solve(np.array(mass, dtype=float), np.array(forcing, dtype=float))
        return rates, x[:len(solved)]

    def rhs(time, y, p):
        rates, x = solution(time, y, p)
        return np.concatenate([rates, x[:n]])

    def event_function(time, y, p):
        x = solution(time, y, p)[1] if events_read_solution else np.zeros(len(solved))
        return np.array(event_values(time, y, p, x), dtype=float)

    def outputs_along(times, states, p):
        states = np.asarray(states, dtype=float)
        x = (np.array([solution(time, y, p)[1] for time, y in zip(times, states)]).T
             if outputs_read_solution else np.zeros((len(solved), len(times))))
        columns = output_values(times, states.T, p, x)
        return np.column_stack([np.broadcast_to(c, np.shape(times)) for c in columns]
                               ) if columns else np.zeros((len(times), 0))

    return Functions(rhs, event_function, outputs_along)


def _c_functions(system: OdeSystem, events, outputs) -> Functions:
    module, hit = build(model_source(system, events, outputs), DECLARATIONS,
                        (stepper_source(),))
    ffi, lib = module.ffi, module.lib
    size, count, width = len(system.state_names), len(events), len(outputs)
    buffer, contiguous = ffi.from_buffer, np.ascontiguousarray

    def rhs(time, y, p):
        out = np.empty(size)
        lib.dynsym_rhs(time, buffer("double[]", contiguous(y, dtype=float)),
                       buffer("double[]", contiguous(p, dtype=float)), buffer("double[]", out))
        return out

    def event_function(time, y, p):
        out = np.empty(max(count, 1))
        lib.dynsym_events(time, buffer("double[]", contiguous(y, dtype=float)),
                          buffer("double[]", contiguous(p, dtype=float)),
                          buffer("double[]", out))
        return out[:count]

    def outputs_along(times, states, p):
        times = contiguous(times, dtype=float)
        out = np.empty((len(times), max(width, 1)))
        lib.dynsym_outputs_along(len(times), buffer("double[]", times),
                                 buffer("double[]", contiguous(states, dtype=float)),
                                 buffer("double[]", contiguous(p, dtype=float)),
                                 buffer("double[]", out))
        return out[:, :width]

    return Functions(rhs, event_function, outputs_along, module, hit)


@dataclass(frozen=True)
class Backend:
    """A named way to make numeric functions; ``available()`` says whether it can run."""

    name: str
    make: Callable
    available: Callable


#: The registry of back ends, in order of preference.
BACKENDS = {"c": Backend("c", _c_functions, have_compiler),
            "lambdify": Backend("lambdify", _lambdify_functions, lambda: True)}


def default_backend() -> str:
    """The first available back end (``c`` with a compiler, else ``lambdify``)."""
    return next(name for name, backend in BACKENDS.items() if backend.available())
