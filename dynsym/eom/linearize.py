"""Linearization about an operating point: the matrices, natural frequencies, stability.

With the equations of motion ``R(q, u, a, t) = M a - f = 0``, the linearized equations
about ``(q0, u0, a0)`` (rates and accelerations zero unless the instant gives them) are
``M0 da + C0 du + K0 dq = -R0`` with ``M0 = dR/da``, ``C0 = dR/du``, ``K0 = dR/dq`` at the
operating point; ``-R0`` is the constant forcing (zero at an equilibrium), which shifts
the equilibrium by ``K0^-1 (-R0)`` (the seed's 4.7, 4.8). Natural frequencies solve
``det(K0 + i w G0 - w^2 M0) = 0``, ``G0`` the gyroscopic (skew) part of ``C0``; a singular ``M0`` (a massless coordinate, the seed's 2.3) only
removes infinite roots. Eigenvalues of the first-order state matrix
``[[0, I], [-M0^-1 K0, -M0^-1 C0]]`` decide stability.

Examples
--------
>>> import dynsym, sympy as sp
>>> m = dynsym.parse('''
... constants m, g, l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... gravity g*N.x
... instant down: theta = 0
... ''')
>>> natural_frequencies(m, dict(m.instant("down").values))
[sqrt(g/l)]
"""

from __future__ import annotations

import math

import numpy as np
import symengine as se
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.matrices.exceptions import NonInvertibleMatrixError

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..model.symbols import derivative
from ..expr.instant import at_instant, split_decimals
from ..expr.roots import polynomial_roots
from ..expr.simplify import positive_sample, tidy
from . import derive_eom
from .equations import singular_mass, still_rates
from .inputs import input_point, with_input_values
from .reduction import UNDEFINED, linear_model
from .sampling import changes_with
from .spectrum import eigenvalues as exact_zeros
from .state import State, differentiates_exactly


def _check(model: Model):
    if model.constraints:
        raise ModelError(Diagnostic("the matrices M0, C0, K0 of a constrained model are not "
                                    "defined in its coordinates",
                                    hint="state_matrix and eigenvalues (and dynsym "
                                         "linearize, with B) linearize it in the "
                                         "independent states"))


def operating_point(model: Model, values: dict, state: State, used=None) -> dict:
    """The instant's values completed into an operating point: every coordinate must be
    given (or, with the frozen expressions ``used``, every one they depend on: a
    precessing gyroscope's azimuth and spin angle may be left out); its rate and
    acceleration are zero unless given, also in the values given in terms of them (a
    steady rate a solve found from an equation holding an acceleration the instant left
    out). Other values (time, constants, prescribed functions and their rates) are kept."""
    absent = [(c, q) for c, q in zip(state.coordinates, state.q) if c not in values]
    missing = [str(c.func) for c, q in absent        # sampled only for those not given
               if used is None or _depends_on(used, q)]
    if missing:
        raise ModelError(Diagnostic("the operating point gives no value for "
                                    + ", ".join(missing),
                                    hint="give every coordinate at the instant"))
    zero = {rate: sp.Integer(0) for c in state.coordinates
            for rate in (derivative(c, 1), derivative(c, 2)) if rate not in values}
    return {**{k: sp.sympify(v).subs(zero) for k, v in values.items()}, **zero}


def _depends_on(exprs, symbol, samples: int = 2) -> bool:
    """Whether any of ``exprs`` changes with ``symbol`` at ``samples`` random points
    (:func:`~dynsym.eom.sampling.changes_with`); an entry without a number there counts
    as depending on it."""
    exprs = [e for e in exprs if e.has(symbol)]
    if not exprs:
        return False
    others = sorted(set().union(*(e.free_symbols | e.atoms(sp.Derivative, AppliedUndef)
                                  for e in exprs)) - {symbol}, key=str)
    names = [symbol] + others

    def evaluate(x):
        values = dict(zip(names, (sp.Float(v) for v in x)))
        return np.array([complex(e.xreplace(values)) for e in exprs])
    return changes_with(evaluate, lambda rng: np.concatenate(
        [rng.uniform(-2, 2, 1), rng.uniform(0.5, 2, len(others))]), 0, samples)


def _at_point(model: Model, state: State, point: dict, matrix, given=None):
    """``there([symbols])``: the frozen ``matrix`` (or its Jacobian in ``symbols``) at the
    operating point, each entry thawed, the constants ``given`` (by default the model's
    given values) put in and simplified (rates never lost). In symengine where the model
    allows and the point's keys, frozen, are symbols: differentiating and substituting in
    sympy, entry by entry, took most of a linearization's time (the 20-link pendulum's
    1200 entries: a minute); else in sympy."""
    given = model.given_values if given is None else given
    frozen = {state.freeze(k): state.freeze(v) for k, v in point.items()}
    if not (state.fast and all(isinstance(k, sp.Symbol) for k in frozen)
            and all(differentiates_exactly(e) for e in matrix)):
        def there(symbols=None):
            found = matrix if symbols is None else matrix.jacobian(list(symbols))
            return found.applyfunc(lambda e: tidy(at_instant(state.thaw(e), point, given)))
        return there
    values = {se.sympify(k): se.sympify(v) for k, v in frozen.items()}
    raw = se.Matrix([[se.sympify(e) for e in row] for row in matrix.tolist()])

    def there(symbols=None):
        found = raw if symbols is None else raw.jacobian(se.Matrix([se.sympify(x)
                                                                    for x in symbols]))
        found, memo = found.subs(values), {}
        return sp.Matrix(found.rows, found.cols, [
            tidy(at_instant(state.back(e, memo), {}, given)) for e in found])
    return there


def _operating(model: Model, values: dict) -> tuple:
    """``(state, residual, point)``: the frozen equations ``R`` and the operating point
    (the inputs 0 there unless given)."""
    state = State.of(model)
    residual = with_input_values(model, sp.Matrix([state.freeze(r)
                                                   for r in derive_eom(model).rows()]))
    return state, residual, {**dict.fromkeys(model.input_symbols, 0),
                             **operating_point(model, input_point(model, values), state,
                                               residual)}


def linear_matrices(model: Model, values: dict, inputs: bool = False, given=None):
    """``(M0, C0, K0, R0)`` at the operating point, with functions of time thawed; with
    ``inputs``, also ``F0 = dR/dr`` for the model's inputs ``r`` (zero there unless the
    instant or the model gives them values; a function input's column is the derivative
    in its value, :mod:`dynsym.eom.inputs`); ``given``, the constants' values put in
    (by default the model's)."""
    _check(model)
    state, residual, point = _operating(model, values)
    there = _at_point(model, state, point, residual, given)
    matrices = there(state.a), there(state.u), there(state.q), there()
    if any(m.has(sp.nan, sp.zoo, sp.oo, -sp.oo) for m in matrices):
        raise ModelError(UNDEFINED)
    if not inputs:
        return matrices
    return matrices + (there(model.input_symbols) if model.inputs else
                       sp.zeros(residual.rows, 0),)


def linearize(model: Model, expr, values: dict) -> sp.Expr:
    """First-order Taylor expansion of ``expr`` in the state about the operating point."""
    state = State.of(model)
    point = operating_point(model, values, state)
    there = _at_point(model, state, point, sp.Matrix([state.freeze(expr)]))
    result = there()[0]
    for variables in (state.q, state.u, state.a):
        at = _at_point(model, state, point, sp.Matrix(variables))()
        result += sum(slope * state.thaw(x - state.freeze(value))
                      for slope, x, value in zip(there(variables), variables, at))
    return tidy(result)


def _numeric(matrix) -> np.ndarray | None:
    try:
        return np.array(matrix.evalf().tolist(), dtype=float)
    except TypeError:
        return None


#: From this many coordinates on, numeric M0 and K0 give their frequencies as decimals, by
#: a generalized eigenvalue solver: the determinant's polynomial (of this degree in w^2)
#: has no closed-form roots, and expanding it took a minute at 20 coordinates.
NUMERIC_PENCIL = 5


def _decimals_by_name(model: Model) -> tuple:
    """``(given, decimals)``: the values to build a linearization with (``None``: all the
    model's) and the decimals kept by name in it, for the caller to put in (none in a
    model with constraints, whose linearization is built once with every value)."""
    others, decimals = split_decimals(model.given_values)
    if decimals and not model.constraints:
        return others, decimals
    return None, {}


def natural_frequencies(model: Model, values: dict) -> list:
    """Roots ``w`` of ``det(K0 + i w G0 - w^2 M0) = 0``, ascending, where ``G0`` is the
    skew-symmetric part of ``C0``: the gyroscopic coupling of a steady motion (a cyclic
    coordinate's Coriolis terms: a circular orbit's radial frequency is its orbital rate,
    not the imaginary ``sqrt(-3) Omega`` of ``det(K0 - w^2 M0)``). ``C0``'s symmetric part,
    the damping, is ignored: these are the undamped frequencies. As :func:`eigenvalues`,
    found with the constants given as decimals kept by name (the find puts them in after
    simplification: ``sqrt(9.81*k/(L0*k + 9.81*m))``, not ``3*sqrt(109*k/(100*L0*k +
    981*m))``), ordered at their values."""
    given, decimals = _decimals_by_name(model)
    M0, C0, K0, _ = linear_matrices(model, values, given=given)
    gyroscopic = ((C0 - C0.T) / 2).applyfunc(sp.simplify)
    if (gyroscopic.is_zero_matrix and M0.rows >= NUMERIC_PENCIL
            and (numeric := _numeric_pencil(M0.xreplace(decimals),
                                            K0.xreplace(decimals))) is not None):
        if not numeric:
            raise ModelError(_singular_pencil(State.of(model), M0, K0))
        return sorted((tidy(sp.sqrt(r)) for r in numeric),
                      key=lambda w: (complex(w).real, complex(w).imag))
    lam = sp.Dummy("lambda")
    polynomial = _frequency_polynomial(M0, gyroscopic, K0, lam)
    if polynomial.is_zero:
        raise ModelError(_singular_pencil(State.of(model), M0, K0))
    roots = sp.roots(polynomial, multiple=True)
    if len(roots) != polynomial.degree():
        numeric = [complex(r) for r in np.roots([complex(c) for c in polynomial.all_coeffs()])]
        roots = [sp.nsimplify(r.real) if abs(r.imag) < 1e-12 else sp.sympify(r)
                 for r in numeric]
    frequencies = [tidy(sp.sqrt(r)) for r in roots]
    return sorted(frequencies, key=lambda w: sp.N(
        (there := w.xreplace(decimals)).subs(positive_sample(there))).as_real_imag())


def _frequency_polynomial(M0, G0, K0, lam) -> sp.Poly:
    """``det(K0 + i w G0 - w^2 M0)`` as a polynomial in ``lam = w^2``: with ``s = i w``,
    ``det(K0 + s G0 + s^2 M0)`` is even in ``s`` where ``K0`` and ``M0`` are symmetric
    (the transpose turns ``s`` into ``-s``); ``s^2`` is ``-lam``. Where the odd powers stay
    (circulatory stiffness), ``G0`` is left out, as the damping is."""
    if not G0.is_zero_matrix:
        s = sp.Dummy("s")
        found = sp.Poly(sp.expand((K0 + s * G0 + s**2 * M0).det()), s)
        terms = found.terms()
        if all(k % 2 == 0 or sp.simplify(c) == 0 for (k,), c in terms):
            return sp.Poly(sum(c * (-lam) ** (k // 2) for (k,), c in terms if k % 2 == 0), lam)
    return sp.Poly(sp.expand((K0 - lam * M0).det()), lam)


#: A part of a numeric root below this fraction of the largest is zero to rounding.
ROUNDING = 1e-10


def rounded_roots(roots) -> list:
    """Numeric roots (complex numbers) as sympy decimals, in their order, each real or
    imaginary part smaller than :data:`ROUNDING` times the largest root's size taken as
    zero (a real root's imaginary rounding, a neutral mode's ``1e-17``): the one rule for
    the eigenvalues and the natural frequencies found in floating point.

    Examples
    --------
    >>> rounded_roots([2 + 1e-15j, 1e-14 - 3j, 0j])
    [2.00000000000000, -3.0*I, 0]
    """
    zero = ROUNDING * max(max((abs(r) for r in roots), default=0.0), 1e-300)

    def part(x):
        return sp.Float(x) if abs(x) >= zero else sp.Float(0)
    return [part(r.real) + sp.I * part(r.imag) for r in roots]


def _numeric_pencil(M0: sp.Matrix, K0: sp.Matrix) -> list | None:
    """The finite roots ``w^2`` of ``det(K0 - w^2 M0)`` as sympy decimals (real where
    their imaginary part is zero to rounding), when both matrices are numeric; ``[]`` for
    a pencil singular for every ``w`` (a massless coordinate's infinite root is left
    out); ``None`` when they hold symbols."""
    M, K = _numeric(M0), _numeric(K0)
    if M is None or K is None:
        return None
    import scipy.linalg               # only here: its import is a tenth of a second
    alpha, beta = scipy.linalg.eigvals(K, M, homogeneous_eigvals=True)
    scale = max(np.abs(K).max(initial=0.0), np.abs(M).max(initial=0.0), 1e-300)
    if np.any((np.abs(alpha) < 1e-12 * scale) & (np.abs(beta) < 1e-12 * scale)):
        return []
    finite = np.abs(beta) > 1e-12 * scale
    return rounded_roots(alpha[finite] / beta[finite])


def _singular_pencil(state: State, M0: sp.Matrix, K0: sp.Matrix) -> Diagnostic:
    """The problem of an operating point where ``det(K0 - w^2 M0)`` vanishes for every
    ``w`` (no frequency is defined), naming the coordinates without inertia or stiffness."""
    idle = [str(q.func) for i, q in enumerate(state.coordinates)
            if all(sp.simplify(e) == 0 for e in (*M0.row(i), *K0.row(i)))]
    which = (f": {', '.join(idle)} {'has' if len(idle) == 1 else 'have'} neither inertia "
             "nor stiffness there") if idle else ""
    return Diagnostic("det(K0 - w^2 M0) is zero for every w at the operating point, so no "
                      "natural frequency is defined" + which,
                      hint="the coordinates are singular at this configuration (as spherical "
                           "angles at the pole): linearize about another instant, or in "
                           "other coordinates")


def state_matrix(model: Model, values: dict, given=None) -> sp.Matrix:
    """``[[0, I], [-M0^-1 K0, -M0^-1 C0]]`` for the state ``(q, q')``; with declared
    speeds ``u`` (``q' = W(q) u``), for the state ``(q, u)`` with the kinematic equations'
    Jacobians ``[[d(W u)/dq, W]]`` on top (a body spinning about its first Euler axis turns
    the other two angles' perturbations at its rate); with constraints, in floating point,
    in the independent states (:mod:`dynsym.eom.reduction`); ``given`` as
    :func:`linear_matrices` says."""
    if model.constraints:
        return sp.Matrix(linear_model(model, values).matrix)
    M0, C0, K0, _ = linear_matrices(model, values, given=given)
    n = M0.rows
    bottom = -_solved(model, M0, K0.row_join(C0))       # [-M0^-1 K0, -M0^-1 C0], one LU
    state = State.of(model)
    if state.has_speeds:
        point = _operating(model, values)[2]
        rates = _at_point(model, state, point, sp.Matrix(state.rates), given)
        top = sp.Matrix.hstack(rates(state.q), rates(state.u))
    else:
        top = sp.Matrix.hstack(sp.zeros(n), sp.eye(n))
    return sp.Matrix.vstack(top, bottom).applyfunc(tidy)


def input_matrix(model: Model, values: dict) -> sp.Matrix:
    """``B = [[0], [-M0^-1 F0]]`` with ``F0 = dR/dr``: the state ``(q, q')`` changes as
    ``A dz + B dr`` with the inputs ``r`` (``inputs F, T``), one column each; with
    constraints, in floating point, in the independent states
    (:mod:`dynsym.eom.reduction`).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse('''
    ... constants m, c
    ... inputs F, G
    ... coordinates x
    ... frame N
    ... point O
    ... point P = O + x*N.x
    ... particle P, mass m
    ... damper O, P: c
    ... force P: (F + 2*G)*N.x
    ... instant still: x = 1
    ... ''')
    >>> input_matrix(m, dict(m.instant("still").values))
    Matrix([
    [  0,   0],
    [1/m, 2/m]])
    """
    if model.constraints:
        return sp.Matrix(linear_model(model, values).B)
    M0, _, _, _, F0 = linear_matrices(model, values, inputs=True)
    return sp.Matrix.vstack(sp.zeros(*F0.shape), -_solved(model, M0, F0)).applyfunc(tidy)


def _solved(model: Model, M0: sp.Matrix, rhs: sp.Matrix) -> sp.Matrix:
    """``M0^-1 rhs``; a singular ``M0`` is the model's error, naming its massless
    coordinates."""
    try:
        return M0.LUsolve(rhs)
    except NonInvertibleMatrixError:
        coordinates = State.of(model).coordinates
        null = next(iter(M0.nullspace()), sp.zeros(0, 1))
        still = () if null.free_symbols else still_rates(
            [derivative(c, 1) for c in coordinates], null)
        raise ModelError(singular_mass(M0, coordinates, " at the operating point",
                                       still)) from None


def eigenvalues(model: Model, values: dict) -> list:
    """Eigenvalues of the state matrix: numerically when it is numeric, else sympy's,
    found with the constants given as decimals (``g = 9.81``) kept by name, for the find
    to put in after simplification (:func:`~dynsym.expr.instant.split_decimals`: a root's
    sum is not scaled by the decimal's denominator, ``sqrt(900*c^2 - 5886*l^3*m^2)/20``),
    ordered as the numeric ones are at a sample of positive constants; where their closed
    form is too large to read (:data:`READABLE_ROOT`), the roots of the characteristic
    polynomial (:class:`~dynsym.expr.roots.PolynomialRoot`, :func:`characteristic_polynomial`)."""
    given, decimals = _decimals_by_name(model)
    a = state_matrix(model, values, given=given)
    numeric = _numeric(a.xreplace(decimals))
    if numeric is not None:
        # ordered by the parts as shown: a rounding's real part (1e-16) does not split pairs
        return sorted(rounded_roots(exact_zeros(numeric)),
                      key=lambda z: (complex(z).real, complex(z).imag))
    variable = _variable(a)
    polynomial = characteristic_polynomial(a, variable)
    if any(_without_radicals(f, variable) for f, _ in sp.factor_list(polynomial, variable)[1]):
        return polynomial_roots(polynomial, variable)       # Cardano's, Ferrari's: pages
    found = [tidy(e) for e in a.eigenvals(multiple=True)]
    if max(len(str(z)) for z in found) > READABLE_ROOT:
        return polynomial_roots(polynomial, variable)
    return sorted(found, key=lambda z: sp.N(z.subs(positive_sample(z))).as_real_imag())


#: Characters of an eigenvalue's closed form beyond which the eigenvalues are given as the
#: roots of the characteristic polynomial (:class:`~dynsym.expr.roots.PolynomialRoot`), as
#: they are where it has an irreducible factor of degree three or more: a quartic's
#: formula ran to 40,000 characters (trial6/stiff_chain.dyn); the largest of the
#: catalogue's and trials' closed forms has 133.
READABLE_ROOT = 400


def _without_radicals(factor, variable) -> bool:
    """True for an irreducible factor whose roots' closed form is Cardano's or Ferrari's
    (pages of radicals): of degree three or more in ``variable``, unless it is a quadratic
    in a power of it (``s^4 + b s^2 + c``: two square roots).

    Examples
    --------
    >>> s, b = sp.symbols("s b")
    >>> _without_radicals(s**3 + b*s + 1, s), _without_radicals(s**4 + b*s**2 + 1, s)
    (True, False)
    """
    powers = [monomial[0] for monomial in sp.Poly(factor, variable).monoms()]
    step = math.gcd(*powers)
    return max(powers) > 2 and max(powers) // max(step, 1) > 2


def _variable(a: sp.Matrix) -> sp.Symbol:
    """``s``, the Laplace variable, or ``lambda`` where the matrix holds an ``s``."""
    names = {str(x) for x in a.free_symbols}
    return sp.Symbol("s" if "s" not in names else "lambda")


def characteristic_polynomial(a: sp.Matrix, variable: sp.Symbol | None = None) -> sp.Expr:
    """``det(s I - A)`` over a common denominator, its numerator (the same roots): a sum
    of powers of ``s``, each coefficient tidied.

    Examples
    --------
    >>> k, m, c = sp.symbols("k m c", positive=True)
    >>> characteristic_polynomial(sp.Matrix([[0, 1], [-k/m, -c/m]]))
    c*s + k + m*s**2
    """
    variable = variable or _variable(a)
    numerator = sp.fraction(sp.together(a.charpoly(variable).as_expr()))[0]
    coefficients = sp.Poly(numerator, variable).all_coeffs()
    degree = len(coefficients) - 1
    return sp.Add(*(tidy(c) * variable**(degree - i) for i, c in enumerate(coefficients)))

