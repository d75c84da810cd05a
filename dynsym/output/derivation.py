"""Derivations laid out like a worked solution: LaTeX (``align*`` rows), plain text and
JSON, for the steps of kinematic results, of the equations of motion and of closed-form
answers alike.

Each step prints as the principle and its setting, the quantity as the symbolic sum of its
terms (or their relation), each term's value labelled by its physical origin, and the
result; long vectors are broken across lines. A scalar step (``frame`` is ``None``) has its
values alone in 1-tuples.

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
    motion of the moving origin (R')              [0, 0, 0]
    rotation of the moving frame (w x rho)        [0, 2*theta', 0]
    motion relative to the moving frame (rho'_r)  [0, 0, 0]
    = [0, 2*theta', 0]
"""

from __future__ import annotations

import re

import sympy as sp

from ..model.symbols import base_of, derivative, time_functions
from .latex import LINE_WIDTH, aligned, escape_text, join_lines, sum_lines, vector_lines
from .printing import latex, natural_key, text
from .texwidth import width as tex_width

#: One-letter names that are words too: never set as math in prose.
_WORDS = frozenset("aAI")


def math_names(functions) -> dict[str, str]:
    """``{plain name: LaTeX}`` of the functions of time ``functions`` (coordinates,
    speeds) and their first and second rates, as prose names them (``theta'``:
    ``\\dot{\\theta}``); a one-letter name that is also a word (``a``) left out.

    Examples
    --------
    >>> from dynsym.model.symbols import coordinate
    >>> names = math_names([coordinate("theta"), coordinate("a")])
    >>> sorted(names), print(names["theta'"])
    \\dot{\\theta}
    (['theta', "theta'", "theta''"], None)
    """
    names = {}
    for function in functions:
        if str(function.func) in _WORDS:
            continue
        for order in range(3):
            value = derivative(function, order) if order else function
            names[text(value)] = latex(value)
    return names


def named(words: str, names: dict[str, str]) -> list[tuple[str, bool]]:
    """``words`` as pieces ``(piece, True)`` for each whole word among ``names`` (a rate
    with its primes) and ``(piece, False)`` for the words between.

    Examples
    --------
    >>> named("Kane's equation for x' (= 0)", {"x": "x", "x'": r"\\dot{x}"})
    [("Kane's equation for ", False), ("x'", True), (' (= 0)', False)]
    """
    if not names:
        return [(words, False)]
    pattern = "|".join(map(re.escape, sorted(names, key=len, reverse=True)))
    pieces = re.split(rf"(?<![\w'])({pattern})(?![\w'])", words)
    return [(piece, i % 2 == 1) for i, piece in enumerate(pieces) if piece]


def _is_scalar(components, frame: str | None) -> bool:
    return frame is None and len(components) == 1


def _lines(components, frame: str | None) -> list[str]:
    """A value in LaTeX over as many lines as it needs: a vector on its unit vectors, a
    scalar broken between the terms of its sum, other values (a list) on one line."""
    if frame is not None:
        return vector_lines(components, frame)
    if len(components) == 1:
        return sum_lines(components[0])
    return [latex(sp.Tuple(*components))]


def _value_rows(left: str, components, frame: str | None, note: str = "") -> list[str]:
    """``left &= value`` over as many rows as the value needs, then the note (on a row of
    its own after a long value)."""
    lines = _lines(components, frame)
    if not note:
        return aligned(left, lines)
    tag = rf"\qquad\text{{({escape_text(note)})}}"
    if len(lines) > 1 or tex_width(lines[0] + tag) > LINE_WIDTH:   # the note on its own row
        return aligned(left, lines) + [rf"&{tag}"]
    return aligned(left, [lines[0] + tag])


def heading(step) -> str:
    """The principle of a step and where it is applied, in words."""
    return step.principle + (f": {step.setting}" if step.setting else "")


def step_rows(step, frame: str | None) -> list[str]:
    """The aligned rows of one step: the symbolic sum (or relation) of its terms, each
    term's value, the result; vectors in the step's own basis, else in ``frame`` (scalars
    where both are ``None``)."""
    frame = step.basis or frame
    rows = []
    if step.relation:
        if step.relation != step.quantity:
            rows.append(rf"{step.quantity} &= {step.relation}")
    elif len(step.terms) == 1:          # the quantity is its one term: a single row
        (term,) = step.terms
        return _value_rows(f"{step.quantity} = {term.symbol}", term.value, frame, term.label)
    elif step.terms:
        rows += aligned(step.quantity, join_lines([term.symbol for term in step.terms]))
    for term in step.terms:
        if not _itself(term):
            rows += _value_rows(term.symbol, term.value, frame, term.label)
    return rows + _value_rows(step.quantity, step.result, frame)


def _itself(term) -> bool:
    """The term's value is its own symbol (a coefficient of restitution ``e``): a row
    ``e = e`` says nothing."""
    return len(term.value) == 1 and isinstance(term.value[0], sp.Basic) \
        and latex(term.value[0]) == term.symbol


def _named_in(steps) -> dict[str, str]:
    """:func:`math_names` of the coordinates and speeds the values of ``steps`` hold."""
    found = set()
    for step in steps:
        for value in (*(v for term in step.terms for v in term.value), *step.result):
            if isinstance(value, sp.Basic):
                found |= {base_of(f) for f in time_functions(value)}
    return math_names(sorted(found, key=natural_key))


def steps_rows(steps, frame: str | None) -> list[str]:
    """The rows of several steps, each under its heading (the coordinates and speeds
    named there as math, ``\\text{Lagrange's equation for }\\theta``)."""
    rows, names = [], _named_in(steps)
    for step in steps:
        rows.append("&" + "".join(names[piece] if is_name else rf"\text{{{escape_text(piece)}}}"
                                  for piece, is_name in named(heading(step), names)))
        rows += step_rows(step, frame)
    return rows


def derivation_latex(derivation) -> str:
    """The steps in one ``align*`` environment, each under its heading."""
    rows = steps_rows(derivation.steps, derivation.frame)
    return "\\begin{align*}\n" + " \\\\\n".join(rows) + "\n\\end{align*}"


def _text(components, frame: str | None) -> str:
    """A value in plain text: a scalar alone, components in brackets."""
    if _is_scalar(components, frame):
        return text(components[0])
    return f"[{', '.join(text(c) for c in components)}]"


def _term_name(term) -> str:
    """A term's label, with its plain form when that says more."""
    return f"{term.label} ({term.formula})" if term.formula not in ("", term.label) \
        else term.label


def step_lines(step, frame: str | None, indent: str = "  ") -> list[str]:
    """One step as text: its heading, then each term's value labelled, then the result.

    Examples
    --------
    >>> from dynsym.trace import Step, Term
    >>> step = Step("work of the loads", "W", (Term("potential energy", "V_1", (3,), "V1"),
    ...                                        Term("friction", "W_f", (-1,))), (2,))
    >>> print("\\n".join(step_lines(step, None)))
      work of the loads
        potential energy (V1)  3
        friction               -1
        = 2
    >>> steps_dict([step])[0]["terms"][1]
    {'label': 'friction', 'kind': 'friction', 'symbol': 'W_f', 'formula': '', 'value': '-1'}
    """
    frame = step.basis or frame
    width = max((len(_term_name(term)) for term in step.terms), default=0) + 1
    lines = [indent + heading(step) + (f" [in {step.basis}]" if step.basis else "")]
    lines += [f"{indent}  {_term_name(term):<{width}} {_text(term.value, frame)}"
              for term in step.terms]
    return lines + [f"{indent}  = {_text(step.result, frame)}"]


def derivation_text(derivation) -> str:
    """The steps as an indented list of labelled components."""
    lines = [derivation.query + (f" in {derivation.frame}" if derivation.frame else "")]
    for step in derivation.steps:
        lines += step_lines(step, derivation.frame)
    return "\n".join(lines)


def _json(components, frame: str | None):
    """A value for JSON: a scalar as a string (sympy's ``str``), components as a list."""
    if _is_scalar(components, frame):
        return str(components[0])
    return [str(c) for c in components]


def steps_dict(steps, frame: str | None = None) -> list[dict]:
    """Steps for JSON: each ``principle`` (with its ``setting`` and ``relation`` when it
    has them), the ``quantity`` in LaTeX, the ``terms`` (``label``, ``kind``, LaTeX
    ``symbol``, plain ``formula``, ``value``) and the ``result``."""
    out = []
    for step in steps:
        item = {"principle": step.principle, "quantity": step.quantity}
        item.update({key: getattr(step, key) for key in ("setting", "relation")
                     if getattr(step, key)})
        item["terms"] = [{"label": term.label, "kind": term.kind, "symbol": term.symbol,
                          "formula": term.formula, "value": _json(term.value, frame)}
                         for term in step.terms]
        item["result"] = _json(step.result, frame)
        out.append(item)
    return out


def derivation_dict(derivation) -> dict:
    """A derivation for JSON: its ``query``, ``frame``, ``steps`` and ``result``."""
    return {"query": derivation.query, "frame": derivation.frame,
            "steps": steps_dict(derivation.steps, derivation.frame),
            "result": _json(derivation.result, derivation.frame)}
