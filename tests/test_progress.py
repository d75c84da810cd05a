"""Progress on standard error and interruption: ``dynsym.progress.Phases`` and the
commands that mark their phases (derive, latex, check)."""

from __future__ import annotations

import io
import time

import pytest

import dynsym
from dynsym import cli
from dynsym.progress import Phases

from .models import DOUBLE_PENDULUM


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_long_phase_is_shown_and_erased():
    stream = Terminal()
    phases = Phases(stream, after=0.0, interval=0.01)
    with phases.phase("deriving"):
        time.sleep(0.1)
    shown = stream.getvalue()
    assert "dynsym: deriving (0 s)" in shown
    assert shown.endswith("\r") and shown.rsplit("\r", 2)[-2].strip() == ""


def test_a_short_phase_or_no_terminal_shows_nothing():
    stream, pipe = Terminal(), io.StringIO()
    with Phases(stream, after=5.0).phase("deriving"):
        pass
    with Phases(pipe, after=0.0, interval=0.01).phase("deriving"):
        time.sleep(0.05)
    assert stream.getvalue() == pipe.getvalue() == ""


@pytest.fixture
def pendulum(tmp_path):
    path = tmp_path / "pendulum.dyn"
    path.write_text(DOUBLE_PENDULUM + "eom kane\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("command", [["derive", "--format", "json"], ["latex"]])
def test_progress_leaves_the_output_unchanged(pendulum, capsys, monkeypatch, command):
    argv = [command[0], str(pendulum), *command[1:]]
    assert cli.main(argv) == 0
    quiet = capsys.readouterr()
    terminal = Terminal()
    monkeypatch.setattr(cli, "Phases", lambda: Phases(terminal, after=0.0, interval=0.001))
    assert cli.main(argv) == 0
    shown = capsys.readouterr()
    assert shown.out == quiet.out
    assert "dynsym: deriving" in terminal.getvalue()


def test_ctrl_c_names_the_phase_in_one_line(pendulum, capsys, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(dynsym, "derive", interrupted)
    assert cli.main(["derive", str(pendulum)]) == cli.EXIT_INTERRUPTED == 130
    err = capsys.readouterr().err
    assert err.startswith("dynsym: interrupted while deriving (after ")
    assert err.count("\n") == 1 and "Traceback" not in err
