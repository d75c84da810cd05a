"""Every example of the documentation runs (issue 15, item 1), page by page in a folder of
its own, in the order of the page:

- a ``{code-block} dyn`` with a ``:caption: NAME`` is written to ``NAME`` (and so is one
  in TOML), for the commands after it;
- every ``dyn`` block is a complete model: it parses and derives;
- a ``console`` block's ``$ dynsym ...`` lines are run, and what each prints is compared
  with the lines shown below it (``...`` stands for lines left out);
- a ``python`` block is executed (the page's blocks share one namespace).
"""

from __future__ import annotations

import contextlib
import io
import re
import shlex
from pathlib import Path

import pytest

import dynsym
from dynsym.cli import main

DOCS = Path(__file__).resolve().parents[2] / "docs"
PAGES = sorted(p for p in DOCS.glob("*.md"))

#: A fenced block: ``lang`` (or ``{code-block} lang``), its options and its body.
FENCE = re.compile(r"^```(\{code-block\} )?(\w+)[^\n]*\n(.*?)^```$", re.S | re.M)


def blocks(text: str):
    """``(language, caption, body)`` of each fenced block of a page."""
    for match in FENCE.finditer(text):
        body = match.group(3)
        caption = None
        if match.group(1):
            options = re.match(r"((?::\w+:[^\n]*\n)*)\n?", body)
            caption = re.search(r":caption: (\S+)", options.group(1))
            caption = caption and caption.group(1)
            body = body[options.end():]
        yield match.group(2), caption, body


def expected_pattern(lines: list[str]) -> re.Pattern:
    """The output ``lines`` shown, ``...`` matching any run of lines."""
    parts = [r"(?:.*\n)*?" if line == "..." else re.escape(line) + r"\n" for line in lines]
    return re.compile("".join(parts) + ("" if lines and lines[-1] == "..." else r"\Z"))


def commands(body: str):
    """``(argv, shown output lines)`` of each ``$ dynsym ...`` of a console block."""
    runs = []
    for line in body.splitlines():
        if line.startswith("$ "):
            runs.append((shlex.split(line[2:]), []))
        elif runs:
            runs[-1][1].append(line)
    return runs


def run_console(argv: list[str], shown: list[str]) -> None:
    assert argv[0] == "dynsym", argv
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv[1:])
    assert status == 0, (argv, err.getvalue())
    printed = out.getvalue()
    assert expected_pattern(shown).match(printed), \
        f"{' '.join(argv)} printed:\n{printed}\nthe page shows:\n" + "\n".join(shown)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_the_examples_of_the_page_run(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / ".cache"))
    namespace: dict = {}
    for language, caption, body in blocks(page.read_text(encoding="utf-8")):
        if caption:
            (tmp_path / caption).write_text(body, encoding="utf-8")
        if language == "dyn":
            dynsym.derive(dynsym.parse(body, caption or f"<{page.name}>"))
        elif language == "console":
            for argv, shown in commands(body):
                run_console(argv, shown)
        elif language == "python":
            exec(compile(body, f"<{page.name}>", "exec"), namespace)


def test_the_dsl_tour_gives_the_five_terms():
    """The tour of the DSL reference (formerly the README's) asks for ``v`` in ``B`` and the
    five-term acceleration."""
    tour = next(body for language, _, body in blocks((DOCS / "dsl.md").read_text())
                if language == "dyn" and "frame N" in body)
    results = dynsym.derive(dynsym.parse(tour))
    assert results["v"].frame == "B"
    assert [t.name for t in results[2].terms] == [
        "transport", "euler", "centripetal", "relative", "coriolis"]


def test_the_runner_sees_a_wrong_output():
    argv, shown = commands("$ dynsym examples rolling_disc\n# A thin disc\n...\n")[0]
    with pytest.raises(AssertionError, match="printed"):
        run_console(argv, shown)
    run_console(argv, ["# A thin uniform disc rolling without slip on horizontal ground "
                       "(N.z up).", "..."])
    assert not expected_pattern(["a", "b"]).match("a\nb\nc\n")
    assert expected_pattern(["a", "...", "c"]).match("a\nb\nc\n")


def test_the_dsl_reference_lists_every_statement_of_the_grammar():
    """Every statement the grammar knows (the keyword of each ``*_decl``/``*_stmt`` rule)
    has its row in the DSL reference's table (issue 15: the reference covers every
    statement)."""
    grammar = (Path(dynsym.__file__).parent / "dsl" / "grammar.lark").read_text()
    keywords = set(re.findall(r'^\w+_(?:decl|stmt): "(\w+)"', grammar, re.M))
    assert len(keywords) > 20
    table = (DOCS / "dsl.md").read_text().split("## Every statement", 1)[1]
    listed = set(re.findall(r"^\| `(\w+)` \|", table, re.M))
    assert keywords <= listed, sorted(keywords - listed)
