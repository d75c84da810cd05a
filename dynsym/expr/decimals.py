"""Decimals a user probably wrote: the rationals that print as terminating decimals, the
expressions that hold them, and the numbers that are functions of them.

Examples
--------
>>> import sympy as sp
>>> terminating_decimal(sp.Rational(161, 5)), terminating_decimal(sp.Rational(1, 2))
('32.2', None)
>>> numeric_value(sp.Rational(981, 100) * sp.cos(sp.Rational(1, 10)))
9.76099
"""

from __future__ import annotations

from decimal import Decimal, localcontext

import sympy as sp
from mpmath import libmp as mlib

#: Significant digits of a number that is a function of decimals with fewer digits
#: (sin(0.1) = 0.0998334).
FUNCTION_DIGITS = 6


def decimal_text(number: sp.Rational) -> str | None:
    """``number`` as a decimal where its denominator has no prime factors but 2 and 5 and
    it has at most 17 significant digits (a double's; ``0.5`` for 1/2), else ``None``.

    Examples
    --------
    >>> decimal_text(sp.Rational(1, 2)), decimal_text(sp.Rational(-727, 5000000)), decimal_text(sp.Rational(1, 3))
    ('0.5', '-0.0001454', None)
    """
    q = number.q
    for prime in (2, 5):
        while q % prime == 0:
            q //= prime
    if q != 1 or number.q == 1:
        return None
    with localcontext() as context:
        context.prec = 60
        value = (Decimal(number.p) / Decimal(number.q)).normalize()
    if len(value.as_tuple().digits) > 17:
        return None
    return _written(value)


def terminating_decimal(number: sp.Rational, ties: bool = False) -> str | None:
    """``0.0001454`` for 727/5000000: a fraction whose denominator has no prime factors
    but 2 and 5, and 5 among them, is a decimal the user probably wrote (tenths,
    hundredths, fifths), printed as one when that is shorter than the fraction (``32.2``,
    not ``161/5``; but ``2/5``, not ``0.4``), or as long with ``ties`` (``0.4``, next to
    other decimals); ``None`` for other numbers, and for halves, quarters, eighths, which
    geometry and inertia make (``13/2`` next to ``9/2`` in one equation, not ``6.5`` next to
    ``9/2``) and which a user writes as fractions as often.

    Examples
    --------
    >>> [terminating_decimal(sp.Rational(p, q)) for p, q in ((3, 10), (13, 2), (2, 5))]
    ['0.3', None, None]
    >>> terminating_decimal(sp.Rational(2, 5), ties=True)
    '0.4'
    """
    if number.q % 5 != 0:
        return None
    decimal = decimal_text(number)
    if decimal is None:
        return None
    fraction = len(f"{number.p}/{number.q}")
    return decimal if len(decimal) < fraction or ties and len(decimal) == fraction else None


#: Significant digits of a decimal too long to print exactly (sympy's Float's).
ROUNDED_DIGITS = 15


def rounded_decimal(number: sp.Rational) -> str | None:
    """``number`` to :data:`ROUNDED_DIGITS` significant digits where it is a decimal
    longer than a double's 17 digits with 5 among its denominator's factors (a product of
    decimals a file gives: 0.123456789012345 times 9.81 is the fraction
    24222222004222089/20000000000000000), else ``None`` (a decimal that
    :func:`decimal_text` writes exactly, a fraction such as 1/3, an integer).

    Examples
    --------
    >>> rounded_decimal(sp.Rational(24222222004222089, 20000000000000000))
    '1.2111111002111'
    >>> rounded_decimal(sp.Rational(1, 5)), rounded_decimal(sp.Rational(1, 3))
    (None, None)
    """
    if number.q % 5 != 0 or decimal_text(number) is not None:
        return None
    q = number.q
    for prime in (2, 5):
        while q % prime == 0:
            q //= prime
    if q != 1:
        return None
    with localcontext() as context:
        context.prec = ROUNDED_DIGITS
        value = (Decimal(number.p) / Decimal(number.q)).normalize()
    return _written(value)


#: Significant digits a solver's decimal prints with: a double's 15 end in its rounding
#: (one frequency came out as 5.41837091371953 and ...954 from two solvers); ten keep the
#: answer checker's tolerance (1e-6) with room to spare.
PRINTED_DIGITS = 10

#: Bits of a double: a decimal at this precision or more is a solver's (or sympy's
#: default), not one given digits by :func:`numeric_value`.
DOUBLE_BITS = 53


def printed_float(number: sp.Float) -> sp.Float:
    """``number`` to :data:`PRINTED_DIGITS` significant digits (once rounded, as its
    decimal text) where it has a double's precision or more; a decimal with a precision
    of its own (a function of given decimals to their digits, :func:`numeric_value`) as
    it is. Printers strip the trailing zeros.

    Examples
    --------
    >>> printed_float(sp.Float(1.292456263443)), printed_float(sp.Float("0.732761284627", 12))
    (1.292456263, 0.732761284627)
    """
    if number._prec < DOUBLE_BITS or not number.is_finite:
        return number
    return sp.Float(mlib.to_str(number._mpf_, PRINTED_DIGITS), PRINTED_DIGITS)


def _written(value: Decimal) -> str:
    """A decimal positionally between 1e-4 and 1e12, else in e-notation (``1.5e-7``)."""
    if Decimal("1e-4") <= abs(value) < Decimal("1e12"):
        return format(value, "f")
    return format(value, "E").replace("E", "e").replace("e+", "e")


def as_given(value) -> str | None:
    """A given value as a file gives it, where it is a decimal (``0.5``, not ``1/2``;
    ``0.123456789012345``, not 24691357802469/200000000000000): :func:`decimal_text`
    of a rational; ``None`` for another value (``1/3``, ``2*pi``), which prints as it is.

    Examples
    --------
    >>> as_given(sp.Rational(1, 2)), as_given(sp.Rational(1, 3)), as_given(sp.pi)
    ('0.5', None, None)
    """
    value = sp.sympify(value)
    return decimal_text(value) if value.is_Rational else None


def printed_decimal(number: sp.Rational, ties: bool = False) -> str | None:
    """The decimal a rational prints as: :func:`terminating_decimal`'s, or for a decimal
    too long for it, :func:`rounded_decimal`'s; ``None`` where it prints as a fraction.

    Examples
    --------
    >>> printed_decimal(sp.Rational(161, 5)), printed_decimal(sp.Rational(2, 5), ties=True)
    ('32.2', '0.4')
    """
    return terminating_decimal(number, ties) or rounded_decimal(number)


def holds_decimal(expr) -> bool:
    """True when a number in ``expr`` prints as a decimal (a float, or a rational that
    :func:`terminating_decimal` writes as one): the expression's numbers then follow
    that convention.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> holds_decimal(sp.Rational(981, 100) * x + x / 2), holds_decimal(x / 2 + 2 * x**2 / 5)
    (True, False)
    """
    return any(n.is_Float or n.is_Rational and printed_decimal(n) is not None
               for n in expr.atoms(sp.Number))


def _decimal_fraction(number) -> bool:
    """A fraction whose denominator has no prime factors but 2 and 5, and 5 among them
    (a decimal's: 1/200, 981/5)."""
    if not number.is_Rational or number.q % 5:
        return False
    q = number.q
    for prime in (2, 5):
        while q % prime == 0:
            q //= prime
    return q == 1


def _binary(number) -> bool:
    """A half, quarter, eighth...: a fraction the decimal convention keeps (geometry's)."""
    return number.is_Rational and number.q & (number.q - 1) == 0


def _length(number) -> int:
    """Characters ``number`` prints with as a factor (a decimal or a fraction; none for
    1: ``x``, ``x/2``)."""
    number = abs(number)
    shown = printed_decimal(number, ties=True) or str(number)
    return 0 if number == 1 else len(shown) - shown.startswith("1/")


def spread_decimals(expr):
    """``expr`` with each decimal fraction that multiplies one sum, and that prints as a
    fraction, put into the sum's terms where they then all print as decimals (or
    integers): a given decimal's product over a common denominator,
    ``-d*(981*m + 20*P0)/200`` (g = 9.81, mu = 0.2), is ``-d*(4.905*m + 0.1*P0)``, as the
    steps beside it print ``4.905*d*m`` (a half among the terms stays one: ``sqrt(3)*P0/2``),
    where its numbers are no longer so (``M*(75*Z^2 - 34*X^2)/2500`` stays).
    A half or another fraction outside stays (``m*(x + y)/2``, ``(x + 3*y)/7``), as does a
    factor that prints as a decimal (``0.1*m*(3*d + P)``).

    Examples
    --------
    >>> d, m, P = sp.symbols("d m P")
    >>> spread_decimals(-d*(981*m + 20*P)/200)
    -d*(P/10 + 981*m/200)
    >>> spread_decimals(m*(d + P)/2), spread_decimals(m*(3*d + P)/10)
    (m*(P + d)/2, m*(P + 3*d)/10)
    """
    if not any(_decimal_fraction(n) for n in expr.atoms(sp.Rational)):
        return expr
    spread = {}
    for product in expr.atoms(sp.Mul):
        coefficient, rest = product.as_coeff_Mul()
        sums = [f for f in sp.Mul.make_args(rest) if f.is_Add]
        if not _decimal_fraction(coefficient) or printed_decimal(coefficient) \
                or len(sums) != 1:
            continue
        terms = [coefficient * term for term in sums[0].args]
        numbers = [term.as_coeff_Mul()[0] for term in terms]
        before = sum(_length(term.as_coeff_Mul()[0]) for term in sums[0].args) \
            + len(str(abs(coefficient)).removeprefix("1/"))        # as it prints: /200
        if all(n.is_Integer or printed_decimal(n, ties=True) or _binary(n) for n in numbers) \
                and any(printed_decimal(n) for n in numbers) \
                and sum(map(_length, numbers)) <= before:
            others = [f for f in sp.Mul.make_args(rest) if f is not sums[0]]
            if sum(t.could_extract_minus_sign() for t in terms) * 2 > len(terms):
                others, terms = [-1, *others], [-t for t in terms]     # -d*(4.905*m + ...)
            spread[product] = sp.Mul(*others, sp.Add(*terms))
    return expr.xreplace(spread) if spread else expr


def _digits(number) -> int | None:
    """Significant digits of a decimal (a Float, or a rational printed as a decimal)."""
    if number.is_Float:
        return mlib.prec_to_dps(number._prec)
    decimal = decimal_text(number) if number.is_Rational else None
    return None if decimal is None else len(Decimal(decimal).as_tuple().digits)


def numeric_value(expr) -> sp.Expr:
    """``expr``, a number holding a function of a decimal (``9.81*cos(0.5139)``, at a
    decimal coordinate's value), as one number to the significant digits of its longest
    decimal (at least :data:`FUNCTION_DIGITS`): a measured value's function is a number to
    the digits it was given with. Any other expression as it is: a function of exact
    numbers (``asin(2/5)``, ``cos(pi/7)``), a root (``sqrt(9.81)``), a symbolic
    expression (``m*sin(0.1)``: its exact factor stays, as ``sqrt(2)`` does).

    Examples
    --------
    >>> numeric_value(sp.cos(sp.Rational(128487235411, 250000000000)) * sp.sin(1))
    0.732761284627
    >>> numeric_value(sp.asin(sp.Rational(2, 5))), numeric_value(sp.Symbol("m") * sp.sin(sp.Rational(1, 10)))
    (asin(2/5), m*sin(1/10))
    """
    if not (isinstance(expr, sp.Expr) and expr.is_number and holds_decimal(expr)) \
            or expr.has(sp.I):
        return expr
    functions = [f for f in expr.atoms(sp.Function) if holds_decimal(f)]
    if not functions:
        return expr
    digits = max([FUNCTION_DIGITS] + [d for n in expr.atoms(sp.Number)
                                      if (d := _digits(n)) is not None])
    value = expr.evalf(digits)
    return sp.Float(value, digits) if value.is_Float else expr
