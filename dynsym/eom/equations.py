"""The value every method returns: ``M(q, q', t) q'' = f(q, q', t)``.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants m, g, l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... gravity -g*N.y
... eom lagrange
... ''')
>>> from dynsym.eom import derive_eom
>>> eom = derive_eom(m)
>>> eom.mass_matrix, eom.forcing
(Matrix([[l**2*m]]), Matrix([[-g*l*m*cos(theta(t))]]))
>>> eom.to_dict()["coordinates"]
['theta']
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from typing import Callable

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.symbols import derivative
from ..output.printing import text
from ..queries.simplify import Fourier, collected, fits, textbook, tidy, within_budget


@dataclass(frozen=True)
class Deferred:
    """A matrix still in the derivation's algebra, converted to sympy when first read."""

    raw: object
    convert: Callable
    varying: frozenset = frozenset()   # the state's symbols in ``raw``, when symengine


def _realize(matrix) -> sp.ImmutableMatrix:
    return matrix.convert(matrix.raw) if isinstance(matrix, Deferred) else matrix


def _textbook(matrix, label: Callable) -> tuple[sp.ImmutableMatrix, tuple]:
    """Every entry in textbook form (:func:`~dynsym.queries.simplify.collected`), in
    symengine straight from the derivation when the matrix is still there; and the labels
    (``label(i, j)``) of the entries left as derived (over the budget)."""
    if isinstance(matrix, Deferred) and matrix.varying:
        fourier = Fourier()
        raw = matrix.raw
        entries = [[collected(raw[i, j], matrix.varying, fourier) for j in range(raw.cols)]
                   for i in range(raw.rows)]
        kept = tuple(label(i, j) for i in range(raw.rows) for j in range(raw.cols)
                     if not within_budget(raw[i, j]))
        return sp.ImmutableMatrix(matrix.convert(type(raw)(entries))), kept
    realized = _realize(matrix)
    return sp.ImmutableMatrix(realized.applyfunc(textbook)), tuple(
        label(i, j) for i in range(realized.rows) for j in range(realized.cols)
        if not fits(realized[i, j]))


@dataclass(frozen=True, eq=False)
class EquationsOfMotion:
    """``mass_matrix * [q1'', q2'', ...]^T = forcing``, with coordinates as functions of t.

    With constraints, the last rows are the constraints at acceleration level; Lagrange's
    equations then also carry multipliers, appended to the unknowns. Where frames declare
    generalized speeds, the unknowns are the speeds' rates ``u'`` and ``kinematics`` gives
    the coordinates' rates ``q' = W(q) u``.

    Attributes
    ----------
    method : str
        ``"kane"``, ``"lagrange"`` or ``"newton"``.
    coordinates : tuple
        The generalized coordinates ``q_i(t)``, in the model's order (the rows' order).
    mass_matrix : sympy.ImmutableMatrix
    forcing : sympy.ImmutableMatrix
        A column.
    as_derived : tuple
        After :meth:`simplified`, the entries left as derived because their expansion
        exceeds the budget (:data:`~dynsym.queries.simplify.EXPANDED_TERMS`), labelled
        ``"M[i,j]"`` and ``"f[i]"`` from 1.

    The matrices may be given :class:`Deferred`: they stay in the derivation's (fast)
    algebra until first read.
    """

    method: str
    coordinates: tuple
    _mass: object
    _forcing: object
    multipliers: tuple = ()
    speeds: tuple = ()             # default: the coordinates' rates
    kinematics: tuple = ()         # (q', expression in the speeds) where speeds are declared
    as_derived: tuple = ()         # labels of entries too large to simplify ("M[1,2]", "f[3]")

    @functools.cached_property
    def mass_matrix(self) -> sp.ImmutableMatrix:
        return _realize(self._mass)

    @functools.cached_property
    def forcing(self) -> sp.ImmutableMatrix:
        return _realize(self._forcing)

    @property
    def generalized_speeds(self) -> tuple:
        """``u``: the coordinates' rates, or the declared speeds that replace some."""
        return self.speeds or tuple(derivative(q, 1) for q in self.coordinates)

    @property
    def accelerations_symbols(self) -> tuple:
        """``u'`` (``q''`` unless speeds are declared), the unknowns of the rows."""
        return tuple(derivative(u, 1) for u in self.generalized_speeds)

    @property
    def unknowns(self) -> tuple:
        """``q1'', ..., qn''`` and then the multipliers, if any."""
        return self.accelerations_symbols + self.multipliers

    def rows(self) -> sp.Matrix:
        """``M x - f`` with ``x`` the :attr:`unknowns`: each row is one equation ``= 0``."""
        return sp.Matrix(self.mass_matrix) * sp.Matrix(self.unknowns) - sp.Matrix(self.forcing)

    def row(self, coordinate) -> sp.Expr:
        """The equation (``= 0``) of one coordinate (or of one declared speed)."""
        speeds = list(self.generalized_speeds)
        key = coordinate if coordinate in speeds else derivative(coordinate, 1)
        if key not in speeds:
            raise ValueError(f"{coordinate} has no equation of its own (its rate follows from "
                             "declared speeds)")
        return self.rows()[speeds.index(key)]

    def accelerations(self, simplify: bool = True) -> tuple:
        """``q'' = M^-1 f``, solved symbolically (small systems).

        Raises
        ------
        ModelError
            If the mass matrix is singular for every state.
        """
        m = sp.Matrix(self.mass_matrix)
        if sp.simplify(m.det()) == 0:
            zero_rows = [text(u.expr if isinstance(u, sp.Derivative) else u)
                         for u, row in zip(self.generalized_speeds, m.tolist())
                         if all(sp.simplify(e) == 0 for e in row)]
            hint = (f"no mass moves with {', '.join(zero_rows)}: a massless coordinate; "
                    "eliminate it or give it mass") if zero_rows else None
            raise ModelError(Diagnostic("the mass matrix is singular", hint=hint))
        solution = m.LUsolve(sp.Matrix(self.forcing))[:len(self.coordinates)]
        return tuple(tidy(e) if simplify else e for e in solution)

    def simplified(self) -> "EquationsOfMotion":
        """The same equations with every entry simplified."""
        mass, mass_kept = _textbook(self._mass, lambda i, j: f"M[{i + 1},{j + 1}]")
        forcing, forcing_kept = _textbook(self._forcing, lambda i, _: f"f[{i + 1}]")
        return replace(self, _mass=mass, _forcing=forcing, as_derived=mass_kept + forcing_kept)

    def to_dict(self) -> dict:
        """The JSON contract: ``method``, ``coordinates`` (names), ``mass_matrix``,
        ``forcing`` (sympy ``str`` syntax, coordinates as functions of t)."""
        out = {"method": self.method,
               "coordinates": [str(q.func) for q in self.coordinates],
               "mass_matrix": [[str(e) for e in row] for row in self.mass_matrix.tolist()],
               "forcing": [str(e) for e in self.forcing]}
        if self.multipliers:
            out["multipliers"] = [str(m) for m in self.multipliers]
        if self.as_derived:
            out["as_derived"] = list(self.as_derived)
        if self.kinematics:
            out["speeds"] = [str(u) for u in self.generalized_speeds]
            out["kinematic_equations"] = [{"rate": str(r), "value": str(v)}
                                          for r, v in self.kinematics]
        return out
