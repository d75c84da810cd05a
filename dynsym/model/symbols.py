"""The symbols of a model: time, constants, coordinates and prescribed functions of time.

Constants are real sympy symbols; coordinates and prescribed functions are real
undefined functions applied to time ``t``, so their derivatives print as
``Derivative(theta(t), t)``.

Examples
--------
>>> theta = coordinate("theta")
>>> theta
theta(t)
>>> derivative(theta, 2)
Derivative(theta(t), (t, 2))
>>> order_of(derivative(theta, 2)), base_of(derivative(theta, 2))
(2, theta(t))
"""

from __future__ import annotations

import sympy as sp

#: Time, the independent variable of every model: sympy.physics.mechanics'
#: ``dynamicsymbols._t`` (no assumptions), so that models and sympy's mechanics share it.
t = sp.Symbol("t")


def constant(name: str, sign: str | None = None) -> sp.Symbol:
    """A real constant; ``sign`` is ``"positive"``, ``"nonnegative"`` or ``None``."""
    assumptions = {"real": True}
    if sign:
        assumptions[sign] = True
    return sp.Symbol(name, **assumptions)


def coordinate(name: str, sign: str | None = None) -> sp.Expr:
    """A real function of time, ``name(t)``; ``sign`` is ``"positive"``, ``"nonnegative"``
    or ``None``, as for :func:`constant`."""
    assumptions = {"real": True}
    if sign:
        assumptions[sign] = True
    return sp.Function(name, **assumptions)(t)


def derivative(func: sp.Expr, order: int) -> sp.Expr:
    """The ``order``-th time derivative of ``func`` (``order == 0`` gives ``func``)."""
    return func if order == 0 else sp.Derivative(func, (t, order))


def is_time_function(expr) -> bool:
    """True for an applied undefined function of ``t`` alone, such as ``theta(t)``."""
    return (isinstance(expr, sp.core.function.AppliedUndef)
            and expr.args == (t,))


def order_of(expr) -> int:
    """Derivative order of ``f(t)``, ``f'(t)``, ...; 0 for anything that is not one."""
    if isinstance(expr, sp.Derivative) and is_time_function(expr.expr):
        return sum(count for var, count in expr.variable_count if var == t)
    return 0


def base_of(expr) -> sp.Expr:
    """``theta(t)`` for ``theta(t)`` or any of its derivatives; ``expr`` otherwise."""
    return expr.expr if isinstance(expr, sp.Derivative) else expr


def time_functions(expr) -> set:
    """All ``f(t)`` and their derivatives that occur in ``expr``."""
    expr = sp.sympify(expr)
    found = {d for d in expr.atoms(sp.Derivative) if is_time_function(d.expr)}
    found |= {f for f in expr.atoms(sp.core.function.AppliedUndef) if is_time_function(f)}
    return found


def freeze(expr, extra=()) -> tuple[sp.Expr, dict]:
    """Replace every ``f(t)`` and derivative by a plain dummy symbol.

    Returns the frozen expression and the map back (dummy to original). Derivatives are
    replaced before the functions, so substituting a value for ``f`` afterwards cannot
    destroy a rate: the seed's "evaluate at an instant" pitfall.

    Examples
    --------
    >>> th = coordinate("theta")
    >>> frozen, back = freeze(sp.sin(th) * derivative(th, 1))
    >>> sorted(s.name for s in frozen.free_symbols)
    ['theta', "theta'"]
    >>> frozen.xreplace(back) == sp.sin(th) * derivative(th, 1)
    True
    """
    expr = sp.sympify(expr)
    targets = time_functions(expr) | set(extra)
    forward = {f: dummy_for(f) for f in targets}
    # xreplace matches whole subtrees first: Derivative(f(t), t) is taken before f(t)
    return expr.xreplace(forward), {v: k for k, v in forward.items()}


def sign_of(expr) -> str | None:
    """``"positive"`` or ``"nonnegative"`` when ``expr`` is declared so, else ``None``."""
    return "positive" if expr.is_positive else "nonnegative" if expr.is_nonnegative else None


def dummy_for(expr) -> sp.Dummy:
    """A real dummy standing for ``f(t)`` or its derivative, named ``f``, ``f'``, ...; a
    function declared positive (``coordinates r > 0``) gives a positive dummy."""
    base = base_of(expr)
    name = str(base.func) + "'" * order_of(expr) if is_time_function(base) else str(expr)
    sign = sign_of(expr) if is_time_function(expr) else None
    return sp.Dummy(name, real=True, **({sign: True} if sign else {}))
