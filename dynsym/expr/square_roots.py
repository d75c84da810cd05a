"""Roots of squares taken out, and sums collected by the roots they hold.

An instant substituted into a distance leaves its radicand expanded: at ``theta = 0`` the
length ``sqrt(R^2 + R l cos(theta) + l^2/4)`` is ``sqrt(R^2 + R l + l^2/4)``, which is
``R + l/2``. :func:`squares_out` takes each square factor of a root's radicand out as its
absolute value (dropped where the assumptions make it positive); :func:`roots_of_squares`
does it for a radicand already a product; :func:`collected_by_roots` writes each sum
holding such absolute values or roots collected by them, each coefficient factored
(sympy writes ``|s|^3`` as ``s^2 |s|`` for a real ``s``). A dumbbell satellite's libration
frequency printed 580 characters of expanded radicands, ``sqrt(4 R^2 - 4 R l + l^2)``
among them.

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


def factored(expr) -> tuple:
    """``expr`` factored, with each positive symbol that stands under a square root taken
    as the square of a positive symbol (so that ``Omega^2 - 2*Omega*sqrt(k/m) + k/m``
    factors as the square it is), and the substitution that puts the roots back.

    Examples
    --------
    >>> W, k, m = sp.symbols("Omega k m", positive=True)
    >>> form, back = factored(W**2 - 2*W*sp.sqrt(k/m) + k/m)
    >>> form.xreplace(back)
    (Omega*sqrt(m) - sqrt(k))**2/m
    """
    squares = {p.base: sp.Dummy(p.base.name, positive=True) for p in expr.atoms(sp.Pow)
               if p.exp.is_Rational and p.exp.q == 2 and p.base.is_Symbol
               and p.base.is_positive}
    form = sp.factor(sp.expand(expr.xreplace({b: r**2 for b, r in squares.items()})))
    return form, {r: sp.sqrt(b) for b, r in squares.items()}


def _out(factors, exponent) -> sp.Expr:
    """``(prod factors)**exponent`` (a half-integer power) with each factor to an even
    power, a real one, out as a power of its absolute value: ``(a^2 z)^e = |a|^(2 e) z^e``
    for real ``a`` (``a^2`` is positive, the principal root splits off it); ``None``
    where no factor is."""
    outside, inside = [], []
    for factor in factors:
        base, exp = factor.as_base_exp()
        if exp.is_Integer and exp % 2 == 0 and base.is_extended_real and not base.is_number:
            outside.append(sp.Abs(base) ** (exp * exponent))
        else:
            inside.append(factor)
    if not outside:
        return None
    return sp.Mul(*outside) * sp.Mul(*inside) ** exponent


def roots_of_squares(power: sp.Pow) -> sp.Expr:
    """``power``, a root of a product, with each even power of a real factor taken out
    as a power of its absolute value: ``sqrt(1/(x^2 y^2))`` is ``1/(|x| |y|)``,
    ``sqrt(x^2 z)`` is ``|x| sqrt(z)``; an absolute value that the assumptions fix drops
    (``|x| = x`` for a positive ``x``).

    Examples
    --------
    >>> x, y = sp.symbols("x y", real=True)
    >>> roots_of_squares(sp.sqrt(1/(x**2*sp.cos(y)**2)))
    1/(Abs(x)*Abs(cos(y)))
    """
    out = _out(sp.Mul.make_args(power.base), power.exp)
    return power if out is None else out


def _square_out(power: sp.Pow) -> sp.Expr:
    """``power`` (a half-integer power of a sum) with the square factors of its
    radicand out (:func:`factored`), when the radicand has at most
    :data:`SQUARE_TERMS` terms."""
    if not power.base.is_Add or len(sp.expand(power.base).args) > SQUARE_TERMS:
        return power
    form, back = factored(power.base)
    out = _out(sp.Mul.make_args(form), power.exp)
    return power if out is None else out.xreplace(back)


def squares_out(expr, shorter: bool = False) -> sp.Expr:
    """``expr`` with the square factors of its roots' radicands out, each root only where
    that reads no longer when ``shorter``: a rotor's whirl frequencies
    ``sqrt(Omega^2 -+ 2*Omega*sqrt(k/m) + k/m)`` are ``abs(Omega*sqrt(m) - sqrt(k))/sqrt(m)``
    and ``(Omega*sqrt(m) + sqrt(k))/sqrt(m)``.

    Examples
    --------
    >>> x, y = sp.symbols("x y", real=True)
    >>> squares_out(1/(x**2 - 2*x*y + y**2)**sp.Rational(3, 2))
    Abs(x - y)/(x - y)**4
    >>> squares_out(sp.sqrt(x**2*y + 2*x*y + y))
    sqrt(y)*Abs(x + 1)
    >>> W, k, m = sp.symbols("Omega k m", positive=True)
    >>> squares_out(sp.sqrt(W**2 - 2*W*sp.sqrt(k/m) + k/m)), squares_out(sp.sqrt(W + k))
    (Abs(Omega*sqrt(m) - sqrt(k))/sqrt(m), sqrt(Omega + k))
    """
    if not isinstance(expr, sp.Basic):
        return expr
    found = {}
    for power in expr.atoms(sp.Pow):
        if _half_power(power):
            out = _square_out(power)
            if out != power and (not shorter or sp.count_ops(out) <= sp.count_ops(power)):
                found[power] = out
    return expr.xreplace(found) if found else expr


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
