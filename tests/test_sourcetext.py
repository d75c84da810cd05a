"""Reading the text of a file: UTF-8, a byte order mark dropped."""

from __future__ import annotations

import pytest

import dynsym
from dynsym.errors import DslSyntaxError

PROBLEM = "frame N\nframe A = rotate(N, z, 3*t)\nfind w = angvel(A, N) in N\n"


def test_a_problem_file_with_a_byte_order_mark_loads(tmp_path):
    path = tmp_path / "spin.dyn"
    path.write_bytes(("\ufeff" + PROBLEM).encode("utf-8"))
    assert dynsym.load(path) == dynsym.parse(PROBLEM, str(path))


def test_a_problem_file_that_is_not_utf8_is_a_located_error(tmp_path):
    path = tmp_path / "spin.dyn"
    path.write_bytes(PROBLEM.encode("utf-8") + b"find \xff\n")
    with pytest.raises(DslSyntaxError, match="not UTF-8 text") as info:
        dynsym.load(path)
    assert info.value.render().startswith(f"{path}:4:6: error")
