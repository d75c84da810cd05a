"""Products of sines and cosines of angles as sums of sines and cosines (the harmonic
forms' algebra in symengine), and the caches one simplification run shares
(:class:`Fourier`): the size of each subtree, how each factor of a term splits, the exact
harmonics of a product (:mod:`dynsym.expr.harmonics`).

Examples
--------
>>> import symengine as se
>>> a, b = se.symbols("a b")
>>> Fourier()(((se.sin, a), (se.sin, b))) == se.cos(a - b)/2 - se.cos(a + b)/2
True
"""

from __future__ import annotations

import symengine as se

from . import harmonics

_ONE = se.Integer(1)


def _product(kind_a, a, kind_b, b):
    """``kind_a(a) * kind_b(b)`` as a sum of sines and cosines (``kind`` is se.sin/se.cos);
    symengine normalizes the signs of the arguments."""
    plus, minus = a + b, a - b
    if kind_a is kind_b is se.cos:
        return (se.cos(minus) + se.cos(plus)) / 2
    if kind_a is kind_b:
        return (se.cos(minus) - se.cos(plus)) / 2
    if kind_a is se.sin:
        return (se.sin(plus) + se.sin(minus)) / 2
    return (se.sin(plus) - se.sin(minus)) / 2


def harmonic_of_term(term):
    """``(coefficient, kind, argument)`` of a term ``c * sin(x)``, ``c * cos(x)`` or ``c``."""
    trig = [f for f in (term.args if term.is_Mul else (term,)) if isinstance(f, (se.sin, se.cos))]
    if not trig:
        return term, None, None
    return term / trig[0], type(trig[0]), trig[0].args[0]


class Fourier:
    """Products of sines and cosines as sums of sines and cosines (cached by product), and
    the other caches one simplification run shares: the size of each subtree and how
    each factor splits (:meth:`split`)."""

    def __init__(self):
        self._cache = {}
        self._products = {}
        self.angles = frozenset()
        self._sizes: dict = {}
        self._factors: dict = {}        # varying -> {factor: how it splits}
        self._angles: dict = {}        # symbol -> its number in harmonics' vectors
        self._vectors: dict = {}
        self._exact: dict = {}
        self._leading: dict = {}
        self._components: dict = {}
        self._trig: dict = {}
        self._monomials: dict = {}
        self._symbols: dict = {}
        self._powers: dict = {}
        self._holding: dict = {}        # (test, varying) -> {subtree: whether it holds one}
        self._combinations: dict = {}
        self._arguments: dict = {}

    def products(self, kind, arg):
        """``kind(arg)`` by the addition formulas as a polynomial in sines and cosines of
        the angles (the terms of ``arg``, integer multiples taken apart); 1 for no kind."""
        if kind is None:
            return se.Integer(1)
        if (kind, arg) not in self._products:
            terms = se.Add.make_args(arg)
            first = terms[0]
            if len(terms) > 1:
                a, b = first, arg - first
            else:
                n = first.args[0] if first.is_Mul and first.args[0].is_Number else se.Integer(1)
                angle = first / n
                if not (n.is_integer and abs(n) > 1):
                    self.angles = self.angles | arg.free_symbols
                    return kind(arg)
                a = angle if n > 0 else -angle
                b = first - a
            sa, ca = self.products(se.sin, a), self.products(se.cos, a)
            sb, cb = self.products(se.sin, b), self.products(se.cos, b)
            value = sa * cb + ca * sb if kind is se.sin else ca * cb - sa * sb
            self._products[(kind, arg)] = se.expand(value)
        return self._products[(kind, arg)]

    def __call__(self, factors: tuple):
        """The product of ``factors`` (``(kind, argument)`` pairs, sorted) as a sum; built
        on the product of all but the last factor, so that shared prefixes are done once."""
        if not factors:
            return se.Integer(1)
        if factors not in self._cache:
            kind, arg = factors[-1]
            parts = []
            for term in se.Add.make_args(self(factors[:-1])):
                c, k, a = harmonic_of_term(term)
                parts.append(c * (kind(arg) if k is None else _product(k, a, kind, arg)))
            self._cache[factors] = se.expand(se.Add(*parts))
        return self._cache[factors]


    # ---- harmonics of integer combinations of angles, exactly (dynsym.expr.harmonics) --
    def _vector(self, arg):
        """``arg`` as a harmonics vector when it is an integer combination of symbols,
        else ``None``."""
        if arg not in self._vectors:
            vector = {}
            for term in se.Add.make_args(arg):
                n, symbol = (term.args if term.is_Mul and len(term.args) == 2
                             else (se.Integer(1), term))
                if not (n.is_Integer and isinstance(symbol, se.Symbol)):
                    vector = None
                    break
                index = self._angles.setdefault(symbol, len(self._angles))
                vector[index] = vector.get(index, 0) + int(n)
            self._vectors[arg] = vector and tuple(sorted((i, n) for i, n in vector.items() if n))
        return self._vectors[arg]

    def exact(self, items) -> list | None:
        """``items`` (``(c, trig)``) as ``(c, (reduced, scale))``: the product of sines
        and cosines as a sum of harmonics expanded by the addition formulas
        (:func:`harmonics.scaled_reduced`), integers over their denominator; ``None``
        unless every argument is an integer combination of symbols."""
        found = []
        for c, trig in items:
            if trig not in self._exact:
                vectors = [self._vector(arg) for _, arg in trig]
                if any(v is None for v in vectors):
                    return None
                self._exact[trig] = harmonics.scaled_reduced(
                    [("sin" if kind is se.sin else "cos", v)
                     for (kind, _), v in zip(trig, vectors)],
                    self._component)
                self.angles = self.angles | {a for _, arg in trig for a in arg.free_symbols}
            found.append((c, self._exact[trig]))
        return found

    def _component(self, factors: tuple) -> tuple[dict, int]:
        """:func:`harmonics.reduced_component`, cached (products share their angles'
        factors)."""
        if factors not in self._components:
            self._components[factors] = harmonics.reduced_component(factors)
        return self._components[factors]

    def combination(self, by_constant: dict, sign: int, scale: int):
        """``sum(sign * n / scale * c)`` over ``{c: n}`` (``n`` integers), expanded; once
        a run for equal integers (a 3-D chain's forms ask for 550 such sums 7768 times).

        Examples
        --------
        >>> m, l = se.symbols("m l")
        >>> total = Fourier().combination({m: 3, l * (m + l): 1, l: 0}, -1, 2)
        >>> total == se.expand(-(3*m + l*m + l**2) / 2)
        True
        """
        memo = (tuple(by_constant.items()), sign, scale)
        found = self._combinations.get(memo)
        if found is None:
            found = self._combinations[memo] = se.expand(se.Add(*[
                se.Rational(sign * n, scale) * c for c, n in by_constant.items() if n]))
        return found

    def arguments(self, trig: tuple) -> tuple:
        """The texts of the arguments of ``trig``'s ``(kind, argument)`` pairs, sorted:
        what the terms whose sines and cosines are of the same angles share; once a run
        for each product (a 20-link pendulum's 4410 terms have 401).

        Examples
        --------
        >>> a, b = se.symbols("a b")
        >>> Fourier().arguments(((se.cos, b), (se.sin, a - b), (se.sin, b)))
        ('a - b', 'b', 'b')
        """
        found = self._arguments.get(trig)
        if found is None:
            found = self._arguments[trig] = tuple(sorted(str(arg) for _, arg in trig))
        return found

    def trig_product(self, trig: tuple):
        """The product of ``trig``'s ``(kind, argument)`` pairs in symengine, cached."""
        found = self._trig.get(trig)
        if found is None:
            found = self._trig[trig] = se.Mul(*[kind(arg) for kind, arg in trig])
        return found

    def harmonics_of(self, monomial: tuple) -> tuple[dict, int]:
        """:func:`harmonics.harmonics_of`, cached."""
        if monomial not in self._leading:
            self._leading[monomial] = harmonics.harmonics_of(monomial)
        return self._leading[monomial]

    def harmonic(self, harmonic: tuple):
        """``(sign, kind(argument))`` in symengine of a normal harmonic (symengine may
        write it with the opposite sign of the argument)."""
        if harmonic not in self._monomials:
            kind, vector = harmonic
            angle = self._symbol
            value = (se.sin if kind == "sin" else se.cos)(
                se.Add(*[n * angle(i) for i, n in vector]))
            sign = -1 if value.is_Mul else 1
            self._monomials[harmonic] = (sign, sign * value)
        return self._monomials[harmonic]

    def monomial(self, monomial: tuple):
        """A product ``((i, cos power, sin power), ...)`` of the angles' sines and
        cosines in symengine."""
        if monomial not in self._monomials:
            self._monomials[monomial] = se.Mul(*[
                se.cos(self._symbol(i)) ** c * se.sin(self._symbol(i)) ** s
                for i, c, s in monomial])
        return self._monomials[monomial]

    def trig_pairs(self, monomial: tuple) -> tuple:
        """A product ``((i, cos power, sin power), ...)`` as the sorted ``(kind, angle)``
        pairs of :meth:`split` (powers repeated)."""
        pairs = [(str(pair), pair) for i, c, s in monomial
                 for pair in [(se.cos, self._symbol(i))] * c + [(se.sin, self._symbol(i))] * s]
        return tuple(pair for _, pair in sorted(pairs, key=lambda item: item[0]))

    def sines_cosines(self, factor, varying: frozenset) -> tuple:
        """:func:`_as_sines_cosines` of ``factor``, cached."""
        memo = (factor, varying)
        if memo not in self._powers:
            self._powers[memo] = _as_sines_cosines(factor, varying)
        return self._powers[memo]

    def holds(self, expr, test, varying: frozenset) -> bool:
        """True when a node of ``expr`` passes ``test(node, varying)``, each subtree
        tested once a run: the entries of a matrix share theirs (a 3-D chain's products
        of its rotations' sums), where a walk of each entry visits them again.

        Examples
        --------
        >>> x, y = se.symbols("x y")
        >>> fourier = Fourier()
        >>> fourier.holds(x*se.sqrt(y + 1), lambda e, v: e.is_Pow and e.base.free_symbols & v,
        ...               frozenset({y})), fourier.holds(x + y, lambda e, v: e.is_Pow,
        ...                                           frozenset())
        (True, False)
        """
        memo = self._holding.setdefault((test, varying), {})
        return _holds(expr, test, varying, memo)

    def angle_index(self, angle) -> int | None:
        """The number of ``angle`` in the monomials of :meth:`exact`, ``None`` when no
        product it was given holds ``angle``."""
        return self._angles.get(angle)

    def _symbol(self, index: int):
        if len(self._symbols) != len(self._angles):
            self._symbols = {i: a for a, i in self._angles.items()}
        return self._symbols[index]

    def size(self, expr) -> int:
        """Nodes in a symengine expression tree (the measure of "shorter")."""
        count = self._sizes.get(expr)
        if count is None:
            count = self._sizes[expr] = 1 + sum(self.size(a) for a in expr.args)
        return count

    def cost(self, form: dict) -> int:
        """The size of a form ``{monomial: coefficient}``."""
        return sum(self.size(m) + self.size(c) for m, c in form.items())

    def split(self, term, varying: frozenset):
        """A term of an expanded entry as ``(constant, key, trig)``: the factor free of
        ``varying``, the rest that is not a positive power of a sine or cosine, and those
        powers as ``(kind, argument)`` repeated (sorted by their text)."""
        memo = self._factors.get(varying)
        if memo is None:
            memo = self._factors[varying] = {}
        constant, key, trig = [], [], []
        for factor in (term.args if term.is_Mul else (term,)):
            found = memo.get(factor)
            if found is None:
                found = memo[factor] = _factor(factor, varying)
            part, value = found
            (constant if part == 0 else key if part == 1 else trig).extend(value)
        trig.sort(key=lambda item: item[0])
        return _product_of(constant), _product_of(key), tuple(pair for _, pair in trig)


def _holds(expr, test, varying: frozenset, memo: dict) -> bool:
    """:meth:`Fourier.holds` with its memo."""
    found = memo.get(expr)
    if found is None:
        found = memo[expr] = bool(test(expr, varying)) or any(
            _holds(a, test, varying, memo) for a in expr.args)
    return found


def _product_of(factors: list):
    """``se.Mul(*factors)``, without building a product of one factor or of none."""
    if len(factors) == 1:
        return factors[0]
    return se.Mul(*factors) if factors else _ONE


def _factor(factor, varying: frozenset) -> tuple[int, list]:
    """How a factor of a term splits (:meth:`Fourier.split`): ``(0, [factor])`` constant,
    ``(1, [factor])`` key, or ``(2, [(text, (kind, argument)), ...])`` a positive power of
    a sine or cosine."""
    base, exp = factor.as_base_exp() if factor.is_Pow else (factor, se.Integer(1))
    if not (factor.free_symbols & varying):
        return 0, [factor]
    if isinstance(base, (se.sin, se.cos)) and exp.is_integer and exp > 0:
        pair = (type(base), base.args[0])
        return 2, [(str(pair), pair)] * int(exp)
    return 1, [factor]


#: The reciprocal functions as ``{function: ((kind, power), ...)}`` of sines and cosines.
_RECIPROCALS = {se.tan: ((se.sin, 1), (se.cos, -1)), se.cot: ((se.cos, 1), (se.sin, -1)),
                se.sec: ((se.cos, -1),), se.csc: ((se.sin, -1),)}


def _as_sines_cosines(factor, varying) -> tuple:
    """``factor`` as ``((kind, angle, power), ...)`` when it is a power of a sine, cosine,
    tangent, cotangent, secant or cosecant of one state symbol, else ``()``."""
    base, exp = factor.as_base_exp() if factor.is_Pow else (factor, se.Integer(1))
    if not (exp.is_Integer and len(base.args) == 1 and base.args[0] in varying):
        return ()
    angle = base.args[0]
    if isinstance(base, (se.sin, se.cos)):
        return ((type(base), angle, int(exp)),)
    pairs = _RECIPROCALS.get(type(base), ())
    return tuple((kind, angle, n * int(exp)) for kind, n in pairs)
