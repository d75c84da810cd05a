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

from importlib import import_module
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import DslSyntaxError, DynsymError, KinematicsError, LimitError, ModelError
from .limits import Limits
from .sourcetext import decode

if TYPE_CHECKING:
    from .model import Model

__version__ = "0.1.0"

#: Names imported on first use, so that ``import dynsym`` (and the ``dynsym`` command
#: before it knows what it will do) does not import sympy and lark.
_LAZY = {"Model": ".model", "derive": ".queries.derive", "Results": ".queries.results"}


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def parse(text: str, name: str = "<string>", limits: Limits = Limits()) -> Model:
    """Parse DSL text and build its model.

    Raises
    ------
    DslSyntaxError, ModelError
        With every problem of the text, each with line and column.
    """
    from .dsl import builder, parser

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
    (:func:`dynsym.dsl.robot_text.robot_dsl`).

    Raises
    ------
    DslSyntaxError
        For a DSL file that is not UTF-8.
    dynsym.dsl.urdf.UrdfError
        For a URDF file dynsym cannot read, at the element's line.
    """
    path = Path(path)
    data = path.read_bytes() if data is None else data
    if path.suffix.lower() == ".urdf":
        from .dsl.robot_text import robot_dsl
        from .dsl.urdf import read_urdf
        return robot_dsl(read_urdf(data, str(path)), path.name)
    return decode(data, str(path), DslSyntaxError)


def load(path, limits: Limits = Limits(), data: bytes | None = None) -> Model:
    """Read and build the DSL file (or ``.urdf`` robot) at ``path`` (whose bytes are
    ``data`` when the caller has read them already)."""
    return parse(source_text(path, data), str(path), limits)


__all__ = ["DslSyntaxError", "DynsymError", "KinematicsError", "LimitError", "Limits",
           "Model", "ModelError", "Results", "derive", "load", "parse", "source_text"]
