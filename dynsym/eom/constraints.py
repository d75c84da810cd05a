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

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from .state import State


def velocity_form(model: Model, state: State):
    """``(A, b)`` of all constraints, in the state's algebra (``A`` is m x n)."""
    rows, offsets = [], []
    zero_rates = {u: 0 for u in state.us}
    for constraint in model.constraints:
        residual = state.convert(constraint.residual)
        rate = state.dt(residual) if constraint.kind == "configuration" else residual
        rows.append([rate.diff(u) for u in state.us])
        offsets.append(rate.xreplace(zero_rates))
    return state.algebra.Matrix(rows), state.algebra.Matrix(offsets)


def acceleration_rest(state: State, A, b):
    """The part of ``d/dt (A u + b)`` without accelerations: ``d/dt(A u + b) = A a + rest``."""
    velocity = A * state.algebra.Matrix(list(state.us)) + b
    return velocity.applyfunc(state.dt_rest)


def dependent_speeds(state: State, A) -> tuple[list[int], list[int]]:
    """Indices of independent and dependent speeds: the last columns that make a
    nonsingular block of ``A`` are the dependent ones."""
    m, n = A.shape
    full = sp.Matrix(state.back_matrix(A))
    for dependent in combinations(range(n - 1, -1, -1), m):
        block = full[:, sorted(dependent)]
        if sp.simplify(block.det()) != 0:
            dependent = sorted(dependent)
            return [i for i in range(n) if i not in dependent], dependent
    raise ModelError(Diagnostic("the constraints are not independent (no set of speeds can "
                                "be solved for)"))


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
    return independent, dependent, -A_d.LUsolve(A_i)


def project(state: State, mass_matrix, forcing, A, rest):
    """``(M, f, independent)``: the rows ``E_i + C^T E_d`` of ``E = M a - f`` (``C =
    -A_d^-1 A_i``; row ``k`` is the equation of the independent speed
    ``independent[k]``), then the constraints at acceleration level ``A a = -rest``: a
    square system again."""
    algebra = state.algebra
    independent, dependent, C = elimination(state, A)
    projected_m = _rows(algebra, mass_matrix, independent) \
        + C.T * _rows(algebra, mass_matrix, dependent)
    projected_f = _rows(algebra, forcing, independent) + C.T * _rows(algebra, forcing, dependent)
    return (algebra.vstack(projected_m, A), algebra.vstack(projected_f, -rest), independent)
