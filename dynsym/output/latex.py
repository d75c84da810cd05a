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

from .printing import latex


def unit(axis: str, frame: str) -> str:
    """The unit vector ``frame.axis`` as ``\\hat{\\mathbf{x}}_{A}``."""
    return rf"\hat{{\mathbf{{{axis}}}}}_{{{latex(sp.Symbol(frame))}}}"


def _pack(terms, width: int) -> list[str]:
    """Signed terms ``(sign, pieces)`` joined into lines of about ``width`` characters; a
    term already broken into several pieces starts a line of its own."""
    lines: list[str] = []
    for sign, pieces in terms:
        first, *rest = pieces
        if not lines:
            lines.append(("-" if sign == "-" else "") + first)
        elif not rest and len(lines[-1]) + len(first) <= width:
            lines[-1] += f" {sign} {first}"
        else:
            lines.append(f"{sign} {first}")
        lines.extend(rest)
    return lines


def _signed(expr) -> tuple[str, sp.Expr]:
    negative = expr.could_extract_minus_sign()
    return ("-" if negative else "+"), (-expr if negative else expr)


def sum_lines(expr, width: int = 150) -> list[str]:
    """A scalar in LaTeX broken between the terms of its sum into lines of about
    ``width`` characters, each later line starting with its sign; a product of more than
    two lines is expanded into a sum first."""
    expr = sp.sympify(expr)
    if not isinstance(expr, sp.Add):
        expanded = sp.expand(expr) if len(latex(expr)) > 2 * width else expr
        if not isinstance(expanded, sp.Add):       # short, or a product with no sum inside
            return [latex(expr)]
        expr = expanded
    return _pack([(sign, [latex(term)]) for sign, term in map(_signed, expr.as_ordered_terms())],
                 width)


def aligned(left: str, lines: list[str]) -> list[str]:
    """``left &= `` the first line, the later lines aligned under it (``align*`` rows)."""
    return [rf"{left} &= {lines[0]}"] + [rf"&\quad {line}" for line in lines[1:]]


def _component(comp, base: str, width: int) -> tuple[str, list[str]]:
    """A component on its unit vector; a long sum (or a long product, expanded) in
    brackets is broken inside them."""
    if comp in (1, -1):
        return ("+" if comp == 1 else "-"), [base]
    sign, magnitude = _signed(comp)
    inner = sum_lines(magnitude, width)
    if not isinstance(magnitude, sp.Add) and inner == [latex(magnitude)]:
        return sign, [rf"{inner[0]}\,{base}"]
    if len(inner) == 1:
        return sign, [rf"\left({inner[0]}\right)\,{base}"]
    return sign, ([rf"\left({inner[0]}\right."] + [rf"\left.{line}\right." for line in inner[1:-1]]
                  + [rf"\left.{inner[-1]}\right)\,{base}"])


def vector_lines(components, frame: str, width: int = 150) -> list[str]:
    """``c1 x_A + c2 y_A + c3 z_A`` (zero terms omitted) broken into lines of about
    ``width`` characters of LaTeX, each later line starting with its sign."""
    terms = [_component(sp.sympify(c), unit(axis, frame), width)
             for c, axis in zip(components, "xyz") if sp.sympify(c) != 0]
    return _pack(terms, width) if terms else [r"\vec{0}"]


def vector(components, frame: str) -> str:
    """``c1 x_A + c2 y_A + c3 z_A``, zero terms omitted, on one line."""
    return " ".join(vector_lines(components, frame, width=10**9))


_TEXT_SPECIALS = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "_": r"\_",
                  "&": r"\&", "%": r"\%", "#": r"\#", "$": r"\$",
                  "^": r"\textasciicircum{}", "~": r"\textasciitilde{}"}


def latin1(words: str) -> str:
    """Characters pdfLaTeX cannot set (beyond Latin-1, and control characters but the tab)
    spelled by their Unicode name, or code when they have none."""
    return "".join(c if c == "\t" or " " <= c < "\x7f" or "\xa0" <= c < "\u0100"
                   else f"<{unicodedata.name(c, hex(ord(c)))}>" for c in words)


def escape_text(words: str) -> str:
    """Plain words made safe for LaTeX's text mode."""
    return "".join(_TEXT_SPECIALS.get(c, c) for c in latin1(words))
