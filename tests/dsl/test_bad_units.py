"""Files with a deliberate dimension error (``units_bad/``): each mistake reported at its
line and column, every one of a file together, with no traceback."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from dynsym.cli import main
from dynsym.build.builder import build
from dynsym.dsl.parser import parse
from dynsym.errors import ModelError

BAD = Path(__file__).parent / "units_bad"
EXPECT = re.compile(r"^# expect (\d+):(\d+) (.*)$", re.M)


def _diagnostics(path: Path):
    with pytest.raises(ModelError) as caught:
        build(parse(path.read_text(), str(path)), str(path))
    return caught.value.diagnostics


@pytest.mark.parametrize("path", sorted(BAD.glob("*.dyn")), ids=lambda p: p.stem)
def test_each_mismatch_is_reported_at_its_place(path):
    expected = [(int(line), int(column), message)
                for line, column, message in EXPECT.findall(path.read_text())]
    assert expected, f"{path.name} states no expected error"
    found = _diagnostics(path)
    assert [(d.span.line, d.span.column) for d in found] == [e[:2] for e in expected]
    for diagnostic, (_, _, message) in zip(found, expected):
        assert diagnostic.message.startswith(message)


def test_there_are_at_least_twenty_bad_files():
    assert len(list(BAD.glob("*.dyn"))) >= 20


def test_the_command_line_reports_them_without_a_traceback(capsys):
    assert main(["derive", str(BAD / "several_mismatches.dyn")]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 3 and "Traceback" not in err
    assert "spring O, P: F\n                 ^" in err
