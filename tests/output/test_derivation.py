"""One printer for every derivation: kinematic (vector) steps and closed-form (scalar)
steps print alike in text, LaTeX and JSON."""

from __future__ import annotations

import sympy as sp

import dynsym
from dynsym.output.derivation import (derivation_dict, step_lines, step_rows, steps_dict,
                                      steps_rows)
from dynsym.trace import Step, Term

a, b = sp.symbols("a b")
SCALAR = Step("energy method: p^2 = V''(0)/m_eff", "p",
              (Term("effective mass", r"m_{\mathrm{eff}}", (a,), "m_eff"),
               Term("stiffness", "V''(0)", (b,), "V''(0)")), (sp.sqrt(b / a),),
              relation=r"\sqrt{V''(0)/m_{\mathrm{eff}}}")
SUM = Step("work of the loads", "W", (Term("V1", "V_1", (a,), "V1"),
                                      Term("-V2", "-V_2", (-b,), "-V2")), (a - b,))


def test_scalar_steps_print_their_values_alone():
    assert step_lines(SCALAR, None) == [
        "  energy method: p^2 = V''(0)/m_eff",
        "    effective mass (m_eff)  a",
        "    stiffness (V''(0))      b",
        "    = sqrt(b/a)"]


def test_latex_rows_give_the_relation_or_the_sum_and_escape_the_labels():
    rows = step_rows(SCALAR, None)
    assert rows[0] == r"p &= \sqrt{V''(0)/m_{\mathrm{eff}}}"
    assert rows[1].startswith(r"m_{\mathrm{eff}} &= a\qquad\text{(effective mass)}")
    assert rows[-1] == r"p &= \sqrt{\frac{b}{a}}"
    assert step_rows(SUM, None)[0] == "W &= V_1 - V_2"
    assert steps_rows([SCALAR], None)[0] == (r"&\text{energy method: p\textasciicircum{}2 = "
                                           r"V''(0)/m\_eff}")


def test_closed_form_and_kinematic_steps_have_one_json_shape():
    results = dynsym.derive(dynsym.parse(
        "constants l\ncoordinates theta\nframe N\nframe A = rotate(N, z, theta)\npoint O\n"
        "point P = O + l*A.x\nfind vel(P, N) in A"), explain=True)
    kinematic = derivation_dict(results[1].derivation)
    assert kinematic["frame"] == "A"
    assert kinematic["result"] == ["0", "l*Derivative(theta(t), t)", "0"]
    assert results[1].to_dict()["derivation"] == kinematic
    closed = steps_dict([SCALAR])[0]
    vector = kinematic["steps"][-1]
    assert set(closed) - {"relation"} == set(vector) - {"setting"}
    assert set(closed["terms"][0]) == set(vector["terms"][0]) == {
        "label", "kind", "symbol", "formula", "value"}
    assert closed["terms"][0]["value"] == "a" and closed["result"] == "sqrt(b/a)"
    assert isinstance(vector["terms"][0]["value"], list)


def test_latex_headings_set_the_coordinates_they_name_as_math():
    """Jupyter's derivation of a ladder's equations read "\\text{Lagrange's equation for
    theta (= 0)}": the coordinate and its rates that the steps' values hold are math;
    a one-letter word (a) stays a word."""
    from dynsym.model.symbols import coordinate, derivative
    th, q = coordinate("theta"), coordinate("a")
    step = Step("Lagrange's equation for theta (= 0), a rate theta' and a", "E", (),
                (th * derivative(th, 1) + q,))
    assert steps_rows([step], None)[0] == (r"&\text{Lagrange's equation for }\theta"
                                           r"\text{ (= 0), a rate }\dot{\theta}\text{ and a}")
    model = dynsym.parse("coordinates theta\nframe N\nframe A = rotate(N, z, theta)\n"
                         "point O\npoint P = O + A.x\nparticle P, mass 1\neom lagrange")
    tex = dynsym.derive(model, explain=True).eom_derivation._repr_latex_()
    assert r"&\text{Lagrange's equation for }\theta\text{ (= 0)}" in tex
