"""The dimension check of a file that gives units: each statement's values against what
its role needs (a spring's stiffness a force per length, a torque a moment, a point's
position a length), every mismatch at its line and column.

A file without units is not checked. In a file with units, a constant, coordinate or
function declared without one is a number (an angle in radians, a ratio); a plain number
given to a name (``l [ft] = 3``, ``initial x = 1``) is in that name's unit.

Examples
--------
>>> from dynsym.dsl.parser import parse
>>> from dynsym.build.builder import build
>>> build(parse('''constants k [N], m [kg]
... coordinates x [m]
... frame N
... point O
... point P = O + x*N.x
... particle P, mass m
... spring O, P: k'''))
Traceback (most recent call last):
...
dynsym.errors.ModelError: <string>:7:14: error: k has the dimension of a force (N); expected a stiffness (N/m) for the spring's stiffness
    spring O, P: k
                 ^
"""

from __future__ import annotations

import sympy as sp

from ..dsl import nodes as ex
from ..expr.dimensions import Dimensions, is_plain, model_lookup
from ..units.registry import (FORCE, LENGTH, MASS, MOMENT, NUMBER, TIME, dimension_of_unit,
                              factor, unit_text)
from ..dsl import syntax as sx

ACCELERATION = LENGTH / TIME ** 2
INERTIA = MASS * LENGTH ** 2

#: What each value of a load element needs, in order.
ELEMENT_VALUES = {
    "spring": ((FORCE / LENGTH, "the spring's stiffness"),
               (LENGTH, "the spring's natural length")),
    "damper": ((FORCE * TIME / LENGTH, "the damper's coefficient"),),
    "torsion_spring": ((MOMENT, "the torsion spring's stiffness (per radian)"),
                       (NUMBER, "the joint angle"), (NUMBER, "the neutral angle")),
    "drag": ((FORCE * TIME / LENGTH, "the linear drag coefficient"),
             (FORCE * TIME ** 2 / LENGTH ** 2, "the quadratic drag coefficient")),
}

#: The angle arguments of each frame constructor (positions from 0) and what they are.
FRAME_ANGLES = {"rotate": (2,), "euler": (2, 3, 4), "cylindrical": (1,), "spherical": (1, 2)}


class DimensionCheck:
    """Checks statements against a model as it is built (``model()`` gives the current
    one); :attr:`dimensions` collects the mismatches."""

    def __init__(self, model):
        self.model = model
        self.vectors: dict[str, object] = {}
        self.dimensions = Dimensions(self.lookup, model().unit_system)

    @property
    def system(self) -> str:
        return self.model().unit_system

    def lookup(self, name: str):
        """The dimension of a declared name (a named vector's that of its definition);
        ``None`` for names that have none."""
        found = model_lookup(self.model())(name)
        return self.vectors.get(name) if found is None else found

    def take_errors(self) -> list:
        """The mismatches found since the last call."""
        errors, self.dimensions.errors = self.dimensions.errors, []
        return errors

    # ---- values given to names --------------------------------------------------------
    def given(self, node: ex.Node, unit: str | None, role: str, defines: bool = False):
        """Check the value ``node`` given to a name declared in ``unit`` (``None``: a
        number, or with ``defines`` whatever the value is). Return the factor that turns
        a plain number into the model's system, and the value's dimension."""
        if unit is not None and is_plain(node):
            return factor(unit, self.system), dimension_of_unit(unit)
        if unit is None and defines:
            return sp.Integer(1), self.dimensions.of(node)
        expected = NUMBER if unit is None else dimension_of_unit(unit)
        self.dimensions.expect(node, expected, role)
        return sp.Integer(1), expected

    def target_unit(self, target: ex.Node) -> str | None:
        """The unit of what an assignment gives a value to: ``x``, ``x'`` or ``t``."""
        if isinstance(target, ex.Name) and target.ident == "t":
            return "s"
        model = self.model()
        if model.kind_of(target.ident) == "speed":
            base = "1/s"
        else:
            base = model.unit_of(target.ident)
        order = target.order if isinstance(target, ex.Primed) else 0
        if not order:
            return base
        return f"({base or '1'})/s^{order}"

    def unit_text(self, node: ex.Node) -> str | None:
        """The unit of ``node``'s value in the model's system, if known."""
        found = self.dimensions.of(node)
        return None if found is None else unit_text(found, self.system)

    # ---- statements -------------------------------------------------------------------
    def statement(self, st) -> None:
        """Check the values of ``st`` that have a role with a dimension."""
        method = getattr(self, "_" + type(st).__name__, None)
        if method is not None:
            method(st)

    def _FrameDecl(self, st: sx.FrameDecl) -> None:
        call = st.definition
        if not isinstance(call, ex.Call):
            return
        for index in FRAME_ANGLES.get(call.func, ()):
            if index < len(call.args):
                self.dimensions.expect(call.args[index], NUMBER, "a rotation angle (in radians)")
        if call.func == "spin" and len(call.args) > 1:
            self.dimensions.expect(call.args[1], NUMBER / TIME, "the frame's angular velocity")

    def _PointDecl(self, st: sx.PointDecl) -> None:
        if st.definition is not None:
            self.dimensions.expect(st.definition, LENGTH, "a point's position")

    def _VectorDecl(self, st: sx.VectorDecl) -> None:
        self.vectors[st.name.text] = self.dimensions.of(st.definition)

    def _ParticleDecl(self, st: sx.ParticleDecl) -> None:
        self.dimensions.expect(st.mass, MASS, "the particle's mass")

    def _BodyDecl(self, st: sx.BodyDecl) -> None:
        inertia = [node for key, node in st.items if key in ("inertia", None)]
        for key, node in st.items:
            if key == "mass":
                self.dimensions.expect(node, MASS, "the body's mass")
        if len(inertia) == 1 and isinstance(inertia[0], ex.Call):
            for arg in inertia[0].args:
                if not (isinstance(arg, ex.Name) and arg.ident in "xyz"):
                    self.dimensions.expect(arg, LENGTH, f"the size of {inertia[0].func}(...)")
            return
        for node in inertia:
            self.dimensions.expect(node, INERTIA, "the body's inertia")

    def _GravityDecl(self, st: sx.GravityDecl) -> None:
        self.dimensions.expect(st.vector, ACCELERATION, "gravity")

    def _LoadDecl(self, st: sx.LoadDecl) -> None:
        if st.kind == "force":
            self.dimensions.expect(st.vector, FORCE, "the force")
        else:
            self.dimensions.expect(st.vector, MOMENT, "the torque")

    def _ElementDecl(self, st: sx.ElementDecl) -> None:
        for node, (dimension, role) in zip(st.values, ELEMENT_VALUES[st.kind]):
            self.dimensions.expect(node, dimension, role)

    def _PotentialDecl(self, st: sx.PotentialDecl) -> None:
        self.dimensions.expect(st.expr, MOMENT, "the potential")

    def _relations(self, relations) -> None:
        for rel in relations:
            self.dimensions.agree(rel.left, rel.right, rel.right)

    def _ConstraintDecl(self, st: sx.ConstraintDecl) -> None:
        self._relations(st.relations)

    def _SolveStmt(self, st: sx.SolveStmt) -> None:
        self._relations(st.equations + st.conditions)

    def _ImpactDecl(self, st: sx.ImpactDecl) -> None:
        if st.restitution is not None:
            self.dimensions.expect(st.restitution, NUMBER, "the coefficient of restitution")

    def _CheckDecl(self, st: sx.CheckDecl) -> None:
        self.dimensions.expect(st.value, NUMBER, "the relative tolerance")
