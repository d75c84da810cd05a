"""Printed forms the trial rounds reported, as the text report (``derive``) and the LaTeX
document print them: each value read back with the DSL's reader and compared with the
unprinted one at random signed points, and text and LaTeX agreeing on the signs."""

from __future__ import annotations

import re

import dynsym
from dynsym.dsl.parser import parse_expression
from dynsym.expr.evaluate import Evaluator
from dynsym.output.document import document
from dynsym.output.formats import text_report
from dynsym.queries.functions import FUNCTIONS

from .answers import equal
from .test_trial import TRIAL as TRIAL1
from .test_trial3 import TRIAL as TRIAL3
from .test_trial4 import TRIAL as TRIAL4
from .test_trial6 import TRIAL as TRIAL6


def _printed(trial, name: str):
    """The model, its report's printed values by label (a find's name, a solved
    unknown's name, a component ``name.axis``), the report and the results."""
    model, results = trial.derived(name)
    report = text_report(results)
    values = dict(re.findall(r"^\[\d+\] (\w+) = .*\n +(?:= )?(.*)$", report, re.M))
    values.update(re.findall(r"^ +(\w+'*) = (.*)$", report, re.M))
    return model, values, report, results


def _read(model, written: str):
    return Evaluator(model, functions=FUNCTIONS).scalar(parse_expression(written))


def test_the_coriolis_discs_differences_are_turned_round_not_negated():
    """It printed -(26 - 16*b)*sin(beta) + (-b - 32)*cos(beta); then -(b + 32)*cos(beta) +
    (16*b - 26)*sin(beta), led by a minus."""
    model, _, report, results = _printed(TRIAL1, "coriolis_disc")
    x, y = re.search(r"\[3\] a_I.*\n +N\.x: (.*)\n +N\.y: (.*)", report).groups()
    assert x == "(16*b - 26)*sin(beta) - (b + 32)*cos(beta)", x
    assert y == "(26 - 16*b)*cos(beta) - (b + 32)*sin(beta)", y
    for written, value in zip((x, y), results["a_I"].components):
        assert equal(_read(model, written), value)


def test_the_latex_components_are_signed_as_the_text():
    """LaTeX pulled a sum's first minus out of its brackets, -(b*beta'' + r*beta'^2 -
    r''), where the text printed r'' - b*beta'' - r*beta'^2."""
    model, results = TRIAL1.derived("coriolis_disc")
    tex = document(model, results, TRIAL1.path("coriolis_disc").read_text())
    assert (r"\operatorname{acc}\left(P, N\right)\ \text{via }B\text{ from }O &= "
            r"\left(\ddot{r} - b \ddot{\beta} - r "
            r"\dot{\beta}^{2}\right)\,\hat{\mathbf{x}}_{B}") in tex
    assert (r"a_{I} = \operatorname{acc}\left(P, N\right) &= \left(\left(16 b - 26\right) "
            r"\sin{\left(\beta \right)} - \left(b + 32\right)") in tex


def test_energy_lost_in_collisions_reads_one_less_e_squared():
    """They printed m1*m2*u^2*(e^2 - 1)/(2*(m1 + m2)), -m1*m2*(e - 1)*(e + 1)*(u1 -
    u2)^2/(2*(m1 + m2)) and m*v^2*(1 - e^2)/(2*(3*sin(th0)^2 - 4)) (its impulse's
    denominator 3*cos(th0)^2 + 1)."""
    for trial, name, label, expected in (
            (TRIAL1, "collision", "dT", "-m1*m2*u^2*(1 - e^2)/(2*(m1 + m2))"),
            (TRIAL4, "carts_collide", "lost", "m1*m2*(1 - e^2)*(u1 - u2)^2/(2*(m1 + m2))"),
            (TRIAL3, "rod_strikes_ground", "dT", "-m*v^2*(1 - e^2)/(2*(3*cos(th0)^2 + 1))")):
        model, printed, _, results = _printed(trial, name)
        assert printed[label] == expected, (name, printed[label])
        assert equal(_read(model, printed[label]), results[label].value)


def test_the_ladders_forces_write_theta_at_one_multiple():
    """The wall's force printed 3.67875*m*(-4*sin(theta)*cos(th0) + 3*sin(2*theta)), the
    floor's 981*m*(-12*cos(th0)*cos(theta) + 9*cos(2*theta) + 11)/800; then the wall's
    (-2*cos(th0) + 3*cos(theta)), led by a minus."""
    model, printed, _, results = _printed(TRIAL3, "ladder")
    for label in ("wall", "floor"):
        assert "2*theta" not in printed[label], printed[label]
        assert equal(_read(model, printed[label]), results[label].value)
    assert printed["wall"] == "7.3575*m*(3*cos(theta) - 2*cos(th0))*sin(theta)"


def test_a_documents_prose_sets_coordinates_as_math():
    """Lagrange's equation for theta (= 0): the coordinate as a word in the LaTeX."""
    model = dynsym.load(TRIAL3.path("ladder"))
    tex = document(model, dynsym.derive(model, explain=True), TRIAL3.path("ladder").read_text())
    assert "Lagrange's equation for $\\theta$ (= 0):" in tex
    assert "in the coordinates $\\theta$:" in tex
    assert "for theta" not in tex


def test_a_urdf_arms_fixed_rotations_print_as_decimals_and_cancel():
    """Its equations printed cos(1/5) (a fixed rotation's rpy 0.2) and left
    -cy_hand*cos(1/5)^2 - cy_hand*sin(1/5)^2 uncancelled."""
    model = dynsym.load(TRIAL4.folder / "arm_with_slide.urdf")
    results = dynsym.derive(model)
    report = text_report(results)
    assert "cos(0.2)" in report and "sin(0.5)" in report
    assert not re.search(r"(?:sin|cos)\(\d+/\d+\)", report)
    pair = r"([\w^]+)\*(?:sin|cos)\(0\.2\)\^2 [-+] \1\*(?:sin|cos)\(0\.2\)\^2"
    assert not re.search(pair, report), re.search(pair, report).group(0)
    (eom,) = re.findall(r"^\s+eom_1 \(shoulder\): .*$", report, re.M)
    assert equal(_read(model, eom.split(" = ")[1]), results.eom.forcing[0])


def test_the_pushed_crates_work_prints_its_decimals_as_its_steps_and_feedback_does():
    """trial6: W = -d*(20*P0 - ... + 981*m)/200 beside steps with 4.905*d*m, the speed's
    sqrt(11.548332) (1.962*sqrt(3)), and the check's feedback named sqrt(2.887083)*d*m;
    each printed value reads back to the result."""
    model, printed, report, results = _printed(TRIAL6, "pushed_crate")
    assert printed["W"] == "-d*(0.1*P0 - sqrt(3)*P0/2 + 0.981*sqrt(3)*m + 4.905*m)"
    assert equal(_read(model, printed["W"]), results["W"].value)
    assert "1.962*sqrt(3)" in printed["s'"] and "11.548332" not in report
    verdict = TRIAL6.verdict("pushed_crate", "W", "-d*(20*P0 - 100*sqrt(3)*P0 + 981*m)/200")
    assert not verdict.correct and "-0.981*sqrt(3)*d*m" in verdict.feedback, verdict.feedback


def test_the_spinning_pendulums_imaginary_pairs_print_as_i_times_a_positive_root():
    """trial6: the eigenvalues printed -sqrt(-39.24*A*l*m - ...), the root of a negative
    radicand; now -+1j*sqrt(39.24*A*l*m + ...), the printed matrix checking as right."""
    _, _, report, _ = _printed(TRIAL6, "spinning_bob")
    rows = re.findall(r"^    \[(.*)\]$", report.split("[1] lam")[1], re.M)
    assert rows[0].startswith("-1j*sqrt(39.24*A*l*m + 2*C^2*Omega^2 + 2*C*Omega*sqrt(")
    assert not any("sqrt(-" in row for row in rows)
    matrix = "[" + ", ".join(f"[{row}]" for row in rows) + "]"
    assert TRIAL6.verdict("spinning_bob", "lam", matrix).correct
