"""Are a model's constraints independent? A cheap numeric test, before any algebra.

Every constraint restricts the rates linearly: a configuration constraint ``g(q, t) = 0``
through ``dg/dt = (dg/dq) q' + dg/dt|explicit``, a motion constraint ``A(q, t) q' + b = 0``
as it is (rates governed by generalized speeds are written in the speeds). The
coefficients of the rates, evaluated at one random state (coordinates, constants without a
value, prescribed functions and time drawn at random over signed ranges), form a matrix
whose rows are independent for almost every state exactly when the constraints are
independent. A row that is a combination of the rows before it names a constraint that
adds nothing (or contradicts the others): the equations of motion could not be solved for
the dependent speeds.

Examples
--------
>>> import dynsym
>>> from dynsym.model.kinetics import Constraint
>>> m = dynsym.parse("coordinates x, y\\nframe N\\nconstraint x' + y' = 0")
>>> twice = 2 * m.constraints[0].residual        # added from Python, past the DSL's check
>>> redundant_constraints(m.add(Constraint(twice, "motion")))
(1,)
"""

from __future__ import annotations

import numpy as np
import sympy as sp
import symengine as se

from ..model.model import Model
from ..model.symbols import derivative, freeze, t

#: Relative size below which a row's remainder counts as zero.
TOLERANCE = 1e-9


def random_state(model: Model, symbols, rng: np.random.Generator) -> dict:
    """A number for each of ``symbols`` (a frozen expression's): the model's constants
    without a value 0.5 to 1.5 in size (signed unless declared nonnegative), the given
    ones their values, time 0.5 to 1.5, the rest (coordinates, rates) -1.5 to 1.5."""
    values = {c.symbol: rng.uniform(0.5, 1.5) * (1 if c.symbol.is_nonnegative
                                                 else rng.choice((-1, 1)))
              for c in model.constants if c.value is None}
    values.update(model.given_values)
    values[t] = rng.uniform(0.5, 1.5)
    return {s: values[s] if s in values else rng.uniform(-1.5, 1.5)
            for s in sorted(symbols, key=str)}


def rate_coefficients(model: Model, rng: np.random.Generator,
                      constraints=None) -> np.ndarray:
    """The coefficients of the independent rates in ``constraints`` (by default the
    model's; one row per constraint, one column per coordinate rate or speed), at a random
    state drawn from ``rng``."""
    k = model.kinematics
    governed = model.kinematic_equations
    rates = [derivative(q, 1) for q in model.generalized_coordinates
             if derivative(q, 1) not in governed] + [s.function for s in model.speeds]
    dummies = [sp.Dummy(f"u{i}") for i in range(len(rates))]
    forms = [k.diff_t(c.residual) if c.kind == "configuration"
             else c.residual.xreplace(governed)
             for c in (model.constraints if constraints is None else constraints)]
    frozen, _ = freeze(sp.Tuple(*forms).xreplace(dict(zip(rates, dummies))))
    numbers = random_state(model, frozen.free_symbols - set(dummies), rng)
    rows = [_coefficients(form, numbers, dummies) for form in frozen]
    return np.array(rows, dtype=complex).reshape(len(rows), len(rates))


def rank(model: Model, constraints, seed: int = 0) -> int:
    """How many of ``constraints`` (:class:`~dynsym.model.kinetics.Constraint` values on
    ``model``'s coordinates) are independent, at a random state.

    Examples
    --------
    >>> import dynsym, sympy as sp
    >>> from dynsym.model.kinetics import Constraint
    >>> m = dynsym.parse("coordinates x, y\\nframe N")
    >>> x, y = (c.function for c in m.coordinates)
    >>> one = x.diff() + y.diff()
    >>> rank(m, [Constraint(one, "motion"), Constraint(sp.sin(x)*one, "motion")])
    1
    """
    matrix = rate_coefficients(model, np.random.default_rng(seed), constraints)
    scale = max(np.abs(matrix).max(initial=0.0), 1.0)
    return int(np.linalg.matrix_rank(matrix, tol=TOLERANCE * scale * matrix.shape[1]))


def vanishes(model: Model, expr, samples: int = 3, seed: int = 0) -> bool:
    """True when ``expr`` (coordinates, rates, constants, time) is zero at ``samples``
    random states over signed ranges: zero for every state, but for a coincidence of
    probability zero. Cheap on large expressions (no expansion, symengine's evaluation).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("constants r\\ncoordinates q\\nframe N")
    >>> q, r = m.coordinates[0].function, m.constants[0].symbol
    >>> import sympy as sp
    >>> vanishes(m, r*q.diff()*(sp.sin(q)**2 + sp.cos(q)**2) - r*q.diff())
    True
    >>> vanishes(m, r*q.diff())
    False
    """
    frozen, _ = freeze(sp.sympify(expr))
    if frozen == 0:
        return True
    rng = np.random.default_rng(seed)
    return all(abs(_value(frozen, random_state(model, frozen.free_symbols, rng))) < TOLERANCE
               for _ in range(samples))


def _value(expr, numbers) -> complex:
    """``expr`` at ``numbers``: in symengine, or in sympy for the functions symengine does
    not know."""
    try:
        return complex(se.sympify(expr).subs(numbers))
    except (se.SympifyError, RuntimeError, TypeError):
        return complex(expr.xreplace({s: sp.Float(v) for s, v in numbers.items()}).evalf())


def _coefficients(linear, numbers, unknowns) -> list[complex]:
    """The coefficients of ``unknowns`` in ``linear`` with ``numbers`` put in: in
    symengine, or in sympy for the functions symengine does not know."""
    try:
        fast = se.sympify(linear).subs(numbers)
        return [complex(fast.diff(se.sympify(u))) for u in unknowns]
    except (se.SympifyError, RuntimeError, TypeError):
        slow = linear.xreplace({s: sp.Float(v) for s, v in numbers.items()})
        return [complex(slow.diff(u).evalf()) for u in unknowns]


def redundant_constraints(model: Model, seed: int = 0) -> tuple[int, ...]:
    """Indices (in ``model.constraints``) of the constraints whose rate coefficients are,
    at a random state, a combination of those of the constraints before them.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("coordinates x, y\\nframe N\\nconstraint x - y = 0")
    >>> redundant_constraints(m)
    ()
    """
    if not model.constraints:
        return ()
    matrix = rate_coefficients(model, np.random.default_rng(seed))
    scale = max(np.abs(matrix).max(initial=0.0), 1.0)
    redundant, kept = [], np.zeros((0, matrix.shape[1]), dtype=complex)
    for index, row in enumerate(matrix):
        candidate = np.vstack([kept, row])
        if np.linalg.matrix_rank(candidate, tol=TOLERANCE * scale * len(row)) > len(kept):
            kept = candidate
        else:
            redundant.append(index)
    return tuple(redundant)
