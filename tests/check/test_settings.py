import pytest

from dynsym.check.answers import AnswersError
from dynsym.check.settings import (DEFAULT_RTOL, Settings, load_settings, parse_settings,
                                   settings_path)


def test_everything_can_be_set():
    s = parse_settings("[check]\nrtol = 1e-5\nseconds = 3\nmemory_mb = 256\n"
                       "required = ['v', 'a']\n[[mistakes]]\nname = 'v'\n"
                       "answer = '[1, 2, 3]'\nmessage = 'm'\nscore = 0.5\n")
    assert (s.rtol, s.budget.seconds, s.budget.memory_mb, s.required) == \
        (1e-5, 3.0, 256, ("v", "a"))
    (mistake,) = s.mistakes_for("v")
    assert (mistake.answer.text, mistake.score, mistake.answer.line) == ("[1, 2, 3]", 0.5, 8)


def test_defaults_and_tolerance_precedence():
    assert Settings().tolerance_for() == DEFAULT_RTOL
    assert Settings().tolerance_for(problem_rtol=1e-3) == 1e-3
    assert Settings(rtol=1e-6).tolerance_for(problem_rtol=1e-3) == 1e-6


@pytest.mark.parametrize("text, message", [
    ("[check]\nrtol = 2\n", "rtol must be a number"),
    ("[check]\nseconds = 'long'\n", "seconds must be a number"),
    ("[check]\nrequired = 'v'\n", "required must be a list"),
    ("[[mistakes]]\nname = 'v'\n", "'answer' is missing"),
    ("[[mistakes]]\nname = 'v'\nanswer = '1'\nmessage = 'm'\nscore = 2\n", "'score' must"),
    ("mistakes = 3\n", "[[mistakes]]"),
])
def test_bad_settings_are_refused(text, message):
    with pytest.raises(AnswersError, match=message.replace("[", r"\[")):
        parse_settings(text, "p.check.toml")


def test_the_settings_file_sits_next_to_the_problem(tmp_path):
    problem = tmp_path / "ex.dyn"
    assert settings_path(problem) == tmp_path / "ex.check.toml"
    assert load_settings(problem=problem) == Settings()
    settings_path(problem).write_text("[check]\nrtol = 1e-4\n")
    assert load_settings(problem=problem).rtol == 1e-4


def test_the_documented_examples_parse():
    """The answers and check files shown in docs/checking.md."""
    import re
    from pathlib import Path

    from dynsym.check.answers import parse_answers
    from dynsym.check.reading import read
    page = Path(__file__).resolve().parents[2] / "docs" / "checking.md"
    blocks = re.findall(r"```toml\n(.*?)```", page.read_text(encoding="utf-8"), flags=re.S)
    answers = next(b for b in blocks if "[answers]" in b)
    readings = [read(a) for a in parse_answers(answers).answers]
    assert [r.syntax for r in readings] == ["dsl", "dsl", "dsl", "latex", "dsl"]
    settings = parse_settings(next(b for b in blocks if "[[mistakes]]" in b))
    assert settings.required == ("v_P", "eom_1") and settings.mistakes[0].score == 0.5
