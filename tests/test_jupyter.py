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
