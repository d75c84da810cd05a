"""Output formats of ``dynsym derive``: a registry of report writers.

Examples
--------
>>> import dynsym
>>> results = dynsym.derive(dynsym.parse("frame N\\nframe A = rotate(N, z, 2*t)\\n"
...                                      "find angvel(A, N) in A"))
>>> print(FORMATS["text"](results))
[1] angvel(A, N) in A
    A.x: 0
    A.y: 0
    A.z: 2
"""

from __future__ import annotations

import json

import sympy as sp
from sympy.core.function import AppliedUndef

from ..expr.decimals import as_given, numeric_value, printed_decimal
from ..expr.roots import shared_polynomial
from .letters import COORDINATE_LETTERS, FORCING_LETTERS, MASS_LETTERS, SPEED_LETTERS, \
    free_letter
from .printing import polynomial_text, signed_sum, text, texts


def _approx(expr) -> str:
    """`` (≈ 6.4545)`` for an exact number that does not print as an integer or decimal."""
    expr = numeric_value(sp.sympify(expr))
    if not (expr.is_number and expr.is_finite and expr.is_real) or expr.is_Integer \
            or expr.is_Float:
        return ""
    if expr.is_Rational and printed_decimal(expr):
        return ""
    return f"   (≈ {float(expr):.6g})"


def text_report(results) -> str:
    """Readable plain text: one block per result, components on their unit vectors."""
    blocks = []
    for item in results.items:
        if hasattr(item, "components"):
            item = item.shown()
            named = f"{item.name} = " if item.name else ""
            title = f"[{item.index}] {named}{item.asked}"
            if item.is_vector:
                title += f" in {item.frame}"
            written = ([item.instant] if item.instant else []) + [
                f"{text(k)} = {text(v)}" + (f" {u}" if u else "")
                for k, v, u in item.inline_shown]
            if written:
                title += " at " + ", ".join(written)
            title += _unit(item.unit)
            lines = [title]
            roots = shared_polynomial(e for row in item.matrix or () for e in row)
            if roots is not None:
                lines += _roots_lines(*roots)
            elif item.matrix is not None:
                lines += ["    [" + ", ".join(text(e) for e in row) + "]" for row in item.matrix]
            elif item.is_vector:
                lines += [f"    {item.frame}.{axis}: {text(c)}{_approx(c)}"
                          for axis, c in zip("xyz", item.components)]
                for term in item.terms:
                    comps = ", ".join(text(c) for c in term.components)
                    lines.append(f"      {term.name:<12} {term.formula:<14} [{comps}]")
            else:
                lines.append(f"    = {text(item.value)}{_approx(item.value)}")
            lines += _step_lines(item.steps)
            if item.derivation is not None:
                lines.append(_indented(_derivation_text(item.derivation)))
        else:
            lines = [f"[{item.kind}] at {item.instant}"]
            lines += [f"    {text(k)} = {text(v)}{_unit(u)}{_approx(v)}"
                      for k, v, u in item.unit_values]
            lines += _step_lines(item.steps)
        blocks.append("\n".join(lines))
    if results.eom_derivation is not None:
        blocks.append(_derivation_text(results.eom_derivation))
    if results.eom is not None:
        blocks.append(_eom_text(results.eom, results.eom_units, results.eom_given))
    return "\n\n".join(blocks)


def _roots_lines(polynomial, variable) -> list[str]:
    """The eigenvalues whose closed form is too large to read, as the roots of the
    characteristic polynomial, said so."""
    degree = sp.Poly(polynomial, variable).degree()
    return [f"    the {degree} roots {variable} of det({variable}*I - A) = 0 (times its "
            "denominator):",
            f"    {polynomial_text(polynomial, variable)} = 0",
            "    (their closed form is too large to print; with values for every constant "
            "the roots are numbers)"]


def _unit(unit: str | None) -> str:
    """`` [m/s]`` after a result of a file with units."""
    return "" if unit is None else f" [{unit}]"


def _indented(block: str) -> str:
    return "\n".join("    " + line for line in block.splitlines())


# The derivation printer (and the LaTeX layout it shares) is imported by the first
# result with steps: a report without them starts without it.
def _step_lines(steps) -> list[str]:
    """The closed-form steps under a result, as the derivation printer lays them out."""
    if not steps:
        return []
    from .derivation import step_lines
    return [line for step in steps for line in step_lines(step, None, indent="    ")]


def _derivation_text(derivation) -> str:
    """A derivation's steps (``--explain``) as text."""
    from .derivation import derivation_text
    return derivation_text(derivation)


def _eom_text(eom, units=(), given=()) -> str:
    """Every equation of :meth:`~dynsym.eom.equations.EquationsOfMotion.equations`,
    ``sum_j M_ij x_j = f_i`` in the DSL's syntax, numbered ``eom_1``, ... (the names to
    answer them by) and labelled by its coordinate or as a constraint; then the given
    values they keep by name (``given``: ``(constant, value)``)."""
    taken = _names_in(eom)
    mass, forcing = free_letter(MASS_LETTERS, taken), free_letter(FORCING_LETTERS, taken)
    if eom.speeds:                  # declared speeds: the unknowns are their rates
        names = ", ".join(text(u) for u in eom.speeds)
        u = free_letter(SPEED_LETTERS, taken)
        header = f"[eom] {eom.method}: {mass} {u}' = {forcing}, {u} = ({names})"
    else:
        names = ", ".join(str(q.func) for q in eom.coordinates)
        q = free_letter(COORDINATE_LETTERS, taken)
        header = f"[eom] {eom.method}: {mass} {q}'' = {forcing}, {q} = ({names})"
    if eom.multipliers:
        header += f", multipliers {', '.join(text(m) for m in eom.multipliers)}"
    if units:
        header += ", in " + ", ".join(unit or "?" for unit in units)
    lines = [header]
    for number, equation in enumerate(eom.equations(), start=1):
        left = signed_sum([_term(m, x) for m, x in equation.terms])
        lines.append(f"    eom_{number} ({equation.label}): {left} = {text(equation.right)}")
    if eom.as_derived:
        lines.append(f"    (not simplified, too large: {', '.join(eom.as_derived)})")
    if given:
        values = ", ".join(f"{c} = {as_given(v) or shown}" for (_, v), c, shown in zip(
            given, texts([c for c, _ in given]), texts([v for _, v in given])))
        lines.append(f"    (given {values}: kept by name; finds and solves put the values in)")
    return "\n".join(lines)


def _names_in(eom) -> set:
    """The names the equations ``eom`` hold: constants, coordinates, speeds, functions
    of time (the letters of the header must be none of them); each shared subtree of
    the entries visited once."""
    names = {str(q.func) for q in eom.coordinates} | {text(u) for u in eom.speeds}
    seen, stack = set(), [*eom.mass_matrix, *eom.forcing]
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if node.is_Symbol or isinstance(node, AppliedUndef):
            names.add(str(node.func if isinstance(node, AppliedUndef) else node))
        stack.extend(node.args)
    return names


def _term(coefficient, unknown) -> tuple[str, str]:
    """``("-", "(a^2*mp/2)*beta''")``: the sign and the magnitude of ``M_ij x_j``, the
    coefficient in brackets unless it is a single name or number (and left out if 1)."""
    negative = coefficient.could_extract_minus_sign()
    magnitude = -coefficient if negative else coefficient
    if magnitude == 1:
        written = text(unknown)
    elif magnitude.is_Atom or isinstance(magnitude, sp.Function):
        written = f"{text(magnitude)}*{text(unknown)}"
    else:
        written = f"({text(magnitude)})*{text(unknown)}"
    return ("-" if negative else "+"), written


def json_report(results) -> str:
    """The JSON contract: ``{"finds": [...]}`` (and ``"solutions"`` when there are any)."""
    return json.dumps(results.to_dict(), indent=2)


def latex_report(results) -> str:
    """The results as LaTeX (:func:`~dynsym.output.result_latex.results_block`)."""
    from .result_latex import results_block     # loaded by this format alone (3 ms)
    return results_block(results)


FORMATS = {"text": text_report, "latex": latex_report, "json": json_report}
