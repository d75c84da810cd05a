"""Syntax tree to model: resolve names, check every statement, build the frozen model.

Statements are processed in file order; a name must be declared before it is used. Every
problem is collected with its location and all are raised together as one
:class:`~dynsym.errors.ModelError`. A statement that fails marks the name it declares as
broken, so its later uses do not produce a cascade of "unknown name" errors.

Examples
--------
>>> from dynsym.dsl.parser import parse
>>> model = build(parse("frame N\\nframe A = rotate(N, z, 2*t)\\npoint O"))
>>> [f.name for f in model.frames]
['N', 'A']
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from ..errors import Diagnostic, DynsymError, ErrorCollector, ModelError
from ..dsl import nodes as ex
from ..expr.evaluate import BUILTIN_NAMES, Evaluator
from ..queries.table import FUNCTION_TABLE
from ..expr.values import Kind
from ..limits import DEFAULT_LIMITS, Limits
from ..eom import METHODS as EOM_METHODS
from ..kinetics.loads import angle_rate, joint_angvel
from ..expr.simplify import tidy
from ..model.kinetics import (Body, Constraint, Damper, Drag, Force, Gravity, Particle,
                              Potential, Spring, Torque, TorsionSpring)
from ..model.model import (MAX_CHECK_RTOL, Constant, Coordinate, Equation, Find, Frame,
                           GivenFunction, Instant, Model, NamedVector, Point, Solve, Speed)
from ..model.orientation import AxisRotation, compose_angvel, compose_dcm
from ..model.symbols import (broken_sign, constant, coordinate, diff_t, freeze,
                             order_of, t, time_functions, unsigned_products)
from ..dsl import syntax as sx
from .unit_statements import has_units, unit_system
from .frames import FRAME_CONSTRUCTORS
from ..dsl.parser import KEYWORDS

RESERVED = set(BUILTIN_NAMES) | set(FUNCTION_TABLE) | set(FRAME_CONSTRUCTORS) | set(KEYWORDS) | {
    "in", "at", "via", "from", "where", "origin", "speeds", "on"}


def _fail(span, message: str, expected: str | None = None, hint: str | None = None):
    raise ModelError(Diagnostic(message, span, expected=expected, hint=hint))


def _line(span) -> str:
    return f" (line {span.line})" if span is not None else ""


class Builder:
    """Builds a :class:`Model` from statements, one at a time."""

    def __init__(self, source_name: str = "<string>", limits: Limits = DEFAULT_LIMITS,
                 broken=()):
        self.model = Model(source_name=source_name)
        self.limits = limits
        self.errors = ErrorCollector()
        self.broken: set[str] = set(broken)
        self.find_names: dict[str, sx.Ident] = {}
        self.find_count = 0
        self.constraint_hints: dict = {}
        self.units_given = None

    def evaluator(self, compute: bool = True) -> Evaluator:
        return Evaluator(self.model, compute=compute, limits=self.limits,
                         declared_later=self.declared_later, functions=FUNCTION_TABLE)

    # ---- driver -----------------------------------------------------------------------
    def build(self, statements) -> Model:
        self.declared_later = {}
        self.dimensions = None
        if has_units(statements):
            from .dimensions import DimensionCheck      # (a file without units: not loaded)
            self.model = self.model.with_units(unit_system(statements))
            self.dimensions = DimensionCheck(lambda: self.model)
        for statement in reversed(statements):
            for ident in _declared_idents(statement):
                self.declared_later[ident.text] = ident.span
        for statement in statements:
            for ident in _declared_idents(statement):
                if self.declared_later.get(ident.text) is ident.span:
                    del self.declared_later[ident.text]
            handler = getattr(self, "_" + type(statement).__name__)
            declared = _declared_names(statement)
            if _used_names(statement) & self.broken:
                self.broken |= declared
                continue
            try:
                handler(statement)
                if self.dimensions is not None:
                    self.dimensions.statement(statement)
            except DynsymError as exc:
                self.errors.extend(exc)
                self.broken |= declared
            if self.dimensions is not None:
                for diagnostic in self.dimensions.take_errors():
                    self.errors.add(diagnostic)
        if not self.errors:
            self._check_independent()
        self.errors.raise_if_any(ModelError)
        return self.model

    def _check_independent(self) -> None:
        """Refuse constraints that repeat the ones before them (numerically, at a random
        state: cheap, and before any algebra that would fail on them); a vector
        constraint whose components repeat each other is refused once, saying so."""
        if not self.model.constraints:
            return              # (nothing to repeat: the independence check is not loaded)
        from ..kinematics.independence import redundant_constraints
        reported = set()
        for index in redundant_constraints(self.model):
            constraint = self.model.constraints[index]
            before = self.model.constraints[:index]
            if constraint.span in reported:
                continue
            reported.add(constraint.span)
            own = any(c.span == constraint.span for c in before)
            earlier = sorted({c.span.line for c in before
                              if c.span is not None and c.span != constraint.span})
            where = (f" (line{'s' if len(earlier) > 1 else ''} "
                     f"{', '.join(map(str, earlier))})" if earlier else "")
            what = ("this constraint's components are not independent of each other"
                    + (" or of the constraints before it" + where if earlier else "")
                    if own else "this constraint is not independent of the constraints "
                                "before it" + where)
            hint = ("write the components that constrain as scalar constraints, "
                    "constraint dot(..., U) = 0 along each direction U" if own else
                    "remove it, or check that it says what you meant")
            self.errors.add(Diagnostic(
                what + ": the dependent speeds cannot be solved for", constraint.span,
                hint=self.constraint_hints.get(constraint.span, hint)))

    def _claim(self, ident: sx.Ident) -> None:
        name = ident.text
        if name in RESERVED:
            _fail(ident.span, f"'{name}' is a reserved word or built-in name",
                  hint="choose another name")
        existing = self.model.kind_of(name)
        if existing is not None:
            element = self.model._index[name][1]
            article = "an" if existing[0] in "aeiou" else "a"
            _fail(ident.span, f"'{name}' is already declared as {article} {existing}"
                              f"{_line(element.span)}")

    def _add(self, element) -> None:
        self.model = self.model.add(element)

    # ---- declarations -----------------------------------------------------------------
    def _ConstantsDecl(self, st: sx.ConstantsDecl) -> None:
        for item in st.items:
            try:
                self._claim(item.name)
                value = None
                unit = item.unit.text if item.unit is not None else None
                if item.value is not None:
                    value = self.evaluator().scalar(item.value).xreplace(
                        self.model.given_values)
                    if self.dimensions is not None:
                        factor, dimension = self.dimensions.given(
                            item.value, unit, f"the value of {item.name.text}", defines=True)
                        value = value * factor
                        from ..units.registry import NUMBER, unit_text    # (units given)
                        if unit is None and dimension not in (None, NUMBER):
                            unit = unit_text(dimension, self.model.unit_system)
                    if value.has(t) or time_functions(value):
                        _fail(item.value.span, "the value of a constant must not depend on "
                                               "time or on coordinates")
                    relation = broken_sign(constant(item.name.text, item.sign), value)
                    if relation:
                        _fail(item.value.span, f"{item.name.text} is declared {relation} but "
                                               f"its value is {value}")
                self._add(Constant(item.name.text, constant(item.name.text, item.sign),
                                   value, unit, span=item.name.span))
            except DynsymError as exc:
                self.errors.extend(exc)
                self.broken.add(item.name.text)

    def _InputsDecl(self, st: sx.InputsDecl) -> None:
        """New constants, or prescribed functions declared before (``functions F``)."""
        functions = [item for item in st.items
                     if self.model.kind_of(item.name.text) == "function"]
        for item in functions:
            if item.sign or item.value is not None or item.unit is not None:
                self.errors.add(Diagnostic(
                    f"{item.name.text} is a prescribed function: an input names it alone",
                    item.name.span, hint=f"write inputs {item.name.text}; its value at the "
                                         "operating point is given at the instant"))
        self._ConstantsDecl(replace(st, items=tuple(i for i in st.items if i not in functions)))
        self.model = self.model.with_inputs(tuple(item.name.text for item in st.items
                                                  if item.name.text not in self.broken))

    def _time_functions(self, st, cls, signs=()) -> None:
        count = len(st.names)
        for ident, sign, unit in zip(st.names, signs or (None,) * count,
                                     st.units or (None,) * count):
            try:
                self._claim(ident)
                self._add(cls(ident.text, coordinate(ident.text, sign),
                              unit.text if unit is not None else None, span=ident.span))
            except DynsymError as exc:
                self.errors.extend(exc)
                self.broken.add(ident.text)

    def _CoordinatesDecl(self, st: sx.CoordinatesDecl) -> None:
        self._time_functions(st, Coordinate, st.signs)

    def _FunctionsDecl(self, st: sx.FunctionsDecl) -> None:
        self._time_functions(st, GivenFunction)

    def _FrameDecl(self, st: sx.FrameDecl) -> None:
        self._claim(st.name)
        origin = None
        if st.origin is not None:
            if self.model.kind_of(st.origin.text) != "point":
                _fail(st.origin.span, f"unknown point '{st.origin.text}'",
                      expected="a point declared before this frame")
            origin = st.origin.text
        if st.definition is None:
            if self.model.frames:
                _fail(st.name.span, f"frame {st.name.text} needs an orientation",
                      hint=f"only the first (Newtonian) frame stands alone; write e.g. "
                           f"frame {st.name.text} = rotate({self.model.frames[0].name}, z, "
                           "angle)")
            self._add(Frame(st.name.text, origin=origin, kind="newtonian", span=st.name.span))
            return
        if not self.model.frames:
            _fail(st.definition.span, "the first frame is the Newtonian frame; declare it "
                                      "alone: frame " + st.name.text)
        call = st.definition
        if not isinstance(call, ex.Call) or call.func not in FRAME_CONSTRUCTORS:
            _fail(call.span, "this is not a frame definition",
                  expected="one of " + ", ".join(f"{c}(...)" for c in FRAME_CONSTRUCTORS))
        spec = FRAME_CONSTRUCTORS[call.func](self.evaluator(), call, st.name.text)
        speeds, kinematics = self._frame_speeds(st, spec) if st.speeds else ((), ())
        self._add(Frame(st.name.text, spec.parent, spec.steps, origin, spec.kind,
                        spec.aliases, speeds, kinematics, span=st.name.span))

    def _frame_speeds(self, st: sx.FrameDecl, spec):
        """Generalized speeds for a frame. Three speeds are the components of its angular
        velocity relative to the Newtonian frame, in its own basis (Kane's usual choice:
        the partial angular velocities are then the unit vectors); one speed, for a
        rotation about one axis, is the component of that angular velocity along the axis.
        The rates of the frame's angles follow (kinematic equations ``q' = W(q) w``)."""
        count = len(st.speeds)
        relative = compose_angvel(spec.steps, diff_t)
        k = self.model.kinematics
        carried = sp.Matrix(compose_dcm(spec.steps)) * sp.Matrix(
            k.express(k.angvel(spec.parent, self.model.newtonian.name), spec.parent))
        absolute = [r + c for r, c in zip(relative, carried)]
        coordinates = set(self.model.generalized_coordinates)
        rates = sorted({d for c in relative for d in time_functions(c)
                        if order_of(d) == 1 and d.expr in coordinates}, key=str)
        if len(rates) != count:
            _fail(st.speeds[0].span, f"frame {st.name.text} turns with {len(rates)} coordinate "
                                     f"rates but {count} speeds are given",
                  expected=f"{len(rates)} speed names")
        governed = [r for r in rates if r in self.model.kinematic_equations]
        if governed:
            _fail(st.speeds[0].span, f"the rate of {governed[0].expr.func} already follows "
                                     "from other speeds")
        if count == 3:
            equations = absolute
        elif count == 1 and len(spec.steps) == 1 and isinstance(spec.steps[0], AxisRotation):
            axis = spec.steps[0].axis
            equations = [sum((sp.sympify(a) * w for a, w in zip(axis, absolute)), sp.Integer(0))]
        else:
            _fail(st.speeds[0].span, "give three speeds (the angular velocity's components "
                                     "in the frame) or one for a rotation about one axis")
        functions = []
        for ident in st.speeds:
            self._claim(ident)
            function = coordinate(ident.text)
            self._add(Speed(ident.text, function, st.name.text, span=ident.span))
            functions.append(function)
        # the equations are linear in the rates: Y q' + b = w, so q' = Y^-1 (w - b)
        Y = sp.Matrix(equations).jacobian(rates)
        b = sp.Matrix(equations).xreplace({r: 0 for r in rates})
        determinant = sp.trigsimp(Y.det())
        if determinant == 0:
            _fail(st.speeds[0].span, "the speeds do not determine the rates of the angles "
                                     "(a singular orientation)")
        inverse = Y.adjugate().applyfunc(sp.trigsimp) / determinant
        solution = inverse * (sp.Matrix(functions) - b)
        kinematics = tuple(zip(rates, solution))
        return (tuple(functions) if count == 3 else ()), kinematics

    def _PointDecl(self, st: sx.PointDecl) -> None:
        self._claim(st.name)
        if not self.model.frames:
            _fail(st.name.span, "declare the Newtonian frame before the first point",
                  hint="the first point is fixed at the Newtonian frame's origin: frame N")
        if st.definition is None:
            if self.model.points:
                _fail(st.name.span, f"point {st.name.text} needs a position",
                      hint=f"only the first point (the origin) stands alone; write e.g. "
                           f"point {st.name.text} = {self.model.points[0].name} + a*N.x")
            self._add(Point(st.name.text, span=st.name.span))
            return
        if not self.model.points:
            _fail(st.definition.span, "the first point is the origin of the Newtonian frame; "
                                      "declare it alone: point " + st.name.text)
        value = self.evaluator().evaluate(st.definition)
        if value.kind is Kind.POINT:
            self._add(Point(st.name.text, value.data, span=st.name.span))
        elif value.kind is Kind.LOCATION:
            self._add(Point(st.name.text, value.data.point, value.data.offset,
                            span=st.name.span))
        else:
            _fail(st.definition.span, f"a point's position is {value.kind.value} here",
                  expected="another point plus a vector, e.g. O + a*N.x")

    def _VectorDecl(self, st: sx.VectorDecl) -> None:
        self._claim(st.name)
        value = self.evaluator().vector(st.definition)
        self._add(NamedVector(st.name.text, value, span=st.name.span))

    def _InstantDecl(self, st: sx.InstantDecl) -> None:
        self._claim(st.name)
        values = self._assignments(st.assignments)
        self._add(Instant(st.name.text, values, span=st.name.span))

    # ---- masses, loads, constraints ----------------------------------------------------
    def _unknown(self, ident: sx.Ident, wanted: str) -> str:
        """``unknown point 'Q'``, or ``'A' is a frame, not a point`` for a name declared as
        something else (whose hint 'did you mean' named the name itself)."""
        kind = self.model.kind_of(ident.text)
        return (f"'{ident.text}' is a {kind}, not a {wanted}" if kind
                else f"unknown {wanted} '{ident.text}'")

    def _point_name(self, ident: sx.Ident, role: str) -> str:
        if self.model.kind_of(ident.text) != "point":
            _fail(ident.span, self._unknown(ident, "point"),
                  expected=f"a declared point for {role}: "
                           + (", ".join(p.name for p in self.model.points) or "none yet"),
                  hint=None if self.model.kind_of(ident.text)
                  else self.evaluator()._suggest(ident.text))
        return ident.text

    def _frame_of(self, ident: sx.Ident, role: str) -> str:
        """A body's frame, or a frame, named by ``ident``."""
        kind = self.model.kind_of(ident.text)
        if kind == "body":
            return self.model.body(ident.text).frame
        if kind == "frame":
            return ident.text
        _fail(ident.span, self._unknown(ident, "body or frame"),
              expected=f"a declared body or frame for {role}")

    def _ParticleDecl(self, st: sx.ParticleDecl) -> None:
        point = self._point_name(st.point, "the particle")
        if self.model.particle_at(point) is not None:
            _fail(st.point.span, f"point {point} already carries a particle")
        mass = self._not_negative(st.mass, "the mass")
        self._add(Particle(point, mass, span=st.point.span))

    def _BodyDecl(self, st: sx.BodyDecl) -> None:
        self._claim(st.name)
        fields: dict[str, list] = {}
        key = None
        for item_key, node in st.items:
            if item_key is None and key != "inertia":
                _fail(node.span, "a value without a name",
                      expected="frame F, center P, mass m, inertia ...")
            if item_key is not None:
                if item_key in fields:
                    _fail(node.span, f"the body's {item_key} is given twice")
                key = item_key
                fields[key] = []
            fields[key].append(node)
        missing = [k for k in ("frame", "center", "mass", "inertia") if k not in fields]
        if missing:
            _fail(st.name.span, f"body {st.name.text} needs its " + ", ".join(missing),
                  expected="body NAME: frame F, center P, mass m, inertia I1, I2, I3")
        ev = self.evaluator()
        frame = ev.expect(fields["frame"][0], Kind.FRAME, "the body's frame").data
        center = ev.expect(fields["center"][0], Kind.POINT, "the mass centre").data
        mass = self._not_negative(fields["mass"][0], "the mass")
        inertia = self._inertia(fields["inertia"], mass, st.name.span)
        self._add(Body(st.name.text, frame, center, mass, sp.ImmutableMatrix(inertia),
                       span=st.name.span))

    def _not_negative(self, node: ex.Node, role: str) -> sp.Expr:
        """The value of ``node``, refused when it is negative with the constants' given
        values put in (``constants m = -1`` used as a mass)."""
        value = self.evaluator().scalar(node)
        given = value.xreplace(self.model.given_values)
        if given.is_negative:
            values = [f"{c.name} = {c.value}" + (f" on line {c.span.line}" if c.span else "")
                      for c in self.model.constants
                      if c.value is not None and value.has(c.symbol)]
            _fail(node.span, f"{role} {ex.unparse(node)} is negative"
                             + (f" ({', '.join(values)})" if values else ""),
                  hint="a mass, a moment of inertia or a length is not negative")
        return value

    def _inertia(self, nodes, mass, span) -> sp.Matrix:
        """Three principal moments, six values (moments then products), or a shape."""
        # the shapes' table loads with the first body (a model of particles: not at all)
        from ..kinetics.inertia import AXIS_INDEX, SHAPES, tensor as inertia_tensor
        first = nodes[0]
        if isinstance(first, ex.Call) and first.func not in FUNCTION_TABLE:
            if first.func not in SHAPES:
                _fail(first.span, f"unknown shape '{first.func}'",
                      expected="one of " + ", ".join(SHAPES))
            if len(nodes) > 1:
                _fail(nodes[1].span, "a shape gives the whole inertia tensor",
                      hint=f"drop the values after {first.func}(...)")
        if len(nodes) == 1 and isinstance(nodes[0], ex.Call) and nodes[0].func in SHAPES:
            call = nodes[0]
            shape = SHAPES[call.func]
            args = list(call.args)
            axis = None
            if shape.axis and len(args) == len(shape.dims) + 1 and \
                    isinstance(args[-1], ex.Name) and args[-1].ident in AXIS_INDEX:
                axis = args.pop().ident
            if len(args) != len(shape.dims):
                _fail(call.span, f"{shape.name} takes {', '.join(shape.dims)}"
                                 + (" and optionally an axis x, y or z" if shape.axis else ""),
                      hint=shape.doc)
            dims = [self._not_negative(a, f"{shape.name}'s {dim} =")
                    for a, dim in zip(args, shape.dims)]
            return shape.tensor(mass, dims, axis)
        values = [self.evaluator().scalar(n) for n in nodes]
        if len(values) not in (3, 6):
            _fail(nodes[0].span, f"the inertia has {len(values)} values",
                  expected="three principal moments I1, I2, I3, or six values Ixx, Iyy, Izz, "
                           "Ixy, Iyz, Izx, or a shape: " + ", ".join(SHAPES))
        matrix = inertia_tensor(*values).xreplace(self.model.given_values)
        if all(v.is_number for v in matrix):
            eigen = sorted(float(sp.re(sp.N(e))) for e in matrix.eigenvals(multiple=True))
            if eigen[0] < -1e-12:
                _fail(nodes[0].span, "the inertia tensor is not positive semi-definite",
                      hint="check the signs: products of inertia are integrals of x*y dm")
            if eigen[0] + eigen[1] < eigen[2] * (1 - 1e-12) - 1e-12:
                _fail(nodes[0].span, "no body has these moments of inertia: the two smaller "
                                     "principal moments must add up to at least the largest")
        return inertia_tensor(*values)

    def _GravityDecl(self, st: sx.GravityDecl) -> None:
        if any(isinstance(load, Gravity) for load in self.model.loads):
            _fail(st.span, "gravity is already given")
        self._add(Gravity(self.evaluator().vector(st.vector), span=st.span))

    def _LoadDecl(self, st: sx.LoadDecl) -> None:
        vector = self.evaluator().vector(st.vector).applyfunc(unsigned_products)
        if st.kind == "force":
            point = self._point_name(st.target, "the force")
            reaction = self._point_name(st.reaction, "the reaction") if st.reaction else None
            self._add(Force(point, vector, reaction, span=st.span))
        else:
            frame = self._frame_of(st.target, "the torque")
            reaction = self._frame_of(st.reaction, "the reaction") if st.reaction else None
            self._add(Torque(frame, vector, reaction, span=st.span))

    def _ElementDecl(self, st: sx.ElementDecl) -> None:
        usage = {"spring": ("spring P, Q: stiffness[, natural length]", 1, 2),
                 "damper": ("damper P, Q: coefficient", 1, 1),
                 "torsion_spring": ("torsion_spring B, A: stiffness, angle[, neutral angle]",
                                    2, 3),
                 "drag": ("drag P: linear coefficient[, quadratic coefficient]", 1, 2)}
        text, low, high = usage[st.kind]
        if not low <= len(st.values) <= high:
            where = st.values[high].span if len(st.values) > high else st.span
            _fail(where, f"{st.kind} takes {low}" + (f" to {high}" if high > low else "")
                           + " values", expected=text)
        values = [self.evaluator().scalar(v) for v in st.values]
        if st.kind == "torsion_spring":
            frame = self._frame_of(st.first, "the torsion spring")
            reference = self._frame_of(st.second, "the torsion spring")
            angle = values[1]
            coordinates = {c.function for c in self.model.coordinates}
            if (not time_functions(angle) & coordinates or time_functions(angle) - coordinates
                    or angle_rate(angle) is None):
                _fail(st.values[1].span, "the angle of a torsion spring is a coordinate or "
                                         "an expression of coordinates",
                      hint="name the coordinate of the rotation, e.g. theta, or the twist "
                           "between two bodies, e.g. q2 - q1")
            if not joint_angle(self.model, frame, reference, angle):
                text = ex.unparse(st.values[1])
                rate = f"{text}'" if isinstance(st.values[1], ex.Name) else f"({text})'"
                _fail(st.values[1].span, f"{text} is not the angle of "
                                         f"{frame} relative to {reference}",
                      hint=f"the spring needs angvel({frame}, {reference}) = "
                           f"{rate} times a unit vector fixed in {reference}")
            self._add(TorsionSpring(frame, reference, values[0], angle,
                                    *values[2:], span=st.span))
            return
        first = self._point_name(st.first, f"the {st.kind}")
        if st.kind == "drag":
            self._add(Drag(first, *values, span=st.span))
            return
        second = self._point_name(st.second, f"the {st.kind}")
        k = self.model.kinematics
        if all(tidy(c) == 0 for c in k.express(k.pos(first, second), self.model.newtonian.name)):
            _fail(st.second.span, f"the {st.kind}'s ends {first} and {second} are one point: "
                                  "it has no line to act along",
                  expected="two points apart")
        element = Spring if st.kind == "spring" else Damper
        self._add(element(first, second, *values, span=st.span))

    def _PotentialDecl(self, st: sx.PotentialDecl) -> None:
        self._add(Potential(self.evaluator().scalar(st.expr), span=st.span))

    def _ConstraintDecl(self, st: sx.ConstraintDecl) -> None:
        for rel in st.relations:
            equation = self._relation(rel, equation=True)
            left, right = self.evaluator().sides(equation.left, equation.right)
            if left.kind is Kind.VECTOR:
                k = self.model.kinematics
                residuals = k.express(left.data - right.data, self.model.newtonian.name)
            else:
                residuals = (left.data - right.data,)
            for residual in residuals:
                if residual == 0:
                    continue
                self._add(Constraint(residual, constraint_kind(residual, rel.span),
                                     span=rel.span))

    def _RollsDecl(self, st: sx.RollsDecl) -> None:
        """Two motion constraints: the wheel's point at the contact has no velocity
        relative to the ground along the ground frame's x and y (its z is the normal).

        A component that vanishes for every state while the normal one does too is
        dropped: the motion is planar and that axis is the plane's normal (a wheel rolling
        in the ground's x-y plane with y up), so it constrains nothing. A tangent
        component that vanishes while the normal one does not says that the ground's z is
        not its normal: refused, with the constraints to write instead. Two components
        that are one constraint (the contact's velocity has one direction in the plane, a
        cone rolling about its fixed apex) are refused too, with the one to write."""
        frame = self._frame_of(st.wheel, "the rolling wheel")
        self._frame_name(st.ground, "the ground")
        self._point_name(st.contact, "the contact")
        if self.model.kind_of(st.wheel.text) != "body" and \
                self.model.body_with_frame(frame) is None:
            origin = self.model.origin_of(frame)
            self.constraint_hints[st.span] = (
                f"the wheel's point at {st.contact.text} is taken as the point of {frame} "
                f"that moves with {frame}'s origin {origin}; roll a body (its mass centre "
                f"is used) or give {frame} the wheel's centre as origin: "
                f"frame {frame} = ... origin CENTRE")
        ev = self.evaluator()
        wheel, ground, contact = (ex.Name(i.text, span=i.span)
                                  for i in (st.wheel, st.ground, st.contact))
        velocity = ex.Call("vel", (contact, ground, wheel), span=st.span)
        from ..kinematics.independence import rank, vanishes
        def along(axis: str):
            return ev.scalar(ex.Call("dot", (velocity, ex.Attr(
                st.ground.text, axis, span=st.ground.span)), span=st.span))

        residuals = {axis: along(axis) for axis in "xy"}
        vanishing = [axis for axis in "xy" if vanishes(self.model, residuals[axis])]
        if vanishing and not vanishes(self.model, along("z")):
            axis = vanishing[0]
            _fail(st.span, f"the velocity of the wheel's point at {st.contact.text} along "
                           f"{st.ground.text}.{axis} is zero for every state, and along "
                           f"{st.ground.text}.z it is not: rolls takes {st.ground.text}.z "
                           f"as the ground's normal",
                  hint=f"if {st.ground.text}.{axis} is the normal, write the no-slip "
                       f"constraints along the other two axes, e.g. constraint "
                       f"dot(vel({st.contact.text}, {st.ground.text}, {st.wheel.text}), "
                       f"{st.ground.text}.x) = 0")
        kept = [Constraint(residuals[axis], constraint_kind(residuals[axis], st.span),
                           span=st.span) for axis in "xy" if axis not in vanishing]
        if len(kept) == 2 and rank(self.model, kept) < 2:
            # a wheel turning about the ground's z alone moves in its x-y plane, and the
            # contact's normal lies in it: a wheel on a curved track, not a cone's apex
            k = self.model.kinematics
            spin = k.express(k.angvel(frame, st.ground.text), st.ground.text)
            example = (f"the motion is in the {st.ground.text}.x-{st.ground.text}.y plane "
                       f"and the contact's normal lies in it, a wheel rolling on a cylinder "
                       f"or in a ring, while rolls takes {st.ground.text}.z as the normal"
                       if all(vanishes(self.model, w) for w in spin[:2])
                       else "a cone rolling about its fixed apex")
            _fail(st.span, f"the no-slip constraints along {st.ground.text}.x and "
                           f"{st.ground.text}.y are not independent: the velocity of the "
                           f"wheel's point at {st.contact.text} in their plane has one "
                           f"direction for every state ({example})",
                  hint=self.constraint_hints.get(
                      st.span, f"write the one constraint, along the direction the contact "
                               f"could slip in: constraint dot(vel({st.contact.text}, "
                               f"{st.ground.text}, {st.wheel.text}), U) = 0 with U a frame's "
                               f"unit vector along it"))
        for constraint in kept:
            self._add(constraint)

    def _EomDecl(self, st: sx.EomDecl) -> None:
        if st.method.text not in EOM_METHODS:
            _fail(st.method.span, f"unknown method '{st.method.text}'",
                  expected="one of " + ", ".join(EOM_METHODS))
        if self.model.eom_method is not None:
            _fail(st.span, "the equations of motion are already requested",
                  hint="one eom line per problem; compare methods with --method")
        self.model = self.model.with_eom(st.method.text, st.span)

    def _CheckDecl(self, st: sx.CheckDecl) -> None:
        if st.setting.text != "rtol":
            _fail(st.setting.span, f"unknown check setting '{st.setting.text}'",
                  expected="rtol (the relative tolerance of numeric comparisons)")
        if self.model.check_rtol is not None:
            _fail(st.span, "the check tolerance is already given")
        value = self.evaluator().scalar(st.value)
        if not value.is_number or not value.is_real or not 0 <= value <= MAX_CHECK_RTOL:
            _fail(st.value.span, f"check rtol must be a number from 0 to {MAX_CHECK_RTOL}",
                  hint="write check rtol = 1e-6")
        self.model = self.model.with_check_rtol(float(value))

    def _UnitsDecl(self, st: sx.UnitsDecl) -> None:
        from ..units.registry import SYSTEMS        # (the registry loads with a unit given)
        if st.system.text not in SYSTEMS:
            _fail(st.system.span, f"unknown system of units '{st.system.text}'",
                  expected="one of " + ", ".join(SYSTEMS))
        if self.units_given is not None:
            _fail(st.span, f"the system of units is already given (line "
                           f"{self.units_given.line})")
        self.units_given = st.span

    def _InitialDecl(self, st: sx.InitialDecl) -> None:
        if self.model.initial is not None:
            _fail(st.span, "the initial state is already given")
        values = self._assignments(st.assignments)
        speeds = {self.model.time_function(s.name) for s in self.model.speeds}
        for (target, _), a in zip(values, st.assignments):
            if target == t or not (target in self.model.generalized_coordinates
                                   or target in speeds
                                   or order_of(target) == 1
                                   and target.expr in self.model.generalized_coordinates):
                _fail(a.target.span, f"{ex.unparse(a.target)} is not a state variable",
                      expected="a coordinate, its rate or a speed (initial values are at "
                               "t = 0)")
        self.model = self.model.with_initial(Instant("initial", values, span=st.span))

    def _ImpactDecl(self, st: sx.ImpactDecl) -> None:
        # the impact's closed form (and its traces) loads with the first impact declared
        from ..closedform.impact import Impact
        self._claim(st.name)
        before = self._instant_name(st.before)
        first, second = (self._point_name(p, "the impact") for p in (st.first, st.second))
        restitution = sp.Integer(0) if st.restitution is None else \
            self.evaluator().scalar(st.restitution)
        normal = self.evaluator().vector(st.normal) if st.normal is not None else None
        self._add(Instant(st.name.text, self.model.instant(before).values, span=st.name.span))
        self.model = self.model.ask(Impact(st.name.text, before, first, second, restitution,
                                           normal, span=st.span))

    # ---- values at an instant -----------------------------------------------------------
    def _target(self, node: ex.Node) -> sp.Expr:
        """What an assignment assigns: a constant, a coordinate, a derivative, or t."""
        if isinstance(node, ex.Name) and node.ident == "t":
            return t
        kind = self.model.kind_of(node.ident)
        if kind is None:
            self.evaluator(False).evaluate(node)          # raises "unknown name" with a hint
        if isinstance(node, ex.Primed):
            return self.evaluator().scalar(node)
        if kind == "constant":
            return self.model.constant(node.ident).symbol
        if kind in ("coordinate", "function", "speed"):
            return self.model.time_function(node.ident)
        _fail(node.span, f"'{node.ident}' is a {kind}; it cannot be given a value",
              expected="a constant, a coordinate (with primes for its rates) or t")

    def _assignments(self, assignments) -> tuple:
        values, seen, signs = {}, {}, []
        for a in assignments:
            target = self._target(a.target)
            if target in seen:
                _fail(a.target.span, f"{ex.unparse(a.target)} is assigned twice (first on "
                                     f"line {seen[target].line}, column {seen[target].column})")
            seen[target] = a.target.span
            values[target] = self.evaluator().scalar(a.value)
            if self.dimensions is not None:
                values[target] *= self.dimensions.given(
                    a.value, self.dimensions.target_unit(a.target),
                    f"the value of {ex.unparse(a.target)}")[0]
            relation = broken_sign(target, values[target].xreplace(self.model.given_values))
            if relation:
                signs.append(Diagnostic(f"{ex.unparse(a.target)} is declared {relation} but "
                                        f"is given {values[target]}", a.value.span))
        if signs:
            raise ModelError(signs)
        return tuple(values.items())

    # ---- queries ------------------------------------------------------------------------
    def _frame_name(self, ident: sx.Ident, role: str) -> str:
        if self.model.kind_of(ident.text) != "frame":
            _fail(ident.span, f"unknown frame '{ident.text}'", expected=f"a declared frame "
                  f"for {role}: " + ", ".join(f.name for f in self.model.frames))
        return ident.text

    def _FindStmt(self, st: sx.FindStmt) -> None:
        self.find_count += 1
        if st.name is not None:
            if st.name.text in self.find_names:
                first = self.find_names[st.name.text]
                _fail(st.name.span, f"a result named '{st.name.text}' is already found"
                                    f"{_line(first.span)}")
            self.find_names[st.name.text] = st.name
        kind = self.evaluator(compute=False).evaluate(st.expr).kind
        if kind not in (Kind.SCALAR, Kind.VECTOR, Kind.MATRIX):
            _fail(st.expr.span, f"this is {kind.value}",
                  expected="a scalar, a vector or a matrix")
        frame = None
        if st.frame is not None:
            if kind is not Kind.VECTOR:
                _fail(st.frame.span, f"{kind.value} has no components in a basis",
                      hint=f"drop 'in {st.frame.text}'")
            frame = self._frame_name(st.frame, "the basis of the result")
        via = origin = None
        if st.via is not None:
            if not (isinstance(st.expr, ex.Call) and st.expr.func in ("vel", "acc")):
                _fail(st.via.span, "'via' decomposes a velocity or an acceleration",
                      expected="find vel(P, A) via B or find acc(P, A) via B")
            via = self._frame_name(st.via, "the moving frame")
            if st.via_origin is not None:
                if self.model.kind_of(st.via_origin.text) != "point":
                    _fail(st.via_origin.span, f"unknown point '{st.via_origin.text}'",
                          expected="the moving frame's origin, a declared point")
                origin = st.via_origin.text
        instant, inline = self._at_clause(st.at)
        unit = self.dimensions.unit_text(st.expr) if self.dimensions is not None else None
        self.model = self.model.ask(Find(
            self.find_count, st.expr, st.name.text if st.name else None, frame, via, origin,
            instant, Instant(None, inline), unit, span=st.span))

    def _instant_name(self, ident: sx.Ident) -> str:
        if self.model.kind_of(ident.text) != "instant":
            _fail(ident.span, f"unknown instant '{ident.text}'",
                  expected="an instant declared before: instant NAME: q = value, ...")
        return ident.text

    def _at_clause(self, items) -> tuple:
        refs = [i for i in items if isinstance(i, sx.InstantRef)]
        if len(refs) > 1:
            _fail(refs[1].name.span, "an 'at' clause names at most one instant")
        if refs and items[0] is not refs[0]:
            _fail(refs[0].name.span, "name the instant first: at I, q = value")
        instant = self._instant_name(refs[0].name) if refs else None
        return instant, self._assignments([i for i in items if isinstance(i, sx.Assignment)])

    def _SolveStmt(self, st: sx.SolveStmt) -> None:
        unknowns, seen = [], set()
        for node in st.unknowns:
            target = self._target(node)
            if target in seen:
                _fail(node.span, f"{ex.unparse(node)} is listed twice")
            seen.add(target)
            unknowns.append(target)
        instant = self._instant_name(st.instant)
        given = dict(self.model.instant(instant).values)
        for node, target in zip(st.unknowns, unknowns):
            if target in given:
                _fail(node.span, f"{ex.unparse(node)} already has a value in instant "
                                 f"{instant}", hint="an unknown must not be given a value")
        equations = tuple(self._relation(r, equation=True) for r in st.equations)
        conditions = tuple(self._relation(r, equation=False) for r in st.conditions)
        self.model = self.model.ask(Solve(tuple(unknowns), instant, equations, conditions,
                                          span=st.span))

    def _relation(self, rel: sx.Relation, equation: bool) -> Equation:
        if equation and rel.op != "=":
            _fail(rel.span, f"an equation uses '=', not '{rel.op}'",
                  hint="put inequalities that pick a root after 'where'")
        if not equation and rel.op not in ("<", ">", "<=", ">=", "!="):
            _fail(rel.span, "a 'where' condition is an inequality",
                  expected="'<', '>', '<=', '>=' or '!='")
        left, right = (v.kind for v in self.evaluator(compute=False).sides(rel.left, rel.right))
        allowed = (Kind.SCALAR, Kind.VECTOR) if equation else (Kind.SCALAR,)
        if left is not right or left not in allowed:
            _fail(rel.span, f"the two sides are {left.value} and {right.value}",
                  expected="two scalars" + (" or two vectors" if equation else ""))
        return Equation(rel.op, rel.left, rel.right, span=rel.span)


def joint_angle(model: Model, frame: str, reference: str, angle) -> bool:
    """True when ``w_frame/reference = angle' * axis`` with a unit axis fixed in
    ``reference``."""
    k = model.kinematics
    w = k.express(joint_angvel(model, frame, reference), reference)
    rate = diff_t(angle)
    along, coefficient = angle_rate(angle)
    axis = [tidy(sp.diff(c, along) / coefficient) for c in w]
    return tidy(sum(a**2 for a in axis) - 1) == 0 and all(
        tidy(c - rate * a) == 0 and not time_functions(a) and not a.has(t)
        for c, a in zip(w, axis))


def constraint_kind(residual, span) -> str:
    """``"configuration"`` without rates; ``"motion"`` when linear in the rates."""
    rates = [f for f in time_functions(residual) if order_of(f) >= 1]
    if not rates:
        return "configuration"
    frozen, back = freeze(residual)
    symbols = [s for s in frozen.free_symbols if s in back and order_of(back[s]) >= 1]
    if any(order_of(back[s]) > 1 for s in symbols) or any(
            sp.diff(frozen, a, b) != 0 for a in symbols for b in symbols):
        _fail(span, "a motion constraint must be linear in the rates (no accelerations)")
    return "motion"


def _declared_idents(st: sx.Statement) -> list:
    if isinstance(st, sx.ConstantsDecl):
        return [i.name for i in st.items]
    if isinstance(st, (sx.CoordinatesDecl, sx.FunctionsDecl)):
        return list(st.names)
    if isinstance(st, sx.FindStmt):
        return []
    name = getattr(st, "name", None)
    return [name] if isinstance(name, sx.Ident) else []


def _declared_names(st: sx.Statement) -> set:
    return {ident.text for ident in _declared_idents(st)}


def _used_names(st: sx.Statement) -> set:
    """Every identifier an expression of the statement refers to."""
    roots = []
    for value in vars(st).values():
        items = value if isinstance(value, tuple) else (value,)
        for item in items:
            if isinstance(item, ex.Node):
                roots.append(item)
            elif isinstance(item, sx.ConstantItem) and item.value is not None:
                roots.append(item.value)
            elif isinstance(item, (sx.Assignment,)):
                roots.extend((item.target, item.value))
            elif isinstance(item, sx.Relation):
                roots.extend((item.left, item.right))
            elif isinstance(item, sx.Ident) and item is not getattr(st, "name", None):
                roots.append(ex.Name(item.text))
            elif isinstance(item, sx.InstantRef):
                roots.append(ex.Name(item.name.text))
    names = set()
    for root in roots:
        for node in ex.walk(root):
            if isinstance(node, (ex.Name, ex.Primed)):
                names.add(node.ident)
            elif isinstance(node, ex.Attr):
                names.add(node.frame)
    return names


def build(statements, source_name: str = "<string>", limits: Limits = DEFAULT_LIMITS,
          broken=()) -> Model:
    """Build the model of parsed statements.

    ``broken`` names are those of statements that failed to parse: statements using them
    are skipped silently.

    Raises
    ------
    ModelError
        With every problem found, each with its location.
    """
    return Builder(source_name, limits, broken).build(statements)
