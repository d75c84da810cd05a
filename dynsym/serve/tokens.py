"""Tokens for a class: one per student of a roster, and the instructor's.

The roster is a CSV file with a ``student`` column (other columns are kept as they are);
each student gets a new token (earlier ones stop working), written with the roster's rows
to ``ROSTER.tokens.csv`` beside it (or another file, or standard output), readable by its
owner only. The instructor's token is
given back to be printed.

Examples
--------
>>> import pathlib, tempfile
>>> from dynsym.serve.store import Store
>>> roster = pathlib.Path(tempfile.mkdtemp()) / "roster.csv"
>>> _ = roster.write_text("student,email\\nada,ada@example.edu\\nbob,bob@example.edu\\n")
>>> store = Store("sqlite://")
>>> issued = issue_tokens(store, roster)
>>> issued.students, issued.path.name
(2, 'roster.tokens.csv')
>>> print(issued.path.read_text().splitlines()[0])
student,email,token
>>> store.account(issued.instructor).role
'instructor'
"""

from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass
from pathlib import Path

from ..check.answers import decode, read_bounded
from ..errors import Diagnostic, DynsymError, ErrorCollector, Source, Span
from ..streams import is_stdio
from .store import Store

#: The roster's column naming the students.
STUDENT_COLUMN = "student"


class RosterError(DynsymError, ValueError):
    """A roster that cannot be read."""


@dataclass(frozen=True)
class Issued:
    """How many students got a token, the file listing them (``None`` when they were
    asked for on standard output), the listing itself, and the instructor's token."""

    students: int
    path: Path | None
    instructor: str
    listing: str


def read_roster(path) -> list[dict]:
    """The roster's rows, each with a non-empty, unique ``student``; every problem
    reported at once, each at its line."""
    text = decode(read_bounded(path), str(path))
    source = Source(str(path), text)
    rows = list(csv.DictReader(io.StringIO(text)))
    errors = ErrorCollector()
    if not rows or STUDENT_COLUMN not in rows[0]:
        raise RosterError(Diagnostic("the roster has no 'student' column",
                                     Span(source, 1, 1, 1, 2),
                                     expected="a header line: student[,name,email,...]"))
    seen: dict[str, int] = {}
    for line, row in enumerate(rows, start=2):
        student = (row[STUDENT_COLUMN] or "").strip()
        where = Span(source, line, 1, line, 2)
        if not student:
            errors.add(Diagnostic("a row without a student", where))
        elif student in seen:
            errors.add(Diagnostic(f"the student '{student}' is listed twice (first at line "
                                  f"{seen[student]})", where))
        seen.setdefault(student, line)
        row[STUDENT_COLUMN] = student
    errors.raise_if_any(RosterError)
    return rows


def issue_tokens(store: Store, roster, output=None) -> Issued:
    """A token for each student of ``roster`` and one for the instructor, stored in
    ``store`` (as digests); the roster with its tokens is written to ``output`` (default
    ``ROSTER.tokens.csv``; mode 0600), or only given back for ``-``."""
    rows = read_roster(roster)
    columns = [*rows[0].keys(), "token"]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({**row, "token": store.issue(row[STUDENT_COLUMN])})
    instructor = store.issue("instructor", role="instructor")
    if is_stdio(output):
        return Issued(len(rows), None, instructor, out.getvalue())
    path = Path(output) if output else Path(roster).with_suffix(".tokens.csv")
    handle = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with open(handle, "w", encoding="utf-8") as stream:
        stream.write(out.getvalue())
    return Issued(len(rows), path, instructor, out.getvalue())
