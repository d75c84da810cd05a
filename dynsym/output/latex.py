"""LaTeX for results: vectors on their frame's unit vectors, dot notation for rates.

Examples
--------
>>> import sympy as sp
>>> vector((sp.Integer(1), sp.Integer(0), -sp.Symbol("a")), "A")
'\\\\hat{\\\\mathbf{x}}_{A} - a\\\\,\\\\hat{\\\\mathbf{z}}_{A}'
"""

from __future__ import annotations

import unicodedata

import sympy as sp

from ..errors import DynsymError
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


def query(text: str) -> str:
    """A query such as ``vel(P, N)`` as written, in LaTeX: calls upright and whole, rates
    in dot notation, unit vectors as hats (text that does not parse is set upright).

    Examples
    --------
    >>> print(query("mag(vel(P, N))"), query("theta'"))
    \\operatorname{mag}\\left(\\operatorname{vel}\\left(P, N\\right)\\right) \\dot{\\theta}
    """
    from ..dsl.parser import parse_expression      # both build on this module
    from .shown import shown
    try:
        return latex(shown(None, parse_expression(text)))
    except (DynsymError, TypeError):
        return rf"\mathrm{{{_escape(text)}}}"


def _escape(text: str) -> str:
    """Escape the characters of DSL text that are special in LaTeX."""
    for char in "_&%#$":
        text = text.replace(char, "\\" + char)
    return text.replace("^", r"\hat{\ }")


def _value(result) -> str:
    if result.is_vector:
        return vector(result.components, result.frame)
    if result.matrix is not None:
        return latex(sp.Matrix(result.matrix))
    return latex(result.value)


def _at(result) -> str:
    written = ([rf"\text{{{escape_text(result.instant)}}}"] if result.instant else []) + [
        f"{latex(k)} = {latex(v)}" for k, v in result.inline]
    if not written:
        return ""
    return r"\quad\text{at } " + ", ".join(written)


def _label(result) -> str:
    label = query(result.query)
    if result.name:
        label = rf"{latex(sp.Symbol(result.name))} = {label}"
    return label


def find_result(result) -> str:
    """``label = value`` for one find."""
    return f"{_label(result)} = {_value(result)}{_at(result)}"


#: Queries longer than this many characters are left out of a named find's rows (the
#: document's heading gives them), so that the rows fit the page.
LONG_QUERY = 60


def find_rows(result, width: int = 150) -> list[str]:
    """``label &= value`` for one find in aligned rows, a long value broken across them;
    a named find with a long query is labelled by its name alone."""
    label = (latex(sp.Symbol(result.name)) if result.name and len(result.query) > LONG_QUERY
             else _label(result))
    if result.is_vector:
        lines = vector_lines(result.components, result.frame, width)
    elif result.matrix is not None:
        lines = [_value(result)]
    else:
        lines = sum_lines(result.value, width)
    rows = [rf"{label} &= {lines[0]}"] + [rf"&\quad {line}" for line in lines[1:]]
    rows[-1] += _at(result)
    return rows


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


def solve_result(result) -> str:
    """``unknown = value`` pairs of a solve."""
    return r",\quad ".join(f"{latex(k)} = {latex(v)}" for k, v in result.values)


def results_block(results) -> str:
    """Every result in one ``align*`` environment, terms of decompositions indented, the
    steps of closed-form answers under their result."""
    from .derivation import steps_rows       # which lays its values out with this module
    lines = []
    for item in results.items:
        if hasattr(item, "components"):
            lines.append("&" + find_result(item))
            for term in item.terms:
                lines.append(rf"&\qquad \text{{{term.name}}}\; {term.latex} = "
                             + vector(term.components, item.frame))
        else:
            what = "just after the impact" if item.kind == "impact" else "solved at"
            lines.append(rf"&\text{{{what} {escape_text(item.instant)}}}: " + solve_result(item))
        lines += steps_rows(item.steps, None)
    if results.eom is not None:
        lines.extend(eom_rows(results.eom))
    return "\\begin{align*}\n" + " \\\\\n".join(lines) + "\n\\end{align*}"


def eom_rows(eom) -> list[str]:
    """One aligned line per equation of motion (those of
    :meth:`~dynsym.eom.equations.EquationsOfMotion.equations`, multipliers and constraint
    rows included): ``sum_j M_ij x_j &= f_i``, a constraint's row marked as such."""
    rows = []
    for equation in eom.equations():
        lines = aligned(latex(equation.left), sum_lines(equation.right))
        if equation.is_constraint:
            lines[0] += rf" && \text{{({equation.label})}}"
        rows += lines
    return rows
