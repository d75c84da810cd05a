"""``dynsym serve`` on the command line (the server itself runs in test_browser and
test_load)."""

from __future__ import annotations

from dynsym.cli import main
from dynsym.serve.store import Store


def test_issue_tokens_writes_the_roster_tokens_and_prints_the_instructors(tmp_path, problems,
                                                                         capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("student\nada\n")
    db = f"sqlite:///{tmp_path / 'class.sqlite'}"
    assert main(["serve", str(problems), "--db", db, "--issue-tokens", str(roster)]) == 0
    out = capsys.readouterr().out
    assert "issued 1 student tokens" in out
    assert Store(db).account(out.split("instructor token: ")[1].strip()).role == "instructor"


def test_unusable_arguments_are_messages_not_tracebacks(tmp_path, capsys):
    assert main(["serve", str(tmp_path / "nowhere"), "--open"]) == 2
    assert "not a folder of problems" in capsys.readouterr().err
    assert main(["serve", str(tmp_path), "--db", "mysql+nosuchdriver://x/y"]) == 2
    assert "cannot open the database" in capsys.readouterr().err
    roster = tmp_path / "roster.csv"
    roster.write_text("name\nada\n")
    assert main(["serve", str(tmp_path), "--issue-tokens", str(roster)]) == 2
    assert "roster.csv:1:1: error: the roster has no 'student' column" in \
        capsys.readouterr().err


def test_the_tokens_go_where_output_says(tmp_path, problems, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("student\nada\n")
    db = f"sqlite:///{tmp_path / 'class.sqlite'}"
    assert main(["serve", str(problems), "--db", db, "--issue-tokens", str(roster),
                 "-o", "-"]) == 0
    printed = capsys.readouterr()
    token = printed.out.splitlines()[1].split(",")[1]
    assert Store(db).account(token).student == "ada" and "instructor token" in printed.err
    assert not (tmp_path / "roster.tokens.csv").exists()
    assert main(["serve", str(problems), "--db", db, "-o", "x.csv"]) == 2
    assert "-o/--output is where --issue-tokens writes" in capsys.readouterr().err
