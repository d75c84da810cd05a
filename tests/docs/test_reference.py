"""The DSL reference is complete (issue 15, item 1: "every statement and query"): each
function of the query table is named on a page of the documentation, starting a line of
an example or a span in backticks, or called (the statements have their table in the DSL
reference: ``tests/docs/test_examples.py``)."""

from __future__ import annotations

import re
from pathlib import Path

from dynsym.queries.functions import FUNCTIONS

ROOT = Path(__file__).resolve().parents[2]
PAGES = "\n".join(p.read_text(encoding="utf-8") for p in (ROOT / "docs").glob("*.md"))


def named(word: str, text: str) -> bool:
    """``word`` starts a line or a span in backticks, or is called."""
    return bool(re.search(rf"^{word}\b|`{word}\b|\b{word}\(", text, re.M))


def test_every_query_function_is_documented():
    assert len(FUNCTIONS) > 80
    assert [name for name in FUNCTIONS if not named(name, PAGES)] == []


def test_a_name_only_in_prose_is_not_counted():
    assert not named("frequency", "the frequency of the lever")
    assert named("frequency", "find p = frequency(S)")
    assert not named("frequency", "`x` is the frequency of `y`")
    assert named("atan2", "`sqrt`, `atan2`") and named("impact", "impact hit at S: P")
    assert named("inputs", "`inputs F, T` declares")
