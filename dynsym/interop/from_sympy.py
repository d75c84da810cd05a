"""A dynsym model from a :class:`sympy.physics.mechanics.System` (or a ``KanesMethod``).

Every frame a body or a load uses becomes a frame of the Newtonian one, given by its
direction cosines and angular velocity as sympy computes them (an ``ExplicitDcm`` step);
every point a body or a load uses is located from the system's fixed point by
``pos_from``, in the Newtonian frame's basis. Particles and rigid bodies (with their
central inertia in the body's frame), forces and torques (those of actuators included),
holonomic and nonholonomic constraints carry over; ``apply_uniform_gravity``'s forces (one
force per mass, the mass times one constant vector) become a ``gravity`` load, whose
potential energy the energy checks of a simulation count. The speeds are
eliminated with the kinematic differential equations (solved for ``u``), so the model is
in its coordinates and their rates, as a DSL file would be; other functions of time become
prescribed functions. Symbols become dynsym's real constants and coordinates of the same
names, and the model derives its equations by Kane's method.

What dynsym cannot hold is refused by name: a point sympy knows only by its velocity
(no position from the fixed point, or a velocity that is not the rate of its position),
kinematic equations that cannot be solved for the speeds, auxiliary speeds.

Examples
--------
>>> import sympy as sp
>>> from sympy.physics import mechanics as me
>>> m, g, l = sp.symbols("m g l")
>>> theta, omega = me.dynamicsymbols("theta omega")
>>> N = me.ReferenceFrame("N")
>>> A = N.orientnew("A", "Axis", (theta, N.z))
>>> O = me.Point("O")
>>> P = O.locatenew("P", l * A.x)
>>> system = me.System(N, O)
>>> system.add_coordinates(theta)
>>> system.add_speeds(omega)
>>> system.add_kdes(omega - theta.diff())
>>> system.add_bodies(me.Particle("P", P, m))
>>> system.apply_uniform_gravity(-g * N.y)
>>> model = from_sympy(system)
>>> [c.name for c in model.coordinates], [b.name for b in model.masses]
(['theta'], ['P'])
>>> from dynsym.eom import derive_eom
>>> derive_eom(model).accelerations()
(-g*cos(theta(t))/l,)
"""

from __future__ import annotations

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.physics import mechanics as me

from ..errors import Diagnostic, ModelError
from ..model.kinetics import Body, Constraint, Force, Gravity, Particle, Torque
from ..model.model import Constant, Coordinate, Frame, GivenFunction, Model, Point
from ..model.orientation import ExplicitDcm
from ..model.symbols import constant, coordinate, freeze, t
from ..model.vector import Vector


def _refuse(what: str, hint: str | None = None) -> ModelError:
    return ModelError(Diagnostic(f"{what}: dynsym has no counterpart", hint=hint))


def _time_functions(expr) -> set:
    return {f for f in sp.sympify(expr).atoms(AppliedUndef) if f.args == (t,)}


class _Symbols:
    """sympy's symbols and functions of time to dynsym's (by name: real constants, plain
    functions of time), the speeds replaced by their values in the coordinates' rates."""

    def __init__(self, q, u, kdes, expressions):
        self.coordinates = [coordinate(str(c.func)) for c in q]
        table = dict(zip(q, self.coordinates))
        self.functions, self.constants = [], []
        speeds = set(u)
        everything = set()
        for e in list(expressions) + list(kdes):
            everything |= _time_functions(e) | sp.sympify(e).free_symbols
        for atom in sorted(everything - set(q) - speeds - {t}, key=str):
            if isinstance(atom, AppliedUndef):
                table[atom] = coordinate(str(atom.func))
                self.functions.append(table[atom])
            elif isinstance(atom, sp.Symbol):
                table[atom] = constant(atom.name)
                self.constants.append(table[atom])
        self.table = table
        self.speeds: dict = {}
        self.speeds = self._solved(u, kdes) if u else {}

    def _solved(self, u, kdes) -> dict:
        """``{u: value in q, q'}`` from the kinematic equations."""
        try:
            solution = sp.solve(list(kdes), list(u), dict=True)
        except NotImplementedError:
            solution = []
        if len(solution) != 1 or set(solution[0]) != set(u):
            raise _refuse("kinematic differential equations that do not give every speed "
                          "(" + ", ".join(map(str, u)) + ") in the coordinates' rates",
                          hint="give q' = f(q, u) solvable for u, e.g. u - q' = 0")
        return {k: self(v) for k, v in solution[0].items()}

    def __call__(self, expr):
        """``expr`` in dynsym's symbols, the speeds (and their rates) replaced."""
        expr = sp.sympify(expr)
        expr = expr.xreplace({u.diff(t): v.diff(t) for u, v in self.speeds.items()})
        return expr.xreplace(self.speeds).xreplace(self.table)


class _Builder:
    def __init__(self, frame: me.ReferenceFrame, fixed: me.Point, symbols: _Symbols):
        self.newtonian, self.fixed, self.symbols = frame, fixed, symbols
        self.model = Model(source_name="<sympy>").add(Frame(frame.name)).add(Point(fixed.name))
        for c in symbols.constants:
            self.add(Constant(c.name, c))
        for q in symbols.coordinates:
            self.add(Coordinate(str(q.func), q))
        for f in symbols.functions:
            self.add(GivenFunction(str(f.func), f))
        self.frames = {frame: frame.name}
        self.points = {fixed: fixed.name}
        self.rigid: list = []           # the rigid bodies added, for the points they carry

    def components(self, vector: me.Vector) -> Vector:
        matrix = vector.to_matrix(self.newtonian) if vector != 0 else sp.zeros(3, 1)
        return Vector.from_components(self.newtonian.name, [self.symbols(c) for c in matrix])

    def frame(self, frame: me.ReferenceFrame) -> str:
        if frame not in self.frames:
            N = self.newtonian
            dcm = frame.dcm(N).applyfunc(self.symbols)
            omega = tuple(self.symbols(w) for w in frame.ang_vel_in(N).to_matrix(frame))
            step = ExplicitDcm(sp.ImmutableMatrix(dcm), omega)
            self.add(Frame(frame.name, N.name, (step,)))
            self.frames[frame] = frame.name
        return self.frames[frame]

    def point(self, point: me.Point) -> str:
        if point not in self.points:
            offset = _position(point, self.fixed)
            body = self._carrier(point, offset)
            if body is None:
                self.add(Point(point.name, self.fixed.name, self.components(offset)))
            else:                           # a contact point: located from the centre
                center = self.point(body.masscenter)
                self.add(Point(point.name, center,
                               self.components(point.pos_from(body.masscenter))))
            self.points[point] = point.name
        return self.points[point]

    def _carrier(self, point: me.Point, offset: me.Vector):
        """``None`` for a point whose velocity, if set by ``set_vel``, is the rate of its
        position; the rigid body whose point it is when the velocity is that of the body's
        point there (``v2pt_theory``: a force at a contact point, which dynsym applies
        to the body of the centre the point is located from,
        :func:`~dynsym.kinetics.carriers.geometric_carrier`); else refused."""
        given = point._vel_dict.get(self.newtonian)
        N = self.newtonian
        if given is None or self._same(given, offset.dt(N)):
            return None
        for body in self.rigid:
            center = body.masscenter
            if self._same(given, center.vel(N) + body.frame.ang_vel_in(N).cross(
                    point.pos_from(center))):
                return body
        raise _refuse(f"point {point.name}'s velocity, set by set_vel, is not the rate of "
                      "its position (a point known by its velocity, such as a rolling "
                      "contact), nor that of a body's point there",
                      hint="give the rolling condition as a nonholonomic constraint instead")

    def _same(self, a: me.Vector, b: me.Vector) -> bool:
        return _vanishes((a - b).to_matrix(self.newtonian).applyfunc(self.symbols))

    def add(self, element) -> None:
        self.model = self.model.add(element)

    def body(self, body) -> None:
        if isinstance(body, me.Particle):
            point = self.point(body.point)
            self.add(Particle(point, self.symbols(body.mass)))
            return
        frame, center = self.frame(body.frame), self.point(body.masscenter)
        self.rigid.append(body)
        inertia = body.central_inertia.to_matrix(body.frame).applyfunc(self.symbols)
        self.add(Body(body.name, frame, center, self.symbols(body.mass),
                      sp.ImmutableMatrix(inertia)))

    def gravity(self, acceleration: me.Vector) -> None:
        self.add(Gravity(self.components(acceleration)))

    def load(self, load) -> None:
        if isinstance(load, me.Force):
            point = self.point(load.point)
            self.add(Force(point, self.components(load.force)))
        else:
            frame = self.frame(load.frame)
            self.add(Torque(frame, self.components(load.torque)))


def _position(point: me.Point, fixed: me.Point) -> me.Vector:
    try:
        return point.pos_from(fixed)
    except ValueError:
        raise _refuse(f"point {point.name} has no position from the fixed point "
                      f"{fixed.name} (sympy knows only its velocity)",
                      hint="locate it from the fixed point (set_pos / locatenew)") from None


def _vanishes(matrix, samples: int = 3) -> bool:
    """Zero at random signed states (every symbol and function of time a number)."""
    frozen, _ = freeze(sp.ImmutableMatrix(matrix))
    symbols = sorted(frozen.free_symbols, key=str)
    rng = np.random.default_rng(0)
    for _ in range(samples):
        values = {s: rng.uniform(-1.5, 1.5) for s in symbols}
        if np.abs(np.array(frozen.evalf(subs=values).tolist(), dtype=complex)).max(
                initial=0.0) > 1e-9:
            return False
    return True


def _parts(source):
    """``(frame, fixed point, q, u, kdes, bodies, loads, holonomic, nonholonomic)``."""
    if isinstance(source, me.System):
        if len(source.u_aux):
            raise _refuse("auxiliary speeds (u_aux)")
        loads = list(source.loads) + [load for actuator in source.actuators
                                      for load in actuator.to_loads()]
        return (source.frame, source.fixed_point, list(source.q), list(source.u),
                list(source.kdes), list(source.bodies), loads,
                list(source.holonomic_constraints), list(source.nonholonomic_constraints))
    if isinstance(source, me.KanesMethod):
        if source.bodies is None:
            raise _refuse("a KanesMethod without bodies", hint="call kanes_equations first")
        fixed = _fixed_point(source.bodies, source._inertial)
        kdes = [k - v for k, v in source.kindiffdict().items()]
        loads = [me.Force(*load) if isinstance(load[0], me.Point) else me.Torque(*load)
                 for load in source.loads or ()]
        nonholonomic = list(source._k_nh * source.u + source._f_nh) if len(source._f_nh) \
            else []
        return (source._inertial, fixed, list(source.q), list(source.u), kdes,
                list(source.bodies), loads, list(source._f_h), nonholonomic)
    raise ModelError(Diagnostic(f"cannot build a model from a {type(source).__name__}",
                                expected="a sympy.physics.mechanics System or KanesMethod"))


def _fixed_point(bodies, frame) -> me.Point:
    """The point whose velocity in ``frame`` is set to zero, among those the bodies'
    points are located from."""
    seen, todo = set(), [b.masscenter if isinstance(b, me.RigidBody) else b.point
                         for b in bodies]
    while todo:
        point = todo.pop()
        if point in seen:
            continue
        seen.add(point)
        if point._vel_dict.get(frame) == me.Vector(0):
            return point
        todo.extend(point._pos_dict)
    raise _refuse("a KanesMethod whose bodies are located from no fixed point",
                  hint="set_vel(N, 0) on the point they are located from, or pass a System")


def _field(load, centre: me.Point, mass, frame: me.ReferenceFrame) -> tuple | None:
    """The components of ``load / mass`` when ``load`` is a nonzero constant force at
    ``centre`` (free of time and the motion), else ``None``."""
    if not isinstance(load, me.Force) or load.point != centre or load.force == 0 or mass == 0:
        return None
    field = tuple(sp.simplify(c / mass) for c in load.force.to_matrix(frame))
    varying = any(_time_functions(c) or t in c.free_symbols for c in field)
    return None if varying else field


def _uniform_gravity(bodies, loads, frame: me.ReferenceFrame) -> tuple:
    """``(acceleration, other loads)``: the constant acceleration ``g`` of a force ``m g``
    at every mass's centre (as ``apply_uniform_gravity`` adds them) and the loads without
    those forces; ``(None, loads)`` when there is no such field."""
    centres = [(b.masscenter if isinstance(b, me.RigidBody) else b.point, b.mass)
               for b in bodies]
    fields = [[_field(load, centre, mass, frame) for load in loads] for centre, mass in centres]
    common = set.intersection(*({f for f in row if f is not None} for row in fields)) \
        if fields else set()
    if not common:
        return None, loads
    field, taken = sorted(common, key=str)[0], set()
    for row in fields:                  # one force for each mass (two may share a centre)
        index = next((i for i, f in enumerate(row) if f == field and i not in taken), None)
        if index is None:
            return None, loads
        taken.add(index)
    acceleration = sum((c * e for c, e in zip(field, (frame.x, frame.y, frame.z))),
                       me.Vector(0))
    return acceleration, [load for i, load in enumerate(loads) if i not in taken]


def from_sympy(source) -> Model:
    """A dynsym model of a sympy ``System`` (or ``KanesMethod``; see the module's text).

    Raises
    ------
    ModelError
        For what dynsym cannot hold, named (see the module's text).
    """
    frame, fixed, q, u, kdes, bodies, loads, holonomic, nonholonomic = _parts(source)
    vectors = [load.force if isinstance(load, me.Force) else load.torque for load in loads]
    expressions = [e for v in vectors if v != 0 for e in v.to_matrix(frame)]
    expressions += [b.mass for b in bodies] + list(holonomic) + list(nonholonomic)
    frames = [load.frame for load in loads if isinstance(load, me.Torque)]
    for b in bodies:
        if isinstance(b, me.RigidBody):
            expressions += list(b.central_inertia.to_matrix(b.frame))
            frames.append(b.frame)
    for used in frames:
        expressions += list(used.dcm(frame)) + list(used.ang_vel_in(frame).to_matrix(used))
    points = [b.masscenter if isinstance(b, me.RigidBody) else b.point for b in bodies]
    points += [load.point for load in loads if isinstance(load, me.Force)]
    for point in points:
        expressions += list(_position(point, fixed).to_matrix(frame))
    symbols = _Symbols(q, u, kdes, expressions)
    builder = _Builder(frame, fixed, symbols)
    for body in bodies:
        builder.body(body)
    acceleration, loads = _uniform_gravity(bodies, loads, frame)
    if acceleration is not None:
        builder.gravity(acceleration)
    for load in loads:
        builder.load(load)
    model = builder.model
    for residual in holonomic:
        model = model.add(Constraint(symbols(residual), "configuration"))
    for residual in nonholonomic:
        model = model.add(Constraint(symbols(residual), "motion"))
    return model.with_eom("kane")


__all__ = ["from_sympy"]
