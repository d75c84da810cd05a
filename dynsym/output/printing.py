"""Printers for results: plain text with primes, LaTeX with dots.

Coordinates print as their names (``theta`` rather than ``theta(t)``); time derivatives as
``theta'`` / ``theta''`` in text and as ``\\dot{\\theta}`` / ``\\ddot{\\theta}`` in LaTeX.
A piecewise value prints in the DSL's syntax, ``cases(a if x < 0, b otherwise)``, so that
text output reads back as an answer. The JSON output uses sympy's own ``str`` instead,
where coordinates stay functions of t (:func:`sympy_text`: the same text, faster on large
equations). Every printer here orders a sum's terms as sympy does, without evaluating each
coefficient (:class:`TermOrder`), and prints a repeated subexpression once
(:class:`Remembered`).

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> text(sp.cos(th) * derivative(th, 1)**2)
"cos(theta)*theta'^2"
>>> latex(sp.cos(th) * derivative(th, 2))
'\\\\cos{\\\\left(\\\\theta \\\\right)} \\\\ddot{\\\\theta}'
"""

from __future__ import annotations

import functools
import re

import sympy as sp
from sympy.core.exprtools import decompose_power
from sympy.core.sorting import default_sort_key
from sympy.functions.elementary.trigonometric import TrigonometricFunction
from sympy.printing.conventions import split_super_sub
from sympy.printing.latex import LatexPrinter, greek_letters_set, other_symbols, \
    tex_greek_dictionary
from sympy.printing.precedence import PRECEDENCE, precedence
from sympy.printing.str import StrPrinter

from ..expr.decimals import decimal_text, holds_decimal, numeric_value, printed_decimal, \
    printed_float, spread_decimals, terminating_decimal
from ..model.symbols import is_time_function, order_of


def _complex(number) -> complex:
    """``complex(number)`` of a sympy number; a rational's by Python's division (correctly
    rounded, like sympy's ``evalf`` that ``complex`` goes through, at a fraction of its
    cost)."""
    if number.is_Rational:
        try:
            return complex(number.p / number.q)
        except OverflowError:
            pass
    return complex(number)


def _numbered(key):
    """``key`` (a nested tuple of sympy's sort key) with the numbers in its names padded
    to one width, so that they compare as numbers (``q2`` before ``q10``); the order of
    names whose numbers are single digits is unchanged."""
    if isinstance(key, str):
        return _NUMBER.sub(lambda m: m.group().zfill(12), key)
    if isinstance(key, tuple):
        return tuple(_numbered(k) for k in key)
    return key


_NUMBER = re.compile(r"\d+")


@functools.lru_cache(maxsize=65536)
def natural_key(expr):
    """sympy's ``default_sort_key`` with the numbers in names compared as numbers: a sum
    of ``cos(q1 - q2)`` and ``cos(q1 - q10)``, or of ``m2`` and ``m10``, in that order
    (string order put ``q10`` first); the order of other names is sympy's. Once per
    process for equal expressions: a factor that is a sum is a generator of each sum that
    holds it, its key's names padded again at every level (a 20-link pendulum's
    ``--explain`` steps called :func:`_numbered` 2.3 million times).

    Examples
    --------
    >>> q1, q2, q10 = sp.symbols("q1 q2 q10")
    >>> sorted([sp.cos(q1 - q10), sp.cos(q1 - q2), q10, q2], key=natural_key)
    [q2, q10, cos(q1 - q2), cos(q1 - q10)]
    """
    return _numbered(default_sort_key(expr))


def _term_data(expr, generator_key=default_sort_key) -> list | None:
    """The terms of a sum with what sympy sorts them by (``Expr.as_terms``: each term's
    coefficient as ``(real, imaginary)``, its powers of the generators as a tuple of
    exponents, its noncommutative factors), ``None`` when a term is an ``Order``; the
    generators ordered by ``generator_key`` (sympy's: ``default_sort_key``)."""
    rows, generators = [], set()
    for term in expr.args:
        if term.is_Order:
            return None
        coefficient, rest = term.as_coeff_Mul()
        value, powers, noncommutative = _complex(coefficient), {}, []
        for factor in (() if rest is sp.S.One else sp.Mul.make_args(rest)):
            if factor.is_number:
                try:
                    value *= complex(factor)
                    continue
                except (TypeError, ValueError):
                    pass
            if factor.is_commutative:
                base, exponent = decompose_power(factor)
                powers[base] = exponent
                generators.add(base)
            else:
                noncommutative.append(factor)
        rows.append((term, (value.real, value.imag), powers, tuple(noncommutative)))
    index = {g: i for i, g in enumerate(sorted(generators, key=generator_key))}
    data = []
    for term, value, powers, noncommutative in rows:
        monomial = [0] * len(index)
        for base, exponent in powers.items():
            monomial[index[base]] = exponent
        data.append((term, (value, tuple(monomial), noncommutative)))
    return data


class TermOrder:
    """A printer mixin: the terms of a sum in sympy's default order
    (``Expr.as_ordered_terms``), the same order from :func:`_term_data`, whose exact
    coefficients skip the numerical evaluation sympy spends most of a large equation's
    printing on (the sort key is sympy's own, ``Expr._parse_order``). Sums of a number and
    one other term (where sympy has a special case) and other orders are sympy's own.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> class Printer(TermOrder, StrPrinter):
    ...     pass
    >>> e = sp.Rational(1, 3)*x**2 - 2*x*y + sp.sqrt(2)*y + 5
    >>> Printer().doprint(e) == str(e)
    True
    """

    #: Whether a sum prints with its first term that is not negative first
    #: (:func:`positive_first`); the sign rules (:mod:`dynsym.output.signs`) read sympy's
    #: own order.
    positive_first = False

    #: Whether the numbers in names order as numbers (:func:`natural_key`: ``q2`` before
    #: ``q10``); the JSON keeps sympy's order.
    natural = False

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._generator_keys: dict = {}

    def _generator_key(self, generator):
        """:func:`natural_key` or ``default_sort_key`` of a generator, once per printer
        (the entries of a matrix share their masses, lengths, sines and cosines)."""
        found = self._generator_keys.get(generator)
        if found is None:
            found = self._generator_keys[generator] = (
                natural_key if self.natural else default_sort_key)(generator)
        return found

    def _as_ordered_terms(self, expr, order=None):
        special = len(expr.args) == 2 and any(isinstance(a, (sp.Number, sp.NumberSymbol))
                                              for a in expr.args)
        data = _term_data(expr, self._generator_key) \
            if (order or self.order) is None and not special else None
        if data is None:
            terms = super()._as_ordered_terms(expr, order=order)
        else:
            key, reverse = expr._parse_order(None)
            terms = [term for term, _ in sorted(data, key=key, reverse=reverse)]
        return positive_first(terms) if self.positive_first else terms


def positive_first(terms: list) -> list:
    """``terms`` with the first that is not negative moved to the front.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> positive_first([-x, -y, sp.Integer(3), x*y])
    [3, -x, -y, x*y]
    """
    lead = next((i for i, term in enumerate(terms) if not term.could_extract_minus_sign()),
                0)
    return [terms[lead], *terms[:lead], *terms[lead + 1:]]


class Remembered:
    """A printer mixin: each subexpression printed once per printer (equations of motion
    repeat theirs, across entries too); the text of an expression printed alone (a float
    at the top keeps its trailing zeros in sympy's ``str``) is remembered apart."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._remembered: dict = {}

    def _print(self, expr, **kwargs) -> str:
        if kwargs:
            return super()._print(expr, **kwargs)
        key = (expr, self._print_level == 0, getattr(self, "_argument", False))
        found = self._remembered.get(key)
        if found is None:
            found = self._remembered[key] = super()._print(expr)
        return found


class Floats:
    """A printer mixin: a decimal to at most ten significant digits
    (:func:`~dynsym.expr.decimals.printed_float`) without trailing zeros, alone as in a
    sum (sympy's ``str`` keeps them at the top: ``1.29245626344300``)."""

    def __init__(self, settings=None):
        super().__init__({"full_prec": False, **(settings or {})})

    def _print_Float(self, expr):
        return super()._print_Float(printed_float(expr))


class ImaginaryJ:
    """A printer mixin: the imaginary unit as Python writes it, ``1j`` (and ``2.5j``
    for a number times it), never ``I``, which a problem may name (an inertia)."""

    def _print_ImaginaryUnit(self, expr):
        return "1j"

    def _print_Mul(self, expr):
        coeff, rest = expr.as_coeff_Mul()
        if rest is sp.I and (coeff.is_Float or coeff.is_Integer):    # (a fraction: 1j/2)
            return self._print(coeff) + "j"
        return super()._print_Mul(expr)


class DecimalConvention:
    """A printer mixin: one convention for the numbers of one expression. In an expression
    that holds a decimal (``9.81``, ``0.48``), a fraction as long as its decimal prints as
    the decimal too (``0.6``, not ``3/5``) and so does a function's argument (``sin(0.5)``
    next to ``sin(0.1)``, not ``sin(1/2)``; a URDF's decimals come in as rationals); an
    expression that is a number holding a function of a decimal prints as one number
    (:func:`~dynsym.expr.decimals.numeric_value`; ``9.81*cos(0.513948941644)`` at a decimal
    coordinate). A sine's or cosine's (or tangent's) number is an angle in radians and
    prints as a decimal wherever it is one (``cos(0.2)``, a URDF's fixed rotation, also
    in equations with no other decimal; ``sin(1/3)`` stays). Elsewhere fractions stay
    (``2*m*r^2/5``, ``asin(2/5)``). The JSON (:class:`SympyText`) keeps every exact
    form."""

    _ties = False           # the expression being printed holds a decimal
    _argument = False       # printing a function's numeric arguments

    def doprint(self, expr, ties: bool | None = None):
        """``expr`` printed; ``ties`` says whether its convention is decimals (by default,
        whether it holds a decimal)."""
        expr = spread_decimals(numeric_value(expr))
        ties = holds_decimal(expr) if ties is None else ties
        if ties != self._ties:
            self._remembered.clear()
        self._ties = ties
        return super().doprint(expr)

    def _decimal(self, number) -> str | None:
        """``number`` as a decimal where this expression's convention prints one."""
        if self._argument:
            return decimal_text(number)
        return printed_decimal(number, ties=self._ties)

    def _print_Function(self, expr, *args, **kwargs):
        if not ((self._ties or isinstance(expr, TrigonometricFunction))
                and all(a.is_Rational for a in expr.args)):
            return super()._print_Function(expr, *args, **kwargs)
        self._argument = True
        try:
            return super()._print_Function(expr, *args, **kwargs)
        finally:
            self._argument = False


class SympyText(Floats, ImaginaryJ, Remembered, TermOrder, StrPrinter):
    """sympy's ``str`` (what the JSON output holds), faster on large sums; the imaginary
    unit ``1j`` (:class:`ImaginaryJ`)."""


def sympy_text(expr, printer: SympyText | None = None) -> str:
    """``str(expr)``, by :class:`SympyText` (``printer``, to share what it remembers).

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> sympy_text(sp.cos(x)**2/3 + x - 1)
    'x + cos(x)**2/3 - 1'
    """
    return (printer or SympyText()).doprint(sp.sympify(expr))


def _reciprocal(expr) -> sp.Expr | None:
    """The denominator of ``expr`` when its numerator is 1 (``1/(l*x)``), else ``None``."""
    numerator, denominator = sp.fraction(expr)
    return denominator if numerator == 1 and denominator != 1 else None


def _decimal_root(coeff, rest) -> tuple[str, str, sp.Expr] | None:
    """``("", "9.81", rest / sqrt(109))`` for ``coeff * rest = 3/10 * sqrt(109) * rest``
    (``"-"`` first for a negative ``coeff``): a decimal times the root of an integer,
    printed, in text and LaTeX alike, as the root of one decimal where
    ``coeff**2`` times the integer is one (:func:`terminating_decimal`; the root of a given
    value such as g = 9.81, ``sqrt(9.81)/sqrt(l)`` for ``0.3*sqrt(109)/sqrt(l)``) no longer
    than the product; ``None`` otherwise (``sqrt(2)/2`` and ``3*sqrt(805)/5`` stay, and
    ``1.962*sqrt(3)``, a product of given decimals and a cosine, is not
    ``sqrt(11.548332)``)."""
    if not (coeff.is_Rational and terminating_decimal(coeff)):
        return None
    roots = [f for f in sp.Mul.make_args(rest)
             if f.is_Pow and f.base.is_Integer and f.base > 0 and f.exp == sp.S.Half]
    if len(roots) != 1:
        return None
    decimal = terminating_decimal(coeff**2 * roots[0].base)
    if decimal is None or len(f"sqrt({decimal})") > \
            len(f"{terminating_decimal(abs(coeff))}*sqrt({roots[0].base})"):
        return None             # 1.962*sqrt(3), a product of decimals: not sqrt(11.548332)
    return "-" if coeff < 0 else "", decimal, rest / roots[0]


class JoinedRoot(sp.Function):
    """The square root of a product, printed as one root: sympy splits ``sqrt(g/(l x))``
    into ``sqrt(g) sqrt(1/x)/sqrt(l)`` for positive ``g`` and ``l``; the printers join the
    roots again (:func:`joined_roots`). Never evaluated: it exists only to be printed."""


def joined_roots(product: sp.Mul) -> sp.Expr | None:
    """``product`` with its square roots (and their reciprocals) of expressions joined
    into one :class:`JoinedRoot` (its reciprocal where all are reciprocals), where there
    are two or more and all but one of their bases are positive (then ``sqrt(p) sqrt(x) =
    sqrt(p x)`` for any ``x``) and the product has no other denominator than numbers (a
    root is not set inside a fraction: ``sqrt(a + b)/(l sqrt(m))`` stays); ``None``
    otherwise. The root of a positive rational joins them too (``sqrt(2*g*y)``;
    ``sqrt(2 - sqrt(2))*sqrt(k/m)`` stays), unless the product's number is a decimal's
    (``0.3*sqrt(109)`` prints as ``sqrt(9.81)``).

    Examples
    --------
    >>> g, l = sp.symbols("g l", positive=True)
    >>> x = sp.Symbol("x")
    >>> joined_roots(-2*sp.sqrt(g)*sp.sqrt(1/sp.cos(x))/sp.sqrt(l))
    -2*JoinedRoot(g/(l*cos(x)))
    >>> joined_roots(sp.sqrt(2)*sp.sqrt(g)*sp.sqrt(x)), joined_roots(1/(sp.sqrt(g)*sp.sqrt(l)))
    (JoinedRoot(2*g*x), 1/JoinedRoot(g*l))
    >>> joined_roots(sp.sqrt(x)*sp.sqrt(x + 1)), joined_roots(sp.sqrt(x + 1)/(l*sp.sqrt(g)))
    (None, None)
    >>> joined_roots(sp.sqrt(sp.pi)*sp.sqrt(g + l**2)*sp.sqrt(1/(x + 1))/l**sp.Rational(3, 2))
    JoinedRoot(pi*(g + l**2)/(l**3*(x + 1)))
    """
    coeff = product.as_coeff_Mul()[0]
    numbers = coeff.is_Integer or coeff.is_Rational and terminating_decimal(coeff) is None
    roots = [f for f in product.args if _root(f, numbers)]
    if all(r.base.is_positive for r in roots):       # sqrt(m)/k^(3/2) stays
        roots = [r for r in roots if abs(r.exp) == sp.S.Half]
    rest = [f for f in product.args if f not in roots]
    if len(roots) < 2 or all(r.base.is_number for r in roots) \
            or sum(1 for r in roots if not r.base.is_positive) > 1 \
            or any(f.is_Pow and f.exp.is_negative and not f.is_number for f in rest):
        return None
    if all(r.exp < 0 for r in roots):
        return sp.Mul(*rest, 1 / JoinedRoot(sp.Mul(*(r.base ** (-2 * r.exp) for r in roots))))
    return sp.Mul(*rest, JoinedRoot(sp.Mul(*(r.base ** (2 * r.exp) for r in roots))))


def _root(factor, numbers: bool) -> bool:
    """Whether ``factor`` of a product is a root :func:`joined_roots` may join: a square
    root or its reciprocal; an odd power of one of a positive base (``l^(3/2)``, the root of
    ``l^3``: joined only with the root of a base not known positive, such as
    ``sqrt(1/(2*pi*b^2 + 8*b + pi))``, which has no other form); of a number only where the
    product's number is not a decimal's (``numbers``) and the number is a rational or a
    constant such as pi (``sqrt(2 - sqrt(2))`` stays)."""
    if not (factor.is_Pow and factor.exp.is_Rational and factor.exp.q == 2):
        return False
    if abs(factor.exp) != sp.S.Half and not factor.base.is_positive:
        return False
    return not factor.base.is_number or numbers and (
        factor.base.is_Rational or isinstance(factor.base, sp.NumberSymbol))


class Products:
    """A printer mixin: a product with its square roots joined (:func:`joined_roots`:
    ``sqrt(g/(l*cos(th0)))``, not three roots), printed by the printer's ``_print_product``, which
    leaves what it does not write itself to :meth:`_plain_Mul` (the printers' own
    ``_print_Mul`` after this mixin's: a ``super()._print_Mul`` in the printer would come
    back here)."""

    def _print_Mul(self, expr):
        joined = joined_roots(expr)
        if joined is not None:
            return self._print(joined)
        return self._print_product(expr)

    def _plain_Mul(self, expr):
        return super()._print_Mul(expr)

    def _print_JoinedRoot(self, expr):
        return self._print(sp.Pow(expr.args[0], sp.S.Half, evaluate=False))


class TextPrinter(Floats, Products, DecimalConvention, ImaginaryJ, Remembered, TermOrder,
                  StrPrinter):
    """``str`` with coordinates as names, rates with primes, ``^`` for powers, the
    imaginary unit ``1j`` (:class:`ImaginaryJ`) and each sum's first positive term first
    (``u*(m1 - e*m2)``, ``sqrt(k - m*Omega^2)``: sympy's order of the names would lead
    with a minus)."""

    positive_first = natural = True

    def _print_Rational(self, expr):
        return self._decimal(expr) or super()._print_Rational(expr)

    def _print_product(self, expr):
        coeff, rest = expr.as_coeff_Mul()
        decimal = self._decimal(coeff) if coeff.is_Rational else None
        root = _decimal_root(coeff, rest)
        if root is not None:                 # sqrt(9.81)/sqrt(l), not 0.3*sqrt(109)/sqrt(l)
            sign, number, rest = root
            decimal = f"{sign}sqrt({number})"
            if rest == 1:
                return decimal
        if decimal is not None and rest is sp.I:            # 0.3j, not 0.3*1j
            return decimal + "j"
        if decimal is None or rest == 1:
            return self._plain_Mul(expr)
        below = _reciprocal(rest)
        if below is not None:            # 9.81/l, not 9.81*1/l
            return f"{decimal}/{self.parenthesize(below, PRECEDENCE['Mul'])}"
        return f"{decimal}*{self.parenthesize(rest, precedence(expr), strict=True)}"

    def _print_Function(self, expr):
        if is_time_function(expr):
            return str(expr.func)
        return super()._print_Function(expr)

    def _print_Derivative(self, expr):
        if is_time_function(expr.expr):
            return str(expr.expr.func) + "'" * order_of(expr)
        return super()._print_Derivative(expr)

    def _print_MatrixBase(self, expr):
        return "[" + ", ".join("[" + ", ".join(self._print(e) for e in row) + "]"
                               for row in expr.tolist()) + "]"

    _print_ImmutableDenseMatrix = _print_MutableDenseMatrix = _print_MatrixBase

    def _print_Abs(self, expr):
        return f"abs({self._print(expr.args[0])})"          # the DSL's name reads back

    def _print_Heaviside(self, expr):
        return f"unit_step({self._print(expr.args[0])})"      # the DSL's names read back

    def _print_DiracDelta(self, expr):
        return f"unit_impulse({self._print(expr.args[0])})"

    def _print_Pow(self, expr, rational=False):
        return super()._print_Pow(expr, rational).replace("**", "^")

    def _print_Piecewise(self, expr):
        branches = [f"{self._print(value)} otherwise" if condition == sp.true
                    else f"{self._print(value)} if {self._print(condition)}"
                    for value, condition in expr.args]
        return f"cases({', '.join(branches)})"      # the DSL's piecewise syntax

    def _print_Relational(self, expr):
        return f"{self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)}"

    def _print_And(self, expr):
        return " and ".join(f"({self._print(a)})" if isinstance(a, sp.Or) else self._print(a)
                            for a in expr.args)

    def _print_Or(self, expr):
        return " or ".join(self._print(a) for a in expr.args)

    def _print_Not(self, expr):
        negated = sp.to_nnf(expr)
        return self._print(negated) if not isinstance(negated, sp.Not) else \
            super()._print_Not(expr)


def latex_word(word: str) -> str:
    """One part of a name in LaTeX: a Greek letter (or ``hbar``, ``ell``, ...) as its macro,
    a letter or a number as itself, a longer word upright, so that it reads as one name.

    Examples
    --------
    >>> [latex_word(w) for w in ("m", "12", "omega", "Omega", "mp", "max", "Nu")]
    ['m', '12', '\\\\omega', '\\\\Omega', '\\\\mathrm{mp}', '\\\\mathrm{max}', '\\\\mathrm{Nu}']
    """
    if len(word) <= 1 or word.isdigit():
        return word
    if word in tex_greek_dictionary:        # Nu, Beta (sympy's N, B: other names) upright
        macro = tex_greek_dictionary[word]
        return rf"\mathrm{{{word}}}" if macro.startswith(r"\mathrm") else macro
    if word.lower() in greek_letters_set:
        return "\\" + word.lower()
    if word in other_symbols:
        return "\\" + word
    return rf"\mathrm{{{word}}}"


_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot", 4: r"\ddddot"}


class DotLatexPrinter(Floats, Products, DecimalConvention, Remembered, TermOrder,
                      LatexPrinter):
    """LaTeX with dot notation for time derivatives of coordinates; the imaginary unit
    upright, ``\\mathrm{i}`` (an italic ``i`` is a name), which reads back as ``I``; each
    sum's first positive term first, as in the text."""

    positive_first = natural = True

    _default_settings = {**LatexPrinter._default_settings, "imaginary_unit": "ri"}

    def _print_Rational(self, expr):
        decimal = self._decimal(expr)
        if decimal is None:
            return super()._print_Rational(expr)
        return decimal if not decimal.startswith("-") else "- " + decimal[1:]

    def _print_Heaviside(self, expr, exp=None):
        """The unit step upright, ``\\operatorname{H}(t - T)``: sympy's ``\\theta(t - T)``
        reads as the angle theta times ``(t - T)`` (and an answer written so was)."""
        step = rf"\operatorname{{H}}\left({self._print(expr.args[0])}\right)"
        return step if exp is None else rf"{step}^{{{exp}}}"

    def _print_product(self, expr):
        coeff, rest = expr.as_coeff_Mul()
        decimal = self._decimal(coeff) if coeff.is_Rational else None
        root = _decimal_root(coeff, rest)
        if root is not None:       # \sqrt{9.81} \sqrt{l}, not 0.3 \sqrt{109} \sqrt{l}, as the text
            sign, number, rest = root
            decimal = rf"{sign}\sqrt{{{number}}}"
            if rest == 1:
                return decimal.replace("-", "- ", 1)
        if decimal is None or rest == 1:
            return self._plain_Mul(expr)
        sign = "- " if decimal.startswith("-") else ""
        below = _reciprocal(rest)
        if below is not None:            # \frac{9.81}{l}, not 9.81 \frac{1}{l}
            return rf"{sign}\frac{{{decimal.lstrip('-')}}}{{{self._print(below)}}}"
        return f"{sign}{decimal.lstrip('-')} {self.parenthesize(rest, precedence(expr), strict=True)}"

    def _print_Symbol(self, expr, style: str = "plain") -> str:
        """A name as ``base_{sub}^{sup}``, each part by :func:`latex_word` (sympy's own
        would set ``mp`` as the product ``m p`` and ``vdot`` as a rate); a name that is
        LaTeX already (a unit vector's) as it is."""
        if "{" in expr.name or "\\" in expr.name:
            return expr.name
        name, supers, subs = split_super_sub(expr.name)
        name = latex_word(name)
        if style == "bold":
            name = rf"\mathbf{{{name}}}"
        if supers:
            name += "^{%s}" % " ".join(map(latex_word, supers))
        if subs:
            name += "_{%s}" % " ".join(map(latex_word, subs))
        return name

    def _print_Function(self, expr, exp=None):
        if is_time_function(expr):
            name = self._print(sp.Symbol(str(expr.func)))
            return f"{name}^{{{exp}}}" if exp else name
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        """A coordinate's rates with dots, ``\\dot{\\theta}``; a coordinate named by a
        word (a robot's ``shoulder``) with primes, ``\\mathrm{shoulder}'``, since a dot
        over the middle of a word reads as an accent on one of its letters."""
        if is_time_function(expr.expr):
            name = self._print(sp.Symbol(str(expr.expr.func)))
            order = order_of(expr)
            if name.startswith(r"\mathrm{") and order <= 3:
                return name + "'" * order
            if order in _DOTS:
                return f"{_DOTS[order]}{{{name}}}"
            return f"{name}^{{({order})}}"
        return super()._print_Derivative(expr)

    def _print_elliptic_k(self, expr, exp=None):
        """The complete elliptic integral upright, ``\\operatorname{K}(m)``: sympy's italic
        ``K(m)`` reads as a constant named ``K`` times ``m`` (a name of one letter is
        always italic here, :func:`latex_word`, so the upright one is never a name)."""
        power = f"^{{{exp}}}" if exp is not None else ""
        return rf"\operatorname{{K}}{power}\left({self._print(expr.args[0])}\right)"

    def _print_Pow(self, expr):
        if isinstance(expr.base, sp.Derivative) and is_time_function(expr.base.expr) \
                and expr.exp.is_Integer and expr.exp > 0:
            return f"{self._print(expr.base)}^{{{self._print(expr.exp)}}}"
        return super()._print_Pow(expr)


def text(expr) -> str:
    """Plain-text form with primes."""
    return TextPrinter().doprint(sp.sympify(expr))


def texts(exprs) -> list[str]:
    """Plain-text forms of several values under one convention (decimals where any of
    them holds one: a list of given values, ``0.6`` next to ``9.81``).

    Examples
    --------
    >>> texts([sp.Rational(3, 5), sp.Rational(981, 100)]), texts([sp.Rational(3, 5), 2])
    (['0.6', '9.81'], ['3/5', '2'])
    """
    exprs = [sp.sympify(e) for e in exprs]
    ties, printer = holds_decimal(sp.Tuple(*exprs)), TextPrinter()
    return [printer.doprint(e, ties) for e in exprs]


def latex(expr) -> str:
    """LaTeX with dot notation."""
    return DotLatexPrinter().doprint(sp.sympify(expr))


def polynomial_text(polynomial, variable, printer=None, times: str = "*") -> str:
    """``polynomial`` in ``variable`` highest power first, each coefficient before its
    power (bracketed where it is a sum), as a textbook writes a characteristic
    polynomial; ``printer`` prints each part (:func:`text` by default) and ``times`` joins
    them (``" "`` in LaTeX).

    Examples
    --------
    >>> s, c, k, m = sp.symbols("s c k m")
    >>> polynomial_text((c + m)*s**3 - c*s + k, s)
    '(c + m)*s^3 - c*s + k'
    """
    printer = printer or text
    coefficients = sp.Poly(polynomial, variable).all_coeffs()
    degree, terms = len(coefficients) - 1, []
    for i, c in enumerate(coefficients):
        if c == 0:
            continue
        negative = c.could_extract_minus_sign()
        c, power = (-c if negative else c), variable ** (degree - i)
        shown = printer(c) if not isinstance(c, sp.Add) else f"({printer(c)})"
        if power != 1:
            shown = printer(power) if c == 1 else f"{shown}{times}{printer(power)}"
        terms.append(("-" if negative else "+", shown))
    return signed_sum(terms)

def signed_sum(terms) -> str:
    """``a - b + c`` from signed terms ``(sign, text)``; ``0`` for none.

    Examples
    --------
    >>> signed_sum([("-", "a"), ("+", "b")]), signed_sum([])
    ('-a + b', '0')
    """
    if not terms:
        return "0"
    (sign, first), *rest = terms
    return ("-" if sign == "-" else "") + first + "".join(f" {s} {t}" for s, t in rest)
