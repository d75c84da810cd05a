"""The first-order system ``y' = F(t, y, p)`` of a model's equations of motion, in plain
symbols, ready for code generation.

The state is ``y = (q_1, ..., q_n, u_1, ..., u_n)``: the coordinates, then the generalized
speeds (the coordinates' rates, or the declared speeds of frames with ``speeds``, whose
kinematic equations ``q' = W(q) u`` give the coordinates' rates). The parameters ``p`` are
the model's constants in declaration order; constants with a given value have it as their
default. Prescribed functions of time (``functions``) are replaced by the expressions in
``t`` given for them (their derivatives are taken symbolically).

``M(t, y, p) x = f(t, y, p)`` is kept as it is (``x`` the speeds' rates, then any
multipliers): it is solved numerically per evaluation, never inverted symbolically.
Holonomic constraints are stabilised (Baumgarte): the acceleration-level constraint rows
``A u' + rest = 0`` become ``A u' + rest + 2 alpha C' + beta^2 C = 0`` (motion constraints:
``+ alpha C``), so the constraint error decays instead of drifting.

Examples
--------
>>> import dynsym
>>> from dynsym.eom import derive_eom
>>> m = dynsym.parse('''
... constants M, g = 9.81, r
... coordinates phi
... frame N
... frame D = rotate(N, z, phi)
... point O
... point C = O + r*D.y
... particle C, mass M
... gravity -g*N.x
... ''')
>>> s = OdeSystem.of(m, derive_eom(m))
>>> s.state_names, s.parameter_names, s.defaults
(('phi', "phi'"), ('M', 'g', 'r'), {'g': 9.81})
>>> s.forcing
Matrix([[p0_*p1_*p2_*cos(y0_)]])
"""

from __future__ import annotations

import dataclasses
import functools
import numbers
from dataclasses import dataclass, field

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from ..errors import Diagnostic, ModelError
from ..eom.equations import EquationsOfMotion, singular_mass, still_rates
from ..eom.kane import MULTIPLIER_NAME
from ..model.model import Model
from ..model.symbols import derivative, t
from ..model.vector import Vector
from .inert import inert

#: Functions that switch or kink with their argument (:attr:`OdeSystem.switching`).
SWITCHING = (sp.sign, sp.Abs, sp.Heaviside, sp.Min, sp.Max, sp.Piecewise)

#: Default Baumgarte rates ``(alpha, beta)`` in 1/s: critically damped constraint error.
BAUMGARTE = (10.0, 10.0)
#: A mass matrix whose condition number is at least this is singular (for a diagnostic).
SINGULAR_CONDITION = 1e13


def _rate_name(speed) -> str:
    """``q'`` for a coordinate's rate, ``w`` for a declared speed."""
    return f"{speed.expr.func}'" if isinstance(speed, sp.Derivative) else str(speed.func)


def state_symbols(count: int) -> tuple:
    """``y0_, y1_, ...``: the names the generated code reads ``y[i]`` into."""
    return tuple(sp.Symbol(f"y{i}_", real=True) for i in range(count))


def parameter_symbols(count: int) -> tuple:
    return tuple(sp.Symbol(f"p{i}_", real=True) for i in range(count))


def acceleration_symbols(count: int) -> tuple:
    """``a0_, a1_, ...``: the speeds' rates ``y'[n + i]``, which an output may use (the
    back ends evaluate the right-hand side for it)."""
    return tuple(sp.Symbol(f"a{i}_", real=True) for i in range(count))


def multiplier_symbols(count: int) -> tuple:
    """``lam0_, lam1_, ...``: the multipliers of Lagrange's equations, ``x[n + k]`` of the
    solution of ``M x = f``, which an event may use (the back ends solve for them)."""
    return tuple(sp.Symbol(f"lam{i}_", real=True) for i in range(count))


def _function_value(name: str, value) -> sp.Expr:
    """A prescribed function's given value as a sympy expression: an expression in ``t``,
    or a real number for a constant (``1.0`` is the function that is 1 at all times).

    >>> _function_value("omega", 1.5)
    1.50000000000000
    >>> _function_value("omega", "sin(t)")
    Traceback (most recent call last):
    ...
    dynsym.errors.ModelError: error: prescribed function omega: a str is not a value of it; expected a sympy expression in t, e.g. sympy.sin(2*t), or a number for a constant
    """
    if isinstance(value, sp.Expr):
        return value
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return sp.Float(value) if isinstance(value, float) else sp.sympify(value)
    raise ModelError(Diagnostic(
        f"prescribed function {name}: a {type(value).__name__} is not a value of it",
        expected="a sympy expression in t, e.g. sympy.sin(2*t), or a number for a constant"))


def _function_table(model: Model, functions: dict) -> dict:
    """Prescribed ``f(t)`` and their derivatives to the given expressions in ``t``."""
    table = {}
    for given in model.functions:
        if given.name not in functions:
            continue
        value = _function_value(given.name, functions[given.name])
        for order in range(4, 0, -1):
            table[derivative(given.function, order)] = sp.diff(value, t, order)
        table[given.function] = value
    return table


def _impulse_span(model: Model):
    """Where the first load holding an impulse (``unit_impulse``) is stated, if one is."""
    for load in model.loads:
        values = (getattr(load, f.name) for f in dataclasses.fields(load))
        if any(isinstance(v, (Vector, sp.Basic)) and v.atoms(sp.DiracDelta) for v in values):
            return load.span
    return None


@dataclass(frozen=True, eq=False)
class OdeSystem:
    """``y' = (rates(t, y, p), solve(M, f)[:n])`` in plain symbols.

    Attributes
    ----------
    state_names : tuple of str
        ``q1, ..., qn`` then ``q1', ..., qn'`` (or the declared speeds' names).
    parameter_names : tuple of str
        The model's constants, in declaration order.
    defaults : dict
        Given values of constants (name to float).
    rates : sympy.Matrix
        ``q'`` of each coordinate in the state symbols.
    mass_matrix, forcing : sympy.Matrix
        ``M x = f``; ``x`` holds the speeds' rates then the multipliers.
    constraint_errors : sympy.Matrix
        The constraints' residuals (configuration) and velocity-level residuals, for
        reporting.
    to_state : dict
        Model objects (``q(t)``, rates, speeds, constants) to the plain symbols (the rates
        of coordinates with declared speeds to their kinematic equations in them).
    """

    model: Model
    eom: EquationsOfMotion
    state_names: tuple
    parameter_names: tuple
    defaults: dict
    rates: sp.Matrix
    mass_matrix: sp.Matrix
    forcing: sp.Matrix
    constraint_errors: sp.Matrix
    to_state: dict = field(repr=False)
    functions: dict = field(default_factory=dict, repr=False)

    @staticmethod
    def of(model: Model, eom: EquationsOfMotion, functions: dict | None = None,
           baumgarte: tuple = BAUMGARTE, given=()) -> "OdeSystem":
        """The system of ``eom``; ``functions`` maps each prescribed function's name to
        its sympy expression in ``t``; ``given`` names the constants a run gives values
        (not screened for being inert, :func:`~dynsym.numeric.inert.inert`: a run of the
        48-link pendulum with its 97 constants given spent 7 CPU s screening them).

        Raises
        ------
        ModelError
            Listing the prescribed functions without an expression, and any other symbol
            or function of time that is neither state nor parameter.
        """
        functions = dict(functions or {})
        missing = [f.name for f in model.functions if f.name not in functions]
        if missing:
            raise ModelError(Diagnostic(
                "the prescribed functions " + ", ".join(missing) + " have no values",
                hint="give each as an expression in t, e.g. --set " + missing[0] + "=2*sin(t)"))
        coordinates, speeds = eom.coordinates, eom.generalized_speeds
        n = len(coordinates)
        y = state_symbols(2 * n)
        p = parameter_symbols(len(model.constants))
        to_state = _function_table(model, functions)
        for speed, symbol in zip(speeds, y[n:]):
            to_state[speed] = symbol
        for c, symbol in zip(coordinates, y[:n]):
            to_state[c] = symbol
        for c, symbol in zip(model.constants, p):
            to_state[c.symbol] = symbol
        for rate, value in _governed(model, coordinates).items():
            to_state[rate] = value.xreplace(to_state)
        for speed, symbol in zip(speeds, acceleration_symbols(n)):    # for events, outputs
            to_state[derivative(speed, 1)] = symbol
        for multiplier, symbol in zip(eom.multipliers, multiplier_symbols(len(eom.multipliers))):
            to_state[multiplier] = symbol

        def frozen(expr):       # (one pass over the expression)
            return sp.sympify(expr).xreplace(to_state)

        rates = sp.Matrix([frozen(derivative(c, 1)) for c in coordinates])
        mass, forcing = (sp.Matrix(m) for m in eom.matrices_with(to_state))
        errors, correction = _constraint_terms(model, frozen, baumgarte)
        if correction:
            start = forcing.rows - len(correction)
            for i, term in enumerate(correction):
                forcing[start + i] -= term
        defaults = _defaults(model)
        # a constant without a value that the equations hold but do not depend on (a
        # rolling contact's reaction, projected out once sin^2 + cos^2 = 1) needs none
        unset = [symbol for c, symbol in zip(model.constants, p)
                 if c.name not in defaults and c.name not in given]
        zero = dict.fromkeys(inert([*rates, *mass, *forcing], unset), 0)
        if zero:
            rates, mass, forcing = (m.xreplace(zero) for m in (rates, mass, forcing))
        system = OdeSystem(model, eom, tuple(str(c.func) for c in coordinates)
                           + tuple(_rate_name(s) for s in speeds),
                           tuple(c.name for c in model.constants), defaults, rates, mass,
                           forcing, sp.Matrix(errors), to_state, functions)
        system.check(list(rates) + list(mass) + list(forcing) + list(errors))
        return system

    @property
    def n_coordinates(self) -> int:
        return len(self.eom.coordinates)

    @property
    def state(self) -> tuple:
        return state_symbols(len(self.state_names))

    @property
    def parameters(self) -> tuple:
        return parameter_symbols(len(self.parameter_names))

    @property
    def accelerations(self) -> tuple:
        """The symbols of the speeds' rates (see :func:`acceleration_symbols`)."""
        return acceleration_symbols(self.n_coordinates)

    def singular_mass(self, time: float, y, p) -> Diagnostic | None:
        """That the mass matrix is singular at ``time`` in the state ``y`` (parameters
        ``p``), naming the coordinates no mass moves with; ``None`` where it is regular.

        Examples
        --------
        >>> import dynsym
        >>> from dynsym.eom import derive_eom
        >>> m = dynsym.parse('''
        ... constants k = 1, c = 1
        ... coordinates x, y
        ... frame N
        ... point O
        ... point P = O + x*N.x
        ... point Q = P + y*N.x
        ... particle P, mass 1
        ... spring P, Q: k
        ... damper O, Q: c
        ... ''')
        >>> system = OdeSystem.of(m, derive_eom(m))
        >>> print(system.singular_mass(0.0, [1, 0, 0, 0], [1, 1]).hint)
        no mass moves with y: a massless coordinate; eliminate it or give it mass
        """
        numeric = self._mass_at(time, y, p)
        if not np.isfinite(numeric).all():
            return Diagnostic(f"the equations of motion divide by zero at t = {time:g}",
                              hint="the mass matrix is infinite there: the constraints "
                                   "cannot be solved for the dependent speeds in this "
                                   "configuration, or the coordinates are singular in it, "
                                   "as Euler angles at gimbal lock; start elsewhere or "
                                   "choose other coordinates")
        if np.linalg.cond(numeric) < SINGULAR_CONDITION:
            return None
        scale = np.abs(numeric).max(initial=0.0)
        exact = sp.Matrix([[0 if abs(v) <= 1e-14 * scale else float(v) for v in row]
                           for row in numeric])
        speeds = self.eom.generalized_speeds
        still = still_rates(speeds, np.linalg.svd(numeric)[2][-1][:len(speeds)])
        return singular_mass(exact, self.eom.coordinates, f" at t = {time:g}", still,
                             self._singular_cause(y, p))

    def _mass_at(self, time: float, y, p) -> np.ndarray:
        """The mass matrix's numbers at ``time`` in the state ``y`` (NaN where infinite)."""
        values = {t: time, **dict(zip(self.state, y)), **dict(zip(self.parameters, p))}
        entries = self.mass_matrix.xreplace({k: sp.Float(v) for k, v in values.items()})
        return np.array([[complex(e) if e.is_finite else np.nan for e in row]
                         for row in entries.tolist()]).real

    def _singular_cause(self, y, p) -> str:
        """Whose fault a mass matrix singular in the state ``y`` is: ``"state"`` where it is
        regular in one of a few other states (times, coordinates and rates drawn over
        signed ranges, the same constants), ``"constants"`` where it is only with other
        constants (drawn positive), else ``"model"``."""
        rng = np.random.default_rng(0)
        for cause, constants in (("state", lambda: p),
                                 ("constants", lambda: rng.uniform(0.5, 2.0, len(p)))):
            for time, *state in rng.uniform(-2.0, 2.0, (3, len(y) + 1)):
                other = self._mass_at(float(time), state, constants())
                if np.isfinite(other).all() and np.linalg.cond(other) < SINGULAR_CONDITION:
                    return cause
        return "model"

    def freeze(self, expr) -> sp.Expr:
        """A model expression (functions of t, constants) in the plain symbols."""
        return sp.sympify(expr).xreplace(self.to_state)

    def strangers(self, expr) -> set:
        """Names of the symbols and functions in ``expr`` that are neither state,
        parameters nor time."""
        allowed, expr = self._allowed, sp.sympify(expr)
        return {str(a.func) if isinstance(a, AppliedUndef) else str(a)       # (one pass)
                for a in expr.atoms(sp.Symbol, AppliedUndef) if a not in allowed} | {
            f"the rate {self._rate_text(d)}" for d in expr.atoms(sp.Derivative)}

    def _rate_text(self, rate: sp.Derivative) -> str:
        """A derivative left in a frozen expression (an angle's acceleration where speeds
        are declared), in the DSL's primes."""
        names = dict(zip(self.state, self.state_names))
        return str(names.get(rate.expr, rate.expr)) + "'" * rate.derivative_count

    @property
    def multipliers(self) -> tuple:
        """The symbols of the multipliers (see :func:`multiplier_symbols`), if any."""
        return multiplier_symbols(len(self.eom.multipliers))

    @property
    def solved(self) -> tuple:
        """What the solution ``x`` of ``M x = f`` holds, in order, as an event or output
        reads it: the speeds' rates (:attr:`accelerations`), then the multipliers."""
        return self.accelerations + self.multipliers

    @functools.cached_property
    def _allowed(self) -> frozenset:
        return frozenset(self.state + self.parameters + self.solved + (t,))

    def evaluable(self, expr) -> bool:
        """True when generated code can evaluate ``expr``."""
        return not self.strangers(expr)

    def check(self, exprs) -> None:
        """Refuse expressions with a free symbol or function that is not state, parameter
        or time, naming it, and impulses (which no integrator steps over)."""
        if any(sp.sympify(e).has(sp.DiracDelta) for e in exprs):
            raise ModelError(Diagnostic(
                "cannot integrate an impulse (unit_impulse) numerically: the rates jump "
                "at its instant", _impulse_span(self.model),
                hint="state the blow as an impact (impulse-momentum), or as a short pulse "
                     "F*(unit_step(t - t1) - unit_step(t - t1 - dt))/dt"))
        strangers = set().union(*(self.strangers(e) for e in exprs))
        spins = {name: self.model.spin_frame_of(name) for name in strangers}
        frames = {frame.name: frame for frame in spins.values() if frame is not None}
        if frames:
            raise ModelError([Diagnostic(
                f"the motion depends on the orientation of frame {name}, known only by its "
                f"angular velocity: its direction cosines "
                + ", ".join(sorted(n for n, f in spins.items() if f is frame))
                + " have no values", frame.span,
                hint=f"give {name} by its angles (rotate, euler), or spin it about an axis "
                     "fixed in its parent at a rate that integrates (a constant, a "
                     "coordinate's rate)") for name, frame in sorted(frames.items())])
        unmade = sorted(n for n in strangers if MULTIPLIER_NAME.fullmatch(n))
        if unmade:
            made = ", ".join(str(m) for m in self.eom.multipliers)
            raise ModelError(Diagnostic(
                ", ".join(unmade) + (" is not a multiplier" if len(unmade) == 1 else
                                     " are not multipliers") + " of these equations: "
                + (f"they have {made}" if made else "they have none"),
                hint="Lagrange's equations of a constrained model have one multiplier per "
                     "constraint row (eom lagrange)" if not made else None))
        if strangers:
            raise ModelError(Diagnostic(
                "cannot generate code: " + ", ".join(sorted(strangers))
                + " is neither a state variable nor a parameter",
                hint="declare it as a constant, coordinate or prescribed function"))

    def outputs(self, groups=None) -> dict:
        """Named functions of the state in the plain symbols, from the groups of
        :data:`OUTPUTS` asked for (default: all)."""
        frozen = {}
        groups = OUTPUTS if groups is None else groups
        for group in groups:
            frozen.update(OUTPUTS[group](self))
        return frozen

    @property
    def constraint_names(self) -> tuple:
        """``C1, C1'`` for a configuration constraint, ``C2`` for a motion constraint."""
        names = []
        for i, constraint in enumerate(self.model.constraints, start=1):
            names += [f"C{i}", f"C{i}'"] if constraint.kind == "configuration" else [f"C{i}"]
        return tuple(names)

    @functools.cached_property
    def energies(self) -> dict:
        """``energy`` (``T + V``) and ``kinetic_energy`` (``T``) in the plain symbols
        (derived once)."""
        from ..kinetics.loads import potential_energy
        from ..kinetics.momentum import kinetic_energy

        kinetic = kinetic_energy(self.model)
        return {"energy": self.freeze(kinetic + potential_energy(self.model)),
                "kinetic_energy": self.freeze(kinetic)}

    @functools.cached_property
    def balance(self):
        """The quantity a simulation checks: :func:`~dynsym.numeric.balance.balance`."""
        from .balance import balance
        return balance(self)

    @property
    def conservative(self) -> bool:
        """True when ``T + V`` is conserved (:attr:`balance` of kind ``energy``)."""
        return self.balance.kind == "energy"

    @functools.cached_property
    def switching(self) -> tuple:
        """The names of the rates (speeds) that a function switching or kinking with its
        argument holds in the equations (``sign``, ``Abs``, ``Heaviside``, ``Min``,
        ``Max``, ``Piecewise``): Coulomb friction's ``sign(v)``, which chatters where
        the motion should stick.

        Examples
        --------
        >>> import dynsym
        >>> from dynsym.eom import derive_eom
        >>> m = dynsym.parse('''
        ... constants mu = 0.3
        ... coordinates x, y
        ... frame N
        ... point O
        ... point P = O + x*N.x + y*N.y
        ... particle P, mass 1
        ... force P: -mu*sign(x')*N.x
        ... ''')
        >>> OdeSystem.of(m, derive_eom(m)).switching
        ("x'",)
        """
        n = self.n_coordinates
        held = set().union(*(f.free_symbols for matrix in (self.mass_matrix, self.forcing)
                             for f in matrix.atoms(*SWITCHING)))
        return tuple(name for s, name in zip(self.state[n:], self.state_names[n:])
                     if s in held)


def _energy(system: OdeSystem) -> dict:
    """``energy`` (``T + V``) and ``kinetic_energy`` (``T``); ``jacobi_integral``
    (``h``) where that is not ``T + V``, and ``power`` (``dh/dt``) where a power balance is
    checked (see :mod:`~dynsym.numeric.balance`)."""
    balance, out = system.balance, dict(system.energies)
    if balance.quantity is not None and not balance.is_energy:
        out["jacobi_integral"] = balance.quantity
    if balance.power is not None:
        out["power"] = balance.power
    return out


def _components(system: OdeSystem, label: str, vector) -> dict:
    k = system.model.kinematics
    return {label + axis: system.freeze(c)
            for axis, c in zip("xyz", k.express(vector, system.model.newtonian.name))}


def _momentum(system: OdeSystem) -> dict:
    """The linear momentum ``p_x, p_y, p_z`` and the angular momentum ``H_x, H_y, H_z``
    about the origin, Newtonian components."""
    from ..kinetics.momentum import angular_momentum, momentum

    model = system.model
    return {**_components(system, "p_", momentum(model)),
            **_components(system, "H_", angular_momentum(model, model.origin.name))}


def _positions(system: OdeSystem) -> dict:
    """Each point's position ``P.x, P.y, P.z`` from the origin, Newtonian components."""
    k, origin = system.model.kinematics, system.model.origin.name
    out = {}
    for point in system.model.points:
        out.update(_components(system, point.name + ".", k.pos(point.name, origin)))
    return out


def _constraints(system: OdeSystem) -> dict:
    """Each constraint's error ``C1, C1', ...``."""
    return dict(zip(system.constraint_names, system.constraint_errors))


#: The groups of outputs a simulation can evaluate along the motion.
OUTPUTS = {"energy": _energy, "momentum": _momentum, "positions": _positions,
           "constraints": _constraints}
#: The groups evaluated unless others are asked for.
DEFAULT_OUTPUTS = ("energy", "positions", "constraints")


def _governed(model: Model, coordinates) -> dict:
    """The rates of coordinates governed by declared speeds, to their kinematic equations."""
    kinematics = model.kinematic_equations
    return {derivative(c, 1): sp.sympify(kinematics[derivative(c, 1)]) for c in coordinates
            if derivative(c, 1) in kinematics}


def _defaults(model: Model) -> dict:
    """Given values of constants as floats (values may use other given constants)."""
    values = {}
    for c in model.constants:
        if c.value is None:
            continue
        value = sp.sympify(c.value).xreplace({s: sp.Float(v) for s, v in
                                              ((model.constant(n).symbol, v)
                                               for n, v in values.items())})
        if value.is_number:
            values[c.name] = float(value)
    return values


def _constraint_terms(model: Model, frozen, baumgarte):
    """The constraint errors ``(C, C')`` of configuration constraints and ``C`` of motion
    constraints, and each constraint's Baumgarte term (added to its acceleration row)."""
    alpha, beta = baumgarte
    errors, terms = [], []
    for constraint in model.constraints:
        residual = sp.sympify(constraint.residual)
        if constraint.kind == "configuration":
            rate = sp.diff(residual, t)
            errors += [frozen(residual), frozen(rate)]
            terms.append(2 * alpha * frozen(rate) + beta ** 2 * frozen(residual))
        else:
            errors.append(frozen(residual))
            terms.append(alpha * frozen(residual))
    return errors, terms

