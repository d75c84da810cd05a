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

import math
import time
from typing import Callable

import numpy as np
import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..queries.dimensions import energy_unit, state_units
from .initial import initial_problems, initial_state
from .integration import Settings, integrate
from .rhs import Rhs, make_rhs
from .stepper import labelled, output_times, reporter
from .system import BAUMGARTE, DEFAULT_OUTPUTS
from .trajectory import Trajectory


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


def check_values(params: dict | None, initial: dict | None) -> Callable[[Rhs], None]:
    """A check of a right-hand side's values: raises a
    :class:`~dynsym.errors.ModelError` with every needed parameter without a value and
    every state variable without an initial value (``params`` and ``initial`` as
    :func:`simulate` takes them), each at its line; make_rhs's ``before_compile``, so
    that a missing value is told before the compiler runs.

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.numeric.rhs import make_rhs
    >>> m = dynsym.parse("constants k\\ncoordinates x\\nframe N\\npoint O\\n"
    ...                  "point P = O + x*N.x\\nparticle P, mass 1\\npotential k*x^2/2")
    >>> try:
    ...     make_rhs(m, backend="lambdify", before_compile=check_values({}, {"x": 1}))
    ... except ModelError as e:
    ...     print(*(d.message for d in e.diagnostics), sep="; ")
    the parameter k has no value; the initial state lacks x'
    """
    def check(rhs: Rhs) -> None:
        resolved = resolve_parameters(params or {}, rhs.system.defaults)
        problems = rhs.missing({**rhs.system.defaults, **resolved}) \
            + initial_problems(rhs.system, initial)
        if problems:                      # every missing value at once, each at its line
            raise ModelError(problems)
    return check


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
        Prescribed function name to its sympy expression in ``t``, or a number for a
        function that keeps that value (``{"omega": 1.0}``); anything else (a
        string, a Python callable) is refused with a :class:`~dynsym.errors.ModelError`.
    method : str, optional
        A name in :data:`~dynsym.numeric.integration.METHODS`; default ``dopri5`` (compiled)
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
        Called with the fraction done as the run proceeds, from inside the one
        integration (it observes it: the result is the same bit for bit without it).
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
    checked = check_values(params, initial)
    if rhs is None:                       # checked before the back end compiles
        rhs = make_rhs(model, eom=eom, backend=backend, functions=functions,
                       events=[e.expr for e in events], baumgarte=baumgarte,
                       outputs=outputs, before_compile=checked, given=tuple(params or ()))
    else:
        checked(rhs)
    p = rhs.parameter_vector(resolve_parameters(params or {}, rhs.system.defaults))
    values = {name: v for name, v in zip(rhs.parameter_names, p.tolist()) if not math.isnan(v)}
    y0 = np.array(initial_state(rhs.system, initial, values))
    method = method or ("dopri5" if rhs.functions.module is not None else "RK45")
    settings = Settings(rtol=rtol, atol=atol, max_step=max_step)
    events = tuple(events)

    watch, start = reporter(progress, float(t_end)), time.perf_counter()
    motion = labelled(integrate(rhs, y0, p, output_times(float(t_end), samples), method,
                                settings, events, watch), [e.label for e in events])
    seconds = time.perf_counter() - start
    if watch:
        watch(t_end)
    t, y = np.array(motion.t), np.array(motion.y).reshape(-1, len(y0))
    message = motion.message
    singular = None if motion.success else rhs.system.singular_mass(t[-1], y[-1], p)
    if singular:
        message += f": {singular.message} ({singular.hint})" if singular.hint else \
            f": {singular.message}"
    outputs = rhs.functions.outputs(t, y, p)
    return Trajectory(t, y, rhs.state_names, values,
                      {name: outputs[:, j] for j, name in enumerate(rhs.output_names)},
                      tuple((label, when, np.asarray(state))
                            for label, when, state in motion.events),
                      rhs.system.conservative,
                      tuple((pt.name, pt.parent) for pt in model.points if pt.parent),
                      message, motion.success, motion.nfev, motion.steps, seconds,
                      rhs.balance, state_units(model, rhs.state_names), energy_unit(model),
                      rhs.system.switching, motion.reached)
