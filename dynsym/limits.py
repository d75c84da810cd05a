"""Bounds on untrusted input: DSL files and students' answers."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Bounds on untrusted input. Text beyond them is refused with a :class:`LimitError`.

    Attributes
    ----------
    max_source_chars : int
        Size of a whole file or answer.
    max_statement_chars : int
        Size of one logical line.
    max_depth : int
        Nesting depth of an expression (brackets, unary signs, powers).
    max_integer_digits : int
        Significant digits of a number literal.
    max_decimal_exponent : int
        Largest magnitude of a literal's decimal exponent (``1e300``).
    max_exponent : int
        Largest magnitude of an integer exponent; also bounds ``base^n`` to about
        ``10 * max_exponent`` decimal digits when both are numbers.
    """

    max_source_chars: int = 1_000_000
    max_statement_chars: int = 20_000
    max_depth: int = 100
    max_integer_digits: int = 100
    max_decimal_exponent: int = 300
    max_exponent: int = 1000


DEFAULT_LIMITS = Limits()


def power_too_large(base, exponent, limits: Limits = DEFAULT_LIMITS) -> str | None:
    """Why ``base^exponent`` must not be built, or ``None`` if it may.

    An integer exponent beyond ``max_exponent`` is refused; so is a power of two numbers
    whose value would have more than ``10 * max_exponent`` digits (``9^9^9^9``).

    Examples
    --------
    >>> import sympy as sp
    >>> power_too_large(sp.Integer(9), sp.Integer(387420489))
    'integer exponent 387420489 is larger than the limit of 1000'
    >>> power_too_large(sp.Symbol("x"), sp.Integer(3)) is None
    True
    """
    import sympy as sp      # (here: the package imports without sympy)

    limit = limits.max_exponent
    if isinstance(exponent, sp.Integer) and abs(exponent) > limit:
        return f"integer exponent {exponent} is larger than the limit of {limit}"
    if isinstance(exponent, sp.Rational) and isinstance(base, sp.Rational) and base != 0:
        size = max(abs(base.p), abs(base.q))
        digits = abs(float(exponent)) * math.log10(size) if size > 1 else 0
        if digits > 10 * limit:
            return f"this power has about {digits:.3g} digits, more than the limit of " \
                   f"{10 * limit}"
    return None
