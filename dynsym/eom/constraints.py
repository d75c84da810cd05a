"""Constraints in the equations of motion.

Every constraint is brought to velocity form ``A(q, t) u + b(q, t) = 0``: a configuration
constraint ``g(q, t) = 0`` by differentiation (``A = dg/dq``, ``b = dg/dt``), a motion
(nonholonomic) constraint as it is. Its time derivative ``A a + (A u + b)' = 0`` is the
acceleration-level row that closes the system, so that ``M q'' = f`` stays square.

Kane's and Newton-Euler's equations are projected onto the admissible motions: with
dependent speeds ``u_d = C u_i + D`` the constrained equations are ``E_i + C^T E_d = 0``
(Kane's nonholonomic partial velocities). Lagrange's equations keep multipliers:
``E - A^T lambda = 0``.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
import sympy as sp
import symengine as se

from ..errors import Diagnostic, ModelError
from ..expr.collection import collected
from ..model.model import Model
from ..model.symbols import freeze, t
from .state import State


def velocity_form(model: Model, state: State):
    """``(A, b)`` of all constraints, in the state's algebra (``A`` is m x n)."""
    rows, offsets = [], []
    zero_rates = {u: 0 for u in state.us}
    varying = frozenset(state.qs + state.us)
    for constraint in model.constraints:
        residual = state.convert(constraint.residual)
        rate = state.dt(residual) if constraint.kind == "configuration" else residual
        rows.append([_coefficient(rate.diff(u), varying) if state.fast else rate.diff(u)
                     for u in state.us])
        offsets.append(rate.xreplace(zero_rates))
    return state.algebra.Matrix(rows), state.algebra.Matrix(offsets)


#: Coefficients of at most this many terms (expanded) are put in textbook form.
TEXTBOOK_TERMS = 12


def _coefficient(entry, varying):
    """A rate's coefficient in a constraint (symengine), in textbook form when it is small:
    the dependent speeds are solved with these, so an unreduced ``sin(q)**2 + cos(q)**2``
    (a wheel's contact velocity written through its turning frame) would stay in the
    denominator of every projected entry. Large ones (a bicycle's) are left as they are:
    collecting them costs more than it gives."""
    if len(se.Add.make_args(se.expand(entry))) > TEXTBOOK_TERMS:
        return entry
    return collected(entry, varying)


def acceleration_rest(state: State, A, b):
    """The part of ``d/dt (A u + b)`` without accelerations: ``d/dt(A u + b) = A a + rest``."""
    velocity = A * state.algebra.Matrix(list(state.us)) + b
    return velocity.applyfunc(state.dt_rest)


#: Random states at which the candidate blocks of ``A`` are compared.
SAMPLES = 3
#: Relative size below which a determinant counts as zero, or two as equal.
TOLERANCE = 1e-9
#: The most sets of dependent speeds compared before the first nonsingular one is taken.
MAX_CANDIDATES = 20000


def _samples(state: State, A, seed: int = 0) -> np.ndarray:
    """``A`` at random states (``SAMPLES`` x m x n): coordinates, rates, time and prescribed
    functions drawn anew for each over signed ranges, the constants without a value once."""
    frozen, back = freeze(sp.ImmutableMatrix(state.back_matrix(A)))
    rng = np.random.default_rng(seed)
    symbols = sorted(frozen.free_symbols | {t}, key=str)
    fixed = {s: rng.uniform(0.5, 1.5) for s in symbols if s not in back and s != t}
    fast = se.Matrix(frozen.tolist())
    samples = []
    for _ in range(SAMPLES):
        values = dict(fixed)
        values.update({s: rng.uniform(-1.5, 1.5) for s in symbols if s in back})
        values[t] = rng.uniform(0.5, 1.5)
        numbers = fast.subs({se.sympify(k): v for k, v in values.items()})
        samples.append(np.array(numbers.tolist(), dtype=complex))
    return np.array(samples).reshape(SAMPLES, *A.shape)


def dependent_speeds(state: State, A) -> tuple[list[int], list[int]]:
    """Indices of independent and dependent speeds.

    The dependent speeds are those whose block ``A_d`` of ``A`` has a constant determinant
    (the same at random states), so that ``A_d^-1`` brings no trigonometric denominators
    into the equations (``x', y'`` of a rolling disc rather than its spin and yaw rates);
    among those, and failing those among the nonsingular blocks, the last speeds possible.
    """
    m, n = A.shape
    samples = _samples(state, A)
    scale = max(np.abs(samples).max(initial=0.0), 1.0) ** m
    first = None
    for count, dependent in enumerate(combinations(range(n - 1, -1, -1), m)):
        if first is not None and count >= MAX_CANDIDATES:
            break
        determinants = np.linalg.det(samples[:, :, sorted(dependent)])
        if np.abs(determinants).min() <= TOLERANCE * scale:
            continue
        first = first or sorted(dependent)
        if np.abs(determinants - determinants[0]).max() <= TOLERANCE * abs(determinants[0]):
            first = sorted(dependent)
            break
    if first is None:
        raise ModelError(Diagnostic("the constraints are not independent (no set of speeds "
                                    "can be solved for)"))
    return [i for i in range(n) if i not in first], first


def _rows(algebra, matrix, indices):
    listed = matrix.tolist()
    return algebra.Matrix([listed[i] for i in indices])


def _columns(algebra, matrix, indices):
    return algebra.Matrix([[row[j] for j in indices] for row in matrix.tolist()])


def elimination(state: State, A):
    """``(independent, dependent, C)``: the speeds' indices and ``C = -A_d^-1 A_i``, so that
    the constraints ``A u + b = 0`` give ``u_d = C u_i + ...``."""
    algebra = state.algebra
    independent, dependent = dependent_speeds(state, A)
    A_d, A_i = _columns(algebra, A, dependent), _columns(algebra, A, independent)
    inverse = _adjugate_inverse(state, A_d)
    return independent, dependent, -(A_d.LUsolve(A_i) if inverse is None else inverse * A_i)


#: Blocks of at most this many dependent speeds are inverted by their adjugate.
ADJUGATE_SIZE = 4


def _adjugate_inverse(state: State, A_d):
    """``adj(A_d) / det(A_d)`` for a block of at most ``ADJUGATE_SIZE`` speeds, the
    determinant written as its constant where it is one (the same at every state and time:
    its value at the zero state and ``t = 0``, checked at random states); else ``None``.
    Elimination divides by its pivots: the contact velocity of a ball on a turning table,
    written in the table's axes, has the block ``[[cos, sin], [-sin, cos]]`` of the table's
    angle, whose pivots put ``1/cos`` into every entry, and a crank-slider's rod angle
    ``phi`` the block ``[[-L sin(phi), -1], [-L cos(phi), 0]]``, whose pivot puts
    ``1/sin(phi)`` into its equations, so that a simulation cannot start from ``phi = 0``
    (removable singularities a simplification of coordinates does not remove); the
    adjugate has none, and the determinant is the block's one true singularity."""
    if not 0 < A_d.rows <= ADJUGATE_SIZE:
        return None
    algebra = state.algebra
    determinant = A_d.det()
    at_zero = {s: 0 for s in (*state.qs, *state.us, algebra.sympify(t))}
    constant = determinant.subs(at_zero)
    if not _constant(state, determinant, constant):
        constant = _shortened(state, determinant)
    adjugate = algebra.Matrix([[(-1) ** (i + j) * _minor(algebra, A_d, j, i).det()
                                if A_d.rows > 1 else 1 for j in range(A_d.rows)]
                               for i in range(A_d.rows)])
    return adjugate.applyfunc(lambda entry: entry / constant)


#: A varying determinant of at most this many operations is trig-simplified.
SIMPLIFIED_DETERMINANT_OPS = 200


def _shortened(state: State, determinant):
    """``determinant``, trig-simplified where it is small (a ball rolling in a bowl,
    in Euler angles: ``sin(a)^2 + cos(a)^2`` and ``sin(psi)^2 + cos(psi)^2`` in it, which
    every entry of the equations it divides would repeat)."""
    model = state.back(determinant)
    if sp.count_ops(model) > SIMPLIFIED_DETERMINANT_OPS:
        return determinant
    return state.convert(sp.trigsimp(model))


def _minor(algebra, matrix, row: int, column: int):
    """``matrix`` without ``row`` and ``column``."""
    rows = [r for i, r in enumerate(matrix.tolist()) if i != row]
    return algebra.Matrix([[e for j, e in enumerate(r) if j != column] for r in rows])


def _constant(state: State, determinant, constant) -> bool:
    """True when ``determinant`` equals ``constant`` at the random states :func:`_samples`
    draws (those the choice of dependent speeds compared its determinants at)."""
    try:
        values = _samples(state, state.algebra.Matrix([[determinant, determinant - constant]]))
    except (TypeError, ValueError, RuntimeError, ZeroDivisionError):    # not finite at zero
        return False
    scale, difference = np.abs(values[:, 0, 0]), np.abs(values[:, 0, 1])
    return bool(np.isfinite(values).all() and (difference <= TOLERANCE * scale).all())


def project(state: State, mass_matrix, forcing, A, rest):
    """The rows ``E_i + C^T E_d`` of ``E = M a - f`` (``C = -A_d^-1 A_i``), then the
    constraints at acceleration level ``A a = -rest``: a square system again; and the
    indices of the independent speeds, whose equations the first rows are."""
    algebra = state.algebra
    independent, dependent, C = elimination(state, A)
    projected_m = _rows(algebra, mass_matrix, independent) \
        + C.T * _rows(algebra, mass_matrix, dependent)
    projected_f = _rows(algebra, forcing, independent) + C.T * _rows(algebra, forcing, dependent)
    return algebra.vstack(projected_m, A), algebra.vstack(projected_f, -rest), independent
