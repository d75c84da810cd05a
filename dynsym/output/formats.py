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

from .latex import results_block
from .printing import text


def _approx(expr) -> str:
    """`` (≈ 6.4545)`` for an exact number that is not a plain integer or simple fraction."""
    expr = sp.sympify(expr)
    if expr.is_number and not expr.is_Rational and expr.is_finite and expr.is_real:
        return f"   (≈ {float(expr):.6g})"
    return ""


def text_report(results) -> str:
    """Readable plain text: one block per result, components on their unit vectors."""
    blocks = []
    for item in results.items:
        if hasattr(item, "components"):
            title = f"[{item.label}] {item.query}" if not item.name else \
                f"[{item.index}] {item.name} = {item.query}"
            if item.is_vector:
                title += f" in {item.frame}"
            if item.at:
                title += " at " + ", ".join(f"{text(k)} = {text(v)}" for k, v in item.at)
            lines = [title]
            if item.is_vector:
                lines += [f"    {item.frame}.{axis}: {text(c)}{_approx(c)}"
                          for axis, c in zip("xyz", item.components)]
                for term in item.terms:
                    comps = ", ".join(text(c) for c in term.components)
                    lines.append(f"      {term.name:<12} {term.formula:<14} [{comps}]")
            else:
                lines.append(f"    = {text(item.value)}{_approx(item.value)}")
        else:
            lines = [f"[solve] at {item.instant}"]
            lines += [f"    {text(k)} = {text(v)}{_approx(v)}" for k, v in item.values]
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def json_report(results) -> str:
    """The JSON contract: ``{"finds": [...]}`` (and ``"solutions"`` when there are any)."""
    return json.dumps(results.to_dict(), indent=2)


FORMATS = {"text": text_report, "latex": results_block, "json": json_report}
