"""Tokens for a roster."""

from __future__ import annotations

import csv
import stat

import pytest

from dynsym.serve.store import Store
from dynsym.serve.tokens import RosterError, issue_tokens


def test_each_student_gets_a_working_token_in_a_private_file(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("student,name\nada,Ada\n bob ,Bob\n")
    store = Store("sqlite://")
    issued = issue_tokens(store, roster)
    rows = list(csv.DictReader(issued.path.open()))
    assert [(r["student"], r["name"]) for r in rows] == [("ada", "Ada"), ("bob", "Bob")]
    assert [store.account(r["token"]).student for r in rows] == ["ada", "bob"]
    assert stat.S_IMODE(issued.path.stat().st_mode) == 0o600
    again = issue_tokens(store, roster)                    # the old tokens stop working
    assert store.account(rows[0]["token"]) is None and store.account(issued.instructor) is None
    assert store.account(again.instructor).role == "instructor"


def test_a_bad_roster_reports_every_problem_at_its_line(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("student\nada\n\"\"\nada\n")
    with pytest.raises(RosterError) as error:
        issue_tokens(Store("sqlite://"), roster)
    assert [d.span.line for d in error.value.diagnostics] == [3, 4]
    assert "listed twice (first at line 2)" in str(error.value)
    roster.write_text("name\nada\n")
    with pytest.raises(RosterError, match="roster.csv:1:1: error: the roster has no 'student'"):
        issue_tokens(Store("sqlite://"), roster)
