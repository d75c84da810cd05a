"""Partial velocities and generalized active forces, shared by Kane's and Newton-Euler.

With generalized speeds ``u = q'``, the partial velocity of a point is ``dv/du_r`` and the
partial angular velocity of a frame ``dw/du_r`` (both from the kinematics engine's
velocities, frozen to symbols). The generalized active force of the loads is
``F_r = sum(F . v_r) + sum(T . w_r) - dV/dq_r`` for the ``potential`` statements.

A point's dot products ``v_r . v_s``, ``v_r . a`` and ``v_r . F`` are formed in one of two
ways, whichever the direction cosines say is smaller (:meth:`Projector.by_parts`): in one
basis (the Newtonian, or the point's own frame), or part by part, each part of the velocity kept
in the frame it is written in and each pair of parts joined by the direction cosines
between their two frames. The engine merges successive rotations about one axis, so for
frames turning about a common axis (a planar chain) the pair's cosines are single ones
such as ``cos(q2 - q1)``, where one basis would give ``sin q1 sin q2 + cos q1 cos q2``.
"""

from __future__ import annotations

import functools
import operator
from dataclasses import dataclass
from itertools import combinations_with_replacement

import sympy as sp

from ..kinetics.carriers import working_body
from ..kinetics.loads import extra_potential, labelled_couples, labelled_forces
from ..model.model import Model
from ..model.orientation import AxisRotation, basis_rotation, merge_rotations, rotation_runs
from ..model.vector import Vector
from .state import State


@dataclass(frozen=True, eq=False)
class Part:
    """One part of a point's velocity in the state's algebra: its ``frame``, the
    ``components`` there, their ``jacobian`` by the speeds ``columns`` they hold (only
    those), and ``index``, its place among the projector's parts."""

    frame: str
    components: object
    jacobian: object
    columns: tuple
    index: int


def _scatter(column, rows, values) -> None:
    """``column[rows[i]] += values[i]``."""
    for x, r in enumerate(rows):
        column[r] += values[x]


class Projector:
    """Frozen velocities and their partial velocities, cached per point and frame."""

    def __init__(self, model: Model, state: State):
        self.model, self.state = model, state
        self.k = model.kinematics
        self.newtonian = model.newtonian.name
        self._points: dict = {}
        self._frames: dict = {}
        self._parts: dict = {}
        self._dcms: dict = {}
        self._angles: dict = {}         # rotation step -> its angle in the algebra
        self._one_step: set = set()       # the keys of _dcms composed of one step
        self._costs: dict = {}
        self._by_key: dict = {}
        self._rests: dict = {}
        self._carriers: dict = {}

    def _velocity(self, name):
        """The Newtonian velocity of point ``name``, or for ``(point, body)`` that of the
        point of ``body`` that coincides with it (a force at a contact
        point, :meth:`loaded_point`)."""
        if isinstance(name, str):
            return self.k.vel(name, self.newtonian)
        point, body = name
        return self.k.material_vel(point, self.newtonian, body)

    def loaded_point(self, kind: str, point: str):
        """What a load of ``kind`` at ``point`` works through: the point, or ``(point,
        body)`` for the point of its :func:`~dynsym.kinetics.carriers.working_body`."""
        if (kind, point) not in self._carriers:
            body = working_body(self.model, kind, point)
            self._carriers[kind, point] = point if body is None else (point, body.name)
        return self._carriers[kind, point]

    def point(self, name: str):
        """``(basis, v, J)``: the velocity's components in the Newtonian basis, or in the
        last frame it is written in (the point's own) when they are much shorter there (a
        turning basis costs an extra ``w x v`` in the acceleration), and ``dv/du`` in the
        same basis. ``name`` may be a body's point at a contact point (:meth:`_velocity`)."""
        if name not in self._points:
            velocity = self._velocity(name)
            candidates = dict.fromkeys((self.newtonian,) + velocity.frames[-1:])
            forms = {f: sp.Matrix([self.state.freeze(c) for c in self.k.express(velocity, f)])
                     for f in candidates}
            cost = {f: sp.count_ops(v) * (1 if f == self.newtonian else 2)
                    for f, v in forms.items()}
            basis = min(forms, key=cost.__getitem__)
            v = self.state.algebra.Matrix([self.state.algebra.sympify(c) for c in forms[basis]])
            self._points[name] = (basis, v, self.state.jacobian(v, self.state.us))
        return self._points[name]

    def acceleration_rest(self, name: str, basis: str):
        """The part of the point's acceleration that the speeds' rates do not multiply, in
        ``basis``: the transport theorem part by part, ``sum(c_j' + w_j x c_j)`` for each
        part ``c_j`` of the velocity written in frame ``j`` (local, hence compact)."""
        total = self.state.zeros(3)
        for frame, comps in self.k.vel(name, self.newtonian).parts:
            rest = self._rest(frame, self.state.vector(comps))
            total += rest if frame == basis else self.dcm(basis, frame) * rest
        return total

    def _rest(self, frame: str, c):
        """``c' + w x c`` without the rates of the speeds, for the velocity part ``c``
        written in ``frame``, in ``frame``."""
        rest = c.applyfunc(self.state.dt_rest)
        if frame != self.newtonian:
            w, _ = self.frame(frame)
            rest += w.cross(c)
        return rest

    def dcm(self, child: str, parent: str):
        """The engine's ``dcm(child, parent)``, composed in the state's algebra from its
        merged steps (:meth:`~dynsym.model.engine.Kinematics.relative_steps`), cached.

        One step back is the transpose of one step forth, entry for entry (the engine
        inverts a step by transposing its matrix or negating its angle, and symengine
        writes ``cos(-x)``, ``sin(-x)`` as ``cos(x)``, ``-sin(x)``), so it is not composed
        again: half of a planar chain's pairs of links. (A product of several steps
        transposed is grouped otherwise than composed, and is composed.)"""
        key = (child, parent)
        if key not in self._dcms and (parent, child) in self._one_step:
            self._dcms[key] = self._dcms[parent, child].T
        if key not in self._dcms:
            steps = [self._run_dcm(run)
                     for run in rotation_runs(self.k.path_steps(child, parent))]
            total = steps[0] if steps else self.state.algebra.eye(3)
            for step in steps[1:]:
                total = step * total
            self._dcms[key] = total
            if len(steps) == 1:
                self._one_step.add(key)
        return self._dcms[key]

    def _run_dcm(self, run: list):
        """The direction cosines of a run of steps that merge into one
        (:func:`~dynsym.model.orientation.rotation_runs`): of rotations about a basis axis
        by angles with symbols, from the sum of their angles converted (each once) and
        added in the algebra, not added in sympy and converted (a pendulum's hundreds of
        ``-qi + qj``); else of the merged step (:meth:`_step_dcm`)."""
        last = run[-1]
        if isinstance(last, AxisRotation) and last.basis_axis is not None:
            angle = functools.reduce(operator.add, (self._angle(step) for step in run))
            if angle.free_symbols:
                algebra = self.state.algebra
                return basis_rotation(last.basis_axis, algebra.cos(angle), algebra.sin(angle),
                                      algebra.zeros)
        return self._step_dcm(merge_rotations(run)[0])

    def _angle(self, step: AxisRotation):
        """A rotation's angle in the algebra, cached."""
        if step not in self._angles:
            self._angles[step] = self.state.convert(step.angle)
        return self._angles[step]

    def _step_dcm(self, step):
        """One step's direction cosines in the algebra: a rotation about a basis axis
        written there from its converted angle, any other step converted."""
        state = self.state
        if isinstance(step, AxisRotation) and step.basis_axis is not None:
            angle = state.convert(step.angle)
            if angle.free_symbols:
                return basis_rotation(step.basis_axis, state.algebra.cos(angle),
                                      state.algebra.sin(angle), state.algebra.zeros)
        return state.algebra.Matrix([[state.convert(e) for e in row]
                                     for row in step.dcm().tolist()])

    def _ops(self, key, matrix):
        """``count_ops`` of ``matrix()``, cached under ``key``."""
        if key not in self._costs:
            self._costs[key] = self.state.algebra.count_ops(matrix())
        return self._costs[key]

    def by_parts(self, name: str):
        """The parts of the point's velocity (:class:`Part`), when joining every pair of
        parts ``a, b`` by their direction cosines ``C_ab`` costs fewer operations
        (``count_ops``) than the ``C_Na^T C_Nb`` of writing both in the Newtonian basis;
        else ``None``."""
        if name not in self._parts:
            parts = self._velocity(name).parts
            pairs = list(combinations_with_replacement([f for f, _ in parts], 2))
            joined = sum(self._ops((a, b), lambda: self.dcm(a, b)) for a, b in pairs)
            newtonian = sum(self._ops((a, b, self.newtonian), lambda: self.dcm(
                self.newtonian, a).T * self.dcm(self.newtonian, b)) for a, b in pairs)
            self._parts[name] = tuple(self._part(f, c) for f, c in parts) \
                if joined < newtonian else None
        return self._parts[name]

    def _part(self, frame: str, comps) -> "Part":
        key = (frame, comps)
        if key not in self._by_key:
            c = self.state.vector(comps)
            jac = self.state.jacobian(c, self.state.us)
            columns = tuple(j for j in range(jac.cols)
                            if any(jac[i, j] != 0 for i in range(3)))
            jac = self.state.algebra.Matrix([[jac[i, j] for j in columns] for i in range(3)])
            self._by_key[key] = Part(frame, c, jac, columns, len(self._by_key))
        return self._by_key[key]

    def _in_frame_of(self, a: "Part", frame: str, column):
        """``column`` (components in ``frame``) written in part ``a``'s frame."""
        return column if frame == a.frame else self.dcm(a.frame, frame) * column

    def _project(self, parts, vector_parts):
        """``v_r . X`` for ``X`` given as ``(frame, column)`` parts: ``X`` written in each
        velocity part's frame, projected on that part's ``J``."""
        column = self.state.zeros(len(self.state.u))
        for a in parts:
            if a.columns:
                local = self.state.zeros(3)
                for frame, x in vector_parts:
                    local += self._in_frame_of(a, frame, x)
                _scatter(column, a.columns, a.jacobian.T * local)
        return column

    def inertia(self, weighted):
        """``(G, g)`` of point masses ``weighted`` (``(point, m)`` pairs, ``m`` in the
        state's algebra): ``G_rs = sum(m v_r . v_s)`` and ``g_r = sum(m v_r . a~)`` with
        ``a~`` a point's acceleration without the speeds' rates.

        Points whose velocities are taken by parts (:meth:`by_parts`) are summed pair of
        parts by pair of parts, each pair ``J_a^T C_ab J_b`` once, weighted by the sum of
        the masses whose velocities hold both parts (the links of a chain share their
        parents' parts); the others in one basis, ``m J^T J``.
        """
        n = len(self.state.u)
        gram, rest = self.state.zeros(n, n), self.state.zeros(n)
        shared: dict = {}
        for point, m in weighted:
            parts = self.by_parts(point)
            if parts is None:
                basis, _, jac = self.point(point)
                gram += (jac.T * jac) * m
                rest += (jac.T * self.acceleration_rest(point, basis)) * m
                continue
            for a in parts:
                for b in parts:
                    shared.setdefault((a, b), []).append(m)
        for (a, b), masses in shared.items():
            if not a.columns:
                continue
            total = sum(masses[1:], masses[0])
            _scatter(rest, a.columns,
                     (a.jacobian.T * self._in_frame_of(a, b.frame, self._rest_of(b))) * total)
            if b.columns and a.index <= b.index:
                block = (a.jacobian.T * self._in_frame_of(a, b.frame, b.jacobian)) * total
                for x, r in enumerate(a.columns):
                    for y, s in enumerate(b.columns):
                        gram[r, s] += block[x, y]
                        if a is not b:
                            gram[s, r] += block[x, y]
        return gram, rest

    def _rest_of(self, part: "Part"):
        if part not in self._rests:
            self._rests[part] = self._rest(part.frame, part.components)
        return self._rests[part]

    def force(self, name: str, vector):
        """``v_r . F`` for the force ``F`` (a :class:`~dynsym.model.vector.Vector`) at a
        point, by parts or in one basis (:meth:`by_parts`)."""
        parts = self.by_parts(name)
        if parts is None:
            basis, _, jac = self.point(name)
            return jac.T * self.in_basis(vector, basis)
        return self._project(parts, [(f, self.state.vector(c)) for f, c in vector.parts])

    def frame(self, name: str):
        """``(w, J)``: angular velocity components in the frame's own basis and ``dw/du``."""
        if name not in self._frames:
            w = self.in_basis(self.k.angvel(name, self.newtonian), name)
            self._frames[name] = (w, self.state.jacobian(w, self.state.us))
        return self._frames[name]

    def in_basis(self, vector, frame: str):
        """A vector's components in ``frame``, frozen, in the state's algebra."""
        return self.state.vector(self.k.express(vector, frame))

    def load_forces(self, conservative: bool = True) -> list[tuple[str, str | None, object]]:
        """``(kind, place, F_r column)`` load by load: a force projected on its point's
        partial velocities, a couple on its frame's; the ``potential`` statements
        (``kind`` ``potential``, no place) as ``-dV/dq_r`` when ``conservative``."""
        return [(kind, point, self.force(self.loaded_point(kind, point), force))
                for kind, point, force in labelled_forces(self.model, conservative)] \
            + self._other_loads(conservative)

    def _other_loads(self, conservative: bool) -> list[tuple[str, str | None, object]]:
        """:meth:`load_forces`' couples and potential."""
        columns = []
        for kind, frame, torque in labelled_couples(self.model, conservative):
            _, jac = self.frame(frame)
            columns.append((kind, frame, jac.T * self.in_basis(torque, frame)))
        if conservative and extra_potential(self.model) != 0:
            potential = self.state.convert(extra_potential(self.model))
            columns.append(("potential", None, -self.state.algebra.Matrix(
                [potential.diff(q) for q in self.state.qs])))
        return columns

    def active_forces(self, conservative: bool = True):
        """Generalized active forces of the loads (all of them, or only the
        non-conservative ones when ``conservative`` is False): the sum of
        :meth:`load_forces`, with the forces at points taken by parts summed part by
        part first (each part projecting the sum of the forces at the points whose
        velocities hold it, as :meth:`inertia` weights its pairs)."""
        total = self.state.zeros(len(self.state.u))
        shared: dict = {}
        for kind, point, force in labelled_forces(self.model, conservative):
            point = self.loaded_point(kind, point)
            parts = self.by_parts(point)
            if parts is None:
                total += self.force(point, force)
            for a in parts or ():
                shared.setdefault(a, []).append(force)
        for a, forces in shared.items():
            total += self._project((a,), [(f, self.state.vector(c))
                                          for f, c in Vector.sum(forces).parts])
        for _, _, column in self._other_loads(conservative):
            total += column
        return total
