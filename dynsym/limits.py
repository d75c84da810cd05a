"""Bounds on untrusted input: DSL files and students' answers."""

from __future__ import annotations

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
        Digits of an integer literal.
    max_exponent : int
        Largest magnitude of an integer exponent; also bounds ``base^n`` to about
        ``10 * max_exponent`` decimal digits when both are numbers.
    """

    max_source_chars: int = 1_000_000
    max_statement_chars: int = 20_000
    max_depth: int = 100
    max_integer_digits: int = 100
    max_exponent: int = 1000


DEFAULT_LIMITS = Limits()
