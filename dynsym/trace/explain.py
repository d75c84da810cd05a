"""Which results have a derivation, and how to build it: a registry by query function.

Examples
--------
>>> import dynsym
>>> results = dynsym.derive(dynsym.parse('''
... constants w
... frame N
... frame A = rotate(N, z, w*t)
... point O
... point P = O + 3*A.x
... find acc(P, N) in A
... '''), explain=True)
>>> [term.label for term in results[1].derivation.steps[-1].terms if not term.is_zero]
['centripetal acceleration']
"""

from __future__ import annotations

from typing import Callable

from ..dsl.nodes import Call, unparse
from ..expr.evaluate import Evaluator
from ..model.model import Find, Model, via_clause
from .eom import eom_steps
from .kinematics import acc_steps, angacc_steps, angvel_steps, vel_steps, via_steps
from .steps import Derivation

#: Query function -> the builder of its steps ``(kinematics, first, second, finish)``.
BUILDERS = {"angvel": angvel_steps, "angacc": angacc_steps, "vel": vel_steps,
            "acc": acc_steps}


def explain(model: Model, find: Find, finish: Callable, result: tuple) -> Derivation | None:
    """The derivation of ``find``'s result, or ``None`` when its query has no builder (a
    composite expression, a kinetics query, ...).

    Parameters
    ----------
    model : Model
    find : Find
    finish : callable
        Turns one raw component into its final form (the find's instant, simplified).
    result : tuple
        The find's own components, which the last step must reproduce.
    """
    expr = find.expr
    if not (isinstance(expr, Call) and expr.func in BUILDERS and len(expr.args) == 2):
        return None
    evaluator = Evaluator(model)
    first, second = (evaluator.evaluate(arg).data for arg in expr.args)
    k = model.kinematics
    basis = find.frame or model.newtonian.name

    def final(vector) -> tuple:
        return tuple(finish(c) for c in k.express(vector, basis))

    if find.via:
        origin = find.via_origin or model.origin_of(find.via)
        steps = via_steps("v" if expr.func == "vel" else "a", k, first, second, find.via,
                          origin, final)
    else:
        steps = BUILDERS[expr.func](k, first, second, final)
    return Derivation(unparse(expr) + via_clause(find.via, find.via_origin), basis,
                      tuple(steps), result)


def explain_eom(model: Model, eom, finish: Callable) -> Derivation | None:
    """The derivation of the equations of motion ``eom`` (scalar steps), or ``None`` when
    its method has no trace (see :func:`~dynsym.trace.eom.eom_steps`)."""
    steps = eom_steps(model, eom.method, eom.generalized_speeds, finish, eom.multipliers)
    if steps is None:
        return None
    rows = tuple(finish(e) for e in eom.rows())
    return Derivation(f"eom {eom.method}", None, tuple(steps), rows)
