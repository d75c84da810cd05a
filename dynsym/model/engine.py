"""The kinematics engine: direction cosines, angular velocity and acceleration, vector
derivatives in any frame (the transport theorem), positions, velocities, accelerations.

Everything is computed from a :class:`~dynsym.model.Model` by the seed's Chapter 1
methods and memoized per model:

- ``dcm(child, parent)`` by chaining the frames' steps through their common ancestor;
- ``angvel(frame, relative_to)`` by the addition rule ``w_B/N = w_B/A + w_A/N`` (1.49);
- ``dt(v, frame)`` by the transport theorem, part by part:
  ``(dA/dt)_F = (dA/dt)_P + w_P/F x A`` for the part ``A`` expressed in frame ``P`` (1.52);
- ``angacc = dt(angvel)``; it is the same in both frames (1.57);
- ``vel(P, F)`` and ``acc(P, F)`` as first and second ``F``-derivatives of the position of
  ``P`` from ``F``'s origin (1.1, 1.2).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + 2*A.x
... ''')
>>> k = m.kinematics
>>> k.express(k.vel("P", "N"), "A")
(0, 2*Derivative(theta(t), t), 0)
"""

from __future__ import annotations

import sympy as sp

from .orientation import compose_angvel, compose_dcm, inverse, merge_rotations
from .symbols import diff_t, on_reals
from .vector import Vector


class Kinematics:
    """Kinematic quantities of one model, memoized.

    Parameters
    ----------
    model : Model
    """

    def __init__(self, model):
        self.model = model
        self._memo: dict = {}

    def cached(self, key, compute):
        """Memoize ``compute()`` under ``key`` for this model."""
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    # ---- scalars --------------------------------------------------------------------
    def diff_t(self, expr) -> sp.Expr:
        """Total time derivative, with the model's known derivative rules applied."""
        result = diff_t(expr)
        rules = self.model.derivative_rules
        return result.xreplace(rules) if rules else result

    # ---- frames ---------------------------------------------------------------------
    def _common_frame(self, a: str, b: str) -> str:
        above_b = set(self.model.ancestors(b))
        return next(f for f in self.model.ancestors(a) if f in above_b)

    def _down_chain(self, chain, key: str, start, step):
        """Accumulate ``step`` along ``chain`` (from its last element down to its first),
        memoizing every partial result under ``(key, element, chain[-1])``. Iterative, so
        long chains of frames or points do not exhaust the stack."""
        top = chain[-1]
        acc = start
        for element in reversed(chain[:-1]):
            memo = (key, element, top)
            if memo not in self._memo:
                self._memo[memo] = step(element, acc)
            acc = self._memo[memo]
        return acc

    def _frames_to(self, frame: str, ancestor: str) -> tuple[str, ...]:
        chain = self.model.ancestors(frame)
        return chain[:chain.index(ancestor) + 1]

    def _dcm_from_ancestor(self, frame: str, ancestor: str) -> sp.Matrix:
        return self._down_chain(
            self._frames_to(frame, ancestor), "dcm_up", sp.eye(3),
            lambda f, acc: compose_dcm(self.model.frame(f).steps) * acc)

    def dcm(self, child: str, parent: str) -> sp.Matrix:
        """``C`` with ``[v]_child = C [v]_parent`` (direction cosines ``C_ij = c_i . p_j``).

        The rotations along the tree path from ``parent`` to ``child`` are composed with
        successive rotations about the same axis merged into one (``R(a) R(b) = R(a + b)``),
        so frames turning about a common axis get compact direction cosines such as
        ``cos(q2 - q1)``.

        Examples
        --------
        >>> import dynsym
        >>> m = dynsym.parse("constants b\\nframe N\\nframe A = rotate(N, x, b)")
        >>> m.kinematics.dcm("A", "N")
        Matrix([
        [1,       0,      0],
        [0,  cos(b), sin(b)],
        [0, -sin(b), cos(b)]])
        """
        return self.cached(("dcm", child, parent),
                           lambda: compose_dcm(self.relative_steps(child, parent)))

    def relative_steps(self, child: str, parent: str) -> tuple:
        """The orientation steps from ``parent`` to ``child`` along the tree path, with
        successive rotations about the same axis merged: what :meth:`dcm` composes.

        Examples
        --------
        >>> import dynsym
        >>> m = dynsym.parse("coordinates q1, q2\\nframe N\\nframe A = rotate(N, z, q1)\\n"
        ...                  "frame B = rotate(N, z, q2)")
        >>> [step.angle for step in m.kinematics.relative_steps("B", "A")]
        [-q1(t) + q2(t)]
        """
        return self.cached(("steps", child, parent),
                           lambda: tuple(merge_rotations(self.path_steps(child, parent))))

    def path_steps(self, child: str, parent: str) -> tuple:
        """The orientation steps from ``parent`` to ``child`` along the tree path, each
        step undone up to the common frame and taken down from it, none merged
        (:meth:`relative_steps` merges them: ``-q1(t)`` then ``q2(t)`` in its example).

        Examples
        --------
        >>> from dynsym import parse
        >>> k = parse("coordinates q\\nframe N\\nframe A = rotate(N, z, q)\\n"
        ...           "frame B = rotate(A, z, 2*q)").kinematics
        >>> len(k.path_steps("B", "N")), k.relative_steps("B", "N")[0].angle
        (2, 3*q(t))
        """
        def compute():
            if child == parent:
                return ()
            common = self._common_frame(child, parent)
            ops = [inverse(step) for step in reversed(self._steps_down(parent, common))]
            return tuple(ops + self._steps_down(child, common))
        return self.cached(("path", child, parent), compute)

    def _steps_down(self, frame: str, ancestor: str) -> list:
        """The orientation steps from ``ancestor`` down to ``frame``, in order."""
        chain = self._frames_to(frame, ancestor)[:-1]
        return [step for f in reversed(chain) for step in self.model.frame(f).steps]

    def _own_angvel(self, f: str, acc: Vector) -> Vector:
        rates = compose_angvel(self.model.frame(f).steps, self.diff_t)
        return Vector.from_components(f, rates) + acc

    def _angvel_from_ancestor(self, frame: str, ancestor: str) -> Vector:
        return self._down_chain(self._frames_to(frame, ancestor), "angvel_up", Vector(),
                                self._own_angvel)

    def _absolute_angvel(self, frame: str) -> Vector:
        """``w_frame/N``: from the nearest frame (itself or an ancestor) whose angular
        velocity is given by speeds, down the tree by the addition rule."""
        chain = self.model.ancestors(frame)
        stop = next((i for i, f in enumerate(chain) if self.model.frame(f).speeds),
                    len(chain) - 1)
        top = self.model.frame(chain[stop])
        base = Vector.from_components(top.name, top.speeds) if top.speeds else Vector()
        return self._down_chain(chain[:stop + 1], "angvel_abs", base, self._own_angvel)

    def angvel(self, frame: str, relative_to: str) -> Vector:
        """Angular velocity of ``frame`` relative to ``relative_to`` (addition rule)."""
        def compute():
            common = self._common_frame(frame, relative_to)
            path = self._frames_to(frame, common)[:-1] + self._frames_to(relative_to,
                                                                           common)[:-1]
            if any(self.model.frame(f).speeds for f in path):
                return self._absolute_angvel(frame) - self._absolute_angvel(relative_to)
            return (self._angvel_from_ancestor(frame, common)
                    - self._angvel_from_ancestor(relative_to, common))
        return self.cached(("angvel", frame, relative_to), compute)

    def angacc(self, frame: str, relative_to: str) -> Vector:
        """Angular acceleration of ``frame`` relative to ``relative_to``."""
        return self.cached(("angacc", frame, relative_to),
                            lambda: self.dt(self.angvel(frame, relative_to), relative_to))

    # ---- vector algebra ---------------------------------------------------------------
    def express(self, vector: Vector, frame: str) -> tuple:
        """Components of ``vector`` in ``frame``'s basis."""
        total = sp.zeros(3, 1)
        for part_frame, comps in vector.parts:
            column = sp.Matrix(comps)
            total += column if part_frame == frame else self.dcm(frame, part_frame) * column
        return tuple(total)

    def _basis_for(self, *vectors: Vector) -> str:
        for v in vectors:
            if v.parts:
                return v.parts[0][0]
        return self.model.newtonian.name

    def dot(self, u: Vector, v: Vector) -> sp.Expr:
        """Scalar product."""
        frame = self._basis_for(u, v)
        return sum((a * b for a, b in zip(self.express(u, frame), self.express(v, frame))),
                   sp.Integer(0))

    def cross(self, u: Vector, v: Vector) -> Vector:
        """Vector product, in the basis of ``u``'s first part."""
        frame = self._basis_for(u, v)
        a, b = sp.Matrix(self.express(u, frame)), sp.Matrix(self.express(v, frame))
        return Vector.from_components(frame, a.cross(b))

    def magnitude(self, v: Vector) -> sp.Expr:
        """``sqrt(v . v)``; of a vector with one component ``c``, ``|c|``, the rates
        taken as real (:func:`~dynsym.model.symbols.on_reals`), as the simplification
        takes them. Sympy's ``sqrt(c^2)`` with ``c`` not known real works out the real
        part of ``c`` to leave it as it is, and again in each product that holds it: 12
        of the 20-link pendulum's curvature's 14 CPU s, and as much in its division.

        Examples
        --------
        >>> import dynsym
        >>> m = dynsym.parse("coordinates x, y\\nframe N\\npoint O\\npoint P = O + (x + y)*N.x")
        >>> m.kinematics.magnitude(m.kinematics.vel("P", "N"))
        Abs(Derivative(x(t), t) + Derivative(y(t), t))
        """
        square = self.dot(v, v)
        if square.is_Pow and square.exp == 2:
            return on_reals(sp.sqrt, square)
        return sp.sqrt(square)

    def dt(self, vector: Vector, frame: str, order: int = 1) -> Vector:
        """Time derivative of ``vector`` as seen in ``frame`` (transport theorem, 1.52)."""
        for _ in range(order):
            result = Vector()
            for part_frame, comps in vector.parts:
                rates = Vector.from_components(part_frame, [self.diff_t(c) for c in comps])
                part = Vector(((part_frame, comps),))
                result = result + rates
                if part_frame != frame:
                    result = result + self.cross(self.angvel(part_frame, frame), part)
            vector = result
        return vector

    # ---- points -------------------------------------------------------------------------
    def _common_point(self, a: str, b: str) -> str:
        below_b = set(self.model.point_ancestors(b))
        return next(p for p in self.model.point_ancestors(a) if p in below_b)

    def _points_to(self, point: str, ancestor: str) -> tuple[str, ...]:
        chain = self.model.point_ancestors(point)
        return chain[:chain.index(ancestor) + 1]

    def _pos_from_ancestor(self, point: str, ancestor: str) -> Vector:
        return self._down_chain(self._points_to(point, ancestor), "pos_up", Vector(),
                                lambda p, acc: self.model.point(p).offset + acc)

    def pos(self, point: str, from_point: str | None = None) -> Vector:
        """Position of ``point`` from ``from_point`` (default: the first point)."""
        if from_point is None:
            from_point = self.model.origin.name
        common = self._common_point(point, from_point)
        return self._pos_from_ancestor(point, common) - self._pos_from_ancestor(from_point,
                                                                                 common)

    def _rate_from_origin(self, point: str, frame: str) -> Vector:
        """``frame``-derivative of the position of ``point`` from the first point."""
        chain = self.model.point_ancestors(point)
        return self._down_chain(
            chain, "rate/" + frame, Vector(),
            lambda p, acc: acc + self.dt(self.model.point(p).offset, frame))

    def vel(self, point: str, frame: str) -> Vector:
        """Velocity of ``point`` relative to ``frame``: the ``frame``-derivative of its
        position from the origin of ``frame``."""
        def compute():
            origin = self.model.origin_of(frame)
            return (self._rate_from_origin(point, frame)
                    - self._rate_from_origin(origin, frame))
        return self.cached(("vel", point, frame), compute)

    def material_vel(self, point: str, frame: str, carrier: str) -> Vector:
        """Velocity relative to ``frame`` of the point of ``carrier`` (a body, or a frame)
        that coincides with ``point``: ``v_R + w x r_RP`` from a reference point ``R``
        fixed in the carrier. ``R`` is the mass centre when the carrier is a body or the
        frame of a body (whatever origin that frame was given), else the frame's origin.

        Examples
        --------
        >>> import dynsym, sympy as sp
        >>> m = dynsym.parse('''
        ... constants r
        ... coordinates x, q
        ... frame N
        ... point O
        ... point G = O + x*N.x + r*N.z
        ... point C = G - r*N.z
        ... frame D = rotate(N, y, q)
        ... body wheel: frame D, center G, mass 1, inertia 1, 1, 1
        ... ''')
        >>> k = m.kinematics
        >>> [sp.trigsimp(c) for c in k.express(k.material_vel("C", "N", "D"), "N")]
        [-r*Derivative(q(t), t) + Derivative(x(t), t), 0, 0]
        """
        model = self.model
        body = model.body(carrier) if model.kind_of(carrier) == "body" \
            else model.body_with_frame(carrier)
        if body is not None:
            reference, carrier = body.center, body.frame
        else:
            reference = model.origin_of(carrier)
        return self.vel(reference, frame) + self.cross(self.angvel(carrier, frame),
                                                       self.pos(point, reference))

    def acc(self, point: str, frame: str) -> Vector:
        """Acceleration of ``point`` relative to ``frame``."""
        return self.cached(("acc", point, frame),
                            lambda: self.dt(self.vel(point, frame), frame))
