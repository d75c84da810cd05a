"""``dynsym check`` and ``dynsym grade`` on the command line."""

from __future__ import annotations

import json

import pytest

from dynsym.cli import main

from tests.check.models import PENDULUM

SLOTTED = "problems/ch1/ex1_06_slotted_guide.dyn"


@pytest.fixture
def problem(tmp_path):
    path = tmp_path / "pendulum.dyn"
    path.write_text(PENDULUM)
    return path


def _answers(tmp_path, text):
    path = tmp_path / "answers.toml"
    path.write_text(text)
    return str(path)


def test_all_correct_exits_0_with_a_readable_report(tmp_path, capsys):
    answers = _answers(tmp_path, "[answers]\nv = '[-3, 3*sqrt(3), 0]'\na = '-36*N.y'\n"
                                 "sdot = '6.00'\na_n = '18'\n")
    assert main(["check", SLOTTED, "--answers", answers]) == 0
    out = capsys.readouterr().out
    assert "v: correct (symbolic)" in out and out.rstrip().endswith("(4 of 4 correct)")


def test_a_missing_answer_scores_zero_and_the_report_says_so(tmp_path, capsys):
    answers = _answers(tmp_path, "[answers]\nv = '[-3, 3*sqrt(3), 0]'\n")
    assert main(["check", SLOTTED, "--answers", answers]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert "a: wrong (score 0): no answer given (a missing answer scores 0)" in lines
    assert lines[-1] == "score: 0.25 (1 of 4 correct, 3 not answered)"
    assert main(["check", SLOTTED, "--answers", answers, "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["score"] == 0.25 and data["unanswered"] == ["a", "sdot", "a_n"]


def test_json_report_and_exit_1_when_any_is_wrong(tmp_path, capsys):
    answers = _answers(tmp_path, "[answers]\nv = '[-3, 3*sqrt(3), 0]'\na = '36*N.y'\n"
                                 "sdot = '6'\na_n = '36'\n")
    assert main(["check", SLOTTED, "--answers", answers, "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["score"] == 0.5
    assert [r["name"] for r in data["results"]] == ["v", "a", "sdot", "a_n"]
    assert [r["correct"] for r in data["results"]] == [True, False, True, False]
    assert "sign error" in data["results"][1]["feedback"]
    assert "factor" in data["results"][3]["feedback"]


def test_an_unreadable_answer_is_wrong_with_its_place_and_the_others_are_checked(
        tmp_path, capsys):
    answers = _answers(tmp_path, "[answers]\nv = '[-3, 3*sqrt(3) 0]'\na = '-36*N.y'\n"
                                 "sdot = '6'\na_n = '18'\n")
    assert main(["check", SLOTTED, "--answers", answers]) == 1
    captured = capsys.readouterr()
    assert f"{answers}:2:21: error: answer 'v': unexpected '0'" in captured.err
    assert "^" in captured.err and "hint:" in captured.err
    lines = captured.out.splitlines()
    assert lines[0].startswith(f"v: wrong (score 0): unusable answer: {answers}:2:21: answer "
                               "'v': unexpected '0'; expected one of")
    assert lines[1:4] == ["a: correct (symbolic)", "sdot: correct (symbolic)",
                          "a_n: correct (symbolic)"]
    assert lines[-1] == "score: 0.75 (3 of 4 correct, 1 unreadable)"
    assert main(["check", SLOTTED, "--answers", answers, "--format", "json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["unreadable"] == ["v"] and data["score"] == 0.75


def test_an_answers_file_that_is_not_toml_exits_2(tmp_path, capsys):
    answers = _answers(tmp_path, "[answers]\nv = '[-3\n")
    assert main(["check", SLOTTED, "--answers", answers]) == 2
    assert f"{answers}:1:1: error: not valid TOML" in capsys.readouterr().err


def test_bad_settings_and_missing_files_exit_2(tmp_path, problem, capsys):
    answers = _answers(tmp_path, "[answers]\nx = 'a'\n")
    (tmp_path / "pendulum.check.toml").write_text("[check]\nrtol = 'tight'\n")
    assert main(["check", str(problem), "--answers", answers]) == 2
    assert "rtol must be a number" in capsys.readouterr().err
    assert main(["check", str(problem), "--answers", str(tmp_path / "none.toml")]) == 2


def test_instructor_mistakes_next_to_the_problem(tmp_path, problem, capsys):
    (tmp_path / "pendulum.check.toml").write_text(
        "[check]\nrequired = ['x']\n[[mistakes]]\nname = 'x'\nanswer = 'a'\nmessage = 'the pendulum is not at rest'\n"
        "score = 0.5\n")
    answers = _answers(tmp_path, "[answers]\nx = 'a'\n")
    assert main(["check", str(problem), "--answers", answers, "--format", "json"]) == 1
    (result,) = json.loads(capsys.readouterr().out)["results"]
    assert result == {"name": "x", "correct": False, "score": 0.5,
                      "feedback": "the pendulum is not at rest"}


def test_grade_writes_the_gradebook(tmp_path, problem, capsys):
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "ann.toml").write_text("[answers]\nx = 'a + l*sin(theta)'\n")
    (folder / "ben.toml").write_text("[answers]\nx = '__import__(\"os\")'\n")
    (folder / "cy.toml").write_text("[answers]\n")
    (tmp_path / "pendulum.check.toml").write_text("[check]\nrequired = ['x']\n")
    out = tmp_path / "grades"
    assert main(["grade", str(problem), str(folder), "-o", str(out), "--jobs", "1"]) == 0
    assert "graded 3 submissions" in capsys.readouterr().out
    assert (out / "gradebook.csv").read_text().splitlines() == [
        "student,score,x,unanswered,error", "ann,1.0,1.0,,", "ben,0.0,0.0,,", "cy,0.0,0.0,x,"]
    assert json.loads((out / "grades.json").read_text())["summary"]["students"] == 3
    assert main(["grade", str(problem), str(tmp_path / "nowhere")]) == 2


@pytest.mark.parametrize("value", ["oo", "-oo", "0*oo", "log(0)", "tan(pi/2)"])
def test_an_answer_undefined_everywhere_scores_zero(tmp_path, problem, capsys, value):
    # issue 20: points where the answer was undefined were skipped, so these scored 1.0
    answers = _answers(tmp_path, f"[answers]\nx = '{value}'\nomega = '[{value}, {value}, "
                                 f"{value}]'\neom_1 = '{value} = 0'\n")
    (tmp_path / "pendulum.check.toml").write_text("[check]\nrequired = ['x', 'omega', "
                                                  "'eom_1']\n")
    assert main(["check", str(problem), "--answers", answers]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1] == "score: 0 (0 of 3 correct)"
    assert all(": wrong (score 0): " in line for line in lines[:-1])


def test_grade_writes_the_lms_formats(tmp_path, capsys):
    folder = tmp_path / "submission"
    folder.mkdir()
    (folder / "answers.toml").write_text("[answers]\nv = '[-3, 3*sqrt(3), 0]'\n")
    out = tmp_path / "results"
    assert main(["grade", SLOTTED, str(folder), "--format", "gradescope", "-o", str(out)]) == 0
    results = json.loads((out / "results.json").read_text())
    assert results["score"] == 1.0 and results["tests"][0]["name"] == "v"
    assert main(["grade", SLOTTED, str(folder), "--format", "canvas", "-o", str(out)]) == 0
    assert (out / "gradebook-canvas.csv").read_text().splitlines()[2] == \
        "answers,,answers,answers,,1.0"
    (folder / "other.toml").write_text("[answers]\n")
    assert main(["grade", SLOTTED, str(folder), "--format", "prairielearn",
                 "-o", str(out)]) == 2
    assert "grades one answers file (*.toml); the submission has 2" in capsys.readouterr().err



@pytest.mark.parametrize("lms", ["gradescope", "prairielearn"])
def test_a_submission_without_one_answers_file_gets_results_saying_why(lms, tmp_path, capsys):
    """The student uploaded their notes, or two answers files: the autograder's results
    score 0 and say why (no results.json was written: Gradescope tells the student only
    that the autograder produced no results), and the run still fails (exit status 2)."""
    folder, out = tmp_path / "submission", tmp_path / "results"
    folder.mkdir()
    (folder / "README.md").write_text("my answers are in the email\n")
    assert main(["grade", SLOTTED, str(folder), "--format", lms, "-o", str(out)]) == 2
    assert "no answers file to grade (1 other entries: README.md)" in capsys.readouterr().err
    results = json.loads((out / "results.json").read_text())
    assert results["score"] == 0.0 and results["tests"] == []
    said = results["output"] if lms == "gradescope" else results["message"]
    assert "no answers file to grade (1 other entries: README.md); expected one *.toml" in said
    for name in ("a.toml", "b.toml"):
        (folder / name).write_text("[answers]\n")
    assert main(["grade", SLOTTED, str(folder), "--format", lms, "-o", str(out)]) == 2
    results = json.loads((out / "results.json").read_text())
    said = results["output"] if lms == "gradescope" else results["message"]
    assert results["score"] == 0.0 and "the submission has 2: a, b" in said

def test_autograder_writes_the_bundle(tmp_path, capsys):
    assert main(["autograder", SLOTTED, "-o", str(tmp_path / "bundle")]) == 0
    assert (tmp_path / "bundle" / "run_autograder").is_file()
    assert "zip -r ../autograder.zip ." in capsys.readouterr().out
