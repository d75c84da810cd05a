"""The equations of motion as every output format prints them, read back.

Text rows (``eom_1 (x): ... = ...``) are read with the answer grammar, LaTeX rows (of
``dynsym derive --format latex`` and of the documents) with the LaTeX answer reader, and each
evaluated by the checker's own path (:func:`dynsym.check.evaluation.given`) to ``left - right``;
the JSON's ``M x - f`` is rebuilt from its strings. All are compared at random signed states.
"""

from __future__ import annotations

import json
import keyword
import random
import re

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.parsing.sympy_parser import parse_expr

from dynsym.check.evaluation import given
from dynsym.check.reading import read
from dynsym.check.reference import reference
from dynsym.output.document import document
from dynsym.output.formats import FORMATS

_TEXT_ROW = re.compile(r"^    eom_(\d+) \((.+?)\): (.*)$", re.M)
_ENVIRONMENT = re.compile(r"\\begin\{(align\*|aligned)\}\n(.*?)\n\\end\{\1\}", re.S)
_LABEL = re.compile(r"\s*&&\s*\\text\{\((.*?)\)\}")
_CONTINUED = "&\\quad "


def text_rows(out: str) -> list[tuple[str, str]]:
    """``(label, "left = right")`` of each ``eom_i`` line of the text report, in order."""
    rows = _TEXT_ROW.findall(out)
    assert [int(n) for n, _, _ in rows] == list(range(1, len(rows) + 1))
    return [(label, equation) for _, label, equation in rows]


def latex_rows(out: str, count: int) -> list[tuple[str | None, str]]:
    """``(label or None, "left = right")`` of the last ``count`` rows of the last aligned
    environment in ``out``, a row's continuation lines joined to it."""
    body = _ENVIRONMENT.findall(out)[-1][1]
    rows: list[list] = []
    for line in body.split(" \\\\\n"):
        label = _LABEL.search(line)
        line = _LABEL.sub("", line)
        if line.startswith(_CONTINUED):
            rows[-1][0] = joined(rows[-1][0], line[len(_CONTINUED):])
        else:
            rows.append([line, None])
        rows[-1][1] = rows[-1][1] or (label and label.group(1))
    return [(label, row.replace("&=", "=").removeprefix("&")) for row, label in rows[-count:]]


def joined(row: str, line: str) -> str:
    """A row and its continuation line as one line: brackets a line break left open
    (``\\right.`` at the end of the row, ``\\left.`` at the start of the line) closed again."""
    closed = re.match(r"(?:\\left\.)*", line).end()
    opened = re.search(r"(?:\\right\.)*$", row)
    assert (opened.end() - opened.start()) // len(r"\right.") == closed // len(r"\left."), \
        (row[-80:], line[:80])
    return row[:opened.start()] + " " + line[closed:]


def outputs(model, results, source: str = "") -> dict[str, str]:
    """Every format's output of one derivation (with ``explain=True``)."""
    return {"text": FORMATS["text"](results), "latex": FORMATS["latex"](results),
            "json": FORMATS["json"](results),
            "document": document(model, results, source, "latex"),
            "markdown": document(model, results, source, "markdown")}


def json_rows(model, out: str) -> list[sp.Expr]:
    """``M x - f`` row by row from the JSON, its names read as the model's."""
    data = json.loads(out)["eom"]
    names = {c.name: sp.Symbol(c.name) for c in model.constants}
    names.update({n: sp.Function(n) for n in model._index
                  if model.kind_of(n) in ("coordinate", "function", "speed")})
    names.update({m: sp.Symbol(m) for m in data.get("multipliers", ())})
    names["t"] = sp.Symbol("t")
    names = {_unkeyword(n): v for n, v in names.items()}
    parse = lambda s: parse_expr(_unkeyword(s), local_dict=names)   # noqa: E731
    unknowns = [sp.Derivative(parse(u), sp.Symbol("t")) for u in data["speeds"]] \
        if "speeds" in data else [sp.Derivative(names[_unkeyword(q)](names["t"]), (names["t"], 2))
                                  for q in data["coordinates"]]
    unknowns += [names[m] for m in data.get("multipliers", ())]
    return [sum((parse(m) * x for m, x in zip(row, unknowns)), sp.Integer(0)) - parse(f)
            for row, f in zip(data["mass_matrix"], data["forcing"])]


def _unkeyword(text: str) -> str:
    """Python's keywords that are names in the model (``lambda``, a latitude) renamed, for
    the Python parser that reads sympy's ``str``."""
    return re.sub(r"\b(" + "|".join(keyword.kwlist) + r")\b", r"\1_", text)


def read_back(model, results, equations: list[str]) -> list[sp.Expr]:
    """Each printed ``left = right`` as the checker reads a student's answer: ``left - right``."""
    ref = reference(model, results)
    return [given(read(e), ref[f"eom_{i}"], ref.model)[0]
            for i, e in enumerate(equations, start=1)]


class State(dict):
    """Random signed values by name (``x`` for ``x(t)``, ``(x, 2)`` for ``x''``), drawn
    when first asked for: the same name has the same value in every expression."""

    def __init__(self, seed: int, fixed: dict):
        super().__init__(fixed)
        self.rng = random.Random(seed)

    def __missing__(self, key):
        self[key] = value = self.rng.choice((-1, 1)) * self.rng.uniform(0.3, 2.0)
        return value


def value(expr, state: State) -> complex:
    """``expr`` at ``state``, every name (of any assumptions) by its text."""
    expr = sp.sympify(expr)
    expr = expr.xreplace({d: sp.Float(state[(str(d.expr.func), sum(n for _, n in d.variable_count))])
                          for d in expr.atoms(sp.Derivative)})
    expr = expr.xreplace({f: sp.Float(state[str(f.func)]) for f in expr.atoms(AppliedUndef)})
    expr = expr.xreplace({s: sp.Float(state[str(s)]) for s in expr.free_symbols})
    return complex(expr.evalf())


def agree(a, b, states) -> bool:
    """``a == b`` at every state, to a relative 1e-8 of their size."""
    for state in states:
        x, y = value(a, state), value(b, state)
        if abs(x - y) > 1e-8 * max(1.0, abs(x), abs(y)):
            return False
    return True


def states(model, count: int = 3) -> list[State]:
    """``count`` random signed states, constants with given values fixed at them."""
    fixed = {str(k): float(v) for k, v in model.given_values.items()}
    return [State(seed, fixed) for seed in range(count)]
