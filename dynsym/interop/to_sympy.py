"""A dynsym model as a :class:`sympy.physics.mechanics.System`.

Frames become ``ReferenceFrame`` objects oriented step by step as the model orients them
(``orient_axis`` for each rotation, through intermediate frames ``B_1``, ``B_2``, ...;
``orient_explicit`` for given direction cosines), points are located with ``set_pos`` from
the first point (fixed in the Newtonian frame), and sympy computes angular velocities and
velocities itself. Masses become ``Particle`` and ``RigidBody``; loads become ``Force`` and
``Torque`` loads, gravity ``apply_uniform_gravity``, springs and dampers sympy's
``LinearSpring``/``LinearDamper`` on a ``LinearPathway``, a torsional spring a
``TorqueActuator`` about the joint's axis. Configuration and motion constraints become
holonomic and nonholonomic constraints, with the dependent coordinates and speeds dynsym
chooses (:func:`dynsym.eom.constraints.dependent_speeds`).

The speeds are the declared ones, kept with their kinematic equations, and ``u_q = q'``
(named ``u_q``) for each coordinate no declared speed governs, in dynsym's order. Coordinates and time are shared with sympy: a
coordinate ``q`` is ``dynamicsymbols('q')``.

Features sympy's ``System`` has no counterpart for are refused by name: a frame known only
by its angular velocity (``spin``), an extra ``potential``, a mass that changes with the
motion. The instants and queries of the model are not part of a System.

Examples
--------
>>> import dynsym
>>> from sympy.physics.mechanics import dynamicsymbols
>>> model = dynsym.parse('''
... constants J, c
... coordinates q
... frame N
... frame A = rotate(N, z, q)
... point O
... body wheel: frame A, center O, mass 1, inertia 0, 0, J
... torque A: -c*q'*A.z
... ''')
>>> system = to_sympy(model)
>>> system.q[0] == dynamicsymbols("q"), system.u.T
(True, Matrix([[u_q(t)]]))
>>> system.form_eoms()
Matrix([[-J*Derivative(u_q(t), t) - c*u_q(t)]])
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import mechanics as me

from ..eom.constraints import dependent_speeds, velocity_form
from ..eom.state import State
from ..errors import Diagnostic, ModelError
from ..kinetics.carriers import working_body
from ..kinetics.momentum import constant_masses
from ..model.kinetics import (Damper, Drag, Force, Gravity, Particle, Potential, Spring, Torque,
                              TorsionSpring)
from ..model.model import Model
from ..model.orientation import AxisRotation, ExplicitDcm, FixedDcm, Spin
from ..kinetics.loads import angle_rate
from ..model.symbols import coordinate, derivative, diff_t, t
from ..model.vector import Vector


def _refuse(feature: str, span, hint: str | None = None) -> ModelError:
    return ModelError(Diagnostic(f"{feature} has no counterpart in "
                                 "sympy.physics.mechanics' System", span, hint=hint))


class _Translation:
    """The sympy objects of one model, built in declaration order."""

    def __init__(self, model: Model):
        self.model = model
        self.frames: dict[str, me.ReferenceFrame] = {}
        self.points: dict[str, me.Point] = {}
        self.body_points: dict[str, me.Point] = {}     # a body's point at a contact point
        self.speeds = self._speeds()

    # ---- kinematics ---------------------------------------------------------------------
    def _speeds(self) -> dict:
        """``{q': u_q}`` for the coordinates no declared speed governs (every coordinate
        of a model without declared speeds)."""
        governed = self.model.kinematic_equations
        return {derivative(c.function, 1): coordinate("u_" + c.name)
                for c in self.model.coordinates
                if derivative(c.function, 1) not in governed}

    def vector(self, vector: Vector) -> me.Vector:
        total = me.Vector(0)
        for frame, components in vector.parts:
            axes = (self.frames[frame].x, self.frames[frame].y, self.frames[frame].z)
            total += sum((self.rates(c) * e for c, e in zip(components, axes)), me.Vector(0))
        return total

    def rates(self, expr):
        """``expr`` with the coordinates' rates written in the speeds."""
        expr = sp.sympify(expr)
        if not self.speeds:
            return expr
        second = {derivative(q, 1): u.diff(t) for q, u in self.speeds.items()}
        return expr.xreplace(second).xreplace(self.speeds)

    def frame(self, frame) -> None:
        if frame.parent is None:
            self.frames[frame.name] = me.ReferenceFrame(frame.name)
            return
        previous = self.frames[frame.parent]
        for i, step in enumerate(frame.steps):
            last = i == len(frame.steps) - 1
            current = me.ReferenceFrame(frame.name if last else f"{frame.name}_{i + 1}")
            if isinstance(step, Spin):
                raise _refuse(f"frame {frame.name}, known only by its angular velocity "
                              "(spin),", frame.span,
                              hint="orient it by angles (rotate or euler)")
            if isinstance(step, AxisRotation):
                axis = sum((sp.sympify(a) * e for a, e in
                            zip(step.axis, (previous.x, previous.y, previous.z))), me.Vector(0))
                current.orient_axis(previous, axis, self.rates(step.angle))
            elif isinstance(step, (FixedDcm, ExplicitDcm)):
                current.orient_explicit(previous, sp.Matrix(step.dcm()).T)
                if isinstance(step, ExplicitDcm) and step.angular_velocity is not None:
                    current.set_ang_vel(previous, sum(
                        (self.rates(w) * e for w, e in
                         zip(step.angular_velocity, (current.x, current.y, current.z))),
                        me.Vector(0)))
            previous = current
        if not frame.steps:
            current = me.ReferenceFrame(frame.name)
            current.orient_explicit(previous, sp.eye(3))
        self.frames[frame.name] = current

    def point(self, point) -> None:
        created = me.Point(point.name)
        if point.parent is None:
            created.set_vel(self.newtonian, 0)
        else:
            parent, offset = self.points[point.parent], self.vector(point.offset)
            created.set_pos(parent, offset)
            created.set_vel(self.newtonian, parent.vel(self.newtonian)
                            + offset.dt(self.newtonian))
        self.points[point.name] = created

    def _working_point(self, name: str) -> me.Point:
        """The sympy point an applied force at point ``name`` works through: the point,
        or at a contact point the point of its body there
        (:func:`~dynsym.kinetics.carriers.working_body`), moving with the body."""
        body = working_body(self.model, "applied force", name)
        if body is None:
            return self.points[name]
        if name not in self.body_points:
            center = self.points[body.center]
            point = center.locatenew(f"{name}_{body.name}", self.points[name].pos_from(center))
            point.v2pt_theory(center, self.newtonian, self.frames[body.frame])
            self.body_points[name] = point
        return self.body_points[name]

    @property
    def newtonian(self) -> me.ReferenceFrame:
        return self.frames[self.model.newtonian.name]

    # ---- masses and loads -----------------------------------------------------------------
    def body(self, mass) -> me.Particle | me.RigidBody:
        if isinstance(mass, Particle):
            return me.Particle(mass.point, self.points[mass.point], mass.mass)
        frame = self.frames[mass.frame]
        axes = (frame.x, frame.y, frame.z)
        dyadic = sum((mass.inertia[i, j] * (axes[i] | axes[j])
                      for i in range(3) for j in range(3)), me.Dyadic(0))
        return me.RigidBody(mass.name, self.points[mass.center], frame, mass.mass,
                            (dyadic, self.points[mass.center]))

    def loads(self, load) -> list:
        """The sympy loads (or actuators) of one dynsym load."""
        if isinstance(load, Force):
            vector = self.vector(load.vector)
            return [me.Force(self._working_point(place), sign * vector)
                    for place, sign in ((load.point, 1), (load.reaction, -1)) if place]
        if isinstance(load, Torque):
            vector = self.vector(load.vector)
            pairs = [me.Torque(self.frames[load.frame], vector)]
            if load.reaction:
                pairs.append(me.Torque(self.frames[load.reaction], -vector))
            return pairs
        if isinstance(load, (Spring, Damper)):
            path = me.LinearPathway(self.points[load.first], self.points[load.second])
            if isinstance(load, Spring):
                return [me.LinearSpring(load.stiffness, path, load.length)]
            return [me.LinearDamper(load.coefficient, path)]
        if isinstance(load, Drag):
            velocity = self.points[load.point].vel(self.newtonian)
            speed = sp.sqrt(velocity.dot(velocity))
            return [me.Force(self.points[load.point],
                             -(load.linear + load.quadratic * speed) * velocity)]
        if isinstance(load, TorsionSpring):
            return [self._torsion(load)]
        assert isinstance(load, Potential), load
        raise _refuse("a potential energy line (potential ...)", load.span,
                      hint="write its force or torque instead")

    def _torsion(self, load: TorsionSpring) -> me.TorqueActuator:
        """The torque ``-K (angle - neutral)`` about the joint's axis: the frame's angular
        velocity relative to the reference is ``angle' axis``."""
        frame, reference = self.frames[load.frame], self.frames[load.reference]
        relative = frame.ang_vel_in(reference)
        along = angle_rate(load.angle)
        axis = (relative.diff(along[0], reference) / along[1] if along is not None
                else me.Vector(0))
        rate = diff_t(load.angle)
        if axis == me.Vector(0) or sp.simplify((relative - rate * axis).magnitude()) != 0:
            raise _refuse(f"a torsional spring whose angle {load.angle} is not a rotation of "
                          f"{load.frame} about one axis of {load.reference}", load.span)
        return me.TorqueActuator(-load.stiffness * (load.angle - load.neutral), axis, frame,
                                 reference)


def _dependent(model: Model) -> tuple[list[int], list[int]]:
    """Indices of the dependent coordinates (those the configuration constraints are solved
    for) and of the dependent speeds (all constraints), as dynsym chooses them."""
    if not model.constraints:
        return [], []
    state = State.of(model)
    algebra = state.algebra
    configuration = [state.convert(c.residual) for c in model.constraints
                     if c.kind == "configuration"]
    A, _ = velocity_form(model, state)
    speeds = dependent_speeds(state, A)[1]
    if not configuration:
        return [], speeds
    G = algebra.Matrix([[g.diff(q) for q in state.qs] for g in configuration])
    return dependent_speeds(state, G)[1], speeds


def to_sympy(model: Model) -> me.System:
    """``model`` as a ``sympy.physics.mechanics.System``: bodies, loads, actuators,
    constraints, coordinates, speeds and kinematic equations (see the module's text).

    Raises
    ------
    ModelError
        For a feature sympy's System has no counterpart for, named, at its line.
    """
    constant_masses(model)
    translation = _Translation(model)
    for frame in model.frames:
        translation.frame(frame)
    for point in model.points:
        translation.point(point)
    system = me.System(translation.newtonian, translation.points[model.origin.name])
    q = [c.function for c in model.coordinates]
    u = [translation.speeds.get(s, s) for s in State.of(model).speeds]   # dynsym's order
    kdes = [ui - rate for rate, ui in translation.speeds.items()] \
        + [rate - value for rate, value in model.kinematic_equations.items()]
    dep_q, dep_u = _dependent(model)
    system.add_coordinates(*[c for i, c in enumerate(q) if i not in dep_q])
    if dep_q:
        system.add_coordinates(*[q[i] for i in dep_q], independent=False)
    system.add_speeds(*[s for i, s in enumerate(u) if i not in dep_u])
    if dep_u:
        system.add_speeds(*[u[i] for i in dep_u], independent=False)
    system.add_kdes(*kdes)
    system.add_bodies(*(translation.body(mass) for mass in model.masses))
    for load in model.loads:
        if isinstance(load, Gravity):
            system.apply_uniform_gravity(translation.vector(load.acceleration))
            continue
        for item in translation.loads(load):
            if isinstance(item, me.actuator.ActuatorBase):
                system.add_actuators(item)
            else:
                system.add_loads(item)
    for constraint in model.constraints:
        residual = translation.rates(constraint.residual)
        if constraint.kind == "configuration":
            system.add_holonomic_constraints(residual)
        else:
            system.add_nonholonomic_constraints(residual)
    return system


__all__ = ["to_sympy"]
