"""The worked examples shipped with dynsym: the course notes' problems as DSL files.

They are the ``problems/`` folder of the source tree, installed as the package data
``dynsym/problems`` (``pyproject.toml`` maps one to the other, so the files are kept
once). ``dynsym examples`` lists them and copies them out.

Examples
--------
>>> names = [example.name for example in examples()]
>>> "rolling_disc" in names, "ch1/ex1_06_slotted_guide" in names
(True, True)
>>> disc = find("rolling_disc")
>>> disc.title
'A thin uniform disc rolling without slip on horizontal ground (N.z up)'
>>> find("ex1_06_slotted_guide").name          # a bare file name is enough
'ch1/ex1_06_slotted_guide'
"""

from __future__ import annotations

import difflib
import shutil
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from .errors import Diagnostic, DynsymError
from .output.statement import statement

SUFFIX = ".dyn"


def folder() -> Path:
    """Where the examples are: inside the installed package, else the source tree's
    ``problems/`` (a checkout on ``PYTHONPATH``, or an editable install)."""
    installed = Path(__file__).parent / "problems"
    return installed if installed.is_dir() else Path(__file__).parents[1] / "problems"


@dataclass(frozen=True)
class Example:
    """One bundled problem file: ``name`` is its path under the examples folder without
    the suffix (``ch2/ex2_05_...``)."""

    name: str
    path: Path

    @cached_property
    def title(self) -> str:
        """The first sentence of the file's leading comments."""
        return statement(self.path.read_text(encoding="utf-8"))[0]


def examples() -> tuple[Example, ...]:
    """Every bundled example, sorted by name."""
    root = folder()
    return tuple(Example(path.relative_to(root).with_suffix("").as_posix(), path)
                 for path in sorted(root.rglob(f"*{SUFFIX}")))


def find(name: str) -> Example:
    """The example called ``name``: its full name, or its file name when that is unique
    (with or without ``.dyn``).

    Raises
    ------
    DynsymError
        No example (or several) has that name; the message lists the closest names, then
        the examples whose name or title holds it (``pendulum``).
    """
    name = name.removesuffix(SUFFIX)
    every = examples()
    matches = [e for e in every if e.name == name] or [
        e for e in every if e.name.rsplit("/", 1)[-1] == name]
    if len(matches) == 1:
        return matches[0]
    names = [e.name for e in every]
    word = name.lower()
    holding = [e.name for e in every if word in e.name.lower() or word in e.title.lower()]
    full = {**{n.rsplit("/", 1)[-1]: n for n in names}, **{n: n for n in names}}
    close = [e.name for e in matches] or list(dict.fromkeys([full[n] for n in (
        difflib.get_close_matches(name, list(full), n=5, cutoff=0.5))] + holding))
    raise DynsymError(Diagnostic(
        f"no bundled example is called {name!r}" if not matches
        else f"{name!r} names several bundled examples",
        expected=("one of " + ", ".join(close)) if close
        else "a name listed by 'dynsym examples'"))


def copy(chosen, destination) -> list[Path]:
    """Copy the examples ``chosen`` into the folder ``destination`` (created if need be),
    each under its name (``ch1/...``); return the paths written."""
    written = []
    for example in chosen:
        target = Path(destination) / f"{example.name}{SUFFIX}"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(example.path, target)
        written.append(target)
    return written
