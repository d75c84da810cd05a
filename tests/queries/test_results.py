"""Results of a derivation and the JSON contract.

The contract: ``{"finds": [{"query": "vel(P, N)", "frame": "A", "components": [...]}, ...]}``
in file order; components are sympy ``str()`` with coordinates as functions of t; a scalar
find has ``"value"`` instead of ``"frame"``/``"components"``. The component strings are
parsed back here with ``sympy.sympify`` (without any of dynsym's symbols, as a consumer of
the JSON would) and compared numerically with the known answers.
"""

from __future__ import annotations

import json
import math

import pytest
import sympy as sp

import dynsym
from dynsym.model.symbols import constant, coordinate, derivative
from dynsym.queries.results import FindResult, Results, SolveResult, TermResult

SOURCE = """
constants l > 0
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x
instant I: theta = 0, theta' = 2
find vel(P, N) in A
find acc(P, N) in N
find sp = speed(P, N)
find acc(P, N) in N at I
solve theta'' at I: dot(acc(P, N), N.y) = 3*l
find a_I = acc(P, N) at I
find acc(P, N) via A in A
"""

# numeric values for the JSON check
L, TH, TH1, TH2 = 1.3, 0.7, -1.1, 0.4


@pytest.fixture(scope="module")
def results():
    return dynsym.derive(dynsym.parse(SOURCE))


def numeric(text: str) -> float:
    """Evaluate a JSON component string at the test point, knowing only the names."""
    t = sp.Symbol("t")
    theta = sp.Function("theta")(t)
    expr = sp.sympify(text)
    values = {sp.Derivative(theta, (t, 2)): TH2, sp.Derivative(theta, t): TH1, theta: TH,
              sp.Symbol("l"): L}
    assert expr.free_symbols <= {t, sp.Symbol("l")}, text
    return float(expr.xreplace(values))


def test_json_contract_keys_and_order(results):
    out = results.to_dict()
    assert list(out) == ["finds", "solutions"]
    finds = out["finds"]
    assert [f["query"] for f in finds] == ["vel(P, N)", "acc(P, N)", "speed(P, N)",
                                           "acc(P, N)", "acc(P, N)", "acc(P, N) via A"]
    assert list(finds[0]) == ["query", "frame", "components"]
    assert list(finds[1]) == ["query", "frame", "components"]
    assert list(finds[2]) == ["query", "name", "value"]
    assert list(finds[3]) == ["query", "frame", "components", "at"]
    assert list(finds[4]) == ["query", "name", "frame", "components", "at"]
    assert list(finds[5]) == ["query", "frame", "components", "terms"]
    assert [f.get("frame") for f in finds] == ["A", "N", None, "N", "N", "A"]
    assert finds[2]["name"] == "sp" and finds[4]["name"] == "a_I"
    assert all(len(f["components"]) == 3 and all(isinstance(c, str) for c in f["components"])
               for f in finds if "components" in f)


def test_json_components_use_functions_of_t(results):
    finds = results.to_dict()["finds"]
    assert finds[0]["components"] == ["0", "l*Derivative(theta(t), t)", "0"]
    text = " ".join(finds[1]["components"])
    assert "theta(t)" in text and "Derivative(theta(t), t)" in text
    assert "Derivative(theta(t), (t, 2))" in text
    assert "'" not in text                      # no primes in the JSON


def test_json_components_parse_back_to_the_known_answers(results):
    finds = results.to_dict()["finds"]
    s, c = math.sin(TH), math.cos(TH)
    expected_vel_a = [0, L * TH1, 0]
    expected_acc_n = [-L * TH2 * s - L * TH1 ** 2 * c, L * TH2 * c - L * TH1 ** 2 * s, 0]
    for got, want in zip(finds[0]["components"], expected_vel_a):
        assert math.isclose(numeric(got), want, abs_tol=1e-12)
    for got, want in zip(finds[1]["components"], expected_acc_n):
        assert math.isclose(numeric(got), want, abs_tol=1e-12)
    assert math.isclose(numeric(finds[2]["value"]), L * abs(TH1))
    # at I (theta = 0, theta' = 2): a = (-4 l, l theta'', 0); after the solve theta'' = 3
    for got, want in zip(finds[3]["components"], [-4 * L, L * TH2, 0]):
        assert math.isclose(numeric(got), want, abs_tol=1e-12)
    for got, want in zip(finds[4]["components"], [-4 * L, 3 * L, 0]):
        assert math.isclose(numeric(got), want, abs_tol=1e-12)


def test_json_at_values_and_solutions(results):
    out = results.to_dict()
    assert out["finds"][3]["at"] == {"theta(t)": "0", "Derivative(theta(t), t)": "2"}
    assert out["finds"][4]["at"] == {"theta(t)": "0", "Derivative(theta(t), t)": "2",
                                     "Derivative(theta(t), (t, 2))": "3"}
    assert out["solutions"] == [{"instant": "I", "values": [
        {"unknown": "theta''", "target": "Derivative(theta(t), (t, 2))", "value": "3"}]}]


def test_json_terms_of_a_decomposition(results):
    terms = results.to_dict()["finds"][5]["terms"]
    assert [t["name"] for t in terms] == ["transport", "euler", "centripetal", "relative",
                                          "coriolis"]
    assert all(list(t) == ["name", "formula", "components"] for t in terms)
    total = [sum(numeric(t["components"][i]) for t in terms) for i in range(3)]
    direct = [numeric(c) for c in results.to_dict()["finds"][5]["components"]]
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(total, direct))
    assert [numeric(c) for c in terms[2]["components"]] == pytest.approx([-L * TH1 ** 2, 0, 0])


def test_json_is_serialisable(results):
    assert json.loads(json.dumps(results.to_dict())) == results.to_dict()


def test_a_model_without_solves_has_only_finds():
    out = dynsym.derive(dynsym.parse("frame N\nframe A = rotate(N, z, 2*t)\n"
                                     "find angvel(A, N) in N\nfind 1 + 1")).to_dict()
    assert out == {"finds": [{"query": "angvel(A, N)", "frame": "N",
                              "components": ["0", "0", "2"]},
                             {"query": "1 + 1", "value": "2"}]}


# ---- the result objects ----------------------------------------------------------------------

def test_results_lookup_by_name_and_position(results):
    assert len(results) == 6
    assert results["sp"] is results.finds[2]
    assert results[3] is results.finds[2] and results["3"] is results.finds[2]
    assert results["a_I"].index == 5
    with pytest.raises(KeyError):
        results["nope"]
    with pytest.raises(KeyError):
        results[7]
    assert [type(i).__name__ for i in results.items] == [
        "FindResult"] * 4 + ["SolveResult"] + ["FindResult"] * 2


def test_find_result_properties(results):
    th = coordinate("theta")
    first = results.finds[0]
    assert first.is_vector and first.label == "1" and first.frame == "A"
    assert first.components == (0, constant("l", "positive") * derivative(th, 1), 0)
    scalar = results["sp"]
    assert not scalar.is_vector and scalar.label == "sp" and scalar.components is None
    assert sp.simplify(scalar.value - constant("l", "positive") * sp.Abs(derivative(th, 1))) == 0


def test_find_result_str_uses_primes(results):
    assert str(results.finds[0]) == "vel(P, N) = [0, l*theta', 0]"
    assert str(results["sp"]) == "speed(P, N) = l*abs(theta')"


def test_find_result_repr_latex(results):
    latex = results.finds[0]._repr_latex_()
    assert latex.startswith("$\\displaystyle ") and latex.endswith("$")
    assert r"\dot{\theta}" in latex and r"\operatorname{vel}\left(P, N\right)" in latex
    assert r"\hat{\mathbf{y}}_{A}" in latex
    named = results["sp"]._repr_latex_()
    assert named.startswith("$\\displaystyle \\mathrm{sp} = ")   # a name of two letters, upright


def test_solve_result_and_results_latex(results):
    solved = results.solutions[0]
    assert solved.instant == "I"
    assert r"\ddot{\theta} = 3" in solved._repr_latex_()
    block = results._repr_latex_()
    assert block.startswith("\\begin{align*}") and block.endswith("\\end{align*}")
    assert r"\text{solved at I}" in block


def test_results_can_be_built_directly():
    x = sp.Symbol("x")
    find = FindResult(1, "f(x)", value=x + 1)
    term = TermResult("relative", "rho'_r", "", (x, 0, 0), "N")
    vec = FindResult(2, "v", name="v", frame="N", components=(x, 0, 1), terms=(term,))
    results = Results((find, SolveResult("I", ((x, 2),)), vec))
    assert results.to_dict() == {
        "finds": [{"query": "f(x)", "value": "x + 1"},
                  {"query": "v", "name": "v", "frame": "N", "components": ["x", "0", "1"],
                   "terms": [{"name": "relative", "formula": "rho'_r",
                              "components": ["x", "0", "0"]}]}],
        "solutions": [{"instant": "I", "values": [{"unknown": "x", "target": "x",
                                                   "value": "2"}]}]}
    assert results["v"] is vec and results[1] is find


def test_printed_results_are_the_report_derive_prints():
    from dynsym.output.formats import text_report
    results = dynsym.derive(dynsym.parse(SOURCE))
    assert str(results) == text_report(results) and "FindResult(" not in str(results)
    assert str(results).startswith("[1] ")
