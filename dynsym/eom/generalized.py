"""Partial velocities and generalized active forces, shared by Kane's and Newton-Euler.

With generalized speeds ``u = q'``, the partial velocity of a point is ``dv/du_r`` and the
partial angular velocity of a frame ``dw/du_r`` (both from the kinematics engine's
velocities, frozen to symbols). The generalized active force of the loads is
``F_r = sum(F . v_r) + sum(T . w_r) - dV/dq_r`` for the ``potential`` statements.

A point's dot products ``v_r . v_s``, ``v_r . a`` and ``v_r . F`` are formed in one of two
ways, whichever the direction cosines say is smaller (:meth:`Projector.by_parts`): in one
basis (the Newtonian or the point's own), or part by part, each part of the velocity kept
in the frame it is written in and each pair of parts joined by the direction cosines
between their two frames. The engine merges successive rotations about one axis, so for
frames turning about a common axis (a planar chain) the pair's cosines are single ones
such as ``cos(q2 - q1)``, where one basis would give ``sin q1 sin q2 + cos q1 cos q2``.
"""

from __future__ import annotations

from itertools import combinations_with_replacement

import sympy as sp

from ..kinetics.loads import extra_potential, labelled_couples, labelled_forces
from ..model.model import Model
from ..model.orientation import AxisRotation, basis_rotation
from .state import State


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
        self._costs: dict = {}

    def point(self, name: str):
        """``(basis, v, J)``: the velocity's components in the Newtonian basis, or in the
        last frame it is written in (the point's own) when they are much shorter there (a
        turning basis costs an extra ``w x v`` in the acceleration), and ``dv/du`` in the
        same basis."""
        if name not in self._points:
            velocity = self.k.vel(name, self.newtonian)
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
        merged steps (:meth:`~dynsym.model.engine.Kinematics.relative_steps`), cached."""
        key = (child, parent)
        if key not in self._dcms:
            steps = [self._step_dcm(step) for step in self.k.relative_steps(child, parent)]
            total = steps[0] if steps else self.state.algebra.Matrix(3, 3, [1, 0, 0, 0, 1, 0,
                                                                             0, 0, 1])
            for step in steps[1:]:
                total = step * total
            self._dcms[key] = total
        return self._dcms[key]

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
        """The parts of the point's velocity as ``(frame, components, J, columns)`` in the
        state's algebra (``J``: the part's ``dv/du`` for the speeds ``columns`` it
        depends on), when joining every pair of parts ``a, b`` by their direction cosines
        ``C_ab`` costs fewer operations (``count_ops``) than the ``C_Na^T C_Nb`` of
        writing both in the Newtonian basis; else ``None``."""
        if name not in self._parts:
            parts = self.k.vel(name, self.newtonian).parts
            pairs = list(combinations_with_replacement([f for f, _ in parts], 2))
            joined = sum(self._ops((a, b), lambda: self.dcm(a, b)) for a, b in pairs)
            newtonian = sum(self._ops((a, b, self.newtonian), lambda: self.dcm(
                self.newtonian, a).T * self.dcm(self.newtonian, b)) for a, b in pairs)
            self._parts[name] = tuple(self._part(f, c) for f, c in parts) \
                if joined < newtonian else None
        return self._parts[name]

    def _part(self, frame: str, comps):
        key = ("part", frame, comps)
        if key not in self._parts:
            c = self.state.vector(comps)
            jac = self.state.jacobian(c, self.state.us)
            columns = tuple(j for j in range(jac.cols)
                            if any(jac[i, j] != 0 for i in range(3)))
            jac = self.state.algebra.Matrix([[jac[i, j] for j in columns] for i in range(3)])
            self._parts[key] = frame, c, jac, columns
        return self._parts[key]

    def _gram(self, parts):
        """``v_r . v_s`` pair of parts by pair of parts, ``J_a^T C_ab J_b`` (each pair
        once, its transpose for ``b, a``)."""
        n = len(self.state.u)
        gram = self.state.zeros(n, n)
        for i, (fa, _, ja, ca) in enumerate(parts):
            for fb, _, jb, cb in parts[i:]:
                if not (ca and cb):
                    continue
                block = ja.T * (jb if fa == fb else self.dcm(fa, fb) * jb)
                for x, r in enumerate(ca):
                    for y, s in enumerate(cb):
                        gram[r, s] += block[x, y]
                        if fa != fb:
                            gram[s, r] += block[x, y]
        return gram

    def _project(self, parts, vector_parts):
        """``v_r . X`` for ``X`` given as ``(frame, column)`` parts: ``X`` written in each
        velocity part's frame, projected on that part's ``J``."""
        column = self.state.zeros(len(self.state.u))
        for fa, _, ja, ca in parts:
            if not ca:
                continue
            local = self.state.zeros(3)
            for fb, xb in vector_parts:
                local += xb if fb == fa else self.dcm(fa, fb) * xb
            projected = ja.T * local
            for x, r in enumerate(ca):
                column[r] += projected[x]
        return column

    def inertia(self, name: str):
        """``(G, g)`` of a point: ``G_rs = v_r . v_s`` and ``g_r = v_r . a~`` with ``a~``
        the acceleration without the speeds' rates, by parts or in one basis
        (:meth:`by_parts`)."""
        parts = self.by_parts(name)
        if parts is None:
            basis, _, jac = self.point(name)
            return jac.T * jac, jac.T * self.acceleration_rest(name, basis)
        return self._gram(parts), self._project(
            parts, [(frame, self._rest(frame, c)) for frame, c, _, _ in parts])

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
        columns = []
        for kind, point, force in labelled_forces(self.model, conservative):
            columns.append((kind, point, self.force(point, force)))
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
        :meth:`load_forces`."""
        total = self.state.zeros(len(self.state.u))
        for _, _, column in self.load_forces(conservative):
            total += column
        return total
