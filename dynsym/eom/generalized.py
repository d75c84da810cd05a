"""Partial velocities and generalized active forces, shared by Kane's and Newton-Euler.

With generalized speeds ``u = q'``, the partial velocity of a point is ``dv/du_r`` and the
partial angular velocity of a frame ``dw/du_r`` (both from the kinematics engine's
velocities, frozen to symbols). The generalized active force of the loads is
``F_r = sum(F . v_r) + sum(T . w_r) - dV/dq_r`` for the ``potential`` statements.
"""

from __future__ import annotations

import sympy as sp

from ..kinetics.loads import extra_potential, labelled_couples, labelled_forces
from ..model.model import Model
from .state import State


class Projector:
    """Frozen velocities and their partial velocities, cached per point and frame."""

    def __init__(self, model: Model, state: State):
        self.model, self.state = model, state
        self.k = model.kinematics
        self.newtonian = model.newtonian.name
        self._points: dict = {}
        self._frames: dict = {}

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
        state, algebra = self.state, self.state.algebra
        total = state.zeros(3)
        for frame, comps in self.k.vel(name, self.newtonian).parts:
            c = state.vector(comps)
            rest = c.applyfunc(state.dt_rest)
            if frame != self.newtonian:
                w, _ = self.frame(frame)
                rest += w.cross(c)
            if frame != basis:
                dcm = self.k.dcm(basis, frame)
                rest = algebra.Matrix([[state.convert(e) for e in row]
                                       for row in dcm.tolist()]) * rest
            total += rest
        return total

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
            basis, _, jac = self.point(point)
            columns.append((kind, point, jac.T * self.in_basis(force, basis)))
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
