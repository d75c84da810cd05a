"""The steps of the Newton-Euler equations, as :func:`dynsym.eom.newton.newton` takes them.

1. the loads point by point, each labelled by its origin (weight, spring, applied force,
   ...), in the basis the point's velocity is written in; the couples frame by frame;
2. for every mass, the acceleration of its mass centre link by link (the five terms, 1.66)
   and Newton's second law's side ``m a_G``; for a body also ``H_G = [I_G] w`` and Euler's
   equation about the mass centre ``dH_G/dt`` by the transport theorem, whose ``w x H_G``
   is the gyroscopic term;
3. for every speed ``u_r``, the projection on the partial velocities ``v_r = dv/du_r`` and
   ``w_r = dw/du_r``: ``sum(m a_G . v_G,r + dH_G/dt . w_r) - sum(F . v_r + T . w_r) = 0``.
   Workless reactions (pivots, rolling contacts, smooth guides) have no component along
   the partial velocities and drop out; the moments about ``G`` are never formed, since a
   force projected on its own point's partial velocity is ``F . v_G,r + M_G . w_r``.

The values are the derivation's own (:func:`dynsym.eom.newton.momentum_rates` and
:meth:`~dynsym.eom.generalized.Projector.load_forces`), converted back to functions of t;
only the gyroscopic term's share of ``dH_G/dt . w_r`` is computed here.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 2\\nspring P, O: k")
>>> from dynsym.model.symbols import coordinate, derivative
>>> steps = newton_steps(model, (derivative(coordinate("x"), 1),), lambda e: e)
>>> [(term.label, term.value) for term in steps[-1].terms]
[('inertia of particle P', (2*Derivative(x(t), (t, 2)),)), ('spring force', (k*x(t),))]
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from ..eom.generalized import Projector
from ..eom.newton import MomentumRate, momentum_rates
from ..eom.state import State, with_fallback
from ..kinetics.loads import labelled_couples, labelled_forces
from ..kinetics.momentum import spin_momentum
from ..model.kinetics import Body, Particle
from ..model.model import Model
from ..model.vector import Vector
from ..output.printing import latex, text
from .kinematics import acc_steps, derivative_terms
from .steps import Step, Term

#: Load kind -> the symbol of its vector (a force's or a couple's).
LOAD_VECTORS = {"weight": r"m\vec g", "applied force": r"\vec F", "spring": r"\vec F_s",
                "damper": r"\vec F_d", "drag": r"\vec F_D", "applied couple": r"\vec T",
                "torsion spring": r"\vec T_s"}

#: The kinds of couples (projected on partial angular velocities).
COUPLES = frozenset({"applied couple", "torsion spring"})


def _load_symbol(kind: str, r: int) -> str:
    """The symbol of a kind of load's term in the equation of speed ``r`` (1-based)."""
    if kind == "potential":
        return rf"\frac{{\partial V_p}}{{\partial q_{{{r}}}}}"
    partial = r"\vec\omega" if kind in COUPLES else r"\vec v"
    return rf"-\sum {LOAD_VECTORS[kind]}\cdot{partial}_{{{r}}}"


def _name(name: str) -> str:
    return latex(sp.Symbol(name))


def _who(mass) -> str:
    return f"particle {mass.point}" if isinstance(mass, Particle) else f"body {mass.name}"


def _in_basis(model: Model, basis: str, finish):
    k = model.kinematics
    return lambda vector: tuple(finish(c) for c in k.express(vector, basis))


def _load_steps(model: Model, proj: Projector, finish) -> list[Step]:
    """The loads at each point (in its velocity's basis) and on each frame, by origin."""
    groups: dict[tuple, list] = {}
    for kind, point, force in labelled_forces(model):
        groups.setdefault(("at", point), []).append((kind, force))
    for kind, frame, couple in labelled_couples(model):
        groups.setdefault(("on", frame), []).append((kind, couple))
    steps = []
    for (how, place), loads in groups.items():
        basis = proj.point(place)[0] if how == "at" else place
        final = _in_basis(model, basis, finish)
        letter = "F" if how == "at" else "T"
        by_kind: dict[str, object] = {}
        for kind, vector in loads:
            by_kind[kind] = by_kind[kind] + vector if kind in by_kind else vector
        terms = tuple(Term(kind, LOAD_VECTORS[kind], final(vector))
                      for kind, vector in by_kind.items())
        total = Vector()
        for _, vector in loads:
            total = total + vector
        what = "loads at point" if how == "at" else "couples on frame"
        steps.append(Step(f"free-body diagram: {what} {place}",
                          rf"\vec {letter}_{{{_name(place)}}}", terms, final(total),
                          basis=basis))
    return steps


def _mass_steps(model: Model, state: State, rate: MomentumRate, finish,
                shown: set) -> list[Step]:
    """``a_G`` link by link (the links not in ``shown`` yet) and ``m a_G``; for a body
    ``H_G`` and ``dH_G/dt``."""
    k, newtonian = model.kinematics, model.newtonian.name
    mass, point, basis = rate.mass, rate.point, rate.basis
    final = _in_basis(model, basis, finish)
    steps = []
    for step in acc_steps(k, point, newtonian, final):
        if (step.quantity, basis) not in shown:
            shown.add((step.quantity, basis))
            steps.append(replace(step, basis=basis))
    steps.append(Step(f"Newton's second law m a = F for {_who(mass)}",
                      rf"m_{{{_name(mass.name)}}}\vec a_{{{_name(point)}}}", (),
                      tuple(finish(c) for c in state.back_matrix(rate.linear)),
                      setting=f"a of {point}; F enters projected, below", basis=basis))
    if isinstance(mass, Body):
        frame, h = mass.frame, spin_momentum(model, mass)
        in_frame = _in_basis(model, frame, finish)
        symbol = rf"\vec H_{{{_name(point)}}}"
        terms = tuple(replace(term, kind="gyroscopic") if term.kind == "rotation"
                      else replace(term, kind="spin")
                      for term in derivative_terms(k, h, newtonian, symbol, in_frame))
        steps += [Step(f"angular momentum of {_who(mass)} about its mass centre {point}",
                       symbol, (), in_frame(h), setting=f"H = [I] w in {frame}'s basis",
                       basis=frame),
                  Step(f"Euler's equation about the mass centre {point}: dH/dt = M, by the "
                       "transport theorem (1.52)", rf"\dot{{\vec H}}_{{{_name(point)}}}", terms,
                       tuple(finish(c) for c in state.back_matrix(rate.angular)),
                       setting=f"derivative in {newtonian}; M enters projected, below",
                       basis=frame)]
    return steps


def _gyroscopic(model: Model, state: State, rate: MomentumRate):
    """``(w x H_G) . w_r`` for every speed: the gyroscopic share of ``dH_G/dt . w_r``."""
    k, frame = model.kinematics, rate.mass.frame
    w = sp.Matrix(k.express(k.angvel(frame, model.newtonian.name), frame))
    h = sp.Matrix(k.express(spin_momentum(model, rate.mass), frame))
    return sp.Matrix(state.back_matrix(rate.angular_jacobian)).T * w.cross(h)


def _equation_terms(model: Model, state: State, rates, loads, r: int, finish) -> list[Term]:
    """The terms of speed ``r``'s equation: inertia mass by mass, then loads by kind."""
    n = r + 1
    terms = []
    for rate in rates:
        mass, point = rate.mass, _name(rate.point)
        linear = state.back_matrix(rate.jacobian.T * rate.linear)[r]
        terms.append(Term("inertia", rf"m\vec a_{{{point}}}\cdot\vec v_{{{point},{n}}}",
                          (finish(linear),), where=f"of {_who(mass)}"))
        if rate.angular is not None:
            body = _name(mass.frame)
            angular = state.back_matrix(rate.angular_jacobian.T * rate.angular)[r]
            gyroscopic = _gyroscopic(model, state, rate)[r]
            dot_w = rf"\cdot\vec\omega_{{{body},{n}}}"
            terms += [Term("spin", rf"\left(\dot{{\vec H}}_{{{point}}}\right)_{{{body}}}"
                           + dot_w, (finish(angular - gyroscopic),), where=f"of {_who(mass)}"),
                      Term("gyroscopic", rf"\left(\vec\omega_{{{body}}}\times"
                           rf"\vec H_{{{point}}}\right)" + dot_w, (finish(gyroscopic),),
                           where=f"of {_who(mass)}")]
    by_kind: dict[str, sp.Expr] = {}
    for kind, _, column in loads:
        by_kind[kind] = by_kind.get(kind, sp.Integer(0)) - state.back_matrix(column)[r]
    terms += [Term(kind, _load_symbol(kind, n), (finish(value),))
              for kind, value in by_kind.items()]
    return [term for term in terms if not term.is_zero]


def _steps(model: Model, state: State, speeds: tuple, finish) -> list[Step]:
    proj = Projector(model, state)
    loads = proj.load_forces()
    rates = momentum_rates(model, state, proj)
    steps = _load_steps(model, proj, finish)
    shown: set = set()
    for rate in rates:
        steps += _mass_steps(model, state, rate, finish, shown)
    for r, speed in enumerate(speeds):
        terms = _equation_terms(model, state, rates, loads, r, finish)
        steps.append(Step(f"Newton-Euler equation for {text(speed)} (= 0)",
                          rf"\mathcal{{E}}_{{{r + 1}}}", tuple(terms),
                          (finish(sum((t.value[0] for t in terms), sp.Integer(0))),),
                          setting=f"projected on the partial velocities of {text(speed)}: "
                                  "workless reactions drop out"))
    return steps


def newton_steps(model: Model, speeds: tuple, finish) -> list[Step]:
    """The Newton-Euler equations for the generalized ``speeds``, with the loads, the
    mass centres' accelerations and the bodies' Euler equations that enter them."""
    return with_fallback(lambda fast: _steps(model, State.of(model, fast), speeds, finish))
