"""Equations of motion in textbook form (:func:`collected`), by rules made for them, whose
cost grows with the size of the expanded entry and no faster: the entry is expanded, its
terms are grouped by the rates (and any other factor that is not a sine or cosine, such
as ``1/cos(phi)``), each group's sines and cosines are written either as they are or as a
sum of sines and cosines of sums and differences of the angles
(``sin(a) sin(b) + cos(a) cos(b) = cos(a - b)``, ``sin(a)**2 + cos(a)**2 = 1``),
whichever is shorter, and common factors (masses, lengths) are pulled out. An entry whose
terms divide by sines and cosines of the angles (``tan``, ``1/cos``) is also written over
their common denominator, cancelling each sine or cosine that divides the numerator
exactly (``sin(q) tan(q) - 1/cos(q) = -cos(q)``: a removable singularity removed,
:mod:`dynsym.expr.common_denominator`). A sum in a denominator that holds a fraction (an
eliminated speed's) is first written over its common denominator; an entry kept as derived
has its sums' common factors pulled out. It runs in symengine.

Examples
--------
>>> import symengine as se
>>> q1, q2, u, m = se.symbols("q1 q2 u m")
>>> collected(m*u**2*(se.sin(q1)*se.sin(q2) + se.cos(q1)*se.cos(q2)), {q1, q2, u})
m*u**2*cos(q1 - q2)
"""

from __future__ import annotations

import symengine as se
import sympy as sp

from .budget import Work, expanded_terms, within_budget, work_of
from .common_denominator import over_common_denominator
from .factoring import expression, factored, factored_sums, over_shared_roots
from .forms import forms, merged
from .fourier import Fourier
from ..model.symbols import dummy_for, time_functions


def collected(expr, varying, fourier: Fourier | None = None):
    """An equation-of-motion entry (symengine) in textbook form, or ``expr`` itself when
    its expansion exceeds :data:`~dynsym.expr.budget.EXPANDED_TERMS` terms.

    ``varying`` is the set of the state's symbols (coordinates, rates); everything else is
    a constant. The result is equal to ``expr`` for every state.

    Examples
    --------
    >>> q1, q2, u, m, l = se.symbols("q1 q2 u m l")
    >>> e = m*l*(se.sin(q1)*se.sin(q2) + se.cos(q1)*se.cos(q2))*u**2 + m*l*u**2*se.sin(q1)**2
    >>> collected(e, {q1, q2, u})
    l*m*u**2*(sin(q1)**2 + cos(q1 - q2))
    """
    return collected_entries([expr], varying, fourier)[0][0]


def collected_entries(exprs, varying, fourier: Fourier | None = None) -> tuple[list, tuple]:
    """Each of ``exprs`` (symengine) through :func:`collected`, sharing one :class:`Fourier`
    cache, and the indices of those left as derived because they exceed the budget (each
    entry's budget counted once), or because the work the entries before them did left too
    little to pay for them (:class:`~dynsym.expr.budget.Work`: the entries are collected
    from the smallest expansion up, so the largest are left). The arguments of sines and
    cosines that hold no state symbol (a table turning at ``Omega*t``, a latitude ``lat``)
    are angles too (:func:`_time_angles`).

    Examples
    --------
    >>> q, u, w, t = se.symbols("q u Omega t")
    >>> collected_entries([u*(se.sin(q)**2 + se.cos(q)**2), u], {q, u})
    ([u, u], ())
    >>> collected_entries([u*(se.sin(w*t)**2 + se.cos(w*t)**2)], {q, u})
    ([u], ())
    """
    fourier, entries, kept = fourier or Fourier(), [], []
    exprs, back = _time_angles(exprs, frozenset(varying))
    varying = frozenset(varying) | set(back)
    done: dict = {}                  # each entry once (a mass matrix is symmetric)
    counted: dict = {}               # the entries' common subtrees counted once
    work = Work()
    for expr in sorted(dict.fromkeys(exprs), key=lambda e: expanded_terms(e, counted)):
        if expr not in done:
            done[expr] = _entry_collected(expr, varying, fourier, done, work) \
                if within_budget(expr, counted) else None
    rule = _single_angle([e for e in done.values() if e is not None])
    for index, expr in enumerate(exprs):
        if done[expr] is None:
            entries.append(expr)
            kept.append(index)
        else:
            entries.append(done[expr].xreplace(rule) if rule else done[expr])
    return ([e.subs(back) for e in entries] if back else entries), tuple(kept)


def _single_angle(entries) -> dict:
    """``{sin(2*a): 2*sin(a)*cos(a)}`` for each angle ``a`` whose sine or cosine the
    collected ``entries`` (one matrix's) hold at ``a`` itself too: one convention for the
    matrix, as a textbook writes ``m*l^2*sin(theta)^2*psi'' + 2*m*l^2*sin(theta)*
    cos(theta)*psi'*theta'`` (the collection's shorter ``sin(2*theta)`` printed next to
    ``sin(theta)*cos(theta)`` in the next equation).

    Examples
    --------
    >>> q, u = se.symbols("q u")
    >>> _single_angle([se.sin(2*q)*u, se.cos(q)*u**2])
    {sin(2*q): 2*sin(q)*cos(q)}
    >>> _single_angle([se.sin(2*q)*u, se.cos(2*q)])
    {}
    """
    found = _atoms(entries, (se.sin, se.cos))
    doubled = {f.args[0]: f for f in found
               if isinstance(f, se.sin) and isinstance(f.args[0], se.Mul)
               and f.args[0].args[0] == 2}
    single = {f.args[0] for f in found}
    return {f: 2 * se.sin(a / 2) * se.cos(a / 2) for a, f in doubled.items() if a / 2 in single}


def _entry_collected(expr, varying, fourier: Fourier, done: dict, work: Work):
    """One entry through :func:`collected` (its denominators and radicands first), or
    ``None`` where the work left (``work``) does not pay for it."""
    cleared = _denominators(expr, varying, fourier, done, work)
    found = _collected(_radicands(cleared, varying, fourier, done, work), varying, fourier,
                       work)
    return None if found is None else unit_circle(_no_longer(found, cleared, fourier), fourier)


_TRIG = (se.sin, se.cos, se.tan, se.cot, se.sec, se.csc)


def _atoms(exprs, types) -> set:
    """The subexpressions of ``exprs`` (symengine) of ``types``, each shared subtree
    visited once: symengine's ``atoms`` walks every path of an entry left as a product of
    sums, 3 s for a 3-D chain's forcing where this takes 0.02.

    Examples
    --------
    >>> x, y = se.symbols("x y")
    >>> sorted(_atoms([se.sin(x) * se.cos(y) + se.sin(x)**2], (se.sin, se.cos)), key=str)
    [cos(y), sin(x)]
    """
    seen, found, stack = set(), set(), list(exprs)
    while stack:
        e = stack.pop()
        if e not in seen:
            seen.add(e)
            if isinstance(e, types):
                found.add(e)
            stack.extend(e.args)
    return found


def unit_circle(expr, fourier: Fourier | None = None):
    """``expr`` with ``sin(a)^2 + cos(a)^2 = 1`` used for each number ``a`` whose sine's
    and cosine's squares it holds (a URDF's fixed rotation, ``-c*sin(1/5)^2 -
    c*cos(1/5)^2`` is ``-c``): in each sum holding them, one square written in the other
    (expanded there) where that is shorter, the inner sums first (a sum whose terms hold
    the square as a factor; each shared subtree once). The collection takes
    such sines and cosines for constants, so their squares are left to this last pass.

    Examples
    --------
    >>> c, x = se.symbols("c x")
    >>> a = se.Rational(1, 5)
    >>> unit_circle(x*(-c*se.sin(a)**2 - c*se.cos(a)**2 + se.sin(a)) + se.cos(a)**2)
    x*(-c + sin(1/5)) + cos(1/5)**2
    """
    fourier = fourier or Fourier()
    if not fourier.holds(expr, _numeric_angle, frozenset()):
        return expr
    found = _atoms([expr], (se.sin, se.cos, se.Pow))
    angles = {f.args[0] for f in found
              if isinstance(f, (se.sin, se.cos)) and not f.args[0].free_symbols}
    if not angles:
        return expr
    powers = {f for f in found if isinstance(f, se.Pow)}
    rules = [(se.cos(a)**2, 1 - se.sin(a)**2) for a in angles] + \
        [(se.sin(a)**2, 1 - se.cos(a)**2) for a in angles]
    rules = [(square, other) for square, other in rules if square in powers]
    if not rules:
        return expr
    done: dict = {}

    def visit(node):
        if not node.args:
            return node
        found = done.get(node)
        if found is None:
            found = node.func(*(visit(a) for a in node.args))
            if found.is_Add:
                for square, other in rules:
                    if any(square in se.Mul.make_args(t) for t in found.args):
                        written = se.expand(found.subs({square: other}))
                        if fourier.size(written) < fourier.size(found):
                            found = written
            done[node] = found
        return found

    return visit(expr)


def _numeric_angle(node, _varying) -> bool:
    """A sine or cosine of a number."""
    return isinstance(node, (se.sin, se.cos)) and not node.args[0].free_symbols


def _time_angles(exprs, varying: frozenset) -> tuple[list, dict]:
    """``exprs`` with each sine and cosine (or tangent, ...) of an argument that holds
    symbols, none of ``varying`` (time, a constant angle), written as one of a new angle
    symbol, an integer multiple of an argument seen before in that one's
    (``sin(2*Omega*t)`` is ``sin(2*a)``), and ``{angle symbol: argument}`` to put them
    back."""
    timed = {f for f in _atoms(exprs, _TRIG)
             if f.args[0].free_symbols and not f.args[0].free_symbols & varying}
    arguments = sorted({f.args[0] for f in timed}, key=lambda a: len(str(a)))
    angles: dict = {}                                # argument -> its angle symbol's multiple
    back: dict = {}
    for argument in arguments:
        multiple = None
        for symbol, base in back.items():
            ratio = se.expand(argument / base)
            if ratio.is_Integer:
                multiple = ratio * symbol
                break
        if multiple is None:
            symbol = se.Symbol(f"_time_angle{len(back)}")
            back[symbol] = argument
            multiple = symbol
        angles[argument] = multiple
    if not angles:
        return list(exprs), {}
    swap = {f: type(f)(angles[f.args[0]]) for f in timed}
    return [e.subs(swap) for e in exprs], back


#: A collected entry is kept unless it is longer than this many times the entry as
#: derived (which is kept then): textbook forms are expanded sums, and a product of sums
#: as derived (a 3-D chain's relative rotations) can be much shorter.
LONGER = 1.25


def _no_longer(found, derived, fourier: Fourier):
    """``found``, or ``derived`` where ``found`` is more than :data:`LONGER` times as long
    (with the common factors of its sums pulled out where that is shorter,
    :func:`~dynsym.expr.factoring.factored_sums`)."""
    if fourier.size(found) <= LONGER * fourier.size(derived):
        return found
    pulled = factored_sums(derived)
    return pulled if fourier.size(pulled) < fourier.size(derived) else derived


def _collected_within_budget(expr, derived, varying, fourier: Fourier, work: Work):
    """``expr`` through :func:`_collected` where it is within the budget (and the work
    left pays for it) and the result no longer than ``derived`` (:func:`_no_longer`); else
    ``derived``."""
    found = _collected(expr, varying, fourier, work) if within_budget(expr) else None
    return derived if found is None else _no_longer(found, derived, fourier)


def _radicands(expr, varying, fourier: Fourier, done: dict, work: Work):
    """``expr`` with the base of each power of it that is not whole and holds a state
    symbol through :func:`collected` (each once: ``done``; within the budget), the bases
    inside it first: a spring's length under its square root, ``sqrt(d**2*sin(q)**2 +
    d**2*cos(q)**2)`` as ``sqrt(d**2)``.

    Examples
    --------
    >>> q, d = se.symbols("q d")
    >>> _radicands(1/se.sqrt(d**2*se.sin(q)**2 + d**2*se.cos(q)**2 + 1), frozenset({q}),
    ...            Fourier(), {}, Work())
    (1 + d**2)**(-1/2)
    """
    if not fourier.holds(expr, _radical, varying):
        return expr
    if expr.is_Pow and not expr.exp.is_Integer:
        base = expr.base
        if base not in done:
            inner = _radicands(base, varying, fourier, done, work)
            done[base] = _collected_within_budget(inner, base, varying, fourier, work)
        return se.Pow(done[base], expr.exp)
    return expr.func(*(_radicands(a, varying, fourier, done, work) for a in expr.args))


def _radical(node, varying: frozenset) -> bool:
    """A power that is not whole of a base holding a state symbol."""
    return node.is_Pow and not node.exp.is_Integer and bool(node.base.free_symbols & varying)


def _holds_inner_fraction(node, _varying) -> bool:
    return node.is_Pow and _inner_fraction(node)


def _inner_fraction(power) -> bool:
    """A sum to a negative integer power whose terms divide by something: a fraction
    inside a denominator."""
    return power.exp.is_Integer and power.exp < 0 and power.base.is_Add \
        and any(f.is_Pow and f.exp.is_Number and f.exp < 0
                for term in power.base.args for f in se.Mul.make_args(term))


def _denominators(expr, varying, fourier: Fourier, done: dict, work: Work):
    """``expr`` with each sum in a denominator that holds a fraction written over its
    common denominator and inverted, its numerator through :func:`collected` (each once:
    ``done``; within the budget), the inner ones first: a four-bar's eliminated speed's
    ``1/(c*cos(q3) - c*sin(q3)*cos(q2)/sin(q2))`` is ``-sin(q2)/(c*sin(q3 - q2))``.

    Examples
    --------
    >>> q2, q3, c = se.symbols("q2 q3 c")
    >>> _denominators(1/(c*se.cos(q3) - c*se.sin(q3)*se.cos(q2)/se.sin(q2)),
    ...               frozenset({q2, q3}), Fourier(), {}, Work())
    -sin(q2)/(c*sin(-q2 + q3))
    """
    if not fourier.holds(expr, _holds_inner_fraction, varying):
        return expr
    if expr.is_Pow and _inner_fraction(expr):
        base = _denominators(expr.base, varying, fourier, done, work)
        if not (base.is_Add and _inner_fraction(se.Pow(base, expr.exp))):
            return se.Pow(base, expr.exp)
        numerator, denominator = base.as_numer_denom()
        numerator = se.expand(numerator)
        if numerator not in done:
            done[numerator] = _collected_within_budget(numerator, numerator, varying, fourier,
                                                       work)
        return se.Pow(denominator / done[numerator], -expr.exp)
    return expr.func(*(_denominators(a, varying, fourier, done, work) for a in expr.args))


def _collected(expr, varying, fourier: Fourier, work: Work):
    """:func:`collected` of an entry within the budget: of the entry as it is and, when
    its terms divide by sines and cosines of angles, of the entry over their common
    denominator (:func:`over_common_denominator`), the shorter; each paid from ``work``
    (:func:`~dynsym.expr.budget.work_of`): ``None`` where the work left does not pay for
    the first, the first where it does not pay for the second."""
    terms = se.Add.make_args(se.expand(expr))
    groups = _groups(terms, varying, fourier)
    if not work.spend(work_of(groups)):
        return None
    found = _by_groups(groups, fourier)
    if not any(fourier.sines_cosines(f, varying) for key in groups for f in se.Mul.make_args(key)):
        return found                 # no key divides by a sine or cosine, or holds a tangent
    combined = over_common_denominator(terms, varying, fourier)
    if combined is None:
        return found
    groups = _groups(se.Add.make_args(se.expand(combined)), varying, fourier)
    if not work.spend(work_of(groups)):
        return found
    return min((found, _by_groups(groups, fourier)), key=fourier.size)


def _groups(terms, varying, fourier: Fourier) -> dict:
    """An expanded entry's ``terms`` as ``{key: [(constant, trig), ...]}`` by
    :meth:`~dynsym.expr.fourier.Fourier.split`."""
    groups: dict = {}
    for term in terms:
        constant, key, trig = fourier.split(term, varying)
        groups.setdefault(key, []).append((constant, trig))
    return groups


def _by_groups(groups: dict, fourier: Fourier):
    """:func:`collected` of the sum of an expanded entry's terms in ``groups``
    (:func:`_groups`), as they are."""
    total = []
    for key, items in groups.items():
        classes: dict = {}
        for c, trig in items:
            classes.setdefault(fourier.arguments(trig), []).append((c, trig))
        candidates = forms(items, fourier)
        if len(classes) > 1:
            by_class: dict = {}
            for members in classes.values():
                for m, c in min(forms(members, fourier), key=fourier.cost).items():
                    by_class.setdefault(m, []).append(c)
            candidates += (merged(by_class),)
        total.append(key * expression(min(candidates, key=fourier.cost)))
    return factored(over_shared_roots(total))


def fits(expr) -> bool:
    """True when :func:`textbook` simplifies the model expression ``expr`` (sympy): it is
    within :func:`within_budget`."""
    return within_budget(_plain(sp.sympify(expr))[0])


def textbook(expr) -> sp.Expr:
    """A model expression (sympy, functions of time) through :func:`collected`.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> a, b = coordinate("a"), coordinate("b")
    >>> m, l = sp.symbols("m l")
    >>> textbook(m*l*(sp.sin(a)*sp.cos(b) - sp.cos(a)*sp.sin(b))*derivative(b, 1)**2 + m*l)
    l*m*(sin(a(t) - b(t))*Derivative(b(t), t)**2 + 1)
    """
    converted, varying, back = _plain(sp.sympify(expr))
    return sp.sympify(collected(converted, varying)).xreplace(back)


def _plain(expr) -> tuple:
    """``(converted, varying, back)``: ``expr`` (sympy, functions of time) in symengine,
    each function of time, rate and other symbol a plain symbol ``_s0, _s1, ...``
    numbered as :func:`collected_frozen` numbers the symbols of ``expr`` frozen (by
    name); the plain symbols of the functions and rates; the map from each plain symbol
    (sympy) to what it stands for. Renamed in symengine: freezing in sympy and renaming
    there rebuild the tree twice, two thirds of the time of a 20-link pendulum's
    ``--explain`` steps.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate, derivative
    >>> a, m = coordinate("a"), sp.Symbol("m")
    >>> converted, varying, back = _plain(m*sp.sin(a)*derivative(a, 1))
    >>> converted, sorted(map(str, varying)), back[sp.Symbol("_s0")]
    (_s1*_s2*sin(_s0), ['_s0', '_s1'], a(t))
    """
    functions = list(time_functions(expr))
    marks = [se.Symbol(f"\0{i}") for i in range(len(functions))]
    first = se.sympify(expr).xreplace(dict(zip(map(se.sympify, functions), marks)))
    originals = {str(symbol): symbol for symbol in expr.free_symbols}
    keys = {mark: "_" + dummy_for(f).name for mark, f in zip(marks, functions)}
    keys.update({symbol: str(symbol) for symbol in first.free_symbols
                 if symbol not in keys})
    order = sorted(keys, key=keys.get)
    plain = {old: se.Symbol(f"_s{i}") for i, old in enumerate(order)}
    stands = dict(zip(marks, functions))
    back = {sp.Symbol(plain[old].name): stands[old] if old in stands else originals[str(old)]
            for old in order}
    return first.xreplace(plain), {plain[mark] for mark in marks}, back


def collected_frozen(frozen, state) -> sp.Expr:
    """:func:`collected` of a frozen sympy expression whose symbols ``state`` are the
    coordinates, rates and functions of time (the rest constants), in sympy.

    Examples
    --------
    >>> th, dth, m = sp.symbols("theta theta' m")
    >>> collected_frozen(m*sp.sin(th)**2*dth + m*sp.cos(th)**2*dth, {th, dth})
    m*theta'
    """
    # plain names both ways: symengine keeps no assumptions and no dummies
    plain = {d: sp.Symbol(f"_s{i}") for i, d in enumerate(sorted(frozen.free_symbols, key=str))}
    varying = {se.Symbol(plain[d].name) for d in state if d in plain}
    result = sp.sympify(collected(se.sympify(frozen.xreplace(plain)), varying))
    return result.xreplace({s: d for d, s in plain.items()})
