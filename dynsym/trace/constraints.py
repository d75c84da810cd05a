"""The steps that bring a model's constraints into its equations, as
:func:`dynsym.eom.kane.assemble` does (see :mod:`dynsym.eom.constraints`).

1. each constraint ``g_j = 0`` and, for a configuration constraint, its rate: the
   velocity form ``A_j u + b_j = 0``;
2. Kane's and Newton-Euler's equations: the dependent speeds ``u_d = C u_i + D`` solved
   from the constraints, then for each independent speed ``E_i + sum_d C_di E_d = 0``, the
   reactions eliminated; Lagrange's equations: ``E_r - sum_j A_jr lambda_j = 0``, the
   multipliers' constraint reactions;
3. each constraint at acceleration level ``A_j u' + (A_j u + b_j)'|rest = 0``.

``E_r`` is the unconstrained equation of speed ``r`` as the row ``M u' - f`` (Kane's
``-(F_r + F_r*)``). ``A``, ``b``, ``C`` and the acceleration-level rest are the
derivation's own (:func:`~dynsym.eom.constraints.velocity_form`,
:func:`~dynsym.eom.constraints.elimination`); ``D`` is solved here, for the reader only.

Examples
--------
>>> import dynsym
>>> from dynsym.trace import explain_eom
>>> model = dynsym.parse('''
... constants m
... coordinates x, y
... frame N
... point O
... point P = O + x*N.x + y*N.y
... particle P, mass m
... constraint x' = y'
... ''')
>>> derivation = explain_eom(model, dynsym.eom.derive_eom(model, "kane"), lambda e: e)
>>> for step in derivation.steps[-3:]:
...     print(step.principle)
dependent speed y', solved from the constraints
constrained equation for x' (= 0)
constraint 1 at acceleration level (= 0)
>>> derivation.steps[-2].result
(m*Derivative(x(t), (t, 2)) + m*Derivative(y(t), (t, 2)),)
"""

from __future__ import annotations

import sympy as sp

from ..eom.constraints import acceleration_rest, elimination, velocity_form
from ..eom.state import State, with_fallback
from ..model.model import Model
from ..model.symbols import derivative
from ..output.printing import latex, text
from .steps import Step, Term

#: The principles of the steps that are the constrained rows of the equations.
CONSTRAINED = "constrained equation"
ACCELERATION_LEVEL = "at acceleration level"


def _dot(row, column) -> sp.Expr:
    return sum((a * b for a, b in zip(row, column)), sp.Integer(0))


def _constraint_steps(model: Model, A, b, speeds, finish) -> list[Step]:
    steps = []
    for j, constraint in enumerate(model.constraints, start=1):
        velocity = (finish(_dot(A.row(j - 1), speeds) + b[j - 1]),)
        if constraint.kind == "configuration":
            steps += [Step(f"configuration constraint {j} (= 0)", f"g_{{{j}}}", (),
                           (finish(constraint.residual),)),
                      Step(f"the time derivative of constraint {j}, in velocity form (= 0)",
                           rf"\dot g_{{{j}}}", (), velocity)]
        else:
            steps.append(Step(f"motion constraint {j} (= 0)", f"g_{{{j}}}", (), velocity))
    return steps


def _multiplier_steps(A, speeds, equations, multipliers, finish) -> list[Step]:
    """``E_r - sum_j A_jr lambda_j``: Lagrange's equations with the constraint reactions."""
    steps = []
    for r, (speed, terms) in enumerate(zip(speeds, equations)):
        reaction = Term("constraint reaction",
                        rf"-\sum_j \frac{{\partial \dot g_j}}{{\partial {latex(speed)}}}"
                        r"\lambda_j", (finish(-_dot(A.col(r), multipliers)),))
        terms = tuple(terms) + (reaction,)
        steps.append(Step(f"{CONSTRAINED} for {text(speed.expr)} (= 0)",
                          rf"\mathcal{{E}}_{{{latex(speed.expr)}}}^\lambda", terms,
                          (finish(sum((t.value[0] for t in terms), sp.Integer(0))),),
                          setting=f"Lagrange's equation of {text(speed.expr)} with the "
                                  "constraint reactions, the multipliers times the "
                                  f"coefficients of {text(speed)} in the constraints"))
    return steps


def _elimination_steps(state: State, raw_a, A, b, speeds, equations, finish) -> list[Step]:
    """``u_d = C u_i + D``, then ``E_i + sum_d C_di E_d`` for each independent speed
    (``raw_a`` is ``A`` in the state's algebra)."""
    independent, dependent, C = elimination(state, raw_a)
    C = sp.Matrix(state.back_matrix(C))
    D = -A[:, dependent].LUsolve(b)
    free = [speeds[i] for i in independent]
    steps = [Step(f"dependent speed {text(speeds[d])}, solved from the constraints",
                  latex(speeds[d]), (), (finish(_dot(C.row(k), free) + D[k]),))
             for k, d in enumerate(dependent)]
    for column, i in enumerate(independent):
        eliminated = tuple(Term("eliminated", rf"C_{{{d + 1},{i + 1}}}\,\mathcal{{E}}_{{{d + 1}}}",
                                (finish(C[k, column] * sum((t.value[0] for t in equations[d]),
                                                           sp.Integer(0))),),
                                where=text(speeds[d]))
                           for k, d in enumerate(dependent))
        terms = tuple(equations[i]) + tuple(t for t in eliminated if not t.is_zero)
        steps.append(Step(f"{CONSTRAINED} for {text(speeds[i])} (= 0)",
                          rf"\mathcal{{E}}_{{{i + 1}}}^C", terms,
                          (finish(sum((t.value[0] for t in terms), sp.Integer(0))),),
                          setting=f"the equation of {text(speeds[i])} plus each dependent "
                                  "speed's equation times the coefficient of "
                                  f"{text(speeds[i])} in that speed (the constraint "
                                  "reactions, which do no work, cancel)"))
    return steps


def _steps(model: Model, state: State, method: str, speeds, equations, multipliers,
           finish) -> list[Step]:
    A, b = velocity_form(model, state)
    rest = sp.Matrix(state.back_matrix(acceleration_rest(state, A, b)))
    raw_a = A
    A, b = sp.Matrix(state.back_matrix(A)), sp.Matrix(state.back_matrix(b))
    steps = _constraint_steps(model, A, b, speeds, finish)
    if method == "lagrange":
        steps += _multiplier_steps(A, speeds, equations, multipliers, finish)
    else:
        steps += _elimination_steps(state, raw_a, A, b, speeds, equations, finish)
    rates = [derivative(u, 1) for u in speeds]
    return steps + [Step(f"constraint {j} {ACCELERATION_LEVEL} (= 0)",
                         (r"\ddot g" if constraint.kind == "configuration" else r"\dot g")
                         + f"_{{{j}}}", (), (finish(_dot(A.row(j - 1), rates) + rest[j - 1]),),
                         setting="the time derivative of its velocity form")
                    for j, constraint in enumerate(model.constraints, start=1)]


def constraint_steps(model: Model, method: str, speeds: tuple, equations: list,
                     multipliers: tuple, finish) -> list[Step]:
    """The constraint steps after ``method``'s unconstrained ``equations`` (for each
    speed, the terms of its row ``M u' - f``)."""
    return with_fallback(lambda fast: _steps(model, State.of(model, fast), method, speeds,
                                             equations, multipliers, finish))
