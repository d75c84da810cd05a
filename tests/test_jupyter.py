"""Jupyter display (issue 15, item 6): ``dynsym.init_printing()`` in a real IPython shell,
``dir(dynsym)``."""

import pytest
import sympy as sp

import dynsym
from dynsym.model.symbols import coordinate, derivative

InteractiveShell = pytest.importorskip("IPython.core.interactiveshell").InteractiveShell

SLIDER = """
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass 2
find v = vel(P, N) in N
find T = kinetic_energy()
eom lagrange
"""


@pytest.fixture(scope="module")
def shell():
    shell = InteractiveShell.instance()
    yield shell
    InteractiveShell.clear_instance()


def shown(shell, value) -> dict:
    data, _ = shell.display_formatter.format(value)
    return data


def test_dir_lists_the_lazy_names():
    names = dir(dynsym)
    assert {"derive", "Model", "Results", "init_printing", "parse", "load"} <= set(names)
    assert names == sorted(names)


def test_init_printing_shows_tuples_of_results_and_rates_in_dot_notation(shell):
    results = dynsym.derive(dynsym.parse(SLIDER))
    x = coordinate("x")
    before = shown(shell, (results["v"], results["T"]))
    assert "text/latex" not in before                       # opt-in: nothing at import
    assert "\\ddot{x}" in shown(shell, results.eom)["text/latex"]   # displays by itself
    assert dynsym.init_printing(shell) is True
    pair = shown(shell, (results["v"], results["T"]))
    assert pair["text/latex"].startswith("$\\displaystyle \\begin{gathered}v = ")
    assert "\\dot{x}^{2}" in pair["text/latex"]
    assert pair["text/plain"] == before["text/plain"]      # the plain form is kept
    rate = shown(shell, results["T"].value)                # a sympy expression taken out
    assert rate["text/latex"] == "$\\displaystyle \\dot{x}^{2}$"
    assert results["T"].value == derivative(x, 1) ** 2
    equations = shown(shell, results.eom)
    assert "\\ddot{x}" in equations["text/latex"]
    assert "text/latex" not in shown(shell, ("text", 1))   # other tuples as before
    assert "text/latex" in shown(shell, [sp.sin(x)])


def test_a_term_of_a_decomposition_displays_as_latex(shell):
    results = dynsym.derive(dynsym.parse("""
coordinates x
constants w
frame N
frame B = rotate(N, z, w*t)
point O
point P = O + x*B.x
find acc(P, N) via B from O in B
"""))
    terms = {term.name: term for term in results.items[0].terms}
    shown_term = shown(shell, terms["centripetal"])["text/latex"]
    assert shown_term.startswith("$\\displaystyle \\text{centripetal}")
    assert shown_term.endswith("= -w^{2} x\\,\\hat{\\mathbf{x}}_{B}$")


def test_a_trajectory_displays_its_first_and_last_states(shell):
    import re

    model = dynsym.parse("""
constants m = 1 [kg], l = 2 [m], g = 9.81 [m/s^2]
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O - l*A.y
particle P, mass m
gravity -g*N.y
initial theta = -1, theta' = 0.5
""")
    run = model.simulate(2.0)
    table = shown(shell, run)["text/latex"]
    assert "t = 2\\;[\\mathrm{s}]" in table and "\\dot{\\theta}\\;[\\mathrm{rad/s}]" in table
    rows = [row.split("&") for row in re.split(r"\\\\\s*", table.split("\\hline", 1)[1])]
    values = [[float(v.replace("\\end{array}$", "")) for v in row[1:]] for row in rows]
    expected = [[run.y[0, i], run.y[-1, i]] for i in range(2)]
    assert sum(values, []) == pytest.approx(sum(expected, []), rel=1e-5)


#: A model with one of each kind of element the display lists.
EVERYTHING = """
constants m [kg] = 2, r [m] = 0.5, k [N/m] = 3, c [N*s/m], K [N*m] = 1
inputs T [N*m]
functions F [N]
inputs F
coordinates x [m], theta
frame N
frame A = rotate(N, z, theta)
point O
point C = O + x*N.x
body wheel: frame A, center C, mass m, inertia disc(r)
spring O, C: k
damper O, C: c
gravity -9.81 [m/s^2]*N.y
torque A: T*N.z
force C: F*N.x
torsion_spring A, N: K, theta
constraint x' + r*theta' = 0
instant rest: x = 0, theta = 0, c = 0.2
"""


def _balanced(text: str) -> bool:
    depth = 0
    for char in text.replace(r"\{", "").replace(r"\}", ""):
        depth += {"{": 1, "}": -1}.get(char, 0)
        if depth < 0:
            return False
    return depth == 0


def test_a_model_displays_its_elements_and_tuples_of_models_too(shell):
    model = dynsym.parse(EVERYTHING)
    math = shown(shell, model)["text/latex"]
    assert math.startswith("$\\displaystyle \\begin{array}{ll}") and _balanced(math)
    rows = dict(line.split(" & ", 1) for line in
                math.removeprefix("$\\displaystyle \\begin{array}{ll}\n")
                .removesuffix("\n\\end{array}$").split(" \\\\\n"))
    assert rows == {
        r"\text{coordinates}": r"x\;[\mathrm{m}],\; \theta",
        r"\text{constants}": r"m = 2\;[\mathrm{kg}],\; r = 0.5\;[\mathrm{m}],\; "
                             r"k = 3\;[\mathrm{N/m}],\; c\;[\mathrm{N\,s/m}],\; "
                             r"K = 1\;[\mathrm{N\,m}]",
        r"\text{inputs}": r"T\;[\mathrm{N\,m}],\; F\;[\mathrm{N}]",
        r"\text{frames}": r"N,\; A\ (\text{from } N)",
        r"\text{points}": r"O,\; C",
        r"\text{masses}": r"\text{wheel at } C\text{ in } A\text{: } m",
        r"\text{loads}": r"\text{spring } O\text{--}C,\; \text{damper } O\text{--}C,\; "
                         r"\text{gravity},\; \text{torque on } A,\; \text{force at } C,\; "
                         r"\text{torsion spring on } A",
        r"\text{constraints}": r"r \dot{\theta} + \dot{x} = 0"}
    assert dynsym.init_printing(shell)                     # lists of models, as one block
    assert shown(shell, [model, model])["text/latex"].count(r"\text{coordinates}") == 2


def test_every_public_result_displays_as_latex_that_typesets(shell, tmp_path):
    """Models, results, equations, linear models, sweeps of their eigenvalues, checking
    reports and gradebooks: each display (and a list of them) has balanced braces and is
    typeset by pdflatex in one document."""
    import shutil

    from dynsym.check.verdict import Report, Verdict
    from dynsym.eom.reduction import linear_model
    from dynsym.output.pdf import compile_pdf
    model = dynsym.parse(EVERYTHING)
    results = dynsym.derive(dynsym.parse(SLIDER))
    linear = linear_model(model, dict(model.instant("rest").values))
    verdicts = (Verdict("v", True, 1.0, "correct (symbolic)"),
                Verdict("a_1", False, 0.0, "sign error: expected -x'^2 & 50% off"))
    dynsym.init_printing(shell)
    from dynsym.check.grading import Gradebook, Row
    from dynsym.linear.sweep import ParameterStudy
    sweep = ParameterStudy(model, dict(model.instant("rest").values),
                           model.constant("c").symbol).sweep([0.1, 0.2, 0.4])
    book = Gradebook((Row("ada_{x}&$", error="bad # file"), Row("bob", Report(verdicts))),
                     ("v", "a_1"))
    values = [model, results, results["v"], results.eom, linear, Report(verdicts),
              verdicts[1], [model, linear], (results["v"], results["T"], verdicts[0]),
              [results, model], sweep, book]
    displays = [shown(shell, value)["text/latex"] for value in values]
    assert all(_balanced(d) for d in displays)
    assert r"\text{eigenvalues in the states" in displays[-2]
    assert r"\text{ada\_\{x\}\&\$} & 0 & \text{bad \# file}" in displays[-1]
    assert r"B = \begin{bmatrix}" in displays[4] and r"\text{a\_1: wrong" in displays[6]
    assert displays[9].startswith(r"$\displaystyle \begin{gathered}\begin{aligned}")
    if shutil.which("pdflatex") is None:
        pytest.skip("no pdflatex: the displays are NOT typeset")
    document = ("\\documentclass{article}\\usepackage{amsmath,amssymb}\\begin{document}\n"
                + "\n\n".join(displays) + "\n\\end{document}\n")
    assert compile_pdf(document, tmp_path / "shown.pdf").read_bytes()[:4] == b"%PDF"
