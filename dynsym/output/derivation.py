"""Derivations laid out like a worked solution: LaTeX (``align*`` rows) and plain text.

Each step prints as the principle and its setting, the quantity as the symbolic sum of its
terms, each term's value labelled by its physical origin, and the result; long vectors are
broken across lines.

Examples
--------
>>> import dynsym
>>> results = dynsym.derive(dynsym.parse('''
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + 2*A.x
... find vel(P, N) in A
... '''), explain=True)
>>> print(derivation_text(results[1].derivation))
vel(P, N) in A
  velocity in a moving frame (1.63): moving frame A with origin O
    motion of the moving origin          [0, 0, 0]
    rotation of the moving frame         [0, 2*theta', 0]
    motion relative to the moving frame  [0, 0, 0]
    = [0, 2*theta', 0]
"""

from __future__ import annotations

from .latex import aligned, sum_lines, vector_lines
from .printing import text


def _value_rows(left: str, components, frame: str | None, note: str = "") -> list[str]:
    """``left &= value`` over as many rows as the value needs, then the note (on a row of
    its own after a long value). A scalar (``frame`` is ``None``) is broken between the
    terms of its sum."""
    lines = (vector_lines(components, frame) if frame is not None
             else sum_lines(components[0]))
    if not note:
        return aligned(left, lines)
    tag = rf"\qquad\text{{({note})}}"
    if len(lines) > 1:                  # a long value: the note on a row of its own
        return aligned(left, lines) + [rf"&{tag}"]
    return aligned(left, [lines[0] + tag])


def heading(step) -> str:
    """The principle of a step and where it is applied, in words."""
    return step.principle + (f": {step.setting}" if step.setting else "")


def step_rows(step, frame: str | None) -> list[str]:
    """The aligned rows of one step: the symbolic sum, each term's value, the result;
    vectors in the step's own basis, else in ``frame`` (scalars where both are ``None``)."""
    frame = step.basis or frame
    rows = []
    if len(step.terms) == 1:            # the quantity is its one term: a single row
        (term,) = step.terms
        return _value_rows(f"{step.quantity} = {term.symbol}", term.value, frame, term.label)
    if step.terms:
        total = " + ".join(term.symbol for term in step.terms).replace("+ -", "- ")
        rows.append(rf"{step.quantity} &= {total}")
        for term in step.terms:
            rows += _value_rows(term.symbol, term.value, frame, term.label)
    return rows + _value_rows(step.quantity, step.result, frame)


def derivation_latex(derivation) -> str:
    """The steps in one ``align*`` environment, each under its heading."""
    rows = []
    for step in derivation.steps:
        rows.append(rf"&\text{{{heading(step)}}}")
        rows += step_rows(step, derivation.frame)
    return "\\begin{align*}\n" + " \\\\\n".join(rows) + "\n\\end{align*}"


def derivation_text(derivation) -> str:
    """The steps as an indented list of labelled components."""
    lines = [derivation.query + (f" in {derivation.frame}" if derivation.frame else "")]
    for step in derivation.steps:
        lines.append(f"  {heading(step)}" + (f" [in {step.basis}]" if step.basis else ""))
        width = max((len(term.label) for term in step.terms), default=0) + 1
        for term in step.terms:
            comps = ", ".join(text(c) for c in term.value)
            lines.append(f"    {term.label:<{width}} [{comps}]")
        lines.append(f"    = [{', '.join(text(c) for c in step.result)}]")
    return "\n".join(lines)
