"""What the loads of a model do: forces at points, couples on frames, potential energy.

Every load can be seen two ways. As *forces and couples* (for Newton-Euler and Kane):
gravity ``m g`` at each mass centre, springs and dampers as equal and opposite forces along
the line of their points, drag against the velocity, torsion springs as couples about the
joint axis. As *energy* (for Lagrange): gravity, springs and torsion springs are
conservative, with potentials; the rest is non-conservative and enters as generalized
forces. The ``conservative`` flag selects which loads :func:`point_forces` and
:func:`frame_torques` include.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m, g, k
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... gravity -g*N.y
... spring P, O: k
... ''')
>>> potential_energy(m)
k*x(t)**2/2
"""

from __future__ import annotations

import sympy as sp

from ..model.kinetics import (Damper, Drag, Force, Gravity, Particle, Potential, Spring,
                              Torque, TorsionSpring)
from ..model.model import Model
from ..model.orientation import compose_angvel
from ..model.symbols import diff_t, order_of, t, time_functions
from ..expr.simplify import tidy
from ..model.vector import Vector


def mass_points(model: Model):
    """``(point, mass)`` of every mass: particles at their points, bodies at their centres."""
    for mass in model.masses:
        yield (mass.point, mass.mass) if isinstance(mass, Particle) else (mass.center,
                                                                          mass.mass)


def spring_length(model: Model, spring: Spring) -> sp.Expr:
    """The length of ``spring``, ``|r|`` from its second point to its first, each absolute
    value in it of a sum or a product that is positive (or negative) where the coordinates
    and time are zero, for the declared signs and given values, taken without it: a spring
    of natural length ``a`` from a wall to a mass at ``a + x`` along a line is ``a + x``
    long, not ``|a + x|``, as a textbook takes it (the formula holds while the spring is not
    squeezed past zero length), and a governor's sleeve spring ``2 l cos(theta)`` long, not
    ``2 l |cos(theta)|``. An absolute value of unknown sign there stays.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse('''
    ... constants a > 0, b, k
    ... coordinates x
    ... frame N
    ... point O
    ... point P = O + (a + x)*N.x
    ... point Q = O + (b + x)*N.y
    ... point S = O - 2*a*cos(x)*N.z
    ... spring P, O: k, a
    ... spring Q, O: k, a
    ... spring S, O: k, a
    ... ''')
    >>> [spring_length(m, s) for s in m.loads]
    [a + x(t), Abs(b + x(t)), 2*a*cos(x(t))]
    """
    length = model.kinematics.magnitude(model.kinematics.pos(spring.first, spring.second))
    rest = {**{c.function: 0 for c in model.coordinates}, t: 0}

    def signed(argument):
        at_rest = argument.subs(rest).subs(model.given_values)
        if at_rest.is_positive:
            return argument
        return -argument if at_rest.is_negative else sp.Abs(argument)

    def inside(e):                                   # u of |u|, as Abs(u) or sqrt(u^2)
        if isinstance(e, sp.Abs):
            return e.args[0]
        if e.is_Pow and e.exp == sp.S.Half and e.base.is_Pow and e.base.exp == 2:
            return e.base.base
        return None
    return length.replace(lambda e: inside(e) is not None, lambda e: signed(inside(e)))


def _spring_force(model: Model, spring: Spring) -> Vector:
    """The force on the spring's first point (the second gets the opposite)."""
    r = model.kinematics.pos(spring.first, spring.second)
    if spring.length == 0:
        return -spring.stiffness * r
    length = spring_length(model, spring)
    direction = (r / length).applyfunc(sp.cancel)    # -(a + x)/(a + x) along a line is -1
    return -spring.stiffness * (length - spring.length) * direction


def _damper_force(model: Model, damper: Damper) -> Vector:
    k = model.kinematics
    newtonian = model.newtonian.name
    r = k.pos(damper.first, damper.second)
    v = k.vel(damper.first, newtonian) - k.vel(damper.second, newtonian)
    return -damper.coefficient * k.dot(v, r) / k.dot(r, r) * r


def _drag_force(model: Model, drag: Drag) -> Vector:
    k = model.kinematics
    v = k.vel(drag.point, model.newtonian.name)
    if drag.quadratic == 0:
        return -drag.linear * v
    return -(drag.linear + drag.quadratic * k.magnitude(v)) * v


def joint_angvel(model: Model, frame: str, reference: str) -> Vector:
    """``w_frame/reference`` in terms of the orientation angles' rates (not of any declared
    speeds), when ``reference`` is ``frame`` or one of its ancestors; else the engine's."""
    chain = model.ancestors(frame)
    if reference not in chain:
        return model.kinematics.angvel(frame, reference)
    total = Vector()
    for f in chain[:chain.index(reference)]:
        rates = compose_angvel(model.frame(f).steps, lambda e: sp.diff(e, t))
        total = total + Vector.from_components(f, rates)
    return total


def angle_rate(angle: sp.Expr) -> tuple[sp.Expr, sp.Expr] | None:
    """A coordinate's rate ``q'`` that the rate of a joint angle holds and its coefficient
    there, ``d angle'/d q'``: the joint axis is ``d w/d q'`` divided by it. The angle may be
    a coordinate or an expression of them, a twist ``q2 - q1`` between two bodies turned
    from a common frame; None when it holds no coordinate's rate.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate
    >>> q1, q2 = coordinate("q1"), coordinate("q2")
    >>> angle_rate(q2 - q1)
    (Derivative(q1(t), t), -1)
    """
    rate = diff_t(angle)
    for r in sorted((f for f in time_functions(rate) if order_of(f) == 1), key=str):
        coefficient = sp.diff(rate, r)
        if coefficient != 0 and not time_functions(coefficient) and not coefficient.has(t):
            return r, coefficient
    return None


def torsion_axis(model: Model, spring: TorsionSpring) -> Vector:
    """The joint axis: ``d w_(frame/reference) / d angle'``, simplified."""
    rate, coefficient = angle_rate(spring.angle)
    w = joint_angvel(model, spring.frame, spring.reference)
    return w.applyfunc(lambda c: tidy(sp.diff(c, rate) / coefficient))


def labelled_forces(model: Model, conservative: bool = True) -> list[tuple[str, str, Vector]]:
    """``(kind, point, force)`` of every force, ``kind`` naming its physical origin:
    ``weight``, ``applied force``, ``spring``, ``damper`` or ``drag``. With
    ``conservative=False`` gravity and springs are left out (they are in
    :func:`potential_energy`)."""
    forces = []
    for load in model.loads:
        if isinstance(load, Gravity) and conservative:
            forces += [("weight", point, load.acceleration * mass)
                       for point, mass in mass_points(model)]
        elif isinstance(load, Force):
            forces.append(("applied force", load.point, load.vector))
            if load.reaction:
                forces.append(("applied force", load.reaction, -load.vector))
        elif isinstance(load, Spring) and conservative:
            f = _spring_force(model, load)
            forces += [("spring", load.first, f), ("spring", load.second, -f)]
        elif isinstance(load, Damper):
            f = _damper_force(model, load)
            forces += [("damper", load.first, f), ("damper", load.second, -f)]
        elif isinstance(load, Drag):
            forces.append(("drag", load.point, _drag_force(model, load)))
    return forces


def point_forces(model: Model, conservative: bool = True) -> list[tuple[str, Vector]]:
    """Forces with their points of application (:func:`labelled_forces` without the
    kinds)."""
    return [(point, force) for _, point, force in labelled_forces(model, conservative)]


def labelled_couples(model: Model, conservative: bool = True) -> list[tuple[str, str, Vector]]:
    """``(kind, frame, couple)`` of every couple: ``applied couple`` or, only when
    ``conservative``, ``torsion spring``."""
    torques = []
    for load in model.loads:
        if isinstance(load, Torque):
            torques.append(("applied couple", load.frame, load.vector))
            if load.reaction:
                torques.append(("applied couple", load.reaction, -load.vector))
        elif isinstance(load, TorsionSpring) and conservative:
            couple = torsion_axis(model, load) * (-load.stiffness * (load.angle - load.neutral))
            torques += [("torsion spring", load.frame, couple),
                        ("torsion spring", load.reference, -couple)]
    return torques


def frame_torques(model: Model, conservative: bool = True) -> list[tuple[str, Vector]]:
    """Couples with the frames (bodies) they act on (:func:`labelled_couples` without the
    kinds)."""
    return [(frame, couple) for _, frame, couple in labelled_couples(model, conservative)]


def extra_potential(model: Model) -> sp.Expr:
    """Potential energy given directly by ``potential`` statements."""
    return sum((load.energy for load in model.loads if isinstance(load, Potential)),
               sp.Integer(0))


def dissipation(model: Model) -> sp.Expr:
    """Rayleigh's dissipation function ``R`` of the dampers and drags, whose generalized
    forces are ``-dR/dq'``: ``c (v_rel . e)^2/2`` a damper along the unit vector ``e`` of
    its line, ``c1 |v|^2/2 + c2 |v|^3/3`` a drag. A couple written as a torque, even one
    proportional to a rate, is an applied couple and not in it.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse('''
    ... constants m, c, c1
    ... coordinates x
    ... frame N
    ... point O
    ... point P = O + x*N.x
    ... particle P, mass m
    ... damper P, O: c
    ... drag P: c1
    ... ''')
    >>> dissipation(m)
    (c + c1)*Derivative(x(t), t)**2/2
    """
    k = model.kinematics
    newtonian = model.newtonian.name
    total = sp.Integer(0)
    for load in model.loads:
        if isinstance(load, Damper):
            r = k.pos(load.first, load.second)
            v = k.vel(load.first, newtonian) - k.vel(load.second, newtonian)
            total += load.coefficient * k.dot(v, r) ** 2 / (2 * k.dot(r, r))
        elif isinstance(load, Drag):
            v = k.vel(load.point, newtonian)
            speed2 = k.dot(v, v)
            total += load.linear * speed2 / 2 + load.quadratic * speed2 ** sp.Rational(3, 2) / 3
    return tidy(total)


def potential_energy(model: Model) -> sp.Expr:
    """Potential energy of the conservative loads: gravity (zero at the origin), springs,
    torsion springs and ``potential`` statements."""
    k = model.kinematics
    origin = model.origin.name
    total = extra_potential(model)
    for load in model.loads:
        if isinstance(load, Gravity):
            for point, mass in mass_points(model):
                total -= mass * k.dot(load.acceleration, k.pos(point, origin))
        elif isinstance(load, Spring):
            r = k.pos(load.first, load.second)
            stretch2 = (k.dot(r, r) if load.length == 0
                        else (spring_length(model, load) - load.length) ** 2)
            total += load.stiffness * stretch2 / 2
        elif isinstance(load, TorsionSpring):
            total += load.stiffness * (load.angle - load.neutral) ** 2 / 2
    return total
