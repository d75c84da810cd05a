"""Roots of perfect squares taken out, and sums collected by the roots they hold.

An instant substituted into a distance leaves its radicand expanded: at ``theta = 0`` the
length ``sqrt(R^2 + R l cos(theta) + l^2/4)`` is ``sqrt(R^2 + R l + l^2/4)``, which is
``R + l/2``. :func:`squares_out` takes each square factor of a root's polynomial radicand
out as its absolute value (dropped where the assumptions make it positive);
:func:`collected_by_roots` then writes each sum holding such absolute values or roots
collected by them, each coefficient factored (sympy writes ``|s|^3`` as ``s^2 |s|`` for a
real ``s``). A dumbbell satellite's libration frequency printed 580 characters of
expanded radicands, ``sqrt(4 R^2 - 4 R l + l^2)`` among them.

Examples
--------
>>> import sympy as sp
>>> R, l = sp.symbols("R l", positive=True)
>>> squares_out(sp.sqrt(4*R**2 + 4*R*l + l**2) + sp.sqrt(4*R**2 - 4*R*l + l**2))
2*R + l + Abs(2*R - l)
"""

from __future__ import annotations

import sympy as sp

#: Radicands and sums of more terms than this are left as they are (factoring is
#: polynomial time, but grows fast with the terms).
SQUARE_TERMS = 24


def _half_power(node) -> bool:
    return node.is_Pow and node.exp.is_Rational and node.exp.q == 2 \
        and not node.base.is_number


def _small_polynomial(expr) -> bool:
    return expr.is_polynomial() and len(sp.Add.make_args(sp.expand(expr))) <= SQUARE_TERMS


def _square_out(power: sp.Pow) -> sp.Expr:
    """``power`` (a half-integer power of a polynomial) with each factor of its radicand
    to an even power, a real one, out as a power of its absolute value (``(a^2 z)^e =
    |a|^(2 e) z^e`` for real ``a``: ``a^2`` is positive)."""
    if not _small_polynomial(power.base):
        return power
    number, factors = sp.sqf_list(power.base)
    even = [(f, k) for f, k in factors if k % 2 == 0 and f.is_extended_real]
    if not even:
        return power
    rest = number * sp.Mul(*(f**k for f, k in factors if (f, k) not in even))
    return sp.Mul(*(sp.Abs(f) ** (k * power.exp) for f, k in even)) * rest ** power.exp


def squares_out(expr) -> sp.Expr:
    """``expr`` with the square factors of its roots' polynomial radicands out.

    Examples
    --------
    >>> x, y = sp.symbols("x y", real=True)
    >>> squares_out(1/(x**2 - 2*x*y + y**2)**sp.Rational(3, 2))
    Abs(x - y)/(x - y)**4
    >>> squares_out(sp.sqrt(x**2*y + 2*x*y + y))
    sqrt(y)*Abs(x + 1)
    """
    return expr.replace(_half_power, _square_out)


def _collected_sum(total: sp.Add) -> sp.Add:
    """The sum ``total`` collected by the absolute values and roots it holds (a
    polynomial in them and in symbols), each coefficient factored (the sum factored
    where it holds none)."""
    roots = {a for a in total.atoms(sp.Abs, sp.Pow)
             if isinstance(a, sp.Abs) or _half_power(a)}
    names = {r: sp.Dummy() for r in roots}
    polynomial = sp.expand(total.xreplace(names))
    if not polynomial.is_polynomial() or len(polynomial.args) > SQUARE_TERMS:
        return total
    back = {d: r for r, d in names.items()}
    collected = sp.collect(polynomial, list(back), evaluate=False)
    # an even power of a sum turned the other way round from an absolute value's
    inside = {-r.args[0]: r.args[0] for r in roots if isinstance(r, sp.Abs)}
    return sp.Add(*(_turned(sp.factor(coefficient.xreplace(back)), inside)
                    * key.xreplace(back) for key, coefficient in collected.items()))


def _turned(expr, inside: dict):
    """``expr`` with each even power of a sum ``-s`` written as one of ``s`` (``inside``:
    ``{-s: s}``), the way round the absolute value ``|s|`` beside it has it."""
    return expr.replace(lambda p: p.is_Pow and p.base in inside and p.exp.is_Integer
                        and p.exp % 2 == 0, lambda p: inside[p.base] ** p.exp)


def collected_by_roots(expr) -> sp.Expr:
    """``expr`` with each sum collected by the absolute values and roots it holds, each
    coefficient factored (:func:`_collected_sum`).

    Examples
    --------
    >>> R, l = sp.symbols("R l", positive=True)
    >>> a = sp.Abs(2*R - l)
    >>> collected_by_roots(sp.sqrt(4*R**2*(2*R + l) - 4*R**2*a + 4*R*l*a + l**2*(2*R + l)
    ...                            - l**2*a + 4*R*l*(2*R + l)))
    sqrt(-(2*R - l)**2*Abs(2*R - l) + (2*R + l)**3)
    """
    return expr.replace(lambda e: e.is_Add, _collected_sum)
