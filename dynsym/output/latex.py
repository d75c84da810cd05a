"""LaTeX for results: vectors on their frame's unit vectors, dot notation for rates.

Examples
--------
>>> import sympy as sp
>>> vector((sp.Integer(1), sp.Integer(0), -sp.Symbol("a")), "A")
'\\\\hat{\\\\mathbf{x}}_{A} - a\\\\,\\\\hat{\\\\mathbf{z}}_{A}'
"""

from __future__ import annotations

import sympy as sp

from .printing import latex


def unit(axis: str, frame: str) -> str:
    """The unit vector ``frame.axis`` as ``\\hat{\\mathbf{x}}_{A}``."""
    return rf"\hat{{\mathbf{{{axis}}}}}_{{{latex(sp.Symbol(frame))}}}"


def vector(components, frame: str) -> str:
    """``c1 x_A + c2 y_A + c3 z_A``, zero terms omitted."""
    terms = []
    for comp, axis in zip(components, "xyz"):
        comp = sp.sympify(comp)
        if comp == 0:
            continue
        base = unit(axis, frame)
        if comp == 1:
            body, sign = base, "+"
        elif comp == -1:
            body, sign = base, "-"
        else:
            negative = comp.could_extract_minus_sign()
            magnitude = -comp if negative else comp
            coeff = latex(magnitude)
            if isinstance(magnitude, sp.Add):
                coeff = rf"\left({coeff}\right)"
            body, sign = rf"{coeff}\,{base}", "-" if negative else "+"
        terms.append((sign, body))
    if not terms:
        return r"\vec{0}"
    first_sign, first = terms[0]
    out = ("-" if first_sign == "-" else "") + first
    for sign, body in terms[1:]:
        out += f" {sign} {body}"
    return out


def query(text: str) -> str:
    """A query such as ``vel(P, N)`` set in upright type."""
    name, _, rest = text.partition("(")
    if rest and name.isidentifier():
        return rf"\operatorname{{{_escape(name)}}}({_escape(rest)}"
    return rf"\mathrm{{{_escape(text)}}}"


def _escape(text: str) -> str:
    """Escape the characters of DSL text that are special in LaTeX."""
    for char in "_&%#$":
        text = text.replace(char, "\\" + char)
    return text.replace("^", r"\^{}")


def _value(result) -> str:
    if result.is_vector:
        return vector(result.components, result.frame)
    if result.matrix is not None:
        return latex(sp.Matrix(result.matrix))
    return latex(result.value)


def _at(result) -> str:
    written = ([rf"\text{{{_escape(result.instant)}}}"] if result.instant else []) + [
        f"{latex(k)} = {latex(v)}" for k, v in result.inline]
    if not written:
        return ""
    return r"\quad\text{at } " + ", ".join(written)


def find_result(result) -> str:
    """``label = value`` for one find."""
    label = query(result.query)
    if result.name:
        label = rf"{latex(sp.Symbol(result.name))} = {label}"
    return f"{label} = {_value(result)}{_at(result)}"


def _plain(words: str) -> str:
    """``words`` safe inside ``\\text{}``."""
    return words.replace("_", r"\_").replace("^", r"\^{}")


def solve_result(result) -> str:
    """``unknown = value`` pairs of a solve."""
    return r",\quad ".join(f"{latex(k)} = {latex(v)}" for k, v in result.values)


def results_block(results) -> str:
    """Every result in one ``align*`` environment, terms of decompositions indented."""
    lines = []
    for item in results.items:
        if hasattr(item, "components"):
            lines.append("&" + find_result(item))
            for term in item.terms:
                lines.append(rf"&\qquad \text{{{term.name}}}\; {term.latex} = "
                             + vector(term.components, item.frame))
            for step in item.steps:
                lines.append(r"&\qquad \text{by " + _plain(step.principle) + "}: "
                             + r",\; ".join(r"\text{" + _plain(label) + "} = " + latex(v)
                                            for label, v in step.terms))
        else:
            lines.append(r"&\text{solved at " + item.instant + "}: " + solve_result(item))
    if results.eom is not None:
        lines.extend(eom_rows(results.eom))
    return "\\begin{align*}\n" + " \\\\\n".join(lines) + "\n\\end{align*}"


def eom_rows(eom) -> list[str]:
    """One aligned line per equation of motion: ``sum_j M_ij ddot q_j &= f_i``."""
    rows = []
    for row, f in zip(eom.mass_matrix.tolist(), eom.forcing):
        left = sp.Add(*[m * a for m, a in zip(row, eom.accelerations_symbols)])
        rows.append(f"{latex(left)} &= {latex(f)}")
    return rows
