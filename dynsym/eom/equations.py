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
from ..output.printing import SympyText, sympy_text, text
from ..output.signs import SignOrder, textbook_signs
from ..expr.collection import collected_entries, fits, textbook
from ..expr.simplify import tidy


def still_rates(speeds, null) -> tuple:
    """``((speed, rate), ...)``: a null vector ``null`` of the mass matrix (numbers, one
    per speed) as rates that move no mass, the largest 1 in size and the first positive,
    the zero ones left out.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, z = sp.symbols("x y z")
    >>> still_rates([x, y, z], [-0.5, 0.0, 0.25])
    ((x, 1.0), (z, -0.5))
    """
    null = [float(r) for r in null]
    largest = max(map(abs, null), default=0.0)
    if not largest:
        return ()
    first = next(r for r in null if abs(r) > 1e-9 * largest)
    scale = largest if first > 0 else -largest
    return tuple((u, r / scale) for u, r in zip(speeds, null) if abs(r) > 1e-9 * largest)


#: Why a mass matrix is singular when it is regular in other states (the configuration's
#: fault) or with other values of the constants (theirs), by the ``cause`` of
#: :func:`singular_mass`.
SINGULAR_CAUSES = {
    "state": "in this state, unlike in others: a singular configuration, such as a length "
             "or radius that vanishes here or Euler angles at gimbal lock; start away from it",
    "constants": "with these values of the constants, unlike with others (two lengths "
                 "equal, a length or mass zero); check the values"}


def singular_mass(mass_matrix: sp.Matrix, coordinates, where: str = "",
                  still: tuple = (), cause: str = "model") -> Diagnostic:
    """What is wrong with a singular mass matrix (its rows in the order of
    ``coordinates``): the coordinates no mass moves with, if it is that; else, given
    ``still`` (``(speed, rate), ...``: rates that move no mass, a null vector), those.
    The ``cause`` is the model's (``"model"``), or, where the matrix of one state is
    regular in others or with other constants, the state's or the constants' values
    (:data:`SINGULAR_CAUSES`).

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, m = sp.symbols("x y m")
    >>> print(singular_mass(sp.Matrix([[m, 0], [0, 0]]), [x, y]).hint)
    no mass moves with y: a massless coordinate; eliminate it or give it mass
    >>> print(singular_mass(sp.Matrix([[m, 0], [0, 0]]), [x, y], cause="state").hint)
    no mass moves with y in this state, unlike in others: a singular configuration, such as a length or radius that vanishes here or Euler angles at gimbal lock; start away from it
    """
    zero_rows = [text(q) for q, row in zip(coordinates, mass_matrix.tolist())
                 if all(sp.simplify(e) == 0 for e in row)]
    hint = (f"no mass moves with {', '.join(zero_rows)}" + (
        f" {SINGULAR_CAUSES[cause]}" if cause in SINGULAR_CAUSES
        else ": a massless coordinate; eliminate it or give it mass")) if zero_rows else None
    if still and not zero_rows:
        rates = ", ".join(f"{text(speed)} = {rate:.3g}" for speed, rate in still)
        names = " and ".join(text(speed.expr if isinstance(speed, sp.Derivative) else speed)
                             for speed, _ in still)
        hint = f"no mass moves at the rates {rates} with the others at rest" + (
            f" {SINGULAR_CAUSES[cause]}" if cause in SINGULAR_CAUSES
            else f": {names} do not move the masses independently; a coordinate too many, "
                 "or two along one axis")
    return Diagnostic(f"the mass matrix is singular{where}", hint=hint)


@dataclass(frozen=True)
class Deferred:
    """A matrix still in the derivation's algebra, converted to sympy when first read;
    ``convert_with(raw, table)`` converts it with model objects replaced by values."""

    raw: object
    convert: Callable
    varying: frozenset = frozenset()   # the state's symbols in ``raw``, when symengine
    convert_with: Callable | None = None


def _realize(matrix) -> sp.ImmutableMatrix:
    return matrix.convert(matrix.raw) if isinstance(matrix, Deferred) else matrix


def _realized_with(matrix, table: dict) -> sp.ImmutableMatrix:
    """``_realize(matrix).xreplace(table)``, in one conversion where ``matrix`` is still
    deferred."""
    if isinstance(matrix, Deferred) and matrix.convert_with is not None:
        return matrix.convert_with(matrix.raw, table)
    return sp.ImmutableMatrix(_realize(matrix)).xreplace(table)


@dataclass(frozen=True)
class Equation:
    """One printed equation of motion, ``sum_j M_ij x_j = f_i``.

    Attributes
    ----------
    label : str
        The coordinate (or declared speed) whose equation it is, or ``"constraint k"``.
    terms : tuple
        ``(M_ij, x_j)`` for the nonzero coefficients, ``x`` the unknowns (the rates of the
        speeds, then the multipliers).
    right : sympy.Expr
        ``f_i``.
    is_constraint : bool
        A constraint at acceleration level (the last rows).
    """

    label: str
    terms: tuple
    right: sp.Expr
    is_constraint: bool = False

    @property
    def left(self) -> sp.Expr:
        """``sum_j M_ij x_j``."""
        return sp.Add(*(m * x for m, x in self.terms))


def _name(speed) -> str:
    """``x`` for ``x'`` (a coordinate's rate), ``w`` for a declared speed ``w``."""
    return str((speed.expr if isinstance(speed, sp.Derivative) else speed).func)


def _textbook(matrix, label: Callable) -> tuple[sp.ImmutableMatrix, tuple]:
    """Every entry in textbook form (:func:`~dynsym.expr.collection.collected`, its sums'
    signs by :func:`~dynsym.output.signs.textbook_signs`), in
    symengine straight from the derivation when the matrix is still there; and the labels
    (``label(i, j)``) of the entries left as derived (over the budget)."""
    order, signed = SignOrder(), {}
    if isinstance(matrix, Deferred) and matrix.varying:
        raw = matrix.raw
        entries, kept = collected_entries(
            [raw[i, j] for i in range(raw.rows) for j in range(raw.cols)], matrix.varying)
        rows = [entries[i * raw.cols:(i + 1) * raw.cols] for i in range(raw.rows)]
        converted = sp.ImmutableMatrix(matrix.convert(type(raw)(rows)))
        return converted.applyfunc(lambda e: textbook_signs(e, order, done=signed)), tuple(
            label(*divmod(k, raw.cols)) for k in kept)
    realized = _realize(matrix)
    return sp.ImmutableMatrix(realized.applyfunc(
        lambda e: textbook_signs(textbook(e), order, done=signed))), tuple(
        label(i, j) for i in range(realized.rows) for j in range(realized.cols)
        if not fits(realized[i, j]))


def solved_for(rows, unknowns) -> dict:
    """``{unknown: value}`` from the equations ``rows`` (each ``= 0``), linear in the
    ``unknowns`` (derivatives of coordinates, multipliers), when they fix each one; else
    ``{}``.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate
    >>> x, y = coordinate("x"), coordinate("y")
    >>> solved_for([derivative(x, 2) - 2*derivative(y, 2) - 1], [derivative(x, 2)])
    {Derivative(x(t), (t, 2)): 2*Derivative(y(t), (t, 2)) + 1}
    """
    dummies = [sp.Dummy() for _ in unknowns]
    frozen = [sp.sympify(r).xreplace(dict(zip(unknowns, dummies))) for r in rows]
    A, b = sp.linear_eq_to_matrix(frozen, dummies)
    if A.shape[0] != A.shape[1] or A.det() == 0:
        return {}
    return dict(zip(unknowns, A.LUsolve(b)))


@dataclass(frozen=True, eq=False)
class EquationsOfMotion:
    """``mass_matrix * [q1'', q2'', ...]^T = forcing``, with coordinates as functions of t.

    With constraints, the last rows are the constraints at acceleration level; Lagrange's
    equations then also carry multipliers, appended to the unknowns. Where frames declare
    generalized speeds, the unknowns are the speeds' rates ``u'`` and ``kinematics`` gives
    the coordinates' rates ``q' = W(q) u``. :meth:`equations` gives the rows as every
    output format prints them.

    Attributes
    ----------
    method : str
        ``"kane"``, ``"lagrange"`` or ``"newton"``.
    coordinates : tuple
        The generalized coordinates ``q_i(t)``, in the model's order (the rows' order).
    mass_matrix : sympy.ImmutableMatrix
    forcing : sympy.ImmutableMatrix
        A column.
    row_speeds : tuple
        The speed each row before the constraints' is the equation of (default: every
        generalized speed in order; with constraints projected, only the independent
        speeds have rows). :attr:`labels` names every row.
    as_derived : tuple
        After :meth:`simplified`, the entries left as derived because their expansion
        exceeds the budget (:data:`~dynsym.expr.budget.EXPANDED_TERMS`), labelled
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
    row_speeds: tuple = ()         # the speed of each row before the constraints' (default: u)
    as_derived: tuple = ()         # labels of entries too large to simplify ("M[1,2]", "f[3]")

    @functools.cached_property
    def mass_matrix(self) -> sp.ImmutableMatrix:
        return _realize(self._mass)

    @functools.cached_property
    def forcing(self) -> sp.ImmutableMatrix:
        return _realize(self._forcing)

    def matrices_with(self, table: dict) -> tuple:
        """``(mass_matrix, forcing)`` with the model objects of ``table`` (functions of
        time, rates, constants) replaced by their values: what generated code evaluates,
        converted straight from the derivation's algebra when it is symengine."""
        return _realized_with(self._mass, table), _realized_with(self._forcing, table)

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

    @property
    def equation_speeds(self) -> tuple:
        """The speed whose equation each row is, for the rows before the constraints'
        (with constraints, Kane's and Newton-Euler's keep the independent speeds' rows)."""
        return self.row_speeds or self.generalized_speeds

    @property
    def dependent_accelerations(self) -> tuple:
        """The accelerations of the speeds without a row of their own (with constraints,
        Kane's and Newton-Euler's rows are the independent speeds'; Lagrange's keep one
        per coordinate, with multipliers): the constraint rows fix them."""
        rows = self.equation_speeds
        return tuple(derivative(u, 1) for u in self.generalized_speeds if u not in rows)

    def constraint_rows(self) -> tuple:
        """The constraint rows (each ``= 0``, at acceleration level), after the others."""
        return tuple(self.rows()[len(self.equation_speeds):])

    def _repr_latex_(self) -> str:
        """The rows as every output prints them, in dot notation (Jupyter's display)."""
        from ..output.result_latex import eom_rows    # the LaTeX printer, loaded by a display
        return "$\\displaystyle \\begin{aligned}" + " \\\\\n".join(eom_rows(self)) \
            + "\\end{aligned}$"

    def equations(self) -> tuple[Equation, ...]:
        """Every row ``M x = f`` as an :class:`Equation`, labelled: the one source of the
        equations every output format prints (multipliers and constraint rows included).

        Examples
        --------
        >>> import dynsym
        >>> from dynsym.eom import derive_eom
        >>> eom = derive_eom(dynsym.parse('''
        ... constants m, g, l
        ... coordinates x, y
        ... frame N
        ... point O
        ... point P = O + x*N.x + y*N.y
        ... particle P, mass m
        ... gravity -g*N.y
        ... constraint x^2 + y^2 = l^2
        ... eom lagrange'''))
        >>> [e.label for e in eom.equations()]
        ['x', 'y', 'constraint 1']
        >>> eom.equations()[0].left
        -2*lambda_1*x(t) + m*Derivative(x(t), (t, 2))
        """
        unknowns, speeds = self.unknowns, len(self.equation_speeds)
        return tuple(
            Equation(label, tuple((m, x) for m, x in zip(row, unknowns) if m != 0), f,
                     is_constraint=i >= speeds)
            for i, (label, row, f) in enumerate(zip(self.labels, self.mass_matrix.tolist(),
                                                     self.forcing)))

    @property
    def labels(self) -> tuple:
        """What each row is the equation of: a speed (``q`` for ``q'``, ``w1`` for a declared
        speed), then ``constraint k`` for the constraint rows."""
        speeds = self.equation_speeds
        return tuple(_name(u) for u in speeds) + tuple(
            f"constraint {k + 1}" for k in range(self.mass_matrix.shape[0] - len(speeds)))

    def rows(self) -> sp.Matrix:
        """``M x - f`` with ``x`` the :attr:`unknowns`: each row is one equation ``= 0``."""
        return sp.Matrix(self.mass_matrix) * sp.Matrix(self.unknowns) - sp.Matrix(self.forcing)

    def row(self, coordinate) -> sp.Expr:
        """The equation (``= 0``) of one coordinate (or of one declared speed)."""
        speeds = self.generalized_speeds
        key = coordinate if coordinate in speeds else derivative(coordinate, 1)
        if key not in speeds:
            raise ValueError(f"{text(coordinate)} has no equation of its own (its rate "
                             "follows from declared speeds)")
        if key not in self.equation_speeds:
            raise ValueError(f"{text(coordinate)} has no equation of its own (its rate is a "
                             "dependent speed, fixed by the constraints; Lagrange's equations "
                             "keep one row per coordinate)")
        return self.rows()[self.equation_speeds.index(key)]

    def accelerations(self, simplify: bool = True) -> tuple:
        """``q'' = M^-1 f``, solved symbolically (small systems).

        Raises
        ------
        ModelError
            If the mass matrix is singular for every state.
        """
        m = sp.Matrix(self.mass_matrix)
        if sp.simplify(m.det()) == 0:
            raise ModelError(singular_mass(m, [u.expr if isinstance(u, sp.Derivative) else u
                                               for u in self.generalized_speeds]))
        solution = m.LUsolve(sp.Matrix(self.forcing))[:len(self.coordinates)]
        return tuple(tidy(e) if simplify else e for e in solution)

    def simplified(self) -> "EquationsOfMotion":
        """The same equations with every entry simplified (once: the result is kept)."""
        return self._simplified

    @functools.cached_property
    def _simplified(self) -> "EquationsOfMotion":
        mass, mass_kept = _textbook(self._mass, lambda i, j: f"M[{i + 1},{j + 1}]")
        forcing, forcing_kept = _textbook(self._forcing, lambda i, _: f"f[{i + 1}]")
        return replace(self, _mass=mass, _forcing=forcing, as_derived=mass_kept + forcing_kept)

    def to_dict(self) -> dict:
        """The JSON contract: ``method``, ``coordinates`` (names), ``mass_matrix``,
        ``forcing`` (sympy ``str`` syntax, coordinates as functions of t); ``rows`` (what
        each row is the equation of, as the text prints it) where the rows are not one per
        coordinate in order, ``multipliers`` where there are any."""
        printer = SympyText()          # one for all entries: they share subexpressions

        def shown(expr) -> str:
            return sympy_text(expr, printer)

        out = {"method": self.method,
               "coordinates": [str(q.func) for q in self.coordinates],
               "mass_matrix": [[shown(e) for e in row] for row in self.mass_matrix.tolist()],
               "forcing": [shown(e) for e in self.forcing]}
        if list(self.labels) != out["coordinates"]:
            out["rows"] = list(self.labels)
        if self.multipliers:
            out["multipliers"] = [shown(m) for m in self.multipliers]
        if self.as_derived:
            out["as_derived"] = list(self.as_derived)
        if self.kinematics:
            out["speeds"] = [shown(u) for u in self.generalized_speeds]
            out["kinematic_equations"] = [{"rate": shown(r), "value": shown(v)}
                                          for r, v in self.kinematics]
        return out
