"""dynsym: equations of motion derived symbolically, from a small DSL or from Python.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse('''
... constants a, l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + a*A.y + l*sin(theta)*A.z
... find vel(P, N) in A
... ''')
>>> dynsym.derive(model).finds[0].components
(-a*Derivative(theta(t), t), 0, l*cos(theta(t))*Derivative(theta(t), t))
"""

from __future__ import annotations

from pathlib import Path

from .dsl import builder, parser
from .errors import (Diagnostic, DslSyntaxError, DynsymError, KinematicsError, LimitError,
                     ModelError, Source, Span)
from .limits import Limits
from .model import Model
from .queries.derive import derive
from .queries.results import Results

__version__ = "0.1.0"


def parse(text: str, name: str = "<string>", limits: Limits = Limits()) -> Model:
    """Parse DSL text and build its model.

    Raises
    ------
    DslSyntaxError, ModelError
        With every problem of the text, each with line and column.
    """
    parsed = parser.parse_recovering(text, name, limits)
    try:
        model = builder.build(parsed.statements, name, limits, parsed.suspect_names)
    except DynsymError as exc:
        if not parsed.errors:
            raise
        diagnostics = parsed.errors + exc.diagnostics
    else:
        if not parsed.errors:
            return model
        raise parsed.error_class(parsed.errors)
    ordered = sorted(diagnostics, key=lambda d: (d.span.line, d.span.column) if d.span else (0, 0))
    raise DslSyntaxError(ordered)


def load(path, limits: Limits = Limits()) -> Model:
    """Read and build the DSL file at ``path``."""
    path = Path(path)
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[:exc.start]
        line = before.count(b"\n") + 1
        column = exc.start - (before.rfind(b"\n") + 1) + 1
        source = Source(str(path), data.decode("utf-8", errors="replace"))
        raise DslSyntaxError(Diagnostic(
            f"the file is not UTF-8 text (byte 0x{data[exc.start]:02x})",
            Span(source, line, column, line, column + 1))) from None
    return parse(text, str(path), limits)


__all__ = ["DslSyntaxError", "DynsymError", "KinematicsError", "LimitError", "Limits",
           "Model", "ModelError", "Results", "derive", "load", "parse"]
