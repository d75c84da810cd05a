"""Is an answer equal to the reference? Symbolic simplification first, then numbers.

Functions of time and their derivatives are frozen to plain symbols first (the answer and
the reference share them). The difference is simplified; when that does not prove it zero,
both are evaluated at seeded random points (:mod:`.sampling`: both signs, magnitudes 0.1 to
10, declared signs kept) and compared with a relative tolerance. A point where the
reference is undefined is skipped; one where the reference is defined and the answer is
not (``oo``, ``log(0)``, a division by zero) is a disagreement. With fewer than
``samples`` points where the reference is defined nothing is decided (``"undecided"``). A
:class:`Decision` says which method decided. Equations are compared up to a nonzero factor
that does not depend on the state (coordinates, their rates and time) and is never zero
(an equation times ``k - c`` says nothing where ``k = c``).

Examples
--------
>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> same(sp.sin(x)**2, 1 - sp.cos(x)**2)
Decision(equal=True, method='symbolic')
>>> same(sp.Float(1.4142), sp.sqrt(2), Tolerance(rtol=1e-4))
Decision(equal=True, method='numeric')
>>> same(2*x, x)
Decision(equal=False, method='numeric')
>>> same(x*sp.Abs(x), x**2), same(sp.oo, x)
(Decision(equal=False, method='numeric'), Decision(equal=False, method='numeric'))
>>> same(x, 1/(x - x))
Decision(equal=False, method='undecided')
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from itertools import islice

import sympy as sp

from ..budget import OverBudget, cpu_budget
from ..model.symbols import freeze, t
from ..expr.simplify import tidy
from .sampling import draw, signed


#: Digits of the numbers the expressions are evaluated with.
DIGITS = 30


@dataclass(frozen=True)
class Tolerance:
    """How numbers are compared: relative tolerance, sample points and their seed."""

    rtol: float = 1e-8
    samples: int = 12
    seed: int = 542

    def close(self, x: complex, y: complex) -> bool:
        return abs(x - y) <= self.rtol * max(abs(x), abs(y)) + 1e-12


@dataclass(frozen=True)
class Decision:
    """Equal or not, and how that was decided: ``"symbolic"``, ``"numeric"``, or
    ``"undecided"`` (not equal: the reference is undefined at too many points)."""

    equal: bool
    method: str


def value_at(expr, point: dict) -> complex | None:
    """``expr`` at ``point`` (values by symbol), or ``None`` where it is undefined."""
    try:                  # 30 digits: cancellation in long sums does not reach 1e-8
        value = complex(expr.xreplace(point).evalf(DIGITS))
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        return None
    return value if value == value and abs(value) != float("inf") else None


#: Points drawn for each one wanted, to make up for those where the reference is undefined.
DRAWS_PER_POINT = 4


def points(symbols, tolerance: Tolerance, fixed: dict | None = None):
    """Seeded random points (values by symbol, :func:`~.sampling.draw`), except for the
    symbols in ``fixed``: ``DRAWS_PER_POINT`` times ``tolerance.samples`` of them."""
    rng = random.Random(tolerance.seed)
    ordered = sorted(symbols, key=lambda s: s.name)
    for _ in range(tolerance.samples * DRAWS_PER_POINT):
        values = {s: sp.Float(draw(s, rng), DIGITS) for s in ordered}
        values.update(fixed or {})
        yield values


def frozen(*exprs):
    """The expressions with functions of time frozen (shared dummies), and the state
    symbols: the frozen functions, their derivatives and ``t``."""
    bundle, back = freeze(sp.Tuple(*(sp.sympify(e) for e in exprs)))
    return tuple(bundle), set(back) | {t}


def _cheaply_zero(expr) -> bool:
    return expr == 0 or sp.expand(expr) == 0


#: Above this many operations an identity found numerically is not also proved.
PROOF_OPS = 400


#: CPU seconds the proof of one identity may take; past them the numeric decision stands
#: (a free body's equation of motion, within PROOF_OPS, kept sympy's factoring busy for
#: minutes).
PROOF_SECONDS = 2.0


def _tidied(expr, ops: int | None = None):
    """``tidy(expr)`` when ``expr`` is small (its operations, ``ops`` if given, at most
    :data:`PROOF_OPS`) and it takes at most :data:`PROOF_SECONDS`, else ``None``."""
    if (sp.count_ops(expr) if ops is None else ops) > PROOF_OPS:
        return None
    try:
        with cpu_budget(PROOF_SECONDS):
            return tidy(expr)
    except OverBudget:
        return None


def _proved(expr) -> bool:
    """Simplification shows ``expr`` is zero (:func:`_tidied`)."""
    return _tidied(expr) == 0


def _agreement(a, b, tolerance: Tolerance) -> str:
    """``"equal"``: ``a`` is ``b`` at ``tolerance.samples`` points where ``b`` is defined;
    ``"different"``: somewhere ``a`` is not, or is undefined; else ``"undecided"``."""
    defined = 0
    for point in points(a.free_symbols | b.free_symbols, tolerance):
        wanted = value_at(b, point)
        if wanted is None:
            continue
        got = value_at(a, point)
        if got is None or not tolerance.close(got, wanted):
            return "different"
        defined += 1
        if defined == tolerance.samples:
            return "equal"
    return "undecided"


def same(answer, expected, tolerance: Tolerance = Tolerance()) -> Decision:
    """Whether two scalars are equal: expanded difference zero (symbolic), else the values
    at random points (numeric); an identity the numbers find is then proved by
    simplification where that is affordable (symbolic).

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> same((a + b)**2, a**2 + 2*a*b + b**2).method
    'symbolic'
    """
    (a, b), _ = frozen(answer, expected)
    if _cheaply_zero(a - b):
        return Decision(True, "symbolic")
    outcome = _agreement(a, b, tolerance)
    if outcome != "equal":
        return Decision(False, "numeric" if outcome == "different" else "undecided")
    return Decision(True, "symbolic" if _proved(a - b) else "numeric")


def _matched(got: list, wanted: list, tolerance: Tolerance) -> bool:
    """Each number of ``got`` close to a different one of ``wanted`` (as many)."""
    free = list(wanted)
    for x in got:
        j = next((j for j, y in enumerate(free) if tolerance.close(x, y)), None)
        if j is None:
            return False
        free.pop(j)
    return not free


def same_set(answer: tuple, expected: tuple, tolerance: Tolerance = Tolerance()) -> Decision:
    """Whether two lists of scalars hold the same values, counted with multiplicity, in
    whatever order at each random point (the eigenvalues ``I*sqrt(x)`` and ``-I*sqrt(x)``
    are ``sqrt(-x)`` and ``-sqrt(-x)``, each one where ``x > 0`` and the other where
    ``x < 0``): always numeric.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> same_set((sp.I*sp.sqrt(x), -sp.I*sp.sqrt(x)), (sp.sqrt(-x), -sp.sqrt(-x)))
    Decision(equal=True, method='numeric')
    >>> same_set((x, x), (x, -x)).equal
    False
    """
    if len(answer) != len(expected):
        return Decision(False, "symbolic")
    exprs, _ = frozen(*answer, *expected)
    a, b = exprs[:len(answer)], exprs[len(answer):]
    defined = 0
    for point in points(set().union(*(e.free_symbols for e in exprs)), tolerance):
        wanted = [value_at(e, point) for e in b]
        if None in wanted:
            continue
        got = [value_at(e, point) for e in a]
        if None in got or not _matched(got, wanted, tolerance):
            return Decision(False, "numeric")
        defined += 1
        if defined == tolerance.samples:
            return Decision(True, "numeric")
    return Decision(False, "undecided")


def _constant_rounds(symbols, tolerance: Tolerance, count: int = 2):
    """``count`` random sets of values of the constants, each followed by its mirror, the
    signed constants negated: every signed constant is tried with both signs (with two
    random sets alone, ``abs(w)*w`` passed for ``w^2`` whenever both drew ``w > 0``)."""
    for constants in islice(points(symbols, Tolerance(seed=tolerance.seed + 1)), count):
        yield constants
        mirror = {s: -v if signed(s) else v for s, v in constants.items()}
        if mirror != constants:
            yield mirror


def _ratios(a, b, state, tolerance: Tolerance):
    """``a / b`` at up to ``tolerance.samples`` random states where ``b`` is defined and
    nonzero, the constants fixed (one set per round, :func:`_constant_rounds`); ``None``
    when ``a`` is undefined at one of them."""
    symbols = a.free_symbols | b.free_symbols
    rounds = []
    for constants in _constant_rounds(symbols - state, tolerance):
        found = []
        for point in points(symbols & state, tolerance, constants):
            y = value_at(b, point)
            if y in (None, 0):
                continue
            x = value_at(a, point)
            if x is None:
                return None
            found.append(x / y)
            if len(found) == tolerance.samples:
                break
        rounds.append(found)
    return rounds


def _state_free(rounds, tolerance: Tolerance) -> bool:
    return all(all(tolerance.close(r[0], x) for x in r) for r in rounds)


def _constant_ratios(a, b, state, tolerance: Tolerance):
    """The values of ``a / b`` (:func:`_ratios`) when they do not depend on the state, else
    ``None`` (or when ``a`` or ``b`` is zero)."""
    if a == 0 or b == 0:
        return None
    rounds = _ratios(a, b, state, tolerance)
    return rounds if rounds is not None and _state_free(rounds, tolerance) else None


def constant_ratio(answer, expected, tolerance: Tolerance = Tolerance()):
    """``answer / expected`` when it does not depend on the state, else ``None``: exact
    when simplification finds it, else a float (``None`` if it depends on constants).

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate
    >>> th, m = coordinate("theta"), sp.Symbol("m")
    >>> constant_ratio(2*m*sp.sin(th), sp.sin(th))
    2*m
    >>> constant_ratio(th, sp.sin(th)) is None
    True
    """
    (a, b), state = frozen(answer, expected)
    rounds = _constant_ratios(a, b, state, tolerance)
    if rounds is None:
        return None
    ratio = _tidied(a / b, sp.count_ops(a) + sp.count_ops(b))
    if ratio is not None and not ratio.free_symbols & state:
        return ratio
    values = [x for r in rounds for x in r]
    if not values or not _state_free([values], tolerance) or abs(values[0].imag) > 1e-12:
        return None                  # the factor depends on the constants: value unknown
    return sp.Float(values[0].real)


def same_equation(answer, expected, tolerance: Tolerance = Tolerance()) -> Decision:
    """Whether ``answer = 0`` is ``expected = 0`` times a factor free of the state that is
    never zero: one that may be zero for some values of the constants (``m`` not declared
    positive, ``k - c``) is not the same equation (:func:`vanishing_factor`).

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> th = coordinate("theta")
    >>> m, g, l = sp.symbols("m g l", positive=True)
    >>> row = m*l**2*derivative(th, 2) + m*g*l*sp.sin(th)
    >>> same_equation(derivative(th, 2) + g/l*sp.sin(th), row)
    Decision(equal=True, method='symbolic')
    >>> same_equation(derivative(th, 2) + g/l*th, row).equal
    False
    >>> same_equation((g - l)*row, row)
    Decision(equal=False, method='symbolic')
    """
    (a, b), state = frozen(answer, expected)
    if b == 0 or a == 0:
        return Decision(a == b, "symbolic")
    rounds = _ratios(a, b, state, tolerance)
    if rounds is None or not _state_free(rounds, tolerance) \
            or any(r and r[0] == 0 for r in rounds):
        return Decision(False, "numeric")
    if any(len(r) < tolerance.samples for r in rounds):
        return Decision(False, "undecided")
    factor = _factor(a, b, state)
    if factor is not None and _may_vanish(factor, rounds, tolerance):
        return Decision(False, "symbolic")
    if factor is not None and _is_multiple(a, b, factor):
        return Decision(True, "symbolic")
    return Decision(True, "numeric")


def vanishing_factor(answer, expected, tolerance: Tolerance = Tolerance()):
    """The part of the factor ``answer / expected`` that may be zero for some values of
    the constants (their declared signs allowing it: the numerator, factored), when the
    factor is free of the state; else ``None``.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> x = coordinate("x")
    >>> k, c = sp.symbols("k c", positive=True)
    >>> vanishing_factor((k - c)*(derivative(x, 2) + k*x), derivative(x, 2) + k*x)
    -c + k
    >>> vanishing_factor(k*(derivative(x, 2) + k*x), derivative(x, 2) + k*x) is None
    True
    """
    (a, b), state = frozen(answer, expected)
    rounds = _constant_ratios(a, b, state, tolerance)
    factor = None if rounds is None else _factor(a, b, state)
    if factor is None or not _may_vanish(factor, rounds, tolerance):
        return None
    return sp.factor(_numerator(factor))


def _may_vanish(factor, rounds, tolerance: Tolerance) -> bool:
    """Whether ``factor`` (the ratio of two equations, its values at random constants in
    ``rounds``) may be zero: not where it is one number whatever the constants are, else
    where its numerator is not known to be nonzero from the constants' declared signs (``m`` of
    ``constants m`` may be zero, ``k - c`` may, ``m`` of ``constants m > 0`` and
    ``cos(a)^2 + 1`` may not)."""
    values = [x for r in rounds for x in r]
    if values and _state_free([values], tolerance):
        return False
    return _numerator(factor).is_zero is not False


def _numerator(factor):
    """The numerator of ``factor``, simplified where that is affordable."""
    tidied = _tidied(factor)
    return sp.fraction(sp.together(factor if tidied is None else tidied))[0]


def _factor(a, b, state):
    """The ratio ``c`` of ``a = c b`` found by simplification: the ratio of the
    coefficients of the highest derivative that ``b`` holds (or of whole expressions when
    ``b`` has none), when it is free of the state and nonzero; else ``None``."""
    rates = sorted((s for s in b.free_symbols & state if "'" in s.name),
                   key=lambda s: (-s.name.count("'"), s.name))
    pairs = ((sp.diff(a, u), sp.diff(b, u)) for u in rates) if rates else [(a, b)]
    for top, bottom in pairs:
        if sp.count_ops(top) + sp.count_ops(bottom) > PROOF_OPS:
            return None
        if sp.expand(bottom) != 0:
            factor = sp.cancel(top / bottom)
            return None if factor == 0 or factor.free_symbols & state else factor
    return None


def _is_multiple(a, b, factor) -> bool:
    """Simplification shows ``a - factor b`` is zero."""
    return _cheaply_zero(a - factor * b) or _proved(a - factor * b)
