"""The steps of the equations of motion, as a worked solution shows them (Chapter 5).

- Lagrange (5.x): the kinetic energy mass by mass, the potential energy, then for each
  coordinate ``q`` the generalized momentum ``dL/dq'`` and the row ``= 0`` as the sum of,
  mass by mass, the rate ``d/dt dT_m/dq'`` and the gradient ``-dT_m/dq`` of its kinetic
  energy, then ``dV/dq`` and ``-Q_q`` (the non-conservative loads' generalized force). A
  body's gyroscopic term ``(w x I w) . w_r`` is no term of its own here: it is a part of
  both its rate and its gradient;
- Kane: for each generalized speed ``u_r`` the generalized active force
  ``F_r = sum F . v_r + T . w_r`` load by load and the generalized inertia force
  ``F_r* = -sum (m a . v_r + (I alpha + w x I w) . w_r)`` mass by mass, a body's gyroscopic
  term ``-(w x I w) . w_r`` on its own; ``F_r + F_r* = 0``.

Both are computed here again, in plain sympy from the kinematics engine, independently of
the fast derivations in :mod:`dynsym.eom`; the tests hold the two to agree. Newton-Euler's
steps (:mod:`.newton`) take the derivation's own values; a model's constraints add the
steps of :mod:`.constraints` after any method's.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse('''
... constants m, l, g
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... gravity -g*N.y
... ''')
>>> from dynsym.model.symbols import coordinate, derivative
>>> steps = lagrange_steps(model, (derivative(coordinate("theta"), 1),), lambda e: e)
>>> [step.quantity for step in steps][:2]
['T', 'V']
>>> steps[-1].result
(g*l*m*cos(theta(t)) + l**2*m*Derivative(theta(t), (t, 2)),)
"""

from __future__ import annotations

from dataclasses import replace
from typing import Callable

import sympy as sp

from ..kinetics.carriers import working_body, working_velocity
from ..kinetics.loads import (extra_potential, frame_torques, labelled_forces,
                              potential_energy)
from ..kinetics.momentum import kinetic_energy
from ..model.kinetics import Body, Particle
from ..model.model import Model
from ..model.vector import Vector
from ..output.printing import latex, text
from .constraints import ACCELERATION_LEVEL, CONSTRAINED, constraint_steps
from .newton import newton_steps
from .steps import Step, Term

Finish = Callable[[sp.Expr], sp.Expr]


def _partial(vector: Vector, speed) -> Vector:
    """``d vector / d speed``, part by part (directions do not depend on rates); a
    component without the speed is 0 without differentiating it (sympy differentiates by
    a rate by substituting a symbol for it: a 20-link pendulum's partial velocities, each
    link's velocity in its own frame, took 5 of its ``--explain``'s 30 CPU s)."""
    return Vector(tuple((frame, tuple(sp.diff(c, speed) if c.has(speed) else sp.Integer(0)
                                      for c in comps))
                        for frame, comps in vector.parts)).prune()


def _by_place(loads) -> list[tuple[str, Vector]]:
    """The loads ``(place, vector)`` summed per point (or frame), in first-seen order."""
    total: dict[str, Vector] = {}
    for place, vector in loads:
        total[place] = total.get(place, Vector()) + vector
    return list(total.items())


def _working_loads(model: Model) -> list:
    """``((kind, point), force)`` of the loads at points, ``kind`` the applied forces' at
    a point that works through a body's (:func:`~dynsym.kinetics.carriers.working_body`),
    else ``None`` (the loads summed at each point as placed)."""
    return [((kind if working_body(model, kind, p) else None, p), f)
            for kind, p, f in labelled_forces(model)]


def _mass_label(mass) -> str:
    return f"particle {mass.point}" if isinstance(mass, Particle) else f"body {mass.name}"


def _name(mass) -> str:
    return latex(sp.Symbol(mass.name))


def lagrange_steps(model: Model, speeds: tuple, finish: Finish) -> list[Step]:
    """Lagrange's equations for the coordinates whose rates are ``speeds``."""
    k, newtonian = model.kinematics, model.newtonian.name
    kinetic_energies = [(mass, kinetic_energy(model, [mass])) for mass in model.masses]
    kinetic = tuple(Term(_mass_label(mass), f"T_{{{_name(mass)}}}", (finish(energy),))
                    for mass, energy in kinetic_energies)
    energy, potential = kinetic_energy(model), potential_energy(model)
    lagrangian = energy - potential
    steps = [Step("kinetic energy, mass by mass", "T", kinetic, (finish(energy),)),
             Step("potential energy of gravity, springs and potentials", "V", (),
                  (finish(potential),))]
    forces = [(working_velocity(model, kind, p, newtonian), f)
              for kind, p, f in labelled_forces(model, conservative=False)]
    torques = frame_torques(model, conservative=False)
    for rate in speeds:
        q = rate.expr
        name, plain = latex(q), text(q)
        momentum = lagrangian.diff(rate)
        generalized = sum((k.dot(f, _partial(v, rate)) for v, f in forces),
                          sp.Integer(0)) + sum(
            (k.dot(c, _partial(k.angvel(b, newtonian), rate)) for b, c in torques),
            sp.Integer(0))
        terms = [term for mass, t_mass in kinetic_energies for term in (
            Term("rate", rf"\frac{{d}}{{dt}}\frac{{\partial T_{{{_name(mass)}}}}}"
                         rf"{{\partial \dot{{{name}}}}}",
                 (finish(k.diff_t(t_mass.diff(rate))),), f"d/dt dT/d{plain}'",
                 where=f"of {_mass_label(mass)}"),
            Term("gradient", rf"-\frac{{\partial T_{{{_name(mass)}}}}}{{\partial {name}}}",
                 (finish(-t_mass.diff(q)),), f"-dT/d{plain}", where=f"of {_mass_label(mass)}"))]
        terms += [Term("potential gradient", rf"\frac{{\partial V}}{{\partial {name}}}",
                       (finish(potential.diff(q)),), f"dV/d{plain}"),
                  Term("generalized", f"-Q_{{{name}}}", (finish(-generalized),), f"-Q_{plain}")]
        terms = tuple(term for term in terms if not term.is_zero)
        steps += [Step(f"generalized momentum of {plain}",
                       rf"\frac{{\partial L}}{{\partial \dot{{{name}}}}}", (),
                       (finish(momentum),)),
                  Step(f"Lagrange's equation for {plain} (= 0)",
                       rf"\mathcal{{E}}_{{{name}}}", terms,
                       (finish(sum((term.value[0] for term in terms), sp.Integer(0))),))]
    return steps


def _inertia_forces(model: Model, mass, speed) -> tuple[sp.Expr, sp.Expr]:
    """``(-(m a . v_r + I alpha . w_r), -(w x I w) . w_r)`` of one mass: its generalized
    inertia force without and with only the gyroscopic term (0 for a particle)."""
    k, newtonian = model.kinematics, model.newtonian.name
    point = mass.point if isinstance(mass, Particle) else mass.center
    total = -mass.mass * k.dot(k.acc(point, newtonian), _partial(k.vel(point, newtonian),
                                                                   speed))
    if not isinstance(mass, Body):
        return total, sp.Integer(0)
    inertia = sp.Matrix(mass.inertia)
    w = sp.Matrix(k.express(k.angvel(mass.frame, newtonian), mass.frame))
    alpha = sp.Matrix(k.express(k.angacc(mass.frame, newtonian), mass.frame))
    partial = sp.Matrix(k.express(_partial(k.angvel(mass.frame, newtonian), speed),
                                  mass.frame))
    return (total - ((inertia * alpha).T * partial)[0],
            -((w.cross(inertia * w)).T * partial)[0])


def _inertia_terms(model: Model, speed, r: int, finish: Finish) -> list[Term]:
    """Each mass's generalized inertia force, a body's gyroscopic term on its own (the
    zero ones are left out by :func:`kane_steps`, as the loads' are: a 20-link
    pendulum's ``--explain`` printed 190 lines ``inertia of particle Pk  0``)."""
    terms = []
    for mass in model.masses:
        name = _name(mass)
        rest, gyroscopic = _inertia_forces(model, mass, speed)
        terms.append(Term("inertia of " + _mass_label(mass), rf"F^*_{{{r},{name}}}",
                          (finish(rest),)))
        if gyroscopic != 0:
            terms.append(Term("gyroscopic", rf"-\left(\vec\omega_{{{name}}}\times"
                              rf"\vec H_{{{name}}}\right)\cdot\vec\omega_{{{name},{r}}}",
                              (finish(gyroscopic),), where=f"of {_mass_label(mass)}"))
    return terms


def kane_steps(model: Model, speeds: tuple, finish: Finish) -> list[Step]:
    """Kane's equations ``F_r + F_r* = 0``, three steps per speed; the ``potential``
    statements enter ``F_r`` as ``-dV_p/dq_r`` (speeds that are coordinates' rates)."""
    k, newtonian = model.kinematics, model.newtonian.name
    steps = []
    for r, speed in enumerate(speeds, start=1):
        active = [Term(f"loads at {p}", rf"\vec{{F}}_{{{latex(sp.Symbol(p))}}}\cdot"
                                         rf"\vec{{v}}_{{{latex(sp.Symbol(p))},{r}}}",
                       (finish(k.dot(f, _partial(working_velocity(model, kind, p, newtonian),
                                                  speed))),))
                  for (kind, p), f in _by_place(_working_loads(model))]
        active += [Term(f"couples on {b}", rf"\vec{{T}}_{{{latex(sp.Symbol(b))}}}\cdot"
                                           rf"\vec{{\omega}}_{{{latex(sp.Symbol(b))},{r}}}",
                        (finish(k.dot(c, _partial(k.angvel(b, newtonian), speed))),))
                   for b, c in _by_place(frame_torques(model))]
        active = [term for term in active if not term.is_zero]
        if extra_potential(model) != 0:
            q = speed.expr
            active.append(Term("potential", rf"-\frac{{\partial V_p}}{{\partial {latex(q)}}}",
                               (finish(-extra_potential(model).diff(q)),)))
        inertia = [term for term in _inertia_terms(model, speed, r, finish)
                   if not term.is_zero]
        f_active = sum((term.value[0] for term in active), sp.Integer(0))
        f_inertia = sum((term.value[0] for term in inertia), sp.Integer(0))
        steps += [Step(f"generalized active force for {text(speed)}", f"F_{{{r}}}",
                       tuple(active), (finish(f_active),)),
                  Step(f"generalized inertia force for {text(speed)}", f"F^*_{{{r}}}",
                       tuple(inertia), (finish(f_inertia),)),
                  Step(f"Kane's equation for {text(speed)} (= 0)",
                       f"F_{{{r}}} + F^*_{{{r}}}", (), (finish(f_active + f_inertia),))]
    return steps


def _negated(symbol: str) -> str:
    """The LaTeX of a term's negation: its leading minus dropped, else one put in front
    (the gyroscopic ``-(w x H) . w_r`` turns into ``(w x H) . w_r``, not ``--(...)``)."""
    return symbol[1:] if symbol.startswith("-") else "-" + symbol


def equation_terms(steps) -> list[list[Term]]:
    """For each speed, the terms of its unconstrained row ``M u' - f`` by physical origin:
    Lagrange's ``d/dt dL/dq' - dL/dq - Q``, Newton-Euler's, or Kane's ``-(F_r + F_r*)``
    load by load and mass by mass (zero terms left out)."""
    rows, pending = [], []
    for step in steps:
        if step.principle.startswith(("Lagrange's equation", "Newton-Euler equation")):
            rows.append([term for term in step.terms if not term.is_zero])
        elif step.principle.startswith(("generalized active", "generalized inertia")):
            pending += [replace(term, symbol=_negated(term.symbol), value=(-term.value[0],))
                        for term in step.terms if not term.is_zero]
        elif step.principle.startswith("Kane's equation"):
            rows.append(pending)
            pending = []
    return rows


def row_terms(derivation) -> list[list[tuple[str, sp.Expr]]]:
    """For each row ``M u' - f`` of the equations, its terms ``(label, value)`` by
    physical origin (zero terms left out), adding up to the row: those of
    :func:`equation_terms`, with constraints those of the constrained equations (and none
    for the constraints at acceleration level).

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.trace import explain_eom
    >>> model = dynsym.parse("constants k\\ncoordinates x\\nframe N\\npoint O\\n"
    ...                      "point P = O + x*N.x\\nparticle P, mass 2\\nspring P, O: k")
    >>> derivation = explain_eom(model, dynsym.eom.derive_eom(model), lambda e: e)
    >>> row_terms(derivation)
    [[('loads at P', k*x(t)), ('inertia of particle P', 2*Derivative(x(t), (t, 2)))]]
    """
    constrained = [step for step in derivation.steps if step.principle.startswith(CONSTRAINED)
                   or ACCELERATION_LEVEL in step.principle]
    rows = ([[t for t in step.terms if not t.is_zero] for step in constrained] if constrained
            else equation_terms(derivation.steps))
    return [[(term.label, term.value[0]) for term in row] for row in rows]


#: EOM method -> the builder of its steps.
BUILDERS = {"lagrange": lagrange_steps, "kane": kane_steps, "newton": newton_steps}


def eom_steps(model: Model, method: str, speeds: tuple, finish: Finish,
              multipliers: tuple = ()) -> list[Step] | None:
    """The steps of ``method``'s equations for the generalized ``speeds``, then those of
    the constraints (with Lagrange's ``multipliers``), or ``None`` where there is no trace
    (Lagrange's and Kane's with ``potential`` statements and declared speeds)."""
    if method not in BUILDERS:
        return None
    if method != "newton" and extra_potential(model) != 0 and not all(
            isinstance(u, sp.Derivative) for u in speeds):
        return None
    steps = BUILDERS[method](model, speeds, finish)
    if model.constraints:
        steps += constraint_steps(model, method, speeds, equation_terms(steps), multipliers,
                                  finish)
    return steps
