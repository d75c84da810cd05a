"""The README's commands and its short example stay true (the rest of the former README,
the DSL reference, is in docs/, whose examples tests/docs/test_examples.py runs)."""

import contextlib
import io
import re
from pathlib import Path

import dynsym
from dynsym.cli import main

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _blocks():
    return re.findall(r"```(\w*)\n(.*?)```", README, flags=re.S)


def test_first_lines_are_the_two_commands():
    lang, body = _blocks()[0]
    commands = body.strip().splitlines()
    assert lang == "bash" and len(commands) == 2
    assert commands[0].startswith("pip install . && dynsym ")
    assert commands[1] == 'pip install ".[test]" && pytest'
    example = commands[0].split("dynsym derive ", 1)[1]
    assert (ROOT / example).is_file()


def test_the_short_example_prints_what_the_readme_shows(tmp_path, monkeypatch):
    model = next(body for lang, body in _blocks() if lang == "dyn")
    console = next(body for lang, body in _blocks() if lang == "console")
    shown = console.split("$ dynsym derive pendulum.dyn\n", 1)[1].split("$ ", 1)[0]
    monkeypatch.chdir(tmp_path)
    (tmp_path / "pendulum.dyn").write_text(model, encoding="utf-8")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["derive", "pendulum.dyn"]) == 0
    assert out.getvalue() == shown
    assert dynsym.derive(dynsym.parse(model)).eom is not None


def test_the_links_lead_to_files():
    targets = re.findall(r"\]\(([^)#]+)\)", README)
    assert len(targets) >= 10
    missing = [t for t in targets if not (ROOT / t).exists()]
    assert not missing, missing


def test_the_readme_is_short():
    """What it is for -- the two commands, a short example, links -- the reference being
    in docs/ (issue 15: the former README was 427 lines without a table of contents)."""
    assert len(README.splitlines()) <= 100
