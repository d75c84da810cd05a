"""Grade a whole class: one answers file per student, checked in parallel processes.

The reference is derived once, in the parent; each student's file is then read, parsed and
checked in a child forked from it (:func:`~.sandbox.run_many`, a few at a time), so it
shares the reference without deriving or pickling it again, and runs under the limits
(reading, parsing and checking under one time and memory budget; inside it each answer
under its own time limit, in that same child, :func:`~.checker.check_timed`). If that
child dies or runs out of time, the student is graded again in a new child that checks
each answer in a child of its own (:func:`~.checker.check`). Verdicts come back with the
row, so an answer many students wrote alike is checked once. A broken, hostile or huge
file, or a child that is killed, gives an error in its own row and nothing else.

Every entry of the folder (but hidden ones) gets a row: files whose name matches the
pattern (``*.toml``, in any case) are graded; others, symbolic links (never followed),
FIFOs, devices and folders get a row with the reason. The gradebook's status is
``complete``, or ``interrupted`` (Ctrl-C) with the rows not graded saying so; it is written
atomically, and its CSV cells cannot be read as spreadsheet formulas.

Examples
--------
>>> import pathlib, tempfile
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> problem = folder / "spin.dyn"
>>> _ = problem.write_text("frame N\\nframe A = rotate(N, z, 3*t)\\nfind w = angvel(A, N) in N\\n")
>>> (folder / "class").mkdir()
>>> _ = (folder / "class" / "ada.toml").write_text("[answers]\\nw = '3*N.z'\\n")
>>> _ = (folder / "class" / "bob.toml").write_text("[answers]\\nw = '[0, 0, -3]'\\n")
>>> _ = (folder / "class" / "eve.toml").write_text("[answers\\n")
>>> _ = (folder / "class" / "joe.toml").write_text("[answers]\\n")
>>> book = grade(problem, folder / "class", jobs=2)
>>> print(book.csv(), end="")
student,score,w,unanswered,error
ada,1.0,1.0,,
bob,0.0,0.0,,
eve,0.0,,,not valid TOML: Expected ']' at the end of a table declaration
joe,0.0,0.0,w,
"""

from __future__ import annotations

import csv
import fnmatch
import io
import json
import os
import tempfile
import uuid
from dataclasses import dataclass, replace
from pathlib import Path

from ..errors import Diagnostic, DynsymError
from ..output.latex import escape_text
from .answers import AnswerSheet, decode, parse_answers, read_bounded
from .checker import SHEET_SECONDS, check, check_in_child, check_timed, prepare
from .reference import Reference
from .sandbox import Budget, BudgetExceeded, run_limited, run_many
from .settings import Settings
from .verdict import Report

#: The first characters that make a spreadsheet read a CSV cell as a formula.
FORMULA = ("=", "+", "-", "@", "\t", "\r")
#: The most students a gradebook's display lists.
SHOWN_ROWS = 30
#: The status of a gradebook whose run was stopped before every file was graded.
INTERRUPTED = "interrupted"
#: How the error of an entry that is no graded submission begins (a file whose name does
#: not match, a link, a file the interrupted run did not reach).
NOT_GRADED = "not graded: "


class SubmissionError(DynsymError):
    """The folder of submissions holds no answers file to grade (or, for a format of one
    submission, not exactly one): the student's doing, not the instructor's."""


@dataclass(frozen=True)
class Row:
    """One student's line of the gradebook: a report, or the error that made the file
    unusable."""

    student: str
    report: Report | None = None
    error: str | None = None

    @property
    def score(self) -> float:
        return self.report.score if self.report is not None else 0.0

    @property
    def graded(self) -> bool:
        """A submission graded: a report, or an answers file that could not be used
        (scored 0); not an entry the grading passed over (:data:`NOT_GRADED`)."""
        return self.report is not None or not (self.error or "").startswith(NOT_GRADED)

    def to_dict(self) -> dict:
        out = {"student": self.student, "score": self.score}
        if self.report is not None:
            out["results"] = self.report.to_dict()["results"]
            out["unanswered"] = list(self.report.unanswered)
        if self.error is not None:
            out["error"] = self.error
        return out


def neutral(cell):
    """``cell`` as a spreadsheet shows it, never as a formula (a text starting with one of
    :data:`FORMULA` gets a leading quote, as OWASP advises).

    Examples
    --------
    >>> neutral('=HYPERLINK("http://x")'), neutral("ada"), neutral(0.5)
    ('\\'=HYPERLINK("http://x")', 'ada', 0.5)
    """
    return "'" + cell if isinstance(cell, str) and cell.startswith(FORMULA) else cell


@dataclass(frozen=True)
class Gradebook:
    """Every student's row, sorted by name, the names of the graded results, and whether
    every file was graded (``status``: ``complete`` or ``interrupted``)."""

    rows: tuple[Row, ...]
    names: tuple[str, ...]
    status: str = "complete"

    def csv(self) -> str:
        """``student,score,<each result>,unanswered,error``: ``unanswered`` lists the
        results without an answer (scored 0), separated by spaces."""
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["student", "score", *self.names, "unanswered", "error"])
        for row in self.rows:
            scores = {v.name: v.score for v in row.report.results} if row.report else {}
            missing = " ".join(row.report.unanswered) if row.report else ""
            writer.writerow(map(neutral, [row.student, row.score,
                                          *(scores.get(n, "") for n in self.names),
                                          missing, row.error or ""]))
        return out.getvalue()

    def to_dict(self) -> dict:
        """Every row, and the ``summary``: the submissions graded (``students``), their
        mean score and how many were unusable, and the entries not graded
        (``not_graded``: a file whose name does not match is no student's 0)."""
        graded = [r for r in self.rows if r.graded]
        scores = [r.score for r in graded]
        return {"students": [r.to_dict() for r in self.rows],
                "summary": {"students": len(graded), "status": self.status,
                            "mean": round(sum(scores) / len(scores), 6) if scores else 0.0,
                            "unusable": sum(r.error is not None for r in graded),
                            "not_graded": len(self.rows) - len(graded)}}

    def json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def _repr_latex_(self) -> str:
        """A table of the students (the first :data:`SHOWN_ROWS`), their scores and
        errors, and the mean (Jupyter's display); names and errors as text, escaped."""
        summary = self.to_dict()["summary"]
        cells = [rf"\text{{{escape_text(row.student)}}} & {row.score:.4g} & "
                 rf"\text{{{escape_text(row.error or '')}}}" for row in self.rows[:SHOWN_ROWS]]
        if len(self.rows) > SHOWN_ROWS:
            cells.append(rf"\text{{and {len(self.rows) - SHOWN_ROWS} more}} & &")
        cells.append(rf"\text{{mean of {summary['students']} ({self.status})}} & "
                     rf"{summary['mean']:.4g} & \text{{{summary['unusable']} unusable}}")
        return ("$\\displaystyle \\begin{array}{lrl}\\text{student} & \\text{score} & "
                "\\text{error} \\\\ \\hline\n" + " \\\\\n".join(cells) + "\n\\end{array}$")


def check_apart(reference: Reference, sheet: AnswerSheet, settings: Settings,
                memo: dict | None = None) -> Report:
    """:func:`~.checker.check` (not strict), each answer in a limited child of its own."""
    return check(reference, sheet, settings, strict=False, memo=memo)


def _sheet(data: bytes, student: str, settings: Settings) -> AnswerSheet:
    return parse_answers(decode(data, student), student, settings.limits)


def _sheet_in_child(data: bytes, student: str, settings: Settings) -> AnswerSheet:
    """:func:`_sheet` in a limited child (a process that is not a student's own)."""
    return run_limited(_sheet, (data, student, settings),
                       replace(settings.budget, seconds=SHEET_SECONDS))


def grade_submission(student: str, data: bytes, reference: Reference, settings: Settings,
                     memo: dict | None = None, checker=check_in_child,
                     read=_sheet_in_child, file: str | None = None) -> Row:
    """One student's row from the bytes of their answers file; nothing the file contains
    escapes it. ``memo`` keeps verdicts between files (an answer written alike by many
    students is checked once). ``checker`` checks the answers: by default in one limited
    child (:func:`~.checker.check_in_child`); :func:`~.checker.check_timed` in a process
    that is itself a student's limited child; :func:`check_apart` when such a child died.
    ``read`` reads the file: by default in a limited child too; in a student's child,
    there (``_sheet``). ``file`` names the file in the answers' errors (``eve.toml:4:20``;
    by default the student)."""
    try:
        sheet = read(data, file or student, settings)
        return Row(student, checker(reference, sheet, settings, memo=memo))
    except BudgetExceeded as exc:
        return Row(student, error="unreadable submission: " + "; ".join(
            d.message for d in exc.diagnostics))
    except DynsymError as exc:
        return Row(student, error="; ".join(d.message for d in exc.diagnostics))
    except (RecursionError, MemoryError, ValueError) as exc:
        return Row(student, error=f"unreadable submission: {type(exc).__name__}: {exc}"[:500])


@dataclass(frozen=True)
class Submission:
    """An entry of the folder of submissions: its student, its path, and why it is not
    graded (``None`` when it is)."""

    student: str
    path: Path
    refused: str | None = None

    def row(self) -> Row:
        return Row(self.student, error=self.refused)


def submissions_in(folder, pattern: str = "*.toml") -> tuple[Submission, ...]:
    """Every entry of ``folder`` but hidden ones, sorted: the student is the stem of a file
    matching ``pattern`` (in any case), else the whole name.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> for name in ("ada.toml", "BOB.TOML", "notes", ".hidden"):
    ...     _ = (folder / name).write_text("")
    >>> [(s.student, s.refused) for s in submissions_in(folder)]
    [('BOB', None), ('ada', None), ('notes', 'not graded: the name does not match *.toml')]
    """
    found = []
    with os.scandir(folder) as entries:
        for entry in entries:
            if entry.name.startswith("."):
                continue
            path = Path(entry.path)
            if not fnmatch.fnmatchcase(entry.name.lower(), pattern.lower()):
                found.append(Submission(entry.name, path, f"{NOT_GRADED}the name does not "
                                                          f"match {pattern}"))
            elif entry.is_symlink():
                found.append(Submission(path.stem, path, f"{NOT_GRADED}a symbolic link "
                                                         "(links are not followed)"))
            else:
                found.append(Submission(path.stem, path))
    return tuple(sorted(found, key=lambda s: (s.student, s.path.name)))


def _submission(path, limits) -> tuple[str, bytes | Row]:
    """The student (the file's stem) and the file's bytes, or their row if unreadable (a
    link, a FIFO, a device or a folder among them: none is followed or waited on)."""
    student = Path(path).stem
    try:
        return student, read_bounded(path, limits, follow=False)
    except OSError as exc:
        return student, Row(student, error=f"unreadable submission: {exc.strerror}"[:500])
    except DynsymError as exc:
        reason = "; ".join(d.message.removeprefix(f"{path}: ") for d in exc.diagnostics)
        return student, Row(student, error=f"unreadable submission: {reason}"[:500])


def grade_file(path, reference: Reference, settings: Settings,
               memo: dict | None = None, checker=check_in_child, read=_sheet_in_child) -> Row:
    """:func:`grade_submission` of the file at ``path`` (the student is its stem)."""
    student, data = _submission(path, settings.limits)
    if isinstance(data, Row):
        return data
    return grade_submission(student, data, reference, settings, memo, checker, read,
                            Path(path).name)


def student_budget(reference: Reference, settings: Settings) -> Budget:
    """The limits of one student's child: reading and parsing, and every answer that can
    count, each under the settings' time limit."""
    seconds = settings.budget.seconds * (len(reference.names) + 1) + SHEET_SECONDS
    return replace(settings.budget, seconds=seconds)


def _graded_here(path: Path, reference: Reference, settings: Settings, memo: dict,
                 checker) -> tuple[Row, dict]:
    """In a student's child: the row, and the verdicts found on the way."""
    known = set(memo)
    row = grade_file(path, reference, settings, memo, checker, _sheet)
    return row, {key: v for key, v in memo.items() if key not in known}


def _graded_by(checker, students, found, reference: Reference, settings: Settings, jobs: int,
               memo: dict, rows: dict, tick) -> dict:
    """Grade the files ``found[i]`` of each index ``i`` of ``students`` in limited children
    whose answers ``checker`` checks, ``jobs`` at a time, filling ``rows`` (by index) as
    they finish; the :class:`~.sandbox.BudgetExceeded` of each student whose child died or
    ran out of time instead (by index)."""
    tasks = [(_graded_here, (found[i].path, reference, settings, memo, checker))
             for i in students]
    stopped = {}
    for task, result in run_many(tasks, jobs, student_budget(reference, settings)):
        index = students[task]
        if isinstance(result, BudgetExceeded):
            stopped[index] = result
        elif isinstance(result, DynsymError):
            rows[index] = _error_row(found[index].student, result)
        else:
            rows[index], verdicts = result
            memo.update(verdicts)
        tick()
    return stopped


def _error_row(student: str, error: DynsymError) -> Row:
    return Row(student, error="; ".join(d.message for d in error.diagnostics))


def _on_processes(found, reference: Reference, settings: Settings, jobs, rows: dict,
                  tick) -> None:
    """Grade the files of ``found`` in limited children, ``jobs`` at a time, filling
    ``rows`` (by index): each child checks its student's answers itself, each under its
    time limit (:func:`~.checker.check_timed`); a student whose child died or ran out of
    time is graded again with each answer in a child of its own (:func:`check_apart`)."""
    memo: dict = {}          # the children forked later inherit what earlier ones found
    jobs = jobs or os.cpu_count() or 1
    shared = (reference, settings, jobs, memo, rows, tick)
    stopped = _graded_by(check_timed, range(len(found)), found, *shared)
    stopped = _graded_by(check_apart, list(stopped), found, *shared)
    rows.update((i, _error_row(found[i].student, error)) for i, error in stopped.items())
    tick()


#: How long to wait for a Dask scheduler to answer.
CONNECT_SECONDS = 30

#: Memos of the Dask workers, one per grading run.
_DASK_MEMOS: dict[str, dict] = {}


def _grade_on_dask(student: str, data: bytes, shared, run: str, file: str) -> Row:
    reference, settings = shared
    return grade_submission(student, data, reference, settings,
                            _DASK_MEMOS.setdefault(run, {}), file=file)


def _on_dask(found, reference: Reference, settings: Settings, scheduler, rows: dict,
             tick) -> None:
    """Grade on a Dask cluster: the submissions travel as bytes, the reference is sent
    once to every worker."""
    try:
        from dask.distributed import Client
    except ImportError:
        raise DynsymError("grading on a Dask cluster needs dask: pip install "
                          "'dynsym[dask]'") from None
    try:
        client = Client(scheduler, timeout=CONNECT_SECONDS)
    except OSError as exc:
        raise DynsymError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
    with client:
        shared = client.scatter((reference, settings), broadcast=True)
        run = uuid.uuid4().hex
        pending = [client.submit(_grade_on_dask, student, data, shared, run, s.path.name,
                                 pure=False)
                   if isinstance(data, bytes) else data
                   for s in found for student, data in (_submission(s.path, settings.limits),)]
        for i, row in enumerate(pending):
            rows[i] = row if isinstance(row, Row) else row.result()
            tick()


def grade(problem, submissions, settings=None, jobs: int | None = None,
          pattern: str = "*.toml", scheduler=None, progress=None,
          data: bytes | None = None) -> Gradebook:
    """Grade every ``pattern`` file (in any case) of the folder ``submissions``; every
    other entry but hidden ones gets a row saying why it was not graded.

    Parameters
    ----------
    problem : path
        The problem file (its reference is derived once).
    submissions : path
        A folder with one answers file per student (the file's stem names the student).
    settings : path, optional
        The instructor's check file (default: next to the problem).
    jobs : int, optional
        Students graded at the same time on this machine (default: the number of CPUs).
    scheduler : str, optional
        The address of a Dask scheduler (``tcp://host:8786``) to grade on its cluster
        instead (needs the ``dask`` extra).
    progress : callable, optional
        Called with the fraction of the submissions graded so far, as students finish.
    data : bytes, optional
        The problem file's bytes when the caller has read them (standard input):
        ``problem`` then only names it.

    Returns
    -------
    Gradebook
        With ``status`` ``interrupted`` when Ctrl-C stopped the run (the rows not graded
        say so).

    Raises
    ------
    DynsymError
        The problem or the settings are unusable (students' files never raise), or the
        folder holds no ``pattern`` file to grade.
    NotADirectoryError
        ``submissions`` is not a folder.
    """
    folder = Path(submissions)
    if not folder.is_dir():
        raise NotADirectoryError(2, "not a folder of submissions", str(folder))
    entries = submissions_in(folder, pattern)
    found = [s for s in entries if s.refused is None]
    if not found:
        others = ", ".join(s.path.name for s in entries[:5]) + (
            ", ..." if len(entries) > 5 else "")
        raise SubmissionError(Diagnostic(
            f"{folder}: no answers file to grade ({len(entries)} other entries"
            + (f": {others})" if entries else ")"),
            expected=f"one {pattern} file per student"))
    reference, chosen = prepare(problem, settings, data)
    done: dict[int, Row] = {}

    def tick() -> None:
        if progress is not None:
            progress(len(done) / len(found))

    status = "complete"
    try:
        if scheduler is None:
            _on_processes(found, reference, chosen, jobs, done, tick)
        else:
            _on_dask(found, reference, chosen, scheduler, done, tick)
    except KeyboardInterrupt:
        status = INTERRUPTED
    graded = iter(done.get(i, Row(s.student, error=f"{NOT_GRADED}the run was interrupted"))
                  for i, s in enumerate(found))
    rows = tuple(s.row() if s.refused else next(graded) for s in entries)
    names = chosen.required or tuple(n for n in reference.names
                                     if any(r.report and any(v.name == n
                                                             for v in r.report.results)
                                            for r in rows))
    return Gradebook(rows, names, status)


def replace_file(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (a temporary file beside it, renamed), with
    the permissions a new file gets."""
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    mask = os.umask(0o022)
    os.umask(mask)
    try:
        os.fchmod(handle, 0o666 & ~mask)
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def write(book: Gradebook, folder) -> tuple[Path, Path]:
    """``gradebook.csv`` and ``grades.json`` in ``folder``, each replaced whole (a reader
    sees the old file or the new one, never a part)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    table, report = folder / "gradebook.csv", folder / "grades.json"
    replace_file(table, book.csv())
    replace_file(report, book.json() + "\n")
    return table, report
