"""Errors with source locations.

Every error dynsym raises on purpose derives from :class:`DynsymError`. Each subclass is
also a builtin exception (``ValueError`` mostly), so callers may catch either. An error
carries one or more :class:`Diagnostic` values; each names a place in the source (file,
line, column), says what is wrong and what was expected, and renders with a caret under the
spot, the way compilers do.

Examples
--------
>>> src = Source("demo.dyn", "frame N\\nframe A = rotate(Q, z, theta)\\n")
>>> d = Diagnostic("unknown frame 'Q'", Span(src, 2, 18, 2, 19), expected="a declared frame: N")
>>> print(d.render())
demo.dyn:2:18: error: unknown frame 'Q'; expected a declared frame: N
    frame A = rotate(Q, z, theta)
                     ^
"""

from __future__ import annotations

from dataclasses import dataclass, replace


#: Characters that would act on a terminal or reorder the text shown (bidirectional
#: overrides and isolates), besides the C0 controls and DEL.
_HIDDEN = frozenset(map(chr, [*range(0x80, 0xA0), *range(0x202A, 0x202F),
                              *range(0x2066, 0x206A)]))


def printable(text: str) -> str:
    """``text`` safe to print on a terminal, one character for one so that carets still
    line up: each control character but the tab as its Unicode control picture (ESC as
    ``\u241b``), C1 controls and bidirectional overrides as ``\ufffd``.

    Examples
    --------
    >>> printable("x # \x1b[31m red \u202e") == "x # \u241b[31m red \ufffd"
    True
    """
    return "".join(chr(0x2400 + ord(c)) if c < " " and c != "\t" else "\u2421" if c == "\x7f"
                   else "\ufffd" if c in _HIDDEN else c for c in text)


@dataclass(frozen=True, eq=False)
class Source:
    """A named piece of DSL text (a file, or a string given from Python)."""

    name: str
    text: str

    def line(self, number: int) -> str:
        """Return line ``number`` (1-based) without its newline, or ``""`` if absent."""
        lines = self.text.splitlines()
        return lines[number - 1] if 0 < number <= len(lines) else ""


@dataclass(frozen=True)
class Span:
    """A region of a :class:`Source`: 1-based lines and columns, end exclusive."""

    source: Source
    line: int
    column: int
    end_line: int
    end_column: int

    @property
    def location(self) -> str:
        return f"{self.source.name}:{self.line}:{self.column}"


@dataclass(frozen=True)
class Diagnostic:
    """One problem found in the input: what, where, what was expected, how to fix it."""

    message: str
    span: Span | None = None
    expected: str | None = None
    hint: str | None = None

    def render(self, file: str | None = None) -> str:
        """Format as ``file:line:col: error: message``, the source line and a caret, in
        :func:`printable` characters (a comment cannot send a terminal commands); a
        problem of no one line as ``file: error: message`` (given the ``file``) or
        ``error: message``."""
        text = self.message
        if self.expected:
            text += f"; expected {self.expected}"
        if self.span is None:
            out = [f"{file}: error: {text}" if file else f"error: {text}"]
        else:
            out = [f"{self.span.location}: error: {text}"]
            line = self.span.source.line(self.span.line)
            if line:
                start = self.span.column - 1
                width = (self.span.end_column - self.span.column
                         if self.span.end_line == self.span.line else len(line) - start)
                pad = "".join(c if c == "\t" else " " for c in line[:start])
                out.append("    " + line.rstrip())
                out.append("    " + pad + "^" * max(1, min(width, len(line) - start)))
        if self.hint:
            out.append(f"    hint: {self.hint}")
        return "\n".join(printable(line) for line in out)


class DynsymError(Exception):
    """Root of dynsym's errors; holds one or more diagnostics.

    Parameters
    ----------
    diagnostics : Diagnostic or sequence of Diagnostic or str
        What went wrong. A plain string becomes a diagnostic without location.
    """

    def __init__(self, diagnostics):
        if isinstance(diagnostics, str):
            diagnostics = [Diagnostic(diagnostics)]
        elif isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics = tuple(diagnostics)
        super().__init__(self.render())

    def render(self, file: str | None = None) -> str:
        """All diagnostics, one block each (``file``: see :meth:`Diagnostic.render`)."""
        return "\n".join(d.render(file) for d in self.diagnostics)


class DslSyntaxError(DynsymError, ValueError):
    """The text does not follow the DSL's grammar."""


class LimitError(DynsymError, ValueError):
    """The input exceeds a size, depth or magnitude limit."""


class ModelError(DynsymError, ValueError):
    """The statements are grammatical but do not describe a valid model."""


class KinematicsError(DynsymError, ValueError):
    """A kinematic quantity is undefined for this model (e.g. no instant centre)."""


class SolveError(DynsymError, ValueError):
    """A ``solve`` statement has no solution, or no unique one."""


class ToolError(DynsymError, RuntimeError):
    """An external program dynsym relies on (a TeX engine, a compiler) is missing or
    failed."""


class ErrorCollector:
    """Gathers diagnostics so that all problems of a file are reported together.

    Examples
    --------
    >>> errors = ErrorCollector()
    >>> errors.add(Diagnostic("first"))
    >>> errors.add(Diagnostic("second"))
    >>> errors.add(Diagnostic("first"))           # the same problem again: once
    >>> try:
    ...     errors.raise_if_any(ModelError)
    ... except ModelError as exc:
    ...     print(len(exc.diagnostics))
    2
    """

    def __init__(self):
        self._items: list[Diagnostic] = []
        self._kinds: set[type] = set()

    def add(self, diagnostic: Diagnostic) -> None:
        self._append(diagnostic)
        self._kinds.add(None)

    def extend(self, error: DynsymError, at: Span | None = None) -> None:
        """Collect ``error``'s diagnostics, those that have no place put ``at`` the span
        given (the statement that raised them)."""
        for d in error.diagnostics:
            self._append(d if d.span or at is None else replace(d, span=at))
        self._kinds.add(type(error))

    def _append(self, diagnostic: Diagnostic) -> None:
        """Each problem once: two finds at one operating point lacking the same values
        report them once, at the constants' line."""
        if diagnostic not in self._items:
            self._items.append(diagnostic)

    def __bool__(self) -> bool:
        return bool(self._items)

    @property
    def diagnostics(self) -> tuple[Diagnostic, ...]:
        return tuple(self._items)

    def raise_if_any(self, kind: type[DynsymError]) -> None:
        """Raise ``kind`` with every diagnostic collected (or, when all came from errors
        of one more specific class, that class)."""
        if self._items:
            only = next(iter(self._kinds)) if len(self._kinds) == 1 else None
            raise (only or kind)(self._items)


def incomplete(values: dict, names, what: str, missing: str, hint: str,
               spans: dict | None = None) -> list[Diagnostic]:
    """The problems of ``values``: a name not in ``names``, or names without a value.
    ``missing`` and ``hint`` are formatted with the missing names and the first of them;
    either may be a pair ``(one, several)`` of forms for one name and for several; with
    ``spans`` (name to the source place that should give it) there is one problem per
    line, located there.

    Examples
    --------
    >>> [d.message for d in incomplete({"a": 1}, ("a", "b", "c"), "parameters",
    ...                                "{} have no values", "give {}")]
    ['b, c have no values']
    >>> [d.message for d in incomplete({"a": 1, "b": 2}, ("a", "b", "c"), "parameters",
    ...                                ("{} has no value", "{} have no values"), "give {}")]
    ['c has no value']
    """
    unknown = sorted(set(values) - set(names))
    if unknown:
        return [Diagnostic(f"unknown {what} " + ", ".join(unknown),
                           expected="one of " + ", ".join(names))]
    lacking = [name for name in names if name not in values]
    places: dict = {}
    for name in lacking:
        span = (spans or {}).get(name)
        places.setdefault(span.line if span else None, (span, []))[1].append(name)
    return [Diagnostic(_number_of(missing, group).format(", ".join(group)), span,
                       hint=_number_of(hint, group).format(group[0]))
            for span, group in places.values()]


def _number_of(text, names: list) -> str:
    """``text``, or of a pair ``(one, several)`` the form for as many ``names``."""
    if isinstance(text, str):
        return text
    return text[0] if len(names) == 1 else text[1]
