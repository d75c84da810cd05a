"""Impacts with a coefficient of restitution: the state just after (seed 4.38-4.49, 4.86).

During an impact the positions do not change and every finite force does no impulse;
only the contact impulse ``Lambda`` between the two points ``P`` and ``Q`` acts. In the
model's coordinates the impulse-momentum principle is ``M(q) (u+ - u-) = J^T Lambda``,
with ``M`` the mass matrix (``d^2 T/du du``) and ``J`` the rows ``d(n . (v_P - v_Q))/du``
of the contact directions ``n`` (at a point the file ties to a body, such as a point
located from a ball's centre, the velocity of the body's material point there, as for
any applied force: :mod:`dynsym.kinetics.carriers`). The restitution coefficient fixes
the separation: ``J u+ = -e J u-`` (4.42-4.46). With a direction given (``along n``, a frictionless
contact) only that component is affected and the tangential velocities are unchanged;
without one the points end up with a common velocity in every direction (with ``e = 0``:
the projectile that embeds in a pendulum; a statement without ``restitution`` is such a
plastic impact, a block catching on a curb). Linear and angular momentum of the system are
conserved through the impact whenever no support takes part, because the contact
impulses are equal and opposite.

Examples
--------
>>> import dynsym, sympy as sp
>>> m = dynsym.parse('''
... constants m1 > 0, m2 > 0, v, e
... coordinates x1, x2
... frame N
... point O
... point P1 = O + x1*N.x
... point P2 = O + x2*N.x
... particle P1, mass m1
... particle P2, mass m2
... instant before: x1 = 0, x2 = 0, x1' = v, x2' = 0
... impact after at before: P1, P2, restitution e, along N.x
... find u2 = x2' at after
... ''')
>>> sp.factor(dynsym.derive(m)["u2"].value)
m1*v*(e + 1)/(m1 + m2)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import Diagnostic, ModelError, Span
from ..kinetics.carriers import geometric_carrier, working_velocity
from ..kinetics.momentum import kinetic_energy
from ..model.model import Instant, Model
from ..model.symbols import derivative, t, time_functions
from ..model.vector import AXES, Vector
from ..expr.instant import at_instant
from ..expr.simplify import tidy
from ..expr.values import Answer
from ..output.signs import textbook_signs
from .answer import step, term


@dataclass(frozen=True)
class Impact:
    """``impact name at before: first, second[, restitution e][, along normal]``."""

    name: str
    before: str
    first: str
    second: str
    restitution: sp.Expr
    normal: Vector | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


def _fail(message: str, span=None, hint: str | None = None):
    raise ModelError(Diagnostic(message, span, hint=hint))


def _one_body(model: Model, impact: Impact) -> str | None:
    """The rigid body both points of the impact are fixed in, if one is: its frame sees
    their separation constant (no coordinate, no time in its components), or each is the
    body's own or tied to it (:func:`~dynsym.kinetics.carriers.geometric_carrier`: the
    impulse there acts on the body's material point)."""
    carriers = {_carrier(model, p) for p in (impact.first, impact.second)}
    if len(carriers) == 1 and None not in carriers:
        return carriers.pop().name
    k = model.kinematics
    between = k.pos(impact.first, impact.second)
    for body in model.masses:
        frame = getattr(body, "frame", None)
        if frame is None:
            continue
        components = [tidy(c) for c in k.express(between, frame)]
        if not any(time_functions(c) or t in c.free_symbols for c in components):
            return body.name
    return None


def _carrier(model: Model, point: str):
    """The body whose centre ``point`` is, or the one the file ties it to, else ``None``."""
    centre = next((b for b in model.masses if getattr(b, "center", None) == point
                   and getattr(b, "frame", None) is not None), None)
    return centre or geometric_carrier(model, point)


def _directions(model: Model, impact: Impact) -> list[Vector]:
    if impact.normal is not None:
        return [impact.normal]
    return [Vector.unit(model.newtonian.name, a) for a in AXES]


def after_impact(model: Model, impact: Impact, before: dict) -> Answer:
    """The rates just after the impact, ``{q': value}``, from the state ``before``.

    Raises
    ------
    ModelError
        A rate is missing before the impact, or the impulses are not fixed (the contact
        points do not move with the coordinates, or the model has no mass).
    """
    k = model.kinematics
    body = _one_body(model, impact)
    if body is not None:
        _fail(f"{impact.first} and {impact.second} are points of one rigid body, {body}: "
              "they cannot strike each other", impact.span,
              hint="an impact is between points of two bodies, or a body's point and a "
                   "fixed one")
    rates = [derivative(q, 1) for q in model.generalized_coordinates]
    missing = [f"{q.func}'" for q, r in zip(model.generalized_coordinates, rates)
               if r not in before]
    if missing:
        _fail("the state before the impact lacks " + ", ".join(missing), impact.span,
              hint="give every coordinate and rate before the impact")
    given = model.given_values

    def here(expr):
        return at_instant(expr, before, given)

    T = kinetic_energy(model)
    mass = sp.Matrix(len(rates), len(rates), lambda i, j: here(sp.diff(T, rates[i], rates[j])))
    newtonian = model.newtonian.name
    # the contact impulse is an applied force at each point: at a point the file ties to
    # a body (a ball's struck point located from its centre) it works through the body's
    # material point there, which the ball's spin moves too
    relative = (working_velocity(model, "applied force", impact.first, newtonian)
                - working_velocity(model, "applied force", impact.second, newtonian))
    rows = []
    for n in _directions(model, impact):
        row = [here(sp.diff(k.dot(relative, n), r)) for r in rates]
        if any(sp.simplify(c) != 0 for c in row):
            rows.append(row)
    if not rows:
        _fail(f"{impact.first} and {impact.second} do not approach each other with the "
              "coordinates", impact.span, hint="check the points of the impact")
    J = sp.Matrix(rows)
    u_minus = sp.Matrix([here(r) for r in rates])
    u_plus = sp.Matrix([sp.Dummy(f"{r.expr.func}_plus") for r in rates])
    impulse = sp.Matrix([sp.Dummy(f"Lambda{i}") for i in range(len(rows))])
    e = sp.sympify(impact.restitution)
    if e.is_number and not 0 <= e <= 1:
        _fail(f"the coefficient of restitution {e} is outside [0, 1]", impact.span,
              hint="0: the bodies stay together along the line of impact; 1: elastic")
    equations = list(mass * (u_plus - u_minus) - J.T * impulse) \
        + list(J * u_plus + e * J * u_minus)
    solved = sp.solve(equations, list(u_plus) + list(impulse), dict=True)
    if len(solved) != 1 or any(u not in solved[0] for u in u_plus):
        _fail("the impulse-momentum equations of the impact have no unique solution",
              impact.span, hint="a point of the impact may carry no mass")
    # signed as a find's value is: a rate listed here reads as the find of it
    after = {r: textbook_signs(tidy(solved[0][u]), differences=False)
             for r, u in zip(rates, u_plus)}
    impulses = sp.ImmutableMatrix([tidy(solved[0][L]) for L in impulse])
    u_after = sp.ImmutableMatrix([after[r] for r in rates])
    steps = (step("impulse-momentum: M (u+ - u-) = J^T Lambda", r"M\,(u^+ - u^-)",
                  sp.ImmutableMatrix(J.T * impulses).applyfunc(tidy),
                  (term("mass matrix", "M", sp.ImmutableMatrix(mass)),
                   term("rows of the contact directions", "J", sp.ImmutableMatrix(J)),
                   term("rates before the impact", "u^-", sp.ImmutableMatrix(u_minus), "u-")),
                  r"J^T \Lambda"),
             step("restitution: J u+ = -e J u-", r"J\,u^+",
                  sp.ImmutableMatrix(-e * J * u_minus),
                  (term("coefficient of restitution", "e", e),),
                  r"-e\,J\,u^-"),
             step("impulse and rates after the impact", "u^+", u_after,
                  (term("contact impulse", r"\Lambda", impulses, "Lambda"),),
                  r"u^- + M^{-1} J^T \Lambda"))
    return Answer(after, steps)


def impact_instant(model: Model, impact: Impact, instants: dict) -> tuple[Instant, tuple]:
    """The instant just after the impact -- the configuration (and any other values) of
    the state before, with the rates after -- and the steps that gave the rates."""
    before = dict(instants[impact.before].values)
    answer = after_impact(model, impact, before)
    return (Instant(impact.name, tuple({**before, **answer.value}.items()), span=impact.span),
            answer.steps)
