"""Reduce a rational expression in sines, cosines and square roots by the two identities
that make most of its length: ``sin(x)^2 + cos(x)^2 = 1`` and ``sqrt(B)^2 = B``.

A point's motion seen in a frame that follows it (a slotted lever whose angle is
``atan2(y, x)`` of a pin) holds ``cos(atan2(y, x)) = x/sqrt(x^2 + y^2)`` and its
derivatives: sums over powers of the root whose numerators cancel only by these identities,
which sympy's ``trigsimp`` finds slowly (seconds a component) or not at all. Here each
sine, cosine and root is a symbol, the expression one fraction, and its numerator and
denominator are reduced by polynomial division modulo ``C^2 + S^2 - 1`` and ``W^2 - B``
(in lexicographic order, roots before cosines before sines, those leading terms are
coprime, so the relations are a Groebner basis and the remainder is unique): a form that
vanishes is found to be zero, exactly, in milliseconds.

Examples
--------
>>> x, d, r = sp.symbols("x d r")
>>> B = r**2*sp.cos(x)**2 + (d + r*sp.sin(x))**2
>>> reduced(r**2*sp.cos(x)**2/sp.sqrt(B) + (d + r*sp.sin(x))**2/sp.sqrt(B) - sp.sqrt(B))
0
>>> reduced(r*sp.cos(x)**2/sp.sqrt(B) + r*sp.sin(x)**2/sp.sqrt(B))
r/sqrt(d**2 + 2*d*r*sin(x) + r**2)
"""

from __future__ import annotations

import sympy as sp


def _allowed(expr) -> bool:
    """True when ``expr`` is built of sums, products, symbols, numbers, sines and cosines
    (of arguments without roots), integer powers and square roots of polynomials."""
    if isinstance(expr, (sp.Symbol, sp.Number)):
        return True
    if isinstance(expr, (sp.sin, sp.cos)):
        return not _has_root(expr.args[0]) and _allowed(expr.args[0])
    if isinstance(expr, sp.Pow):
        return (expr.exp.is_Integer or _half(expr) and _polynomial(expr.base)) and \
            _allowed(expr.base)
    if isinstance(expr, (sp.Add, sp.Mul)):
        return all(_allowed(arg) for arg in expr.args)
    return False


def _half(power) -> bool:
    return power.is_Pow and power.exp.is_Rational and power.exp.q == 2


def _polynomial(expr) -> bool:
    """True when ``expr`` has no power but to a positive integer (no root, no division)."""
    return all(node.exp.is_Integer and node.exp > 0
               for node in sp.preorder_traversal(expr) if node.is_Pow)


def _has_root(expr) -> bool:
    return any(_half(node) for node in sp.preorder_traversal(expr))


def reduced(expr) -> sp.Expr | None:
    """``expr``, a rational expression in symbols, sines, cosines and square roots (of
    functions of time frozen to symbols, :func:`~dynsym.model.symbols.freeze`), with its
    numerator and denominator reduced modulo ``sin^2 + cos^2 = 1`` (a cosine's square
    written in sines) and ``sqrt(B)^2 = B``, common factors cancelled and the denominator
    factored; ``None`` when ``expr`` holds no square root or anything else (another
    function, another power).

    Examples
    --------
    >>> x, l = sp.symbols("x l")
    >>> reduced(l*sp.cos(x)**2/sp.sqrt(l**2*sp.sin(x)**2 + l**2*sp.cos(x)**2))
    (-l*sin(x)**2 + l)/sqrt(l**2)
    >>> reduced(sp.cos(x)**2) is None, reduced(sp.sqrt(l/sp.cos(x))) is None
    (True, True)
    """
    if not _has_root(expr) or not _allowed(expr):
        return None
    trig, relations, order = {}, [], []
    for function in sorted(expr.atoms(sp.sin, sp.cos), key=sp.default_sort_key):
        angle = function.args[0]
        if sp.sin(angle) not in trig:
            sine, cosine = sp.Dummy("S"), sp.Dummy("C")
            trig[sp.sin(angle)], trig[sp.cos(angle)] = sine, cosine
            relations.append(cosine**2 + sine**2 - 1)
            order += [cosine, sine]
    written = expr.xreplace(trig)
    squares = {trig[sp.cos(f.args[0])]**2: 1 - trig[sp.sin(f.args[0])]**2
               for f in trig if isinstance(f, sp.sin)}
    roots: dict = {}

    def root(power):
        base = sp.expand(sp.expand(power.base).subs(squares))
        symbol = roots.setdefault(base, sp.Dummy("W"))
        return symbol**power.exp.p
    written = written.replace(_half, root)
    relations += [symbol**2 - base for base, symbol in roots.items()]
    generators = [*roots.values(), *order]
    others = sorted(written.free_symbols - set(generators), key=sp.default_sort_key)
    numerator, denominator = sp.fraction(sp.together(written))

    def remainder(polynomial):
        return sp.reduced(sp.expand(polynomial), relations, *generators, *others,
                          order="lex")[1]
    top = remainder(numerator)
    if top == 0:
        return sp.S.Zero
    fraction = sp.cancel(top / remainder(denominator))
    top, bottom = sp.fraction(fraction)
    back = {symbol: function for function, symbol in trig.items()}
    back.update({symbol: sp.sqrt(base.xreplace(back)) for base, symbol in roots.items()})
    return (top / sp.factor(bottom)).xreplace(back)
