"""Grade a whole class: one answers file per student, checked in parallel processes.

The reference is derived once, in the parent; the worker processes are forked from it and
so share it without deriving or pickling it again. Every submission is read and checked on
its own, in a limited child of its own (:func:`~.checker.check_in_child`: each answer under
the time limit; a child that dies is replaced by one per answer): a broken or hostile file
gives an error in its own row and nothing else.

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
import io
import json
import multiprocessing
import uuid
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from ..errors import DynsymError
from .answers import decode, parse_answers, read_bounded
from .checker import check_in_child, prepare
from .reference import Reference
from .settings import Settings
from .verdict import Report

#: What a worker process grades against (set once, in each worker, when it starts).
_WORKER: dict = {}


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

    def to_dict(self) -> dict:
        out = {"student": self.student, "score": self.score}
        if self.report is not None:
            out["results"] = self.report.to_dict()["results"]
            out["unanswered"] = list(self.report.unanswered)
        if self.error is not None:
            out["error"] = self.error
        return out


@dataclass(frozen=True)
class Gradebook:
    """Every student's row, sorted by name, and the names of the graded results."""

    rows: tuple[Row, ...]
    names: tuple[str, ...]

    def csv(self) -> str:
        """``student,score,<each result>,unanswered,error``: ``unanswered`` lists the
        results without an answer (scored 0), separated by spaces."""
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["student", "score", *self.names, "unanswered", "error"])
        for row in self.rows:
            scores = {v.name: v.score for v in row.report.results} if row.report else {}
            missing = " ".join(row.report.unanswered) if row.report else ""
            writer.writerow([row.student, row.score, *(scores.get(n, "") for n in self.names),
                             missing, row.error or ""])
        return out.getvalue()

    def to_dict(self) -> dict:
        scores = [r.score for r in self.rows]
        return {"students": [r.to_dict() for r in self.rows],
                "summary": {"students": len(self.rows),
                            "mean": round(sum(scores) / len(scores), 6) if scores else 0.0,
                            "unusable": sum(r.error is not None for r in self.rows)}}

    def json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)


def _start_worker(reference: Reference, settings: Settings) -> None:
    _WORKER.update(reference=reference, settings=settings, memo={})


def grade_submission(student: str, data: bytes, reference: Reference, settings: Settings,
                     memo: dict | None = None) -> Row:
    """One student's row from the bytes of their answers file; nothing the file contains
    escapes it. ``memo`` keeps verdicts between files (an answer written alike by many
    students is checked once)."""
    try:
        sheet = parse_answers(decode(data, student), student, settings.limits)
        return Row(student, check_in_child(reference, sheet, settings, memo))
    except DynsymError as exc:
        return Row(student, error="; ".join(d.message for d in exc.diagnostics))
    except (RecursionError, MemoryError, ValueError) as exc:
        return Row(student, error=f"unreadable submission: {type(exc).__name__}: {exc}"[:500])


def _submission(path, limits) -> tuple[str, bytes | Row]:
    """The student (the file's stem) and the file's bytes, or their row if unreadable."""
    student = Path(path).stem
    try:
        return student, read_bounded(path, limits)
    except (OSError, DynsymError) as exc:
        return student, Row(student, error=f"unreadable submission: {exc}"[:500])


def grade_file(path, reference: Reference, settings: Settings,
               memo: dict | None = None) -> Row:
    """:func:`grade_submission` of the file at ``path`` (the student is its stem)."""
    student, data = _submission(path, settings.limits)
    if isinstance(data, Row):
        return data
    return grade_submission(student, data, reference, settings, memo)


def _grade_in_worker(path: Path) -> Row:
    return grade_file(path, _WORKER["reference"], _WORKER["settings"], _WORKER["memo"])


def _on_processes(files, reference: Reference, settings: Settings, jobs) -> tuple[Row, ...]:
    context = multiprocessing.get_context("fork")      # workers share the reference
    with ProcessPoolExecutor(max_workers=jobs, mp_context=context,
                             initializer=_start_worker,
                             initargs=(reference, settings)) as pool:
        return tuple(pool.map(_grade_in_worker, files))


#: How long to wait for a Dask scheduler to answer.
CONNECT_SECONDS = 30

#: Memos of the Dask workers, one per grading run.
_DASK_MEMOS: dict[str, dict] = {}


def _grade_on_dask(student: str, data: bytes, shared, run: str) -> Row:
    reference, settings = shared
    return grade_submission(student, data, reference, settings,
                            _DASK_MEMOS.setdefault(run, {}))


def _on_dask(files, reference: Reference, settings: Settings, scheduler) -> tuple[Row, ...]:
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
        pending = [client.submit(_grade_on_dask, student, data, shared, run, pure=False)
                   if isinstance(data, bytes) else data
                   for student, data in (_submission(p, settings.limits) for p in files)]
        return tuple(p if isinstance(p, Row) else p.result() for p in pending)


def grade(problem, submissions, settings=None, jobs: int | None = None,
          pattern: str = "*.toml", scheduler=None) -> Gradebook:
    """Grade every ``pattern`` file of the folder ``submissions``.

    Parameters
    ----------
    problem : path
        The problem file (its reference is derived once).
    submissions : path
        A folder with one answers file per student (the file's stem names the student).
    settings : path, optional
        The instructor's check file (default: next to the problem).
    jobs : int, optional
        Worker processes on this machine (default: the number of CPUs).
    scheduler : str, optional
        The address of a Dask scheduler (``tcp://host:8786``) to grade on its cluster
        instead (needs the ``dask`` extra).

    Raises
    ------
    DynsymError
        The problem or the settings are unusable (students' files never raise).
    NotADirectoryError
        ``submissions`` is not a folder.
    """
    folder = Path(submissions)
    if not folder.is_dir():
        raise NotADirectoryError(2, "not a folder of submissions", str(folder))
    reference, chosen = prepare(problem, settings)
    files = sorted(folder.glob(pattern))
    if scheduler is None:
        rows = _on_processes(files, reference, chosen, jobs)
    else:
        rows = _on_dask(files, reference, chosen, scheduler)
    names = chosen.required or tuple(n for n in reference.names
                                     if any(r.report and any(v.name == n
                                                             for v in r.report.results)
                                            for r in rows))
    return Gradebook(rows, names)


def write(book: Gradebook, folder) -> tuple[Path, Path]:
    """``gradebook.csv`` and ``grades.json`` in ``folder``."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    table, report = folder / "gradebook.csv", folder / "grades.json"
    table.write_text(book.csv(), encoding="utf-8")
    report.write_text(book.json() + "\n", encoding="utf-8")
    return table, report
