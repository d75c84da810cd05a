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
