"""The problems of a folder, each derived once, when first asked for.

A problem's name is its file's path under the folder without ``.dyn``, with ``/`` between
folders (``ch1/ex1_06_slotted_guide``). Hidden files and folders, and symbolic links, are
left out. The page shows the statement (the file's leading comments, without the
instructor's, :func:`~dynsym.output.statement.statement`) and one input per result that
counts.

Examples
--------
>>> problems = Catalogue("problems/ch1")
>>> "ex1_06_slotted_guide" in problems.names
True
>>> problems.title("ex1_06_slotted_guide")
'Example 1.6 -- Slotted guide'
>>> problem = problems.get("ex1_06_slotted_guide")
>>> problem.title
'Example 1.6 -- Slotted guide'
>>> [(f.name, f.kind) for f in problem.finds]
[('v', 'vector'), ('a', 'vector'), ('sdot', 'scalar'), ('a_n', 'scalar')]
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path

from ..check.checker import prepare
from ..check.reference import Reference
from ..check.settings import Settings
from ..errors import DynsymError
from ..output.result_latex import query, via_latex
from ..output.statement import statement


class UnknownProblem(DynsymError, LookupError):
    """No problem of the folder has this name."""


@dataclass(frozen=True)
class Find:
    """One input of a problem's page: the result's name, what it asks (LaTeX), the kind
    of answer expected in words, and the kind (``vector``, ``scalar``, ...)."""

    name: str
    query: str
    expected: str
    kind: str


@dataclass(frozen=True)
class Problem:
    """A problem ready to check: its statement, reference and instructor settings."""

    name: str
    title: str
    paragraphs: tuple[str, ...]
    reference: Reference
    settings: Settings

    @property
    def finds(self) -> tuple[Find, ...]:
        counted = set(self.settings.counted(self.reference.counted))
        return tuple(Find(t.name, query(t.query) + via_latex(t) if t.kind != "equation"
                          else rf"\text{{{t.query}}}", t.description, t.kind)
                     for t in self.reference.targets if t.name in counted)


def problem_files(folder) -> dict[str, Path]:
    """Every problem file under ``folder`` by name, sorted.

    Examples
    --------
    >>> list(problem_files("problems"))[:2]
    ['appendix/appendix_inertia_transfer', 'benchmark_bicycle']
    """
    root = Path(folder)
    found = {}
    for path in sorted(root.rglob("*.dyn")):
        relative = path.relative_to(root)
        if any(part.startswith(".") for part in relative.parts) or path.is_symlink():
            continue
        found[relative.with_suffix("").as_posix()] = path
    return found


class Catalogue:
    """The problems of ``folder``; each is derived the first time it is asked for (one
    thread derives it, others asking meanwhile wait), its error kept if it has one."""

    def __init__(self, folder):
        self.folder = Path(folder)
        if not self.folder.is_dir():
            raise NotADirectoryError(2, "not a folder of problems", str(folder))
        self.files = problem_files(self.folder)
        self._ready: dict[str, Problem | DynsymError] = {}
        self._titles: dict[str, str] = {}
        self._locks = {name: threading.Lock() for name in self.files}

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.files)

    def title(self, name: str) -> str:
        """The title of the problem ``name`` (the first sentence of its statement), read
        without deriving it; an unreadable file's name."""
        if name not in self._titles:
            try:
                text = self.files[name].read_text(encoding="utf-8")
                self._titles[name] = statement(text)[0]
            except (OSError, UnicodeDecodeError):
                self._titles[name] = name
        return self._titles[name]

    def get(self, name: str) -> Problem:
        """The problem ``name``, derived now if it was not yet.

        Raises
        ------
        UnknownProblem
            No such problem.
        DynsymError
            The problem file is unusable (the instructor's error, with its place).
        """
        if name not in self.files:
            raise UnknownProblem(f"there is no problem named '{name}'")
        with self._locks[name]:
            if name not in self._ready:
                self._ready[name] = self._load(name)
        found = self._ready[name]
        if isinstance(found, DynsymError):
            raise found
        return found

    def _load(self, name: str) -> Problem | DynsymError:
        path = self.files[name]
        try:
            reference, settings = prepare(path)
        except DynsymError as exc:
            return exc
        title, paragraphs = statement(path.read_text(encoding="utf-8"))
        return Problem(name, title, tuple(paragraphs), reference, settings)
