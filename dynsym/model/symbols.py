"""The symbols of a model: time, constants, coordinates and prescribed functions of time.

Constants are real sympy symbols; coordinates and prescribed functions are plain
undefined functions applied to time ``t``, so their derivatives print as
``Derivative(theta(t), t)`` and a coordinate ``q`` is sympy.physics.mechanics'
``dynamicsymbols('q')`` (a coordinate declared with a sign, ``coordinates r > 0``, keeps
it: ``dynamicsymbols('r', positive=True)``). Every motion is real all the same: where an
algorithm needs real values (``sqrt(x**2) = |x|``, the derivative of ``|x|``, ``re``,
``conjugate``), :func:`on_reals` runs it with the functions of time and their
derivatives swapped for real symbols, and swaps them back; :func:`diff_t`, the time
derivative, is one such algorithm.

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
    """A function of time, ``name(t)``; ``sign`` is ``"positive"``, ``"nonnegative"``
    or ``None``, as for :func:`constant`."""
    return sp.Function(name, **({sign: True} if sign else {}))(t)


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


def on_reals(operation, expr, extra=()) -> sp.Expr:
    """``operation(expr)`` with every function of time and derivative in ``expr`` (and
    ``extra``) a real symbol (:func:`freeze`), swapped back afterwards: the one place
    where the coordinates' realness is supplied.

    Examples
    --------
    >>> x = coordinate("x")
    >>> sp.sqrt(x**2), on_reals(sp.sqrt, x**2)
    (sqrt(x(t)**2), Abs(x(t)))
    """
    frozen, back = freeze(expr, extra)
    return sp.sympify(operation(frozen)).xreplace(back)


#: Functions whose derivative (and simplification) depends on their argument being real.
NON_ANALYTIC = (sp.Abs, sp.sign, sp.re, sp.im, sp.conjugate, sp.arg)


def unsigned_products(expr) -> sp.Expr:
    """``expr`` with each product ``|x| sign(x)`` written ``x`` (the functions of time
    real): the same function, whose derivative at ``x = 0`` is 1, where the product rule
    gives ``sign(0) = 0`` (a friction force ``mu |2 m W r'| sign(r')`` was linearized
    without its damping ``2 mu m |W|``).

    Examples
    --------
    >>> W, r = sp.Symbol("W", real=True), coordinate("r")
    >>> unsigned_products(-sp.Abs(2*W*derivative(r, 1))*sp.sign(derivative(r, 1)))
    -2*Abs(W)*Derivative(r(t), t)
    """
    expr = sp.sympify(expr)
    if not expr.has(sp.sign):
        return expr

    def rule(product):
        factors = []                                  # |a b| is |a| |b|
        for f in product.args:
            split = isinstance(f, sp.Abs) and f.args[0].is_Mul
            factors += [sp.Abs(g) for g in f.args[0].args] if split else [f]
        paired = [f for f in factors if isinstance(f, sp.sign) and sp.Abs(f.args[0]) in factors]
        if not paired:
            return product
        for sign in paired:
            factors.remove(sign)
            factors.remove(sp.Abs(sign.args[0]))
            factors.append(sign.args[0])
        return sp.Mul(*factors)
    return on_reals(lambda e: e.replace(lambda n: isinstance(n, sp.Mul), rule), expr)


def diff_t(expr) -> sp.Expr:
    """The time derivative of ``expr``, its functions of time taken real: by the chain
    rule over real symbols (:func:`on_reals`) when a non-analytic function such as ``Abs``
    occurs, else sympy's own ``diff``.

    Examples
    --------
    >>> x = coordinate("x")
    >>> diff_t(sp.Abs(x))
    sign(x(t))*Derivative(x(t), t)
    """
    expr = sp.sympify(expr)
    if not expr.has(*NON_ANALYTIC):
        return sp.diff(expr, t)
    frozen, back = freeze(expr)
    rates = {s: derivative(base_of(f), order_of(f) + 1) for s, f in back.items()}
    return (sp.diff(frozen, t) + sum(sp.diff(frozen, s) * rate for s, rate in rates.items())
            ).xreplace(back)


def sign_of(expr) -> str | None:
    """``"positive"`` or ``"nonnegative"`` when ``expr`` is declared so, else ``None``."""
    return "positive" if expr.is_positive else "nonnegative" if expr.is_nonnegative else None


#: The relation each declared sign stands for, as the DSL writes it.
SIGN_RELATIONS = {"positive": "> 0", "nonnegative": ">= 0"}


def broken_sign(declared, value) -> str | None:
    """The relation (``"> 0"``, ``">= 0"``) that ``declared`` (a constant or coordinate
    declared with a sign) has and ``value`` certainly breaks, else ``None``.

    Examples
    --------
    >>> broken_sign(constant("l", "positive"), -1), broken_sign(constant("c", "nonnegative"), 0)
    ('> 0', None)
    >>> broken_sign(constant("x"), -1) is None, broken_sign(coordinate("r", "positive"), 0)
    (True, '> 0')
    """
    sign = sign_of(declared)
    value = sp.sympify(value)
    wrong = value.is_positive is False if sign == "positive" else \
        value.is_nonnegative is False if sign == "nonnegative" else False
    return SIGN_RELATIONS[sign] if wrong else None


def dummy_for(expr) -> sp.Dummy:
    """A real dummy standing for ``f(t)`` or its derivative, named ``f``, ``f'``, ...; a
    function declared positive (``coordinates r > 0``) gives a positive dummy."""
    base = base_of(expr)
    name = str(base.func) + "'" * order_of(expr) if is_time_function(base) else str(expr)
    sign = sign_of(expr) if is_time_function(expr) else None
    return sp.Dummy(name, real=True, **({sign: True} if sign else {}))
