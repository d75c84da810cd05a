import pytest

from dynsym.check.answers import AnswersError, load_answers, locate_key, parse_answers
from dynsym.errors import Source


def test_answers_keep_their_place_in_the_file():
    text = '# homework 3\n[answers]\nv_P = "a*N.x"\n"2" = "theta\'"\n'
    sheet = parse_answers(text, "hw.toml")
    assert [(a.name, a.text, a.line, a.column) for a in sheet.answers] == [
        ("v_P", "a*N.x", 3, 8), ("2", "theta'", 4, 8)]
    assert sheet.answers[0].span(1, 3).location == "hw.toml:3:10"


def test_other_tables_than_answers_are_ignored():
    sheet = parse_answers('[check]\nrtol = 0.999\n[answers]\nv = "1"\n')
    assert [(a.name, a.text) for a in sheet.answers] == [("v", "1")]
    assert not hasattr(sheet, "settings")


@pytest.mark.parametrize("text, message, line", [
    ("[answers]\nv = 1\n", "is a TOML int, not a string", 2),
    ("[answer]\nv = '1'\n", "no [answers] table", 1),
    ("[answers]\nv = \"1\nw = 2\n", "not valid TOML", 2),
    ("answers = 3\n", "no [answers] table", 1),
])
def test_bad_files_are_located(text, message, line):
    with pytest.raises(AnswersError) as info:
        parse_answers(text, "hw.toml")
    diagnostic = info.value.diagnostics[0]
    assert message in diagnostic.message and diagnostic.span.line == line
    assert "hw.toml:" in info.value.render()


def test_non_utf8_and_oversized_files_are_refused(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b'[answers]\nv = "\xff"\n')
    with pytest.raises(AnswersError, match="not UTF-8"):
        load_answers(bad)
    big = tmp_path / "big.toml"
    big.write_text("[answers]\n" + "# x\n" * 300_000)
    with pytest.raises(AnswersError, match="longer than the limit"):
        load_answers(big)


def test_locate_key_only_inside_its_table():
    source = Source("f", "[check]\nv = 'x'\n[answers]\n  v   =   \"y\"\n")
    assert locate_key(source, "answers", "v") == (4, 12)
    assert locate_key(source, "answers", "w") == (3, 1)


@pytest.mark.parametrize("nested", ["[" * 500 + "]" * 500, "{a = " * 500 + "1" + "}" * 500],
                         ids=["arrays", "inline-tables"])
def test_toml_nested_too_deeply_is_a_located_error_not_a_recursion_error(nested):
    with pytest.raises(AnswersError, match="nested more than 100 levels deep") as info:
        parse_answers(f"[answers]\nx = {nested}\n", "hw.toml")
    assert info.value.render().startswith("hw.toml:2:")


def test_a_byte_order_mark_is_dropped(tmp_path):
    path = tmp_path / "hw.toml"
    path.write_bytes("\ufeff[answers]\nv = '3*N.x'\n".encode("utf-8"))
    (answer,) = load_answers(path).answers
    assert (answer.name, answer.text, answer.line, answer.column) == ("v", "3*N.x", 2, 6)


def test_many_keys_are_located_in_one_pass(monkeypatch):
    """Each key was once looked for from the top (20,000 keys took 86 s or more): the text
    is now passed over once, however many keys it holds."""
    from dynsym.check import answers

    passes = []
    one_pass = answers.key_positions
    monkeypatch.setattr(answers, "key_positions",
                        lambda *args: passes.append(1) or one_pass(*args))
    text = "[answers]\n" + "".join(f"k{i} = ''\n" for i in range(20_000))
    sheet = parse_answers(text, "many.toml")
    assert len(passes) == 1
    assert [(a.name, a.line, a.column) for a in sheet.answers[-2:]] == [
        ("k19998", 20_000, 11), ("k19999", 20_001, 11)]
