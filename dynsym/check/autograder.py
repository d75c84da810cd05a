"""A Gradescope autograder bundle for one problem (``dynsym autograder PROBLEM -o DIR``).

The bundle holds ``setup.sh`` (installs Python and this copy of dynsym: its sources are in
the bundle, so the image needs no network beyond Debian's and PyPI's mirrors),
``run_autograder`` (grades the answers file the student uploaded to
``/autograder/submission`` and writes ``/autograder/results/results.json``), the problem
file and its instructor settings. Zip the folder's contents to upload it
(``cd DIR && zip -r ../autograder.zip .``). ``run_autograder`` honours
``AUTOGRADER_ROOT`` (default ``/autograder``) and ``DYNSYM`` (default ``dynsym``), so it
can be tried out of Gradescope.

Examples
--------
>>> import pathlib, tempfile
>>> out = pathlib.Path(tempfile.mkdtemp()) / "bundle"
>>> sorted(p.name for p in write_bundle("problems/ch1/ex1_06_slotted_guide.dyn", out).iterdir())
['dynsym-src', 'problem.dyn', 'run_autograder', 'setup.sh']
"""

from __future__ import annotations

import shutil
import tomllib
from pathlib import Path

from ..streams import is_stdio, read_bytes
from ..version import __version__
from .settings import settings_path

PACKAGE = Path(__file__).resolve().parents[1]
#: The project file beside the package, when dynsym runs from its source tree (its
#: requirements are the bundle's).
PROJECT = PACKAGE.parent / "pyproject.toml"

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once when it builds the autograder's image.
set -euo pipefail
apt-get update -q
apt-get install -y -q --no-install-recommends python3 python3-pip python3-venv
python3 -m venv /opt/dynsym
/opt/dynsym/bin/pip install --quiet /autograder/source/dynsym-src
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for each submission: the student's answers file (TOML) is in
# $AUTOGRADER_ROOT/submission; the results go to $AUTOGRADER_ROOT/results/results.json.
set -uo pipefail
root="${AUTOGRADER_ROOT:-/autograder}"
dynsym="${DYNSYM:-/opt/dynsym/bin/dynsym}"
source="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$root/results"
$dynsym grade "$source/problem.dyn" "$root/submission" --format gradescope \\
    -o "$root/results" $SETTINGS
"""


def _requirements() -> list[str]:
    """dynsym's runtime requirements: its project file's, else the installed package's."""
    if PROJECT.is_file():
        return tomllib.loads(PROJECT.read_text(encoding="utf-8"))["project"]["dependencies"]
    from importlib import metadata
    return [r for r in metadata.requires("dynsym") or () if "extra ==" not in r]


def _project() -> str:
    """A project file for the bundle's copy of the package (its code and data files
    only, none of the source tree's other folders)."""
    listed = ", ".join(f'"{r}"' for r in _requirements())
    return (f'[build-system]\nrequires = ["setuptools>=68"]\nbuild-backend = '
            f'"setuptools.build_meta"\n\n[project]\nname = "dynsym"\nversion = '
            f'"{__version__}"\ndependencies = [{listed}]\n\n'
            f'[project.scripts]\ndynsym = "dynsym.cli:run"\n\n'
            f'[tool.setuptools.packages.find]\ninclude = ["dynsym*"]\n\n'
            f'[tool.setuptools.package-data]\n"*" = ["*.lark", "*.c", "py.typed", '
            f'"templates/*", "static/*", "static/katex/*", "static/katex/contrib/*", '
            f'"static/katex/fonts/*"]\n')


def write_bundle(problem, folder) -> Path:
    """Write the autograder bundle of ``problem`` (and its ``.check.toml``, if any) into
    ``folder``; return the folder. ``problem`` ``-`` is read from standard input (no
    settings file beside it)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "problem.dyn").write_bytes(read_bytes(problem))
    settings = None if is_stdio(problem) else settings_path(problem)
    flag = ""
    if settings is not None and settings.is_file():
        shutil.copyfile(settings, folder / "problem.check.toml")
        flag = '--settings "$source/problem.check.toml"'
    source = folder / "dynsym-src"
    if source.exists():
        shutil.rmtree(source)
    shutil.copytree(PACKAGE, source / "dynsym",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "*.so"))
    (source / "pyproject.toml").write_text(_project(), encoding="utf-8")
    for name, text in (("setup.sh", SETUP), ("run_autograder", RUN.replace("$SETTINGS", flag))):
        (folder / name).write_text(text, encoding="utf-8")
        (folder / name).chmod(0o755)
    return folder
