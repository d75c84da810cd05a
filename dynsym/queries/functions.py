"""The DSL's function table: the functions a query may call, by name, each a thin adapter
from the evaluated arguments to a plain function of its domain (kinematics, kinetics,
equations of motion, linearization, closed forms).

The entries (:class:`~dynsym.queries.registry.Function`) list their accepted argument
kinds (possibly several overloads) and the kind of their result, so that the same table
serves type checking (errors at build time, with columns) and evaluation: pass
:data:`FUNCTIONS` to :class:`~dynsym.expr.evaluate.Evaluator`. The closed-form functions
come from :mod:`dynsym.queries.closedform_functions`.

Examples
--------
>>> sorted(n for n in FUNCTIONS if FUNCTIONS[n].group == "kinematics")
['acc', 'angacc', 'angvel', 'dt', 'ic', 'pos', 'vel']
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy as sp

from ..closedform.answer import step, term
from ..eom import derive_eom
from ..errors import KinematicsError
from ..expr.evaluate import CallError
from ..expr.simplify import tidy
from ..expr.values import SCALAR_FUNCTIONS, Answer, Kind
from ..kinematics import path
from ..kinetics import inertia as inertia_
from ..kinetics import loads as loads_
from ..kinetics import momentum as momentum_
from ..kinetics import newton_euler
from ..kinematics.contact import rim_vector
from ..kinematics.instant_centre import NoInstantCentre, instant_centre
from ..model.symbols import t
from ..output.printing import latex, text
from .closedform_functions import CLOSED_FORM
from .registry import count_argument, registrar

S, V, F, P, B = Kind.SCALAR, Kind.VECTOR, Kind.FRAME, Kind.POINT, Kind.BODY


_CORE: dict = {}
_register = registrar(_CORE)


# The domains only some queries use are imported by their first call: a derive without
# them starts without these modules (about 11 ms for the linearization and the operating
# points, 3 ms for the closed-form motion).
def _linearization():
    """:mod:`dynsym.eom.linearize`."""
    from ..eom import linearize
    return linearize


def _closed_form_motion():
    """:mod:`dynsym.closedform.motion`."""
    from ..closedform import motion
    return motion


# ---- scalar functions ------------------------------------------------------------------
for _name, _func in SCALAR_FUNCTIONS.items():
    _register(_name, [((S,), S)], f"{_name}(x)", "scalar")(
        lambda k, args, f=_func: f(args[0]))


@_register("atan2", [((S, S), S)], "atan2(y, x): the angle of the point (x, y)", "scalar")
def _atan2(k, args):
    return sp.atan2(args[0], args[1])


@_register("period", [((S,), S)], "period(f): the smallest period of f in time", "scalar")
def _period(k, args):
    period = sp.periodicity(args[0], t)
    if period is None or period == 0:
        raise CallError("the expression is not periodic in t (or its period cannot be found)")
    return period


# ---- vector algebra ----------------------------------------------------------------------
@_register("dot", [((V, V), S)], "dot(u, v): scalar product", "vector")
def _dot(k, args):
    return k.dot(args[0], args[1])


@_register("cross", [((V, V), V)], "cross(u, v): vector product", "vector")
def _cross(k, args):
    return k.cross(args[0], args[1])


@_register("mag", [((V,), S)], "mag(v): magnitude |v|", "vector")
def _mag(k, args):
    return k.magnitude(args[0])


@_register("unit", [((V,), V)], "unit(v): v/|v|", "vector")
def _unit(k, args):
    return args[0] / k.magnitude(args[0])


@_register("rim", [((V, V, S), V)],
           "rim(a, n, r): from the centre of a disc of radius r and axle a to its rim's "
           "point lowest along n (a wheel's contact with a plane of normal n)", "vector")
def _rim(k, args):
    return rim_vector(k, *args)


# ---- kinematics -----------------------------------------------------------------------------
@_register("angvel", [((F, F), V)], "angvel(B, A): angular velocity of B relative to A",
           "kinematics")
def _angvel(k, args):
    return k.angvel(args[0], args[1])


@_register("angacc", [((F, F), V)], "angacc(B, A): angular acceleration of B relative to A",
           "kinematics")
def _angacc(k, args):
    return k.angacc(args[0], args[1])


@_register("pos", [((P,), V), ((P, P), V)],
           "pos(P[, Q]): position of P from Q (default: the first point)", "kinematics")
def _pos(k, args):
    return k.pos(*args)


@_register("vel", [((P, F), V), ((P, F, B), V), ((P, F, F), V)],
           "vel(P, A[, B]): velocity of P relative to frame A; with a body (or frame) B, of "
           "the point of B that coincides with P (e.g. a wheel's contact point)", "kinematics")
def _vel(k, args):
    if len(args) == 2:
        return k.vel(args[0], args[1])
    return k.material_vel(*args)


@_register("acc", [((P, F), V)], "acc(P, A): acceleration of P relative to frame A",
           "kinematics")
def _acc(k, args):
    return k.acc(args[0], args[1])


@_register("dt", [((S,), S), ((S, S), S), ((V, F), V), ((V, F, S), V)],
           "dt(f[, n]) or dt(v, A[, n]): n-th time derivative (of a vector, as seen in A)",
           "kinematics")
def _dt(k, args):
    if isinstance(args[0], sp.Basic):
        order = count_argument(args[1]) if len(args) > 1 else 1
        result = args[0]
        for _ in range(order):
            result = k.diff_t(result)
        return result
    order = count_argument(args[2]) if len(args) > 2 else 1
    return k.dt(args[0], args[1], order)


@_register("ic", [((F, F, P), V)],
           "ic(B, A, Q): instant centre of body B's plane motion relative to A, using the "
           "body point Q; its position from A's origin", "kinematics")
def _ic(k, args):
    try:
        return instant_centre(k, *args)
    except NoInstantCentre as exc:
        raise CallError(str(exc), KinematicsError) from None
    except ZeroDivisionError:
        raise CallError(f"{args[0]} does not rotate relative to {args[1]}: its motion is a "
                        "translation, with no instant centre", KinematicsError) from None


# ---- path coordinates ---------------------------------------------------------------------
_PATH = {
    "speed": (path.speed, S, "speed(P, A): |v| of P relative to A"),
    "tangent": (path.tangent, V, "tangent(P, A): unit tangent e_t of P's path in A"),
    "normal": (path.normal, V, "normal(P, A): principal normal e_n of P's path in A"),
    "binormal": (path.binormal, V, "binormal(P, A): binormal e_b = e_t x e_n"),
    "curvature": (path.curvature, S, "curvature(P, A): curvature kappa of P's path in A"),
    "radius_of_curvature": (path.radius_of_curvature, S,
                            "radius_of_curvature(P, A): 1/kappa"),
    "torsion": (path.torsion, S, "torsion(P, A): torsion of P's path in A"),
    "tangential_acc": (path.tangential_acc, S,
                       "tangential_acc(P, A): s'', the acceleration along the path"),
}
for _name, (_impl, _kind, _doc) in _PATH.items():
    _register(_name, [((P, F), _kind)], _doc, "path")(
        lambda k, args, f=_impl: f(k, args[0], args[1]))


# ---- kinetics --------------------------------------------------------------------------------


def _masses(k, args):
    """The masses named by a leading body or particle-point argument (all when absent)."""
    if not args:
        return None
    name = args[0]
    model = k.model
    if model.kind_of(name) == "body":
        return (model.body(name),)
    particle = model.particle_at(name)
    if particle is None:
        raise CallError(f"no particle at point {name}")
    return (particle,)


@_register("kinetic_energy", [((), S), ((B,), S), ((P,), S)],
           "kinetic_energy([X]): of the system, or of body X, or of the particle at X",
           "kinetics")
def _kinetic_energy(k, args):
    return momentum_.kinetic_energy(k.model, _masses(k, args))


@_register("potential_energy", [((), S)],
           "potential_energy(): of gravity, springs and potentials (gravity zero at the "
           "origin)", "kinetics")
def _potential_energy(k, args):
    return loads_.potential_energy(k.model)


@_register("dissipation", [((), S)],
           "dissipation(): Rayleigh's dissipation function of the dampers and drags (their "
           "generalized forces are -dR/dq')", "kinetics")
def _dissipation(k, args):
    return loads_.dissipation(k.model)


@_register("momentum", [((), V), ((B,), V), ((P,), V)],
           "momentum([X]): linear momentum of the system, a body or a particle", "kinetics")
def _momentum(k, args):
    return momentum_.momentum(k.model, _masses(k, args))


@_register("angular_momentum", [((P,), V), ((B, P), V), ((P, P), V)],
           "angular_momentum([X,] P): about point P, of the system or of X (absolute "
           "velocities, H_P)", "kinetics")
def _angular_momentum(k, args):
    return momentum_.angular_momentum(k.model, args[-1], _masses(k, args[:-1]))


@_register("relative_angular_momentum", [((P,), V), ((B, P), V), ((P, P), V)],
           "relative_angular_momentum([X,] P): h_P, with velocities relative to P",
           "kinetics")
def _relative_angular_momentum(k, args):
    return momentum_.relative_angular_momentum(k.model, args[-1], _masses(k, args[:-1]))


@_register("eom", [((S,), S)],
           "eom(q): the equation of motion of coordinate q, as an expression equal to zero "
           "(M q'' - f, by the model's method)", "kinetics")
def _eom(k, args):
    model = k.model
    if args[0] not in model.generalized_coordinates:
        raise CallError("eom(...) takes a coordinate")
    try:
        return derive_eom(model).simplified().row(args[0])
    except ValueError as exc:
        raise CallError(str(exc)) from None


@_register("motion", [((S,), S), ((S, S, S), S)],
           "motion(f[, eps, n]): f along the motion from the initial state, in closed form "
           "(to order n in the small constant eps)", "kinetics")
def _motion(k, args):
    model = k.model
    small, order = None, 1
    if len(args) == 3:
        small = args[1]
        if not (isinstance(small, sp.Symbol) and model.kind_of(str(small)) == "constant"):
            raise CallError("the small parameter of motion(f, eps, n) is a constant")
        order = count_argument(args[2], "the order n of motion(f, eps, n)")
    motion = _closed_form_motion()
    solution = k.cached(("motion", small, order), lambda: motion.motion(model, small, order))
    value = motion.along(model, args[0], solution)
    if small is not None:
        value = sp.series(value, small, 0, order + 1).removeO()
    steps = motion.motion_steps(model, solution, small, order)
    if args[0] not in solution:
        steps += (step("along the motion", latex(args[0]), value),)
    return Answer(value, steps)


# ---- linearization ----------------------------------------------------------------------------
I, MAT = Kind.INSTANT, Kind.MATRIX


def _linear_matrix(name: str, index: int, doc: str):
    def impl(k, args):
        return _linearization().linear_matrices(k.model, args[0])[index]
    _register(name, [((I,), MAT)], doc, "linearization")(impl)


_linear_matrix("mass_matrix", 0, "mass_matrix(S): M0 at operating point S")
_linear_matrix("damping_matrix", 1, "damping_matrix(S): C0 = dR/dq' at operating point S")
_linear_matrix("stiffness_matrix", 2, "stiffness_matrix(S): K0 = dR/dq at operating point S")
_linear_matrix("forcing", 3, "forcing(S): R0 = M0 a0 - f0, the residual at operating point S "
               "(its negative shifts the equilibrium)")


@_register("state_matrix", [((I,), MAT)],
           "state_matrix(S): [[0, I], [-M0^-1 K0, -M0^-1 C0]] at operating point S",
           "linearization")
def _state_matrix(k, args):
    return _linearization().state_matrix(k.model, args[0])


@_register("input_matrix", [((I,), MAT)],
           "input_matrix(S): [[0], [-M0^-1 dR/dr]] for the inputs r at operating point S",
           "linearization")
def _input_matrix(k, args):
    from ..eom.linearize import input_matrix
    return input_matrix(k.model, args[0])


@_register("linearize", [((S, I), S)],
           "linearize(f, S): first-order expansion of f in the state about S", "linearization")
def _linearize(k, args):
    return _linearization().linearize(k.model, args[0], args[1])


@_register("natural_frequencies", [((I,), MAT)],
           "natural_frequencies(S): roots w of det(K0 + i w G0 - w^2 M0) = 0 about S (G0 the "
           "gyroscopic part of C0), ascending",
           "linearization")
def _natural_frequencies(k, args):
    found = _linearization().natural_frequencies(k.model, args[0])
    return Answer(sp.ImmutableMatrix(found), tuple(
        step(f"mode {i} is unstable: its squared frequency is {mode.words} as exp(s t) "
             f"{mode.rate_words} s", f"s_{{{i}}}", mode.rate,
             (term("squared frequency", rf"\omega_{{{i}}}^{{2}}", mode.square, f"w_{i}^2"),),
             relation=mode.relation.format(rf"\omega_{{{i}}}"))
        for i, mode in enumerate((_unstable(k.model, w) for w in found), start=1)
        if mode is not None))


@dataclass(frozen=True)
class _Unstable:
    """A mode that grows as ``exp(s*t)``: its ``w^2``, the rate ``s``, and how they read
    (``relation``: ``s`` from the frequency's LaTeX, ``{}``)."""

    square: sp.Expr
    rate: sp.Expr
    words: str
    rate_words: str
    relation: str


def _unstable(model, frequency) -> _Unstable | None:
    """The mode of a frequency whose square is negative at the model's given values (it
    grows as ``exp(s*t)``, ``s = |w|``) or not real (flutter: it oscillates as it grows,
    ``s`` the one of ``+-i w`` with a positive real part), else ``None``."""
    frequency = frequency.xreplace(model.given_values)     # the decimals kept by name
    square = tidy(frequency**2)
    if square.is_negative:
        return _Unstable(square, tidy(-sp.I * frequency),
                         "negative, so it does not oscillate but grows", "at the rate",
                         r"\sqrt{{-{}^{{2}}}}")
    if square.is_real is False:
        turn = -sp.I if sp.im(frequency).is_positive else sp.I
        return _Unstable(square, tidy(turn * frequency),
                         "not real (flutter), so it oscillates and grows", "with",
                         ("-" if turn == -sp.I else "") + r"\mathrm{{i}}\,{}")
    return None


@_register("eigenvalues", [((I,), MAT)],
           "eigenvalues(S): of the state matrix about S (stable when all real parts < 0)",
           "linearization")
def _eigenvalues(k, args):
    return sp.Matrix(_linearization().eigenvalues(k.model, args[0]))


# ---- inertia ----------------------------------------------------------------------------------
@_register("inertia", [((B,), MAT), ((B, P), MAT), ((B, P, F), MAT)],
           "inertia(B[, P[, F]]): inertia tensor of body B about its centre (or point P), in "
           "B's axes (or F's); products of inertia negated off the diagonal", "kinetics")
def _inertia(k, args):
    body = k.model.body(args[0])
    tensor = sp.Matrix(body.inertia)
    if len(args) > 1:
        offset = k.express(k.pos(args[1], body.center), body.frame)
        tensor = inertia_.parallel_axis(tensor, body.mass, offset)
    if len(args) > 2:
        tensor = inertia_.rotate_axes(tensor, k.dcm(args[2], body.frame))
    return tensor


@_register("principal_moments", [((B,), MAT), ((B, P), MAT)],
           "principal_moments(B[, P]): principal moments of inertia (about the centre or P), "
           "ascending", "kinetics")
def _principal_moments(k, args):
    return sp.Matrix(inertia_.principal(_inertia(k, args))[0])


@_register("principal_axes", [((B,), MAT), ((B, P), MAT)],
           "principal_axes(B[, P]): the principal axes as rows (unit vectors in B's axes), in "
           "the order of principal_moments", "kinetics")
def _principal_axes(k, args):
    return inertia_.principal(_inertia(k, args))[1]


# ---- Newton-Euler residuals -----------------------------------------------------------------
@_register("newton", [((), V), ((B,), V), ((P,), V)],
           "newton([X]): F - m a_c for the system, a body or the particle at X (zero along the "
           "motion; reactions declared as forces)", "kinetics")
def _newton(k, args):
    masses = _masses(k, args)
    return newton_euler.newton(k.model, masses[0] if masses else None)


@_register("euler", [((P,), V), ((B, P), V), ((P, P), V)],
           "euler([X,] P): M_P - dH_P/dt - m v_P x v_c about point P, for the system or X",
           "kinetics")
def _euler(k, args):
    masses = _masses(k, args[:-1])
    return newton_euler.euler(k.model, args[-1], masses[0] if masses else None)


@_register("moment", [((P,), V), ((B, P), V), ((P, P), V)],
           "moment([X,] P): moment about P of the loads on the system or on X", "kinetics")
def _moment(k, args):
    masses = _masses(k, args[:-1])
    return newton_euler.applied_moment(k.model, args[-1], masses[0] if masses else None)


@_register("force", [((), V), ((B,), V), ((P,), V)],
           "force([X]): resultant of the loads on the system or on X", "kinetics")
def _force(k, args):
    masses = _masses(k, args)
    return newton_euler.applied_force(k.model, masses[0] if masses else None)


@_register("frequency", [((I,), S), ((I, S), S)],
           "frequency(S[, k]): the k-th natural frequency about S (default the lowest); an error "
           "giving the growth rate about an unstable equilibrium",
           "linearization")
def _frequency(k, args):
    found = _linearization().natural_frequencies(k.model, args[0])
    index = count_argument(args[1], "the index k of frequency(S, k)") if len(args) > 1 else 1
    if index > len(found):
        raise CallError(f"frequency(S, {index}): the model has {len(found)} finite natural "
                        f"frequenc{'y' if len(found) == 1 else 'ies'}")
    frequency = found[index - 1]
    mode = _unstable(k.model, frequency)
    if mode is not None:
        raise CallError(f"the operating point is an unstable equilibrium: w^2 = "
                        f"{text(mode.square)} is {mode.words.replace('it ', 'this mode ', 1)}"
                        f" as exp(s*t) {mode.rate_words} s = {text(mode.rate)} "
                        "(eigenvalues gives the state matrix's every rate)")
    return frequency


# ---- algebra -----------------------------------------------------------------------------------
@_register("limit", [((S, S, S), S)],
           "limit(f, x, a): the limit of f as the constant x tends to a (a may be oo)",
           "scalar")
def _limit(k, args):
    f, x, a = args
    if not isinstance(x, sp.Symbol):
        raise CallError("the variable of a limit is a constant")
    return sp.limit(f, x, a)


@_register("replace", [((S, I), S)],
           "replace(f, S): f with each coordinate given a value in instant S replaced by that "
           "value as a function of time (its rates follow by differentiation)", "scalar")
def _replace(k, args):
    solution = {q: v for q, v in args[1].items() if q in k.model.generalized_coordinates}
    return _closed_form_motion().along(k.model, args[0], solution)


#: Every function of the DSL by name.
FUNCTIONS = {**_CORE, **CLOSED_FORM}

_RESULTS: dict = {}
registrar(_RESULTS)("elliptic_k", [((S,), S)],
                    "elliptic_k(m): the complete elliptic integral of the first kind, of the "
                    "parameter m = k^2", "scalar")(lambda k, args: sp.elliptic_k(args[0]))
#: The functions an answer may call as they are: the mathematical ones (elementary
#: functions, vector algebra, the unit step and impulse) and ``dt`` of a scalar (a rate's
#: other notation); and those results print that a model has no use for (no generated
#: code evaluates them): the elliptic integral of ``amplitude_period``'s pendulum period.
MATHEMATICAL = frozenset(SCALAR_FUNCTIONS) | {"atan2", "dot", "cross", "mag", "unit",
                                             "unit_step", "unit_impulse", "dt"}


def _refused(entry):
    """``entry`` as an answer calls it: refused, with why. A query of the model (``vel``,
    ``kinetic_energy``, ``eom``, ``integrate`` ...) would hand in the question as its
    answer, and be judged correct."""
    def refuse(k, args):
        raise CallError(f"{entry.name}(...) computes from the model: an answer writes out "
                        "its result, with the elementary functions (sqrt, sin, cos, exp, "
                        "log, ...), dot, cross, mag, unit, unit_step, unit_impulse and dt(f) "
                        "of a scalar")
    return replace(entry, impl=refuse)


def _answer_dt(k, args):
    """``dt`` in an answer: of a scalar (a rate, as ``x'``), not of a vector in a frame
    (the rotating-frame rule is the work asked for)."""
    if not isinstance(args[0], sp.Basic):
        raise CallError("dt(v, A) of a vector computes from the model: an answer writes "
                        "out the derivative (the rotating-frame rule's work); dt(f) of a "
                        "scalar is allowed")
    return _dt(k, args)


#: What an answer may call (:data:`MATHEMATICAL`); the DSL's other functions are known to
#: it, to say why they are refused there.
ANSWER_FUNCTIONS = {**{name: entry if name in MATHEMATICAL else _refused(entry)
                       for name, entry in FUNCTIONS.items()},
                    "dt": replace(FUNCTIONS["dt"], impl=_answer_dt), **_RESULTS}
