"""LaTeX pieces of results: vectors on their frame's unit vectors, dot notation for rates.

Examples
--------
>>> import sympy as sp
>>> vector((sp.Integer(1), sp.Integer(0), -sp.Symbol("a")), "A")
'\\\\hat{\\\\mathbf{x}}_{A} - a\\\\,\\\\hat{\\\\mathbf{z}}_{A}'
"""

from __future__ import annotations

import unicodedata

import sympy as sp

from .printing import latex, positive_first
from .texwidth import width as tex_width

#: The text width of the documents (11 pt ``article``, 2 cm margins on letter paper) in ems.
TEXT_WIDTH = 45.0
#: The widest label an aligned row keeps left of its ``=``; a wider one has a row of its own.
LABEL_WIDTH = 10.0
#: The room for a value right of ``&=`` (and of the ``\quad`` of its continuation lines)
#: when the labels are at most :data:`LABEL_WIDTH` wide.
LINE_WIDTH = TEXT_WIDTH - LABEL_WIDTH - 3.0
#: Characters of LaTeX per em of room a line may take too, so that a full line's source
#: stays within the 150 characters the documents always kept (and short-worded lines
#: break where they always did).
SOURCE_PER_EM = 150 / LINE_WIDTH


def unit(axis: str, frame: str) -> str:
    """The unit vector ``frame.axis`` as ``\\hat{\\mathbf{x}}_{A}``."""
    return rf"\hat{{\mathbf{{{axis}}}}}_{{{latex(sp.Symbol(frame))}}}"


def _pack(terms, width: float) -> list[str]:
    """Signed terms ``(sign, pieces)`` joined into lines of at most ``width`` ems (by
    :func:`.texwidth.width`) and :data:`SOURCE_PER_EM` characters of LaTeX an em; a term
    already broken into several pieces starts a line of its own."""
    lines: list[str] = []
    for sign, pieces in terms:
        first, *rest = pieces
        if not lines:
            lines.append(("-" if sign == "-" else "") + first)
        elif not rest and len(lines[-1]) + len(first) <= SOURCE_PER_EM * width \
                and tex_width(lines[-1]) + tex_width(f" {sign} {first}") <= width:
            lines[-1] += f" {sign} {first}"
        else:
            lines.append(f"{sign} {first}")
        lines.extend(rest)
    return lines


def join_lines(pieces: list[str], width: float = LINE_WIDTH) -> list[str]:
    """LaTeX pieces of a sum (``a``, ``- b``, ...) packed into lines of at most ``width``
    ems, each later line starting with its sign.

    Examples
    --------
    >>> join_lines(["a", "b", "- c"], width=3)
    ['a + b', '- c']
    """
    return _pack([(p[0], [p[1:].lstrip()]) if p[:1] in "+-" else ("+", [p]) for p in pieces],
                 width)


def _signed(expr) -> tuple[str, sp.Expr]:
    negative = expr.could_extract_minus_sign()
    return ("-" if negative else "+"), (-expr if negative else expr)


def _bracketed(outside: str, inner: list[str], after: str = "") -> list[str]:
    """``outside (inner) after`` with the lines of ``inner`` in brackets that open on the
    first line and close on the last (``\\right.`` and ``\\left.`` between)."""
    if len(inner) == 1:
        return [rf"{outside}\left({inner[0]}\right){after}"]
    return ([rf"{outside}\left({inner[0]}\right."] + [rf"\left.{line}\right." for line in inner[1:-1]]
            + [rf"\left.{inner[-1]}\right){after}"])


def _sum_and_power(factor: sp.Expr) -> tuple[sp.Expr, sp.Rational] | None:
    """``(sum, exponent)`` of a factor a line may break inside: a sum (exponent 1) or a
    sum to a rational power (a root or a denominator too wide for a line is set as the
    power of its bracketed sum, ``\\left(...\\right)^{-1/2}``); else ``None``."""
    if isinstance(factor, sp.Add):
        return factor, sp.Integer(1)
    if isinstance(factor, sp.Pow) and isinstance(factor.base, sp.Add) and factor.exp.is_Rational:
        return factor.base, factor.exp
    return None


def _term(term: sp.Expr, width: float) -> list[str]:
    """One term of a sum on as many lines as it needs: a product too wide for a line set
    factor by factor, a sum among them (or a power of a sum) broken inside its brackets,
    a factor that does not fit on the line starting the next with ``\\times``."""
    tex = latex(term)
    factors = term.args if isinstance(term, sp.Mul) else (term,)
    if tex_width(tex) <= width or not any(map(_sum_and_power, factors)):
        return [tex]
    coeff, factors = term.as_coeff_mul()
    lines = [{1: "", -1: "- "}.get(coeff, latex(coeff) + " ")]
    for factor in factors:
        breakable = _sum_and_power(factor)
        power = "" if not breakable or breakable[1] == 1 else f"^{{{breakable[1]}}}"
        tex = latex(factor)
        if breakable and breakable[1].is_Integer and breakable[1] > 0:    # (a + b)^2 as is
            tex = rf"\left({latex(breakable[0])}\right){power}"
        if tex_width(lines[-1] + tex) <= width:
            lines[-1] += tex + " "
            continue
        if tex_width(lines[-1]) > width / 2:
            lines.append(r"\times ")
        if breakable:
            inner = sum_lines(breakable[0], width - tex_width(lines[-1]) - 0.8 - tex_width(power))
            lines[-1:] = _bracketed(lines[-1], inner, power + " ")
        else:
            lines[-1] += tex + " "
    return [line.strip() for line in lines if line.strip()]


def sum_lines(expr, width: float = LINE_WIDTH) -> list[str]:
    """A scalar in LaTeX broken between the terms of its sum into lines of at most
    ``width`` ems, each later line starting with its sign; a term too wide for a line
    broken inside its brackets, a product too wide expanded into a sum first."""
    expr = sp.sympify(expr)
    if not isinstance(expr, sp.Add):
        if tex_width(latex(expr)) <= width:
            return [latex(expr)]
        broken = _term(expr, width)
        if len(broken) > 1:
            return broken
        expanded = sp.expand(expr)
        if not isinstance(expanded, sp.Add):       # a product with no sum inside
            return broken
        expr = expanded
    terms = positive_first(expr.as_ordered_terms())       # the printers' order
    return _pack([(sign, _term(term, width)) for sign, term in map(_signed, terms)], width)


#: At most this many sums of a scalar that does not fit the page are named apart.
NAMED_PARTS = 4


def named_parts(expr, width: float = LINE_WIDTH) -> tuple:
    """``(expr, lines, parts)``: a scalar, with, where no break makes its lines
    (:func:`sum_lines`) fit ``width`` ems (a root of a long fraction), its widest sums
    named ``X_{1}``, ... until they do (at most :data:`NAMED_PARTS`); its lines; ``parts``
    the pairs (name, sum) to set beneath it, each sum broken between its terms, none when
    the lines fit as they are.

    Examples
    --------
    >>> a, b, c = sp.symbols("a b c")
    >>> named_parts(sp.sqrt(a / (b + c)), 40.0)
    (sqrt(a/(b + c)), ['\\\\sqrt{\\\\frac{a}{b + c}}'], [])
    >>> value, lines, parts = named_parts(sp.sqrt(sum(sp.symbols("a1:40")) / b), 40.0)
    >>> value, lines, [name for name, _ in parts]
    (sqrt(X_1/b), ['\\\\sqrt{\\\\frac{X_{1}}{b}}'], [X_1])
    """
    expr, parts = sp.sympify(expr), []
    taken = {str(s) for s in expr.free_symbols}
    lines = sum_lines(expr, width)
    while len(parts) < NAMED_PARTS and max(map(tex_width, lines)) > width:
        sums = [e for e in sp.preorder_traversal(expr) if isinstance(e, sp.Add) and e != expr]
        if not sums:
            break
        widest = max(sums, key=lambda e: tex_width(latex(e)))
        k = len(parts) + 1
        while f"X_{k}" in taken:
            k += 1
        name = sp.Symbol(f"X_{k}")
        taken.add(name.name)
        expr = expr.xreplace({widest: name})
        parts.append((name, widest))
        lines = sum_lines(expr, width)
    return expr, lines, parts


def aligned(left: str, lines: list[str]) -> list[str]:
    """``left &= `` the first line, the later lines aligned under it (``align*`` rows); a
    label wider than :data:`LABEL_WIDTH` on a row of its own, ``=`` starting the next."""
    return equation_rows([left], lines)


#: Labels at most this wide (ems) stay beside their values when each row's own is known.
BESIDE = TEXT_WIDTH / 2


def room(widest_label: float) -> float:
    """The room in ems for values beside labels at most ``widest_label`` wide (at least
    :data:`LABEL_WIDTH` assumed), or below them when that is wider than :data:`BESIDE`.

    Examples
    --------
    >>> room(4.0) == LINE_WIDTH, room(30.0) == TEXT_WIDTH - 3.0
    (True, True)
    """
    return TEXT_WIDTH - (max(widest_label, LABEL_WIDTH) if widest_label <= BESIDE else 0.0) - 3.0


def equation_rows(left: list[str], right: list[str], label_width: float = LABEL_WIDTH
                  ) -> list[str]:
    """``left = right`` as ``align*`` rows, each side given as its lines: ``left &= right``
    with the right side's later lines under its first when the left side is one line at
    most ``label_width`` ems wide, else every line from the alignment point, the left
    side's first, ``= right`` on the line after its last.

    Examples
    --------
    >>> equation_rows(["x"], ["a", "+ b"])
    ['x &= a', '&\\\\quad + b']
    >>> equation_rows(["x", "+ y"], ["a"], label_width=0)
    ['&x', '&\\\\quad + y', '&\\\\quad = a']
    """
    if len(left) == 1 and tex_width(left[0]) <= label_width:
        return [rf"{left[0]} &= {right[0]}"] + [rf"&\quad {line}" for line in right[1:]]
    return ([f"&{left[0]}"] + [rf"&\quad {line}" for line in left[1:]]
            + [rf"&\quad = {right[0]}"] + [rf"&\quad {line}" for line in right[1:]])


def _component(comp, base: str, width: float) -> tuple[str, list[str]]:
    """A component on its unit vector; a sum in brackets as the text prints it (its
    first term's minus inside them: ``(-b + r)``, not ``-(b - r)``), broken inside them
    where long (a long product too, expanded)."""
    if comp in (1, -1):
        return ("+" if comp == 1 else "-"), [base]
    sign, magnitude = _signed(comp) if not isinstance(comp, sp.Add) else ("+", comp)
    inner = sum_lines(magnitude, width)
    if not isinstance(magnitude, sp.Add) and inner == [latex(magnitude)]:
        return sign, [rf"{inner[0]}\,{base}"]
    return sign, _bracketed("", inner, rf"\,{base}")


def vector_lines(components, frame: str, width: float = LINE_WIDTH) -> list[str]:
    """``c1 x_A + c2 y_A + c3 z_A`` (zero terms omitted) broken into lines of at most
    ``width`` ems, each later line starting with its sign."""
    terms = [_component(sp.sympify(c), unit(axis, frame), width)
             for c, axis in zip(components, "xyz") if sp.sympify(c) != 0]
    return _pack(terms, width) if terms else [r"\vec{0}"]


def vector(components, frame: str) -> str:
    """``c1 x_A + c2 y_A + c3 z_A``, zero terms omitted, on one line."""
    return " ".join(vector_lines(components, frame, width=float("inf")))


_TEXT_SPECIALS = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "_": r"\_",
                  "&": r"\&", "%": r"\%", "#": r"\#", "$": r"\$",
                  "^": r"\textasciicircum{}", "~": r"\textasciitilde{}",
                  "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}"}


def latin1(words: str) -> str:
    """Characters pdfLaTeX cannot set (beyond Latin-1, and control characters but the tab)
    spelled by their Unicode name, or code when they have none."""
    return "".join(c if c == "\t" or " " <= c < "\x7f" or "\xa0" <= c < "\u0100"
                   else f"<{unicodedata.name(c, hex(ord(c)))}>" for c in words)


def escape_text(words: str) -> str:
    """Plain words made safe for LaTeX's text mode."""
    return "".join(_TEXT_SPECIALS.get(c, c) for c in latin1(words))
