"""A DSL file or text to its model: parse (with recovery, so that every problem of the text
is reported at once) and build.

Both are public as ``dynsym.parse`` and ``dynsym.load`` (with ``dynsym.source_text``: a file's
DSL text, a ``.urdf`` robot's converted).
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


def source_text(path, data: bytes | None = None) -> str:
    """The DSL text of the file at ``path`` (whose bytes are ``data`` when the caller has
    read them already): the file itself, or for a ``.urdf`` robot its conversion
    (:func:`dynsym.build.robot_text.robot_dsl`).

    Raises
    ------
    DslSyntaxError
        For a DSL file that is not UTF-8.
    dynsym.build.urdf.UrdfError
        For a URDF file dynsym cannot read, at the element's line.
    """
    path = Path(path)
    data = path.read_bytes() if data is None else data
    if path.suffix.lower() == ".urdf":
        from .robot_text import robot_dsl
        from .urdf import read_urdf
        return robot_dsl(read_urdf(data, str(path)), path.name)
    return decode(data, str(path), DslSyntaxError)


def load(path, limits: Limits = Limits(), data: bytes | None = None) -> Model:
    """Read and build the DSL file (or ``.urdf`` robot) at ``path`` (whose bytes are
    ``data`` when the caller has read them already)."""
    return parse(source_text(path, data), str(path), limits)
