"""Each statement's form (dynsym.dsl.statements) is the one docs/dsl.md's table gives, and a
syntax error inside a statement shows it."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import dynsym
from dynsym.dsl.statements import FORMS
from dynsym.errors import DslSyntaxError

DOCS = Path(__file__).resolve().parents[2] / "docs" / "dsl.md"


def _table() -> dict:
    """``{keyword: form}`` of the table of every statement: its rows' first two columns."""
    rows = re.findall(r"^\| `(\w+)` \| `([^`]+)`", DOCS.read_text(encoding="utf-8"), re.M)
    return dict(rows)


def test_the_forms_are_the_documented_ones():
    assert _table() == FORMS


@pytest.mark.parametrize("line, form", [
    ("particle P: m", FORMS["particle"]),
    ("spring O P: k", FORMS["spring"]),
    ("rolls D on N", FORMS["rolls"]),
])
def test_a_syntax_error_shows_the_statements_form(line, form):
    with pytest.raises(DslSyntaxError) as info:
        dynsym.parse(f"constants m, k\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                     f"{line}\n")
    diagnostic = info.value.diagnostics[0]
    assert diagnostic.span.line == 6
    assert diagnostic.hint == f"the statement's form: {form}"


def test_an_expression_error_keeps_its_own_hint():
    with pytest.raises(DslSyntaxError) as info:
        dynsym.parse("constants m, k\ncoordinates x\nframe N\npoint O\npoint P = O + 2 x*N.x\n")
    assert "operator is missing" in info.value.diagnostics[0].hint
