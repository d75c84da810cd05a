"""The problem as a student-facing document states it: the file's leading comments and its
text, without the instructor's remarks.

Instructor-only are the comments written with two hashes (a line ``## ...`` or a trailing
``x = 1  ## ...``: notes on misprints, the verified answers) and the references to the
course notes' lines, ``(seed lines 553-594)``. The title is the first sentence of the
leading comments, the rest their paragraphs.

Examples
--------
>>> source = '''# Example 1.2 -- A motor on a platform
... # (seed lines 595-688). The system of Example 1.1.
... #
... ## The notes misprint (b).
... constants w   ## given in rad/s
... '''
>>> statement(source)
('Example 1.2 -- A motor on a platform', ['The system of Example 1.1.'])
>>> print(student_source(source), end='')
# Example 1.2 -- A motor on a platform. The system of Example 1.1.
#
constants w
"""

from __future__ import annotations

import re

#: A comment that begins with this is for the instructor only.
INSTRUCTOR = "##"

#: A reference to the course notes' lines, with the line break before it if any.
_NOTES_REFERENCE = re.compile(r"[ \t]*(\n#[ \t]*)?\(seed\s+lines\b[^()]*\)")
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=[A-Z(])")


def student_source(source: str) -> str:
    """``source`` without its instructor-only comments and references to the notes."""
    lines = []
    for line in _NOTES_REFERENCE.sub("", source).splitlines():
        code, hashes, comment = line.partition("#")
        if hashes and comment.startswith("#"):
            if not code.strip():
                continue
            line = code.rstrip()
        lines.append(line)
    return "\n".join(lines) + ("\n" if source.endswith("\n") else "")


def statement(source: str) -> tuple[str, list[str]]:
    """The title and the paragraphs of the file's leading comment block, student-facing:
    the title is its first sentence (without the closing full stop)."""
    lines = []
    for line in student_source(source).splitlines():
        if not line.startswith("#"):
            break
        lines.append(line.lstrip("#").strip())
    paragraphs, current = [], []
    for line in lines + [""]:
        if line:
            current.append(line)
        elif current:
            paragraphs.append(" ".join(current))
            current = []
    if not paragraphs:
        return "Worked solution", []
    title, *rest = _SENTENCE_END.split(paragraphs[0], maxsplit=1)
    title = title[:-1] if title.endswith(".") else title
    return title, rest + paragraphs[1:]
