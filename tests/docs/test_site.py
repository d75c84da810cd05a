"""The documentation site builds with warnings as errors (issue 15, item 1), from a copy of
``docs/`` into a temporary folder, with the chapter notebooks the suite executes anyway
(``tests/test_notebooks.py``) put in the place of the unexecuted ones, so that nothing is
executed twice; the pages built are then read back."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

from dynsym import bundled

from ..test_notebooks import NOTEBOOKS, executed

pytest.importorskip("sphinx")
pytest.importorskip("myst_nb")
pytest.importorskip("numpydoc")

#: The notebooks are executed once per worker: these tests and the documentation site's
#: (built from the executed notebooks) share one (pyproject's ``--dist loadgroup``).
pytestmark = pytest.mark.xdist_group("notebooks")

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Build the site; the folder of its HTML pages."""
    work = tmp_path_factory.mktemp("site")
    source = work / "src" / "docs"
    shutil.copytree(ROOT / "docs", source, symlinks=False,
                    ignore=shutil.ignore_patterns("_build"))
    for name in ("CHANGELOG.md", "CONTRIBUTING.md"):
        shutil.copy(ROOT / name, work / "src" / name)
    (source / "notebooks").mkdir(exist_ok=True)
    for path in NOTEBOOKS:
        nbformat.write(executed(path.name), source / "notebooks" / path.name)
    out = work / "html"
    env = {**os.environ, "DYNSYM_DOCS_EXECUTE": "off",
           "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))}
    run = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b",
                          "html", str(source), str(out)], capture_output=True, text=True,
                         env=env, timeout=600)
    assert run.returncode == 0, run.stderr
    return out


def page(site: Path, name: str) -> str:
    return (site / f"{name}.html").read_text(encoding="utf-8")


def test_every_page_is_built(site):
    sources = {p.stem for p in (ROOT / "docs").glob("*.md")}
    assert sources <= {p.stem for p in site.glob("*.html")}
    assert {"getting-started", "tutorial", "dsl", "cli", "api", "gallery"} <= sources


def test_the_notebooks_are_pages_with_their_results_and_figures(site):
    for path in NOTEBOOKS:
        html = page(site, f"notebooks/{path.stem}")
        assert "\\dot{" in html, path.name                 # results shown as LaTeX
    figures = sum(page(site, f"notebooks/{p.stem}").count("<img") for p in NOTEBOOKS)
    assert figures >= 5


def test_the_references_come_from_the_code(site):
    cli = page(site, "cli")
    for command in ("derive", "simulate", "examples", "completion", "grade"):
        assert f"usage: dynsym {command}" in cli
    api = page(site, "api")
    assert all(re.search(rf'id="dynsym\.[\w.]*{name}"', api)
               for name in ("parse", "derive", "simulate", "Trajectory", "init_printing"))
    gallery = re.sub(r"<[^>]+>", "", page(site, "gallery"))        # the text shown
    assert all(f"dynsym examples {e.name} -o ." in gallery for e in bundled.examples())


def test_result_blocks_are_not_wrapped_in_split(site):
    """An ``align*`` shown by a notebook is set as it is (``split`` cannot hold it)."""
    pages = [page(site, f"notebooks/{p.stem}") for p in NOTEBOOKS]
    assert any("\\begin{align*}" in html for html in pages)
    assert not any("\\begin{split}\\begin{align" in html for html in pages)


def test_the_math_is_set_by_the_katex_the_site_carries(site):
    """Scripts and style sheets come from the site itself (math renders without a
    network), KaTeX's script of the version of its style sheet and fonts."""
    remote = re.compile(r'<(?:script|link)\b[^>]*(?:src|href)="(?:https?:)?//', re.I)
    for path in site.rglob("*.html"):
        assert not remote.search(path.read_text(encoding="utf-8")), path.name
    assert "katex.min.js" in page(site, "tutorial")
    shipped = ROOT / "dynsym" / "serve" / "static" / "katex"
    for name in ("katex.min.js", "katex.min.css"):
        assert (site / "_static" / name).read_bytes() == (shipped / name).read_bytes()
    assert (site / "_static" / "fonts").is_dir()
