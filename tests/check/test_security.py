"""Students' text is untrusted: it is parsed by our grammars only, never executed, and
bounded in size, depth and magnitude (issue 7, item 7)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given as for_all, settings, strategies as st

from dynsym.check.answers import parse_answers
from dynsym.check.checker import check
from dynsym.check.evaluation import WrongShape, given
from dynsym.check.reading import read
from dynsym.errors import DynsymError, LimitError

from .models import pendulum

PAYLOADS = [
    "__import__('os').system('touch {mark}')",
    "__import__(\"os\").system(\"touch {mark}\")",
    "().__class__.__bases__[0].__subclasses__()",
    "a.__class__.__mro__[1].__subclasses__()",
    "N.__dict__",
    "N.__class__",
    "lambda: __import__('os')",
    "(lambda x: x)(1)",
    "eval('1+1')",
    "exec('import os')",
    "open('{mark}', 'w')",
    "getattr(N, 'x')",
    "sympify('x')",
    "Symbol('x')",
    "[c for c in ()]",
    "import os",
    "__builtins__",
    "globals()",
    "a; __import__('os')",
    "a\n__import__('os').system('touch {mark}')",
    r"\input{/etc/passwd}",
    r"\immediate\write18{touch {mark}}",
    "\x00",
]


@pytest.mark.parametrize("payload", PAYLOADS)
def test_payloads_are_refused_without_running(payload, tmp_path):
    mark = tmp_path / "pwned"
    text = payload.replace("{mark}", str(mark))
    with pytest.raises((DynsymError, WrongShape)):
        ref = pendulum()
        given(read(text), ref["x"], ref.model)
    assert not mark.exists()


def test_payloads_in_a_whole_answers_file_score_zero(tmp_path):
    mark = tmp_path / "pwned"
    lines = "\n".join(f"{n} = '''{p.replace('{mark}', str(mark))}'''"
                      for n, p in zip(["x", "K", "v_P", "omega"], PAYLOADS))
    report = check(pendulum(), parse_answers("[answers]\n" + lines + "\n"), strict=False)
    assert report.score == 0 and not mark.exists()


@pytest.mark.parametrize("text", [
    "9^9^9^9",
    "2^(10^6)",
    "a^100000",
    "1" * 500,
    "1e999",
    "(" * 5000 + "a" + ")" * 5000,
    "sin(" * 300 + "a" + ")" * 300,
    "-" * 500 + "a",
    "a^" * 300 + "a",
    "a + " * 10000 + "a",
    r"\sqrt{" * 300 + "a" + "}" * 300,
    "cases(9^9^9^9 if a < 0, 1 otherwise)",
    "cases(1 if a^100000 < 0, 1 otherwise)",
    "cases(a if " + " and ".join(["a < 1"] * 5000) + ")",
    "cases(" * 300 + "a if a < 0" + ")" * 300,
    r"\begin{cases} a^{100000} & a < 0 \end{cases}",
])
def test_huge_or_deep_input_is_rejected(text):
    ref = pendulum()
    with pytest.raises(LimitError):
        given(read(text), ref["x"], ref.model)


ANSWER_ALPHABET = st.sampled_from(list("abglmwtxyzNAB.,()[]{}+-*/^'= 0123456789\\_")
                                  + ["theta", "sin", "cos", "sqrt", r"\frac", r"\dot",
                                     r"\theta", r"\left(", r"\right)", "**", "e9", "__",
                                     "cases(", " if ", " otherwise", " and ", " or ", "<",
                                     ">=", "==", "!=", "&", r"\\", r"\begin{cases}",
                                     r"\end{cases}", r"\text{otherwise}", r"\leq", r"\neq"])


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@for_all(st.one_of(st.lists(ANSWER_ALPHABET, max_size=25).map("".join), st.text(max_size=40)))
def test_fuzzed_answers_parse_or_fail_clearly(text):
    try:
        reading = read(text)
    except DynsymError as exc:
        assert exc.diagnostics and exc.render()
        return
    ref = pendulum()
    try:
        given(reading, ref["x"], ref.model)
    except (DynsymError, WrongShape) as exc:
        assert str(exc)
