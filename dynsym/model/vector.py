"""Vectors as sums of parts, each part three components in one frame's basis.

A :class:`Vector` is immutable. Addition and scaling never change a part's basis, so a
vector written ``a*A.y + l*sin(theta)*B.z`` keeps its two parts; only operations that need
a common basis (dot and cross products, expressing in a frame, differentiating) go through
the direction-cosine matrices of :class:`dynsym.model.Kinematics`.

Examples
--------
>>> import sympy as sp
>>> a = sp.Symbol("a")
>>> v = Vector.unit("A", "y") * a + Vector.unit("B", "z")
>>> v.parts
(('A', (0, a, 0)), ('B', (0, 0, 1)))
>>> (v - v).is_zero
True
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

AXES = ("x", "y", "z")

Components = tuple[sp.Expr, sp.Expr, sp.Expr]


@dataclass(frozen=True, eq=False)
class Vector:
    """A vector as ``((frame_name, (c1, c2, c3)), ...)``, one part per frame.

    Equality is structural and ignores the order of the parts; it does not simplify.
    """

    parts: tuple[tuple[str, Components], ...] = ()

    def __eq__(self, other) -> bool:
        return isinstance(other, Vector) and dict(self.parts) == dict(other.parts)

    def __hash__(self) -> int:
        return hash(frozenset(self.parts))

    @staticmethod
    def unit(frame: str, axis: str) -> "Vector":
        """The unit vector ``frame.axis`` (``axis`` one of ``x``, ``y``, ``z``)."""
        comps = tuple(sp.Integer(1 if a == axis else 0) for a in AXES)
        return Vector(((frame, comps),))

    @staticmethod
    def from_components(frame: str, components) -> "Vector":
        """The vector with ``components`` (three scalars) in ``frame``'s basis."""
        comps = tuple(sp.sympify(c) for c in components)
        if len(comps) != 3:
            raise ValueError("a vector has three components")
        return Vector(((frame, comps),)).prune()

    def prune(self) -> "Vector":
        """Drop parts whose components are all (structurally) zero."""
        return Vector(tuple(p for p in self.parts if any(c != 0 for c in p[1])))

    @property
    def is_zero(self) -> bool:
        """True when every component is structurally zero (no simplification)."""
        return all(c == 0 for _, comps in self.parts for c in comps)

    @property
    def frames(self) -> tuple[str, ...]:
        return tuple(f for f, _ in self.parts)

    def __add__(self, other: "Vector") -> "Vector":
        if not isinstance(other, Vector):
            return NotImplemented
        merged = dict(self.parts)
        for frame, comps in other.parts:
            if frame in merged:
                merged[frame] = tuple(a + b for a, b in zip(merged[frame], comps))
            else:
                merged[frame] = comps
        return Vector(tuple(merged.items())).prune()

    @staticmethod
    def sum(vectors) -> "Vector":
        """The sum of ``vectors``, each component one sympy sum of its terms: the same
        vector as adding them one by one, whose sums of sums rebuild each partial sum
        again (the gravity a pendulum's first link carries for all the links below, in
        the loop over them: quadratic in the links).

        Examples
        --------
        >>> m1, m2, g = sp.symbols("m1 m2 g")
        >>> weights = [Vector.unit("N", "y") * (-m * g) for m in (m1, m2)]
        >>> Vector.sum(weights) == weights[0] + weights[1]
        True
        >>> Vector.sum([Vector.unit("N", "x"), -Vector.unit("N", "x")]).parts
        ()
        """
        by_frame: dict = {}
        for vector in vectors:
            for frame, comps in vector.parts:
                by_frame.setdefault(frame, []).append(comps)
        return Vector(tuple((frame, tuple(sp.Add(*terms) for terms in zip(*comps)))
                            for frame, comps in by_frame.items())).prune()

    def __neg__(self) -> "Vector":
        return Vector(tuple((f, tuple(-c for c in comps)) for f, comps in self.parts))

    def __sub__(self, other: "Vector") -> "Vector":
        if not isinstance(other, Vector):
            return NotImplemented
        return self + (-other)

    def __mul__(self, scalar) -> "Vector":
        if isinstance(scalar, Vector):
            return NotImplemented
        scalar = sp.sympify(scalar)
        return Vector(tuple((f, tuple(scalar * c for c in comps))
                            for f, comps in self.parts)).prune()

    __rmul__ = __mul__

    def __truediv__(self, scalar) -> "Vector":
        scalar = sp.sympify(scalar)
        if scalar == 0:
            raise ZeroDivisionError("a vector divided by zero")
        return self * (1 / scalar)

    def applyfunc(self, func) -> "Vector":
        """Apply ``func`` to every component (e.g. a substitution)."""
        return Vector(tuple((f, tuple(func(c) for c in comps))
                            for f, comps in self.parts)).prune()

    def free_symbols(self) -> set:
        return set().union(*(c.free_symbols for _, comps in self.parts for c in comps))

    def atoms(self, *types) -> set:
        return set().union(*(sp.sympify(c).atoms(*types)
                             for _, comps in self.parts for c in comps))
