"""Random signed states that satisfy a model's constraints, and the accelerations of dynsym's
and of sympy's equations there, by name (``q``, ``q'``; a speed ``u_q`` is ``q'``)."""

from __future__ import annotations

import numpy as np
import sympy as sp
from scipy.optimize import fsolve
from sympy.core.function import AppliedUndef

from dynsym.eom import derive_eom
from dynsym.model.symbols import derivative, t


def _name(atom) -> str:
    if isinstance(atom, sp.Derivative):
        return atom.expr.func.__name__ + "'" * sum(n for _, n in atom.variable_count)
    if isinstance(atom, AppliedUndef):
        name = atom.func.__name__
        return name[2:] + "'" if name.startswith("u_") else name
    return atom.name


def numeric(matrix, values: dict) -> np.ndarray:
    """``matrix`` at the state ``values`` (name -> number): derivatives before functions."""
    matrix = sp.Matrix(matrix)
    atoms = set().union(*(e.atoms(sp.Derivative, AppliedUndef, sp.Symbol) for e in matrix))
    table = {a: sp.Float(values[_name(a)], 30) for a in atoms}
    return np.array(matrix.xreplace(table).evalf(30).tolist(), dtype=float)


def state(model, seed: int) -> dict:
    """Constants in (0.5, 1.5) (or their values); coordinates and rates in (-1.5, 1.5);
    the dependent ones (the last the constraints fix) solved from the constraints (drawn
    again where the configuration constraints have no solution)."""
    rng = np.random.default_rng(seed)
    while (values := _completed(model, _drawn(model, rng))) is None:
        pass
    return values


def _drawn(model, rng) -> dict:
    values = {c.name: float(c.value) if c.value is not None else rng.uniform(0.5, 1.5)
              for c in model.constants}
    values["t"] = rng.uniform(0.5, 1.5)
    for c in model.coordinates:
        values.update({c.name: rng.uniform(-1.5, 1.5), c.name + "'": rng.uniform(-1.5, 1.5)})
    values.update({s.name: rng.uniform(-1.5, 1.5) for s in model.speeds})
    for f in model.functions:
        values.update({f.name + "'" * k: rng.uniform(-1.5, 1.5) for k in range(3)})
    return values


def _completed(model, values: dict) -> dict | None:
    names = [c.name for c in model.coordinates]
    holonomic = [c.residual for c in model.constraints if c.kind == "configuration"]
    if holonomic:
        dependent = names[len(names) - len(holonomic):]

        def residuals(x):
            return numeric(sp.Matrix(holonomic), {**values, **dict(zip(dependent, x))}).ravel()
        solved, *_ = fsolve(residuals, [values[n] for n in dependent], xtol=1e-13,
                            full_output=True)
        if np.abs(residuals(solved)).max() > 1e-10:
            return None
        values.update(zip(dependent, solved))
    velocity = [c.residual for c in model.constraints if c.kind == "motion"]
    velocity += [sp.diff(g, t) for g in holonomic]
    if velocity:
        rates = [derivative(c.function, 1) for c in model.coordinates]
        rows = sp.Matrix(velocity)
        A = numeric(rows.jacobian(rates), values)
        b = numeric(rows.subs({r: 0 for r in rates}), values).ravel()
        dependent = _dependent_columns(A)
        free = [i for i in range(len(rates)) if i not in dependent]
        known = A[:, free] @ np.array([values[names[i] + "'"] for i in free])
        solved = np.linalg.solve(A[:, dependent], -(known + b))
        values.update({names[i] + "'": v for i, v in zip(dependent, solved)})
    return values


def _dependent_columns(A) -> list:
    """The last columns of ``A`` that make a nonsingular block."""
    chosen = []
    for j in reversed(range(A.shape[1])):
        trial = chosen + [j]
        if np.linalg.matrix_rank(A[:, trial], tol=1e-9) == len(trial):
            chosen = trial
        if len(chosen) == A.shape[0]:
            return sorted(chosen)
    raise AssertionError("constraints without a nonsingular block")


def dynsym_accelerations(model, values: dict) -> dict:
    """``q''`` (or a declared speed's rate) by name from dynsym's Kane equations."""
    eom = derive_eom(model, "kane")
    x = np.linalg.solve(numeric(eom.mass_matrix, values), numeric(eom.forcing, values))
    return {_name(u): x[i, 0] for i, u in enumerate(eom.generalized_speeds)}


def sympy_accelerations(system, values: dict) -> dict:
    """The speeds' rates by name from sympy's ``System`` (Kane's method): ``u_q'`` is
    ``q''``."""
    system.form_eoms()
    x = np.linalg.solve(numeric(system.mass_matrix, values), numeric(system.forcing, values))
    return {_name(u): x[i, 0] for i, u in enumerate(system.u)}


def assert_same(first: dict, second: dict, rel: float = 1e-7) -> None:
    assert set(first) == set(second)
    for name in first:
        assert abs(first[name] - second[name]) <= rel * (1 + abs(first[name])), \
            (name, first[name], second[name])
