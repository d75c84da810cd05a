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
    """``(A, b)`` of all constraints, frozen (``A`` is m x n)."""
    rows, offsets = [], []
    for constraint in model.constraints:
        residual = state.freeze(constraint.residual)
        if constraint.kind == "configuration":
            rate = state.dt(residual)
        else:
            rate = residual
        rows.append([sp.diff(rate, u) for u in state.u])
        offsets.append(rate.xreplace({u: 0 for u in state.u}))
    return sp.Matrix(rows), sp.Matrix(offsets)


def acceleration_rest(state: State, A: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    """The part of ``d/dt (A u + b)`` without accelerations: ``d/dt(A u + b) = A a + rest``."""
    velocity = A * sp.Matrix(state.u) + b
    return velocity.applyfunc(state.dt_rest)


def dependent_speeds(A: sp.Matrix) -> tuple[list[int], list[int]]:
    """Indices of independent and dependent speeds: the last columns that make a
    nonsingular block of ``A`` are the dependent ones."""
    m, n = A.shape
    for dependent in combinations(range(n - 1, -1, -1), m):
        block = A[:, sorted(dependent)]
        if sp.simplify(block.det()) != 0:
            dependent = sorted(dependent)
            return [i for i in range(n) if i not in dependent], dependent
    raise ModelError(Diagnostic("the constraints are not independent (no set of speeds can "
                                "be solved for)"))


def project(mass_matrix: sp.Matrix, forcing: sp.Matrix, A: sp.Matrix, rest: sp.Matrix):
    """The rows ``E_i + C^T E_d`` of ``E = M a - f`` (``C = -A_d^-1 A_i``), then the
    constraints at acceleration level ``A a = -rest``: a square system again."""
    independent, dependent = dependent_speeds(A)
    A_d, A_i = A[:, dependent], A[:, independent]
    C = -A_d.LUsolve(A_i)
    rows = lambda m, idx: m.extract(idx, list(range(m.cols)))
    projected_m = rows(mass_matrix, independent) + C.T * rows(mass_matrix, dependent)
    projected_f = rows(forcing, independent) + C.T * rows(forcing, dependent)
    return (sp.Matrix.vstack(projected_m, A), sp.Matrix.vstack(projected_f, -rest))
