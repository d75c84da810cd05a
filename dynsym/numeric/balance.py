"""Which quantity a simulation can check along its motion, decided from the model.

With ``L = T - V`` in the state (coordinates ``q``, speeds ``u``, time ``t``) and ``T``
split by its degree in the speeds, ``T = T2 + T1 + T0``, the generalized energy (the
Jacobi integral, seed section 6 on integrals of the motion)

    h = sum u dL/du - L = T2 - T0 + V

(the seed does not treat it; Goldstein, *Classical Mechanics*, 3rd ed., section 2.7) obeys
``dh/dt = -dL/dt|explicit + P``, with ``P`` the power of the non-conservative loads
on the motion relative to the prescribed one (each force on ``v - v|u=0``, each couple on
``w - w|u=0``) and of the constraint forces, as long as the kinematic equations ``q' =
W(q) u`` hold no time. The constraint forces do no work unless the constraints move (time
in them, motion constraints not homogeneous in the speeds: a support driven along a set
path, a hoop turned at a set rate written as a constraint); then their power ``u . R`` is
in ``P``, with ``R = M0 a - f0`` the residual of Kane's equations of the model without its
constraints at the simulated accelerations ``a`` (the generalized constraint forces,
``A^T lambda``; an output that reads the accelerations, evaluated from the right-hand
side). Hence, in this order:

- ``energy``: ``T + V`` is conserved (no explicit time, no non-conservative loads, ``T``
  quadratic in the speeds: then ``h = T + V``);
- ``jacobi``: ``h`` is conserved but ``T + V`` is not (a prescribed motion leaves terms of
  ``T`` of degree 1 or 0 in the speeds, the Lagrangian has no explicit time: a bead on a
  hoop turned at a set rate);
- ``power``: neither is conserved (or the constraints move); the balance ``h(t) - h(0) -
  integral of dh/dt`` is checked (``h`` is ``T + V`` when ``T`` is quadratic in the
  speeds);
- ``none``: kinematic equations with time do work that the state does not show: nothing
  is checked.

Examples
--------
>>> import dynsym
>>> from dynsym.eom import derive_eom
>>> from dynsym.numeric.system import OdeSystem
>>> hoop = dynsym.parse('''
... constants m = 1, g = 9.81, a = 1, w = 3
... coordinates theta
... frame N
... frame B = rotate(N, z, w*t)
... frame A = rotate(B, y, theta)
... point O
... point P = O - a*A.z
... particle P, mass m
... gravity -g*N.z
... ''')
>>> b = balance(OdeSystem.of(hoop, derive_eom(hoop)))
>>> b.kind, b.power, b.reason.split(":")[0]
('jacobi', None, 'h = sum u dL/du - L is conserved, not T + V')
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace

import numpy as np
import symengine as se
import sympy as sp

from ..eom import derive_eom
from ..kinetics.carriers import working_velocity
from ..kinetics.loads import frame_torques, labelled_forces
from ..model.symbols import t
from .motion import BALANCES

@dataclass(frozen=True)
class Balance:
    """The quantity checked along a motion, in the system's plain symbols.

    Attributes
    ----------
    kind : str
        ``energy``, ``jacobi``, ``power`` or ``none`` (see the module's text).
    quantity : sympy.Expr or None
        ``T + V`` or ``h``.
    power : sympy.Expr or None
        ``dh/dt`` along the motion, for ``power``.
    is_energy : bool
        True when ``quantity`` is ``T + V`` (``T`` quadratic in the speeds).
    """

    kind: str
    quantity: object = None
    power: object = None
    is_energy: bool = True

    @property
    def key(self) -> str:
        """The name in :data:`~dynsym.numeric.motion.BALANCES` (``power-h`` for a
        balance of ``h`` that is not ``T + V``)."""
        return "power-h" if self.kind == "power" and not self.is_energy else self.kind

    @property
    def reason(self) -> str:
        """Why this quantity, as the summary says it."""
        return BALANCES[self.key][1]


def _vanishes(exprs, symbols, references=(), tries: int = 3, admissible=None) -> bool:
    """True when every one of ``exprs`` is zero: structurally, or at ``tries`` seeded
    random points of ``symbols`` over signed ranges, within ``1e-9 (1 + sum |reference|)``
    there (a cheap test that also suits large models; ``references`` give the scale, e.g.
    the energies). ``admissible`` moves each point onto the constraints' admissible
    motions (:func:`_admissible`). A value that is not finite there does not vanish."""
    exprs = [e for e in map(sp.sympify, exprs) if e != 0]
    if not exprs:
        return True
    moduli = _moduli(symbols, [*exprs, *map(sp.sympify, references)])
    draw = random.Random(20261220)
    for _ in range(tries):
        point = [draw.uniform(-2.0, 2.0) for _ in symbols]
        values = moduli(admissible(point) if admissible else point)
        if not all(map(math.isfinite, values)) or \
                max(values[:len(exprs)]) > 1e-9 * (1 + sum(values[len(exprs):])):
            return False
    return True


def _admissible(system, symbols):
    """A function that moves a point (values of ``symbols``, the state's among them) onto
    the admissible motions: its speeds changed least to satisfy the velocity-level
    constraints ``A u + b = 0`` there (each motion constraint and each configuration
    constraint's rate); ``None`` without constraints."""
    rows = [system.freeze(sp.diff(c.residual, t) if c.kind == "configuration"
                          else c.residual) for c in system.model.constraints]
    if not rows:
        return None
    speeds = list(system.state[system.n_coordinates:])
    at = [symbols.index(u) for u in speeds]
    residual = sp.Matrix(rows)
    parts = _values(symbols, [*residual.jacobian(speeds),
                              *residual.xreplace(dict.fromkeys(speeds, 0))])

    def admissible(point):
        values = np.real(np.array(parts(point)))
        if not np.isfinite(values).all():       # (no motion to move to: decided as is)
            return point
        a, b = values[:-len(rows)].reshape(len(rows), len(at)), values[-len(rows):]
        u = np.array([point[i] for i in at])
        moved = list(point)
        for i, value in zip(at, u - np.linalg.lstsq(a, a @ u + b, rcond=None)[0]):
            moved[i] = float(value)
        return moved
    return admissible


def _moduli(symbols, exprs):
    """A function of a list of values of ``symbols`` giving ``|e|`` of each of ``exprs``
    there (:func:`_values`)."""
    function = _values(symbols, exprs)
    return lambda values: [abs(v) for v in function(values)]


def _values(symbols, exprs):
    """A function of a list of values of ``symbols`` giving each of ``exprs`` there, in
    complex arithmetic (a square root of a negative number is no error): symengine's,
    else, for functions it does not know (sign, atan2, Piecewise), the ``cmath`` module's
    through sympy's ``lambdify`` (ten times slower to make)."""
    try:
        function = se.Lambdify(symbols, [se.sympify(e) for e in exprs], real=False)
        return lambda values: [complex(v) for v in function(values)]
    except (RuntimeError, TypeError, NotImplementedError, AttributeError):
        pass
    # (cmath has no Abs: a force with |r| in it, e.g. sympy's LinearSpring, needs the builtin;
    # sympy 1.14's cmath printer recurses forever on a Float, e.g. a prescribed rate given
    # as 1.0: floats become the rationals they equal exactly)
    function = sp.lambdify(symbols, [_exact(e) for e in exprs], modules=[{"Abs": abs}, "cmath"])
    return lambda values: [complex(v) for v in function(*values)]


def _exact(expr: sp.Expr) -> sp.Expr:
    """``expr`` with each float replaced by the rational it equals.

    >>> _exact(sp.Float(0.5) * sp.Symbol("x"))
    x/2
    """
    return expr.xreplace({f: sp.Rational(f) for f in expr.atoms(sp.Float)})


def _relative_powers(system, vectors, velocity) -> list:
    """``F . (v - v|u=0)`` of each of ``vectors`` ``(place, F)``, ``velocity(place)`` the
    Newtonian velocity (or angular velocity) there."""
    k = system.model.kinematics
    still = {u: 0 for u in system.state[system.n_coordinates:]}
    powers = []
    for place, vector in vectors:
        # in the load's own basis: a scalar product is the same in every basis, and there
        # it holds no direction cosines of frames known only by their angular velocity
        basis = vector.parts[0][0] if vector.parts else system.model.newtonian.name
        load = [system.freeze(c) for c in k.express(vector, basis)]
        moving = [system.freeze(c) for c in k.express(velocity(place), basis)]
        powers.append(sum((f * (v - v.xreplace(still)) for f, v in zip(load, moving)),
                          sp.Integer(0)))
    return powers


def _homogeneous(exprs, speeds, symbols) -> bool:
    """True when every one of ``exprs`` is linear and homogeneous in ``speeds``."""
    scale = sp.Dummy("s")
    return _vanishes([e.xreplace({u: scale * u for u in speeds}) - scale * e for e in exprs],
                     symbols + [scale])


def _reaction_power(system) -> sp.Expr:
    """``u . R``: the power of the constraint forces on the motion relative to the
    prescribed one, ``R = M0 a - f0`` from Kane's equations of the model without its
    constraints, at the accelerations ``a`` (the system's symbols of the speeds' rates)."""
    free = derive_eom(replace(system.model, constraints=()), "kane")
    at = dict(zip(free.accelerations_symbols, system.accelerations))
    mass, forcing = sp.Matrix(free.mass_matrix), sp.Matrix(free.forcing)
    reactions = mass * sp.Matrix(free.accelerations_symbols) - forcing
    speeds = system.state[system.n_coordinates:]
    return sum((u * system.freeze(r.xreplace(at)) for u, r in zip(speeds, reactions)),
               sp.Integer(0))


def balance(system) -> Balance:
    """The :class:`Balance` of an :class:`~dynsym.numeric.system.OdeSystem`, from its
    Lagrangian's explicit time, its loads and its constraints (never from names)."""
    model, n = system.model, system.n_coordinates
    speeds = list(system.state[n:])
    symbols = list(system.state) + list(system.parameters) + [t]
    kinetic = system.energies["kinetic_energy"]
    potential = system.energies["energy"] - kinetic
    # T = T2 + T1 + T0 by degree in the speeds, read off T(u), T(-u) and T(0) (no expanding)
    mirrored = kinetic.xreplace({u: -u for u in speeds})
    t0 = kinetic.xreplace({u: 0 for u in speeds})
    t1, t2 = (kinetic - mirrored) / 2, (kinetic + mirrored) / 2 - t0
    rates = list(system.rates)
    residuals = [system.freeze(c.residual) for c in model.constraints]
    motion = [r for r, c in zip(residuals, model.constraints) if c.kind == "motion"]
    # the kinematic equations do no work: no time, homogeneous in u
    if any(e.has(t) for e in rates) or not _homogeneous(rates, speeds, symbols):
        return Balance("none")
    # nor do the constraints, unless they hold time or motion ones are not homogeneous
    moving = any(e.has(t) for e in residuals) or not _homogeneous(motion, speeds, symbols)
    quadratic = _vanishes([t1, t0], symbols, [kinetic])
    h = kinetic + potential if quadratic else t2 - t0 + potential
    lagrangian = kinetic - potential
    explicit = sp.diff(lagrangian, t) if lagrangian.has(t) else sp.Integer(0)
    k = model.kinematics
    newtonian = model.newtonian.name
    powers = (_relative_powers(system, [((kind, point), force) for kind, point, force in
                                        labelled_forces(model, conservative=False)],
                               lambda place: working_velocity(model, *place, newtonian))
              + _relative_powers(system, frame_torques(model, conservative=False),
                                 lambda frame: k.angvel(frame, newtonian)))
    # a load whose power vanishes on every admissible motion (a force at a rolling
    # contact) does no work along the motion: it is left out
    admissible = _admissible(system, symbols)
    power = sum((p for p in powers if not admissible or not _vanishes(
        [p], symbols, [kinetic, potential], admissible=admissible)), sp.Integer(0))
    if moving:
        power += _reaction_power(system)
    elif _vanishes([explicit, power], symbols, [kinetic, potential]):
        return Balance("energy" if quadratic else "jacobi", h, None, quadratic)
    return Balance("power", h, power - explicit, quadratic)
