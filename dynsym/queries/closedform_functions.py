"""The closed-form query functions of the DSL, joined into its function table
(:data:`dynsym.queries.functions.FUNCTIONS`): states, work and energy, impulse and momentum.

Each implementation is a thin adapter: it unpacks the evaluated arguments and calls the
module of its principle (:mod:`dynsym.closedform.work`, :mod:`~dynsym.closedform.energy`,
:mod:`~dynsym.closedform.impulse`, ...). Where the
module returns an :class:`~dynsym.expr.values.Answer`, its steps reach the find's result
(``FindResult.steps``, and ``"steps"`` in the JSON).

Examples
--------
>>> CLOSED_FORM["work"].group
'closed form'
"""

from __future__ import annotations

import sympy as sp

from ..closedform import energy, impulse as impulse_, work as work_
from ..closedform.answer import NoClosedForm
from ..closedform.direct import rate_from_position
from ..closedform.fourier import coefficient
from ..closedform.momentum import mass_centre
from ..closedform.oscillator import LinearOscillator
from ..closedform.variable_mass import mass_centre_equation
from ..eom import derive_eom
from ..errors import DynsymError
from ..expr.evaluate import CallError
from ..expr.instant import at_instant
from ..expr.values import Kind
from ..kinetics import loads as loads_
from ..kinetics import momentum as momentum_
from ..model.symbols import derivative
from .registry import count_argument, registrar

S, V, P, I, MAT = Kind.SCALAR, Kind.VECTOR, Kind.POINT, Kind.INSTANT, Kind.MATRIX
GROUP = "closed form"

#: The closed-form functions by name.
CLOSED_FORM: dict = {}
_register = registrar(CLOSED_FORM)


def _guarded(compute):
    """Run ``compute``, turning a library failure into a located call error (its hint
    joins the message)."""
    try:
        return compute()
    except DynsymError as exc:
        problem = exc.diagnostics[0]
        advice = f"; {problem.hint}" if problem.hint else ""
        raise CallError(problem.message + advice, type(exc)) from None


def _coordinate(k, q, call: str):
    if q not in k.model.generalized_coordinates:
        raise CallError(f"{call} takes a coordinate q")


def _at(k, expr, values: dict):
    return at_instant(expr, values, k.model.given_values)


# ---- states ------------------------------------------------------------------------------
@_register("at", [((S, I), S), ((V, I), V)],
           "at(f, S): f (a scalar or a vector) with the values of instant (state) S", GROUP)
def _at_state(k, args):
    value, state = args
    if isinstance(value, sp.Basic):
        return _at(k, value, state)
    return value.applyfunc(lambda c: _at(k, c, state))


@_register("energy", [((I,), S)],
           "energy(S): kinetic plus potential energy T + V in state S", GROUP)
def _energy(k, args):
    model = k.model
    return _at(k, momentum_.kinetic_energy(model) + loads_.potential_energy(model), args[0])


# ---- work and potentials -------------------------------------------------------------------
@_register("work", [((V, P, I, I), S), ((I, I), S)],
           "work(F, P, S1, S2): work of the force F at P from state S1 to S2, along the "
           "straight path in the coordinates; work(S1, S2): of every load of the system",
           GROUP)
def _work(k, args):
    model = k.model
    if len(args) == 2:
        return _guarded(lambda: work_.load_work(model, *args))
    return _guarded(lambda: work_.force_work(model, *args))


@_register("curl", [((V, P), MAT), ((), MAT)],
           "curl(F, P): dQj/dqi - dQi/dqj of the generalized forces of F at P (for x, y, z "
           "Cartesian coordinates, the components of curl F); zero when F is conservative; "
           "curl(): of every load of the system", GROUP)
def _curl(k, args):
    model = k.model
    forces = (work_.generalized_forces(model, *args) if args else work_.load_forces(model))
    return work_.curl(model, forces)


@_register("potential_of", [((V, P, I), S)],
           "potential_of(F, P, R): potential energy V of the conservative force F at P, zero "
           "in the reference state R (which may put a coordinate at oo)", GROUP)
def _potential_of(k, args):
    model = k.model
    forces = work_.generalized_forces(model, args[0], args[1])
    return _guarded(lambda: work_.potential_function(model, forces, args[2]))


# ---- calculus -------------------------------------------------------------------------------
def _variable(x):
    if not isinstance(x, sp.Symbol):
        raise CallError("the variable of integration or differentiation is a constant")
    return x


@_register("integrate", [((S, S, S, S), S)],
           "integrate(f, x, a, b): the definite integral of f over the constant x from a to b",
           GROUP)
def _integrate(k, args):
    f, x, a, b = args
    result = sp.integrate(f, (_variable(x), a, b), conds="none")
    if result.has(sp.Integral):
        raise CallError("sympy finds no closed form for the integral; evaluate it "
                        "numerically", NoClosedForm)
    return result


@_register("diff", [((S, S), S), ((S, S, S), S)],
           "diff(f, x[, n]): the n-th derivative of f in the constant x", GROUP)
def _diff(k, args):
    order = count_argument(args[2]) if len(args) > 2 else 1
    return sp.diff(args[0], _variable(args[1]), order)


# ---- natural frequency by energy -----------------------------------------------------------
@_register("rayleigh", [((S, S, S), S)],
           "rayleigh(T, V, q): the natural frequency p of small oscillations in q about q = 0 "
           "from T and V (Vmax = Tmax with q'max = p qmax: p^2 = V''/m_eff)", GROUP)
def _rayleigh(k, args):
    T, V, q = args
    _coordinate(k, q, "rayleigh(T, V, q)")
    return _guarded(lambda: energy.rayleigh(T, V, q))


@_register("amplitude_period", [((I,), S)],
           "amplitude_period(S): the period of the free oscillation of a one-coordinate "
           "conservative model released from rest in state S, at any amplitude", GROUP)
def _amplitude_period(k, args):
    model = k.model
    coords = model.generalized_coordinates
    if len(coords) != 1:
        raise CallError("amplitude_period(S) needs a model with one coordinate")
    q = coords[0]
    values = args[0]
    if q not in values or values.get(derivative(q, 1), 0) != 0:
        raise CallError("the state of release gives the coordinate and no (or a zero) rate")
    T = momentum_.kinetic_energy(model)
    V = loads_.potential_energy(model)
    return _guarded(lambda: energy.large_amplitude_period(T, V, q, values[q]))


@_register("mass_centre", [((), V)],
           "mass_centre(): the position of the system's mass centre from the origin", GROUP)
def _mass_centre(k, args):
    return mass_centre(k.model)


# ---- impulse and superposition ---------------------------------------------------------------
@_register("unit_step", [((S,), S)],
           "unit_step(x): the unit step u(x) (Heaviside): 0 for x < 0, 1 for x > 0; "
           "unit_step(t - a) switches on at t = a", GROUP)
def _unit_step(k, args):
    return sp.Heaviside(args[0])


@_register("unit_impulse", [((S,), S)],
           "unit_impulse(x): the unit impulse (Dirac delta); unit_impulse(t - a) acts at t = a",
           GROUP)
def _unit_impulse(k, args):
    return sp.DiracDelta(args[0])


@_register("impulse", [((S, S, S), S), ((V, S, S), V)],
           "impulse(F, t1, t2): the impulse Integral(F dt) of a force (or moment) history "
           "from t1 to t2, a scalar or a vector", GROUP)
def _impulse(k, args):
    history, start, end = args
    if isinstance(history, sp.Basic):
        return _guarded(lambda: impulse_.impulse(history, start, end))
    return _guarded(lambda: history.applyfunc(lambda c: impulse_.impulse(c, start, end)))


def _oscillator(k, q):
    model = k.model
    if q not in model.generalized_coordinates or len(model.generalized_coordinates) != 1:
        raise CallError("the superposition integral takes the coordinate of a model with one "
                        "coordinate")
    return _guarded(lambda: LinearOscillator.of(derive_eom(model).row(q), q))


@_register("impulse_response", [((S,), S)],
           "impulse_response(q): g(t), the motion after a unit impulse from rest (linear, "
           "one coordinate)", GROUP)
def _impulse_response(k, args):
    return _oscillator(k, args[0]).impulse_response()


@_register("step_response", [((S,), S)],
           "step_response(q): h(t), the motion under a unit step force from rest", GROUP)
def _step_response(k, args):
    return _oscillator(k, args[0]).step_response()


@_register("response", [((S,), S)],
           "response(q): the motion from the initial state under the forcing, by "
           "superposition: free motion plus Integral(F(tau) g(t - tau) dtau)", GROUP)
def _response(k, args):
    oscillator = _oscillator(k, args[0])
    return _guarded(lambda: oscillator.response(*_initial(k, args[0])))


def _initial(k, q):
    initial = k.model.initial
    values = dict(initial.values) if initial is not None else {}
    return values.get(q, 0), values.get(derivative(q, 1), 0)


@_register("free_response", [((S,), S)],
           "free_response(q): the free motion from the initial state of a linear damped "
           "oscillator, piecewise over the underdamped, critical and overdamped regimes",
           GROUP)
def _free_response(k, args):
    oscillator = _oscillator(k, args[0])
    return _guarded(lambda: oscillator.regimes(*_initial(k, args[0])))


# ---- Fourier series -----------------------------------------------------------------------
def _fourier(kind):
    def impl(k, args):
        forcing, p, n = args
        if not (n == 0 or isinstance(n, sp.Symbol) or (n.is_integer and n.is_positive)):
            raise CallError("the harmonic number is 0, a positive whole number or a constant")
        return _guarded(lambda: coefficient(forcing, p, n, kind))
    return impl


_register("fourier_cos", [((S, S, S), S)],
          "fourier_cos(F, p, n): a_n = 1/p Integral(F cos(n pi t/p)) over the period 2p "
          "(n = 0: the mean a0 = 1/(2p) Integral F)", GROUP)(_fourier(sp.cos))
_register("fourier_sin", [((S, S, S), S)],
          "fourier_sin(F, p, n): b_n = 1/p Integral(F sin(n pi t/p)) over the period 2p",
          GROUP)(_fourier(sp.sin))


@_register("mass_centre_equation", [((), V)],
           "mass_centre_equation(): F - d^2(m r_c)/dt^2 for the whole system, zero along the "
           "motion; for parts whose masses change with the motion (a falling chain)", GROUP)
def _mass_centre_equation(k, args):
    return _guarded(lambda: mass_centre_equation(k.model))


@_register("rate_from_position", [((S, S, I), S)],
           "rate_from_position(a, q, S): q' as a function of q when q'' = a(q), from state S "
           "(q'^2 = q'(S)^2 + 2 Integral a dq, the non-negative root)", GROUP)
def _rate_from_position(k, args):
    a, q, state = args
    _coordinate(k, q, "rate_from_position(a, q, S)")
    return _guarded(lambda: rate_from_position(a, q, state))


@_register("steady_response", [((S, S, S), S)],
           "steady_response(q, p, N): the steady response of a linear oscillator to its "
           "forcing repeated with the period 2p, to N harmonics", GROUP)
def _steady_response(k, args):
    q, p, harmonics = args
    if not (isinstance(harmonics, sp.Integer) and 1 <= harmonics <= 50):
        raise CallError("the number of harmonics is a whole number from 1 to 50")
    oscillator = _oscillator(k, q)
    return _guarded(lambda: oscillator.steady_response(p, int(harmonics)))
