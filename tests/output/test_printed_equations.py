"""Every output format prints the same equations of motion: the text report, the LaTeX of
``derive --format latex``, the LaTeX and Markdown documents and the JSON, read back and
compared at random signed states, for every problem file and the shared models, by every
method where there are constraints."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
import sympy as sp

import dynsym
from dynsym.model.symbols import coordinate, derivative

from .. import models
from . import printed

ROOT = Path(__file__).resolve().parents[2]
PROBLEMS = sorted((ROOT / "problems").rglob("*.dyn"))
METHODS = ("kane", "lagrange", "newton")
#: Problem files left out, and why.
SLOW = {"benchmark_bicycle": "its full nonlinear equations take minutes to derive, even raw "
                             "(its tests linearize it)"}


def _all_formats_agree(model, results, source: str = "") -> None:
    out = printed.outputs(model, results, source)
    expected = printed.json_rows(model, out["json"])
    equations = results.eom.equations()
    text = printed.text_rows(out["text"])
    assert [label for label, _ in text] == [e.label for e in equations]
    data = json.loads(out["json"])["eom"]                     # the JSON names them alike
    assert data.get("rows", data["coordinates"]) == [e.label for e in equations]
    read = {"text": [equation for _, equation in text]}
    for name in ("latex", "document", "markdown"):
        rows = printed.latex_rows(out[name], len(expected))
        assert [label for label, _ in rows] == [
            e.label if e.is_constraint else None for e in equations], name
        read[name] = [equation for _, equation in rows]
    states = printed.states(model)
    for name, equations in read.items():
        assert len(equations) == len(expected), name
        for i, (row, want) in enumerate(zip(printed.read_back(model, results, equations),
                                            expected), start=1):
            assert printed.agree(row, want, states), f"{name}: eom_{i}"


def _problem_cases():
    for path in PROBLEMS:
        source = path.read_text()
        lines = [line.split("#")[0].split() for line in source.splitlines()]
        has_eom = any(words[:1] == ["eom"] for words in lines)
        constrained = any(words[:1] in (["constraint"], ["rolls"]) for words in lines)
        if has_eom or constrained:
            for method in (METHODS if constrained else (None,)):
                marks = [pytest.mark.skip(reason=SLOW[path.stem])] if path.stem in SLOW else []
                yield pytest.param(path, method, id=f"{path.stem}-{method or 'own'}",
                                   marks=marks)


@pytest.mark.parametrize(("path", "method"), list(_problem_cases()))
def test_problem_files_print_the_same_equations_in_every_format(path, method):
    source = path.read_text()
    model = replace(dynsym.parse(source, str(path)), queries=())     # the equations alone
    results = dynsym.derive(model, method=method, explain=True, simplify=False)   # --raw: fast
    _all_formats_agree(model, results, source)


MODELS = {"double pendulum": models.DOUBLE_PENDULUM,
          "Cartesian pendulum": models.CARTESIAN_PENDULUM,
          "pendulum": models.pendulum(),
          "Atwood machine with a massive pulley": models.ATWOOD_PULLEY,
          "Chaplygin sleigh": models.CHAPLYGIN_SLEIGH}


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", list(MODELS))
def test_models_print_the_same_equations_in_every_format(name, method):
    model = dynsym.parse(MODELS[name])
    _all_formats_agree(model, dynsym.derive(model, method=method, explain=True,
                                            simplify=False))


@pytest.mark.parametrize("method", METHODS)
def test_atwood_machine_printed_equations_give_its_acceleration(method):
    """Issue 14 item 1: the printed equations, solved, give the closed form
    x'' = g (m2 - m1) / (m1 + m2 + mp/2), in text and in LaTeX."""
    model = dynsym.parse(models.ATWOOD_PULLEY)
    results = dynsym.derive(model, method=method, explain=True)
    out = printed.outputs(model, results)
    m1, m2, mp, g = (c.symbol for c in model.constants if c.name in ("m1", "m2", "mp", "g"))
    x = coordinate("x")
    unknowns = list(results.eom.unknowns)
    text = [equation for _, equation in printed.text_rows(out["text"])]
    assert len(text) == len(unknowns)
    for equations in (text, [e for _, e in printed.latex_rows(out["latex"], len(text))]):
        rows = printed.read_back(model, results, equations)
        solution = sp.solve(rows, unknowns, dict=True)
        assert len(solution) == 1
        assert sp.simplify(solution[0][derivative(x, 2)]
                           - g * (m2 - m1) / (m1 + m2 + mp / 2)) == 0


@pytest.mark.parametrize("method", METHODS)
def test_chaplygin_sleigh_printed_equations_give_its_motion(method):
    """The sleigh's printed equations (text), solved where the knife edge does not slide,
    give u' = b w^2 and (I + m b^2) w' = -m b u w (u the forward speed, w = theta')."""
    model = dynsym.parse(models.CHAPLYGIN_SLEIGH)
    results = dynsym.derive(model, method=method, explain=True, simplify=False)
    text = [equation for _, equation in printed.text_rows(printed.outputs(model, results)["text"])]
    rows = printed.read_back(model, results, text)
    m, I, b = (c.symbol for c in model.constants)
    x, y, theta = model.generalized_coordinates
    values = {m: sp.Rational(3, 2), I: sp.Rational(-2, 7) + 1, b: sp.Rational(-4, 5)}
    th, xd, wd = sp.Rational(7, 10), sp.Rational(-13, 10), sp.Rational(9, 10)
    state = {derivative(theta, 1): wd, derivative(x, 1): xd,
             derivative(y, 1): xd * sp.tan(th), theta: th, x: sp.Rational(1, 3),
             y: sp.Rational(-2, 3)}
    unknowns = results.eom.unknowns
    named = sp.symbols(f"a0:{len(unknowns)}")
    rows = [r.xreplace(dict(zip(unknowns, named))).xreplace(state).xreplace(values)
            for r in rows]                          # whole rates first, then coordinates
    solution, = sp.linsolve(rows, named)
    a = dict(zip(unknowns, solution))
    u = xd * sp.cos(th) + xd * sp.tan(th) * sp.sin(th)
    u_rate = a[derivative(x, 2)] * sp.cos(th) + a[derivative(y, 2)] * sp.sin(th)
    assert sp.simplify((u_rate - values[b] * wd**2)) == 0
    assert sp.simplify(((values[I] + values[m] * values[b]**2) * a[derivative(theta, 2)]
                        + values[m] * values[b] * u * wd)) == 0


@pytest.mark.parametrize("syntax", ["text", "latex"])
def test_a_student_copying_the_printed_equations_is_right(syntax):
    """Issue 14 item 1: the Atwood machine's printed Lagrange equations (multiplier and
    constraint row included), copied into an answers file, all check correct."""
    from dynsym.check.answers import parse_answers
    from dynsym.check.checker import check
    from dynsym.check.reference import reference
    model = dynsym.parse(models.ATWOOD_PULLEY + "eom lagrange\n")
    results = dynsym.derive(model, explain=True)
    out = printed.outputs(model, results)
    rows = printed.text_rows(out["text"])
    if syntax == "latex":
        rows = printed.latex_rows(out["latex"], len(rows))
    quote = "'" if syntax == "latex" else '"'        # TOML: backslashes kept, primes kept
    answers = "[answers]\n" + "".join(f"eom_{i} = {quote}{equation}{quote}\n"
                                      for i, (_, equation) in enumerate(rows, start=1))
    report = check(reference(model, results), parse_answers(answers), isolate=False)
    assert len(report.results) == 3 and report.all_correct, report.to_dict()


def test_equations_broken_across_lines_read_back_the_same():
    """The 4-link pendulum: both sides of each equation wider than the page, broken
    across lines (the left side's own, ``= ...`` below it; sums inside brackets split
    between ``\\right.`` and ``\\left.``), read back equal in every format."""
    source = models.chain(4)
    model = dynsym.parse(source)
    results = dynsym.derive(model, explain=True, simplify=False)
    tex = printed.outputs(model, results, source)["document"]
    assert "&\\quad = " in tex and "\\right. \\\\\n&\\quad \\left." in tex
    _all_formats_agree(model, results, source)
