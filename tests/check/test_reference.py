import sympy as sp

from dynsym.model.symbols import coordinate, derivative

from .models import pendulum


def test_targets_are_named_finds_positions_and_eom_rows():
    ref = pendulum()
    assert ref.names == ("v_P", "2", "x", "omega", "K", "eom_1")
    assert [t.kind for t in ref.targets] == ["vector", "vector", "scalar", "vector", "scalar",
                                             "equation"]
    assert ref["v_P"].frame == "A" and ref["omega"].frame == "B"
    assert "eom_1" in ref and "v" not in ref


def test_a_decomposition_keeps_its_labelled_terms():
    terms = pendulum()["2"].terms
    assert [t.name for t in terms] == ["transport", "euler", "centripetal", "relative",
                                       "coriolis"]
    th = coordinate("theta")
    l, w = sp.Symbol("l", positive=True), sp.Symbol("w", real=True)
    coriolis = dict((t.name, t.components) for t in terms)["coriolis"]
    assert sp.simplify(coriolis[0] + 2 * l * w * sp.cos(th) * derivative(th, 1)) == 0


def test_eom_row_is_the_equation_of_motion():
    th = coordinate("theta")
    m, g, l = (sp.Symbol(n, positive=True) for n in "mgl")
    a, w = sp.Symbol("a", real=True), sp.Symbol("w", real=True)
    expected = m * l**2 * derivative(th, 2) + m * g * l * sp.sin(th) \
        - m * l * w**2 * (a + l * sp.sin(th)) * sp.cos(th)
    assert sp.simplify(pendulum()["eom_1"].values[0] - expected) == 0


def test_a_piecewise_result_is_a_piecewise_target():
    from .models import oscillator
    ref = oscillator()
    assert [t.kind for t in ref.targets] == ["piecewise", "piecewise"]
    assert len(ref["Y"].values[0].args) == 3 and "cases(" in ref["h"].description
