"""How an answer was read, for the page's live preview.

The answer is parsed by the checker's own reader (:func:`~dynsym.check.reading.read`: the
DSL's expressions or the LaTeX subset, never executed) and its names looked up in the
problem's model, then shown as written (:func:`~dynsym.output.shown.shown`) in LaTeX; or
the first error, with the column it is at. It runs in a limited child process, as the
checks do.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants l\\ncoordinates theta\\nframe N\\npoint O")
>>> read_back(model, "l*theta'")
Preview(latex='l \\\\dot{\\\\theta}', error=None, column=None)
>>> read_back(model, "l*(theta")
Preview(latex=None, error="'(' is never closed; expected a matching ')'", column=3)
>>> read_back(model, "l*phi").column
3
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..check.evaluation import resolved
from ..check.reading import read
from ..check.sandbox import Budget, run_limited
from ..errors import DynsymError
from ..limits import DEFAULT_LIMITS, Limits
from ..model.model import Model
from ..output.printing import latex
from ..output.shown import shown

#: The time and memory a preview may take (it runs on every pause in typing).
PREVIEW_BUDGET = Budget(seconds=3.0, memory_mb=512)


@dataclass(frozen=True)
class Preview:
    """The LaTeX of how the answer was read, or the error and its column (1-based)."""

    latex: str | None = None
    error: str | None = None
    column: int | None = None

    def to_dict(self) -> dict:
        return {"latex": self.latex, "error": self.error, "column": self.column}


def read_back(model: Model, text: str, limits: Limits = DEFAULT_LIMITS) -> Preview:
    """The preview of ``text`` against ``model`` (in this process)."""
    try:
        reading = read(text, limits)
        sides = [latex(shown(model, resolved(node, model))) for node in reading.nodes]
    except DynsymError as exc:
        first = exc.diagnostics[0]
        message = first.message.removeprefix("answer 'answer': ")
        if first.expected:
            message += f"; expected {first.expected}"
        return Preview(error=message, column=first.span.column if first.span else None)
    except (TypeError, ValueError, sp.SympifyError) as exc:
        return Preview(error=f"cannot show this answer: {exc}")
    return Preview(latex=" = ".join(sides))


def preview(model: Model, text: str, limits: Limits = DEFAULT_LIMITS,
            budget: Budget = PREVIEW_BUDGET) -> Preview:
    """:func:`read_back` in a limited child process; running out of time or memory is
    an error of the preview."""
    try:
        return run_limited(read_back, (model, text, limits), budget)
    except DynsymError as exc:
        return Preview(error=exc.diagnostics[0].message)
