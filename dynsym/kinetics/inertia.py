"""Inertia tensors: the seed's appendices A-G, and a table of standard shapes.

Products of inertia are defined positively, ``I_xy = integral of x*y dm`` (B.1), and enter
the tensor with a minus sign (F.4):

    [I] = [[ Ixx, -Ixy, -Izx],
           [-Ixy,  Iyy, -Iyz],
           [-Izx, -Iyz,  Izz]]

- parallel axes from the mass centre (C.3, C.5): ``I_O = I_G + m (|d|^2 E - d d^T)``;
- inclined axes (D.5, G): ``[I'] = L [I] L^T`` with ``L`` the direction cosines of the new
  axes in the old;
- principal moments and axes: the eigen-decomposition of ``[I]`` (G).

Examples
--------
>>> import sympy as sp
>>> m, l = sp.symbols("m l", positive=True)
>>> SHAPES["rod"].tensor(m, (l,)).diagonal()
Matrix([[0, l**2*m/12, l**2*m/12]])
>>> parallel_axis(SHAPES["rod"].tensor(m, (l,)), m, (l/2, 0, 0))[2, 2]
l**2*m/3
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import sympy as sp

from ..expr.simplify import positive_sample

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def tensor(ixx, iyy, izz, ixy=0, iyz=0, izx=0) -> sp.Matrix:
    """The inertia matrix from moments and positively defined products (the seed's F.4)."""
    return sp.Matrix([[ixx, -ixy, -izx], [-ixy, iyy, -iyz], [-izx, -iyz, izz]])


def _axisymmetric(axial, transverse, axis: str) -> sp.Matrix:
    moments = [transverse] * 3
    moments[AXIS_INDEX[axis]] = axial
    return sp.diag(*moments)


@dataclass(frozen=True)
class Shape:
    """A homogeneous body whose central principal moments are known in closed form.

    ``dims`` names the dimensions it takes; ``axis`` is the default symmetry axis for
    axisymmetric shapes (``None`` for the others); ``moments(m, dims, axis)`` gives the
    tensor about the mass centre in the body's axes.
    """

    name: str
    dims: tuple[str, ...]
    axis: str | None
    moments: Callable
    doc: str

    def tensor(self, mass, dims, axis: str | None = None) -> sp.Matrix:
        return self.moments(mass, tuple(sp.sympify(d) for d in dims), axis or self.axis)


def _box(m, d, axis):
    a, b, c = d
    return sp.diag(m * (b**2 + c**2) / 12, m * (a**2 + c**2) / 12, m * (a**2 + b**2) / 12)


def _plate(m, d, axis):
    a, b = d
    return sp.diag(m * b**2 / 12, m * a**2 / 12, m * (a**2 + b**2) / 12)


#: Standard shapes, as data (checked by tests: every tensor positive (semi)definite and the
#: perpendicular-axis theorem for the plane ones).
SHAPES: dict[str, Shape] = {s.name: s for s in (
    Shape("rod", ("l",), "x", lambda m, d, ax: _axisymmetric(0, m * d[0]**2 / 12, ax),
          "slender rod of length l along its axis (default x)"),
    Shape("disc", ("r",), "z", lambda m, d, ax: _axisymmetric(m * d[0]**2 / 2,
                                                              m * d[0]**2 / 4, ax),
          "thin disc of radius r, symmetry axis default z"),
    Shape("ring", ("r",), "z", lambda m, d, ax: _axisymmetric(m * d[0]**2, m * d[0]**2 / 2, ax),
          "thin ring (hoop) of radius r, symmetry axis default z"),
    Shape("cylinder", ("r", "h"), "z",
          lambda m, d, ax: _axisymmetric(m * d[0]**2 / 2,
                                         m * (3 * d[0]**2 + d[1]**2) / 12, ax),
          "solid cylinder of radius r and length h, axis default z"),
    Shape("cone", ("r", "h"), "z",
          lambda m, d, ax: _axisymmetric(3 * m * d[0]**2 / 10,
                                         3 * m * (4 * d[0]**2 + d[1]**2) / 80, ax),
          "solid right circular cone of base radius r and height h, about its mass centre "
          "(h/4 above the base), axis default z"),
    Shape("sphere", ("r",), None, lambda m, d, ax: sp.eye(3) * 2 * m * d[0]**2 / 5,
          "solid sphere of radius r"),
    Shape("shell", ("r",), None, lambda m, d, ax: sp.eye(3) * 2 * m * d[0]**2 / 3,
          "thin spherical shell of radius r"),
    Shape("box", ("a", "b", "c"), None, _box, "box with sides a, b, c along x, y, z"),
    Shape("plate", ("a", "b"), None, _plate,
          "thin rectangular plate with sides a along x and b along y"),
)}


def parallel_axis(central: sp.Matrix, mass, offset) -> sp.Matrix:
    """Inertia about a point at ``offset`` (components, same axes) from the mass centre:
    ``I_O = I_G + m (|d|^2 E - d d^T)`` (C.3, C.5)."""
    d = sp.Matrix(offset)
    return sp.Matrix(central) + mass * ((d.T * d)[0] * sp.eye(3) - d * d.T)


def rotate_axes(inertia: sp.Matrix, directions: sp.Matrix) -> sp.Matrix:
    """The tensor in new axes: ``L I L^T`` where row ``i`` of ``directions`` is the new
    axis ``i`` in the old components (D.5, G; the seed's ``l_ab = e_a . e'_b``)."""
    L = sp.Matrix(directions)
    return L * sp.Matrix(inertia) * L.T


def principal(inertia: sp.Matrix):
    """Principal moments (ascending; symbolic ones as they are at a positive sample of
    their symbols, :func:`~dynsym.expr.simplify.positive_sample`) and unit axes (as
    matrix rows, in that order), numerically for a numeric tensor and symbolically where
    sympy can.

    Examples
    --------
    >>> moments, axes = principal(tensor(2, 3, 4))
    >>> moments
    [2, 3, 4]
    >>> a = sp.Symbol("a", positive=True)
    >>> principal(tensor(2*a, a, 3*a))[0]
    [a, 2*a, 3*a]
    """
    m = sp.Matrix(inertia)
    if all(e.is_number for e in m) and any(e.has(sp.Float) for e in m):
        values, vectors = np.linalg.eigh(np.array(m.evalf().tolist(), dtype=float))
        return [sp.Float(v) for v in values], sp.Matrix(vectors.T.tolist())
    pairs = []
    for value, multiplicity, vectors in m.eigenvects():
        basis = sp.GramSchmidt(vectors, orthonormal=True)
        pairs.extend((sp.simplify(value), v) for v in basis)
    pairs.sort(key=lambda p: float(sp.re(sp.N(p[0].subs(positive_sample(p[0]))))))
    return [p[0] for p in pairs], sp.Matrix([list(p[1].T) for p in pairs])
