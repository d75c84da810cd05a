"""Answers files: TOML tables mapping result names to answers written as text.

A student's file has an ``[answers]`` table (other tables are ignored: the tolerance and
the other settings are the instructor's, :mod:`.settings`)::

    [answers]
    v_P = "-w*(a + l*sin(theta))*A.x + l*theta'*cos(theta)*A.y"
    omega = "[3/sqrt(2), 3/sqrt(2), 5]"
    eom_1 = 'm*l^2*\\ddot{\\theta} + m*g*l*\\sin(\\theta) = 0'

The file is read with :mod:`tomllib`; each answer remembers the line and column of its text
in the file, so that an error in an answer is reported at its place in the answers file
(exactly for literal strings ``'...'`` and for basic strings ``"..."`` without escapes;
literal strings also keep LaTeX's backslashes as they are).

Examples
--------
>>> sheet = parse_answers('[answers]\\nv = "3*N.x"\\n2 = "omega"\\n', "hw.toml")
>>> [(a.name, a.text, a.line, a.column) for a in sheet.answers]
[('v', '3*N.x', 2, 6), ('2', 'omega', 3, 6)]
"""

from __future__ import annotations

import os
import re
import stat
import tomllib
from dataclasses import dataclass, field

from ..errors import Diagnostic, DynsymError, Source, Span
from .. import sourcetext
from ..limits import DEFAULT_LIMITS, Limits


class AnswersError(DynsymError, ValueError):
    """An answers (or instructor's check) file that cannot be used."""


@dataclass(frozen=True)
class Answer:
    """One answer as written: the result's name, the text, and where the text starts."""

    name: str
    text: str
    line: int = 1
    column: int = 1
    source: Source | None = field(default=None, compare=False, repr=False)

    def span(self, line: int = 1, column: int = 1, end_column: int | None = None) -> Span | None:
        r"""The file place of ``line:column`` of the answer's text (1-based), through the
        escapes of a one-line basic string (``"\\theta_0"`` is ``\theta_0`` read).

        Examples
        --------
        >>> sheet = parse_answers('[answers]\nv = "\\\\frac{x}{2} + q"')
        >>> span = sheet.answers[0].span(1, 15, 16)          # q
        >>> (span.line, span.column, span.end_column)
        (2, 21, 22)
        """
        if self.source is None:
            return None
        row = self.line + line - 1
        if line == 1:
            start, end = self._file_column(column), self._file_column(end_column or column + 1)
        else:
            start, end = column, end_column or column + 1
        return Span(self.source, row, start, row, end)

    def _file_column(self, column: int) -> int:
        """The file column of the first line's ``column`` of the text."""
        raw = self.source.line(self.line)
        if self.column < 2 or raw[self.column - 2:self.column + 1] in ('"""', '""') \
                or raw[self.column - 2] != '"':
            return self.column + column - 1          # a literal or multi-line string
        at = self.column - 1
        for _ in range(column - 1):
            if at < len(raw) and raw[at] == "\\":
                at += _ESCAPE_WIDTH.get(raw[at + 1:at + 2], 2)
            else:
                at += 1
        return at + 1

    def key_span(self) -> Span | None:
        """The file place of the answer's name (its line's key)."""
        if self.source is None:
            return None
        found = _KEY_LINE.match(self.source.line(self.line))
        if not found:
            return self.span()
        group = next(i for i in (1, 2, 3) if found.group(i) is not None)
        start, end = found.span(group)
        if group > 1:
            start, end = start - 1, end + 1                  # with its quotes
        return Span(self.source, self.line, start + 1, self.line, end + 1)


#: The width in a TOML basic string of an escape, by the letter after the backslash.
_ESCAPE_WIDTH = {"u": 6, "U": 10}


@dataclass(frozen=True)
class AnswerSheet:
    """The answers of one file, in file order."""

    answers: tuple[Answer, ...]
    name: str = "<answers>"


def read_toml(text: str, name: str, limits: Limits = DEFAULT_LIMITS) -> tuple[dict, Source]:
    """Parse TOML text, turning its errors (and nesting deeper than ``limits.max_depth``)
    into located :class:`AnswersError`."""
    source = Source(name, text)
    if len(text) > limits.max_source_chars:
        raise AnswersError(Diagnostic(f"the file is {len(text)} characters long, more than "
                                      f"the limit of {limits.max_source_chars}",
                                      Span(source, 1, 1, 1, 2)))
    too_deep = _nesting_beyond(text, limits.max_depth)
    if too_deep is not None:          # before tomllib, which reads nesting recursively
        line, column = too_deep
        raise AnswersError(Diagnostic(
            f"not valid TOML here: arrays or tables nested more than {limits.max_depth} "
            "levels deep", Span(source, line, column, line, column + 1),
            hint="write each answer as name = \"text\""))
    try:
        return tomllib.loads(text), source
    except tomllib.TOMLDecodeError as exc:
        found = re.search(r"\(at line (\d+), column (\d+)\)", str(exc))
        line, column = (int(found.group(1)), int(found.group(2))) if found else (1, 1)
        message = re.sub(r"\s*\(at line.*\)$", "", str(exc)) or "invalid TOML"
        raise AnswersError(Diagnostic(f"not valid TOML: {message}",
                                      Span(source, line, column, line, column + 1),
                                      hint="write each answer as name = \"text\"")) from None


#: What the nesting bound looks at in TOML: strings and comments (skipped whole), brackets,
#: braces and line ends.
_TOML_TOKEN = re.compile(r'"""(?:\\.|[^\\])*?"""|\'\'\'.*?\'\'\'|"(?:\\.|[^"\\\n])*"|'
                         r"'[^'\n]*'|#[^\n]*|[\[\]{}\n]", re.S)


def _nesting_beyond(text: str, depth: int) -> tuple[int, int] | None:
    """The line and column of the first bracket or brace of ``text`` that opens more than
    ``depth`` levels (outside strings and comments), or None. tomllib reads nesting
    recursively: how deep it gets depends on the interpreter's recursion limit, which
    imported libraries change, so the bound is checked here first.

    >>> _nesting_beyond("x = [[1], {a = [2]}]", 2), _nesting_beyond("x = '[[[['", 2)
    ((1, 16), None)
    """
    level, line, start = 0, 1, 0
    for token in _TOML_TOKEN.finditer(text):
        char = token.group()
        if char in "[{":
            level += 1
            if level > depth:
                return line, token.start() - start + 1
        elif char in "]}":
            level = max(level - 1, 0)
        elif "\n" in char:                    # a line end, or one inside a string
            line += char.count("\n")
            start = token.start() + char.rindex("\n") + 1
    return None


def decode(data: bytes, name: str) -> str:
    """UTF-8 text of an answers file's bytes (a byte order mark dropped), or a located
    error at the first bad byte."""
    return sourcetext.decode(data, name, AnswersError)


#: A ``key = `` line: a bare, a double-quoted or a single-quoted key, then the value's
#: opening quote if any.
_KEY_LINE = re.compile(r"""\s*(?:([A-Za-z0-9_-]+)|"([^"\\]*)"|'([^']*)')\s*=\s*"""
                       r"""("{3}|'{3}|"|')?""")


def key_positions(source: Source, table: str) -> tuple[dict[str, tuple[int, int]], int]:
    """Line and column of the first character of each key's string value in ``[table]``,
    found in one pass over the text, and the line of the table's header (``1`` when
    there is none).

    Examples
    --------
    >>> key_positions(Source("a.toml", "[answers]\\nv = '1'\\n'w x' = \\"2\\"\\n"), "answers")
    ({'v': (2, 6), 'w x': (3, 10)}, 1)
    """
    positions: dict[str, tuple[int, int]] = {}
    inside, header = False, 1
    for number, text in enumerate(source.text.splitlines(), start=1):
        stripped = text.strip()
        if stripped.startswith("["):
            inside = stripped.strip("[] \t").split("#")[0].strip() == table
            header = number if inside else header
            continue
        found = inside and _KEY_LINE.match(text)
        if found:
            key = next(group for group in found.groups()[:3] if group is not None)
            positions.setdefault(key, (number, found.end() + 1))
    return positions, header


def locate_key(source: Source, table: str, key: str) -> tuple[int, int]:
    """Line and column of the first character of ``key``'s string value in ``[table]``
    (``(line, 1)`` of the table header when it cannot be found, e.g. an inline table)."""
    positions, header = key_positions(source, table)
    return positions.get(key, (header, 1))


def _answer_text(name: str, value, source: Source, line: int, column: int) -> str:
    if isinstance(value, str):
        return value
    raise AnswersError(Diagnostic(
        f"the answer '{name}' is a TOML {type(value).__name__}, not a string",
        Span(source, line, column, line, column + 1),
        hint=f'quote it: {name} = "..." (a component list too: "[a, b, c]")'))


def parse_answers(text: str, name: str = "<answers>", limits: Limits = DEFAULT_LIMITS
                  ) -> AnswerSheet:
    """Read an answers file's text.

    Parameters
    ----------
    text : str
        TOML with an ``[answers]`` table of strings (other tables are ignored).
    name : str
        The file name used in error messages.

    Raises
    ------
    AnswersError
        Invalid TOML, no ``[answers]`` table, or an answer that is not a string.

    Examples
    --------
    >>> parse_answers("[answer]\\nv = '1'", "hw.toml")
    Traceback (most recent call last):
    ...
    dynsym.check.answers.AnswersError: hw.toml:1:1: error: the file has no [answers] table; ...
    """
    data, source = read_toml(text, name, limits)
    table = data.get("answers")
    if not isinstance(table, dict):
        raise AnswersError(Diagnostic("the file has no [answers] table",
                                      Span(source, 1, 1, 1, 2),
                                      expected="[answers] followed by name = \"answer\" lines"))
    answers = []
    positions, header = key_positions(source, "answers")
    for key, value in table.items():
        line, column = positions.get(str(key), (header, 1))
        answers.append(Answer(str(key), _answer_text(key, value, source, line, column),
                              line, column, source))
    return AnswerSheet(tuple(answers), name)


def read_bounded(path, limits: Limits = DEFAULT_LIMITS, follow: bool = True) -> bytes:
    """The bytes of the regular file at ``path``, refusing (without reading on) a file
    longer than the limit, and without waiting a FIFO or a device (refused too); with
    ``follow=False``, refusing a symbolic link.

    Raises
    ------
    AnswersError
        Too long, or not a regular file.
    OSError
        Unreadable (with ``follow=False``, ``ELOOP`` for a link).
    """
    flags = os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY | (0 if follow else os.O_NOFOLLOW)
    with open(os.open(path, flags), "rb") as stream:
        if not stat.S_ISREG(os.fstat(stream.fileno()).st_mode):
            raise AnswersError(Diagnostic(f"{path}: not a regular file"))
        data = stream.read(limits.max_source_chars + 1)
    if len(data) > limits.max_source_chars:
        raise AnswersError(Diagnostic(f"{path}: the file is longer than the limit of "
                                      f"{limits.max_source_chars} bytes"))
    return data


def load_answers(path, limits: Limits = DEFAULT_LIMITS) -> AnswerSheet:
    """Read the answers file at ``path`` (see :func:`parse_answers`)."""
    return parse_answers(decode(read_bounded(path, limits), str(path)), str(path), limits)
