"""``simulate(model, t_end, ...)``: the motion of a model from its initial state, as a
:class:`~dynsym.numeric.trajectory.Trajectory`.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m = 1, g = 9.81, l = 1
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... gravity -g*N.y
... initial theta = 0, theta' = 0
... ''')
>>> tr = simulate(m, 2.0, backend="lambdify")
>>> tr.names, tr.energy_drift < 1e-6
(('theta', "theta'"), True)
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

import numpy as np
import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..model.symbols import order_of
from .integrate import Settings, integrate
from .rhs import Rhs, check_complete, make_rhs
from .system import BAUMGARTE, DEFAULT_OUTPUTS
from .trajectory import Trajectory

#: Chunks of a run reported to a progress callback.
PROGRESS_CHUNKS = 50


def _number(value, parameters: dict, what: str) -> float:
    """``value`` (a number or a sympy expression in the constants) as a float."""
    expr = sp.sympify(value)
    expr = expr.xreplace({s: parameters[s.name] for s in expr.free_symbols
                          if s.name in parameters})
    if not expr.is_number:
        raise ModelError(Diagnostic(f"the value of {what} is not a number: {expr}",
                                    hint="give the constants it uses with --set"))
    return float(expr)


def resolve_parameters(params: dict, known: dict) -> dict:
    """Parameter values as floats; a value may be an expression in other constants
    (``{"k": 2*m}``), evaluated once those are known (``known``: the given values).

    Raises
    ------
    ModelError
        Naming the values that stay symbolic.

    Examples
    --------
    >>> import sympy as sp
    >>> resolve_parameters({"k": 2 * sp.Symbol("m"), "m": 1.5}, {})
    {'m': 1.5, 'k': 3.0}
    """
    known, pending, resolved = dict(known), dict(params), {}
    while pending:
        progress = False
        for name, value in list(pending.items()):
            expr = sp.sympify(value)
            expr = expr.xreplace({s: known[s.name] for s in expr.free_symbols if s.name in known})
            if expr.is_number:
                known[name] = resolved[name] = float(expr)
                del pending[name]
                progress = True
        if not progress:
            raise ModelError(Diagnostic(
                "no number for " + ", ".join(f"{k} = {v}" for k, v in pending.items()),
                hint="give the constants these values use"))
    return resolved


def _state_name(target) -> str:
    base = target.expr if order_of(target) else target
    return str(base.func) + "'" * order_of(target)


def initial_state(state_names, model: Model, overrides: dict | None, parameters: dict
                  ) -> np.ndarray:
    """``y(0)``: the model's ``initial`` line, with ``overrides`` (name to value, e.g.
    ``{"theta": 0.1, "theta'": 0}``) taking precedence.

    Raises
    ------
    ModelError
        Naming the state variables without a value, or an unknown name.
    """
    values = {_state_name(k): v for k, v in (model.initial.values if model.initial else ())}
    values.update(overrides or {})
    check_complete(values, state_names, "state variables", "the initial state lacks {}",
                   "add them to the initial line or give them, e.g. --init {}=0")
    return np.array([_number(values[n], parameters, n) for n in state_names])


def _run(rhs, y0, p, times, method, settings, events, progress):
    """Integrate, in chunks when ``progress`` wants to hear about it."""
    if progress is None:
        return [integrate(rhs, y0, p, times, method, settings, events)]
    pieces, start = [], 0
    bounds = np.linspace(0, len(times) - 1, min(PROGRESS_CHUNKS, len(times) - 1) + 1).astype(int)
    for stop in bounds[1:]:
        piece = integrate(rhs, y0, p, times[start:stop + 1], method, settings, events)
        pieces.append(piece if not pieces else _without_first(piece))
        progress(float(piece.t[-1]) / times[-1])
        if not piece.success or piece.t[-1] < times[stop]:      # failed or stopped
            break
        y0, start = piece.y[-1], stop
    return pieces


def _without_first(piece):
    return replace(piece, t=piece.t[1:], y=piece.y[1:])


def simulate(model: Model, t_end: float, params: dict | None = None,
             initial: dict | None = None, functions: dict | None = None, *,
             method: str | None = None, backend: str | None = None, rtol: float = 1e-8,
             atol: float = 1e-8, samples: int = 1001, events=(), eom=None,
             baumgarte: tuple = BAUMGARTE, max_step: float = np.inf,
             progress: Callable | None = None, outputs=DEFAULT_OUTPUTS,
             rhs: Rhs | None = None) -> Trajectory:
    """The motion of ``model`` from ``t = 0`` to ``t_end``.

    Parameters
    ----------
    model : Model
    t_end : float
    params : dict, optional
        Constant name to value; given values (``constants g = 9.81``) are defaults.
    initial : dict, optional
        State name (``"q"``, ``"q'"`` or a speed) to value, over the model's ``initial``.
    functions : dict, optional
        Prescribed function name to its sympy expression in ``t``.
    method : str, optional
        A name in :data:`~dynsym.numeric.integrate.METHODS`; default ``dopri5`` (compiled)
        with the ``c`` back end, else ``RK45``.
    backend : str, optional
        ``c`` or ``lambdify`` (default: ``c`` when a compiler is present).
    rtol, atol : float
    samples : int
        Number of equally spaced output times.
    events : sequence of Event
        Zero crossings to record or stop at.
    eom : EquationsOfMotion, optional
        Default: derived by the model's method.
    baumgarte : (float, float)
        Constraint stabilisation rates.
    max_step : float
    progress : callable, optional
        Called with the fraction done as the run proceeds (the run is then made in
        chunks, each starting the integrator anew from the last state).
    outputs : sequence of str
        Groups of :data:`~dynsym.numeric.system.OUTPUTS` to evaluate along the motion
        (``energy``, ``momentum``, ``positions``, ``constraints``; default all but
        ``momentum``).
    rhs : Rhs, optional
        A right-hand side already made for this model (skips code generation).

    Raises
    ------
    ModelError
        Listing missing parameter values, initial values or prescribed functions.
    """
    if not t_end > 0:
        raise ModelError(Diagnostic(f"the end time must be positive, not {t_end}"))
    rhs = rhs or make_rhs(model, eom=eom, backend=backend, functions=functions,
                          events=[e.expr for e in events], baumgarte=baumgarte,
                          outputs=outputs)
    p = rhs.parameter_vector(resolve_parameters(params or {}, rhs.system.defaults))
    values = dict(zip(rhs.parameter_names, p.tolist()))
    y0 = initial_state(rhs.state_names, model, initial, values)
    method = method or ("dopri5" if rhs.functions.module is not None else "RK45")
    settings = Settings(rtol=rtol, atol=atol, max_step=max_step)
    times = np.linspace(0.0, float(t_end), max(int(samples), 2))
    pieces = _run(rhs, y0, p, times, method, settings, tuple(events), progress)
    t = np.concatenate([piece.t for piece in pieces])
    y = np.vstack([piece.y for piece in pieces])
    outputs = rhs.functions.outputs(t, y, p)
    recorded = tuple((events[i].label, tt, yy) for piece in pieces for i, tt, yy in piece.events)
    last = pieces[-1]
    return Trajectory(t, y, rhs.state_names, values,
                      {name: outputs[:, j] for j, name in enumerate(rhs.output_names)},
                      recorded, rhs.system.conservative,
                      tuple((pt.name, pt.parent) for pt in model.points if pt.parent),
                      last.message, last.success, sum(pc.nfev for pc in pieces),
                      sum(pc.steps for pc in pieces))
