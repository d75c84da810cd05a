import functools
import json

import pytest
import sympy as sp

from dynsym.check.answers import AnswersError, parse_answers
from dynsym.check.checker import check, judge
from dynsym.check.settings import Settings, parse_settings
from dynsym.errors import DynsymError
from dynsym.output.printing import text as printed

from tests.models import ROLLING_IN_CYLINDER

from .models import pendulum

RIGHT = {
    "v_P": "-w*(a + l*sin(theta))*A.x + l*theta'*cos(theta)*A.y + l*theta'*sin(theta)*A.z",
    "2": "[-2*l*w*theta'*cos(theta), -a*w^2 - l*w^2*sin(theta) - l*theta'^2*sin(theta)"
         " + l*theta''*cos(theta), l*(theta''*sin(theta) + theta'^2*cos(theta))]",
    "x": "a + l*sin(theta)",
    "omega": "[theta', w*sin(theta), w*cos(theta)]",
    "eom_1": "l*theta'' + g*sin(theta) = w^2*(a + l*sin(theta))*cos(theta)",
    "K": r"\frac{m}{2} \left(l^{2} \dot{\theta}^{2} + w^{2} \left(a + l \sin{\theta}\right)^{2}"
         r"\right)",
}


def _sheet(answers: dict, extra: str = "") -> str:
    lines = [f"{name} = '''{text}'''" for name, text in answers.items()]
    return extra + "[answers]\n" + "\n".join(lines) + "\n"


def test_right_answers_in_every_form_are_correct():
    report = check(pendulum(), parse_answers(_sheet(RIGHT)), isolate=False)
    assert report.all_correct, report.text()
    assert report.score == 1.0
    assert {v.method for v in report.results} <= {"symbolic", "numeric"}


def test_the_report_has_the_json_contract():
    answers = dict(RIGHT, x="-a - l*sin(theta)")
    data = check(pendulum(), parse_answers(_sheet(answers)), isolate=False).to_dict()
    assert list(data) == ["score", "results", "unanswered", "unreadable"]
    assert data["score"] == 0.833333 and data["unanswered"] == []
    assert all(list(r) == ["name", "correct", "score", "feedback"] for r in data["results"])
    wrong = [r for r in data["results"] if not r["correct"]]
    assert [r["name"] for r in wrong] == ["x"] and "sign error" in wrong[0]["feedback"]


@pytest.mark.parametrize("text, rtol, correct", [
    ("[-3, 5.196, 0]", 1e-8, False),   # 3*sqrt(3) = 5.19615...: the digits written do not
    ("[-3, 5.20, 0]", 1e-8, False),    # widen the tolerance
    ("[-3., 1.*5.2, 0]", 1e-8, False),   # "1." once widened it to 0.5
    ("[-3.0, 5.196152422706632, 0]", 1e-8, True),
    ("[-3, 5.196, 0]", 1e-4, True),    # the instructor's tolerance counts
    ("[-3, 5.19, 0]", 1e-4, False),
])
def test_decimals_are_compared_with_the_instructors_tolerance(text, rtol, correct):
    import dynsym
    from dynsym.check.reference import reference
    from tests.acceptance.answers import PROBLEMS, results
    path = "ch1/ex1_06_slotted_guide.dyn"
    ref = reference(dynsym.load(PROBLEMS / path), results(path))
    verdict = judge(ref, parse_answers(f"[answers]\nv = '{text}'\n").answers[0], Settings(),
                    rtol)
    assert verdict.correct == correct, verdict.feedback
    if correct:
        assert "numeric" in verdict.feedback


def test_unusable_answers_are_reported_together_with_their_places():
    sheet = parse_answers("[answers]\nx = 'a +'\nnope = '1'\nv_P = 'q*A.x'\n", "hw.toml")
    with pytest.raises(DynsymError) as info:
        check(pendulum(), sheet, isolate=False)
    places = [(d.span.line, d.message.split(":")[0]) for d in info.value.diagnostics]
    assert [p[0] for p in places] == [2, 3, 4]
    assert "there is no result named 'nope'" in info.value.render()


def test_unusable_answers_score_zero_when_grading():
    sheet = parse_answers("[answers]\nx = 'a +'\nK = '1'\n")
    report = check(pendulum(), sheet, Settings(required=("x", "K")), strict=False,
                   isolate=False)
    assert [v.correct for v in report.results] == [False, False]
    assert report.results[0].feedback.startswith("unusable answer")


def test_required_answers_that_are_missing_score_zero():
    settings = Settings(required=("x", "K"))
    report = check(pendulum(), parse_answers(_sheet({"x": RIGHT["x"]})), settings,
                   isolate=False)
    assert [(v.name, v.score) for v in report.results] == [("x", 1.0), ("K", 0.0)]
    assert report.results[1].feedback == "no answer given (a missing answer scores 0)"
    assert report.unanswered == ("K",)


def test_without_a_check_file_every_result_counts_and_a_missing_one_scores_zero():
    # issue 14: one answer of six once scored 1.0
    report = check(pendulum(), parse_answers(_sheet({"x": RIGHT["x"]})), isolate=False)
    assert report.score == round(1 / 6, 6) and not report.all_correct
    assert set(report.unanswered) == set(RIGHT) - {"x"}
    lines = report.text().splitlines()
    assert "K: wrong (score 0): no answer given (a missing answer scores 0)" in lines
    assert lines[-1] == "score: 0.166667 (1 of 6 correct, 5 not answered)"
    data = json.loads(report.json())
    assert sorted(data["unanswered"]) == sorted(set(RIGHT) - {"x"})
    assert {r["name"]: r["score"] for r in data["results"]}["K"] == 0.0


def test_instructor_mistakes_give_their_message_and_partial_credit():
    settings = parse_settings(
        "[check]\nrequired = ['x']\n[[mistakes]]\nname = 'x'\nanswer = 'a + l*cos(theta)'\n"
        "message = 'theta is measured from the vertical: the y offset is l sin(theta)'\n"
        "score = 0.25\n")
    report = check(pendulum(), parse_answers(_sheet({"x": "l*cos(theta) + a"})), settings,
                   isolate=False)
    (verdict,) = report.results
    assert not verdict.correct and verdict.score == 0.25
    assert verdict.feedback.startswith("theta is measured from the vertical")
    assert report.score == 0.25


@pytest.mark.parametrize("rtol", ["0.999", "0.01"])
def test_the_answers_file_cannot_set_the_tolerance(rtol):
    sheet = parse_answers(_sheet({"x": "a + 1.001*l*sin(theta)"}, f"[check]\nrtol = {rtol}\n"))
    (verdict,) = check(pendulum(), sheet, Settings(required=("x",)), isolate=False).results
    assert not verdict.correct and "rtol 1e-08" not in verdict.feedback
    loose = Settings(rtol=0.01, required=("x",))
    assert check(pendulum(), sheet, loose, isolate=False).all_correct


def test_checking_in_a_child_process_gives_the_same_verdicts():
    sheet = parse_answers(_sheet({"x": "-a - l*sin(theta)", "K": RIGHT["K"]}))
    assert check(pendulum(), sheet) == check(pendulum(), sheet, isolate=False)


def test_an_answer_that_exhausts_its_budget_is_wrong_and_says_so():
    from dynsym.check.sandbox import Budget
    settings = Settings(budget=Budget(seconds=1.0))
    sheet = parse_answers(_sheet({"K": "(a + l + m + g + w + theta + theta')^1000"}))
    verdict = check(pendulum(), sheet, settings).results[0]
    assert not verdict.correct and verdict.feedback.startswith("not checked")


def test_a_right_answer_is_correct_on_a_loaded_cpu():
    """The equation of motion takes about 0.1 s of CPU time to check, within its limit of
    0.4 s; on a CPU shared with four spinning processes, about 0.5 s of wall-clock time."""
    from dynsym.check.sandbox import Budget
    from .load import busy_cpu
    sheet = parse_answers(_sheet({"eom_1": RIGHT["eom_1"]}))
    with busy_cpu(4):
        report = check(pendulum(), sheet, Settings(budget=Budget(seconds=0.4),
                                                   required=("eom_1",)))
    assert report.all_correct, report.text()


def test_settings_are_checked_against_the_problem(tmp_path):
    from dynsym.check.checker import prepare
    from .models import PENDULUM
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM)
    (tmp_path / "pendulum.check.toml").write_text(
        "[check]\nrequired = ['nope']\n[[mistakes]]\nname = 'x'\nanswer = 'a + q'\n"
        "message = 'm'\n[[mistakes]]\nname = 'v_P'\nanswer = '3'\nmessage = 'm'\n")
    with pytest.raises(AnswersError) as info:
        prepare(problem)
    text = info.value.render()
    assert "required names no result 'nope'" in text
    assert "pendulum.check.toml:5:" in text and "unknown name 'q'" in text
    assert "mistake for 'v_P': a scalar was given" in text


def test_tolerance_precedence_check_file_then_problem_then_default(tmp_path):
    from dynsym.check.checker import prepare
    from .models import PENDULUM
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(PENDULUM + "check rtol = 1e-3\n")
    close = parse_answers(_sheet({"x": "a + 10001/10000*l*sin(theta)"}))  # off by < 1e-4
    ref, settings = prepare(problem)
    assert settings.tolerance_for(ref.model.check_rtol) == 1e-3
    assert check(ref, close, settings, isolate=False).results[0].correct
    (tmp_path / "pendulum.check.toml").write_text("[check]\nrtol = 1e-6\n")
    ref, settings = prepare(problem)
    assert not check(ref, close, settings, isolate=False).results[0].correct
    assert not check(pendulum(), close, isolate=False).results[0].correct     # 1e-8


def test_a_whole_answers_file_in_one_child_gives_the_same_report():
    from dynsym.check.checker import check_in_child
    sheet = parse_answers(_sheet({**RIGHT, "x": "a - l*sin(theta)", "zz": "1"}))
    memo = {}
    report = check_in_child(pendulum(), sheet, memo=memo)
    assert report == check(pendulum(), sheet, strict=False)
    assert len(memo) == len(RIGHT)            # the unusable answer is not remembered


def test_in_one_child_a_slow_answer_only_costs_itself():
    from dynsym.check.checker import check_in_child
    settings = parse_settings("[check]\nseconds = 1\n")
    sheet = parse_answers(_sheet({"K": "(a + l + m + g + w + theta + theta')^1000",
                                  "x": RIGHT["x"]}))
    slow, right, *missing = check_in_child(pendulum(), sheet, settings).results
    assert slow.feedback == ("not checked: the answer computed for longer than the CPU time "
                             "limit of 1 s")
    assert right.correct


def test_when_the_child_of_a_file_dies_each_answer_gets_a_child(monkeypatch):
    import os
    from dynsym.check import checker
    monkeypatch.setattr(checker, "_check_here", lambda *args: os._exit(3))
    sheet = parse_answers(_sheet(RIGHT))
    assert checker.check_in_child(pendulum(), sheet).all_correct


def test_a_file_whose_answers_are_all_remembered_starts_no_child(monkeypatch):
    from dynsym.check import checker
    sheet = parse_answers(_sheet({"x": RIGHT["x"], "zz": "1"}))
    memo = {}
    first = checker.check_in_child(pendulum(), sheet, memo=memo)
    monkeypatch.setattr(checker, "run_limited", None)      # any child would fail now
    assert checker.check_in_child(pendulum(), sheet, memo=memo) == first


#: A bead on a parabolic wire z = a x^2 turning at Omega: eigenvalues at the vertex
#: +-sqrt(Omega^2 - 2 a g), in the order the algebra gives them.
BEAD = """constants m > 0, a > 0, g > 0, Omega
coordinates x
frame N
frame B = rotate(N, z, Omega*t)
point O
point P = O + x*B.x + a*x^2*B.z
particle P, mass m
gravity -g*N.z
instant vertex: x = 0, x' = 0
find lam = eigenvalues(vertex)
"""


@functools.cache
def _bead():
    import dynsym
    from dynsym.check.reference import reference
    return reference(dynsym.parse(BEAD))


@pytest.mark.parametrize("text, correct", [
    ("[sqrt(Omega^2 - 2*a*g), -sqrt(Omega^2 - 2*a*g)]", True),
    ("[-sqrt(Omega^2 - 2*a*g), sqrt(Omega^2 - 2*a*g)]", True),
    ("[sqrt(Omega^2 + 2*a*g), -sqrt(Omega^2 + 2*a*g)]", False),
    ("[sqrt(Omega^2 - 2*a*g), sqrt(Omega^2 - 2*a*g)]", False),
    ("[I*sqrt(2*a*g - Omega^2), -I*sqrt(2*a*g - Omega^2)]", True),    # as results print
    ("[I*sqrt(2*a*g + Omega^2), -I*sqrt(2*a*g + Omega^2)]", False),
])
def test_eigenvalues_are_compared_in_any_order(text, correct):
    """The eigenvalues are a set: a right answer in another order is right (it was wrong,
    with "sign error" as feedback), a value given twice for two is not."""
    (verdict,) = check(_bead(), parse_answers(_sheet({"lam": text})), isolate=False).results
    assert verdict.correct is correct, verdict.feedback
    if not correct:
        assert verdict.feedback.startswith("compared in any order, entry ")


@pytest.mark.parametrize("mass", ["m", "I"])
def test_printed_complex_eigenvalues_read_back_as_a_right_answer(mass):
    """An oscillator's eigenvalues print as 1j*sqrt(k)/sqrt(m) and \\frac{\\mathrm{i} ...:
    the printed text, JSON and LaTeX are right answers (the imaginary unit was an unknown
    name to the answer readers, I in text, i in LaTeX), also where the mass is a constant
    named I (an inertia), which sympy's I for the imaginary unit made ambiguous."""
    import dynsym
    from dynsym.check.reference import reference
    from dynsym.output.printing import latex, sympy_text, text
    ref = reference(dynsym.parse(f"constants {mass} > 0, k > 0\ncoordinates x\nframe N\n"
                                 f"point O\npoint P = O + x*N.x\nparticle P, mass {mass}\n"
                                 "spring P, O: k\ninstant S: x = 0\nfind lam = eigenvalues(S)\n"))
    printed = "[" + ", ".join(text(v) for v in ref["lam"].values) + "]"
    stored = "[" + ", ".join(sympy_text(v) for v in ref["lam"].values) + "]"     # JSON's
    typeset = r"\left[" + ", ".join(latex(v) for v in ref["lam"].values) + r"\right]"
    assert "1j*" in printed and "1j*" in stored and r"\mathrm{i}" in typeset
    assert "I*" not in printed + stored
    for answer in (printed, stored, typeset):
        (verdict,) = check(ref, parse_answers(_sheet({"lam": answer})), isolate=False).results
        assert verdict.correct, (answer, verdict.feedback)


#: ... with the equation of theta asked for, in general and at an instant.
ROLLING = ROLLING_IN_CYLINDER + """instant tilted: theta = pi/2
find EOM = eom(theta)
find EOM_tilted = eom(theta) at tilted
"""


@functools.cache
def _rolling():
    import dynsym
    from dynsym.check.reference import reference
    return reference(dynsym.parse(ROLLING))


@pytest.mark.parametrize("text, correct", [
    ("3/2*(R - r)*theta'' + g*sin(theta) = 0", True),             # the textbook's: no phi''
    ("-r*phi'' + 2*(R - r)*theta'' + 2*g*sin(theta) = 0", True),  # as derived
    ("3/2*(R - r)*theta'' - g*sin(theta) = 0", False),
    ("r*phi'' + 2*(R - r)*theta'' + 2*g*sin(theta) = 0", False),
    ("(R - r)*theta'' + r*phi'' = 0", False),                     # the constraint itself
    ("(R - r)*theta'' = -g*sin(theta)", False),                   # the disc's turn left out
])
def test_an_equation_of_a_constrained_model_may_leave_out_the_dependent_accelerations(
        text, correct):
    """The constraint fixes phi'' = -(R - r) theta''/r: the equation without it is the
    same motion (it was wrong: "the equation has no phi'' term"); at an instant too."""
    answers = parse_answers(_sheet({"EOM": text, "eom_1": text,
                                    "EOM_tilted": text.replace("sin(theta)", "1")}))
    verdicts = {v.name: v for v in check(_rolling(), answers, isolate=False).results}
    for name in ("EOM", "eom_1", "EOM_tilted"):
        assert verdicts[name].correct is correct, (name, verdicts[name].feedback)


#: ... with results that hold the disc's spin phi', which the rolling fixes.
ROLLING_RATES = ROLLING_IN_CYLINDER + """find T = kinetic_energy()
find w = angvel(D, N) in N
"""


@pytest.mark.parametrize("name, text, correct, feedback", [
    ("T", "3/4*m*(R - r)^2*theta'^2", True, None),                 # the textbook's: no phi'
    ("T", "m*(R - r)^2*theta'^2/2 + m*r^2*phi'^2/4", True, None),  # as derived
    ("T", "m*(R - r)^2*theta'^2/2", False, "this is 2/3 times the expected result"),
    ("w", "-(R - r)/r*theta'*N.z", True, None),
    ("w", "(R - r)/r*theta'*N.z", False, "sign"),
])
def test_a_result_of_a_constrained_model_may_leave_out_the_dependent_speeds(
        name, text, correct, feedback):
    """The rolling fixes phi' = -(R - r) theta'/r: a kinetic energy or an angular velocity
    written with theta' alone is the same motion (it was wrong: "terms are missing:
    m*r^2*phi'^2/4 ..."); a wrong one's feedback compares it so too."""
    import dynsym
    from dynsym.check.reference import reference
    answers = parse_answers(_sheet({name: text}))
    report = check(reference(dynsym.parse(ROLLING_RATES)), answers, isolate=False)
    verdict = next(v for v in report.results if v.name == name)
    assert verdict.correct is correct, verdict.feedback
    assert feedback is None or feedback in verdict.feedback, verdict.feedback


def test_long_constraints_are_not_solved_for_the_dependent_speeds():
    """The Whipple bicycle's velocity constraints (7059 operations): solving them for its
    five dependent speeds took sympy more than 10 minutes, in every check of the problem;
    its answers are compared with the speeds as written."""
    import dynsym
    from dynsym.budget import cpu_budget
    from dynsym.check.reference import fixed_speeds
    model = dynsym.load("problems/benchmark_bicycle.dyn")
    with cpu_budget(20.0):
        assert fixed_speeds(model) == {}


@pytest.mark.parametrize("text, correct", [
    ("(R - r)*theta'' + r*phi'' = 0", True),
    ("theta'' + r/(R - r)*phi'' = 0", True),
    ("0 = 0", False),                 # zero on the constraint manifold, as every answer
    ("phi''*((R - r)*theta'' + r*phi'') = 0", False),
    ("(R - r)*theta'' + r*phi'' + 3/2*(R - r)*theta'' + g*sin(theta) = 0", False),
])
def test_a_constraint_row_is_compared_as_written(text, correct):
    """The constraint row is zero once the dependent acceleration it fixes is put in:
    compared so, any answer passed ("0 = 0", the row times phi'')."""
    verdicts = check(_rolling(), parse_answers(_sheet({"eom_2": text})), isolate=False)
    verdict = next(v for v in verdicts.results if v.name == "eom_2")
    assert verdict.correct is correct, verdict.feedback


@pytest.mark.parametrize("factor, vanishing", [
    ("m", None), ("-2*m*r", None), ("(R - r)", None),   # the row derived is m (R - r) (...)
    ("g", "g"), ("(R - 2*r)", "R - 2*r"), ("(R - r)^2", "R - r")])
def test_an_equation_times_a_factor_that_may_be_zero_is_wrong(factor, vanishing):
    """``m (...) = 0`` with ``m > 0`` is the equation; ``g (...)`` (``g`` not declared
    positive) or ``(R - 2 r) (...)`` says 0 = 0 where the factor is zero: both passed.
    The feedback names the factor that may vanish (either sign)."""
    text = f"{factor}*(3/2*(R - r)*theta'' + g*sin(theta)) = 0"
    verdicts = check(_rolling(), parse_answers(_sheet({"eom_1": text})), isolate=False)
    verdict = next(v for v in verdicts.results if v.name == "eom_1")
    assert verdict.correct is (vanishing is None), verdict.feedback
    named = {printed(f) for f in (sp.sympify(vanishing), -sp.sympify(vanishing))} \
        if vanishing else set()
    assert vanishing is None or any(verdict.feedback.startswith(
        f"this is the expected equation multiplied by a factor that can be zero, {f} ")
        for f in named), verdict.feedback


def test_an_unknown_result_name_is_marked_under_the_name():
    sheet = parse_answers("[answers]\n  nope = '1'\n", "hw.toml")
    with pytest.raises(DynsymError) as info:
        check(pendulum(), sheet, isolate=False)
    (diagnostic,) = info.value.diagnostics
    assert (diagnostic.span.line, diagnostic.span.column, diagnostic.span.end_column) == (2, 3, 7)


def test_an_unknown_name_in_a_latex_answer_is_marked_through_the_tomls_escapes():
    """``"\\\\frac{...}"`` in the file is ``\\frac{...}`` read: the caret sits under the
    name in the file, not where the read text's column falls."""
    sheet = parse_answers('[answers]\nx = "\\\\frac{a}{2} + \\\\sin\\\\phi_0"\n', "hw.toml")
    with pytest.raises(DynsymError) as info:
        check(pendulum(), sheet, isolate=False)
    (diagnostic,) = info.value.diagnostics
    line = sheet.answers[0].source.line(2)
    assert line[diagnostic.span.column - 1:diagnostic.span.end_column - 1] == "\\\\phi_0"


#: A plate hung by its corner from a turning shaft: the bearing moments a solve finds.
PLATE = """
constants m > 0, a > 0, b > 0, g, Omega, Mx, My, T
coordinates phi
frame N
frame B = rotate(N, z, phi)
point O
point G = O + a/2*B.x - b/2*B.z
body plate: frame B, center G, mass m, inertia m*b^2/12, m*(a^2 + b^2)/12, m*a^2/12
gravity -g*N.z
torque plate: Mx*B.x + My*B.y + T*B.z
find J = inertia(plate, O, B)
instant turning: phi' = Omega, phi'' = 0
instant resting: phi' = 0, phi'' = 0
solve Mx, My, T at turning: euler(O) = 0
solve My at resting: dot(euler(O), B.y) = 0
"""


def _plate():
    import dynsym
    from dynsym.check.reference import reference
    return reference(dynsym.parse(PLATE))


def test_a_solves_values_are_targets_that_count_where_required():
    """My = a m (b Omega^2 - 2 g)/4 at the turning instant (an answer may write phi' for
    Omega there), My_at_resting the second solve's; they count only where required."""
    ref = _plate()
    assert ref.names == ("J", "Mx", "My", "T", "My_at_resting")
    assert ref.counted == ("J",)
    answers = {"My": "a*m*(b*phi'^2 - 2*g)/4", "My_at_resting": "-a*g*m/2", "T": "1"}
    report = check(ref, parse_answers(_sheet(answers)), isolate=False)
    verdicts = {v.name: v for v in report.results}
    assert verdicts["My"].correct and verdicts["My_at_resting"].correct
    assert not verdicts["T"].correct
    assert report.unanswered == ("J",)
    flipped = check(ref, parse_answers(_sheet({"My": "a*m*(2*g - b*Omega^2)/4"})),
                    isolate=False)
    assert "sign error" in flipped.results[0].feedback
    required = check(ref, parse_answers(_sheet({"J": "0"})), Settings(required=("Mx",)),
                     isolate=False)
    assert required.unanswered == ("Mx",)


def test_an_unreadable_answer_that_does_not_count_is_said_once():
    sheet = parse_answers(_sheet({"x": RIGHT["x"], "zz": "1", "K": "m +"}))
    report = check(pendulum(), sheet, Settings(required=("x", "K")), strict=False,
                   isolate=False)
    assert report.text().splitlines()[-1] == (
        "score: 0.5 (1 of 2 correct, 1 unreadable; 1 more answered, not counted: "
        "zz (unreadable))")


def test_an_answer_to_a_result_that_does_not_count_leaves_the_score_as_it_is():
    """A solve's value counts only where required: answered, it is checked and said so,
    but a right one raised the score (J wrong and My right scored 0.5, J alone 0), a wrong
    one lowered it, and Gradescope's total held a point for it."""
    from dynsym.check.lms import gradescope
    ref = _plate()
    alone = check(ref, parse_answers(_sheet({"J": "0"})), isolate=False)
    both = check(ref, parse_answers(_sheet({"J": "0", "My": "a*m*(b*phi'^2 - 2*g)/4"})),
                 isolate=False)
    assert alone.score == both.score == 0
    (extra,) = [v for v in both.results if v.name == "My"]
    assert extra.correct and not extra.counts and "(not counted)" in extra.line()
    assert both.to_dict()["results"][1]["counted"] is False
    assert both.text().endswith("(0 of 1 correct; 1 more answered, not counted: My)")
    assert gradescope(both)["score"] == gradescope(alone)["score"] == 0
    assert [t["max_score"] for t in gradescope(both)["tests"]] == [1.0, 0.0]
    required = check(ref, parse_answers(_sheet({"J": "0", "My": "a*m*(b*phi'^2 - 2*g)/4"})),
                     Settings(required=("J", "My")), isolate=False)
    assert all(v.counts for v in required.results) and required.score == 0.5
