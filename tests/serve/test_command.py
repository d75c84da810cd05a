"""``dynsym serve`` on the command line (the server itself runs in test_browser and
test_load)."""

from __future__ import annotations

import pytest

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


def _serve_args(*options):
    import argparse
    from dynsym.serve.command import add_serve
    parser = argparse.ArgumentParser(prog="dynsym")
    add_serve(parser.add_subparsers(dest="command").add_parser("serve"))
    return parser.parse_args(["serve", "problems", *options])


def test_the_request_limits_are_options(capsys):
    from dynsym.serve.command import request_limits
    from dynsym.serve.guard import RequestLimits
    limits = request_limits(_serve_args("--check-burst", "2", "--checks-per-second", "0.01",
                                        "--login-burst", "3", "--body-bytes", "1000"))
    assert limits == RequestLimits(check_burst=2, checks_per_second=0.01, login_burst=3,
                                   body_bytes=1000)
    assert request_limits(_serve_args()) == RequestLimits()


@pytest.mark.parametrize("option, value, expected", [
    ("--check-burst", "0", "a positive whole number, got '0'"),
    ("--check-burst", "2.5", "a positive whole number, got '2.5'"),
    ("--previews-per-second", "-1", "a positive number, got '-1'"),
    ("--logins-per-second", "nan", "a positive number, got 'nan'"),
    ("--body-bytes", "many", "a positive whole number, got 'many'")])
def test_a_limit_that_is_not_a_positive_number_is_a_usage_error(option, value, expected,
                                                                 tmp_path, capsys):
    with pytest.raises(SystemExit) as info:
        main(["serve", str(tmp_path), option, value])
    assert info.value.code == 2
    assert f"dynsym serve: error: argument {option}: expected {expected}" in \
        capsys.readouterr().err


def test_the_check_limit_from_the_command_line_applies(problems, tmp_path, monkeypatch,
                                                      capsys):
    """``dynsym serve --check-burst 2 --checks-per-second 0.01``: the server it starts (its
    application taken from uvicorn.run) refuses a student's third check at once (429,
    retry after 100 s), not another student's."""
    import uvicorn
    from .conftest import client_of
    started = {}
    monkeypatch.setattr(uvicorn, "run", lambda app, **settings: started.update(app=app))
    db = f"sqlite:///{tmp_path / 'class.sqlite'}"
    assert main(["serve", str(problems), "--db", db, "--check-burst", "2",
                 "--checks-per-second", "0.01"]) == 0
    store = Store(db)
    ada, bob = store.issue("ada"), store.issue("bob")
    body = {"problem": "slotted", "answers": {"sdot": "6"}}
    with client_of(started["app"]) as client:
        codes = [client.post("/api/check", json=body,
                             headers={"Authorization": f"Bearer {ada}"}) for _ in range(3)]
        assert [c.status_code for c in codes] == [200, 200, 429]
        assert codes[-1].headers["retry-after"] == "100"
        assert client.post("/api/check", json=body,
                           headers={"Authorization": f"Bearer {bob}"}).status_code == 200
