"""LaTeX of query results: each find as ``label = value`` (its query shown as written),
each solve's values, the equations of motion, and every result in one ``align*``.
"""

from __future__ import annotations

import re

import sympy as sp

from ..dsl.parser import parse_expression
from ..errors import DynsymError
from ..expr.roots import shared_polynomial
from .derivation import steps_rows
from .latex import (BESIDE, TEXT_WIDTH, equation_rows, escape_text, named_parts, room,
                    sum_lines, vector, vector_lines)
from .texwidth import width as tex_width
from .printing import latex, polynomial_text
from .shown import shown


def query(text: str) -> str:
    """A query such as ``vel(P, N)`` as written, in LaTeX: calls upright and whole, rates
    in dot notation, unit vectors as hats (text that does not parse is set upright).

    Examples
    --------
    >>> print(query("mag(vel(P, N))"), query("theta'"))
    \\operatorname{mag}\\left(\\operatorname{vel}\\left(P, N\\right)\\right) \\dot{\\theta}
    """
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
    roots = shared_polynomial(e for row in result.matrix or () for e in row)
    if roots is not None:
        polynomial, variable = roots
        return (rf"\text{{the roots }} {latex(variable)} \text{{ of }} "
                f"{polynomial_text(polynomial, variable, latex, times=' ')} = 0")
    if result.matrix is not None:
        return latex(sp.Matrix(result.matrix))
    return latex(result.value)


def _at(result) -> str:
    written = ([rf"\text{{{escape_text(result.instant)}}}"] if result.instant else []) + [
        f"{latex(k)} = {latex(v)}" + (r"\," + unit_latex(u) if u else "")
        for k, v, u in result.inline_shown]
    if not written:
        return ""
    return r"\quad\text{at } " + ", ".join(written)


def unit_latex(text: str) -> str:
    r"""A unit's text (``kg*m^2/s``, as :func:`dynsym.units.registry.unit_text` writes it)
    in upright LaTeX.

    Examples
    --------
    >>> print(unit_latex("kg*m^2/s"), unit_latex("kg^(1/2)"))
    \mathrm{kg\,m^{2}/s} \mathrm{kg^{1/2}}
    """
    body = re.sub(r"\^(?:\(([-\d./]+)\)|(-?[\d.]+))", lambda m: f"^{{{m.group(1) or m.group(2)}}}",
                  text).replace("*", r"\,")
    return rf"\mathrm{{{body}}}"


def _unit(result) -> str:
    r"""``\;[\mathrm{m/s}]`` after a result of a model with units."""
    return _unit_text(getattr(result, "unit", None))


def _unit_text(unit: str | None) -> str:
    return "" if unit is None else rf"\;[{unit_latex(unit)}]"


def via_latex(result) -> str:
    r"""``\ \text{via }B\text{ from }Q`` after the query of ``find acc(P, N) via B from
    Q``, as written (``via B`` alone takes B's origin), of a result with ``via`` and
    ``via_origin`` (a find's, a checker's target); nothing for other finds.

    Examples
    --------
    >>> from types import SimpleNamespace as Result
    >>> via_latex(Result(via="B", via_origin="Q")), via_latex(Result(via=None, via_origin=None))
    ('\\ \\text{via }B\\text{ from }Q', '')
    """
    if not result.via:
        return ""
    words = rf"\ \text{{via }}{latex(sp.Symbol(result.via))}"
    if result.via_origin:
        words += rf"\text{{ from }}{latex(sp.Symbol(result.via_origin))}"
    return words


def _label(result) -> str:
    label = query(result.query) + via_latex(result)
    if result.name:
        label = rf"{latex(sp.Symbol(result.name))} = {label}"
    return label


def find_result(result) -> str:
    """``label = value`` for one find."""
    return f"{_label(result)} = {_value(result)}{_unit(result)}{_at(result)}"


#: Queries longer than this many characters are left out of a named find's rows (the
#: document's heading gives them), so that the rows fit the page.
LONG_QUERY = 60


def find_rows(result) -> list[str]:
    """``label &= value`` for one find in aligned rows, a long value broken across them to
    fit the page beside the label (or below a label wider than half the page, or beside
    which a value that cannot be broken, a matrix, does not fit); a named
    find with a long query is labelled by its name alone."""
    label = (latex(sp.Symbol(result.name)) if result.name and len(result.asked) > LONG_QUERY
             else _label(result))
    width = room(tex_width(label))
    parts = []
    if result.is_vector:
        lines = vector_lines(result.components, result.frame, width)
    elif result.matrix is not None:
        lines = [_value(result)]
    else:
        _, lines, parts = named_parts(result.value, width)
    after = _unit(result) + _at(result)
    if tex_width(lines[-1] + after) <= width:
        lines[-1] += after
    elif after:
        lines.append(after)
    fits = tex_width(label) + max(map(tex_width, lines)) <= TEXT_WIDTH - 3.0
    rows = equation_rows([label], lines, label_width=BESIDE if fits else -1.0)
    if parts:                            # what a value too wide for the page names
        rows.append(r"&\text{where}")
    for name, part in parts:
        named = latex(name)
        rows += equation_rows([named], sum_lines(part, room(tex_width(named))))
    return rows


def solve_result(result) -> str:
    """``unknown = value`` pairs of a solve."""
    return r",\quad ".join(f"{latex(k)} = {latex(v)}{_unit_text(u)}"
                            for k, v, u in result.unit_values)


def solve_rows(result) -> list[str]:
    """A solve's values as aligned rows: on one row when they fit the page, else each
    ``unknown &= value`` on rows of its own, a long value broken across them."""
    line = solve_result(result)
    if tex_width(line) <= TEXT_WIDTH - 1.0:
        return [f"&{line}"]
    rows = []
    for k, v, u in result.unit_values:
        lines = sum_lines(v, room(tex_width(latex(k))))
        lines[-1] += _unit_text(u)
        rows += equation_rows([latex(k)], lines)
    return rows


def term_result(term) -> str:
    """One term of a moving-frame decomposition: its name, formula and vector."""
    return rf"\text{{{term.name}}}\; {term.latex} = " + vector(term.components, term.frame)


def results_block(results) -> str:
    """Every result in one ``align*`` environment, terms of decompositions indented, the
    steps of closed-form answers under their result."""
    lines = []
    for item in results.items:
        if hasattr(item, "components"):
            lines.append("&" + find_result(item.shown()))
            lines += [r"&\qquad " + term_result(term) for term in item.terms]
        else:
            what = "just after the impact" if item.kind == "impact" else "solved at"
            lines.append(rf"&\text{{{what} {escape_text(item.instant)}}}: " + solve_result(item))
        lines += steps_rows(item.steps, None)
    if results.eom is not None:
        lines.extend(eom_rows(results.eom))
    return "\\begin{align*}\n" + " \\\\\n".join(lines) + "\n\\end{align*}"


def eom_rows(eom) -> list[str]:
    """Aligned lines of the equations of motion (those of
    :meth:`~dynsym.eom.equations.EquationsOfMotion.equations`, multipliers and constraint
    rows included), ``sum_j M_ij x_j &= f_i``, a constraint's row marked as such, each side
    broken to fit the page: the right sides beside the widest left side when that takes
    at most half the page, else each equation from the alignment point, its left side
    broken too, ``=`` starting the right side's first line."""
    equations = eom.equations()
    widest = max((tex_width(latex(e.left)) for e in equations), default=0.0)
    width = room(widest)
    beside = widest <= BESIDE
    rows = []
    for equation in equations:
        left = [latex(equation.left)] if beside else sum_lines(equation.left, width)
        lines = equation_rows(left, sum_lines(equation.right, width),
                              label_width=BESIDE if beside else -1.0)
        if equation.is_constraint:
            lines[0] += rf" && \text{{({equation.label})}}"
        rows += lines
    return rows
