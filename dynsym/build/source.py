"""A DSL file or text to its model: parse (with recovery, so that every problem of the text
is reported at once) and build.

Both are public as ``dynsym.parse`` and ``dynsym.load``.
"""

from __future__ import annotations

from pathlib import Path

from ..dsl import parser
from ..errors import DslSyntaxError, DynsymError
from ..limits import Limits
from ..model.model import Model
from ..sourcetext import decode
from . import builder


def parse(text: str, name: str = "<string>", limits: Limits = Limits()) -> Model:
    """Parse DSL text and build its model.

    Examples
    --------
    >>> parse("frame N\\npoint O").points[0].name
    'O'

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


def load(path, limits: Limits = Limits(), data: bytes | None = None) -> Model:
    """Read and build the DSL file at ``path`` (whose bytes are ``data`` when the caller
    has read them already)."""
    path = Path(path)
    data = path.read_bytes() if data is None else data
    text = decode(data, str(path), DslSyntaxError)
    return parse(text, str(path), limits)
